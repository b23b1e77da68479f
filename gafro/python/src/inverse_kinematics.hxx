// The inverse kinematics of ManipulatorImpl<N>: towards poses and, with SingleManipulatorTarget, towards target
// primitives, for every tool/target pair the C++ cost has.
#pragma once

#include "manipulator.hxx"

#include <stdexcept>


namespace gafro_python
{
    namespace detail
    {
        template <int N>
        InverseKinematicsSolution solution(const gafro::InverseKinematicsResult<double, N> &result)
        {
            InverseKinematicsSolution s;
            s.status = result.status;
            s.q = result.q;
            s.iterations = result.iterations;
            s.residual = result.residual;
            s.restarts = result.restarts;
            return s;
        }

        /// Calls f(tool, target) with the primitives' own types for the pairs that have a residual; throws for the others.
        template <class F>
        void visitPair(const ToolPrimitive &tool, const TargetPrimitive &target, F &&f)
        {
            std::visit(
              [&f](const auto &a, const auto &b) {
                  using Tool = std::remove_cvref_t<decltype(a)>;
                  using Target = std::remove_cvref_t<decltype(b)>;
                  if constexpr (gafro::detail::TargetResidual<double, Tool, Target>::size() > 0)
                  {
                      f(a, b);
                  }
                  else
                  {
                      throw std::invalid_argument("SingleManipulatorTarget: this pair of tool and target primitives has no residual");
                  }
              },
              tool, target);
        }
    }  // namespace detail

    template <int N>
    InverseKinematicsSolution ManipulatorImpl<N>::solvePose(const gafro::Motor<double> &target, const double *q0,
                                                            const InverseKinematicsOptions &options) const
    {
        return detail::solution<N>(gafro::solveInverseKinematics(manipulator_, target, detail::joints<N>(q0, dof()), options));
    }

    template <int N>
    InverseKinematicsSolution ManipulatorImpl<N>::solvePrimitive(const ToolPrimitive &tool, const TargetPrimitive &target, const double *q0,
                                                                 const InverseKinematicsOptions &options) const
    {
        InverseKinematicsSolution s;
        detail::visitPair(tool, target, [&](const auto &a, const auto &b) {
            using Cost = gafro::SingleManipulatorTarget<double, N, std::remove_cvref_t<decltype(a)>, std::remove_cvref_t<decltype(b)>>;
            const Cost cost(manipulator_, a, b);
            s = detail::solution<N>(gafro::solveInverseKinematics(manipulator_, cost, detail::joints<N>(q0, dof()), options));
        });
        return s;
    }

    template <int N>
    void ManipulatorImpl<N>::primitiveError(const ToolPrimitive &tool, const TargetPrimitive &target, const double *q, Eigen::VectorXd &error,
                                            Eigen::MatrixXd *jacobian) const
    {
        detail::visitPair(tool, target, [&](const auto &a, const auto &b) {
            using Cost = gafro::SingleManipulatorTarget<double, N, std::remove_cvref_t<decltype(a)>, std::remove_cvref_t<decltype(b)>>;
            const Cost cost(manipulator_, a, b);
            typename Cost::Residual r;
            typename Cost::Jacobian j;
            cost.getErrorAndJacobian(detail::joints<N>(q, dof()), r, j);
            error = r;
            if (jacobian)
            {
                *jacobian = j;
            }
        });
    }

    template <int N>
    InverseKinematicsBatch ManipulatorImpl<N>::solvePoseBatch(const std::vector<gafro::Motor<double>> &targets, const double *q0, bool shared_start,
                                                              const InverseKinematicsOptions &options) const
    {
        const auto n = static_cast<Eigen::Index>(targets.size());
        InverseKinematicsBatch batch;
        batch.status.resize(n);
        batch.q.resize(n, dof());
        batch.iterations.resize(n);
        batch.residual.resize(n);
        batch.restarts.resize(n);
        for (Eigen::Index k = 0; k < n; ++k)
        {
            const auto result =
              gafro::solveInverseKinematics(manipulator_, targets[k], detail::joints<N>(q0 + (shared_start ? 0 : k * dof()), dof()), options);
            batch.status[k] = static_cast<int>(result.status);
            batch.q.row(k) = result.q.transpose();
            batch.iterations[k] = result.iterations;
            batch.residual[k] = result.residual;
            batch.restarts[k] = result.restarts;
        }
        return batch;
    }

}  // namespace gafro_python

/// The explicit instantiations of one N, for an inverse_kinematics_dof_*.cpp.
#define GAFRO_PYTHON_INSTANTIATE_INVERSE_KINEMATICS(N)                                                                                     \
    template gafro_python::InverseKinematicsSolution gafro_python::ManipulatorImpl<N>::solvePose(                                           \
      const gafro::Motor<double> &, const double *, const gafro_python::InverseKinematicsOptions &) const;                                  \
    template gafro_python::InverseKinematicsSolution gafro_python::ManipulatorImpl<N>::solvePrimitive(                                      \
      const gafro_python::ToolPrimitive &, const gafro_python::TargetPrimitive &, const double *,                                          \
      const gafro_python::InverseKinematicsOptions &) const;                                                                              \
    template void gafro_python::ManipulatorImpl<N>::primitiveError(const gafro_python::ToolPrimitive &,                                    \
                                                                   const gafro_python::TargetPrimitive &, const double *,                  \
                                                                   Eigen::VectorXd &, Eigen::MatrixXd *) const;                            \
    template gafro_python::InverseKinematicsBatch gafro_python::ManipulatorImpl<N>::solvePoseBatch(                                        \
      const std::vector<gafro::Motor<double>> &, const double *, bool, const gafro_python::InverseKinematicsOptions &) const;
