#pragma once

#include <gafro/algebra/cga/Vectors.hpp>

namespace gafro
{
    template <class T>
    Vector<T>::Vector(const T &x, const T &y, const T &z) : Base(typename Base::Parameters(x, y, z))
    {}

    template <class T>
    Vector<T>::Vector(const Eigen::Matrix<T, 3, 1> &v) : Base(v)
    {}

    template <class T>
    Eigen::Matrix<T, 3, 1> Vector<T>::toEigen() const
    {
        return this->vector();
    }

    template <class T>
    DirectionVector<T>::DirectionVector(const T &x, const T &y, const T &z) : Base(typename Base::Parameters(x, y, z))
    {}

    template <class T>
    DirectionVector<T>::DirectionVector(const Eigen::Matrix<T, 3, 1> &v) : Base(v)
    {}

    template <class T>
    Eigen::Matrix<T, 3, 1> DirectionVector<T>::toEigen() const
    {
        return this->vector();
    }

    template <class T>
    TangentVector<T>::TangentVector(const T &x, const T &y, const T &z) : Base(typename Base::Parameters(x, y, z))
    {}

    template <class T>
    TangentVector<T>::TangentVector(const Eigen::Matrix<T, 3, 1> &v) : Base(v)
    {}

    template <class T>
    Eigen::Matrix<T, 3, 1> TangentVector<T>::toEigen() const
    {
        return this->vector();
    }

}  // namespace gafro
