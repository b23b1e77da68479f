// The inverse-kinematics node's interactive target: a 6-DoF marker that the robot follows while it is dragged.
#include <chrono>
#include <cmath>
#include <gafro/gafro.hpp>
#include <gafro_ros/conversions.hpp>
#include <gafro_ros/inverse_kinematics_node.hpp>
#include <gafro_ros/marker_controls.hpp>
#include <gafro_ros/primitives.hpp>
#include <iomanip>
#include <sstream>
#include <std_msgs/String.h>
#include <tf2/exceptions.h>
#include <tf2_eigen/tf2_eigen.h>
#include <visualization_msgs/InteractiveMarker.h>
#include <visualization_msgs/Marker.h>

namespace gafro_ros
{
    namespace
    {
        const char *const marker_name = "target";

        /// Reached: the controls' usual look with a blue box; not reached: an orange box.
        std_msgs::ColorRGBA boxColour(bool reached)
        {
            return reached ? colour(0.2, 0.5, 1.0, 0.8) : colour(1.0, 0.45, 0.0, 0.9);
        }

        std::string modeName(InverseKinematicsNode::TargetMode mode)
        {
            switch (mode)
            {
                case InverseKinematicsNode::TargetMode::sphere:
                    return "point onto sphere";
                case InverseKinematicsNode::TargetMode::plane:
                    return "point onto plane";
                default:
                    return "pose";
            }
        }

        /// The tool of the point targets: the end-effector frame's origin.
        gafro::Point<double> endEffectorOrigin()
        {
            return gafro::Point<double>(Eigen::Vector3d(0.0, 0.0, 0.0));
        }

        /// The target of a point mode: the sphere of `radius` about the marker, or the plane through the marker normal to
        /// its z axis.
        gafro_msgs::Primitives pointTargetMsg(const gafro::Motor<double> &pose, InverseKinematicsNode::TargetMode mode, double radius)
        {
            const Eigen::Vector3d centre = pose.apply(gafro::Point<double>()).getEuclideanPoint();
            gafro_msgs::Primitives target;
            if (mode == InverseKinematicsNode::TargetMode::sphere)
            {
                gafro_msgs::Sphere sphere;
                sphere.center = tf2::toMsg(centre);
                sphere.radius = radius;
                appendEntry(target, sphere);
                return target;
            }
            const Eigen::Vector3d normal = pose.getRotor().toRotationMatrix().col(2);
            gafro_msgs::Plane plane;
            tf2::toMsg(normal, plane.normal);
            plane.distance = normal.dot(centre);
            appendEntry(target, plane);
            return target;
        }

        /// What a drag came to: the status, with the iterations and time when reached, the residual when out of reach.
        std::string dragStatus(InverseKinematicsNode::TargetMode mode, const InverseKinematicsSolution &solution, int iterations, double milliseconds)
        {
            std::ostringstream status;
            status << modeName(mode) << " target: " << solution.status;
            if (solution.success())
            {
                status << " in " << iterations << " iterations (" << std::fixed << std::setprecision(1) << milliseconds << " ms)";
            }
            else if (solution.status == "invalid_input")
            {
                status << ": the target is not one the robot can be asked to reach";
            }
            else
            {
                status << ": out of reach (residual " << std::setprecision(3) << solution.residual
                       << "); the robot stays at the best configuration reached";
            }
            return status.str();
        }
    }  // namespace

    void InverseKinematicsNode::startInteractiveTarget()
    {
        // A drag is solved from the current state without random restarts first (no branch jump for a small
        // drag); only a pose that this continuation does not reach gets the restarts of the service calls.
        drag_options_ = options_;
        drag_options_.restarts = 0;
        last_drag_ = solver_->getEEMotor(current_);
        status_publisher_ = private_node_.advertise<std_msgs::String>("status", 1, true);
        status_text_publisher_ = private_node_.advertise<visualization_msgs::Marker>("status_text", 1, true);
        marker_server_ = std::make_unique<interactive_markers::InteractiveMarkerServer>(private_node_.resolveName("target_marker"));
        const auto select = [this](const visualization_msgs::InteractiveMarkerFeedbackConstPtr &feedback) { markerFeedback(feedback); };
        const interactive_markers::MenuHandler::EntryHandle target = menu_.insert("Target");
        for (const TargetMode mode : { TargetMode::pose, TargetMode::sphere, TargetMode::plane })
        {
            const auto entry = menu_.insert(target, modeName(mode), select);
            menu_.setCheckState(entry, mode == mode_ ? interactive_markers::MenuHandler::CHECKED : interactive_markers::MenuHandler::UNCHECKED);
            menu_modes_[entry] = mode;
        }
        showMarker(last_drag_, true);
        publishStatus("ready: drag the marker (right-click for the target kind)", last_drag_, true);
        // The server and the menu are used on the callback thread only (the feedback, this timer): the worker
        // states the look it wants, the timer shows it.
        look_timer_ = node_.createTimer(ros::Duration(0.05), [this](const ros::TimerEvent &) {
            bool reached;
            TargetMode mode;
            {
                const std::lock_guard<std::mutex> lock(drag_mutex_);
                reached = look_reached_;
                mode = mode_;
            }
            if (reached != shown_reached_ || mode != shown_mode_)
            {
                visualization_msgs::InteractiveMarker current;
                const gafro::Motor<double> pose = [&] {
                    gafro::Motor<double> m;
                    if (marker_server_->get(marker_name, current))
                    {
                        fromMsg(current.pose, m);
                    }
                    return m;
                }();
                showMarker(pose, reached);
            }
        });
        drag_thread_ = std::thread([this] { dragWorker(); });
    }

