// The paper's ROS example: the Franka Emika Panda reaching a point, a line, a plane, a sphere, a circle and a
// point pair, each solution shown in turn in rviz.
//
//   roslaunch gafro_examples visualizing_geometric_primitives.launch [target:=sphere] [period:=4]
//
// For each task, a tool primitive carried by the hand (its tool centre point, or its approach axis) is
// brought onto a target primitive in the base frame by gafro's inverse kinematics (gafro_ros'
// ManipulatorSolver, on the robot_description). The node publishes, 10 times a second:
//   /joint_states       the solution (robot_state_publisher turns it into the robot's TF frames)
//   ~target             the target primitive (gafro_msgs/PrimitivesStamped, in the base frame)
//   ~tool               the tool primitive in the end-effector frame: rviz places it through TF, where the
//                       hand is at the solution (gafro_msgs/PrimitivesStamped)
//   ~status             the task, the solver's status and residual (visualization_msgs/Marker, text)
// and moves on to the next task every `period` seconds (parameter ~target: one task's name, or "all").
//
// `visualizing_geometric_primitives --check` solves the six tasks without ROS (the robot from gafro's
// panda.yaml) and verifies each solution independently of gafro: the tool moved by the pose of the Panda's
// Denavit-Hartenberg chain (Eigen only) lies on the target by Euclidean geometry, within the joint limits.

#include <gafro/gafro.hpp>
#include <gafro/optimization.hpp>
#include <gafro/robot.hpp>
#include <gafro_msgs/PrimitivesStamped.h>
#include <gafro_ros/conversions.hpp>
#include <gafro_ros/inverse_kinematics_solver.hpp>
#include <gafro_ros/joint_state.hpp>
#include <gafro_ros/primitives.hpp>
#include <gafro_ros/robot_description.hpp>
#include <panda_dh_reference.hpp>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <visualization_msgs/Marker.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <iostream>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

namespace
{
    /// The Eigen-only reference of --check: the Panda's tool centre point from its published modified DH parameters
    /// (gafro/tests/panda_dh_reference.hpp, the one the C++ tests use).
    Eigen::Isometry3d dhPose(const Eigen::Matrix<double, 7, 1> &q)
    {
        return gafro_test::pandaDhPose(q);
    }

    using gafro::Point;
    using Vector3 = Eigen::Vector3d;

    struct Task
    {
        std::string name;
        gafro_ros::Primitive tool;    // in the end-effector frame
        gafro_ros::Primitive target;  // in the base frame
        std::string description;
        // The Euclidean incidence error of the tool's point p and axis z (unit), from the target's definition.
        std::function<double(const Vector3 &p, const Vector3 &z)> error;
    };

    std::vector<Task> tasks()
    {
        const Point<double> tcp;  // the tool centre point: the end-effector frame's origin
        const gafro::Line<double> axis(Point<double>(), Point<double>(0, 0, 0.1));
        std::vector<Task> t;
        const Vector3 x(0.5, 0.3, 0.5);
        t.push_back({ "point", tcp, Point<double>(x), "the tool centre point onto a point",
                      [x](const Vector3 &p, const Vector3 &) { return (p - x).norm(); } });
        const Vector3 lp(0.45, -0.25, 0.0), ld(0, 0, 1);
        t.push_back({ "line", axis, gafro::Line<double>::fromPointAndDirection(lp, ld), "the hand's approach axis onto a vertical line",
                      [lp, ld](const Vector3 &p, const Vector3 &z) { return std::max((p - lp).cross(ld).norm(), z.cross(ld).norm()); } });
        const Vector3 n = Vector3(1, 0, 1).normalized();
        const double d = 0.55;
        t.push_back({ "plane", tcp, gafro::Plane<double>::fromNormalAndDistance(n, d), "the tool centre point onto a tilted plane",
                      [n, d](const Vector3 &p, const Vector3 &) { return std::abs(n.dot(p) - d); } });
        const Vector3 c(0.35, -0.35, 0.35);
        const double r = 0.12;
        t.push_back({ "sphere", tcp, gafro::Sphere<double>::fromCenterAndSquaredRadius(c, r * r), "the tool centre point onto a sphere",
                      [c, r](const Vector3 &p, const Vector3 &) { return std::abs((p - c).norm() - r); } });
        const Vector3 cc(0.4, 0.0, 0.75), cn(0, 0, 1);
        const double cr = 0.15;
        t.push_back({ "circle", tcp, gafro::Circle<double>::fromCenterNormalAndSquaredRadius(cc, cn, cr * cr),
                      "the tool centre point onto a horizontal circle", [cc, cn, cr](const Vector3 &p, const Vector3 &) {
                          const Vector3 v = p - cc;
                          const double h = cn.dot(v);
                          return std::hypot(h, (v - h * cn).norm() - cr);
                      } });
        const Vector3 a(0.3, 0.45, 0.3), b(0.55, 0.45, 0.3);
        t.push_back({ "point_pair", tcp, gafro::PointPair<double>(Point<double>(a), Point<double>(b)),
                      "the tool centre point onto one point of a pair",
                      [a, b](const Vector3 &p, const Vector3 &) { return std::min((p - a).norm(), (p - b).norm()); } });
        return t;
    }

    /// The Panda's "ready" configuration (a named configuration of its robot file): the start of every solve.
    Eigen::VectorXd ready()
    {
        static const Eigen::VectorXd q = gafro::FrankaEmikaRobot<double>().getNamedConfiguration("ready");
        return q;
    }

