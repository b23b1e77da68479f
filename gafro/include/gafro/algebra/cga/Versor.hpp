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
        // The products that close. Rotations and translations compose to motions: R R' is a rotor,
        // T T' a translator, and any product of rotors, translators and motors a motor; dilators
        // (scalar and e0i) compose to dilators.
        template <class T>
        struct ClosedProduct<Rotor<T>, Rotor<T>>
        {
            using type = Rotor<T>;
        };
        template <class T>
        struct ClosedProduct<Translator<T>, Translator<T>>
        {
            using type = Translator<T>;
        };
        template <class T>
        struct ClosedProduct<Dilator<T>, Dilator<T>>
        {
            using type = Dilator<T>;
        };
        template <class T>
        struct ClosedProduct<Motor<T>, Motor<T>>
        {
            using type = Motor<T>;
        };
        template <class T>
        struct ClosedProduct<Motor<T>, Rotor<T>>
        {
            using type = Motor<T>;
        };
        template <class T>
        struct ClosedProduct<Rotor<T>, Motor<T>>
        {
            using type = Motor<T>;
        };
        template <class T>
        struct ClosedProduct<Motor<T>, Translator<T>>
        {
            using type = Motor<T>;
        };
        template <class T>
        struct ClosedProduct<Translator<T>, Motor<T>>
        {
            using type = Motor<T>;
        };
        template <class T>
        struct ClosedProduct<Translator<T>, Rotor<T>>
        {
            using type = Motor<T>;
        };
        template <class T>
        struct ClosedProduct<Rotor<T>, Translator<T>>
        {
            using type = Motor<T>;
        };
    }  // namespace detail

}  // namespace gafro
