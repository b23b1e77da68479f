// The optimal-control node: its robot, parameters and interfaces, and the plans of ~plan_reaching_motion. The simulated
// robot and its controller are in optimal_control_tracking.cpp.
#include <algorithm>
#include <cmath>
#include <gafro/gafro.hpp>
#include <gafro_ros/conversions.hpp>
#include <gafro_ros/joint_state.hpp>
#include <gafro_ros/node_parameters.hpp>
#include <gafro_ros/optimal_control_node.hpp>
#include <gafro_ros/reach_request.hpp>
#include <gafro_ros/robot_markers.hpp>
#include <gafro_ros/tf2.hpp>
#include <limits>
#include <sstream>
#include <std_msgs/String.h>
#include <trajectory_msgs/JointTrajectory.h>
#include <visualization_msgs/Marker.h>
#include <visualization_msgs/MarkerArray.h>

namespace gafro_ros
{
    namespace
    {
        /// A number as a message shows it: 0.01, 1e-04, nan.
        std::string number(double value)
        {
            std::ostringstream text;
            text << value;
            return text.str();
        }

        /// Column k of a matrix as a message's list.
        std::vector<double> column(const Eigen::MatrixXd &m, Eigen::Index k)
        {
            const Eigen::VectorXd c = m.col(k);
            return std::vector<double>(c.data(), c.data() + c.size());
        }

        /// The trajectory of a motion: its nodes + 1 states at k dt, the torques and accelerations on every point but
        /// the last (no torque acts from the end of the horizon).
        trajectory_msgs::JointTrajectory trajectoryMsg(const ReachingMotion &motion, const std::vector<std::string> &joints, double dt)
        {
            trajectory_msgs::JointTrajectory trajectory;
            trajectory.header.stamp = ros::Time::now();
            trajectory.joint_names = joints;
            const Eigen::Index intervals = motion.torques.cols();
            trajectory.points.resize(static_cast<std::size_t>(motion.positions.cols()));
            for (Eigen::Index k = 0; k < motion.positions.cols(); ++k)
            {
                trajectory_msgs::JointTrajectoryPoint &point = trajectory.points[static_cast<std::size_t>(k)];
                point.positions = column(motion.positions, k);
                point.velocities = column(motion.velocities, k);
                if (k < intervals)
                {
                    point.accelerations = column(motion.accelerations, k);
                    point.effort = column(motion.torques, k);
                }
                point.time_from_start = ros::Duration(static_cast<double>(k) * dt);
            }
            return trajectory;
        }

        /// The response of a request refused before (or by) the solver: no trajectory, the cost and residual infinite.
        void refuse(gafro_msgs::PlanReachingMotion::Response &response, const std::string &status)
        {
            response = gafro_msgs::PlanReachingMotion::Response();
            response.success = false;
            response.status = status;
            response.cost = std::numeric_limits<double>::infinity();
            response.residual = std::numeric_limits<double>::infinity();
        }
    }  // namespace

    OptimalControlNode::OptimalControlNode(ros::NodeHandle node, ros::NodeHandle private_node)
      : node_(node), private_node_(private_node), listener_(buffer_), tool_(gafro::Point<double>(0.0, 0.0, 0.0))
    {
        bool mpc = true;
        try
        {
            loadModel();
            readParameters();
            advertiseInterfaces();
            startPlant();
            mpc = private_node_.param<bool>("mpc", true);
            if (mpc)
            {
                startTracking();
            }
        }
        catch (...)
        {
            // The plant's and the plans' threads may run already: stopped before the members they use are destroyed.
            shutdown();
            throw;
        }
        ROS_INFO("optimal control: %d joints from '%s' to '%s' (joint '%s'), %zu joints off the chain held; the robot simulated at %.1f Hz, %s",
                 model_->getDoF(), model_->chain().getRootLink().c_str(), model_->chain().getEELink().c_str(), model_->chain().getEEJoint().c_str(),
                 model_->chain().getHeldJoints().size(), 1.0 / control_period_,
                 mpc ? "under model predictive control towards ~target" : "holding still (~mpc false)");
    }

