#pragma once

#include <algorithm>
#include <cmath>
#include <gafro/algebra/Expressions.hpp>
#include <gafro/algebra/Multivector.hpp>
#include <ostream>
#include <sstream>
#include <stdexcept>

namespace gafro
{
    template <class T, int... blades>
    Multivector<T, blades...>::Multivector() : data_(Parameters::Zero())
    {}

    template <class T, int... blades>
    auto Multivector<T, blades...>::vector() const -> const Parameters &
    {
        return data_;
    }

    template <class T, int... blades>
    auto Multivector<T, blades...>::vector() -> Parameters &
    {
        return data_;
    }

    template <class T, int... blades>
    auto Multivector<T, blades...>::reverse() const -> Multivector
    {
        return Multivector(gafro::reverse(*this));
    }

    namespace detail
    {
        /// Solves A x = b by Gaussian elimination with partial pivoting; false when a pivot is (relatively) zero.
        /// Written out although Eigen's PartialPivLU with the same pivot test measured faster on the inverse's 32 x 32
        /// systems (gafro/benchmark/linear_solve_benchmark.cpp: 4.4 vs 5.8 us): instantiated in every unit that inverts
        /// a multivector, Eigen's LU added 45 s to the test build on two cores, and the inverse is no hot path.
        template <class T, int n>
        bool solveLinear(Eigen::Matrix<T, n, n> a, Eigen::Matrix<T, n, 1> &x, typename ScalarTraits<T>::Real relative_tolerance)
        {
            using std::abs;
            using Real = typename ScalarTraits<T>::Real;
            Real scale = 0;
            for (int i = 0; i < n; ++i)
            {
                for (int j = 0; j < n; ++j)
                {
                    scale = std::max(scale, Real(abs(valueOf(a(i, j)))));
                }
            }
            if (scale == Real(0))
            {
                return false;
            }
            for (int k = 0; k < n; ++k)
            {
                int pivot = k;
                for (int i = k + 1; i < n; ++i)
                {
                    if (abs(valueOf(a(i, k))) > abs(valueOf(a(pivot, k))))
                    {
                        pivot = i;
                    }
                }
                if (abs(valueOf(a(pivot, k))) <= relative_tolerance * scale)
                {
                    return false;
                }
                a.row(k).swap(a.row(pivot));
                std::swap(x(k), x(pivot));
                for (int i = k + 1; i < n; ++i)
                {
                    const T f = a(i, k) / a(k, k);
                    for (int j = k; j < n; ++j)
                    {
                        a(i, j) -= f * a(k, j);
                    }
                    x(i) -= f * x(k);
                }
            }
            for (int k = n - 1; k >= 0; --k)
            {
                T s = x(k);
                for (int j = k + 1; j < n; ++j)
                {
                    s -= a(k, j) * x(j);
                }
                x(k) = s / a(k, k);
            }
            return true;
        }

        template <class T, int... blades>
        std::string describe(const Multivector<T, blades...> &x)
        {
            std::ostringstream s;
            s << x;
            return s.str();
        }
    }  // namespace detail

    template <class T, int... blades>
    auto Multivector<T, blades...>::inverse() const -> Multivector
    {
        using std::abs;
        using Real = typename ScalarTraits<T>::Real;
        const Real magnitude = maxAbsCoefficient();
        if (magnitude == Real(0))
        {
            throw std::domain_error("Multivector::inverse: the zero multivector has no inverse");
        }

        // Fast path: X ~X is a scalar s != 0, so X^-1 = ~X / s.
        const Multivector rev = reverse();
        const auto n = (*this * rev).evaluate();
        const T s = n.template value<blades::scalar>();
        const Real tolerance = Tolerance<T>::roundoff() * magnitude * magnitude;
        bool scalar_only = true;
        for (int k = 0; k < n.size; ++k)
        {
            if (n.bladeList()[k] != blades::scalar && abs(valueOf(n.vector().coeff(k))) > tolerance)
            {
                scalar_only = false;
            }
        }
        if (scalar_only)
        {
            if (abs(valueOf(s)) <= tolerance)
            {
                throw std::domain_error("Multivector::inverse: X ~X = 0, so " + detail::describe(*this) +
                                        " has no inverse (a null vector, such as a point, or a degenerate blade)");
            }
            return Multivector(rev * (T(1) / s));
        }

        // General multivector: solve X Y = 1 over all 32 blades.
        constexpr int N = blades::count;
        Eigen::Matrix<T, N, N> left = Eigen::Matrix<T, N, N>::Zero();
        const auto &table = detail::product_table<detail::ProductKind::geometric>;
        constexpr std::array<int, size> own = bladeList();
        for (int i = 0; i < size; ++i)
        {
            for (int j = 0; j < N; ++j)
            {
                const detail::BladeProduct &p = table(own[i], j);
                for (int k = 0; k < p.size; ++k)
                {
                    left(p.blade[k], j) += T(p.coefficient[k]) * data_.coeff(i);
                }
            }
        }
        Eigen::Matrix<T, N, 1> y = Eigen::Matrix<T, N, 1>::Zero();
        y(0) = T(1);
        if (!detail::solveLinear<T, N>(left, y, Tolerance<T>::roundoff()))
        {
            throw std::domain_error("Multivector::inverse: " + detail::describe(*this) + " is not invertible");
        }
        Real largest = 0;
        for (int j = 0; j < N; ++j)
        {
            largest = std::max(largest, Real(abs(valueOf(y(j)))));
        }
        Multivector result;
        for (int j = 0; j < N; ++j)
        {
            if (has(j))
            {
                result.data_.coeffRef(std::popcount(blade_mask & ((1u << j) - 1u))) = y(j);
            }
            else if (abs(valueOf(y(j))) > Tolerance<T>::degenerate() * largest)
            {
                throw std::domain_error("Multivector::inverse: the inverse of " + detail::describe(*this) + " has the blade " +
                                        bladeName(j) + ", which this type does not store; convert to a type with all 32 blades first");
            }
        }
        return result;
    }

