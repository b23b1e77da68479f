// The kinematics and dynamics of ManipulatorImpl<N>, single calls and batches.
#pragma once

#include "manipulator.hpp"

#include <map>
#include <random>

namespace gafro_python
{
    template <int N>
    ManipulatorImpl<N>::ManipulatorImpl(gafro::Manipulator<double, N> manipulator) : manipulator_(std::move(manipulator))
    {}

    template <int N>
    int ManipulatorImpl<N>::dof() const
    {
        return manipulator_.dof();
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
        /// The n joint values at q (n is N for a fixed N).
        template <int N>
        Eigen::Matrix<double, N, 1> joints(const double *q, int n)
        {
            return Eigen::Map<const Eigen::Matrix<double, N, 1>>(q, n);
        }

        template <int N>
        void writeVector(const Eigen::Matrix<double, N, 1> &v, double *out)
        {
            for (Eigen::Index i = 0; i < v.size(); ++i)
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
        return manipulator_.getEEMotor(detail::joints<N>(q, dof()));
    }

    template <int N>
    gafro::Motor<double> ManipulatorImpl<N>::jointMotor(int i, const double *q) const
    {
        return manipulator_.getJointMotor(i, detail::joints<N>(q, dof()));
    }

    template <int N>
    void ManipulatorImpl<N>::jacobian(const double *q, gafro::ReferenceFrame frame, double *out) const
    {
        detail::writeMatrix(manipulator_.getJacobian(detail::joints<N>(q, dof()), frame), out);
    }

    template <int N>
    void ManipulatorImpl<N>::analyticJacobian(const double *q, double *out) const
    {
        detail::writeMatrix(manipulator_.getEEAnalyticJacobian(detail::joints<N>(q, dof())), out);
    }

    namespace detail
    {
        /// The end effector's wrench as System takes it: by the end-effector link's name (none: no wrench).
        inline std::map<std::string, gafro::Wrench<double>> endEffectorWrenches(const gafro::System<double> &system, const std::string &joint,
                                                                                 const gafro::Wrench<double> *wrench)
        {
            std::map<std::string, gafro::Wrench<double>> out;
            if (wrench != nullptr)
            {
                out.emplace(system.getJoint(joint).getChildLink(), *wrench);
            }
            return out;
        }
    }  // namespace detail

    template <int N>
    void ManipulatorImpl<N>::torques(const double *q, const double *dq, const double *ddq, const Eigen::Vector3d &gravity,
                                     const gafro::Wrench<double> *end_effector_wrench, double *out) const
    {
        const Vector a = detail::joints<N>(q, dof()), b = detail::joints<N>(dq, dof()), c = detail::joints<N>(ddq, dof());
        if constexpr (N == Eigen::Dynamic)
        {
            detail::writeVector<N>(manipulator_.computeJointTorques(a, b, c, gravity,
                                                                   detail::endEffectorWrenches(manipulator_, manipulator_.getEEJoint(), end_effector_wrench)),
                                   out);
        }
        else
        {
            detail::writeVector<N>(manipulator_.computeJointTorques(a, b, c, gravity, end_effector_wrench), out);
        }
    }

    template <int N>
    void ManipulatorImpl<N>::accelerations(const double *q, const double *dq, const double *tau, const Eigen::Vector3d &gravity,
                                           const gafro::Wrench<double> *end_effector_wrench, double *out) const
    {
        const Vector a = detail::joints<N>(q, dof()), b = detail::joints<N>(dq, dof()), c = detail::joints<N>(tau, dof());
        if constexpr (N == Eigen::Dynamic)
        {
            detail::writeVector<N>(manipulator_.computeJointAccelerations(
                                     a, b, c, gravity, detail::endEffectorWrenches(manipulator_, manipulator_.getEEJoint(), end_effector_wrench)),
                                   out);
        }
        else
        {
            detail::writeVector<N>(manipulator_.computeJointAccelerations(a, b, c, gravity, end_effector_wrench), out);
        }
    }

    template <int N>
    void ManipulatorImpl<N>::massMatrix(const double *q, double *out) const
    {
        detail::writeMatrix(manipulator_.getMassMatrix(detail::joints<N>(q, dof())), out);
    }

    template <int N>
    void ManipulatorImpl<N>::torquesDerivatives(const double *q, const double *dq, const double *ddq, const Eigen::Vector3d &gravity,
                                                const gafro::Wrench<double> *end_effector_wrench, double *tau, double *dtau_dq, double *dtau_dv) const
    {
        const Vector a = detail::joints<N>(q, dof()), b = detail::joints<N>(dq, dof()), c = detail::joints<N>(ddq, dof());
        gafro::JointTorquesDerivatives<double, N> d;
        if constexpr (N == Eigen::Dynamic)
        {
            d = manipulator_.computeJointTorquesDerivatives(
              a, b, c, gravity, detail::endEffectorWrenches(manipulator_, manipulator_.getEEJoint(), end_effector_wrench));
        }
        else
        {
            d = manipulator_.computeJointTorquesDerivatives(a, b, c, gravity, end_effector_wrench);
        }
        detail::writeVector<N>(d.tau, tau);
        detail::writeMatrix(d.dq, dtau_dq);
        detail::writeMatrix(d.dv, dtau_dv);
    }

    template <int N>
    void ManipulatorImpl<N>::accelerationsDerivatives(const double *q, const double *dq, const double *tau, const Eigen::Vector3d &gravity,
                                                      const gafro::Wrench<double> *end_effector_wrench, double *ddq, double *dddq_dq, double *dddq_dv,
                                                      double *dddq_dtau) const
    {
        const Vector a = detail::joints<N>(q, dof()), b = detail::joints<N>(dq, dof()), c = detail::joints<N>(tau, dof());
        gafro::JointAccelerationsDerivatives<double, N> d;
        if constexpr (N == Eigen::Dynamic)
        {
            d = manipulator_.computeJointAccelerationsDerivatives(
              a, b, c, gravity, detail::endEffectorWrenches(manipulator_, manipulator_.getEEJoint(), end_effector_wrench));
        }
        else
        {
            d = manipulator_.computeJointAccelerationsDerivatives(a, b, c, gravity, end_effector_wrench);
        }
        detail::writeVector<N>(d.ddq, ddq);
        detail::writeMatrix(d.dq, dddq_dq);
        detail::writeMatrix(d.dv, dddq_dv);
        detail::writeMatrix(d.dtau, dddq_dtau);
    }

    template <int N>
    void ManipulatorImpl<N>::massMatrixInverse(const double *q, double *out) const
    {
        detail::writeMatrix(manipulator_.computeMinverse(detail::joints<N>(q, dof())), out);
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
            detail::writeVector<N>(manipulator_.getRandomConfiguration(generator), out + k * dof());
        }
    }

