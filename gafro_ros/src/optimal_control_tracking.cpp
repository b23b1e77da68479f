// The optimal-control node's simulated robot: the plant stepped at ~control_rate, the controller thread, the target from
// ~target and from the interactive marker, and the tool paths.
#include <algorithm>
#include <gafro/gafro.hpp>
#include <gafro_ros/conversions.hpp>
#include <gafro_ros/marker_controls.hpp>
#include <gafro_ros/node_parameters.hpp>
#include <gafro_ros/optimal_control_node.hpp>
#include <gafro_ros/reach_request.hpp>
#include <gafro_ros/tf2.hpp>
#include <limits>
#include <std_msgs/String.h>
#include <tf2_eigen/tf2_eigen.h>
#include <variant>
#include <visualization_msgs/InteractiveMarker.h>
#include <visualization_msgs/Marker.h>

namespace gafro_ros
{
    namespace
    {
        const char *const marker_name = "target";

        /// The point of a tool whose path is drawn, in the end-effector frame: a point tool's position, the point of a
        /// line or plane tool nearest to the frame's origin.
        Eigen::Vector3d toolPoint(const Primitive &tool)
        {
            if (const auto *point = std::get_if<gafro::Point<double>>(&tool))
            {
                return point->getEuclideanPoint();
            }
            if (const auto *line = std::get_if<gafro::Line<double>>(&tool))
            {
                return line->getClosestPointToOrigin();
            }
            if (const auto *plane = std::get_if<gafro::Plane<double>>(&tool))
            {
                return plane->getNormal() * plane->getDistance();
            }
            return Eigen::Vector3d::Zero();
        }
    }  // namespace

    void OptimalControlNode::startTracking()
    {
        if (private_node_.param<bool>("interactive", true))
        {
            marker_server_ = std::make_unique<interactive_markers::InteractiveMarkerServer>(private_node_.resolveName("target_marker"));
            showMarker(endEffectorOrigin(start_));
        }
        publishStatus("ready: publish a target on ~target, or drag the marker; the end-effector frame's origin reaches for it");
        target_subscriber_ = private_node_.subscribe("target", 10, &OptimalControlNode::targetCallback, this);
        // The thread last: nothing that may throw follows it in the constructor.
        control_thread_ = std::thread([this] { controlWorker(); });
    }

    void OptimalControlNode::stopTracking()
    {
        {
            const std::lock_guard<std::mutex> lock(control_mutex_);
            stop_ = true;
        }
        control_wakeup_.notify_all();
        if (control_thread_.joinable())
        {
            control_thread_.join();
        }
        marker_server_.reset();
    }

    Eigen::Vector3d OptimalControlNode::endEffectorOrigin(const Eigen::VectorXd &q) const
    {
        return model_->chain().getEEMotor(q).apply(gafro::Point<double>(0.0, 0.0, 0.0)).getEuclideanPoint();
    }

    void OptimalControlNode::plantStep()
    {
        Eigen::VectorXd q, v, u;
        bool driven = false, stale = false;
        {
            const std::lock_guard<std::mutex> lock(control_mutex_);
            q = q_;
            v = v_;
            const std::uint64_t k = step_ - solution_step_;
            if (solution_.cols() > 0 && k < static_cast<std::uint64_t>(solution_.cols()))
            {
                // The torques of the controller's latest solution for this step.
                u = solution_.col(static_cast<Eigen::Index>(k));
                driven = true;
            }
            else if (solution_.cols() > 0)
            {
                // The controller has not answered within its whole horizon: no torques are planned for this step, and
                // the robot stops rather than keep the last ones without feedback.
                solution_.resize(0, 0);
                stale = true;
            }
        }
        if (stale)
        {
            ROS_WARN("optimal control: the controller fell behind its whole horizon; the robot holds still until its next tick");
            v.setZero();
        }
        if (driven)
        {
            stepPlant(q, v, u);
        }
        {
            const std::lock_guard<std::mutex> lock(control_mutex_);
            q_ = q;
            v_ = v;
            ++step_;
        }
        control_wakeup_.notify_one();
        try
        {
            joint_states_publisher_.publish(wholeRobotState(*robot_, chain_index_, robot_state_, q));
        }
        catch (const std::exception &e)
        {
            ROS_ERROR_THROTTLE(5.0, "optimal control: joint_states not published: %s", e.what());
        }
    }

