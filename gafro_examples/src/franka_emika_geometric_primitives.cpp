// Tutorial 11: geometric primitives attached to the end effector of the Franka Emika Panda.
//
// The end-effector motor M = getEEMotor(q) is the pose of the tool centre point (TCP) frame in the base
// frame. Geometry that is rigidly attached to the tool is easiest to describe in the TCP frame: the TCP
// itself, the approach axis (the tool z axis), the plane between the fingers, a sphere around a grasped
// object, the rim of a cup held by the gripper. M.apply(X) = M X ~M moves any of these primitives to the
// base frame in one step, and returns the primitive's own type: a Line stays a Line, a Circle a Circle,
// with its direction, centre, radius or normal readable as before.
//
// Because the sandwich product is an outermorphism, moving a primitive is the same as building it from
// moved points: M (P1 ^ P2 ^ ei) ~M = (M P1 ~M) ^ (M P2 ~M) ^ ei. The program checks each moved primitive
// against the primitive through the defining points moved by the Eigen::Isometry3d of the same motor
// (motor.toIsometry()), and its direction, normal, centre and radius against the Eigen transform; it also
// anchors that transform to the Panda's Denavit-Hartenberg parameters.

#include "example_support.hpp"

#include <gafro/robot.hpp>

#include <Eigen/Geometry>
#include <cmath>
#include <exception>
#include <iostream>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

using namespace gafro;
using examples::ErrorLog;
using examples::maxAbsDiff;

namespace
{
    using Robot = FrankaEmikaRobot<double>;

    using examples::dhPose;

    std::string str(const Eigen::Vector3d &v)
    {
        // (rounding-level values, such as -1e-17, print as 0)
        const auto clean = [](double x) { return std::abs(x) < 5e-7 ? 0.0 : x; };
        return "(" + std::to_string(clean(v.x())) + ", " + std::to_string(clean(v.y())) + ", " + std::to_string(clean(v.z())) + ")";
    }

    template <class A, class B>
    double coefficientDifference(const A &a, const B &b)
    {
        return (a - b).evaluate().maxAbsCoefficient();
    }

    /// The primitives attached to the tool, by their defining points in the TCP frame.
    struct ToolGeometry
    {
        // A marker on the hand, 2 cm beside and 5 cm behind the TCP.
        Eigen::Vector3d marker{ 0.02, 0.0, -0.05 };
        // The approach axis: the tool z axis through the TCP.
        Eigen::Vector3d axis_start{ 0.0, 0.0, 0.0 }, axis_end{ 0.0, 0.0, 0.1 };
        // The plane between the fingers (the tool y-z plane), through three of its points.
        Eigen::Vector3d plane_1{ 0.0, 0.0, 0.0 }, plane_2{ 0.0, 0.1, 0.0 }, plane_3{ 0.0, 0.0, 0.1 };
        // A sphere of 4 cm radius around a grasped ball 3 cm beyond the TCP.
        Eigen::Vector3d ball_center{ 0.0, 0.0, 0.03 };
        double ball_radius = 0.04;
        // The 3 cm rim of a cup, 6 cm beyond the TCP, around the tool z axis: three points of it.
        double rim_radius = 0.03, rim_height = 0.06;
        Eigen::Vector3d rim_1{ rim_radius, 0.0, rim_height }, rim_2{ 0.0, rim_radius, rim_height }, rim_3{ -rim_radius, 0.0, rim_height };
    };
}  // namespace

