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
    Circle<T> Circle<T>::fromCenterNormalAndSquaredRadius(const Eigen::Matrix<T, 3, 1> &center, const Eigen::Matrix<T, 3, 1> &normal,
                                                          const T &squared_radius)
    {
        const T length = normal.norm();
        detail::requireWeight(length, typename ScalarTraits<T>::Real(1), "Circle::fromCenterNormalAndSquaredRadius");
        const Eigen::Matrix<T, 3, 1> n = normal / length;
        const Multivector<T, blades::ei> ei(Eigen::Matrix<T, 1, 1>(T(1)));
        // The dual sphere and dual plane; the circle is the undual of their outer product, with the
        // pseudoscalar's sign that orients it by the right-hand rule about n.
        const Point<T> sphere = Point<T>(center) - T(0.5) * squared_radius * ei;
        const Point<T> plane(typename Point<T>::Parameters(T(0), n.x(), n.y(), n.z(), n.dot(center)));
        const Multivector<T, blades::e0123i> pseudoscalar(Eigen::Matrix<T, 1, 1>(T(-1)));
        return Circle(selectGrade<3>((sphere ^ plane) * pseudoscalar));
    }

    template <class T>
    Eigen::Matrix<T, 3, 1> Circle<T>::getNormal() const
    {
        return getPlane().getNormal();
    }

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
