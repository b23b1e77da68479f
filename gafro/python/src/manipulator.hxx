// The kinematics and dynamics of ManipulatorImpl<N>, single calls and batches.
#pragma once

#include "manipulator.hpp"

#include <random>

namespace gafro_python
{
    template <int N>
    ManipulatorImpl<N>::ManipulatorImpl(gafro::Manipulator<double, N> manipulator) : manipulator_(std::move(manipulator))
    {}

    template <int N>
    int ManipulatorImpl<N>::dof() const
    {
        return N;
    }

    template <int N>
    const gafro::System<double> &ManipulatorImpl<N>::system() const
    {
        return manipulator_;
    }

    template <int N>
    const std::string &ManipulatorImpl<N>::endEffectorJoint() const
    {
        return manipulator_.getEEJoint();
    }

    template <int N>
    const double *ManipulatorImpl<N>::limitsMin() const
    {
        return manipulator_.getJointLimitsMin().data();
    }

    template <int N>
    const double *ManipulatorImpl<N>::limitsMax() const
    {
        return manipulator_.getJointLimitsMax().data();
    }

    namespace detail
    {
        template <int N>
        Eigen::Matrix<double, N, 1> joints(const double *q)
        {
            return Eigen::Map<const Eigen::Matrix<double, N, 1>>(q);
        }

        template <int N>
        void writeVector(const Eigen::Matrix<double, N, 1> &v, double *out)
        {
            for (int i = 0; i < N; ++i)
            {
                out[i] = v(i);
            }
        }

        template <class M>
        void writeMatrix(const M &m, double *out)
        {
            for (Eigen::Index i = 0; i < m.rows(); ++i)
            {
                for (Eigen::Index j = 0; j < m.cols(); ++j)
                {
                    out[i * m.cols() + j] = m(i, j);
                }
            }
        }
    }  // namespace detail

    template <int N>
    gafro::Motor<double> ManipulatorImpl<N>::eeMotor(const double *q) const
    {
        return manipulator_.getEEMotor(detail::joints<N>(q));
    }

    template <int N>
    gafro::Motor<double> ManipulatorImpl<N>::jointMotor(int i, const double *q) const
    {
        return manipulator_.getJointMotor(i, detail::joints<N>(q));
    }

    template <int N>
    void ManipulatorImpl<N>::jacobian(const double *q, gafro::ReferenceFrame frame, double *out) const
    {
        detail::writeMatrix(manipulator_.getJacobian(detail::joints<N>(q), frame), out);
    }

    template <int N>
    void ManipulatorImpl<N>::analyticJacobian(const double *q, double *out) const
    {
        detail::writeMatrix(manipulator_.getEEAnalyticJacobian(detail::joints<N>(q)), out);
    }

    template <int N>
    void ManipulatorImpl<N>::torques(const double *q, const double *dq, const double *ddq, const Eigen::Vector3d &gravity,
                                     const gafro::Wrench<double> *end_effector_wrench, double *out) const
    {
        detail::writeVector<N>(manipulator_.computeJointTorques(detail::joints<N>(q), detail::joints<N>(dq), detail::joints<N>(ddq), gravity, end_effector_wrench), out);
    }

    template <int N>
    void ManipulatorImpl<N>::accelerations(const double *q, const double *dq, const double *tau, const Eigen::Vector3d &gravity,
                                           const gafro::Wrench<double> *end_effector_wrench, double *out) const
    {
        detail::writeVector<N>(manipulator_.computeJointAccelerations(detail::joints<N>(q), detail::joints<N>(dq), detail::joints<N>(tau),
                                                                         gravity, end_effector_wrench), out);
    }

    template <int N>
    void ManipulatorImpl<N>::massMatrix(const double *q, double *out) const
    {
        detail::writeMatrix(manipulator_.getMassMatrix(detail::joints<N>(q)), out);
    }

    template <int N>
    void ManipulatorImpl<N>::randomConfiguration(std::uint64_t seed, double *out) const
    {
        detail::writeVector<N>(manipulator_.getRandomConfiguration(seed), out);
    }

