// Planes P1 ^ P2 ^ P3 ^ ei.
#pragma once

#include <gafro/algebra/cga/Point.hpp>

namespace gafro
{
    /// The plane through three points, E = P1 ^ P2 ^ P3 ^ ei. Its dual is E* = -w (n + delta ei) with
    /// w > 0, the unit normal n along (x2 - x1) x (x3 - x1) and the distance delta from the origin: the
    /// plane is {x : n.x = delta}.
    template <class T>
    class Plane : public Multivector<T, blades::e012i, blades::e013i, blades::e023i, blades::e123i>
    {
      public:
        using Base = Multivector<T, blades::e012i, blades::e013i, blades::e023i, blades::e123i>;
        using Base::Base;
        /// From the Multivector of the same blades (inherited constructors do not cover it).
        Plane(const Base &other) : Base(other)
        {}

        Plane() = default;
        Plane(const Point<T> &p1, const Point<T> &p2, const Point<T> &p3);

        /// The plane {x : n.x = distance} for a unit normal n.
        [[nodiscard]] static Plane fromNormalAndDistance(const Eigen::Matrix<T, 3, 1> &normal, const T &distance);

        /// The dual E* = -w (n + delta ei) (a grade-1 element with the blades of a point).
        [[nodiscard]] Point<T> getDual() const;

        /// Unit normal, along (x2 - x1) x (x3 - x1) for the plane through x1, x2, x3. Throws
        /// std::domain_error for a degenerate plane (collinear points).
        [[nodiscard]] Eigen::Matrix<T, 3, 1> getNormal() const;

        /// Signed distance from the origin along the normal.
        [[nodiscard]] T getDistance() const;
    };

}  // namespace gafro
