// Tutorial 13 (point - point): inverse kinematics of the Franka Emika Panda, a point of the tool onto a point.
//
// Three constraints, the residual p - x in metres: the position of the tool point is prescribed, its
// orientation is free. How these tasks are built and solved: inverse_kinematics_example.hpp.
#include "inverse_kinematics_example.hpp"

#include <gafro/optimization.hpp>

#include <iostream>

using namespace gafro;
using examples::str;

int main()
{
    // The tool: a point 5 cm beyond the TCP along the tool z axis, in the end-effector frame. It lies on the
    // axis of joint 7, which therefore does not move it.
    const Point<double> tool(0.0, 0.0, 0.05);
    // The target: where the reference configuration puts the tool point.
    const Point<double> target = examples::moved(examples::referenceConfiguration(), tool);
    std::cout << "tool point " << str(tool.getEuclideanPoint()) << " -> target point " << str(target.getEuclideanPoint()) << "\n";

    const InverseKinematicsResult<double, 7> result = examples::reach(tool, target);
    const Point<double> p = examples::moved(result.q, tool);
    std::cout << "tool point at the solution: " << str(p.getEuclideanPoint()) << ", distance from the target " << str(distance(p, target)) << " m\n";
    return result.converged() ? 0 : 1;
}
