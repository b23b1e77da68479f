// Tutorial 13 (point - plane): inverse kinematics of the Franka Emika Panda, a point of the tool onto a plane.
//
// The tool point is brought onto a tilted plane: one constraint, the signed distance n.p - delta. How these
// tasks are built and solved: inverse_kinematics_example.hpp.
#include "inverse_kinematics_example.hpp"

#include <gafro/optimization.hpp>

#include <iostream>

using namespace gafro;
using examples::str;

int main()
{
    // The tool: a point 5 cm beyond the TCP along the tool z axis, in the end-effector frame.
    const Point<double> tool(0.0, 0.0, 0.05);
    // The target: a tilted plane through where the reference configuration puts the tool point.
    const Eigen::Vector3d x = examples::moved(examples::referenceConfiguration(), tool).getEuclideanPoint();
    const Plane<double> target(Point<double>(x), Point<double>(Eigen::Vector3d(x + Eigen::Vector3d(0.3, 0.0, 0.1))),
                               Point<double>(Eigen::Vector3d(x + Eigen::Vector3d(0.0, 0.3, -0.05))));
    std::cout << "tool point " << str(tool.getEuclideanPoint()) << " -> target plane, normal " << str(target.getNormal()) << ", distance "
              << str(target.getDistance()) << "\n";

    const InverseKinematicsResult<double, 7> result = examples::reach(tool, target);
    const Point<double> p = examples::moved(result.q, tool);
    std::cout << "tool point at the solution: " << str(p.getEuclideanPoint()) << ", distance from the plane " << str(distance(p, target)) << " m\n";
    return result.converged() ? 0 : 1;
}