    void OptimalControlNode::stepPlant(Eigen::VectorXd &q, Eigen::VectorXd &v, const Eigen::VectorXd &u) const
    {
        try
        {
            Eigen::VectorXd q_next = q, v_next = v;
            model_->simulate(q_next, v_next, u, control_period_);
            if (q_next.allFinite() && v_next.allFinite())
            {
                q = q_next;
                v = v_next;
                return;
            }
            ROS_ERROR_THROTTLE(5.0, "optimal control: the plant's step is not finite; the robot holds still");
        }
        catch (const std::exception &e)
        {
            ROS_ERROR_THROTTLE(5.0, "optimal control: the plant's step failed (%s); the robot holds still", e.what());
        }
        v.setZero();
    }

    void OptimalControlNode::controlWorker()
    {
        std::uint64_t solved = std::numeric_limits<std::uint64_t>::max();
        std::string last_error;
        for (;;)
        {
            Eigen::VectorXd q, v;
            std::optional<Primitive> target;
            std::uint64_t step = 0;
            {
                std::unique_lock<std::mutex> lock(control_mutex_);
                // A tick from each new state of the plant; a slower tick takes the latest state and skips the others.
                control_wakeup_.wait(lock, [&] { return stop_ || (target_.has_value() && step_ != solved); });
                if (stop_)
                {
                    return;
                }
                q = q_;
                v = v_;
                step = step_;
                target = target_;
            }
            solved = step;
            const std::string refused = refusalOf([&] { controlTick(*target, q, v, step); });
            if (!refused.empty())
            {
                // No torques for the steps ahead: the robot stops (it is not driven by an earlier solution without feedback).
                const std::lock_guard<std::mutex> lock(control_mutex_);
                solution_.resize(0, 0);
                v_.setZero();
            }
            if (!refused.empty() && refused != last_error)
            {
                ROS_WARN("optimal control: the controller's tick failed: %s", refused.c_str());
                publishStatus("the controller's tick failed: " + refused);
            }
            last_error = refused;
        }
    }

    void OptimalControlNode::controlTick(const Primitive &target, const Eigen::VectorXd &q, const Eigen::VectorXd &v, std::uint64_t step)
    {
        const TrackingTick tick = model_->track(tool_, target, q, v, start_, tracking_options_);
        {
            const std::lock_guard<std::mutex> lock(control_mutex_);
            solution_ = tick.torques;
            solution_step_ = step;
        }
        const ros::WallTime now = ros::WallTime::now();
        if (tick.positions.cols() > 0 && (now - last_path_).toSec() >= path_period_)
        {
            last_path_ = now;
            publishToolPath(tick.positions, tool_, false);
        }
    }

    void OptimalControlNode::setTarget(const Primitive &target)
    {
        checkReachable(tool_, target);
        {
            const std::lock_guard<std::mutex> lock(control_mutex_);
            target_ = target;
        }
        control_wakeup_.notify_one();
        gafro_msgs::PrimitivesStamped message;
        message.header.stamp = ros::Time::now();
        message.header.frame_id = model_->chain().getRootLink();
        message.primitives = primitivesMsg(target);
        target_publisher_.publish(message);
        publishStatus(std::string("tracking: the end-effector frame's origin onto a ") + kindName(target) + " target");
    }

    void OptimalControlNode::targetCallback(const gafro_msgs::PrimitivesStamped::ConstPtr &message)
    {
        const std::string refused = refusalOf([&] {
            const gafro::Motor<double> root_from_frame = rootFromFrame(message->header.frame_id, message->header.stamp);
            setTarget(transformed(requestField("target.primitives", [&] { return onlyPrimitive(message->primitives); }), root_from_frame));
        });
        if (!refused.empty())
        {
            ROS_WARN_THROTTLE(1.0, "optimal control: target ignored: %s", refused.c_str());
            publishStatus(refused + " (the target is ignored: the controller keeps the previous one)");
        }
    }

