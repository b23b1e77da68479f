// The inverse-kinematics node: services, topics and parameters around a ManipulatorSolver.
#pragma once

#include <condition_variable>
#include <gafro_msgs/ReachPrimitive.h>
#include <gafro_msgs/SolveInverseKinematics.h>
#include <gafro_ros/inverse_kinematics_solver.hpp>
#include <gafro_ros/primitives.hpp>
#include <gafro_ros/reach_request.hpp>
#include <geometry_msgs/PoseStamped.h>
#include <interactive_markers/interactive_marker_server.h>
#include <interactive_markers/menu_handler.h>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <thread>
#include <visualization_msgs/InteractiveMarkerFeedback.h>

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
        ~InverseKinematicsNode();
        InverseKinematicsNode(const InverseKinematicsNode &) = delete;
        InverseKinematicsNode &operator=(const InverseKinematicsNode &) = delete;

        /// What the interactive target asks of the tool: the end-effector frame onto the marker's pose, or the
        /// end-effector frame's origin onto a sphere (radius ~target_radius) about the marker or onto the plane
        /// through the marker normal to its z axis. Chosen in the marker's menu.
        enum class TargetMode
        {
            pose,
            sphere,
            plane
        };

        bool solvePose(gafro_msgs::SolveInverseKinematics::Request &request, gafro_msgs::SolveInverseKinematics::Response &response);
        bool reachPrimitive(gafro_msgs::ReachPrimitive::Request &request, gafro_msgs::ReachPrimitive::Response &response);

        const ManipulatorSolver &solver() const;

        /// The largest number of joints a JointState may name, and of entries a Primitives may hold.
        static constexpr std::size_t max_message_entries = max_request_entries;

      private:
        /// The constructor's steps, in its order. robot_ from the robot_description (its warnings logged).
        void loadRobot(bool soft_limits);
        /// solver_ for the chain from ~base_link to ~end_effector_joint; returns the end-effector joint.
        std::string makeSolver();
        /// chain_index_, and robot_state_ at the middle of each joint's limits.
        void initialiseRobotState();
        /// options_ and transform_timeout_ from the parameters.
        void readSolverOptions();
        /// current_ (and robot_state_) from ~initial_positions, else the middle of the limits.
        void applyInitialPositions();
        /// robot_state_ and current_ at ~initial_configuration (default "ready" where the robot has it).
        void applyInitialConfiguration();
        /// The ~joint_states stream at ~publish_rate.
        void startStateStream();
        /// The other topics and the services.
        void advertiseInterfaces();

        void jointStatesCallback(const sensor_msgs::JointState::ConstPtr &message);
        void targetPoseCallback(const geometry_msgs::PoseStamped::ConstPtr &message);

        /// The seed of a request: its joints, else the latest joint_states, else the neutral configuration.
        Eigen::VectorXd seed(const sensor_msgs::JointState &request_seed) const;
        /// The motor taking the frame `frame` to the root link (identity for "" and the root itself).
        gafro::Motor<double> rootFromFrame(const std::string &frame, const ros::Time &stamp) const;
        sensor_msgs::JointState jointStateMsg(const Eigen::VectorXd &q) const;
        void publish(const Eigen::VectorXd &q, const gafro_msgs::Primitives &target, const gafro_msgs::Primitives &tool);
        /// publish() for a pose target: the target and the end-effector frame at q as motors (multivectors).
        void publishPose(const Eigen::VectorXd &q, const gafro::Motor<double> &target);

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
        /// The independent joints of robot_ at their latest known positions (see robotStateMsg).
        Eigen::VectorXd robot_state_;
        /// The chain's current configuration, streamed on ~joint_states at ~publish_rate: the middle of the limits
        /// at the start, then the latest joint_states or solution, whichever came last.
        Eigen::VectorXd current_;
        ros::Timer state_timer_;

        /// The interactive target (~interactive, default true): a 6-DoF marker served on ~target_marker. Feedback
        /// only stores the latest pose; a worker thread solves it (latest wins, never queued) from the current
        /// state and publishes the result (see interactive_target.cpp).
        void startInteractiveTarget();
        void stopInteractiveTarget();
        void markerFeedback(const visualization_msgs::InteractiveMarkerFeedbackConstPtr &feedback);
        void dragWorker();
        /// Solves one dragged pose (in the root frame) in `mode`, publishes the state and the marker's look and status.
        void solveDrag(const gafro::Motor<double> &pose, TargetMode mode);
        /// One solve of a drag from `from`: the pose itself, or the end-effector frame's origin onto `target` (the point
        /// modes' sphere or plane).
        InverseKinematicsSolution solveDragTarget(const gafro::Motor<double> &pose, TargetMode mode, const gafro_msgs::Primitives &target,
                                                  const Eigen::VectorXd &from, const gafro::InverseKinematicsOptions<double> &options) const;
        /// solveDragTarget without restarts first, then with the service's restarts when that did not reach the target; the
        /// better of the two, `iterations` of both together.
        InverseKinematicsSolution solveDragWithRestarts(const gafro::Motor<double> &pose, TargetMode mode, const gafro_msgs::Primitives &target,
                                                        const Eigen::VectorXd &from, int &iterations) const;
        /// The marker at `pose`, coloured for `reached`, its menu applied; with the server's changes applied. On the
        /// callback thread only (the server and the menu are not used from the worker).
        void showMarker(const gafro::Motor<double> &pose, bool reached);
        void publishStatus(const std::string &status, const gafro::Motor<double> &pose, bool reached);

        std::unique_ptr<interactive_markers::InteractiveMarkerServer> marker_server_;
        interactive_markers::MenuHandler menu_;
        std::map<interactive_markers::MenuHandler::EntryHandle, TargetMode> menu_modes_;
        double target_radius_ = 0.1;
        gafro::InverseKinematicsOptions<double> drag_options_;
        std::mutex drag_mutex_;
        std::condition_variable drag_wakeup_;
        std::optional<gafro::Motor<double>> pending_drag_;
        gafro::Motor<double> last_drag_;
        TargetMode mode_ = TargetMode::pose;
        /// The look the worker asks for (drag_mutex_) and the one shown (callback thread only).
        bool look_reached_ = true, shown_reached_ = true;
        TargetMode shown_mode_ = TargetMode::pose;
        ros::Timer look_timer_;
        bool stop_ = false;
        std::thread drag_thread_;
        ros::Publisher status_publisher_, status_text_publisher_;

        ros::ServiceServer pose_service_, primitive_service_;
        ros::Subscriber joint_states_subscriber_, target_pose_subscriber_;
        ros::Publisher joint_states_publisher_, pose_publisher_, target_publisher_, tool_publisher_;
    };

}  // namespace gafro_ros
