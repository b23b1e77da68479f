// Conformal points.
#pragma once

#include <Eigen/Core>
#include <gafro/algebra/Algebra.hpp>

namespace gafro
{
    /// The conformal point of x: P = e0 + x + 0.5 |x|^2 ei. A multiple w P has weight w (its e0
    /// coefficient) and represents the same point. P.P = 0, and -2 P.Q is the squared distance of two
    /// points of weight one.
    ///
    /// The type stores any grade-1 element of the algebra (a dual sphere or dual plane has the same
    /// blades), so the accessors check the weight and throw std::domain_error for a point at infinity.
    template <class T>
    class Point : public Multivector<T, blades::e0, blades::e1, blades::e2, blades::e3, blades::ei>
    {
      public:
        using Base = Multivector<T, blades::e0, blades::e1, blades::e2, blades::e3, blades::ei>;
        using Base::Base;
        /// From the Multivector of the same blades (inherited constructors do not cover it).
        Point(const Base &other) : Base(other)
        {}

        /// The origin e0.
        Point();
        Point(const T &x, const T &y, const T &z);
        explicit Point(const Eigen::Matrix<T, 3, 1> &position);

        /// The e0 coefficient.
        [[nodiscard]] const T &weight() const;

        /// The Euclidean position x = (e1, e2, e3 coefficients) / weight.
        [[nodiscard]] Eigen::Matrix<T, 3, 1> getEuclideanPoint() const;

        /// The same point with weight one (the point divided by its weight). Multivector::normalized, which
        /// divides by the reverse norm, throws for points: their reverse norm is zero.
        [[nodiscard]] Point withUnitWeight() const;

        /// Largest of |e0|, |e1|, |e2|, |e3|: the weight is degenerate when small against these (a flat or
        /// infinite point), not against the ei coefficient, which grows with the squared distance.
        [[nodiscard]] typename ScalarTraits<T>::Real euclideanScale() const;
    };

    namespace detail
    {
        /// Throws std::domain_error naming `what` when |weight| is (relatively to `scale`) zero.
        template <class Real>
        void requireNonDegenerate(Real magnitude, Real scale, Real tolerance, const char *what);

        template <class T>
        void requireWeight(const T &weight, typename ScalarTraits<T>::Real scale, const char *what);
    }

}  // namespace gafro