    void OptimalControlNode::markerFeedback(const visualization_msgs::InteractiveMarkerFeedbackConstPtr &feedback)
    {
        using Feedback = visualization_msgs::InteractiveMarkerFeedback;
        if (feedback->marker_name != marker_name || (feedback->event_type != Feedback::POSE_UPDATE && feedback->event_type != Feedback::MOUSE_UP))
        {
            return;
        }
        const std::string refused = refusalOf([&] {
            gafro::Motor<double> pose;
            fromMsg(feedback->pose, pose);
            // The latest transform: a drag is about now, and rviz stamps feedback with its own clock.
            pose = gafro::Motor<double>(rootFromFrame(feedback->header.frame_id, ros::Time(0)) * pose);
            const Eigen::Vector3d centre = pose.apply(gafro::Point<double>(0.0, 0.0, 0.0)).getEuclideanPoint();
            setTarget(gafro::Sphere<double>(gafro::Point<double>(centre), target_radius_));
            // Applied now, every other client (a second rviz, a late one) sees the marker where it was dragged.
            marker_server_->applyChanges();
        });
        if (!refused.empty())
        {
            ROS_WARN_THROTTLE(1.0, "optimal control: marker feedback ignored: %s", refused.c_str());
            publishStatus(refused + " (the marker's feedback is ignored)");
        }
    }

    void OptimalControlNode::showMarker(const Eigen::Vector3d &position)
    {
        visualization_msgs::InteractiveMarker marker;
        marker.header.frame_id = model_->chain().getRootLink();
        marker.name = marker_name;
        marker.description = "MPC target (the sphere about it)";
        marker.scale = 0.2f;
        marker.pose.position = tf2::toMsg(position);
        marker.pose.orientation.w = 1;
        // A ball to drag freely, and the three axes to move along: the target has a position only.
        visualization_msgs::InteractiveMarkerControl ball;
        ball.name = "ball";
        ball.always_visible = true;
        ball.interaction_mode = visualization_msgs::InteractiveMarkerControl::MOVE_3D;
        visualization_msgs::Marker shape;
        shape.type = visualization_msgs::Marker::SPHERE;
        shape.scale.x = shape.scale.y = shape.scale.z = 0.03;
        shape.pose.orientation.w = 1;
        shape.color = colour(0.2, 0.5, 1.0, 0.8);
        ball.markers.push_back(shape);
        marker.controls.push_back(ball);
        using Control = visualization_msgs::InteractiveMarkerControl;
        marker.controls.push_back(axisControl("move_x", 1, 0, 0, Control::MOVE_AXIS));
        marker.controls.push_back(axisControl("move_y", 0, 1, 0, Control::MOVE_AXIS));
        marker.controls.push_back(axisControl("move_z", 0, 0, 1, Control::MOVE_AXIS));
        marker_server_->insert(marker, [this](const visualization_msgs::InteractiveMarkerFeedbackConstPtr &f) { markerFeedback(f); });
        marker_server_->applyChanges();
    }

    void OptimalControlNode::publishStatus(const std::string &status)
    {
        std_msgs::String message;
        message.data = status;
        status_publisher_.publish(message);
    }

    void OptimalControlNode::publishToolPath(const Eigen::MatrixXd &positions, const Primitive &tool, bool planned)
    {
        const gafro::Point<double> point(toolPoint(tool));
        visualization_msgs::Marker path;
        path.header.frame_id = model_->chain().getRootLink();
        path.header.stamp = ros::Time::now();
        path.ns = planned ? "plan" : "controller";
        path.id = 0;
        path.type = visualization_msgs::Marker::LINE_STRIP;
        path.action = visualization_msgs::Marker::ADD;
        path.pose.orientation.w = 1;
        path.scale.x = 0.005;
        path.color = planned ? colour(0.2, 0.6, 1.0, 0.9) : colour(0.1, 1.0, 0.3, 0.9);
        path.points.reserve(static_cast<std::size_t>(positions.cols()));
        for (Eigen::Index k = 0; k < positions.cols(); ++k)
        {
            const Eigen::VectorXd q = positions.col(k);
            const Eigen::Vector3d p = model_->chain().getEEMotor(q).apply(point).getEuclideanPoint();
            path.points.push_back(tf2::toMsg(p));
        }
        path_publisher_.publish(path);
    }

}  // namespace gafro_ros
