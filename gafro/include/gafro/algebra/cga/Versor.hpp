// Versors: multivectors that act on others by the sandwich product.
#pragma once

#include <gafro/algebra/Algebra.hpp>

namespace gafro
{
    /// Base of Rotor, Translator, Motor and Dilator. apply(X) is V X ~V, evaluated only on the blades
    /// of X's type and returned as that type (a Point stays a Point). It equals V X V^-1 for the unit
    /// versors (V ~V = 1) that all constructors produce.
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

        template <class X>
            requires std::is_base_of_v<detail::MultivectorTag, X>
        X apply(const X &object) const
        {
            return X(selectBlades<X::blade_mask>(sandwich(static_cast<const Base &>(*this), object)));
        }
    };

}  // namespace gafro
