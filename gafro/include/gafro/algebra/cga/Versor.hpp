// Versors: multivectors that act on others by the sandwich product, and the groups they form.
#pragma once

#include <gafro/algebra/Algebra.hpp>
#include <gafro/algebra/cga/MotorKernels.hpp>

namespace gafro
{
    /// Base of Rotor, Translator, Motor and Dilator. apply(X) is V X ~V, evaluated only on the blades
    /// of X's type and returned as that type (a Point stays a Point). It equals V X V^-1 for the unit
    /// versors (V ~V = 1) that all constructors produce.
    ///
    /// The versor types are closed groups: their products (see detail::ClosedProduct below), reverses and
    /// inverses have the versor's own type, so `auto` holds a versor and not an expression.
    template <class Derived, class T, int... blades>
    class Versor : public Multivector<T, blades...>
    {
      public:
        using Base = Multivector<T, blades...>;
        using Base::Base;

        Versor() = default;

        /// From the Multivector of the same blades; inherited by the derived versors.
        Versor(const Base &other) : Base(other)
        {}

        /// ~V, as the versor's type: the inverse motion of a unit versor.
        [[nodiscard]] Derived reverse() const
        {
            return Derived(Base::reverse());
        }

        /// V^-1 (Multivector::inverse), as the versor's type. Throws std::domain_error when V is not
        /// invertible.
        [[nodiscard]] Derived inverse() const
        {
            return Derived(Base::inverse());
        }

        template <class X>
            requires std::is_base_of_v<detail::MultivectorTag, X>
        [[nodiscard]] X apply(const X &object) const
        {
            return X(selectBlades<X::blade_mask>(sandwich(static_cast<const Base &>(*this), object)));
        }
    };

    template <class T>
    class Rotor;
    template <class T>
    class Translator;
    template <class T>
    class Motor;
    template <class T>
    class Dilator;

    namespace detail
    {
        /// Rotors, translators and motors: the rigid motions and their subgroups.
        template <class X>
        inline constexpr bool is_rigid_versor = false;
        template <class T>
        inline constexpr bool is_rigid_versor<Rotor<T>> = true;
        template <class T>
        inline constexpr bool is_rigid_versor<Translator<T>> = true;
        template <class T>
        inline constexpr bool is_rigid_versor<Motor<T>> = true;

        // The products that close. Rotations and translations compose to motions: R R' is a rotor, T T' a
        // translator, and any other product of rotors, translators and motors a motor; dilators (scalar and
        // e0i) compose to dilators.
        template <template <class> class A, template <class> class B, class T>
            requires(is_rigid_versor<A<T>> && is_rigid_versor<B<T>>)
        struct ClosedProduct<A<T>, B<T>>
        {
            using type = std::conditional_t<std::is_same_v<A<T>, B<T>>, A<T>, Motor<T>>;
        };

        template <class T>
        struct ClosedProduct<Dilator<T>, Dilator<T>>
        {
            using type = Dilator<T>;
        };
    }  // namespace detail

}  // namespace gafro