    void InverseKinematicsNode::stopInteractiveTarget()
    {
        {
            const std::lock_guard<std::mutex> lock(drag_mutex_);
            stop_ = true;
        }
        drag_wakeup_.notify_all();
        if (drag_thread_.joinable())
        {
            drag_thread_.join();
        }
        marker_server_.reset();
    }

    void InverseKinematicsNode::showMarker(const gafro::Motor<double> &pose, bool reached)
    {
        visualization_msgs::InteractiveMarker marker;
        marker.header.frame_id = solver_->getRootLink();
        marker.name = marker_name;
        marker.description = "IK target (" + modeName(mode_) + ")";
        marker.scale = 0.2f;
        marker.pose = toMsg(pose);
        visualization_msgs::InteractiveMarkerControl box;
        box.name = "box";
        box.always_visible = true;
        box.interaction_mode = visualization_msgs::InteractiveMarkerControl::MOVE_ROTATE_3D;
        visualization_msgs::Marker shape;
        shape.type = mode_ == TargetMode::sphere ? visualization_msgs::Marker::SPHERE : visualization_msgs::Marker::CUBE;
        const double size = mode_ == TargetMode::pose ? 0.04 : (mode_ == TargetMode::sphere ? 0.03 : 0.02);
        shape.scale.x = shape.scale.y = shape.scale.z = size;
        shape.pose.orientation.w = 1;
        shape.color = boxColour(reached);
        box.markers.push_back(shape);
        marker.controls.push_back(box);
        using Control = visualization_msgs::InteractiveMarkerControl;
        marker.controls.push_back(axisControl("move_x", 1, 0, 0, Control::MOVE_AXIS));
        marker.controls.push_back(axisControl("rotate_x", 1, 0, 0, Control::ROTATE_AXIS));
        marker.controls.push_back(axisControl("move_y", 0, 1, 0, Control::MOVE_AXIS));
        marker.controls.push_back(axisControl("rotate_y", 0, 1, 0, Control::ROTATE_AXIS));
        marker.controls.push_back(axisControl("move_z", 0, 0, 1, Control::MOVE_AXIS));
        marker.controls.push_back(axisControl("rotate_z", 0, 0, 1, Control::ROTATE_AXIS));
        marker_server_->insert(marker, [this](const visualization_msgs::InteractiveMarkerFeedbackConstPtr &f) { markerFeedback(f); });
        menu_.apply(*marker_server_, marker_name);
        marker_server_->applyChanges();
        shown_reached_ = reached;
        shown_mode_ = mode_;
    }

    void InverseKinematicsNode::publishStatus(const std::string &status, const gafro::Motor<double> &pose, bool reached)
    {
        std_msgs::String message;
        message.data = status;
        status_publisher_.publish(message);
        visualization_msgs::Marker text;
        text.header.frame_id = solver_->getRootLink();
        text.header.stamp = ros::Time::now();
        text.ns = "gafro_inverse_kinematics";
        text.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
        text.action = visualization_msgs::Marker::ADD;
        text.pose = toMsg(pose);
        text.pose.position.z += 0.15;
        text.pose.orientation = geometry_msgs::Quaternion();
        text.pose.orientation.w = 1;
        text.scale.z = 0.04;
        text.color = reached ? colour(1, 1, 1, 1) : colour(1.0, 0.55, 0.1, 1);
        text.text = status;
        status_text_publisher_.publish(text);
    }

