#pragma once

#include <cmath>
#include <gafro/algebra/cga/Incidence.hpp>
#include <stdexcept>

namespace gafro
{
    namespace detail
    {
        template <class T>
        typename ScalarTraits<T>::Real directionScale(const Line<T> &line)
        {
            using std::sqrt;
            const T d2 = line.template get<blades::e01i>() * line.template get<blades::e01i>() +
                         line.template get<blades::e02i>() * line.template get<blades::e02i>() +
                         line.template get<blades::e03i>() * line.template get<blades::e03i>();
            return sqrt(valueOf(d2));
        }

        template <class T>
        typename ScalarTraits<T>::Real normalScale(const Plane<T> &plane)
        {
            using std::sqrt;
            const T n2 = plane.template get<blades::e012i>() * plane.template get<blades::e012i>() +
                         plane.template get<blades::e013i>() * plane.template get<blades::e013i>() +
                         plane.template get<blades::e023i>() * plane.template get<blades::e023i>();
            return sqrt(valueOf(n2));
        }
    }  // namespace detail

    template <MultivectorExpression E>
    auto undual(const E &x)
    {
        const Multivector<ScalarOf<E>, blades::e0123i> pseudoscalar(Eigen::Matrix<ScalarOf<E>, 1, 1>(ScalarOf<E>(1)));
        return (x * pseudoscalar).evaluate();
    }

    template <MultivectorExpression A, MultivectorExpression B>
    auto meet(const A &a, const B &b)
    {
        return undual(a.evaluate().dual() ^ b.evaluate().dual());
    }

    template <class T>
    std::optional<Point<T>> intersect(const Line<T> &line, const Plane<T> &plane)
    {
        using std::abs;
        const auto flat = meet(line, plane);  // w (e0 + x) ^ ei
        const T w = flat.template value<blades::e0i>();
        // Parallel when the weight d.n is small against |d| |n| (the direction and normal blades, which do
        // not grow with the distance from the origin as the moment and offset blades do).
        if (!(abs(valueOf(w)) > Tolerance<T>::degenerate() * detail::directionScale(line) * detail::normalScale(plane)))
        {
            return std::nullopt;
        }
        return Point<T>(Eigen::Matrix<T, 3, 1>(flat.template value<blades::e1i>() / w, flat.template value<blades::e2i>() / w,
                                               flat.template value<blades::e3i>() / w));
    }

    template <class T>
    std::optional<Line<T>> intersect(const Plane<T> &a, const Plane<T> &b)
    {
        const Line<T> line = selectBlades<Line<T>::blade_mask>(meet(a, b));
        const Eigen::Matrix<T, 3, 1> d(line.template get<blades::e01i>(), line.template get<blades::e02i>(), line.template get<blades::e03i>());
        if (!(valueOf(T(d.norm())) > Tolerance<T>::degenerate() * detail::normalScale(a) * detail::normalScale(b)))
        {
            return std::nullopt;
        }
        return line;
    }

    template <class T>
    std::optional<Circle<T>> intersect(const Sphere<T> &a, const Sphere<T> &b)
    {
        const Circle<T> circle = selectBlades<Circle<T>::blade_mask>(meet(a, b));
        try
        {
            if (valueOf(circle.getSquaredRadius()) < 0)
            {
                return std::nullopt;
            }
            (void)circle.getCenter();
        }
        catch (const std::domain_error &)
        {
            return std::nullopt;  // concentric spheres: no finite circle
        }
        return circle;
    }

    template <class T>
    std::optional<PointPair<T>> intersect(const Line<T> &line, const Sphere<T> &sphere)
    {
        const PointPair<T> pair = selectBlades<PointPair<T>::blade_mask>(meet(line, sphere));
        const T square = (pair * pair).template value<blades::scalar>();
        if (!(valueOf(square) > Tolerance<T>::roundoff() * pair.maxAbsCoefficient() * pair.maxAbsCoefficient()))
        {
            return std::nullopt;
        }
        return pair;
    }

    template <class T, class X>
    X reflect(const Plane<T> &plane, const X &object)
    {
        constexpr int g = grade(detail::nthBlade(X::blade_mask, 0));
        static_assert((X::blade_mask & ~gradeMask(g)) == 0u, "reflect: the object must have a single grade");
        const Point<T> p = plane.getDual();
        const T p2 = (p | p).template value<blades::scalar>();
        const T sign = (g % 2 == 0) ? T(1) : T(-1);
        return X(selectBlades<X::blade_mask>(p * object * p) * (sign / p2));
    }

    template <class T>
    Point<T> project(const Point<T> &point, const Plane<T> &plane)
    {
        const Point<T> mirrored = reflect(plane, point);
        return Point<T>(Eigen::Matrix<T, 3, 1>(T(0.5) * (point.getEuclideanPoint() + mirrored.getEuclideanPoint())));
    }

    template <class T>
    Point<T> project(const Point<T> &point, const Line<T> &line)
    {
        const Eigen::Matrix<T, 3, 1> d = line.getDirection();
        const Eigen::Matrix<T, 3, 1> a = line.getClosestPointToOrigin();
        const Eigen::Matrix<T, 3, 1> x = point.getEuclideanPoint();
        return Point<T>(Eigen::Matrix<T, 3, 1>(a + d * d.dot(x - a)));
    }

    template <class T>
    Point<T> project(const Point<T> &point, const Sphere<T> &sphere)
    {
        const Eigen::Matrix<T, 3, 1> c = sphere.getCenter();
        const Eigen::Matrix<T, 3, 1> offset = point.getEuclideanPoint() - c;
        const T n = offset.norm();
        detail::requireWeight(n, valueOf(T(sphere.getRadius() + T(1))), "project(Point, Sphere)");
        return Point<T>(Eigen::Matrix<T, 3, 1>(c + offset * (sphere.getRadius() / n)));
    }

    template <class T>
    T distance(const Point<T> &a, const Point<T> &b)
    {
        using std::abs;
        using std::sqrt;
        const T ab = (a | b).template value<blades::scalar>();
        detail::requireWeight(a.weight(), a.euclideanScale(), "distance(Point, Point)");
        detail::requireWeight(b.weight(), b.euclideanScale(), "distance(Point, Point)");
        return sqrt(abs(T(-2) * ab / (a.weight() * b.weight())));
    }

    template <class T>
    T distance(const Point<T> &point, const Plane<T> &plane)
    {
        return plane.getNormal().dot(point.getEuclideanPoint()) - plane.getDistance();
    }

    template <class T>
    T distance(const Point<T> &point, const Line<T> &line)
    {
        return (point.getEuclideanPoint() - project(point, line).getEuclideanPoint()).norm();
    }

    template <class T>
    T distance(const Point<T> &point, const Sphere<T> &sphere)
    {
        return (point.getEuclideanPoint() - sphere.getCenter()).norm() - sphere.getRadius();
    }

}  // namespace gafro