    template <int N>
    void ManipulatorImpl<N>::randomConfigurations(std::uint64_t seed, Eigen::Index n, double *out) const
    {
        std::mt19937_64 generator(seed);
        for (Eigen::Index k = 0; k < n; ++k)
        {
            detail::writeVector<N>(manipulator_.getRandomConfiguration(generator), out + k * N);
        }
    }

    template <int N>
    void ManipulatorImpl<N>::eeMotors(const double *q, Eigen::Index n, double *out) const
    {
        for (Eigen::Index k = 0; k < n; ++k)
        {
            detail::writeMatrix(manipulator_.getEEMotor(detail::joints<N>(q + k * N)).toTransformationMatrix(), out + 16 * k);
        }
    }

    template <int N>
    void ManipulatorImpl<N>::eeMotorCoefficients(const double *q, Eigen::Index n, double *out) const
    {
        for (Eigen::Index k = 0; k < n; ++k)
        {
            Eigen::Map<Eigen::Matrix<double, 8, 1>>(out + 8 * k) = manipulator_.getEEMotor(detail::joints<N>(q + k * N)).vector();
        }
    }

    template <int N>
    void ManipulatorImpl<N>::jacobians(const double *q, Eigen::Index n, gafro::ReferenceFrame frame, double *out) const
    {
        for (Eigen::Index k = 0; k < n; ++k)
        {
            detail::writeMatrix(manipulator_.getJacobian(detail::joints<N>(q + k * N), frame), out + 6 * N * k);
        }
    }

    template <int N>
    void ManipulatorImpl<N>::analyticJacobians(const double *q, Eigen::Index n, double *out) const
    {
        for (Eigen::Index k = 0; k < n; ++k)
        {
            detail::writeMatrix(manipulator_.getEEAnalyticJacobian(detail::joints<N>(q + k * N)), out + 8 * N * k);
        }
    }

    template <int N>
    void ManipulatorImpl<N>::torquesBatch(const double *q, const double *dq, const double *ddq, Eigen::Index n, const Eigen::Vector3d &gravity,
                                          double *out) const
    {
        for (Eigen::Index k = 0; k < n; ++k)
        {
            detail::writeVector<N>(manipulator_.computeJointTorques(detail::joints<N>(q + k * N), detail::joints<N>(dq + k * N),
                                                                               detail::joints<N>(ddq + k * N), gravity), out + k * N);
        }
    }

    template <int N>
    void ManipulatorImpl<N>::accelerationsBatch(const double *q, const double *dq, const double *tau, Eigen::Index n, const Eigen::Vector3d &gravity,
                                                double *out) const
    {
        for (Eigen::Index k = 0; k < n; ++k)
        {
            detail::writeVector<N>(manipulator_.computeJointAccelerations(
              detail::joints<N>(q + k * N), detail::joints<N>(dq + k * N), detail::joints<N>(tau + k * N), gravity), out + k * N);
        }
    }

    template <int N>
    void ManipulatorImpl<N>::massMatrices(const double *q, Eigen::Index n, double *out) const
    {
        for (Eigen::Index k = 0; k < n; ++k)
        {
            detail::writeMatrix(manipulator_.getMassMatrix(detail::joints<N>(q + k * N)), out + N * N * k);
        }
    }

    template <int N>
    std::unique_ptr<AnyManipulator> makeManipulatorOf(gafro::System<double> system, const std::string &end_effector_joint)
    {
        return std::make_unique<ManipulatorImpl<N>>(gafro::Manipulator<double, N>(std::move(system), end_effector_joint));
    }

}  // namespace gafro_python

/// The explicit instantiations of one N, for a manipulator_dof_*.cpp.
#define GAFRO_PYTHON_INSTANTIATE_MANIPULATOR(N)                                                                                            \
    template class gafro_python::ManipulatorImpl<N>;                                                                                       \
    template std::unique_ptr<gafro_python::AnyManipulator> gafro_python::makeManipulatorOf<N>(gafro::System<double>, const std::string &);
