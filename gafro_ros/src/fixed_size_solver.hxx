// The definitions of FixedSizeSolver<N>, instantiated once per N in its own translation unit (generated
// by CMake) so that the seven sizes compile in parallel.
#pragma once

#include <gafro/optimization.hpp>
#include <limits>
#include <gafro_ros/inverse_kinematics_solver.hpp>

namespace gafro_ros
{
    namespace detail
    {
        template <int N>
        InverseKinematicsSolution toSolution(const gafro::InverseKinematicsResult<double, N> &result)
        {
            InverseKinematicsSolution solution;
            solution.status = statusName(result.status);
            solution.q = result.q;
            solution.residual = result.residual;
            solution.iterations = result.iterations;
            return solution;
        }
    }  // namespace detail

    template <int N>
    FixedSizeSolver<N>::FixedSizeSolver(const gafro::System<double> &system, const std::string &end_effector_joint)
      : manipulator_(system, end_effector_joint)
    {}

    template <int N>
    InverseKinematicsSolution FixedSizeSolver<N>::solve(const gafro::Motor<double> &target, const Eigen::VectorXd &seed,
                                                        const gafro::InverseKinematicsOptions<double> &options) const
    {
        const Eigen::Matrix<double, N, 1> q0 = seed;
        return detail::toSolution<N>(gafro::solveInverseKinematics(manipulator_, target, q0, options));
    }

    template <int N>
    InverseKinematicsSolution FixedSizeSolver<N>::solve(const ToolPrimitive &tool, const TargetPrimitive &target, const Eigen::VectorXd &seed,
                                                        const gafro::InverseKinematicsOptions<double> &options) const
    {
        const Eigen::Matrix<double, N, 1> q0 = seed;
        return std::visit(
          [&](const auto &t, const auto &x) {
              using Tool = std::decay_t<decltype(t)>;
              using Target = std::decay_t<decltype(x)>;
              if constexpr (gafro::detail::TargetResidual<double, Tool, Target>::size() > 0)
              {
                  const gafro::SingleManipulatorTarget<double, N, Tool, Target> cost(manipulator_, t, x);
                  return detail::toSolution<N>(gafro::solveInverseKinematics(manipulator_, cost, q0, options));
              }
              else
              {
                  InverseKinematicsSolution unsupported;
                  unsupported.status = "invalid_input";
                  unsupported.q = seed;
                  unsupported.residual = std::numeric_limits<double>::infinity();
                  return unsupported;
              }
          },
          tool, target);
    }

    template <int N>
    gafro::Motor<double> FixedSizeSolver<N>::getEEMotor(const Eigen::VectorXd &q) const
    {
        return manipulator_.getEEMotor(Eigen::Matrix<double, N, 1>(q));
    }

    template <int N>
    const gafro::Manipulator<double, N> &FixedSizeSolver<N>::manipulator() const
    {
        return manipulator_;
    }

}  // namespace gafro_ros
