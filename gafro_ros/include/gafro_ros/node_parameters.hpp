// What the nodes over a robot_description share: their parameters, the robot and the chain the parameters choose, the
// named start configuration, targets in any tf frame, and the whole robot's state for robot_state_publisher.
#pragma once

#include <Eigen/Core>
#include <gafro/algebra/cga/Motor.hpp>
#include <gafro/robot/SystemLoader.hpp>
#include <optional>
#include <ros/node_handle.h>
#include <sensor_msgs/JointState.h>
#include <stdexcept>
#include <string>
#include <tf2_ros/buffer.h>
#include <vector>

namespace gafro_ros
{
    /// The parameter `name` of `node`, `fallback` when it is not set. Throws std::invalid_argument naming it and what
    /// was `expected` when it is set but not a T, or when valid(value) is false.
    template <class T>
    T parameter(const ros::NodeHandle &node, const std::string &name, T fallback, bool (*valid)(T), const char *expected);

    /// The robot of the parameters: the URDF in robot_description (~robot_description_parameter names another), with
    /// the group states of its semantic description (~robot_description_semantic_parameter, default the description's
    /// name + "_semantic", optional) as named configurations. Its warnings, and mesh URIs of packages that are not
    /// installed, are logged with ROS_WARN after `who` ("inverse kinematics: ..."). Throws gafro::RobotFileError.
    gafro::System<double> loadRobotFromParameters(const ros::NodeHandle &node, const ros::NodeHandle &private_node,
                                                  const gafro::RobotFileOptions &options, const char *who);

    /// The chain the parameters choose: the part of the robot below ~base_link (default and "": its root link) and
    /// the end-effector joint ~end_effector_joint (default and "": the only leaf joint below ~base_link).
    struct ChainChoice
    {
        gafro::System<double> below;
        std::string end_effector_joint;
    };

    /// Throws std::invalid_argument naming the parameter for a link the robot does not have, or an end-effector joint
    /// that is not below the base link, and ManipulatorSolver::onlyLeafJoint's when there is no single leaf.
    ChainChoice chainFromParameters(const gafro::System<double> &robot, const ros::NodeHandle &private_node);

    /// The robot's joint vector (its independent joints) at the named configuration ~initial_configuration of the
    /// semantic description; without the parameter (or ""), "ready" where the robot has it, else none. Throws
    /// std::invalid_argument naming the nearest names for a given name the robot does not have.
    std::optional<Eigen::VectorXd> initialConfigurationFromParameters(const gafro::System<double> &robot, const ros::NodeHandle &private_node);

    /// The motor taking the frame `frame_id` to `root` at `stamp` (0: the latest), waiting at most `timeout`; the
    /// identity for "" and `root` itself (a leading '/' is ignored). Throws tf2::LookupException at once for a frame tf
    /// does not know, and tf2's exceptions when the transform does not come.
    gafro::Motor<double> lookupRootFromFrame(const tf2_ros::Buffer &buffer, const std::string &root, const std::string &frame_id,
                                             const ros::Time &stamp, const ros::Duration &timeout);

    /// Per independent joint of `robot` (getJointNames()): its index in `chain_joints`, or -1 off the chain.
    std::vector<int> chainIndex(const gafro::System<double> &robot, const std::vector<std::string> &chain_joints);

    /// The robot's independent joints at the middle of their limits (0 clamped into a range that is not finite).
    Eigen::VectorXd middleOfLimits(const gafro::System<double> &robot);

    /// The robot's joint vector (its independent joints, getJointNames()) at `independent`, those of a chain
    /// (chainIndex) at the chain's configuration q: what computeLinkMotors of the whole robot takes.
    Eigen::VectorXd wholeRobotConfiguration(const std::vector<int> &chain_index, Eigen::VectorXd independent, const Eigen::VectorXd &q);

    /// Every moving joint of `robot`, for a robot_state_publisher: its independent joints at `independent`, those of a
    /// chain (chainIndex) at the chain's configuration q, followers at their coupled value; stamped now.
    sensor_msgs::JointState wholeRobotState(const gafro::System<double> &robot, const std::vector<int> &chain_index, Eigen::VectorXd independent,
                                            const Eigen::VectorXd &q);

    // ------------------------------------------------------------------------------------------------

    template <class T>
    T parameter(const ros::NodeHandle &node, const std::string &name, T fallback, bool (*valid)(T), const char *expected)
    {
        T value = fallback;
        if (node.hasParam(name) && !node.getParam(name, value))
        {
            throw std::invalid_argument("parameter " + node.resolveName(name) + ": expected " + expected);
        }
        if (!valid(value))
        {
            throw std::invalid_argument("parameter " + node.resolveName(name) + ": expected " + expected + ", got " + std::to_string(value));
        }
        return value;
    }

}  // namespace gafro_ros
