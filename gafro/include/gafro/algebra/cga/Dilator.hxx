#pragma once

#include <cmath>
#include <gafro/algebra/cga/Dilator.hpp>
#include <stdexcept>
#include <string>

namespace gafro
{
    template <class T>
    Dilator<T>::Dilator() : Base(typename Base::Parameters(T(1), T(0)))
    {}

    template <class T>
    Dilator<T>::Dilator(const T &factor) : Dilator()
    {
        using std::log;
        if (!(valueOf(factor) > 0))
        {
            throw std::invalid_argument("Dilator: the scale factor must be positive, got " + std::to_string(valueOf(factor)));
        }
        *this = exp(log(factor));
    }

    template <class T>
    Dilator<T> Dilator<T>::exp(const T &log_scale)
    {
        using std::cosh;
        using std::sinh;
        return Dilator(typename Base::Parameters(cosh(T(0.5) * log_scale), sinh(T(0.5) * log_scale)));
    }

    template <class T>
    T Dilator<T>::log() const
    {
        using std::log;
        const auto &v = this->vector();
        const T x = v(1) / v(0);  // tanh(l / 2)
        return log((T(1) + x) / (T(1) - x));
    }

    template <class T>
    T Dilator<T>::getScale() const
    {
        using std::exp;
        return exp(log());
    }

}  // namespace gafro
