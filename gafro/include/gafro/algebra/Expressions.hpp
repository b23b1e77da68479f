// The lazy expressions: sums, products, scalings, reverses, blade selections and sandwiches, and the
// operators that build them (one operator template per product).
#pragma once

#include <gafro/algebra/CayleyTable.hpp>
#include <gafro/algebra/Multivector.hpp>
#include <gafro/algebra/ProductKernels.hpp>

namespace gafro
{
    namespace detail
    {
        template <class L, class R>
        inline constexpr bool same_scalar = std::same_as<ScalarOf<L>, ScalarOf<R>>;

        /// One term of a product blade: coefficient * lhs[a] * rhs[b].
        struct ProductTerm
        {
            int a = 0;
            int b = 0;
            double coefficient = 0.0;
        };

        /// Result blades and per-blade term lists of a product of two blade sets, computed at compile time.
        template <ProductKind kind, BladeMask lhs_mask, BladeMask rhs_mask>
        struct ProductStructure
        {
            static constexpr const ProductTable &table = product_table<kind>;

            static constexpr BladeMask result_mask = [] {
                BladeMask m = 0;
                for (int a = 0; a < blades::count; ++a)
                {
                    for (int b = 0; b < blades::count; ++b)
                    {
                        if (((lhs_mask >> a) & 1u) && ((rhs_mask >> b) & 1u))
                        {
                            const BladeProduct &p = table(a, b);
                            for (int k = 0; k < p.size; ++k)
                            {
                                m |= 1u << p.blade[k];
                            }
                        }
                    }
                }
                return m;
            }();

            template <int blade>
            static constexpr std::size_t count = [] {
                std::size_t n = 0;
                for (int a = 0; a < blades::count; ++a)
                {
                    for (int b = 0; b < blades::count; ++b)
                    {
                        if (((lhs_mask >> a) & 1u) && ((rhs_mask >> b) & 1u))
                        {
                            const BladeProduct &p = table(a, b);
                            for (int k = 0; k < p.size; ++k)
                            {
                                n += p.blade[k] == blade ? 1 : 0;
                            }
                        }
                    }
                }
                return n;
            }();

            template <int blade>
            static constexpr std::array<ProductTerm, count<blade>> terms = [] {
                std::array<ProductTerm, count<blade>> out{};
                std::size_t n = 0;
                for (int a = 0; a < blades::count; ++a)
                {
                    for (int b = 0; b < blades::count; ++b)
                    {
                        if (((lhs_mask >> a) & 1u) && ((rhs_mask >> b) & 1u))
                        {
                            const BladeProduct &p = table(a, b);
                            for (int k = 0; k < p.size; ++k)
                            {
                                if (p.blade[k] == blade)
                                {
                                    out[n++] = ProductTerm{ a, b, p.coefficient[k] };
                                }
                            }
                        }
                    }
                }
                return out;
            }();
        };
    }  // namespace detail

    /// A product of kind `kind` (geometric, outer, inner, contractions, scalar) of two expressions. L and R
    /// are the operand storage types (const references to stored multivectors, values otherwise).
    template <class L, class R, detail::ProductKind kind>
    class Product : public Expression<Product<L, R, kind>>
    {
        static_assert(detail::same_scalar<L, R>, "the operands of a product must have the same scalar type");
        using Structure = detail::ProductStructure<kind, std::remove_cvref_t<L>::blade_mask, std::remove_cvref_t<R>::blade_mask>;

      public:
        using Vtype = ScalarOf<L>;
        static constexpr BladeMask blade_mask = Structure::result_mask;

        template <class A, class B>
        Product(A &&lhs, B &&rhs) : lhs_(std::forward<A>(lhs)), rhs_(std::forward<B>(rhs))
        {}

        template <int blade>
            requires(((blade_mask >> blade) & 1u) != 0u)
        Vtype get() const
        {
            return sum<blade, 0, Structure::template count<blade>>();
        }

        /// True when a hand-written kernel evaluates this product whole (see ProductKernels.hpp).
        static constexpr bool has_kernel =
          detail::ProductKernel<kind, std::remove_cvref_t<L>::blade_mask, std::remove_cvref_t<R>::blade_mask, Vtype>::available &&
          std::is_base_of_v<detail::MultivectorTag, std::remove_cvref_t<L>> && std::is_base_of_v<detail::MultivectorTag, std::remove_cvref_t<R>>;

        /// Writes all blades of the product, in ascending order, through the kernel (inlined, so that its
        /// operands and result stay in registers across a chain of products).
        GAFRO_ALWAYS_INLINE void evaluateKernel(Vtype *out) const
            requires has_kernel
        {
            detail::ProductKernel<kind, std::remove_cvref_t<L>::blade_mask, std::remove_cvref_t<R>::blade_mask, Vtype>::evaluate(
              lhs_.vector().data(), rhs_.vector().data(), out);
        }