    gafro::InverseKinematicsOptions<double> options()
    {
        return {};  // the defaults
    }

    gafro_msgs::PrimitivesStamped stamped(const gafro_ros::Primitive &primitive, const std::string &frame, const ros::Time &stamp)
    {
        gafro_msgs::PrimitivesStamped m;
        m.header.frame_id = frame;
        m.header.stamp = stamp;
        m.primitives = gafro_ros::toMsg(std::vector<gafro_ros::Primitive>{ primitive });
        return m;
    }

    /// Two lines: the task, then the solver's status, residual and iterations.
    std::string summary(const Task &task, const gafro_ros::InverseKinematicsSolution &s)
    {
        char text[256];
        std::snprintf(text, sizeof text, "%s\n%s, residual %.1e, %d iterations", task.description.c_str(), s.status.c_str(), s.residual,
                      s.iterations);
        return text;
    }

    int check()
    {
        const gafro_ros::ManipulatorSolver solver(gafro::loadSystem<double>(gafro::robotDirectory() + "/panda.yaml"), "panda_hand_tcp_joint");
        double max_error = 0.0;
        for (const Task &task : tasks())
        {
            const auto s = solver.solve(task.tool, task.target, ready(), options());
            std::cout << task.name << ": " << s.status << ", residual " << s.residual << ", " << s.iterations << " iterations\n";
            const Eigen::Isometry3d pose = dhPose(s.q.head<7>());
            const bool inside = ((s.q - solver.getJointLimitsMin()).array() >= 0).all() && ((solver.getJointLimitsMax() - s.q).array() >= 0).all();
            // A failed solve, or one outside the limits, counts as an infinite error.
            const double error = s.success() && inside ? task.error(pose.translation(), pose.linear().col(2)) : std::numeric_limits<double>::infinity();
            std::cout << "  verify " << task.name << ": Euclidean incidence at the DH pose: " << error << "\n";
            max_error = std::isnan(error) ? std::numeric_limits<double>::infinity() : std::max(max_error, error);
        }
        std::cout << "check visualizing_geometric_primitives: max error " << max_error << "\n";
        return max_error < 1e-6 ? 0 : 1;
    }
}  // namespace

int main(int argc, char **argv)
{
    if (argc > 1 && std::strcmp(argv[1], "--check") == 0)
    {
        return check();
    }
    ros::init(argc, argv, "visualizing_geometric_primitives");
    ros::NodeHandle node, private_node("~");
    try
    {
        const gafro_ros::ManipulatorSolver solver(gafro_ros::loadSystemFromParameter(node), private_node.param<std::string>("end_effector_joint", "panda_hand_tcp_joint"));
        const std::string only = private_node.param<std::string>("target", "all");
        const double period = private_node.param("period", 4.0);
        if (!(period > 0.0) || !std::isfinite(period))
        {
            throw std::invalid_argument("~period is " + std::to_string(period) + ": expected a positive number of seconds");
        }
        std::vector<Task> shown;
        std::vector<gafro_ros::InverseKinematicsSolution> solutions;
        for (const Task &task : tasks())
        {
            if (only == "all" || only == task.name)
            {
                shown.push_back(task);
                solutions.push_back(solver.solve(task.tool, task.target, ready(), options()));
                ROS_INFO_STREAM(task.name << ": " << solutions.back().status << ", residual " << solutions.back().residual);
            }
        }
        if (shown.empty())
        {
            throw std::invalid_argument("~target is '" + only + "': expected all, point, line, plane, sphere, circle or point_pair");
        }
        auto joints = node.advertise<sensor_msgs::JointState>("joint_states", 1);
        auto target = private_node.advertise<gafro_msgs::PrimitivesStamped>("target", 1);
        auto tool = private_node.advertise<gafro_msgs::PrimitivesStamped>("tool", 1);
        auto status = private_node.advertise<visualization_msgs::Marker>("status", 1);
        std::vector<std::string> names = solver.getJointNames();
        names.insert(names.end(), solver.getHeldJoints().begin(), solver.getHeldJoints().end());
        const ros::WallTime start = ros::WallTime::now();
        ros::Rate rate(10);
        while (ros::ok())
        {
            const std::size_t k = static_cast<std::size_t>((ros::WallTime::now() - start).toSec() / period) % shown.size();
            const ros::Time now = ros::Time::now();
            Eigen::VectorXd q(names.size());
            q << solutions[k].q, Eigen::Map<const Eigen::VectorXd>(solver.getHeldPositions().data(), solver.getHeldPositions().size());
            sensor_msgs::JointState state = gafro_ros::toJointState(names, q);
            state.header.stamp = now;
            joints.publish(state);
            target.publish(stamped(shown[k].target, solver.getRootLink(), now));
            tool.publish(stamped(shown[k].tool, solver.getEELink(), now));
            visualization_msgs::Marker text;
            text.header.frame_id = solver.getRootLink();
            text.header.stamp = now;
            text.ns = "status";
            text.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
            text.pose.position.z = 1.15;
            text.pose.orientation.w = 1.0;
            text.scale.z = 0.045;
            text.color.r = text.color.g = text.color.b = text.color.a = 1.0;
            text.text = summary(shown[k], solutions[k]);
            status.publish(text);
            ros::spinOnce();
            rate.sleep();
        }
    }
    catch (const std::exception &e)
    {
        std::fprintf(stderr, "visualizing_geometric_primitives: %s\n", e.what());
        return 1;
    }
    return 0;
}
