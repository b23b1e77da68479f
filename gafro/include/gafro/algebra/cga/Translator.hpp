// Translators.
#pragma once

#include <gafro/algebra/cga/Versor.hpp>

namespace gafro
{
    /// T = 1 - 0.5 t ei = 1 - 0.5 (x e1i + y e2i + z e3i): the translation by +t.
    template <class T>
    class Translator : public Versor<Translator<T>, T, blades::scalar, blades::e1i, blades::e2i, blades::e3i>
    {
      public:
        using Base = Versor<Translator<T>, T, blades::scalar, blades::e1i, blades::e2i, blades::e3i>;
        using Base::Base;
        /// From the Multivector of the same blades (inherited constructors do not cover it).
        Translator(const Base &other) : Base(other)
        {}

        /// The translation t as x e1i + y e2i + z e3i.
        class Generator : public Multivector<T, blades::e1i, blades::e2i, blades::e3i>
        {
          public:
            using GBase = Multivector<T, blades::e1i, blades::e2i, blades::e3i>;
            using GBase::GBase;
            /// From the Multivector of the same blades (inherited constructors do not cover it).
            Generator(const GBase &other) : GBase(other)
            {}
            Generator() = default;
            Generator(const T &x, const T &y, const T &z);
        };

        /// The identity.
        Translator();

        /// 1 - 0.5 t ei.
        explicit Translator(const Generator &translation);

        template <class D>
        explicit Translator(const Eigen::MatrixBase<D> &translation) : Translator(Generator(translation.x(), translation.y(), translation.z()))
        {}

        /// exp(-0.5 t ei) = 1 - 0.5 t ei.
        [[nodiscard]] static Translator exp(const Generator &generator);

        /// The translation t.
        [[nodiscard]] Generator log() const;

        [[nodiscard]] Eigen::Matrix<T, 3, 1> getTranslation() const;
    };

}  // namespace gafro