    template <class T, int... blades>
    auto Multivector<T, blades...>::dual() const
    {
        static_assert(detail::geometric_table.entries[31 * 32 + 31].coefficient[0] == -1.0, "I^2 = -1 in CGA");
        const Multivector<T, blades::e0123i> pseudoscalar_inverse(Eigen::Matrix<T, 1, 1>(T(-1)));
        return (*this * pseudoscalar_inverse).evaluate();
    }

    template <class T, int... blades>
    template <int g>
    auto Multivector<T, blades...>::grade() const
    {
        return MultivectorFromMask<T, blade_mask & gradeMask(g)>(selectGrade<g>(*this));
    }

    template <class T, int... blades>
    T Multivector<T, blades...>::squaredNorm() const
    {
        return (*this * gafro::reverse(*this)).template value<blades::scalar>();
    }

    template <class T, int... blades>
    T Multivector<T, blades...>::norm() const
    {
        using std::abs;
        using std::sqrt;
        return sqrt(abs(squaredNorm()));
    }

    template <class T, int... blades>
    auto Multivector<T, blades...>::normalized() const -> Multivector
    {
        using std::abs;
        const T n = norm();
        const auto magnitude = maxAbsCoefficient();
        if (!(valueOf(n) > Tolerance<T>::degenerate() * magnitude))
        {
            throw std::domain_error("Multivector::normalized: |<X ~X>_0| is zero for " + detail::describe(*this) +
                                    " (null multivectors such as points have no such norm)");
        }
        return Multivector(data_ / n);
    }

    template <class T, int... blades>
    auto Multivector<T, blades...>::maxAbsCoefficient() const -> typename ScalarTraits<T>::Real
    {
        using std::abs;
        typename ScalarTraits<T>::Real m = 0;
        for (int k = 0; k < size; ++k)
        {
            m = std::max(m, static_cast<typename ScalarTraits<T>::Real>(abs(valueOf(data_.coeff(k)))));
        }
        return m;
    }

    template <class T, int... blades>
    auto Multivector<T, blades...>::operator*=(const T &scalar) -> Multivector &
    {
        data_ *= scalar;
        return *this;
    }

    template <class T, int... blades>
    auto Multivector<T, blades...>::operator/=(const T &scalar) -> Multivector &
    {
        data_ /= scalar;
        return *this;
    }

    template <class T, int... blades>
    std::ostream &operator<<(std::ostream &stream, const Multivector<T, blades...> &multivector)
    {
        bool first = true;
        constexpr auto list = Multivector<T, blades...>::bladeList();
        for (int k = 0; k < Multivector<T, blades...>::size; ++k)
        {
            const auto c = valueOf(multivector.vector().coeff(k));
            if (c == 0)
            {
                continue;
            }
            if (!first)
            {
                stream << (c < 0 ? " - " : " + ");
            }
            else if (c < 0)
            {
                stream << "-";
            }
            stream << std::abs(c);
            if (list[k] != blades::scalar)
            {
                stream << " " << bladeName(list[k]);
            }
            first = false;
        }
        if (first)
        {
            stream << "0";
        }
        return stream;
    }

    /// Prints any expression by evaluating it.
    template <MultivectorExpression E>
        requires(!std::is_base_of_v<detail::MultivectorTag, std::remove_cvref_t<E>>)
    std::ostream &operator<<(std::ostream &stream, const E &expression)
    {
        return stream << expression.evaluate();
    }

}  // namespace gafro