    OptimalControlNode::~OptimalControlNode()
    {
        shutdown();
    }

    void OptimalControlNode::shutdown()
    {
        // The target's callbacks first (they use the marker server), then the threads.
        target_subscriber_.shutdown();
        if (plan_spinner_)
        {
            plan_spinner_->stop();
        }
        if (plant_spinner_)
        {
            plant_spinner_->stop();
        }
        plant_timer_.stop();
        stopTracking();
    }

    const ManipulatorOptimalControl &OptimalControlNode::model() const
    {
        return *model_;
    }

    void OptimalControlNode::loadModel()
    {
        // The dynamics need the links' inertias: those that break the triangle inequality slightly load with a warning.
        gafro::RobotFileOptions load_options;
        load_options.inertia = gafro::InertiaPolicy::warn;
        // The range a real robot's controller accepts (a Franka stops with a joint-limit reflex outside it).
        load_options.soft_limits = private_node_.param<bool>("use_soft_limits", true);
        robot_ = std::make_unique<gafro::System<double>>(loadRobotFromParameters(node_, private_node_, load_options, "optimal control"));
        const ChainChoice chain = chainFromParameters(*robot_, private_node_);
        model_ = std::make_unique<ManipulatorOptimalControl>(chain.below, chain.end_effector_joint);
        chain_index_ = chainIndex(*robot_, model_->getJointNames());
        robot_state_ = middleOfLimits(*robot_);
        if (const std::optional<Eigen::VectorXd> named = initialConfigurationFromParameters(*robot_, private_node_))
        {
            robot_state_ = *named;
        }
        start_ = model_->chain().getNeutralConfiguration();
        for (std::size_t i = 0; i < chain_index_.size(); ++i)
        {
            if (chain_index_[i] >= 0)
            {
                start_(chain_index_[i]) = robot_state_(static_cast<Eigen::Index>(i));
            }
        }
        start_ = model_->chain().clampToLimits(start_);
        q_ = start_;
        v_ = Eigen::VectorXd::Zero(model_->getDoF());
    }

    void OptimalControlNode::readParameters()
    {
        default_max_iterations_ = parameter<int>(
          private_node_, "max_iterations", ReachingMotionOptions().max_iterations, [](int v) { return v >= 1 && v <= max_request_iterations; },
          "an integer in [1, 1000]");
        reach_tolerance_ = parameter<double>(
          private_node_, "reach_tolerance", 1e-4, [](double v) { return std::isfinite(v) && v > 0; }, "a positive number");
        const auto rate = [](double v) { return std::isfinite(v) && v > 0 && v <= 1000; };
        // The control period is the controller's and the plant's time step: at most 0.1 s, as a plan's.
        const auto control_rate = [](double v) { return std::isfinite(v) && v >= 10 && v <= 1000; };
        control_period_ = 1.0 / parameter<double>(private_node_, "control_rate", 100.0, control_rate, "Hz in [10, 1000]");
        path_period_ = 1.0 / parameter<double>(private_node_, "path_rate", 10.0, rate, "Hz in (0, 1000]");
        plan_pose_count_ = parameter<int>(
          private_node_, "plan_pose_count", 5, [](int v) { return v >= 0 && v <= 100; }, "an integer in [0, 100]");
        tracking_options_.dt = control_period_;
        tracking_options_.nodes = parameter<int>(
          private_node_, "mpc_nodes", tracking_options_.nodes, [](int v) { return v >= 1 && v <= max_request_nodes; }, "an integer in [1, 1000]");
        tracking_options_.iterations_per_tick = parameter<int>(
          private_node_, "iterations_per_tick", tracking_options_.iterations_per_tick, [](int v) { return v >= 1 && v <= 100; },
          "an integer in [1, 100]");
        tracking_options_.first_tick_iterations = parameter<int>(
          private_node_, "first_tick_iterations", tracking_options_.first_tick_iterations,
          [](int v) { return v >= 1 && v <= max_request_iterations; }, "an integer in [1, 1000]");
        target_radius_ = parameter<double>(
          private_node_, "target_radius", 0.05, [](double v) { return std::isfinite(v) && v > 0 && v <= 10; }, "metres in (0, 10]");
        transform_timeout_ = ros::Duration(parameter<double>(
          private_node_, "transform_timeout", 0.05, [](double v) { return std::isfinite(v) && v >= 0 && v <= 10; }, "seconds in [0, 10]"));
    }

