// The inverse-kinematics node: services, topics and parameters around a ManipulatorSolver.
#pragma once

#include <gafro_msgs/ReachPrimitive.h>
#include <gafro_msgs/SolveInverseKinematics.h>
#include <gafro_ros/inverse_kinematics_solver.hpp>
#include <geometry_msgs/PoseStamped.h>
#include <memory>
#include <mutex>
#include <optional>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

namespace gafro_ros
{
    /// Reads robot_description and its parameters (see the README's table), then serves
    /// `solve_inverse_kinematics` and `reach_primitive`, solves the poses published on `~target_pose`,
    /// seeds from the latest `joint_states`, and streams its current state on `~joint_states` at `~publish_rate`
    /// from the start (each solution becomes the current state; every moving
    /// joint of the robot, for a robot_state_publisher; the joints off the chain as joint_states last gave them), `~solution_pose`, `~target` and `~tool` (latched). A request that cannot be
    /// solved (NaN, an unknown frame, wrong joint names, an oversized message) gets a response whose
    /// status says why; a callback never throws and never waits longer than ~transform_timeout.
    class InverseKinematicsNode
    {
      public:
        /// Throws gafro::RobotFileError or std::invalid_argument when the robot or a parameter is unusable.
        InverseKinematicsNode(ros::NodeHandle node, ros::NodeHandle private_node);

        bool solvePose(gafro_msgs::SolveInverseKinematics::Request &request, gafro_msgs::SolveInverseKinematics::Response &response);
        bool reachPrimitive(gafro_msgs::ReachPrimitive::Request &request, gafro_msgs::ReachPrimitive::Response &response);

        const ManipulatorSolver &solver() const;

        /// The largest number of joints a JointState may name, and of entries a Primitives may hold.
        static constexpr std::size_t max_message_entries = 1024;

      private:
        void jointStatesCallback(const sensor_msgs::JointState::ConstPtr &message);
        void targetPoseCallback(const geometry_msgs::PoseStamped::ConstPtr &message);

        /// The seed of a request: its joints, else the latest joint_states, else the neutral configuration.
        Eigen::VectorXd seed(const sensor_msgs::JointState &request_seed) const;
        /// The motor taking the frame `frame` to the root link (identity for "" and the root itself).
        gafro::Motor<double> rootFromFrame(const std::string &frame, const ros::Time &stamp) const;
        sensor_msgs::JointState jointStateMsg(const Eigen::VectorXd &q) const;
        void publish(const Eigen::VectorXd &q, const gafro_msgs::Primitives &target, const gafro_msgs::Primitives &tool);

        /// Every moving joint of the whole robot for the chain's solution q: the joints off the chain at their latest
        /// joint_states values (else the middle of their limits, else 0), followers coupled to their masters.
        sensor_msgs::JointState robotStateMsg(const Eigen::VectorXd &q) const;

        ros::NodeHandle node_, private_node_;
        /// The whole robot_description, and the chain's solver (from ~base_link, default the root link).
        std::unique_ptr<gafro::System<double>> robot_;
        std::unique_ptr<ManipulatorSolver> solver_;
        /// Per independent joint of robot_: its index in the chain's joint vector, or -1 off the chain.
        std::vector<int> chain_index_;
        gafro::InverseKinematicsOptions<double> options_;
        ros::Duration transform_timeout_;

        tf2_ros::Buffer buffer_;
        tf2_ros::TransformListener listener_;

        mutable std::mutex state_mutex_;
        std::optional<Eigen::VectorXd> latest_state_;
        /// The independent joints of robot_ at their latest known positions (see robotStateMsg).
        Eigen::VectorXd robot_state_;
        /// The chain's current configuration, streamed on ~joint_states at ~publish_rate: the middle of the limits
        /// at the start, then the latest joint_states or solution, whichever came last.
        Eigen::VectorXd current_;
        ros::Timer state_timer_;

        ros::ServiceServer pose_service_, primitive_service_;
        ros::Subscriber joint_states_subscriber_, target_pose_subscriber_;
        ros::Publisher joint_states_publisher_, pose_publisher_, target_publisher_, tool_publisher_;
    };

}  // namespace gafro_ros
