#pragma once

#include <gafro/algebra/cga/Line.hpp>

namespace gafro
{
    template <class T>
    Line<T>::Line(const Point<T> &p1, const Point<T> &p2)
      : Base(p1 ^ p2 ^ Multivector<T, blades::ei>(Eigen::Matrix<T, 1, 1>(T(1))))
    {}

    template <class T>
    Line<T> Line<T>::fromPointAndDirection(const Eigen::Matrix<T, 3, 1> &point, const Eigen::Matrix<T, 3, 1> &direction)
    {
        const T n = direction.norm();
        detail::requireWeight(n, typename ScalarTraits<T>::Real(1), "Line::fromPointAndDirection");
        const Eigen::Matrix<T, 3, 1> d = direction / n;
        const Eigen::Matrix<T, 3, 1> m = point.cross(d);
        Line line;
        line.template set<blades::e01i>(d.x());
        line.template set<blades::e02i>(d.y());
        line.template set<blades::e03i>(d.z());
        line.template set<blades::e23i>(m.x());
        line.template set<blades::e13i>(-m.y());
        line.template set<blades::e12i>(m.z());
        return line;
    }

    template <class T>
    Eigen::Matrix<T, 3, 1> Line<T>::getDirection() const
    {
        const Eigen::Matrix<T, 3, 1> d(this->template get<blades::e01i>(), this->template get<blades::e02i>(), this->template get<blades::e03i>());
        const T n = d.norm();
        detail::requireWeight(n, this->maxAbsCoefficient(), "Line::getDirection");
        return d / n;
    }

    template <class T>
    Eigen::Matrix<T, 3, 1> Line<T>::getMoment() const
    {
        const Eigen::Matrix<T, 3, 1> d(this->template get<blades::e01i>(), this->template get<blades::e02i>(), this->template get<blades::e03i>());
        const T n = d.norm();
        detail::requireWeight(n, this->maxAbsCoefficient(), "Line::getMoment");
        // x1 ^ x2 has e12 = (x1 x x2)_z, e13 = -(x1 x x2)_y, e23 = (x1 x x2)_x.
        return Eigen::Matrix<T, 3, 1>(this->template get<blades::e23i>(), -this->template get<blades::e13i>(), this->template get<blades::e12i>()) / n;
    }

    template <class T>
    Eigen::Matrix<T, 3, 1> Line<T>::getClosestPointToOrigin() const
    {
        // d x m with d = D / |D|, m = M / |D|: one norm instead of two.
        const Eigen::Matrix<T, 3, 1> D(this->template get<blades::e01i>(), this->template get<blades::e02i>(), this->template get<blades::e03i>());
        const Eigen::Matrix<T, 3, 1> M(this->template get<blades::e23i>(), -this->template get<blades::e13i>(), this->template get<blades::e12i>());
        const T n2 = D.squaredNorm();
        using std::sqrt;
        detail::requireWeight(T(sqrt(n2)), this->maxAbsCoefficient(), "Line::getClosestPointToOrigin");
        return D.cross(M) / n2;
    }

}  // namespace gafro
