// Optimal control of a manipulator whose chain comes from a robot_description: reaching motions planned by box-FDDP
// and model predictive control, on the fixed-size dynamics of gafro::Manipulator<double, N>.
#pragma once

#include <Eigen/Core>
#include <gafro/algebra/cga/Motor.hpp>
#include <gafro_ros/inverse_kinematics_solver.hpp>
#include <gafro_ros/primitives.hpp>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace gafro_ros
{
    /// The horizon and the iterations of a planned reaching motion.
    struct ReachingMotionOptions
    {
        int nodes = 100;          ///< control intervals, at least 1
        double dt = 0.01;         ///< their length (s), positive
        int max_iterations = 50;  ///< box-FDDP iterations, at least 1
    };

    /// A reaching motion: the states at the times k dt, k = 0..nodes (columns 0..nodes), and the torques that act over
    /// each interval. Every matrix is empty when the solver refused the problem (status invalid_input).
    struct ReachingMotion
    {
        /// converged, iteration_limit, stalled or invalid_input: how box-FDDP ended (named as the services name it).
        std::string status = "invalid_input";
        /// Every gap of the dynamics closed: the states are the rollout of the torques.
        bool feasible = false;
        Eigen::MatrixXd positions;      ///< dof x (nodes + 1); column 0 is the start
        Eigen::MatrixXd velocities;     ///< dof x (nodes + 1)
        Eigen::MatrixXd accelerations;  ///< dof x nodes: (v_{k+1} - v_k) / dt, the integrator's accelerations
        Eigen::MatrixXd torques;        ///< dof x nodes, within the effort limits
        double cost = std::numeric_limits<double>::infinity();
        int iterations = 0;
        /// |r| of the task at the last state.
        double residual = std::numeric_limits<double>::infinity();
    };

    /// The controller of ManipulatorOptimalControl::track, fixed at its first tick.
    struct TrackingOptions
    {
        int nodes = 100;   ///< the receding horizon's control intervals
        double dt = 0.01;  ///< one tick (s)
        int iterations_per_tick = 1;
        int first_tick_iterations = 20;
    };

    /// One tick of model predictive control.
    struct TrackingTick
    {
        /// How the tick's box-FDDP iterations ended (ReachingMotion::status's names).
        std::string status = "invalid_input";
        int iterations = 0;
        /// dof x nodes: the controller's torques from now on, column 0 for the tick that starts now (one column only
        /// when the tick's solve failed: the previous solution's control).
        Eigen::MatrixXd torques;
        /// dof x (nodes + 1): the positions the controller predicts over its horizon (empty when the solve failed).
        Eigen::MatrixXd positions;
        /// |r| of the task at the measured state.
        double residual = std::numeric_limits<double>::infinity();
    };

    namespace detail
    {
        /// The fixed-size model of the chain (defined with the solver's code, in optimal_control.cpp).
        struct OptimalControlModel;
    }  // namespace detail

    /// Optimal control of the chain from a system's root to an end-effector joint, with torques within the effort limits
    /// of the robot file: the same chain as ManipulatorSolver's (the moving joints off it held), its dynamics those of a
    /// gafro::Manipulator<double, N> (gafro::ManipulatorShootingProblem, BoxFddp and ModelPredictiveControl need a
    /// compile-time N). Joint vectors are ordered as getJointNames(); the task is gafro::SingleManipulatorTarget of any
    /// tool/target pair it has (checkReachable). Gravity is (0, 0, -9.81) in the root frame.
    class ManipulatorOptimalControl
    {
      public:
        /// Throws std::invalid_argument naming the number of joints of the chain when it has a number this class is not
        /// compiled for (supportedJointCounts()), and ManipulatorSolver's errors. The system needs the inertias of its
        /// links (a robot file loaded with an inertia policy other than ignore).
        ManipulatorOptimalControl(const gafro::System<double> &system, const std::string &end_effector_joint);
        ~ManipulatorOptimalControl();
        /// The fixed-size model keeps references to its own manipulator: the object stays where it was made.
        ManipulatorOptimalControl(const ManipulatorOptimalControl &) = delete;
        ManipulatorOptimalControl &operator=(const ManipulatorOptimalControl &) = delete;

        /// The numbers of joints of the chains it is compiled for, as a refusal names them ("7").
        static std::string supportedJointCounts();

        /// The chain's kinematics: joint names, root and end-effector links, the joints held off the chain, limits.
        const ManipulatorSolver &chain() const;
        int getDoF() const;
        const std::vector<std::string> &getJointNames() const;

        /// Plans the motion from the state (q0, v0) that brings the tool (in the end-effector frame) onto the target (in
        /// the root frame) at its last node: box-FDDP from its warm start (the task's inverse kinematics and a quintic
        /// in joint space towards it), the cost gafro::ShootingCostWeights' defaults with the start at rest as the
        /// posture reference. Throws std::invalid_argument for a pair checkReachable refuses, a state of the wrong size
        /// or not finite, or options out of their ranges. Const and thread-safe: plans may run beside track().
        ReachingMotion plan(const Primitive &tool, const Primitive &target, const Eigen::VectorXd &q0, const Eigen::VectorXd &v0,
                            const ReachingMotionOptions &options) const;

        /// One tick of model predictive control (gafro::ModelPredictiveControl) from the measured state (q, v) towards
        /// the target: the first tick after construction or resetTracking() makes the controller, with `options` and
        /// `posture` at rest as its posture reference, and starts from rest; the later ticks keep both and start from
        /// the previous solution. Throws std::invalid_argument as plan() does. Not thread-safe with itself.
        TrackingTick track(const Primitive &tool, const Primitive &target, const Eigen::VectorXd &q, const Eigen::VectorXd &v,
                           const Eigen::VectorXd &posture, const TrackingOptions &options);
        /// Forgets the controller: the next track() makes it anew.
        void resetTracking();

        /// The plant of the closed loop: (q, v) one step of dt further under the torques u, by the forward dynamics
        /// and the semi-implicit Euler integrator the plans use. Throws std::invalid_argument for vectors of the wrong
        /// size. Thread-safe.
        void simulate(Eigen::VectorXd &q, Eigen::VectorXd &v, const Eigen::VectorXd &u, double dt) const;

      private:
        ManipulatorSolver chain_;
        std::unique_ptr<detail::OptimalControlModel> model_;
    };

}  // namespace gafro_ros