    void InverseKinematicsNode::markerFeedback(const visualization_msgs::InteractiveMarkerFeedbackConstPtr &feedback)
    {
        using Feedback = visualization_msgs::InteractiveMarkerFeedback;
        if (feedback->marker_name != marker_name)
        {
            ROS_WARN_THROTTLE(5.0, "inverse kinematics: feedback for marker '%s' ignored: the marker is '%s'", feedback->marker_name.c_str(), marker_name);
            return;
        }
        if (feedback->event_type == Feedback::MENU_SELECT)
        {
            const auto chosen = menu_modes_.find(feedback->menu_entry_id);
            if (chosen == menu_modes_.end())
            {
                return;
            }
            for (const auto &[entry, mode] : menu_modes_)
            {
                menu_.setCheckState(entry, mode == chosen->second ? interactive_markers::MenuHandler::CHECKED : interactive_markers::MenuHandler::UNCHECKED);
            }
            const std::lock_guard<std::mutex> lock(drag_mutex_);
            mode_ = chosen->second;
            pending_drag_ = last_drag_;  // the same pose, solved as the new kind of target
            drag_wakeup_.notify_one();
            return;
        }
        if (feedback->event_type != Feedback::POSE_UPDATE && feedback->event_type != Feedback::MOUSE_UP)
        {
            return;
        }
        try
        {
            gafro::Motor<double> pose;
            fromMsg(feedback->pose, pose);
            // The latest transform: a drag is about now, and rviz stamps feedback with its own clock.
            pose = gafro::Motor<double>(rootFromFrame(feedback->header.frame_id, ros::Time(0)) * pose);
            {
                const std::lock_guard<std::mutex> lock(drag_mutex_);
                pending_drag_ = pose;  // the latest wins: an older pose not yet solved is dropped
            }
            drag_wakeup_.notify_one();
            // The server keeps a dragged pose pending until changes are applied: applied now, every other client
            // (a second rviz, a late one) sees the marker where it was dragged.
            marker_server_->applyChanges();
        }
        catch (const std::exception &e)
        {
            // The server has taken the malformed pose as the marker's: put the marker back where it was.
            gafro::Motor<double> previous;
            {
                const std::lock_guard<std::mutex> lock(drag_mutex_);
                previous = last_drag_;
            }
            marker_server_->setPose(marker_name, toMsg(previous));
            marker_server_->applyChanges();
            const std::string status = std::string(dynamic_cast<const tf2::TransformException *>(&e) ? "transform_error: " : "invalid_input: ") +
                                       "feedback ignored: " + e.what();
            ROS_WARN_THROTTLE(1.0, "inverse kinematics: %s", status.c_str());
            publishStatus(status, previous, false);
        }
    }

    void InverseKinematicsNode::dragWorker()
    {
        for (;;)
        {
            gafro::Motor<double> pose;
            TargetMode mode;
            {
                std::unique_lock<std::mutex> lock(drag_mutex_);
                drag_wakeup_.wait(lock, [this] { return stop_ || pending_drag_.has_value(); });
                if (stop_)
                {
                    return;
                }
                pose = *pending_drag_;
                pending_drag_.reset();
                mode = mode_;
                last_drag_ = pose;
            }
            try
            {
                solveDrag(pose, mode);
            }
            catch (const std::exception &e)
            {
                publishStatus(std::string("error: ") + e.what(), pose, false);
            }
        }
    }

    InverseKinematicsSolution InverseKinematicsNode::solveDragTarget(const gafro::Motor<double> &pose, TargetMode mode,
                                                                     const gafro_msgs::Primitives &target, const Eigen::VectorXd &from,
                                                                     const gafro::InverseKinematicsOptions<double> &options) const
    {
        if (mode == TargetMode::pose)
        {
            return solver_->solve(pose, from, options);
        }
        std::vector<Primitive> point_target;
        fromMsg(target, point_target);
        return solver_->solve(endEffectorOrigin(), point_target.front(), from, options);
    }

    InverseKinematicsSolution InverseKinematicsNode::solveDragWithRestarts(const gafro::Motor<double> &pose, TargetMode mode,
                                                                           const gafro_msgs::Primitives &target, const Eigen::VectorXd &from,
                                                                           int &iterations) const
    {
        InverseKinematicsSolution solution = solveDragTarget(pose, mode, target, from, drag_options_);
        iterations = solution.iterations;
        if (!solution.success() && solution.status != "invalid_input" && options_.restarts > 0)
        {
            const InverseKinematicsSolution restarted = solveDragTarget(pose, mode, target, from, options_);
            iterations += restarted.iterations;
            if (restarted.success() || restarted.residual < solution.residual)
            {
                solution = restarted;
            }
        }
        return solution;
    }

    void InverseKinematicsNode::solveDrag(const gafro::Motor<double> &pose, TargetMode mode)
    {
        const auto started = std::chrono::steady_clock::now();
        Eigen::VectorXd from;
        {
            const std::lock_guard<std::mutex> lock(state_mutex_);
            from = current_;
        }
        const gafro_msgs::Primitives target = mode == TargetMode::pose ? gafro_msgs::Primitives() : pointTargetMsg(pose, mode, target_radius_);
        int iterations = 0;
        const InverseKinematicsSolution solution = solveDragWithRestarts(pose, mode, target, from, iterations);
        const double milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
        const bool reached = solution.success();
        // The robot moves to the solution, or to the best configuration reached (finite and within the limits).
        if (solution.status != "invalid_input" && solution.q.allFinite())
        {
            if (mode == TargetMode::pose)
            {
                publishPose(solution.q, pose);
            }
            else
            {
                gafro_msgs::Primitives tool;
                appendEntry(tool, toMsg(solver_->getEEMotor(solution.q).apply(endEffectorOrigin())));
                publish(solution.q, target, tool);
            }
        }
        publishStatus(dragStatus(mode, solution, iterations, milliseconds), pose, reached);
        // The marker's colour says whether the robot reached it (shown by look_timer_); its pose stays the user's.
        const std::lock_guard<std::mutex> lock(drag_mutex_);
        look_reached_ = reached;
    }

}  // namespace gafro_ros
