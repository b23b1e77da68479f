#pragma once

#include <cmath>
#include <gafro/algebra/cga/Circle.hpp>
#include <stdexcept>

namespace gafro
{
    template <class T>
    Circle<T>::Circle(const Point<T> &p1, const Point<T> &p2, const Point<T> &p3) : Base(p1 ^ p2 ^ p3)
    {}

    template <class T>
    Eigen::Matrix<T, 3, 1> Circle<T>::getCenter() const
    {
        const Multivector<T, blades::ei> ei(Eigen::Matrix<T, 1, 1>(T(1)));
        const Point<T> center = selectGrade<1>(*this * ei * *this);
        return center.getEuclideanPoint();  // throws for a flat circle (weight zero)
    }

    template <class T>
    T Circle<T>::getSquaredRadius() const
    {
        const Multivector<T, blades::ei> ei(Eigen::Matrix<T, 1, 1>(T(1)));
        const auto carrier = leftContraction(ei, *this).evaluate();
        const T c2 = (carrier * carrier).template value<blades::scalar>();
        using std::abs;
        using std::sqrt;
        detail::requireWeight(T(sqrt(abs(c2))), carrier.maxAbsCoefficient(), "Circle::getSquaredRadius");
        return -(*this * *this).template value<blades::scalar>() / c2;
    }

    template <class T>
    T Circle<T>::getRadius() const
    {
        using std::sqrt;
        const T r2 = getSquaredRadius();
        if (valueOf(r2) < 0)
        {
            throw std::domain_error("Circle::getRadius: the circle is imaginary (negative squared radius)");
        }
        return sqrt(r2);
    }

    template <class T>
    Plane<T> Circle<T>::getPlane() const
    {
        const Multivector<T, blades::ei> ei(Eigen::Matrix<T, 1, 1>(T(1)));
        return Plane<T>(*this ^ ei);
    }

}  // namespace gafro
