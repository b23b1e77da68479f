// Inverse kinematics: bounded Levenberg-Marquardt over the joint vector.
#pragma once

#include <cstdint>
#include <limits>
#include <gafro/optimization/SingleManipulatorMotorCost.hpp>
#include <gafro/optimization/SingleManipulatorTarget.hpp>

namespace gafro
{
    enum class InverseKinematicsStatus
    {
        converged,        ///< |r| <= tolerance
        iteration_limit,  ///< max_iterations reached while the cost was still decreasing
        stalled,          ///< the cost stopped decreasing above the tolerance: a local minimum or an unreachable target
        invalid_input     ///< q0 not finite or outside the joint limits, a target that is not a motion, or a non-finite residual
    };

    const char *toString(InverseKinematicsStatus status);

    template <class T>
    struct InverseKinematicsOptions
    {
        int max_iterations = 100;
        /// Convergence: |r| <= tolerance.
        T tolerance = T(1e-10);
        /// Initial Levenberg-Marquardt damping (relative to the Gauss-Newton Hessian's largest diagonal entry).
        T initial_damping = T(1e-2);
        /// Largest change of any joint in one step (radians or metres): a trust region that keeps the
        /// linearisation meaningful far from the solution.
        T max_step = T(1.0);
        /// Further starts when a start does not converge: the first from the middle of the joint ranges, the
        /// others from random configurations within the limits (drawn with seed). Half of the reachable poses
        /// of a 7-joint arm are not reached from a random start alone: the limits hold it in a local minimum.
        int restarts = 50;
        /// When another start follows, a start still far from the target (|r| > far_residual) that has not
        /// halved 0.5 |r|^2 over the last progress_window accepted iterations is abandoned for it (status
        /// stalled), and so is one whose damping passes 1e6 there. Otherwise (near the target, where
        /// convergence can be slow but sure, and on the last start) a start ends at convergence, at
        /// max_iterations, or when its damping passes 1e12. progress_window = 0 switches the progress test off;
        /// far_residual = infinity switches both early ends off.
        int progress_window = 2;
        T far_residual = T(1e-3);
        /// A start has stalled when its damping passes max_damping (max_damping_far when it is far and another
        /// start follows: no step short enough to trust decreases the cost), or when an accepted step decreased
        /// 0.5 |r|^2 by less than the fraction min_relative_decrease (the cost is flat: a minimum above the
        /// tolerance).
        T max_damping = T(1e12);
        T max_damping_far = T(1e6);
        T min_relative_decrease = T(1e-9);
        /// The same fraction while |r| > far_residual, on every start: far from the target a cost that no longer
        /// falls by a useful fraction per step is at a minimum above the tolerance (an unreachable target), which
        /// then ends stalled instead of running to max_iterations.
        T min_relative_decrease_far = T(1e-4);
        /// Keeps every joint this far (radians or metres) inside its limits: the solver's box is the limits
        /// moved inwards by the margin on each side (a range narrower than twice the margin becomes its
        /// middle), and the start is clamped into it. 0 uses the limits as they are.
        T joint_limit_margin = T(0);
        std::uint64_t seed = 1;
    };

    template <class T, int N>
    struct InverseKinematicsResult
    {
        InverseKinematicsStatus status = InverseKinematicsStatus::invalid_input;
        Eigen::Matrix<T, N, 1> q = N == Eigen::Dynamic ? Eigen::Matrix<T, N, 1>() : Eigen::Matrix<T, N, 1>::Zero(N == Eigen::Dynamic ? 0 : N);
        /// Iterations of all starts together.
        int iterations = 0;
        /// |r| at q: above the tolerance unless converged, and +infinity for invalid input (so that a check of the
        /// residual alone never mistakes a failure for success).
        T residual = std::numeric_limits<T>::infinity();
        int restarts = 0;

        bool converged() const
        {
            return status == InverseKinematicsStatus::converged;
        }
    };

    /// Minimises 0.5 |r(q)|^2 of a cost (getErrorAndJacobian, residual_size, getManipulator) within the joint
    /// limits. Each iteration solves the damped Gauss-Newton system on the joints that are free: a joint at a
    /// limit whose gradient points out of the box is held there, and the step of the others is projected on
    /// the box. The returned q always lies within the limits and is never NaN.
    template <class T, int N, class Cost>
    InverseKinematicsResult<T, N> solveInverseKinematics(const Manipulator<T, N> &manipulator, const Cost &cost, const Eigen::Matrix<T, N, 1> &q0,
                                                         const InverseKinematicsOptions<T> &options = {});

    /// The same towards a target pose, with SingleManipulatorMotorCost. A target that is not a motion (not
    /// finite, a zero rotor part, or M ~M with an e123i part: see Motor::projected) is invalid input; a positive
    /// multiple of a unit motor is the same motion and is accepted.
    template <class T, int N>
    InverseKinematicsResult<T, N> solveInverseKinematics(const Manipulator<T, N> &manipulator, const Motor<T> &target,
                                                         const Eigen::Matrix<T, N, 1> &q0, const InverseKinematicsOptions<T> &options = {});

}  // namespace gafro
