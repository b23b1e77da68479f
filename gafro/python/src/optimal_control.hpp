// Optimal control of the fixed-size Franka Emika Panda (gafro.FrankaEmikaRobot, ManipulatorImpl<7>): the shooting problem
// of a SingleManipulatorTarget solved by box-FDDP, and model predictive control with it. Compiled in
// optimal_control_panda.cpp, apart from the bindings (optimal_control.cpp), as the inverse kinematics are; plain C++
// that includes no pybind11.
#pragma once

#include "manipulator.hpp"

#include <limits>
#include <memory>
#include <vector>

namespace gafro_python
{
    using ShootingCostWeights = gafro::ShootingCostWeights<double>;
    using ShootingProblemOptions = gafro::ShootingProblemOptions<double>;
    using ModelPredictiveControlOptions = gafro::ModelPredictiveControlOptions<double>;

    /// gafro::BoxFddpResult with run-time sizes: the states and the controls one row per node.
    struct OptimalControlSolution
    {
        gafro::OptimalControlStatus status = gafro::OptimalControlStatus::invalid_input;
        int iterations = 0;
        std::vector<double> costs;
        /// (nodes + 1) x 2 dof: the states (q, v).
        Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> xs;
        /// nodes x dof: the torques.
        Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> us;
        double cost = std::numeric_limits<double>::infinity();
        double gap = std::numeric_limits<double>::infinity();
        bool feasible = false;
        /// |r| of the task at the last state (infinity without states).
        double residual = std::numeric_limits<double>::infinity();
        gafro::OptimalControlTimings timings;

        [[nodiscard]] bool converged() const
        {
            return status == gafro::OptimalControlStatus::converged;
        }
    };

    /// Whether the optimal control is compiled for the manipulator: the fixed-size Panda (7 joints).
    bool hasOptimalControl(const AnyManipulator &manipulator);

    /// Box-FDDP on the shooting problem of the tool/target pair from the state x0 = (q, v) (2 dof entries), from the
    /// problem's task warm start. std::invalid_argument for a manipulator without optimal control, an x0 of another size,
    /// a pair without a residual or options the problem refuses.
    OptimalControlSolution solveOptimalControl(const AnyManipulator &manipulator, const ToolPrimitive &tool, const TargetPrimitive &target,
                                               const Eigen::VectorXd &x0, const ShootingProblemOptions &options,
                                               const gafro::BoxFddpOptions<double> &solver);

    /// gafro::ModelPredictiveControl of one tool/target pair, behind run-time sizes.
    class AnyModelPredictiveControl
    {
      public:
        virtual ~AnyModelPredictiveControl() = default;

        /// One tick from the measured state x (2 dof entries) towards the task of tool and target, which have the types of
        /// the pair the controller was made for (std::invalid_argument otherwise): the torques (dof entries).
        virtual Eigen::VectorXd step(const Eigen::VectorXd &x, const ToolPrimitive &tool, const TargetPrimitive &target) = 0;
        /// The solve of the last tick.
        [[nodiscard]] virtual OptimalControlSolution lastResult() const = 0;
        [[nodiscard]] virtual int ticks() const = 0;
        virtual void reset() = 0;
    };

    /// The controller of the tool/target pair from x0, which keeps the manipulator alive; std::invalid_argument as
    /// solveOptimalControl.
    std::unique_ptr<AnyModelPredictiveControl> makeModelPredictiveControl(std::shared_ptr<const AnyManipulator> manipulator,
                                                                          const ToolPrimitive &tool, const TargetPrimitive &target,
                                                                          const Eigen::VectorXd &x0, const ShootingProblemOptions &problem_options,
                                                                          const ModelPredictiveControlOptions &options);

}  // namespace gafro_python
