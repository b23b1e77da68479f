// Tutorial 13 (point - sphere): inverse kinematics of the Franka Emika Panda, a point of the tool onto a sphere.
//
// The tool point is brought onto a sphere of 15 cm radius: one constraint, the signed distance |p - c| - r.
// How these tasks are built and solved: inverse_kinematics_example.hpp.
#include "inverse_kinematics_example.hpp"

#include <gafro/optimization.hpp>

#include <iostream>

using namespace gafro;
using examples::str;

int main()
{
    // The tool: a point 5 cm beyond the TCP along the tool z axis, in the end-effector frame.
    const Point<double> tool(0.0, 0.0, 0.05);
    // The target: a sphere through where the reference configuration puts the tool point.
    const Eigen::Vector3d x = examples::moved(examples::referenceConfiguration(), tool).getEuclideanPoint();
    const Sphere<double> target(Point<double>(Eigen::Vector3d(x + 0.15 * Eigen::Vector3d(1.0, -1.0, 1.0).normalized())), 0.15);
    std::cout << "tool point " << str(tool.getEuclideanPoint()) << " -> target sphere, centre " << str(target.getCenter()) << ", radius "
              << str(target.getRadius()) << "\n";

    const InverseKinematicsResult<double, 7> result = examples::reach(tool, target);
    const Point<double> p = examples::moved(result.q, tool);
    std::cout << "tool point at the solution: " << str(p.getEuclideanPoint()) << ", distance from the sphere " << str(distance(p, target)) << " m\n";
    return result.converged() ? 0 : 1;
}
