#include <algorithm>
#include <cmath>
#include <gafro/gafro.hpp>
#include <gafro/robot/System.hxx>
#include <gafro/robot/SystemLoader.hpp>
#include <gafro/robot/UrdfLoader.hpp>
#include <gafro_ros/conversions.hpp>
#include <gafro_ros/inverse_kinematics_solver.hpp>
#include <gafro_ros/joint_state.hpp>
#include <gafro_ros/node_parameters.hpp>
#include <gafro_ros/robot_description.hpp>
#include <ros/console.h>
#include <tf2/exceptions.h>
#include <utility>

namespace gafro_ros
{
    gafro::System<double> loadRobotFromParameters(const ros::NodeHandle &node, const ros::NodeHandle &private_node,
                                                  const gafro::RobotFileOptions &options, const char *who)
    {
        std::vector<std::string> unresolved;
        const std::string description = private_node.param<std::string>("robot_description_parameter", "robot_description");
        gafro::System<double> system = loadSystemFromParameter(node, description, &unresolved, options);
        // The semantic description (MoveIt's SRDF, beside robot_description when a launch loads one): its group states
        // are the robot's named configurations (~initial_configuration picks the start).
        const std::string semantic = private_node.param<std::string>("robot_description_semantic_parameter", description + "_semantic");
        if (std::string srdf; node.getParam(semantic, srdf) && !srdf.empty())
        {
            gafro::addNamedConfigurationsFromSrdfString(system, srdf, node.resolveName(semantic));
        }
        for (const std::string &warning : system.getWarnings())
        {
            ROS_WARN("%s: %s", who, warning.c_str());
        }
        if (!unresolved.empty())
        {
            ROS_WARN("%s: %zu mesh URIs name packages that are not installed (the first: '%s'); only visuals use them", who, unresolved.size(),
                     unresolved.front().c_str());
        }
        return system;
    }

    ChainChoice chainFromParameters(const gafro::System<double> &system, const ros::NodeHandle &private_node)
    {
        // The chain may start inside the tree (a humanoid's torso, a mobile base's arm mount).
        // An empty string (a launch file's default) means the parameter is not given.
        std::string base_link = private_node.param<std::string>("base_link", "");
        if (base_link.empty())
        {
            base_link = system.getRootLink();
        }
        if (!system.hasLink(base_link))
        {
            throw std::invalid_argument("~base_link: " +
                                        gafro::unknownNameMessage("link", "links", base_link, gafro::detail::namesOf(system.getLinks())));
        }
        ChainChoice chain{ base_link == system.getRootLink() ? system : system.subtree(base_link), std::string() };
        if (!private_node.getParam("end_effector_joint", chain.end_effector_joint) || chain.end_effector_joint.empty())
        {
            chain.end_effector_joint = ManipulatorSolver::onlyLeafJoint(chain.below);
        }
        if (!chain.below.hasJoint(chain.end_effector_joint) && system.hasJoint(chain.end_effector_joint))
        {
            throw std::invalid_argument("~end_effector_joint: joint '" + chain.end_effector_joint + "' is not below ~base_link '" + base_link + "'");
        }
        return chain;
    }

    std::optional<Eigen::VectorXd> initialConfigurationFromParameters(const gafro::System<double> &system, const ros::NodeHandle &private_node)
    {
        // ~initial_configuration: a named configuration of the semantic description; "ready" when there is one.
        std::string name;
        const bool given = private_node.getParam("initial_configuration", name) && !name.empty();
        if (!given)
        {
            name = "ready";
        }
        if (!system.hasNamedConfiguration(name))
        {
            if (given)
            {
                throw std::invalid_argument(
                  "parameter " + private_node.resolveName("initial_configuration") + ": " +
                  gafro::unknownNameMessage("named configuration", "named configurations", name, system.getNamedConfigurationNames()) +
                  " (the group states of the robot_description_semantic)");
            }
            return std::nullopt;
        }
        return Eigen::VectorXd(system.getNamedConfiguration(name));
    }

    gafro::Motor<double> lookupRootFromFrame(const tf2_ros::Buffer &buffer, const std::string &root, const std::string &frame_id,
                                             const ros::Time &stamp, const ros::Duration &timeout)
    {
        const std::string frame = !frame_id.empty() && frame_id[0] == '/' ? frame_id.substr(1) : frame_id;
        if (frame.empty() || frame == root)
        {
            return gafro::Motor<double>();
        }
        // An unknown frame fails at once; waiting (up to the timeout) is for frames tf knows.
        if (!buffer._frameExists(frame))
        {
            throw tf2::LookupException("unknown frame '" + frame + "': tf has no such frame (the request's header.frame_id)");
        }
        const geometry_msgs::TransformStamped transform = buffer.lookupTransform(root, frame, stamp, timeout);
        gafro::Motor<double> motor;
        fromMsg(transform.transform, motor);
        return motor;
    }

    std::vector<int> chainIndex(const gafro::System<double> &robot, const std::vector<std::string> &chain_joints)
    {
        std::vector<int> index;
        for (const std::string &name : robot.getJointNames())
        {
            const auto at = std::find(chain_joints.begin(), chain_joints.end(), name);
            index.push_back(at == chain_joints.end() ? -1 : static_cast<int>(at - chain_joints.begin()));
        }
        return index;
    }

    Eigen::VectorXd middleOfLimits(const gafro::System<double> &robot)
    {
        Eigen::VectorXd q = Eigen::VectorXd::Zero(robot.getDoF());
        for (int i = 0; i < robot.getDoF(); ++i)
        {
            const gafro::JointLimits<double> &l = robot.getJoint(robot.getJointNames()[static_cast<std::size_t>(i)]).getLimits();
            q(i) = std::isfinite(l.lower) && std::isfinite(l.upper) ? 0.5 * (l.lower + l.upper) : std::clamp(0.0, l.lower, l.upper);
        }
        return q;
    }

    Eigen::VectorXd wholeRobotConfiguration(const std::vector<int> &chain_index, Eigen::VectorXd independent, const Eigen::VectorXd &q)
    {
        for (std::size_t i = 0; i < chain_index.size(); ++i)
        {
            if (chain_index[i] >= 0)
            {
                independent(static_cast<Eigen::Index>(i)) = q(chain_index[i]);
            }
        }
        return independent;
    }

    sensor_msgs::JointState wholeRobotState(const gafro::System<double> &robot, const std::vector<int> &chain_index, Eigen::VectorXd independent,
                                            const Eigen::VectorXd &q)
    {
        const Eigen::VectorXd whole = wholeRobotConfiguration(chain_index, std::move(independent), q);
        sensor_msgs::JointState message = toJointState(robot.getMovingJointNames(), robot.getMovingJointPositions(whole));
        message.header.stamp = ros::Time::now();
        return message;
    }

}  // namespace gafro_ros
