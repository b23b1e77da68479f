// The optimal-control node: reaching motions planned by box-FDDP on request, and a simulated robot under model predictive
// control towards a target.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <gafro_msgs/PlanReachingMotion.h>
#include <gafro_msgs/PrimitivesStamped.h>
#include <gafro_ros/optimal_control.hpp>
#include <gafro_ros/primitives.hpp>
#include <interactive_markers/interactive_marker_server.h>
#include <memory>
#include <mutex>
#include <optional>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <thread>
#include <visualization_msgs/InteractiveMarkerFeedback.h>

namespace gafro_ros
{
    /// Reads robot_description and its parameters (see the README's table), then serves `~plan_reaching_motion` and
    /// simulates the robot, driven by its joint torques, from the start configuration (~initial_configuration,
    /// "ready" where the robot has it): the plant is the chain's forward dynamics, stepped at ~control_rate, and
    /// `joint_states` (every moving joint of the robot, for a robot_state_publisher) is published at each step. With
    /// ~mpc (default true) a controller thread runs a model-predictive-control tick per step, towards the target last
    /// published on `~target` or dragged in the interactive marker `~target_marker` (a sphere of ~target_radius about
    /// it), bringing the end-effector frame's origin onto it; `~target_primitive` and `~tool_path` show the target and
    /// the controller's predicted tool path. Plans are solved on a thread of their own, never on the one of the other
    /// callbacks; a request that cannot be planned gets a response whose status says why, and no callback throws. Each
    /// plan's tool path is drawn on `~tool_path` (namespace "plan") and ~plan_pose_count of its robot poses on
    /// `~plan_poses`.
    class OptimalControlNode
    {
      public:
        /// Throws gafro::RobotFileError or std::invalid_argument when the robot or a parameter is unusable (a chain of
        /// a number of joints the dynamics are not compiled for among them).
        OptimalControlNode(ros::NodeHandle node, ros::NodeHandle private_node);
        ~OptimalControlNode();
        OptimalControlNode(const OptimalControlNode &) = delete;
        OptimalControlNode &operator=(const OptimalControlNode &) = delete;

        bool planReachingMotion(gafro_msgs::PlanReachingMotion::Request &request, gafro_msgs::PlanReachingMotion::Response &response);

        const ManipulatorOptimalControl &model() const;

        /// The largest number of control intervals and of iterations a request may ask for.
        static constexpr int max_request_nodes = 1000;
        static constexpr int max_request_iterations = 1000;
        /// The longest time step a request may ask for (s).
        static constexpr double max_request_dt = 0.1;
        /// The smallest time step a request may ask for (a smaller one makes the accelerations dv / dt overflow).
        static constexpr double min_request_dt = 1e-4;
        /// How far beyond a position limit (rad, m) a point of a successful plan may be: the rounding of the integrator.
        static constexpr double position_limit_slack = 1e-9;

      private:
        /// The constructor's steps, in its order. robot_, model_, the whole robot's state and the start (q_, v_).
        void loadModel();
        /// The parameters of the plans and of the controller, and the transform timeout.
        void readParameters();
        /// The publishers, and the plan service on its own queue and thread.
        void advertiseInterfaces();
        /// The plant's timer at ~control_rate, on its own queue and thread.
        void startPlant();
        /// ~mpc: the target subscriber, the controller thread, and the interactive marker (~interactive).
        void startTracking();
        void stopTracking();

        /// The request checked and solved into the response; throws what refusalStatus turns into its status.
        void plan(const gafro_msgs::PlanReachingMotion::Request &request, gafro_msgs::PlanReachingMotion::Response &response);
        /// nodes, dt and max_iterations of a request, its zeros replaced by the defaults; std::invalid_argument out of range.
        ReachingMotionOptions requestOptions(const gafro_msgs::PlanReachingMotion::Request &request) const;
        /// The start of a request: its positions (within the limits) and velocities (zero when it has none), or the
        /// current state when it is empty.
        void requestStart(const sensor_msgs::JointState &start, Eigen::VectorXd &q, Eigen::VectorXd &v) const;
        /// The response of a plan: success, status, trajectory and the tool at the end.
        void fillResponse(const ReachingMotion &motion, const Primitive &tool, double dt, gafro_msgs::PlanReachingMotion::Response &response) const;
        /// Stops the target's callbacks, the plans' and the plant's threads and the controller: the destructor's work,
        /// also done when the constructor throws after a thread has started. Safe on a node built in part.
        void shutdown();
        /// The first point and joint of a plan's positions outside the chain's position limits, said; empty when none is.
        std::string positionOutsideLimits(const Eigen::MatrixXd &positions) const;
        /// The motor taking the frame `frame` to the root link (identity for "" and the root itself).
        gafro::Motor<double> rootFromFrame(const std::string &frame, const ros::Time &stamp) const;