    void OptimalControlNode::advertiseInterfaces()
    {
        // joint_states: the simulated robot, as a robot's driver publishes it (robot_state_publisher reads it as it is).
        joint_states_publisher_ = node_.advertise<sensor_msgs::JointState>("joint_states", 10);
        target_publisher_ = private_node_.advertise<gafro_msgs::PrimitivesStamped>("target_primitive", 1, true);
        path_publisher_ = private_node_.advertise<visualization_msgs::Marker>("tool_path", 10, true);
        poses_publisher_ = private_node_.advertise<visualization_msgs::MarkerArray>("plan_poses", 1, true);
        status_publisher_ = private_node_.advertise<std_msgs::String>("status", 1, true);
        ros::AdvertiseServiceOptions plan_options = ros::AdvertiseServiceOptions::create<gafro_msgs::PlanReachingMotion>(
          "plan_reaching_motion",
          [this](gafro_msgs::PlanReachingMotion::Request &request, gafro_msgs::PlanReachingMotion::Response &response) {
              return planReachingMotion(request, response);
          },
          ros::VoidConstPtr(), &plan_queue_);
        plan_service_ = private_node_.advertiseService(plan_options);
        plan_spinner_ = std::make_unique<ros::AsyncSpinner>(1, &plan_queue_);
        plan_spinner_->start();
    }

    void OptimalControlNode::startPlant()
    {
        ros::TimerOptions plant_options(
          ros::Duration(control_period_), [this](const ros::TimerEvent &) { plantStep(); }, &plant_queue_);
        plant_timer_ = node_.createTimer(plant_options);
        plant_spinner_ = std::make_unique<ros::AsyncSpinner>(1, &plant_queue_);
        plant_spinner_->start();
    }

    gafro::Motor<double> OptimalControlNode::rootFromFrame(const std::string &frame, const ros::Time &stamp) const
    {
        return lookupRootFromFrame(buffer_, model_->chain().getRootLink(), frame, stamp, transform_timeout_);
    }

    bool OptimalControlNode::planReachingMotion(gafro_msgs::PlanReachingMotion::Request &request, gafro_msgs::PlanReachingMotion::Response &response)
    {
        const std::string refused = refusalOf([&] { plan(request, response); });
        if (!refused.empty())
        {
            refuse(response, refused);
        }
        if (!response.success)
        {
            ROS_WARN_THROTTLE(1.0, "optimal control: %s", response.status.c_str());
        }
        return true;
    }

    void OptimalControlNode::plan(const gafro_msgs::PlanReachingMotion::Request &request, gafro_msgs::PlanReachingMotion::Response &response)
    {
        const ReachingMotionOptions options = requestOptions(request);
        // The request's target and tool as the inverse-kinematics node's reach_primitive reads them.
        const gafro::Motor<double> root_from_frame = rootFromFrame(request.target.header.frame_id, request.target.header.stamp);
        const Primitive target = transformed(requestField("target.primitives", [&] { return onlyPrimitive(request.target.primitives); }),
                                             root_from_frame);
        const Primitive tool = requestField("tool", [&] { return toolFromMsg(request.tool); });
        checkReachable(tool, target);
        Eigen::VectorXd q0, v0;
        requestStart(request.start, q0, v0);
        const ReachingMotion motion = model_->plan(tool, target, q0, v0, options);
        fillResponse(motion, tool, options.dt, response);
        if (motion.positions.cols() > 0)
        {
            // What rviz draws of the plan: a failure there is logged and leaves the answer as it is.
            try
            {
                publishToolPath(motion.positions, tool, true);
                publishPlanPoses(motion.positions);
            }
            catch (const std::exception &e)
            {
                ROS_ERROR("optimal control: the plan's tool path or poses not published: %s", e.what());
            }
        }
    }

