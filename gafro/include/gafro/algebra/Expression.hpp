// The expression base class and the compile-time machinery shared by all expressions.
//
// Every expression E (a stored Multivector included) provides
//   E::Vtype                 the scalar type,
//   E::blade_mask            the set of blades its value can have (one bit per blade index),
//   E::template get<blade>() the value of one blade, computing that blade only.
// Expressions are lazy. Assigning one to a Multivector evaluates each stored blade once; operands of a
// product that are themselves products are first evaluated into a temporary (see detail::Evaluated),
// so a shared sub-product is computed once and not once per output blade.
#pragma once

#include <bit>
#include <concepts>
#include <gafro/algebra/Blades.hpp>
#include <type_traits>
#include <utility>

/// Forces inlining of small kernels whose results otherwise make a round trip through memory (a returned
/// multivector written with scalar stores and read back with vector loads stalls store forwarding).
#if defined(__GNUC__)
#define GAFRO_ALWAYS_INLINE __attribute__((always_inline)) inline
#else
#define GAFRO_ALWAYS_INLINE inline
#endif

namespace gafro
{
    template <class T, int... blades>
    class Multivector;

    namespace detail
    {
        struct ExpressionTag
        {};

        struct MultivectorTag
        {};

        /// Position of the n-th set bit of a mask.
        constexpr int nthBlade(BladeMask mask, int n)
        {
            for (int b = 0; b < blades::count; ++b)
            {
                if (mask & (1u << b))
                {
                    if (n == 0)
                    {
                        return b;
                    }
                    --n;
                }
            }
            return -1;
        }

        template <class T, BladeMask mask, int... n>
        auto multivectorFromMask(std::integer_sequence<int, n...>) -> Multivector<T, nthBlade(mask, n)...>;
    }  // namespace detail

    /// The Multivector type that stores exactly the blades of a mask, in ascending order.
    template <class T, BladeMask mask>
    using MultivectorFromMask =
      decltype(detail::multivectorFromMask<T, mask>(std::make_integer_sequence<int, std::popcount(mask)>{}));

    template <class E>
    concept MultivectorExpression = std::is_base_of_v<detail::ExpressionTag, std::remove_cvref_t<E>>;

    /// True when every blade of the expression E is one of the blades in mask.
    template <class E, BladeMask mask>
    concept BladesFitInto = MultivectorExpression<E> && ((std::remove_cvref_t<E>::blade_mask & ~mask) == 0u);

    template <class E>
    using ScalarOf = typename std::remove_cvref_t<E>::Vtype;

    /// A scalar that can multiply expressions of scalar type T: anything convertible to T that is not
    /// itself a multivector expression.
    template <class S, class T>
    concept ScalarFor = !MultivectorExpression<S> && std::convertible_to<S, T>;

    template <class Derived>
    class Expression : public detail::ExpressionTag
    {
      public:
        const Derived &derived() const
        {
            return static_cast<const Derived &>(*this);
        }

        /// The blade's value; zero when the expression cannot have that blade.
        template <int blade>
        auto value() const
        {
            using T = typename Derived::Vtype;
            if constexpr ((Derived::blade_mask >> blade) & 1u)
            {
                return T(derived().template get<blade>());
            }
            else
            {
                return T(0);
            }
        }

        /// Evaluates all blades into the Multivector type of this expression.
        auto evaluate() const
        {
            return MultivectorFromMask<typename Derived::Vtype, Derived::blade_mask>(derived());
        }
    };

    namespace detail
    {
        /// How an operand is held inside an expression: stored multivectors that are lvalues by const
        /// reference, everything else (temporaries, nested expressions) by value.
        template <class E>
        using Operand = std::conditional_t<std::is_lvalue_reference_v<E> && std::is_base_of_v<MultivectorTag, std::remove_cvref_t<E>>,
                                           const std::remove_cvref_t<E> &, std::remove_cvref_t<E>>;

        /// An expression is cheap when each of its blades costs O(1) to read from stored data (stored
        /// multivectors, sums, scalings, reverses and blade selections of cheap expressions). Products are
        /// not cheap: an operand of a product that is not cheap is evaluated once before the product is.
        template <class E>
        struct IsCheap : std::false_type
        {};

        template <class E>
        inline constexpr bool is_cheap = IsCheap<std::remove_cvref_t<E>>::value;

    }  // namespace detail

    namespace detail
    {
        template <class E>
            requires std::is_base_of_v<MultivectorTag, E>
        struct IsCheap<E> : std::true_type
        {};

        /// An expression ready for blade-wise reading: stored multivectors as they are, expressions with the
        /// operands of every product evaluated once.
        template <class E>
        decltype(auto) prepare(const E &e)
        {
            if constexpr (std::is_base_of_v<MultivectorTag, E>)
            {
                return (e);
            }
            else
            {
                return e.prepared();
            }
        }

        /// Operand of a product, ready for repeated blade reads.
        template <class E>
        decltype(auto) productOperand(const E &e)
        {
            if constexpr (std::is_base_of_v<MultivectorTag, E>)
            {
                return (e);
            }
            else if constexpr (is_cheap<E>)
            {
                return e.prepared();
            }
            else
            {
                return e.evaluate();
            }
        }

        template <class E>
        using ProductOperand = decltype(productOperand(std::declval<const E &>()));
    }  // namespace detail

}  // namespace gafro
