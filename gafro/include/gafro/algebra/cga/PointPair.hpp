// Point pairs P1 ^ P2.
#pragma once

#include <gafro/algebra/cga/Point.hpp>
#include <utility>

namespace gafro
{
    /// The point pair P1 ^ P2: a 0-sphere, the intersection of a line and a sphere.
    /// For a real pair (PP^2 > 0) the two points are (PP -+ sqrt(PP^2)) (ei _| PP).
    template <class T>
    class PointPair : public Multivector<T, blades::e01, blades::e02, blades::e12, blades::e03, blades::e13, blades::e23,
                                         blades::e0i, blades::e1i, blades::e2i, blades::e3i>
    {
      public:
        using Base = Multivector<T, blades::e01, blades::e02, blades::e12, blades::e03, blades::e13, blades::e23, blades::e0i,
                                 blades::e1i, blades::e2i, blades::e3i>;
        using Base::Base;
        /// From the Multivector of the same blades (inherited constructors do not cover it).
        PointPair(const Base &other) : Base(other)
        {}

        PointPair() = default;
        PointPair(const Point<T> &p1, const Point<T> &p2);

        /// The two points, each of weight one. For PP = P1 ^ P2 the first is P1. Throws std::domain_error
        /// for a degenerate pair (coincident points, a flat pair with a point at infinity) or an imaginary
        /// one (PP^2 < 0).
        [[nodiscard]] std::pair<Point<T>, Point<T>> getPoints() const;

        /// Midpoint of the two points.
        [[nodiscard]] Eigen::Matrix<T, 3, 1> getCenter() const;

        /// Signed squared radius PP^2 / (ei _| PP)^2: half the distance squared, negative when imaginary.
        [[nodiscard]] T getSquaredRadius() const;

        /// Half the distance of the two points; throws std::domain_error for an imaginary pair.
        [[nodiscard]] T getRadius() const;
    };

}  // namespace gafro