        auto prepared() const
        {
            using PL = detail::ProductOperand<std::remove_cvref_t<L>>;
            using PR = detail::ProductOperand<std::remove_cvref_t<R>>;
            return Product<PL, PR, kind>(detail::productOperand(lhs_), detail::productOperand(rhs_));
        }

      private:
        template <int blade, std::size_t n>
        Vtype term() const
        {
            constexpr detail::ProductTerm t = Structure::template terms<blade>[n];
            const Vtype p = lhs_.template get<t.a>() * rhs_.template get<t.b>();
            if constexpr (t.coefficient == 1.0)
            {
                return p;
            }
            else if constexpr (t.coefficient == -1.0)
            {
                return -p;
            }
            else
            {
                return Vtype(t.coefficient) * p;
            }
        }

        // Pairwise summation: shorter dependency chains than a left fold, so more parallel work.
        template <int blade, std::size_t begin, std::size_t end>
        Vtype sum() const
        {
            if constexpr (end - begin == 1)
            {
                return term<blade, begin>();
            }
            else
            {
                constexpr std::size_t middle = (begin + end) / 2;
                return sum<blade, begin, middle>() + sum<blade, middle, end>();
            }
        }

        L lhs_;
        R rhs_;
    };

    template <class L, class R>
    using GeometricProduct = Product<L, R, detail::ProductKind::geometric>;
    template <class L, class R>
    using OuterProduct = Product<L, R, detail::ProductKind::outer>;
    template <class L, class R>
    using InnerProduct = Product<L, R, detail::ProductKind::inner>;

    /// A sum (sign = +1) or difference (sign = -1) of two expressions.
    template <class L, class R, int sign>
    class Sum : public Expression<Sum<L, R, sign>>
    {
        static_assert(detail::same_scalar<L, R>, "the operands of a sum must have the same scalar type");
        static constexpr BladeMask lhs_mask = std::remove_cvref_t<L>::blade_mask;
        static constexpr BladeMask rhs_mask = std::remove_cvref_t<R>::blade_mask;

      public:
        using Vtype = ScalarOf<L>;
        static constexpr BladeMask blade_mask = lhs_mask | rhs_mask;

        template <class A, class B>
        Sum(A &&lhs, B &&rhs) : lhs_(std::forward<A>(lhs)), rhs_(std::forward<B>(rhs))
        {}

        template <int blade>
            requires(((blade_mask >> blade) & 1u) != 0u)
        Vtype get() const
        {
            constexpr bool in_lhs = (lhs_mask >> blade) & 1u;
            constexpr bool in_rhs = (rhs_mask >> blade) & 1u;
            if constexpr (in_lhs && in_rhs)
            {
                if constexpr (sign > 0)
                {
                    return lhs_.template get<blade>() + rhs_.template get<blade>();
                }
                else
                {
                    return lhs_.template get<blade>() - rhs_.template get<blade>();
                }
            }
            else if constexpr (in_lhs)
            {
                return lhs_.template get<blade>();
            }
            else if constexpr (sign > 0)
            {
                return rhs_.template get<blade>();
            }
            else
            {
                return -Vtype(rhs_.template get<blade>());
            }
        }

        auto prepared() const
        {
            using PL = std::remove_cvref_t<decltype(detail::prepare(lhs_))>;
            using PR = std::remove_cvref_t<decltype(detail::prepare(rhs_))>;
            using SL = std::conditional_t<std::is_base_of_v<detail::MultivectorTag, PL>, const PL &, PL>;
            using SR = std::conditional_t<std::is_base_of_v<detail::MultivectorTag, PR>, const PR &, PR>;
            return Sum<SL, SR, sign>(detail::prepare(lhs_), detail::prepare(rhs_));
        }

      private:
        L lhs_;
        R rhs_;
    };

    namespace detail
    {
        template <class E>
        using PreparedStorage = std::conditional_t<std::is_base_of_v<MultivectorTag, std::remove_cvref_t<decltype(prepare(std::declval<const E &>()))>>,
                                                   const std::remove_cvref_t<E> &, std::remove_cvref_t<decltype(prepare(std::declval<const E &>()))>>;
    }  // namespace detail

    /// scale * X
    template <class E>
    class Scaled : public Expression<Scaled<E>>
    {
      public:
        using Vtype = ScalarOf<E>;
        static constexpr BladeMask blade_mask = std::remove_cvref_t<E>::blade_mask;

        template <class A>
        Scaled(A &&operand, const Vtype &scale) : operand_(std::forward<A>(operand)), scale_(scale)
        {}

