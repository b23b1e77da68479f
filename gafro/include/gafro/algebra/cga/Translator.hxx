#pragma once

#include <gafro/algebra/cga/Translator.hpp>

namespace gafro
{
    template <class T>
    Translator<T>::Generator::Generator(const T &x, const T &y, const T &z) : GBase(typename GBase::Parameters(x, y, z))
    {}

    template <class T>
    Translator<T>::Translator() : Base(typename Base::Parameters(T(1), T(0), T(0), T(0)))
    {}

    template <class T>
    Translator<T>::Translator(const Generator &t)
      : Base(typename Base::Parameters(T(1), T(-0.5) * t.vector()(0), T(-0.5) * t.vector()(1), T(-0.5) * t.vector()(2)))
    {}

    template <class T>
    Translator<T> Translator<T>::exp(const Generator &generator)
    {
        return Translator(generator);
    }

    template <class T>
    auto Translator<T>::log() const -> Generator
    {
        const auto &v = this->vector();
        return Generator(typename Generator::Parameters(T(-2) * v.template tail<3>() / v(0)));
    }

    template <class T>
    Eigen::Matrix<T, 3, 1> Translator<T>::getTranslation() const
    {
        return log().vector();
    }

}  // namespace gafro
