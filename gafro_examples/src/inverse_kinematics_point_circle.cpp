// Tutorial 13 (point - circle): inverse kinematics of the Franka Emika Panda, a point of the tool onto a circle.
//
// The tool point is brought onto a horizontal ring of 10 cm radius: two constraints, the residual (height
// above the circle's plane, in-plane distance from the centre - radius). How these tasks are built and
// solved: inverse_kinematics_example.hpp.
#include "inverse_kinematics_example.hpp"

#include <gafro/optimization.hpp>

#include <iostream>

using namespace gafro;
using examples::str;

int main()
{
    // The tool: a point 5 cm beyond the TCP along the tool z axis, in the end-effector frame.
    const Point<double> tool(0.0, 0.0, 0.05);
    // The target: the ring through where the reference configuration puts the tool point, centred 10 cm
    // from it along -x, through two more points a quarter turn away.
    const Eigen::Vector3d x = examples::moved(examples::referenceConfiguration(), tool).getEuclideanPoint();
    const Eigen::Vector3d c = x - 0.1 * Eigen::Vector3d::UnitX(), y = 0.1 * Eigen::Vector3d::UnitY();
    const Circle<double> target(Point<double>(x), Point<double>(Eigen::Vector3d(c + y)), Point<double>(Eigen::Vector3d(c - y)));
    std::cout << "tool point " << str(tool.getEuclideanPoint()) << " -> target circle, centre " << str(target.getCenter()) << ", radius "
              << str(target.getRadius()) << ", normal " << str(target.getPlane().getNormal()) << "\n";

    const InverseKinematicsResult<double, 7> result = examples::reach(tool, target);
    const Point<double> p = examples::moved(result.q, tool);
    std::cout << "tool point at the solution: " << str(p.getEuclideanPoint()) << ", distance from the circle's plane "
              << str(distance(p, target.getPlane())) << " m, from its centre " << str(distance(p, Point<double>(target.getCenter()))) << " m\n";
    return result.converged() ? 0 : 1;
}
