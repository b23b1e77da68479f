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
        using Vector3 = Eigen::Matrix<T, 3, 1>;
        // For PP = w P1 ^ P2 with d = x2 - x1 and centre c = (x1 + x2) / 2, the blades hold
        //   e0k: D = w d,   e0i: s = w (h2 - h1) = D . c,   e_jk: the bivector of c x D,
        //   e_ki: E = s c - (|c|^2 + rho^2) D / 2,   hi = |xi|^2 / 2, rho = |d| / 2,
        // so that c and rho^2 follow without a product of multivectors, and PP^2 = |D|^2 rho^2.
        const Vector3 D(this->template get<blades::e01>(), this->template get<blades::e02>(), this->template get<blades::e03>());
        const Vector3 M(this->template get<blades::e23>(), -this->template get<blades::e13>(), this->template get<blades::e12>());
        const Vector3 E(this->template get<blades::e1i>(), this->template get<blades::e2i>(), this->template get<blades::e3i>());
        const T s = this->template get<blades::e0i>();
        const auto scale = this->maxAbsCoefficient();
        const T D2 = D.squaredNorm();
        const T length = sqrt(D2);
        detail::requireNonDegenerate(valueOf(length), scale, Tolerance<T>::degenerate(), "PointPair::getPoints");
        const T inverse = T(1) / D2;  // one division: the rest multiplies
        const Vector3 c = (D.cross(M) + s * D) * inverse;
        const T rho2 = T(-2) * (E - s * c).dot(D) * inverse - c.squaredNorm();
        if (!(valueOf(T(D2 * rho2)) > Tolerance<T>::roundoff() * scale * scale))
        {
            throw std::domain_error("PointPair::getPoints: PP^2 is not positive beyond rounding: the pair is imaginary, its points "
                                    "coincide, or they are too close for their distance from the origin");
        }
        const Vector3 half = D * (sqrt(rho2) * length * inverse);
        return { Point<T>(Vector3(c - half)), Point<T>(Vector3(c + half)) };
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
