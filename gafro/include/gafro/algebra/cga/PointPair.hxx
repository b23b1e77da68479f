#pragma once

#include <cmath>
#include <gafro/algebra/cga/PointPair.hpp>
#include <stdexcept>

namespace gafro
{
    template <class T>
    PointPair<T>::PointPair(const Point<T> &p1, const Point<T> &p2) : Base(p1 ^ p2)
    {}

    template <class T>
    std::pair<Point<T>, Point<T>> PointPair<T>::getPoints() const
    {
        using std::sqrt;
        const Multivector<T, blades::ei> ei(Eigen::Matrix<T, 1, 1>(T(1)));
        const auto direction = leftContraction(ei, *this).evaluate();  // P1 - P2 for unit weights
        const T square = (*this * *this).template value<blades::scalar>();
        const auto scale = this->maxAbsCoefficient();
        detail::requireNonDegenerate(direction.maxAbsCoefficient(), scale, Tolerance<T>::degenerate(), "PointPair::getPoints");
        if (!(valueOf(square) > Tolerance<T>::roundoff() * scale * scale))
        {
            throw std::domain_error("PointPair::getPoints: PP^2 is not positive beyond rounding: the pair is imaginary, its points "
                                    "coincide, or they are too close for their distance from the origin");
        }
        const T root = sqrt(square);
        const Multivector<T, blades::scalar> s(root);
        const Point<T> first = selectGrade<1>((*this - s) * direction);
        const Point<T> second = selectGrade<1>((*this + s) * direction);
        return { first.normalized(), second.normalized() };
    }

    template <class T>
    Eigen::Matrix<T, 3, 1> PointPair<T>::getCenter() const
    {
        const Multivector<T, blades::ei> ei(Eigen::Matrix<T, 1, 1>(T(1)));
        const Point<T> center = selectGrade<1>(*this * ei * *this);
        return center.getEuclideanPoint();  // throws for a flat pair (weight zero)
    }

    template <class T>
    T PointPair<T>::getSquaredRadius() const
    {
        const Multivector<T, blades::ei> ei(Eigen::Matrix<T, 1, 1>(T(1)));
        const auto direction = leftContraction(ei, *this).evaluate();
        const T d2 = (direction * direction).template value<blades::scalar>();
        detail::requireNonDegenerate(direction.maxAbsCoefficient(), this->maxAbsCoefficient(), Tolerance<T>::degenerate(),
                                     "PointPair::getSquaredRadius");
        return (*this * *this).template value<blades::scalar>() / d2;
    }

    template <class T>
    T PointPair<T>::getRadius() const
    {
        using std::sqrt;
        const T r2 = getSquaredRadius();
        if (valueOf(r2) < 0)
        {
            throw std::domain_error("PointPair::getRadius: the point pair is imaginary (negative squared radius)");
        }
        return sqrt(r2);
    }

}  // namespace gafro