        template <int blade>
            requires(((blade_mask >> blade) & 1u) != 0u)
        Vtype get() const
        {
            return scale_ * operand_.template get<blade>();
        }

        auto prepared() const
        {
            return Scaled<detail::PreparedStorage<std::remove_cvref_t<E>>>(detail::prepare(operand_), scale_);
        }

      private:
        E operand_;
        Vtype scale_;
    };

    /// ~X
    template <class E>
    class Reverse : public Expression<Reverse<E>>
    {
      public:
        using Vtype = ScalarOf<E>;
        static constexpr BladeMask blade_mask = std::remove_cvref_t<E>::blade_mask;

        template <class A>
        explicit Reverse(A &&operand) : operand_(std::forward<A>(operand))
        {}

        template <int blade>
            requires(((blade_mask >> blade) & 1u) != 0u)
        Vtype get() const
        {
            if constexpr (detail::reverseSign(blade) > 0)
            {
                return operand_.template get<blade>();
            }
            else
            {
                return -Vtype(operand_.template get<blade>());
            }
        }

        auto prepared() const
        {
            return Reverse<detail::PreparedStorage<std::remove_cvref_t<E>>>(detail::prepare(operand_));
        }

      private:
        E operand_;
    };

    /// The blades of X that are in `mask` (a grade or blade projection).
    template <class E, BladeMask mask>
    class BladeSelection : public Expression<BladeSelection<E, mask>>
    {
      public:
        using Vtype = ScalarOf<E>;
        static constexpr BladeMask blade_mask = std::remove_cvref_t<E>::blade_mask & mask;

        template <class A>
        explicit BladeSelection(A &&operand) : operand_(std::forward<A>(operand))
        {}

        template <int blade>
            requires(((blade_mask >> blade) & 1u) != 0u)
        Vtype get() const
        {
            return operand_.template get<blade>();
        }

        auto prepared() const
        {
            return BladeSelection<detail::PreparedStorage<std::remove_cvref_t<E>>, mask>(detail::prepare(operand_));
        }

      private:
        E operand_;
    };

    namespace detail
    {
        template <class L, class R, int sign>
        struct IsCheap<Sum<L, R, sign>> : std::bool_constant<is_cheap<L> && is_cheap<R>>
        {};
        template <class E>
        struct IsCheap<Scaled<E>> : std::bool_constant<is_cheap<E>>
        {};
        template <class E>
        struct IsCheap<Reverse<E>> : std::bool_constant<is_cheap<E>>
        {};
        template <class E, BladeMask mask>
        struct IsCheap<BladeSelection<E, mask>> : std::bool_constant<is_cheap<E>>
        {};
    }  // namespace detail

    /// V X ~V. Its blades are all blades the two products can reach; Versor::apply restricts them to the
    /// blades of X's type, so only those are evaluated. The inner product V X is evaluated once.
    template <class V, class X>
    class Sandwich : public Expression<Sandwich<V, X>>
    {
        using Inner = GeometricProduct<V, X>;
        using Outer = GeometricProduct<Inner, Reverse<V>>;

      public:
        using Vtype = ScalarOf<V>;
        static constexpr BladeMask blade_mask = Outer::blade_mask;

        template <class A, class B>
        Sandwich(A &&versor, B &&object) : product_(Inner(versor, std::forward<B>(object)), Reverse<V>(versor))
        {}

        template <int blade>
            requires(((blade_mask >> blade) & 1u) != 0u)
        Vtype get() const
        {
            return product_.template get<blade>();
        }

        auto prepared() const
        {
            return product_.prepared();
        }

      private:
        Outer product_;
    };

    // ------------------------------------------------------------------------------------------------
    // Operators: one template per product, taking any two expressions of the same scalar type.

    namespace detail
    {
        /// ClosedProduct<A, B>::type names the type of A * B when A and B are elements of a group that the
        /// geometric product closes (the versors: a motor times a motor is a motor). Specialised next to
        /// those types (see cga/Versor.hpp); for every other pair the product stays a lazy expression.
        template <class A, class B>
        struct ClosedProduct
        {};

        template <class A, class B>
        concept HasClosedProduct = requires { typename ClosedProduct<std::remove_cvref_t<A>, std::remove_cvref_t<B>>::type; };
    }  // namespace detail

