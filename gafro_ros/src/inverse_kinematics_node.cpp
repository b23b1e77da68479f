#include <algorithm>
#include <cmath>
#include <gafro/gafro.hpp>
#include <gafro/robot/SystemLoader.hpp>
#include <gafro/robot/UrdfLoader.hpp>
#include <gafro_ros/conversions.hpp>
#include <gafro_ros/inverse_kinematics_node.hpp>
#include <gafro_ros/joint_state.hpp>
#include <gafro_ros/node_parameters.hpp>
#include <gafro_ros/reach_request.hpp>
#include <gafro_ros/tf2.hpp>

namespace gafro_ros
{
    namespace
    {
        /// The motor as a multivector (toMsg of a Motor is a Pose), in a Primitives message.
        gafro_msgs::Primitives motorPrimitivesMsg(const gafro::Motor<double> &motor)
        {
            gafro_msgs::Primitives p;
            p.multivectors.push_back(toMsg(static_cast<const gafro::Motor<double>::Base &>(motor)));
            return p;
        }

        /// Fills the response fields of a solve.
        template <class Response>
        void fillSolved(Response &response, const InverseKinematicsSolution &solution, const sensor_msgs::JointState &state)
        {
            response.success = solution.success();
            response.status = solution.status;
            response.solution = state;
            response.residual = solution.residual;
            response.iterations = static_cast<std::uint32_t>(solution.iterations);
        }

        /// Fills the common response fields; "no solve" leaves the solution empty and the residual infinite.
        template <class Response>
        void fail(Response &response, const std::string &status)
        {
            response.success = false;
            response.status = status;
            response.solution = sensor_msgs::JointState();
            response.residual = std::numeric_limits<double>::infinity();
            response.iterations = 0;
        }

        /// Runs `solve`, turning every exception into a response that says what was wrong.
        template <class Response, class Solve>
        void guarded(Response &response, Solve solve)
        {
            const std::string refused = refusalOf(solve);
            if (!refused.empty())
            {
                fail(response, refused);
            }
            if (!response.success)
            {
                ROS_WARN_THROTTLE(1.0, "inverse kinematics: %s", response.status.c_str());
            }
        }
    }  // namespace

    InverseKinematicsNode::InverseKinematicsNode(ros::NodeHandle node, ros::NodeHandle private_node)
      : node_(node), private_node_(private_node), listener_(buffer_)
    {
        // The range a real robot's controller accepts (a Franka stops with a joint-limit reflex outside it).
        const bool soft_limits = private_node_.param<bool>("use_soft_limits", true);
        loadRobot(soft_limits);
        const std::string end_effector = makeSolver();
        initialiseRobotState();
        readSolverOptions();
        joint_states_publisher_ = private_node_.advertise<sensor_msgs::JointState>("joint_states", 1, true);
        // The robot's state is a stream from the start, so that robot_state_publisher's tf exists before any request.
        applyInitialPositions();
        startStateStream();
        advertiseInterfaces();
        ROS_INFO("inverse kinematics: %d joints from '%s' to '%s' (joint '%s'), %d restarts, %zu joints off the chain held, %s limits",
                 solver_->getDoF(), solver_->getRootLink().c_str(), solver_->getEELink().c_str(), end_effector.c_str(), options_.restarts,
                 solver_->getHeldJoints().size(), soft_limits ? "soft" : "hard");
        if (private_node_.param<bool>("interactive", true))
        {
            target_radius_ = parameter<double>(
              private_node_, "target_radius", 0.1, [](double v) { return std::isfinite(v) && v > 0 && v <= 10; }, "metres in (0, 10]");
            startInteractiveTarget();
        }
    }

    void InverseKinematicsNode::loadRobot(bool soft_limits)
    {
        // Kinematics only: no inertia, however invalid, keeps the node from serving (each one is warned about once).
        gafro::RobotFileOptions load_options;
        load_options.inertia = gafro::InertiaPolicy::ignore;
        load_options.soft_limits = soft_limits;
        robot_ = std::make_unique<gafro::System<double>>(loadRobotFromParameters(node_, private_node_, load_options, "inverse kinematics"));
    }

