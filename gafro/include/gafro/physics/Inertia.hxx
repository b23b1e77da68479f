#pragma once

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <gafro/physics/Inertia.hpp>
#include <sstream>
#include <stdexcept>

namespace gafro
{
    template <class T>
    Inertia<T>::Inertia() : mass_(T(0)), center_(Vector3::Zero()), tensor_(Matrix3::Zero())
    {}

    template <class T>
    Inertia<T>::Inertia(const T &mass, const Vector3 &center, const Matrix3 &tensor) : mass_(mass), center_(center), tensor_(tensor)
    {}

    template <class T>
    const T &Inertia<T>::mass() const
    {
        return mass_;
    }

    template <class T>
    auto Inertia<T>::centerOfMass() const -> const Vector3 &
    {
        return center_;
    }

    template <class T>
    auto Inertia<T>::tensorAboutCenterOfMass() const -> const Matrix3 &
    {
        return tensor_;
    }

    template <class T>
    auto Inertia<T>::tensorAboutOrigin() const -> Matrix3
    {
        return tensor_ + mass_ * (center_.squaredNorm() * Matrix3::Identity() - center_ * center_.transpose());
    }

    template <class T>
    Inertia<T> Inertia<T>::transformed(const Motor<T> &pose) const
    {
        const Matrix3 r = pose.getRotor().toRotationMatrix();
        return Inertia(mass_, Vector3(r * center_ + pose.getTranslation()), Matrix3(r * tensor_ * r.transpose()));
    }

    template <class T>
    Inertia<T> Inertia<T>::operator+(const Inertia &other) const
    {
        const T m = mass_ + other.mass_;
        if (!(valueOf(m) > 0))
        {
            return Inertia(m, Vector3::Zero(), Matrix3(tensor_ + other.tensor_));
        }
        const Vector3 c = (mass_ * center_ + other.mass_ * other.center_) / m;
        const auto shift = [&c](const T &mass, const Vector3 &x) {
            const Vector3 d = x - c;
            return Matrix3(mass * (d.squaredNorm() * Matrix3::Identity() - d * d.transpose()));
        };
        return Inertia(m, c, Matrix3(tensor_ + shift(mass_, center_) + other.tensor_ + shift(other.mass_, other.center_)));
    }

    template <class T>
    Eigen::Matrix<T, 6, 6> Inertia<T>::spatialMatrix() const
    {
        Eigen::Matrix<T, 3, 3> cx;
        cx << T(0), -center_.z(), center_.y(), center_.z(), T(0), -center_.x(), -center_.y(), center_.x(), T(0);
        Eigen::Matrix<T, 6, 6> s;
        s.template topLeftCorner<3, 3>() = tensorAboutOrigin();
        s.template topRightCorner<3, 3>() = mass_ * cx;
        s.template bottomLeftCorner<3, 3>() = -mass_ * cx;
        s.template bottomRightCorner<3, 3>() = mass_ * Matrix3::Identity();
        return s;
    }

    inline const char *toString(InertiaPolicy policy)
    {
        switch (policy)
        {
            case InertiaPolicy::warn:
                return "warn";
            case InertiaPolicy::strict:
                return "strict";
            case InertiaPolicy::balance:
                return "balance";
            case InertiaPolicy::ignore:
                return "ignore";
        }
        return "unknown";
    }

    template <class T>
    InertiaDiagnosis Inertia<T>::diagnose() const
    {
        using std::isfinite;
        using Severity = InertiaDiagnosis::Severity;
        const auto m = valueOf(mass_);
        std::ostringstream problem;
        Eigen::Matrix3d t;
        for (int i = 0; i < 3; ++i)
        {
            for (int j = 0; j < 3; ++j)
            {
                t(i, j) = static_cast<double>(valueOf(tensor_(i, j)));
            }
        }
        const double scale = t.cwiseAbs().maxCoeff();
        const double tolerance = Tolerance<double>::modelData() * scale;
        InertiaDiagnosis d;
        if (!isfinite(m) || m < 0)
        {
            problem << "mass must be a finite number >= 0, got " << m;
            d.severity = Severity::invalid;
        }
        else if (!t.allFinite())
        {
            problem << "the inertia tensor has a non-finite entry";
            d.severity = Severity::invalid;
        }
        else if ((t - t.transpose()).cwiseAbs().maxCoeff() > tolerance)
        {
            problem << "the inertia tensor is not symmetric";
            d.severity = Severity::invalid;
        }
        else
        {
            const Eigen::Vector3d e = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(t).eigenvalues();
            const double size = e.cwiseAbs().sum();
            // Both conditions are checked: a slightly negative moment must not hide a large triangle violation.
            const double negative = -e.minCoeff(), triangle = e(2) - e(0) - e(1);
            const bool not_psd = negative > tolerance, breaks_triangle = triangle > tolerance;
            if (not_psd || breaks_triangle)
            {
                const double violation = std::max(not_psd ? negative : 0.0, breaks_triangle ? triangle : 0.0);
                d.severity = violation <= Tolerance<double>::slightInertiaViolation() * size ? Severity::slight : Severity::invalid;
                if (not_psd)
                {
                    problem << "the inertia tensor is not positive semi-definite (principal moments " << e.transpose() << ")";
                }
                else
                {
                    problem << "the principal moments " << e.transpose() << " break the triangle inequality I1 + I2 >= I3";
                }
                if (not_psd && breaks_triangle)
                {
                    problem << " and they break the triangle inequality I1 + I2 >= I3";
                }
                if (d.severity == Severity::slight)
                {
                    problem << " by " << 100 * violation / size << " % of their sum";
                }
            }
        }
        d.problem = problem.str();
        return d;
    }

    template <class T>
    void Inertia<T>::validate(const std::string &owner, bool accept_slight) const
    {
        const InertiaDiagnosis d = diagnose();
        if (d.severity == InertiaDiagnosis::Severity::invalid || (d.severity == InertiaDiagnosis::Severity::slight && !accept_slight))
        {
            throw std::invalid_argument(owner + ": " + d.problem);
        }
    }

    template <class T>
    Inertia<T> Inertia<T>::balanced() const
    {
        if (diagnose().severity == InertiaDiagnosis::Severity::valid)
        {
            return *this;
        }
        // The mean of the principal moments is a third of the trace, whatever the axes.
        const T mean = tensor_.trace() / T(3);
        return Inertia(mass_, center_, Matrix3(Matrix3::Identity() * mean));
    }

}  // namespace gafro
