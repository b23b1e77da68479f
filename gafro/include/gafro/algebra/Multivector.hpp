// A sparse multivector that stores exactly the blades it is declared with.
#pragma once

#include <Eigen/Core>
#include <array>
#include <gafro/algebra/Expression.hpp>
#include <gafro/algebra/Tolerance.hpp>
#include <iosfwd>

namespace gafro
{
    namespace detail
    {
        template <int... blades>
        constexpr bool strictlyAscending()
        {
            constexpr std::array<int, sizeof...(blades)> b = { blades... };
            for (std::size_t k = 1; k < b.size(); ++k)
            {
                if (b[k - 1] >= b[k])
                {
                    return false;
                }
            }
            return true;
        }
    }  // namespace detail

    /// Multivector<T, blades...> stores the coefficients of the listed blades, in that order, in an Eigen
    /// fixed-size vector. The blades must be listed in strictly ascending order of their index (their
    /// bitmask, see Blades.hpp), which makes every set of blades correspond to exactly one type.
    ///
    /// Any expression whose blades are a subset of the type's blades converts to it; other blades are zero.
    /// Reading or writing a blade the type does not have does not compile.
    template <class T, int... blades>
    class Multivector : public Expression<Multivector<T, blades...>>, public detail::MultivectorTag
    {
        static_assert((isBlade(blades) && ...), "Multivector: every blade index must lie in [0, 31] (see gafro::blades)");
        static_assert(detail::strictlyAscending<blades...>(),
                      "Multivector: blades must be listed in strictly ascending order of their index, each once "
                      "(for example Multivector<T, blades::e1, blades::e2>, not <T, blades::e2, blades::e1>)");

      public:
        using Vtype = T;
        static constexpr BladeMask blade_mask = (0u | ... | (1u << blades));
        static constexpr int size = sizeof...(blades);
        using Parameters = Eigen::Matrix<T, size, 1>;
        using Type = Multivector;

        static constexpr bool has(int blade)
        {
            return isBlade(blade) && ((blade_mask >> blade) & 1u);
        }

        /// The stored blades, in storage order.
        static constexpr std::array<int, size> bladeList()
        {
            return { blades... };
        }

        /// Storage index of a blade.
        template <int blade>
            requires(has(blade))
        static constexpr int index()
        {
            return std::popcount(blade_mask & ((1u << blade) - 1u));
        }

        /// The zero multivector.
        Multivector();

        /// From the coefficient vector (any Eigen expression of size `size`), in storage order.
        template <class D>
            requires(D::SizeAtCompileTime == size || D::SizeAtCompileTime == Eigen::Dynamic)
        explicit Multivector(const Eigen::MatrixBase<D> &parameters) : data_(parameters)
        {}

        /// From any expression whose blades are a subset of this type's blades. Always inlined, and so is a
        /// product kernel it calls (a chain of motor products keeps its operands in registers); the blade-wise
        /// evaluation of other expressions is left to the compiler's judgement.
        template <class E>
            requires BladesFitInto<E, blade_mask> && std::same_as<ScalarOf<E>, T>
        GAFRO_ALWAYS_INLINE Multivector(const E &expression)
        {
            decltype(auto) prepared = detail::prepare(expression);
            using Prepared = std::remove_cvref_t<decltype(prepared)>;
            if constexpr (requires { Prepared::has_kernel; })
            {
                if constexpr (Prepared::has_kernel && Prepared::blade_mask == blade_mask)
                {
                    prepared.evaluateKernel(data_.data());
                    return;
                }
            }
            evaluateBlades(prepared);
        }

        /// A pure scalar multivector from its value.
        explicit Multivector(const T &value)
            requires(blade_mask == 1u)
        {
            data_.coeffRef(0) = value;
        }

        template <int blade>
            requires(has(blade))
        const T &get() const
        {
            return data_.coeff(index<blade>());
        }

        template <int blade>
            requires(has(blade))
        void set(const T &value)
        {
            data_.coeffRef(index<blade>()) = value;
        }

        [[nodiscard]] const Parameters &vector() const;
        Parameters &vector();

        /// ~X: each blade of grade g multiplied by (-1)^(g(g-1)/2).
        [[nodiscard]] Multivector reverse() const;

        /// X^-1 with X * X^-1 = X^-1 * X = 1. Versors and blades (X ~X a scalar) take the fast path
        /// ~X / (X ~X); any other multivector is inverted by solving the linear system of its left
        /// multiplication. Throws std::domain_error when X is not invertible, or when its inverse has blades
        /// this type does not store.
        [[nodiscard]] Multivector inverse() const;

        /// X* = X I^-1 with the pseudoscalar I = e0123i (I^2 = -1, so I^-1 = -I).
        [[nodiscard]] auto dual() const;

        /// The part of grade g, as the Multivector type of the blades of that grade this type has.
        template <int g>
        [[nodiscard]] auto grade() const;

        /// <X ~X>_0, the scalar part of X times its reverse (it can be negative or zero in CGA).
        [[nodiscard]] T squaredNorm() const;

        /// sqrt(|<X ~X>_0|).
        [[nodiscard]] T norm() const;

        /// X / norm(); throws std::domain_error when the norm is (relatively) zero, as for points.
        [[nodiscard]] Multivector normalized() const;

        /// Largest absolute coefficient, as a real number.
        [[nodiscard]] typename ScalarTraits<T>::Real maxAbsCoefficient() const;

        template <class E>
            requires BladesFitInto<E, blade_mask>
        Multivector &operator+=(const E &other)
        {
            return *this = Multivector(*this + other);
        }

        template <class E>
            requires BladesFitInto<E, blade_mask>
        Multivector &operator-=(const E &other)
        {
            return *this = Multivector(*this - other);
        }

        Multivector &operator*=(const T &scalar);
        Multivector &operator/=(const T &scalar);

        auto prepared() const = delete;  // stored multivectors are read directly (see detail::prepare)

      private:
        template <class Prepared>
        void evaluateBlades(const Prepared &prepared)
        {
            ((data_.coeffRef(index<blades>()) = prepared.template value<blades>()), ...);
        }

        Parameters data_;
    };

    template <class T, int... blades>
    std::ostream &operator<<(std::ostream &stream, const Multivector<T, blades...> &multivector);


}  // namespace gafro