    void OptimalControlNode::publishPlanPoses(const Eigen::MatrixXd &positions)
    {
        const std::vector<Eigen::Index> columns = evenlySpacedColumns(positions.cols(), plan_pose_count_);
        Eigen::MatrixXd configurations(robot_->getDoF(), static_cast<Eigen::Index>(columns.size()));
        for (std::size_t k = 0; k < columns.size(); ++k)
        {
            // The chain at the plan's point, the joints off the chain (the fingers) where joint_states holds them.
            const Eigen::VectorXd q = positions.col(columns[k]);
            configurations.col(static_cast<Eigen::Index>(k)) = wholeRobotConfiguration(chain_index_, robot_state_, q);
        }
        poses_publisher_.publish(ghostMarkers(*robot_, configurations));
    }

    ReachingMotionOptions OptimalControlNode::requestOptions(const gafro_msgs::PlanReachingMotion::Request &request) const
    {
        ReachingMotionOptions options;
        options.max_iterations = default_max_iterations_;
        if (request.nodes != 0)
        {
            if (request.nodes > static_cast<std::uint32_t>(max_request_nodes))
            {
                throw std::invalid_argument("nodes: " + std::to_string(request.nodes) + ", expected 1 to " + std::to_string(max_request_nodes) +
                                            " (0: the default, " + std::to_string(options.nodes) + ")");
            }
            options.nodes = static_cast<int>(request.nodes);
        }
        if (request.dt != 0)
        {
            if (!(request.dt >= min_request_dt && request.dt <= max_request_dt))
            {
                throw std::invalid_argument("dt: " + number(request.dt) + " s, expected a time step in [" + number(min_request_dt) + ", " +
                                            number(max_request_dt) + "] (0: the default, " + number(options.dt) + ")");
            }
            options.dt = request.dt;
        }
        if (request.max_iterations != 0)
        {
            if (request.max_iterations > static_cast<std::uint32_t>(max_request_iterations))
            {
                throw std::invalid_argument("max_iterations: " + std::to_string(request.max_iterations) + ", expected 1 to " +
                                            std::to_string(max_request_iterations) + " (0: ~max_iterations, " +
                                            std::to_string(options.max_iterations) + ")");
            }
            options.max_iterations = static_cast<int>(request.max_iterations);
        }
        return options;
    }

