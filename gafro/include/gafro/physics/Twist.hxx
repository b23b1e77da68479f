#pragma once

#include <gafro/physics/Twist.hpp>

namespace gafro
{
    template <class T>
    Twist<T>::Twist(const Eigen::Matrix<T, 3, 1> &angular, const Eigen::Matrix<T, 3, 1> &linear)
    {
        this->vector() = ScrewLayout<T>::coefficients(angular, linear);
    }

    template <class T>
    Twist<T> Twist<T>::fromEigen(const Eigen::Matrix<T, 6, 1> &w)
    {
        return Twist(Eigen::Matrix<T, 3, 1>(w.template head<3>()), Eigen::Matrix<T, 3, 1>(w.template tail<3>()));
    }

    template <class T>
    Eigen::Matrix<T, 3, 1> Twist<T>::angular() const
    {
        return ScrewLayout<T>::angular(this->vector());
    }

    template <class T>
    Eigen::Matrix<T, 3, 1> Twist<T>::linear() const
    {
        return this->vector().template tail<3>();
    }

    template <class T>
    Eigen::Matrix<T, 6, 1> Twist<T>::toEigen() const
    {
        Eigen::Matrix<T, 6, 1> out;
        out << angular(), linear();
        return out;
    }

    template <class T>
    Eigen::Matrix<T, 6, 1> Twist<T>::toLinearAngular() const
    {
        Eigen::Matrix<T, 6, 1> out;
        out << linear(), angular();
        return out;
    }

    template <class T>
    Wrench<T>::Wrench(const Eigen::Matrix<T, 3, 1> &torque, const Eigen::Matrix<T, 3, 1> &force)
    {
        this->vector() = ScrewLayout<T>::coefficients(torque, force);
    }

    template <class T>
    Wrench<T> Wrench<T>::fromEigen(const Eigen::Matrix<T, 6, 1> &w)
    {
        return Wrench(Eigen::Matrix<T, 3, 1>(w.template head<3>()), Eigen::Matrix<T, 3, 1>(w.template tail<3>()));
    }

    template <class T>
    Eigen::Matrix<T, 3, 1> Wrench<T>::torque() const
    {
        return ScrewLayout<T>::angular(this->vector());
    }

    template <class T>
    Eigen::Matrix<T, 3, 1> Wrench<T>::force() const
    {
        return this->vector().template tail<3>();
    }

    template <class T>
    Eigen::Matrix<T, 6, 1> Wrench<T>::toEigen() const
    {
        Eigen::Matrix<T, 6, 1> out;
        out << torque(), force();
        return out;
    }

    template <class T>
    Eigen::Matrix<T, 6, 1> Wrench<T>::toLinearAngular() const
    {
        Eigen::Matrix<T, 6, 1> out;
        out << force(), torque();
        return out;
    }

    template <class T>
    Wrench<T> Wrench<T>::expressedIn(const Motor<T> &frame) const
    {
        const Eigen::Matrix<T, 3, 3> r = frame.getRotor().toRotationMatrix();
        const Eigen::Matrix<T, 3, 1> p = frame.getTranslation();
        const Eigen::Matrix<T, 3, 1> f = force();
        return Wrench(Eigen::Matrix<T, 3, 1>(r.transpose() * (torque() - p.cross(f))), Eigen::Matrix<T, 3, 1>(r.transpose() * f));
    }

}  // namespace gafro
