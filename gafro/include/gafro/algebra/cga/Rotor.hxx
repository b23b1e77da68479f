#pragma once

#include <cmath>
#include <gafro/algebra/cga/Rotor.hpp>

namespace gafro
{
    template <class T>
    Rotor<T>::Generator::Generator(const T &e12, const T &e13, const T &e23) : GBase(typename GBase::Parameters(e12, e13, e23))
    {}

    template <class T>
    Rotor<T>::Rotor() : Base(typename Base::Parameters(T(1), T(0), T(0), T(0)))
    {}

    template <class T>
    Rotor<T>::Rotor(const Generator &bivector, const T &angle) : Rotor()
    {
        using std::cos;
        using std::sin;
        using std::sqrt;
        const auto &b = bivector.vector();
        const T n2 = b.squaredNorm();
        if (valueOf(n2) > 0)
        {
            const T s = sin(T(0.5) * angle) / sqrt(n2);
            this->vector() << cos(T(0.5) * angle), -s * b(0), -s * b(1), -s * b(2);
        }
    }

    template <class T>
    Rotor<T>::Rotor(const Eigen::Quaternion<T> &q) : Base(typename Base::Parameters(q.w(), -q.z(), q.y(), -q.x()))
    {}

    template <class T>
    Rotor<T> Rotor<T>::fromAxisAngle(const Eigen::Matrix<T, 3, 1> &axis, const T &angle)
    {
        return Rotor(Generator(ScrewLayout<T>::dual(axis)), angle);
    }

    template <class T>
    Rotor<T> Rotor<T>::exp(const Generator &generator)
    {
        using std::cos;
        using std::sin;
        using std::sqrt;
        const auto &b = generator.vector();
        const T theta2 = b.squaredNorm();
        T c, s;  // cos(theta / 2), sin(theta / 2) / theta
        if (valueOf(theta2) < Tolerance<T>::seriesAngle() * Tolerance<T>::seriesAngle())
        {
            const T t4 = theta2 * theta2;
            c = T(1) - theta2 / T(8) + t4 / T(384) - t4 * theta2 / T(46080);
            s = T(0.5) - theta2 / T(48) + t4 / T(3840) - t4 * theta2 / T(645120);
        }
        else
        {
            const T theta = sqrt(theta2);
            c = cos(T(0.5) * theta);
            s = sin(T(0.5) * theta) / theta;
        }
        return Rotor(typename Base::Parameters(c, -s * b(0), -s * b(1), -s * b(2)));
    }

    template <class T>
    auto Rotor<T>::log() const -> Generator
    {
        using std::atan2;
        using std::sqrt;
        typename Base::Parameters r = this->vector();
        r /= r.norm();
        if (valueOf(r(0)) < 0)
        {
            r = -r;
        }
        const T s2 = r.template tail<3>().squaredNorm();
        T factor;  // theta / s with s = sin(theta / 2)
        if (valueOf(s2) < Tolerance<T>::seriesAngle() * Tolerance<T>::seriesAngle())
        {
            factor = T(2) * (T(1) + s2 / T(6) + T(3) * s2 * s2 / T(40) + T(5) * s2 * s2 * s2 / T(112));
        }
        else
        {
            const T s = sqrt(s2);
            factor = T(2) * atan2(s, r(0)) / s;
        }
        return Generator(-factor * r(1), -factor * r(2), -factor * r(3));
    }

    template <class T>
    T Rotor<T>::angle() const
    {
        using std::abs;
        using std::atan2;
        const auto &r = this->vector();
        return T(2) * atan2(r.template tail<3>().norm(), abs(r(0)));
    }

    template <class T>
    Eigen::Quaternion<T> Rotor<T>::quaternion() const
    {
        const auto &r = this->vector();
        return Eigen::Quaternion<T>(r(0), -r(3), r(2), -r(1));
    }

    template <class T>
    Eigen::Matrix<T, 3, 3> Rotor<T>::toRotationMatrix() const
    {
        return quaternion().toRotationMatrix();
    }

}  // namespace gafro