    template <int N>
    void ManipulatorImpl<N>::eeMotors(const double *q, Eigen::Index n, double *out) const
    {
        for (Eigen::Index k = 0; k < n; ++k)
        {
            detail::writeMatrix(manipulator_.getEEMotor(detail::joints<N>(q + k * dof(), dof())).toTransformationMatrix(), out + 16 * k);
        }
    }

    template <int N>
    void ManipulatorImpl<N>::eeMotorCoefficients(const double *q, Eigen::Index n, double *out) const
    {
        for (Eigen::Index k = 0; k < n; ++k)
        {
            Eigen::Map<Eigen::Matrix<double, 8, 1>>(out + 8 * k) = manipulator_.getEEMotor(detail::joints<N>(q + k * dof(), dof())).vector();
        }
    }

    template <int N>
    void ManipulatorImpl<N>::jacobians(const double *q, Eigen::Index n, gafro::ReferenceFrame frame, double *out) const
    {
        for (Eigen::Index k = 0; k < n; ++k)
        {
            detail::writeMatrix(manipulator_.getJacobian(detail::joints<N>(q + k * dof(), dof()), frame), out + 6 * dof() * k);
        }
    }

    template <int N>
    void ManipulatorImpl<N>::analyticJacobians(const double *q, Eigen::Index n, double *out) const
    {
        for (Eigen::Index k = 0; k < n; ++k)
        {
            detail::writeMatrix(manipulator_.getEEAnalyticJacobian(detail::joints<N>(q + k * dof(), dof())), out + 8 * dof() * k);
        }
    }

    template <int N>
    void ManipulatorImpl<N>::torquesBatch(const double *q, const double *dq, const double *ddq, Eigen::Index n, const Eigen::Vector3d &gravity,
                                          double *out) const
    {
        for (Eigen::Index k = 0; k < n; ++k)
        {
            detail::writeVector<N>(manipulator_.computeJointTorques(detail::joints<N>(q + k * dof(), dof()), detail::joints<N>(dq + k * dof(), dof()),
                                                                               detail::joints<N>(ddq + k * dof(), dof()), gravity), out + k * dof());
        }
    }

    template <int N>
    void ManipulatorImpl<N>::accelerationsBatch(const double *q, const double *dq, const double *tau, Eigen::Index n, const Eigen::Vector3d &gravity,
                                                double *out) const
    {
        for (Eigen::Index k = 0; k < n; ++k)
        {
            detail::writeVector<N>(manipulator_.computeJointAccelerations(
              detail::joints<N>(q + k * dof(), dof()), detail::joints<N>(dq + k * dof(), dof()), detail::joints<N>(tau + k * dof(), dof()), gravity), out + k * dof());
        }
    }

    template <int N>
    void ManipulatorImpl<N>::massMatrices(const double *q, Eigen::Index n, double *out) const
    {
        for (Eigen::Index k = 0; k < n; ++k)
        {
            detail::writeMatrix(manipulator_.getMassMatrix(detail::joints<N>(q + k * dof(), dof())), out + dof() * dof() * k);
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
