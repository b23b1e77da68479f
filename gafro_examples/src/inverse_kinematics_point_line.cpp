// Tutorial 13 (point - line): inverse kinematics of the Franka Emika Panda, a point of the tool onto a line.
//
// The tool point is brought onto a rail parallel to the y axis: two constraints (the residual
// (1 - d d^T)(p - a) has three components, but its part along d is always zero); the tool point may slide
// along the rail. How these tasks are built and solved: inverse_kinematics_example.hpp.
#include "inverse_kinematics_example.hpp"

#include <gafro/optimization.hpp>

#include <iostream>

using namespace gafro;
using examples::str;

int main()
{
    // The tool: a point 5 cm beyond the TCP along the tool z axis, in the end-effector frame.
    const Point<double> tool(0.0, 0.0, 0.05);
    // The target: the rail through where the reference configuration puts the tool point.
    const Eigen::Vector3d x = examples::moved(examples::referenceConfiguration(), tool).getEuclideanPoint();
    const Line<double> target(Point<double>(Eigen::Vector3d(x - 0.2 * Eigen::Vector3d::UnitY())), Point<double>(Eigen::Vector3d(x + 0.3 * Eigen::Vector3d::UnitY())));
    std::cout << "tool point " << str(tool.getEuclideanPoint()) << " -> target line through " << str(target.getClosestPointToOrigin()) << " along "
              << str(target.getDirection()) << "\n";

    const InverseKinematicsResult<double, 7> result = examples::reach(tool, target);
    const Point<double> p = examples::moved(result.q, tool);
    std::cout << "tool point at the solution: " << str(p.getEuclideanPoint()) << ", distance from the line " << str(distance(p, target)) << " m\n";
    return result.converged() ? 0 : 1;
}
