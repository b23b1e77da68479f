#pragma once

#include <gafro/algebra/cga/Plane.hpp>

namespace gafro
{
    template <class T>
    Plane<T>::Plane(const Point<T> &p1, const Point<T> &p2, const Point<T> &p3)
      : Base(p1 ^ p2 ^ p3 ^ Multivector<T, blades::ei>(Eigen::Matrix<T, 1, 1>(T(1))))
    {}

    template <class T>
    Plane<T> Plane<T>::fromNormalAndDistance(const Eigen::Matrix<T, 3, 1> &normal, const T &distance)
    {
        // E = E* I since E* = E I^-1, and E* = -(n + delta ei).
        const Point<T> dual(typename Point<T>::Parameters(T(0), normal.x(), normal.y(), normal.z(), distance));
        const Multivector<T, blades::e0123i> pseudoscalar(Eigen::Matrix<T, 1, 1>(T(-1)));
        return Plane(selectBlades<Base::blade_mask>(dual * pseudoscalar));
    }

    template <class T>
    Point<T> Plane<T>::getDual() const
    {
        return Point<T>(selectGrade<1>(this->dual()));
    }

    template <class T>
    Eigen::Matrix<T, 3, 1> Plane<T>::getNormal() const
    {
        const Point<T> d = getDual();
        const Eigen::Matrix<T, 3, 1> n = d.vector().template segment<3>(1);
        const T length = n.norm();
        detail::requireWeight(length, this->maxAbsCoefficient(), "Plane::getNormal");
        return -n / length;
    }

    template <class T>
    T Plane<T>::getDistance() const
    {
        const Point<T> d = getDual();
        const T length = d.vector().template segment<3>(1).norm();
        detail::requireWeight(length, this->maxAbsCoefficient(), "Plane::getDistance");
        return -d.template get<blades::ei>() / length;
    }

}  // namespace gafro