    /// Geometric product. Lazy, except for the pairs of a closed group (detail::ClosedProduct), whose
    /// product is evaluated into the group's type, so that `auto m = m1 * m2;` is a Motor. Always inlined: a
    /// versor returned from an outlined call makes a round trip through memory.
    template <MultivectorExpression A, MultivectorExpression B>
    GAFRO_ALWAYS_INLINE auto operator*(A &&a, B &&b)
    {
        using Product = GeometricProduct<detail::Operand<A>, detail::Operand<B>>;
        if constexpr (detail::HasClosedProduct<A, B>)
        {
            using Closed = typename detail::ClosedProduct<std::remove_cvref_t<A>, std::remove_cvref_t<B>>::type;
            return Closed(Product(std::forward<A>(a), std::forward<B>(b)));
        }
        else
        {
            return Product(std::forward<A>(a), std::forward<B>(b));
        }
    }

    /// Outer (wedge) product.
    template <MultivectorExpression A, MultivectorExpression B>
    auto operator^(A &&a, B &&b)
    {
        return OuterProduct<detail::Operand<A>, detail::Operand<B>>(std::forward<A>(a), std::forward<B>(b));
    }

    /// Inner product: for blades of grades r and s the grade |r - s| part of their geometric product
    /// (the "fat dot" inner product; a scalar operand scales the other one). See CayleyTable.hpp.
    template <MultivectorExpression A, MultivectorExpression B>
    auto operator|(A &&a, B &&b)
    {
        return InnerProduct<detail::Operand<A>, detail::Operand<B>>(std::forward<A>(a), std::forward<B>(b));
    }

    template <MultivectorExpression A, MultivectorExpression B>
    auto operator+(A &&a, B &&b)
    {
        return Sum<detail::Operand<A>, detail::Operand<B>, +1>(std::forward<A>(a), std::forward<B>(b));
    }

    template <MultivectorExpression A, MultivectorExpression B>
    auto operator-(A &&a, B &&b)
    {
        return Sum<detail::Operand<A>, detail::Operand<B>, -1>(std::forward<A>(a), std::forward<B>(b));
    }

    template <MultivectorExpression A>
    auto operator-(A &&a)
    {
        return Scaled<detail::Operand<A>>(std::forward<A>(a), ScalarOf<A>(-1));
    }

    template <MultivectorExpression A, ScalarFor<ScalarOf<A>> S>
    auto operator*(A &&a, const S &s)
    {
        return Scaled<detail::Operand<A>>(std::forward<A>(a), ScalarOf<A>(s));
    }

    template <MultivectorExpression A, ScalarFor<ScalarOf<A>> S>
    auto operator*(const S &s, A &&a)
    {
        return Scaled<detail::Operand<A>>(std::forward<A>(a), ScalarOf<A>(s));
    }

    template <MultivectorExpression A, ScalarFor<ScalarOf<A>> S>
    auto operator/(A &&a, const S &s)
    {
        return Scaled<detail::Operand<A>>(std::forward<A>(a), ScalarOf<A>(1) / ScalarOf<A>(s));
    }

    /// Left contraction A _| B: for blades of grades r <= s the grade s - r part of A B.
    template <MultivectorExpression A, MultivectorExpression B>
    auto leftContraction(A &&a, B &&b)
    {
        return Product<detail::Operand<A>, detail::Operand<B>, detail::ProductKind::left_contraction>(std::forward<A>(a), std::forward<B>(b));
    }

    /// Right contraction A |_ B: for blades of grades r >= s the grade r - s part of A B.
    template <MultivectorExpression A, MultivectorExpression B>
    auto rightContraction(A &&a, B &&b)
    {
        return Product<detail::Operand<A>, detail::Operand<B>, detail::ProductKind::right_contraction>(std::forward<A>(a), std::forward<B>(b));
    }

    /// Scalar product <A B>_0.
    template <MultivectorExpression A, MultivectorExpression B>
    auto scalarProduct(A &&a, B &&b)
    {
        return Product<detail::Operand<A>, detail::Operand<B>, detail::ProductKind::scalar>(std::forward<A>(a), std::forward<B>(b));
    }

    /// V X ~V as an expression.
    template <MultivectorExpression V, MultivectorExpression X>
    auto sandwich(V &&v, X &&x)
    {
        return Sandwich<detail::Operand<V>, detail::Operand<X>>(std::forward<V>(v), std::forward<X>(x));
    }

    /// ~X as a lazy expression.
    template <MultivectorExpression A>
    auto reverse(A &&a)
    {
        return Reverse<detail::Operand<A>>(std::forward<A>(a));
    }

    /// The blades of X that are in `mask`.
    template <BladeMask mask, MultivectorExpression A>
    auto selectBlades(A &&a)
    {
        return BladeSelection<detail::Operand<A>, mask>(std::forward<A>(a));
    }

    /// The grade-g part of X.
    template <int g, MultivectorExpression A>
    auto selectGrade(A &&a)
    {
        return BladeSelection<detail::Operand<A>, gradeMask(g)>(std::forward<A>(a));
    }

}  // namespace gafro
