// Tutorial 11: geometric primitives attached to the end effector of the Franka Emika Panda.
//
// The end-effector motor M = getEEMotor(q) is the pose of the tool centre point (TCP) frame in the base
// frame. Geometry rigidly attached to the tool is easiest to describe in the TCP frame: the TCP itself, the
// approach axis (the tool z axis), the plane between the fingers, a sphere around a grasped ball, the rim of
// a cup in the gripper. M.apply(X) = M X ~M moves any of them to the base frame in one step and returns the
// primitive's own type, whose direction, normal, centre or radius reads as before. Any link pose of the
// robot (computeLinkMotor) moves primitives alike.
#include "example_support.hpp"

#include <gafro/robot.hpp>

#include <iostream>
#include <numbers>

using namespace gafro;
using examples::str;

int main()
{
    using Robot = FrankaEmikaRobot<double>;
    const Robot robot;

    // The primitives in the TCP frame.
    const Point<double> tcp;  // the origin e0
    const Line<double> approach(Point<double>(0.0, 0.0, 0.0), Point<double>(0.0, 0.0, 0.1));
    const Plane<double> finger_plane(Point<double>(0.0, 0.0, 0.0), Point<double>(0.0, 0.1, 0.0), Point<double>(0.0, 0.0, 0.1));
    const Sphere<double> ball(Point<double>(0.0, 0.0, 0.03), 0.04);
    const Circle<double> rim(Point<double>(0.03, 0.0, 0.06), Point<double>(0.0, 0.03, 0.06), Point<double>(-0.03, 0.0, 0.06));
    std::cout << "in the TCP frame: finger plane normal " << str(finger_plane.getNormal()) << ", cup rim radius " << str(rim.getRadius()) << "\n";

    // The Panda reaching forward and down.
    const double pi = std::numbers::pi;
    const Robot::Vector q = (Robot::Vector() << 0.0, -0.25 * pi, 0.0, -0.75 * pi, 0.0, 0.5 * pi, 0.25 * pi).finished();
    const Motor<double> M = robot.getEEMotor(q);
    std::cout << "q = " << str(q) << "\nend-effector motor M = " << str(M) << "\n";

    // Moved to the base frame.
    const Line<double> approach_world = M.apply(approach);
    const Plane<double> plane_world = M.apply(finger_plane);
    const Sphere<double> ball_world = M.apply(ball);
    const Circle<double> rim_world = M.apply(rim);
    std::cout << "\nin the base frame\n";
    std::cout << "  TCP: " << str(M.apply(tcp).getEuclideanPoint()) << "\n";
    std::cout << "  approach axis: direction " << str(approach_world.getDirection()) << "\n";
    std::cout << "  finger plane: normal " << str(plane_world.getNormal()) << ", distance " << str(plane_world.getDistance()) << "\n";
    std::cout << "  ball: centre " << str(ball_world.getCenter()) << ", radius " << str(ball_world.getRadius()) << "\n";
    std::cout << "  cup rim: centre " << str(rim_world.getCenter()) << ", radius " << str(rim_world.getRadius()) << ", normal "
              << str(rim_world.getPlane().getNormal()) << "\n";

    // Where does the approach axis meet the table z = 0?
    const auto hit = intersect(approach_world, Plane<double>::fromNormalAndDistance(Eigen::Vector3d::UnitZ(), 0.0));
    std::cout << "  the approach axis meets the table z = 0 at " << str(hit->getEuclideanPoint()) << "\n";

    // Does the ball touch an obstacle, a sphere of 10 cm radius? The signed distance of the two surfaces is
    // the distance of the centres less both radii.
    const Sphere<double> obstacle(Point<double>(0.55, 0.25, 0.2), 0.1);
    const double gap = distance(Point<double>(ball_world.getCenter()), obstacle) - ball_world.getRadius();
    std::cout << "  gap between the ball and the obstacle: " << str(gap) << " m (" << (gap < 0.0 ? "overlap" : "free") << ")\n";

    // The inverse motion brings the rim back to the TCP frame.
    std::cout << "  ~M applied to the moved rim: centre " << str(M.inverse().apply(rim_world).getCenter()) << "\n";

    // A point of the left finger, given in the finger's own frame.
    const Motor<double> finger = robot.computeLinkMotor("panda_leftfinger", System<double>::Vector(q));
    std::cout << "  left fingertip: " << str(finger.apply(Point<double>(0.0, 0.01, 0.045)).getEuclideanPoint()) << "\n";
    return 0;
}