    std::string InverseKinematicsNode::makeSolver()
    {
        const ChainChoice chain = chainFromParameters(*robot_, private_node_);
        solver_ = std::make_unique<ManipulatorSolver>(chain.below, chain.end_effector_joint);
        return chain.end_effector_joint;
    }

    void InverseKinematicsNode::initialiseRobotState()
    {
        // The whole robot's joints: those of the chain come from solutions, the others from joint_states.
        chain_index_ = chainIndex(*robot_, solver_->getJointNames());
        robot_state_ = middleOfLimits(*robot_);
    }

    void InverseKinematicsNode::readSolverOptions()
    {
        // Every parameter defaults to the library's default.
        options_.max_iterations =
          parameter<int>(private_node_, "max_iterations", options_.max_iterations, [](int v) { return v >= 1; }, "an integer >= 1");
        options_.restarts = parameter<int>(private_node_, "restarts", options_.restarts, [](int v) { return v >= 0; }, "an integer >= 0");
        options_.seed = static_cast<std::uint64_t>(
          parameter<int>(private_node_, "random_seed", static_cast<int>(options_.seed), [](int v) { return v >= 0; }, "an integer >= 0"));
        const auto positive = [](double v) { return std::isfinite(v) && v > 0; };
        options_.tolerance = parameter<double>(private_node_, "tolerance", options_.tolerance, positive, "a positive number");
        options_.initial_damping = parameter<double>(private_node_, "initial_damping", options_.initial_damping, positive, "a positive number");
        options_.max_step = parameter<double>(private_node_, "max_step", options_.max_step, positive, "a positive number");
        options_.joint_limit_margin = parameter<double>(private_node_, "joint_limit_margin", options_.joint_limit_margin,
                                                        [](double v) { return std::isfinite(v) && v >= 0 && v <= 1; }, "radians or metres in [0, 1]");
        transform_timeout_ = ros::Duration(parameter<double>(private_node_, "transform_timeout", 0.05,
                                                             [](double v) { return std::isfinite(v) && v >= 0 && v <= 10; }, "seconds in [0, 10]"));
    }

    void InverseKinematicsNode::applyInitialConfiguration()
    {
        const std::optional<Eigen::VectorXd> named = initialConfigurationFromParameters(*robot_, private_node_);
        if (!named)
        {
            return;
        }
        robot_state_ = *named;
        for (std::size_t index = 0; index < chain_index_.size(); ++index)
        {
            if (chain_index_[index] >= 0)
            {
                current_(chain_index_[index]) = robot_state_(static_cast<Eigen::Index>(index));
            }
        }
    }

    void InverseKinematicsNode::applyInitialPositions()
    {
        const gafro::System<double> &system = *robot_;
        current_ = solver_->getNeutralConfiguration();
        applyInitialConfiguration();
        // ~initial_positions: {joint: position} for any moving joint of the robot (a ready pose), clamped into its limits.
        std::map<std::string, double> initial;
        if (private_node_.hasParam("initial_positions") && !private_node_.getParam("initial_positions", initial))
        {
            throw std::invalid_argument("parameter " + private_node_.resolveName("initial_positions") + ": expected a map {joint name: position}");
        }
        for (const auto &[name, position] : initial)
        {
            const auto &robot_joints = system.getJointNames();
            const auto at = std::find(robot_joints.begin(), robot_joints.end(), name);
            if (at == robot_joints.end() || !std::isfinite(position))
            {
                throw std::invalid_argument("parameter " + private_node_.resolveName("initial_positions") + ": " +
                                            (at == robot_joints.end() ? gafro::unknownNameMessage("moving joint", "moving joints", name, robot_joints)
                                                                      : "joint '" + name + "': expected a finite position"));
            }
            const auto index = at - robot_joints.begin();
            const gafro::JointLimits<double> &l = system.getJoint(name).getLimits();
            robot_state_(index) = std::clamp(position, l.lower, l.upper);
            if (chain_index_[static_cast<std::size_t>(index)] >= 0)
            {
                current_(chain_index_[static_cast<std::size_t>(index)]) = robot_state_(index);
            }
        }
        current_ = solver_->clampToLimits(current_);
    }

