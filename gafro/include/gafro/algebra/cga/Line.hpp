// Lines P1 ^ P2 ^ ei.
#pragma once

#include <Eigen/Geometry>
#include <gafro/algebra/cga/Point.hpp>

namespace gafro
{
    /// The line through two points, L = P1 ^ P2 ^ ei. With x1, x2 the Euclidean points and d = x2 - x1,
    /// L = e0 ^ d ^ ei + (x1 ^ x2) ^ ei: the e0?i blades hold the direction, the e??i blades the moment.
    template <class T>
    class Line : public Multivector<T, blades::e01i, blades::e02i, blades::e12i, blades::e03i, blades::e13i, blades::e23i>
    {
      public:
        using Base = Multivector<T, blades::e01i, blades::e02i, blades::e12i, blades::e03i, blades::e13i, blades::e23i>;
        using Base::Base;
        /// From the Multivector of the same blades (inherited constructors do not cover it).
        Line(const Base &other) : Base(other)
        {}

        Line() = default;
        Line(const Point<T> &p1, const Point<T> &p2);

        /// The line through `point` with the orientation of `direction` (normalised; it must not be
        /// zero), with unit weight: getDirection() is the unit direction, getMoment() is point x direction.
        [[nodiscard]] static Line fromPointAndDirection(const Eigen::Matrix<T, 3, 1> &point, const Eigen::Matrix<T, 3, 1> &direction);

        /// Unit direction, from the first point towards the second. Throws std::domain_error for a
        /// degenerate line (coincident points).
        [[nodiscard]] Eigen::Matrix<T, 3, 1> getDirection() const;

        /// Moment of the unit-direction line, a x d for any point a on it (Pluecker coordinates).
        [[nodiscard]] Eigen::Matrix<T, 3, 1> getMoment() const;

        /// The point of the line closest to the origin, d x m.
        [[nodiscard]] Eigen::Matrix<T, 3, 1> getClosestPointToOrigin() const;
    };

}  // namespace gafro
