#pragma once

#include <cmath>
#include <gafro/algebra/cga/Sphere.hpp>
#include <stdexcept>

namespace gafro
{
    template <class T>
    Sphere<T>::Sphere(const Point<T> &p1, const Point<T> &p2, const Point<T> &p3, const Point<T> &p4) : Base(p1 ^ p2 ^ p3 ^ p4)
    {}

    template <class T>
    Sphere<T>::Sphere(const Point<T> &center, const T &radius)
    {
        const Point<T> c = center.withUnitWeight();
        const Multivector<T, blades::ei> ei(Eigen::Matrix<T, 1, 1>(T(1)));
        const Point<T> dual = c - T(0.5) * radius * radius * ei;
        const Multivector<T, blades::e0123i> pseudoscalar(Eigen::Matrix<T, 1, 1>(T(1)));
        *this = Sphere(selectGrade<4>(dual * pseudoscalar));
    }

    template <class T>
    Sphere<T> Sphere<T>::fromCenterAndSquaredRadius(const Eigen::Matrix<T, 3, 1> &center, const T &squared_radius)
    {
        const Multivector<T, blades::ei> ei(Eigen::Matrix<T, 1, 1>(T(1)));
        const Point<T> dual = Point<T>(center) - T(0.5) * squared_radius * ei;
        const Multivector<T, blades::e0123i> pseudoscalar(Eigen::Matrix<T, 1, 1>(T(1)));
        return Sphere(selectGrade<4>(dual * pseudoscalar));
    }

    template <class T>
    Point<T> Sphere<T>::getDual() const
    {
        return Point<T>(selectGrade<1>(this->dual()));
    }

    template <class T>
    Eigen::Matrix<T, 3, 1> Sphere<T>::getCenter() const
    {
        return getDual().getEuclideanPoint();  // throws for a flat sphere (a plane: weight zero)
    }

    template <class T>
    T Sphere<T>::getSquaredRadius() const
    {
        const Point<T> d = getDual();
        detail::requireWeight(d.weight(), d.euclideanScale(), "Sphere::getSquaredRadius");
        // For d = w (C - 0.5 r^2 ei): d.d = w^2 r^2 and d.ei = -w.
        return (d | d).template value<blades::scalar>() / (d.weight() * d.weight());
    }

    template <class T>
    T Sphere<T>::getRadius() const
    {
        using std::sqrt;
        const T r2 = getSquaredRadius();
        if (valueOf(r2) < 0)
        {
            throw std::domain_error("Sphere::getRadius: the sphere is imaginary (negative squared radius)");
        }
        return sqrt(r2);
    }

}  // namespace gafro
