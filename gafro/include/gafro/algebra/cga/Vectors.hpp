// Euclidean, direction and tangent vectors.
#pragma once

#include <Eigen/Core>
#include <gafro/algebra/Algebra.hpp>

namespace gafro
{
    /// A Euclidean vector x e1 + y e2 + z e3.
    template <class T>
    class Vector : public Multivector<T, blades::e1, blades::e2, blades::e3>
    {
      public:
        using Base = Multivector<T, blades::e1, blades::e2, blades::e3>;
        using Base::Base;
        /// From the Multivector of the same blades (inherited constructors do not cover it).
        Vector(const Base &other) : Base(other)
        {}

        Vector() = default;
        Vector(const T &x, const T &y, const T &z);
        explicit Vector(const Eigen::Matrix<T, 3, 1> &v);

        [[nodiscard]] Eigen::Matrix<T, 3, 1> toEigen() const;
    };

    /// A direction (free vector) x ^ ei = x e1i + y e2i + z e3i: a vector with no position, invariant
    /// under translation.
    template <class T>
    class DirectionVector : public Multivector<T, blades::e1i, blades::e2i, blades::e3i>
    {
      public:
        using Base = Multivector<T, blades::e1i, blades::e2i, blades::e3i>;
        using Base::Base;
        /// From the Multivector of the same blades (inherited constructors do not cover it).
        DirectionVector(const Base &other) : Base(other)
        {}

        DirectionVector() = default;
        DirectionVector(const T &x, const T &y, const T &z);
        explicit DirectionVector(const Eigen::Matrix<T, 3, 1> &v);

        [[nodiscard]] Eigen::Matrix<T, 3, 1> toEigen() const;
    };

    /// A tangent vector at the origin e0 ^ x = x e01 + y e02 + z e03.
    template <class T>
    class TangentVector : public Multivector<T, blades::e01, blades::e02, blades::e03>
    {
      public:
        using Base = Multivector<T, blades::e01, blades::e02, blades::e03>;
        using Base::Base;
        /// From the Multivector of the same blades (inherited constructors do not cover it).
        TangentVector(const Base &other) : Base(other)
        {}

        TangentVector() = default;
        TangentVector(const T &x, const T &y, const T &z);
        explicit TangentVector(const Eigen::Matrix<T, 3, 1> &v);

        [[nodiscard]] Eigen::Matrix<T, 3, 1> toEigen() const;
    };

}  // namespace gafro
