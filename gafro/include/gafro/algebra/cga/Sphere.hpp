// Spheres P1 ^ P2 ^ P3 ^ P4.
#pragma once

#include <gafro/algebra/cga/Point.hpp>

namespace gafro
{
    /// The sphere through four points, S = P1 ^ P2 ^ P3 ^ P4. Its dual S* is proportional to
    /// C - 0.5 r^2 ei for the centre C (a conformal point) and the radius r.
    template <class T>
    class Sphere : public Multivector<T, blades::e0123, blades::e012i, blades::e013i, blades::e023i, blades::e123i>
    {
      public:
        using Base = Multivector<T, blades::e0123, blades::e012i, blades::e013i, blades::e023i, blades::e123i>;
        using Base::Base;
        /// From the Multivector of the same blades (inherited constructors do not cover it).
        Sphere(const Base &other) : Base(other)
        {}

        Sphere() = default;
        Sphere(const Point<T> &p1, const Point<T> &p2, const Point<T> &p3, const Point<T> &p4);

        /// The sphere of a centre and a radius, S = (C - 0.5 r^2 ei) I for the unit-weight centre C.
        Sphere(const Point<T> &center, const T &radius);

        /// The sphere of centre `center` and squared radius `squared_radius`: negative for an imaginary
        /// sphere, which Sphere(center, radius) cannot express.
        [[nodiscard]] static Sphere fromCenterAndSquaredRadius(const Eigen::Matrix<T, 3, 1> &center, const T &squared_radius);

        /// The dual sphere S* (a grade-1 element).
        [[nodiscard]] Point<T> getDual() const;

        /// Throws std::domain_error when the sphere is flat (four coplanar points: a plane).
        [[nodiscard]] Eigen::Matrix<T, 3, 1> getCenter() const;

        /// Signed squared radius (negative for an imaginary sphere).
        [[nodiscard]] T getSquaredRadius() const;

        /// Throws std::domain_error for a flat or imaginary sphere.
        [[nodiscard]] T getRadius() const;
    };

}  // namespace gafro
