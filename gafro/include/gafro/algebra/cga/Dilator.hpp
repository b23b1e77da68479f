// Dilators: uniform scaling about the origin.
#pragma once

#include <gafro/algebra/cga/Versor.hpp>

namespace gafro
{
    /// D = cosh(l / 2) + sinh(l / 2) e0i = exp(0.5 l e0i), the scaling of space by e^l about the origin:
    /// D P(x) ~D = e^-l P(e^l x), the same point as P(e^l x).
    template <class T>
    class Dilator : public Versor<Dilator<T>, T, blades::scalar, blades::e0i>
    {
      public:
        using Base = Versor<Dilator<T>, T, blades::scalar, blades::e0i>;
        using Base::Base;
        /// From the Multivector of the same blades (inherited constructors do not cover it).
        Dilator(const Base &other) : Base(other)
        {}

        /// The identity.
        Dilator();

        /// Scaling by a factor > 0; throws std::invalid_argument otherwise.
        explicit Dilator(const T &factor);

        /// exp(0.5 l e0i) for the log-scale l.
        [[nodiscard]] static Dilator exp(const T &log_scale);

        /// The log-scale l.
        [[nodiscard]] T log() const;

        [[nodiscard]] T getScale() const;
    };

}  // namespace gafro
