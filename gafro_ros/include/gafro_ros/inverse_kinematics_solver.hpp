// Inverse kinematics of a manipulator whose number of joints is known only at run time (a robot_description).
#pragma once

#include <Eigen/Core>
#include <gafro/optimization/InverseKinematics.hpp>
#include <gafro/robot/Manipulator.hpp>
#include <gafro_ros/primitives.hpp>
#include <string>
#include <vector>

namespace gafro_ros
{
    struct InverseKinematicsSolution
    {
        /// converged, iteration_limit, stalled or invalid_input (the names of the service's status field).
        std::string status;
        Eigen::VectorXd q;
        double residual = 0;
        int iterations = 0;
        bool success() const
        {
            return status == "converged";
        }
    };

    /// Inverse kinematics of the chain from a system's root to an end-effector joint, any number of joints (a
    /// gafro::Manipulator<double, Eigen::Dynamic>). Joint vectors are ordered as getJointNames().
    class ManipulatorSolver
    {
      public:
        /// Moving joints off the chain (a gripper's fingers) are held at 0, or at the limit nearest to 0, and
        /// followers at their coupled value (gafro::holdingJointsOffChain): getHeldJoints() names them. Throws
        /// std::invalid_argument naming the joint when the system has no such joint or the chain to it has no
        /// moving joint.
        ManipulatorSolver(const gafro::System<double> &system, const std::string &end_effector_joint);

        int getDoF() const;
        const std::vector<std::string> &getJointNames() const;
        const std::string &getRootLink() const;
        const std::string &getEEJoint() const;
        /// The end-effector frame's link (the end-effector joint's child).
        const std::string &getEELink() const;
        /// The moving joints off the chain and the positions they are held at.
        const std::vector<std::string> &getHeldJoints() const;
        const std::vector<double> &getHeldPositions() const;
        const Eigen::VectorXd &getJointLimitsMin() const;
        const Eigen::VectorXd &getJointLimitsMax() const;
        /// q clamped into the joint limits.
        Eigen::VectorXd clampToLimits(const Eigen::VectorXd &q) const;
        /// The middle of the limits (0 for a joint without finite limits).
        Eigen::VectorXd getNeutralConfiguration() const;

        gafro::Motor<double> getEEMotor(const Eigen::VectorXd &q) const;

        /// Towards a pose of the end-effector frame, from `seed` (clamped into the limits first).
        InverseKinematicsSolution solve(const gafro::Motor<double> &target, const Eigen::VectorXd &seed,
                                        const gafro::InverseKinematicsOptions<double> &options) const;
        /// A tool primitive carried by the end effector (in its frame) onto a target primitive (in the root frame). An
        /// unsupported pair (a multivector among them) throws std::invalid_argument saying which pairs are supported, an
        /// imaginary target (a negative squared radius) std::invalid_argument too; the node answers both invalid_input.
        InverseKinematicsSolution solve(const Primitive &tool, const Primitive &target, const Eigen::VectorXd &seed,
                                        const gafro::InverseKinematicsOptions<double> &options) const;

        /// The end-effector joint a system suggests: its only leaf joint (a joint whose child link has no
        /// child), when there is exactly one. Throws std::invalid_argument listing the leaves otherwise.
        static std::string onlyLeafJoint(const gafro::System<double> &system);

        /// The chain's manipulator (its off-chain joints fixed at their held positions).
        const gafro::Manipulator<double, Eigen::Dynamic> &manipulator() const;

      private:
        /// Before manipulator_: the system it is made of has the held joints fixed.
        std::vector<std::string> held_;
        std::vector<double> held_positions_;
        gafro::Manipulator<double, Eigen::Dynamic> manipulator_;
        std::vector<std::string> joint_names_;
        std::string root_, ee_joint_, ee_link_;
        Eigen::VectorXd lower_, upper_;
    };

    /// The service's name of a solver status.
    const char *statusName(gafro::InverseKinematicsStatus status);

}  // namespace gafro_ros