        /// One step of the plant: the torques of the controller's latest solution for this step (none, or none left in
        /// its horizon, or a failed tick: the robot holds still, at rest), the state one step further, joint_states.
        void plantStep();
        /// q and v one period further under the torques u; a step that fails or is not finite leaves q and stops the robot.
        void stepPlant(Eigen::VectorXd &q, Eigen::VectorXd &v, const Eigen::VectorXd &u) const;
        /// The controller thread: a tick from each new state, while there is a target.
        void controlWorker();
        void controlTick(const Primitive &target, const Eigen::VectorXd &q, const Eigen::VectorXd &v, std::uint64_t step);
        /// The target of the controller (in the root frame), checked against the tool; publishes it and the status.
        void setTarget(const Primitive &target);
        void targetCallback(const gafro_msgs::PrimitivesStamped::ConstPtr &message);
        void markerFeedback(const visualization_msgs::InteractiveMarkerFeedbackConstPtr &feedback);
        void showMarker(const Eigen::Vector3d &position);
        void publishStatus(const std::string &status);
        /// The path of the tool's point over positions (dof x points) as a LINE_STRIP marker on ~tool_path, of namespace
        /// "plan" (a planned motion) or "controller" (the controller's horizon).
        void publishToolPath(const Eigen::MatrixXd &positions, const Primitive &tool, bool planned);
        /// ~plan_pose_count configurations evenly spaced along a plan's positions (dof x points), the whole robot's
        /// visual shapes at each, as ghosts on ~plan_poses (ghostMarkers: the earlier plan's removed first).
        void publishPlanPoses(const Eigen::MatrixXd &positions);
        /// Where the end-effector frame's origin is at the chain's configuration q, in the root frame.
        Eigen::Vector3d endEffectorOrigin(const Eigen::VectorXd &q) const;

        ros::NodeHandle node_, private_node_;
        std::unique_ptr<gafro::System<double>> robot_;
        std::unique_ptr<ManipulatorOptimalControl> model_;
        /// Per independent joint of robot_: its index in the chain, or -1; robot_state_ holds the joints off the chain.
        std::vector<int> chain_index_;
        Eigen::VectorXd robot_state_;
        /// The start configuration: where the robot starts, at rest, and the controller's posture reference.
        Eigen::VectorXd start_;

        int default_max_iterations_ = 50;
        double reach_tolerance_ = 1e-4;
        double control_period_ = 0.01;
        TrackingOptions tracking_options_;
        double path_period_ = 0.1;
        /// The robot poses drawn of each plan on ~plan_poses.
        int plan_pose_count_ = 5;
        ros::Duration transform_timeout_;
        tf2_ros::Buffer buffer_;
        tf2_ros::TransformListener listener_;

        /// The simulated robot, the controller's target and its latest solution, shared by the plant (its timer's thread),
        /// the controller thread, the target's callbacks and the plans (their start).
        mutable std::mutex control_mutex_;
        std::condition_variable control_wakeup_;
        Eigen::VectorXd q_, v_;
        /// The plant's steps so far: q_, v_ is the state after step_ steps.
        std::uint64_t step_ = 0;
        std::optional<Primitive> target_;
        /// The controller's torques from the state after solution_step_ steps on (dof x nodes).
        Eigen::MatrixXd solution_;
        std::uint64_t solution_step_ = 0;
        bool stop_ = false;
        std::thread control_thread_;
        /// The tool of the controller: the end-effector frame's origin.
        Primitive tool_;
        ros::WallTime last_path_;

        /// The plans and the plant each have a queue and a thread of their own: the plant steps on time whatever the
        /// plans and the other callbacks take.
        ros::CallbackQueue plan_queue_, plant_queue_;
        std::unique_ptr<ros::AsyncSpinner> plan_spinner_, plant_spinner_;
        ros::ServiceServer plan_service_;
        ros::Timer plant_timer_;
        ros::Subscriber target_subscriber_;
        ros::Publisher joint_states_publisher_, target_publisher_, path_publisher_, status_publisher_, poses_publisher_;
        std::unique_ptr<interactive_markers::InteractiveMarkerServer> marker_server_;
        double target_radius_ = 0.05;
    };

}  // namespace gafro_ros
