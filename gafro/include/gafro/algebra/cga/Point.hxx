#pragma once

#include <cmath>
#include <gafro/algebra/cga/Point.hpp>
#include <stdexcept>
#include <string>

namespace gafro
{
    namespace detail
    {
        template <class Real>
        void requireNonDegenerate(Real magnitude, Real scale, Real tolerance, const char *what)
        {
            if (!(magnitude > tolerance * scale))
            {
                throw std::domain_error(std::string(what) + ": the primitive is degenerate (weight " + std::to_string(magnitude) +
                                        " against coefficients of size " + std::to_string(scale) + ")");
            }
        }

        template <class T>
        void requireWeight(const T &weight, typename ScalarTraits<T>::Real scale, const char *what)
        {
            using std::abs;
            requireNonDegenerate<typename ScalarTraits<T>::Real>(abs(valueOf(weight)), scale, Tolerance<T>::degenerate(), what);
        }
    }  // namespace detail

    template <class T>
    Point<T>::Point()
    {
        this->template set<blades::e0>(T(1));
    }

    template <class T>
    Point<T>::Point(const T &x, const T &y, const T &z)
      : Base(typename Base::Parameters(T(1), x, y, z, T(0.5) * (x * x + y * y + z * z)))
    {}

    template <class T>
    Point<T>::Point(const Eigen::Matrix<T, 3, 1> &position) : Point(position.x(), position.y(), position.z())
    {}

    template <class T>
    const T &Point<T>::weight() const
    {
        return this->template get<blades::e0>();
    }

    template <class T>
    typename ScalarTraits<T>::Real Point<T>::euclideanScale() const
    {
        using std::abs;
        typename ScalarTraits<T>::Real m = 0;
        for (int k = 0; k < 4; ++k)
        {
            m = std::max(m, static_cast<typename ScalarTraits<T>::Real>(abs(valueOf(this->vector()(k)))));
        }
        return m;
    }

    template <class T>
    Eigen::Matrix<T, 3, 1> Point<T>::getEuclideanPoint() const
    {
        detail::requireWeight(weight(), euclideanScale(), "Point::getEuclideanPoint");
        return this->vector().template segment<3>(1) / weight();
    }

    template <class T>
    Point<T> Point<T>::withUnitWeight() const
    {
        detail::requireWeight(weight(), euclideanScale(), "Point::withUnitWeight");
        return Point(typename Base::Parameters(this->vector() / weight()));
    }

}  // namespace gafro