    void InverseKinematicsNode::startStateStream()
    {
        const double publish_rate =
          parameter<double>(private_node_, "publish_rate", 50.0, [](double v) { return std::isfinite(v) && v >= 0 && v <= 1000; }, "Hz in [0, 1000]");
        if (publish_rate > 0)
        {
            state_timer_ = node_.createTimer(ros::Duration(1.0 / publish_rate), [this](const ros::TimerEvent &) {
                Eigen::VectorXd q;
                {
                    const std::lock_guard<std::mutex> lock(state_mutex_);
                    q = current_;
                }
                joint_states_publisher_.publish(robotStateMsg(q));
            });
        }
    }

    void InverseKinematicsNode::advertiseInterfaces()
    {
        pose_publisher_ = private_node_.advertise<geometry_msgs::PoseStamped>("solution_pose", 1, true);
        target_publisher_ = private_node_.advertise<gafro_msgs::PrimitivesStamped>("target", 1, true);
        tool_publisher_ = private_node_.advertise<gafro_msgs::PrimitivesStamped>("tool", 1, true);
        joint_states_subscriber_ = node_.subscribe("joint_states", 10, &InverseKinematicsNode::jointStatesCallback, this);
        target_pose_subscriber_ = private_node_.subscribe("target_pose", 10, &InverseKinematicsNode::targetPoseCallback, this);
        pose_service_ = node_.advertiseService("solve_inverse_kinematics", &InverseKinematicsNode::solvePose, this);
        primitive_service_ = node_.advertiseService("reach_primitive", &InverseKinematicsNode::reachPrimitive, this);
    }

    InverseKinematicsNode::~InverseKinematicsNode()
    {
        stopInteractiveTarget();
    }

    const ManipulatorSolver &InverseKinematicsNode::solver() const
    {
        return *solver_;
    }

    Eigen::VectorXd InverseKinematicsNode::seed(const sensor_msgs::JointState &request_seed) const
    {
        if (request_seed.name.size() > max_message_entries)
        {
            throw std::invalid_argument("seed: " + std::to_string(request_seed.name.size()) + " joints, more than the " +
                                        std::to_string(max_message_entries) + " a seed may name");
        }
        if (!request_seed.name.empty() || !request_seed.position.empty())
        {
            return fromJointState(request_seed, solver_->getJointNames());
        }
        // The current state: the latest joint_states or solution, so that a sequence of nearby targets stays on one branch.
        const std::lock_guard<std::mutex> lock(state_mutex_);
        return current_;
    }

    gafro::Motor<double> InverseKinematicsNode::rootFromFrame(const std::string &frame_id, const ros::Time &stamp) const
    {
        return lookupRootFromFrame(buffer_, solver_->getRootLink(), frame_id, stamp, transform_timeout_);
    }

    sensor_msgs::JointState InverseKinematicsNode::jointStateMsg(const Eigen::VectorXd &q) const
    {
        sensor_msgs::JointState message = toJointState(solver_->getJointNames(), q);
        message.header.stamp = ros::Time::now();
        return message;
    }

    sensor_msgs::JointState InverseKinematicsNode::robotStateMsg(const Eigen::VectorXd &q) const
    {
        Eigen::VectorXd independent;
        {
            const std::lock_guard<std::mutex> lock(state_mutex_);
            independent = robot_state_;
        }
        return wholeRobotState(*robot_, chain_index_, independent, q);
    }

    void InverseKinematicsNode::publish(const Eigen::VectorXd &q, const gafro_msgs::Primitives &target, const gafro_msgs::Primitives &tool)
    {
        // Every moving joint of the robot, so that robot_state_publisher places every link; the solution becomes the
        // state the stream publishes.
        {
            const std::lock_guard<std::mutex> lock(state_mutex_);
            current_ = q;
        }
        const sensor_msgs::JointState state = robotStateMsg(q);
        joint_states_publisher_.publish(state);
        geometry_msgs::PoseStamped pose;
        pose.header.stamp = state.header.stamp;
        pose.header.frame_id = solver_->getRootLink();
        pose.pose = toMsg(solver_->getEEMotor(q));
        pose_publisher_.publish(pose);
        gafro_msgs::PrimitivesStamped stamped;
        stamped.header = pose.header;
        stamped.primitives = target;
        target_publisher_.publish(stamped);
        stamped.primitives = tool;
        tool_publisher_.publish(stamped);
    }

