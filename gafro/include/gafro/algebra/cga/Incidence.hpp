// Incidence: meets, intersections, projections, reflections and distances of primitives.
#pragma once

#include <gafro/algebra/cga/Circle.hpp>
#include <gafro/algebra/cga/Line.hpp>
#include <gafro/algebra/cga/Plane.hpp>
#include <gafro/algebra/cga/Point.hpp>
#include <gafro/algebra/cga/PointPair.hpp>
#include <gafro/algebra/cga/Sphere.hpp>
#include <optional>

namespace gafro
{
    /// X = X* I, the inverse of Multivector::dual.
    template <MultivectorExpression E>
    auto undual(const E &x);

    /// The meet (intersection) of two blades A and B in their outer (direct) representation:
    /// (A* ^ B*) undualised. Its grade is grade(A) + grade(B) - 5; it is zero or "at infinity" when
    /// the two do not meet.
    template <MultivectorExpression A, MultivectorExpression B>
    auto meet(const A &a, const B &b);

    /// The intersection point of a line and a plane; empty when they are parallel (or the line lies in
    /// the plane).
    template <class T>
    std::optional<Point<T>> intersect(const Line<T> &line, const Plane<T> &plane);

    /// The intersection line of two planes; empty when they are parallel.
    template <class T>
    std::optional<Line<T>> intersect(const Plane<T> &a, const Plane<T> &b);

    /// The intersection circle of two spheres; empty when they do not meet in a real circle.
    template <class T>
    std::optional<Circle<T>> intersect(const Sphere<T> &a, const Sphere<T> &b);

    /// The two intersection points of a line and a sphere; empty when the line misses the sphere.
    template <class T>
    std::optional<PointPair<T>> intersect(const Line<T> &line, const Sphere<T> &sphere);

    /// Reflection of a single-grade object of grade k in a plane: (-1)^k p X p^-1 for the dual plane p.
    template <class T, class X>
    X reflect(const Plane<T> &plane, const X &object);

    /// Orthogonal projection of a point onto a plane, a line, or a sphere (the closest point of it;
    /// for a sphere, throws std::domain_error when the point is its centre).
    template <class T>
    Point<T> project(const Point<T> &point, const Plane<T> &plane);
    template <class T>
    Point<T> project(const Point<T> &point, const Line<T> &line);
    template <class T>
    Point<T> project(const Point<T> &point, const Sphere<T> &sphere);

    /// Euclidean distance of two points, sqrt(-2 P.Q / (w_P w_Q)).
    template <class T>
    T distance(const Point<T> &a, const Point<T> &b);

    /// Signed distance of a point from a plane, positive on the side the normal points to.
    template <class T>
    T distance(const Point<T> &point, const Plane<T> &plane);

    /// Distance of a point from a line.
    template <class T>
    T distance(const Point<T> &point, const Line<T> &line);

    /// Signed distance of a point from a sphere's surface, negative inside.
    template <class T>
    T distance(const Point<T> &point, const Sphere<T> &sphere);

}  // namespace gafro