int main()
{
    ErrorLog log;
    try
    {
        const Robot robot;
        const ToolGeometry tool;

        // The primitives in the TCP frame.
        const Point<double> tcp;  // the origin e0 of the TCP frame
        const Point<double> marker(tool.marker);
        const Line<double> approach(Point<double>(tool.axis_start), Point<double>(tool.axis_end));
        const Plane<double> finger_plane(Point<double>(tool.plane_1), Point<double>(tool.plane_2), Point<double>(tool.plane_3));
        const Sphere<double> ball(Point<double>(tool.ball_center), tool.ball_radius);
        const Circle<double> rim(Point<double>(tool.rim_1), Point<double>(tool.rim_2), Point<double>(tool.rim_3));
        std::cout << "=== Primitives in the TCP frame ===\n";
        std::cout << "TCP point: " << tcp << "\n";
        std::cout << "approach line: " << approach << ", direction " << str(approach.getDirection()) << "\n";
        std::cout << "finger plane: " << finger_plane << ", normal " << str(finger_plane.getNormal()) << "\n";
        std::cout << "ball sphere: " << ball << ", radius " << ball.getRadius() << "\n";
        std::cout << "cup rim circle: centre " << str(rim.getCenter()) << ", radius " << rim.getRadius() << "\n";
        log.add("rim radius in the TCP frame = 0.03", std::abs(rim.getRadius() - tool.rim_radius));

        // An obstacle in the world, for a distance query below.
        const Eigen::Vector3d obstacle_center(0.55, 0.25, 0.2);
        const double obstacle_radius = 0.1;
        const Sphere<double> obstacle(Point<double>(obstacle_center), obstacle_radius);

        const double pi = std::numbers::pi;
        const std::vector<std::pair<std::string, Robot::Vector>> configurations{
            { "ready", (Robot::Vector() << 0.0, -0.25 * pi, 0.0, -0.75 * pi, 0.0, 0.5 * pi, 0.25 * pi).finished() },
            { "reaching", (Robot::Vector() << 0.6, 0.3, -0.2, -1.8, 0.4, 2.2, -0.5).finished() },
            { "random (seed 3)", robot.getRandomConfiguration(std::uint64_t(3)) },
        };
        for (const auto &[name, q] : configurations)
        {
            std::cout << "\n=== " << name << ": q = " << q.transpose() << " ===\n";
            const Motor<double> M = robot.getEEMotor(q);
            const Eigen::Isometry3d iso = M.toIsometry();
            const Eigen::Matrix3d R = iso.linear();
            std::cout << "EE motor: " << M << "\n";
            log.add("toIsometry() of the EE motor against the DH pose", maxAbsDiff(iso.matrix(), dhPose(q).matrix()));

            // Points: the TCP goes to the translation of the motor, other points to iso * x.
            const Point<double> tcp_world = M.apply(tcp);
            const Point<double> marker_world = M.apply(marker);
            std::cout << "TCP in the world: " << str(tcp_world.getEuclideanPoint()) << "\n";
            std::cout << "marker in the world: " << str(marker_world.getEuclideanPoint()) << "\n";
            log.add("TCP point against the isometry's translation", maxAbsDiff(tcp_world.getEuclideanPoint(), iso.translation()));
            log.add("marker point against iso * x", maxAbsDiff(marker_world.getEuclideanPoint(), Eigen::Vector3d(iso * tool.marker)));
            log.add("marker point against Point(iso * x), all coefficients", coefficientDifference(marker_world, Point<double>(Eigen::Vector3d(iso * tool.marker))));

            // The approach line: the tool z axis through the TCP.
            const Line<double> approach_world = M.apply(approach);
            const Line<double> approach_expected(Point<double>(Eigen::Vector3d(iso * tool.axis_start)), Point<double>(Eigen::Vector3d(iso * tool.axis_end)));
            std::cout << "approach line in the world: direction " << str(approach_world.getDirection()) << ", closest point to the base "
                      << str(approach_world.getClosestPointToOrigin()) << "\n";
            log.add("approach line against the line through the moved points", coefficientDifference(approach_world, approach_expected));
            log.add("approach direction against the tool z axis R e3", maxAbsDiff(approach_world.getDirection(), Eigen::Vector3d(R.col(2))));
            log.add("approach moment against p_tcp x R e3", maxAbsDiff(approach_world.getMoment(), Eigen::Vector3d(iso.translation().cross(R.col(2)))));
            // Where does the approach axis hit the table plane z = 0? (when it points down)
            const Eigen::Vector3d d = approach_world.getDirection();
            if (d.z() < -1e-3)
            {
                const Eigen::Vector3d hit = iso.translation() - iso.translation().z() / d.z() * d;
                std::cout << "the approach axis meets the table z = 0 at " << str(hit) << "\n";
                log.add("the table point lies on the moved line: Point ^ L = 0", (Point<double>(hit) ^ approach_world).evaluate().maxAbsCoefficient());
            }

            // The plane between the fingers.
            const Plane<double> plane_world = M.apply(finger_plane);
            const Plane<double> plane_expected(Point<double>(Eigen::Vector3d(iso * tool.plane_1)), Point<double>(Eigen::Vector3d(iso * tool.plane_2)),
                                               Point<double>(Eigen::Vector3d(iso * tool.plane_3)));
            std::cout << "finger plane in the world: normal " << str(plane_world.getNormal()) << ", distance " << plane_world.getDistance() << "\n";
            log.add("finger plane against the plane through the moved points", coefficientDifference(plane_world, plane_expected));
            log.add("finger plane normal against the tool x axis R e1", maxAbsDiff(plane_world.getNormal(), Eigen::Vector3d(R.col(0))));
            log.add("finger plane distance against R e1 . p_tcp", std::abs(plane_world.getDistance() - R.col(0).dot(iso.translation())));

            // The sphere around the grasped ball.
            const Sphere<double> ball_world = M.apply(ball);
            const Eigen::Vector3d ball_center_world = iso * tool.ball_center;
            std::cout << "ball sphere in the world: centre " << str(ball_world.getCenter()) << ", radius " << ball_world.getRadius() << "\n";
            log.add("ball centre against iso * c", maxAbsDiff(ball_world.getCenter(), ball_center_world));
            log.add("ball radius is kept", std::abs(ball_world.getRadius() - tool.ball_radius));
            log.add("ball against Sphere(Point(iso * c), r)", coefficientDifference(ball_world, Sphere<double>(Point<double>(ball_center_world), tool.ball_radius)));
            // Does the ball touch the obstacle? Two spheres overlap when the distance of their centres is
            // below the sum of the radii; the inner product of the dual spheres gives it without Euclidean
            // vectors: -S1* . S2* = 0.5 (|c1 - c2|^2 - r1^2 - r2^2) for unit weights.
            const Point<double> ball_dual = ball_world.getDual(), obstacle_dual = obstacle.getDual();
            const double inner = -(ball_dual | obstacle_dual).evaluate().get<blades::scalar>() / (ball_dual.weight() * obstacle_dual.weight());
            const double inner_eigen =
              0.5 * ((ball_center_world - obstacle_center).squaredNorm() - tool.ball_radius * tool.ball_radius - obstacle_radius * obstacle_radius);
            const double gap = (ball_center_world - obstacle_center).norm() - tool.ball_radius - obstacle_radius;
            std::cout << "ball - obstacle: -S1*.S2* = " << inner << ", gap between the surfaces " << gap << " m ("
                      << (gap < 0.0 ? "overlap" : "free") << ")\n";
            log.add("-S1*.S2* against 0.5 (|c1 - c2|^2 - r1^2 - r2^2)", std::abs(inner - inner_eigen));

            // The rim of the cup.
            const Circle<double> rim_world = M.apply(rim);
            const Circle<double> rim_expected(Point<double>(Eigen::Vector3d(iso * tool.rim_1)), Point<double>(Eigen::Vector3d(iso * tool.rim_2)),
                                              Point<double>(Eigen::Vector3d(iso * tool.rim_3)));
            const Eigen::Vector3d rim_center_world = iso * Eigen::Vector3d(0.0, 0.0, tool.rim_height);
            std::cout << "cup rim in the world: centre " << str(rim_world.getCenter()) << ", radius " << rim_world.getRadius() << ", plane normal "
                      << str(rim_world.getPlane().getNormal()) << "\n";
            log.add("rim against the circle through the moved points", coefficientDifference(rim_world, rim_expected));
            log.add("rim centre against iso * (0, 0, 0.06)", maxAbsDiff(rim_world.getCenter(), rim_center_world));
            log.add("rim radius is kept", std::abs(rim_world.getRadius() - tool.rim_radius));
            log.add("rim plane normal against the tool z axis R e3", maxAbsDiff(rim_world.getPlane().getNormal(), Eigen::Vector3d(R.col(2))));
            log.add("rim plane distance against R e3 . centre", std::abs(rim_world.getPlane().getDistance() - R.col(2).dot(rim_center_world)));

            // Back to the TCP frame with the inverse motion.
            const Motor<double> M_inverse = M.inverse();
            log.add("~M moves the rim back to the TCP frame", coefficientDifference(M_inverse.apply(rim_world), rim));
            log.add("~M moves the approach line back to the TCP frame", coefficientDifference(M_inverse.apply(approach_world), approach));

            // The same for a point on a finger: any link pose of the system moves primitives alike.
            const Motor<double> finger = robot.computeLinkMotor("panda_leftfinger", System<double>::Vector(q));
            const Eigen::Vector3d fingertip(0.0, 0.01, 0.045);  // in the finger frame
            const Eigen::Vector3d fingertip_world = finger.apply(Point<double>(fingertip)).getEuclideanPoint();
            std::cout << "left fingertip in the world: " << str(fingertip_world) << "\n";
            log.add("fingertip against the isometry of the finger link", maxAbsDiff(fingertip_world, Eigen::Vector3d(finger.toIsometry() * fingertip)));
            // The finger link is the hand translated by 0.0584 m along z; the TCP 0.1034 m.
            log.add("fingertip against iso_tcp * (0, 0.01, 0.045 + 0.0584 - 0.1034)",
                    maxAbsDiff(fingertip_world, Eigen::Vector3d(iso * Eigen::Vector3d(0.0, 0.01, 0.045 + 0.0584 - 0.1034))));
        }
    }
    catch (const std::exception &error)
    {
        std::cout << "error: " << error.what() << "\n";
        log.max_error = std::numeric_limits<double>::infinity();
    }

    const double max_error = std::isnan(log.max_error) ? std::numeric_limits<double>::infinity() : log.max_error;
    std::cout << "check franka_emika_geometric_primitives: max error " << max_error << std::endl;
    return max_error < 1e-6 ? 0 : 1;
}
