#include <algorithm>
#include <cmath>
#include <gafro/gafro.hpp>
#include <gafro/robot/SystemLoader.hpp>
#include <gafro/robot/UrdfLoader.hpp>
#include <gafro_ros/conversions.hpp>
#include <gafro_ros/inverse_kinematics_node.hpp>
#include <gafro_ros/joint_state.hpp>
#include <gafro_ros/robot_description.hpp>
#include <gafro_ros/tf2.hpp>
#include <tf2/exceptions.h>

namespace gafro_ros
{
    namespace
    {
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

        /// The one typed primitive of a request field: exactly one entry, not a multivector.
        Primitive onlyPrimitive(const gafro_msgs::Primitives &p)
        {
            const std::size_t count = entryCount(p);
            if (count != 1)
            {
                throw std::invalid_argument("expected exactly one primitive, got " + std::to_string(count));
            }
            if (!p.multivectors.empty())
            {
                throw std::invalid_argument("expected a typed primitive (point, point pair, line, circle, plane or sphere), got a multivector");
            }
            std::vector<Primitive> one;
            fromMsg(p, one);
            return one.front();
        }

        /// Runs `convert`, prefixing the message of an invalid_argument with the request field it is about.
        template <class Convert>
        auto field(const char *name, Convert convert)
        {
            try
            {
                return convert();
            }
            catch (const std::invalid_argument &e)
            {
                throw std::invalid_argument(std::string(name) + ": " + e.what());
            }
        }

        /// A tool is a point, a line or a plane.
        Primitive toolFromMsg(const gafro_msgs::Primitives &p)
        {
            Primitive tool = onlyPrimitive(p);
            if (!std::holds_alternative<gafro::Point<double>>(tool) && !std::holds_alternative<gafro::Line<double>>(tool) &&
                !std::holds_alternative<gafro::Plane<double>>(tool))
            {
                throw std::invalid_argument("expected a point, a line or a plane");
            }
            return tool;
        }

        /// A Primitives message holding one primitive.
        gafro_msgs::Primitives primitivesMsg(const Primitive &primitive)
        {
            return toMsg(std::vector<Primitive>{ primitive });
        }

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
            try
            {
                solve();
            }
            catch (const tf2::TransformException &e)
            {
                fail(response, std::string("transform_error: ") + e.what());
            }
            catch (const std::invalid_argument &e)
            {
                fail(response, std::string("invalid_input: ") + e.what());
            }
            catch (const std::domain_error &e)
            {
                // What the algebra refuses of a request (an imaginary round, a degenerate primitive) is the request's fault.
                fail(response, std::string("invalid_input: ") + e.what());
            }
            catch (const std::exception &e)
            {
                fail(response, std::string("error: ") + e.what());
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
        std::vector<std::string> unresolved;
        const std::string description = private_node_.param<std::string>("robot_description_parameter", "robot_description");
        // Kinematics only: no inertia, however invalid, keeps the node from serving (each one is warned about once).
        gafro::RobotFileOptions load_options;
        load_options.inertia = gafro::InertiaPolicy::ignore;
        load_options.soft_limits = soft_limits;
        gafro::System<double> system = loadSystemFromParameter(node_, description, &unresolved, load_options);
        // The semantic description (MoveIt's SRDF, beside robot_description when a launch loads one): its group states
        // are the robot's named configurations (~initial_configuration picks the start).
        const std::string semantic = private_node_.param<std::string>("robot_description_semantic_parameter", description + "_semantic");
        if (std::string srdf; node_.getParam(semantic, srdf) && !srdf.empty())
        {
            gafro::addNamedConfigurationsFromSrdfString(system, srdf, node_.resolveName(semantic));
        }
        for (const std::string &warning : system.getWarnings())
        {
            ROS_WARN("inverse kinematics: %s", warning.c_str());
        }
        if (!unresolved.empty())
        {
            ROS_WARN("inverse kinematics: %zu mesh URIs name packages that are not installed (the first: '%s'); only visuals use them",
                     unresolved.size(), unresolved.front().c_str());
        }
        robot_ = std::make_unique<gafro::System<double>>(system);
    }