    void OptimalControlNode::requestStart(const sensor_msgs::JointState &start, Eigen::VectorXd &q, Eigen::VectorXd &v) const
    {
        if (start.name.empty() && start.position.empty() && start.velocity.empty())
        {
            // The current state of the simulated robot, moving or not.
            const std::lock_guard<std::mutex> lock(control_mutex_);
            q = model_->chain().clampToLimits(q_);
            v = v_;
            return;
        }
        if (start.name.size() > max_request_entries)
        {
            throw std::invalid_argument("start: " + std::to_string(start.name.size()) + " joints, more than the " +
                                        std::to_string(max_request_entries) + " a start may name");
        }
        const std::vector<std::string> &joints = model_->getJointNames();
        q = requestField("start", [&] { return fromJointState(start, joints); });
        for (int i = 0; i < model_->getDoF(); ++i)
        {
            const double lower = model_->chain().getJointLimitsMin()(i), upper = model_->chain().getJointLimitsMax()(i);
            if (!(q(i) >= lower && q(i) <= upper))
            {
                throw std::invalid_argument("start: joint '" + joints[static_cast<std::size_t>(i)] + "' at " + number(q(i)) +
                                            " is outside its limits [" + number(lower) + ", " + number(upper) + "]");
            }
        }
        v = Eigen::VectorXd::Zero(model_->getDoF());
        if (start.velocity.empty())
        {
            return;
        }
        if (start.velocity.size() != start.name.size())
        {
            throw std::invalid_argument("start: name[] has " + std::to_string(start.name.size()) + " entries and velocity[] " +
                                        std::to_string(start.velocity.size()) + ": expected no velocities (at rest) or one per name");
        }
        for (std::size_t k = 0; k < start.velocity.size(); ++k)
        {
            if (!std::isfinite(start.velocity[k]))
            {
                throw std::invalid_argument("start: the velocity of joint '" + start.name[k] + "' is " + number(start.velocity[k]) +
                                            ": expected a finite number");
            }
        }
        // The velocities by name as the positions are read: a JointState whose positions are the velocities.
        sensor_msgs::JointState velocities = start;
        velocities.position = start.velocity;
        v = fromJointState(velocities, joints);
    }

    void OptimalControlNode::fillResponse(const ReachingMotion &motion, const Primitive &tool, double dt,
                                          gafro_msgs::PlanReachingMotion::Response &response) const
    {
        if (motion.positions.cols() == 0)
        {
            refuse(response, "invalid_input: box-FDDP refused the problem (a start or a warm start that is not finite)");
            response.iterations = static_cast<std::uint32_t>(std::max(0, motion.iterations));
            return;
        }
        response.trajectory = trajectoryMsg(motion, model_->getJointNames(), dt);
        response.cost = motion.cost;
        response.iterations = static_cast<std::uint32_t>(std::max(0, motion.iterations));
        response.residual = motion.residual;
        response.success = motion.feasible && motion.residual <= reach_tolerance_;
        response.status = motion.status;
        if (!motion.feasible)
        {
            response.status += ": the motion is not feasible (gaps of the dynamics remain after " + std::to_string(motion.iterations) +
                               " iterations; more max_iterations may close them)";
        }
        else if (!(motion.residual <= reach_tolerance_))
        {
            response.status += ": the tool ends " + number(motion.residual) + " from the target, more than ~reach_tolerance " +
                               number(reach_tolerance_) + " (out of reach within the horizon, or held by the joint or effort limits)";
        }
        // The position limits are a cost (a wall of weight 1e6 in a band inside them), not a constraint: a motion that
        // crosses one anyway is no success.
        const std::string outside = positionOutsideLimits(motion.positions);
        if (!outside.empty())
        {
            response.success = false;
            response.status += ": " + outside;
        }
        const Eigen::VectorXd end = motion.positions.col(motion.positions.cols() - 1);
        response.tool_at_end.header.stamp = response.trajectory.header.stamp;
        response.tool_at_end.header.frame_id = model_->chain().getRootLink();
        response.tool_at_end.primitives = primitivesMsg(transformed(tool, model_->chain().getEEMotor(end)));
    }

    std::string OptimalControlNode::positionOutsideLimits(const Eigen::MatrixXd &positions) const
    {
        const Eigen::VectorXd &lower = model_->chain().getJointLimitsMin(), &upper = model_->chain().getJointLimitsMax();
        for (Eigen::Index k = 0; k < positions.cols(); ++k)
        {
            for (Eigen::Index j = 0; j < positions.rows(); ++j)
            {
                const double q = positions(j, k);
                if (!(q >= lower(j) - position_limit_slack && q <= upper(j) + position_limit_slack))
                {
                    return "point " + std::to_string(k) + " puts joint '" + model_->getJointNames()[static_cast<std::size_t>(j)] + "' at " +
                           number(q) + ", outside its limits [" + number(lower(j)) + ", " + number(upper(j)) + "]";
                }
            }
        }
        return {};
    }

}  // namespace gafro_ros