    void InverseKinematicsNode::publishPose(const Eigen::VectorXd &q, const gafro::Motor<double> &target)
    {
        publish(q, motorPrimitivesMsg(target), motorPrimitivesMsg(solver_->getEEMotor(q)));
    }

    bool InverseKinematicsNode::solvePose(gafro_msgs::SolveInverseKinematics::Request &request, gafro_msgs::SolveInverseKinematics::Response &response)
    {
        guarded(response, [&] {
            gafro::Motor<double> target;
            requestField("target.pose", [&] { fromMsg(request.target.pose, target); });
            target = gafro::Motor<double>(rootFromFrame(request.target.header.frame_id, request.target.header.stamp) * target);
            const InverseKinematicsSolution solution = solver_->solve(target, requestField("seed", [&] { return seed(request.seed); }), options_);
            fillSolved(response, solution, jointStateMsg(solution.q));
            if (solution.success())
            {
                publishPose(solution.q, target);
            }
        });
        return true;
    }

    bool InverseKinematicsNode::reachPrimitive(gafro_msgs::ReachPrimitive::Request &request, gafro_msgs::ReachPrimitive::Response &response)
    {
        guarded(response, [&] {
            const gafro::Motor<double> root_from_frame = rootFromFrame(request.target.header.frame_id, request.target.header.stamp);
            const Primitive target = transformed(requestField("target.primitives", [&] { return onlyPrimitive(request.target.primitives); }),
                                                 root_from_frame);
            const Primitive tool = requestField("tool", [&] { return toolFromMsg(request.tool); });
            const InverseKinematicsSolution solution = solver_->solve(tool, target, requestField("seed", [&] { return seed(request.seed); }),
                                                                      options_);
            fillSolved(response, solution, jointStateMsg(solution.q));
            response.tool_at_solution.header.stamp = response.solution.header.stamp;
            response.tool_at_solution.header.frame_id = solver_->getRootLink();
            response.tool_at_solution.primitives = primitivesMsg(transformed(tool, solver_->getEEMotor(solution.q)));
            if (solution.success())
            {
                publish(solution.q, primitivesMsg(target), response.tool_at_solution.primitives);
            }
        });
        if (!response.success)
        {
            response.tool_at_solution = gafro_msgs::PrimitivesStamped();
        }
        return true;
    }

    void InverseKinematicsNode::jointStatesCallback(const sensor_msgs::JointState::ConstPtr &message)
    {
        try
        {
            if (message->name.size() > max_message_entries)
            {
                throw std::invalid_argument(std::to_string(message->name.size()) + " joints, more than " + std::to_string(max_message_entries));
            }
            // Joints off the chain: whichever the message names (a partial message updates those it has).
            if (message->name.size() == message->position.size())
            {
                const std::lock_guard<std::mutex> lock(state_mutex_);
                for (std::size_t k = 0; k < message->name.size(); ++k)
                {
                    const auto &names = robot_->getJointNames();
                    const auto at = std::find(names.begin(), names.end(), message->name[k]);
                    if (at != names.end() && std::isfinite(message->position[k]))
                    {
                        robot_state_(at - names.begin()) = message->position[k];
                    }
                }
            }
            const Eigen::VectorXd q = fromJointState(*message, solver_->getJointNames());
            const std::lock_guard<std::mutex> lock(state_mutex_);
            current_ = solver_->clampToLimits(q);
        }
        catch (const std::exception &e)
        {
            ROS_WARN_THROTTLE(5.0, "inverse kinematics: joint_states not used as a seed: %s", e.what());
        }
    }

    void InverseKinematicsNode::targetPoseCallback(const geometry_msgs::PoseStamped::ConstPtr &message)
    {
        gafro_msgs::SolveInverseKinematics::Request request;
        gafro_msgs::SolveInverseKinematics::Response response;
        request.target = *message;
        solvePose(request, response);
    }

}  // namespace gafro_ros
