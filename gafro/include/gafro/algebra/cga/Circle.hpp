// Circles P1 ^ P2 ^ P3.
#pragma once

#include <gafro/algebra/cga/Plane.hpp>
#include <gafro/algebra/cga/Point.hpp>

namespace gafro
{
    /// The circle through three points, C = P1 ^ P2 ^ P3. Its centre is C ei C (up to weight), its
    /// carrier plane C ^ ei and its squared radius -C^2 / (ei _| C)^2.
    template <class T>
    class Circle : public Multivector<T, blades::e012, blades::e013, blades::e023, blades::e123, blades::e01i, blades::e02i,
                                      blades::e12i, blades::e03i, blades::e13i, blades::e23i>
    {
      public:
        using Base = Multivector<T, blades::e012, blades::e013, blades::e023, blades::e123, blades::e01i, blades::e02i, blades::e12i,
                                 blades::e03i, blades::e13i, blades::e23i>;
        using Base::Base;
        /// From the Multivector of the same blades (inherited constructors do not cover it).
        Circle(const Base &other) : Base(other)
        {}

        Circle() = default;
        Circle(const Point<T> &p1, const Point<T> &p2, const Point<T> &p3);

        /// The circle of centre `center` in the plane through it with unit normal `normal` (normalised; not
        /// zero), oriented by the right-hand rule about the normal, of squared radius `squared_radius`:
        /// negative for an imaginary circle. It is the meet of the sphere and the plane.
        static Circle fromCenterNormalAndSquaredRadius(const Eigen::Matrix<T, 3, 1> &center, const Eigen::Matrix<T, 3, 1> &normal,
                                                       const T &squared_radius);

        /// Throws std::domain_error for a flat circle (collinear points: a line).
        [[nodiscard]] Eigen::Matrix<T, 3, 1> getCenter() const;

        /// Signed squared radius (negative for an imaginary circle).
        [[nodiscard]] T getSquaredRadius() const;

        /// Throws std::domain_error for a flat or imaginary circle.
        [[nodiscard]] T getRadius() const;

        /// The carrier plane C ^ ei.
        [[nodiscard]] Plane<T> getPlane() const;

        /// The unit normal of the circle's plane, its orientation: Circle(p1, p2, p3) has the normal of
        /// (p2 - p1) x (p3 - p1).
        [[nodiscard]] Eigen::Matrix<T, 3, 1> getNormal() const;
    };

}  // namespace gafro