    std::string InverseKinematicsNode::makeSolver()
    {
        const gafro::System<double> &system = *robot_;
        // The chain may start inside the tree (a humanoid's torso, a mobile base's arm mount).
        // An empty string (a launch file's default) means the parameter is not given.
        std::string base_link = private_node_.param<std::string>("base_link", "");
        if (base_link.empty())
        {
            base_link = system.getRootLink();
        }
        if (!system.hasLink(base_link))
        {
            throw std::invalid_argument("~base_link: " + gafro::unknownNameMessage("link", "links", base_link, gafro::detail::namesOf(system.getLinks())));
        }
        const gafro::System<double> below = base_link == system.getRootLink() ? system : system.subtree(base_link);
        std::string end_effector;
        if (!private_node_.getParam("end_effector_joint", end_effector) || end_effector.empty())
        {
            end_effector = ManipulatorSolver::onlyLeafJoint(below);
        }
        if (!below.hasJoint(end_effector) && system.hasJoint(end_effector))
        {
            throw std::invalid_argument("~end_effector_joint: joint '" + end_effector + "' is not below ~base_link '" + base_link + "'");
        }
        solver_ = std::make_unique<ManipulatorSolver>(below, end_effector);
        return end_effector;
    }

    void InverseKinematicsNode::initialiseRobotState()
    {
        const gafro::System<double> &system = *robot_;
        // The whole robot's joints: those of the chain come from solutions, the others from joint_states.
        robot_state_ = Eigen::VectorXd::Zero(system.getDoF());
        for (int i = 0; i < system.getDoF(); ++i)
        {
            const std::string &name = system.getJointNames()[static_cast<std::size_t>(i)];
            const auto &chain = solver_->getJointNames();
            const auto at = std::find(chain.begin(), chain.end(), name);
            chain_index_.push_back(at == chain.end() ? -1 : static_cast<int>(at - chain.begin()));
            const gafro::JointLimits<double> &l = system.getJoint(name).getLimits();
            robot_state_(i) = std::isfinite(l.lower) && std::isfinite(l.upper) ? 0.5 * (l.lower + l.upper) : std::clamp(0.0, l.lower, l.upper);
        }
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
        // ~initial_configuration: a named configuration of the semantic description; "ready" when there is one.
        const gafro::System<double> &system = *robot_;
        std::string name;
        const bool given = private_node_.getParam("initial_configuration", name) && !name.empty();
        if (!given)
        {
            name = "ready";
        }
        if (!system.hasNamedConfiguration(name))
        {
            if (given)
            {
                throw std::invalid_argument(
                  "parameter " + private_node_.resolveName("initial_configuration") + ": " +
                  gafro::unknownNameMessage("named configuration", "named configurations", name, system.getNamedConfigurationNames()) +
                  " (the group states of the robot_description_semantic)");
            }
            return;
        }
        robot_state_ = system.getNamedConfiguration(name);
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
        const std::string frame = !frame_id.empty() && frame_id[0] == '/' ? frame_id.substr(1) : frame_id;
        if (frame.empty() || frame == solver_->getRootLink())
        {
            return gafro::Motor<double>();
        }
        // An unknown frame fails at once; waiting (up to ~transform_timeout) is for frames tf knows.
        if (!buffer_._frameExists(frame))
        {
            throw tf2::LookupException("unknown frame '" + frame + "': tf has no such frame (the request's header.frame_id)");
        }
        const geometry_msgs::TransformStamped transform = buffer_.lookupTransform(solver_->getRootLink(), frame, stamp, transform_timeout_);
        gafro::Motor<double> motor;
        fromMsg(transform.transform, motor);
        return motor;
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
        for (std::size_t i = 0; i < chain_index_.size(); ++i)
        {
            if (chain_index_[i] >= 0)
            {
                independent(static_cast<Eigen::Index>(i)) = q(chain_index_[i]);
            }
        }
        sensor_msgs::JointState message = toJointState(robot_->getMovingJointNames(), robot_->getMovingJointPositions(independent));
        message.header.stamp = ros::Time::now();
        return message;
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
            field("target.pose", [&] { fromMsg(request.target.pose, target); });
            target = gafro::Motor<double>(rootFromFrame(request.target.header.frame_id, request.target.header.stamp) * target);
            const InverseKinematicsSolution solution = solver_->solve(target, field("seed", [&] { return seed(request.seed); }), options_);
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
            const Primitive target = transformed(field("target.primitives", [&] { return onlyPrimitive(request.target.primitives); }),
                                                 root_from_frame);
            const Primitive tool = field("tool", [&] { return toolFromMsg(request.tool); });
            const InverseKinematicsSolution solution = solver_->solve(tool, target, field("seed", [&] { return seed(request.seed); }), options_);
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
