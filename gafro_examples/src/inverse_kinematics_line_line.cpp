// Tutorial 13 (line - line): inverse kinematics of the Franka Emika Panda, the approach axis of the tool onto a line.
//
// The approach axis of the tool is brought onto a target line, oriented: the residual (d - d*, m - m*)
// compares the unit directions and the moments. Coincidence of two lines is four constraints (the six
// residual components are tied by |d| = 1 and d.m = 0); the rotation about the axis and the position of
// the TCP along it are free. How these tasks are built and solved: inverse_kinematics_example.hpp.
#include "inverse_kinematics_example.hpp"

#include <gafro/optimization.hpp>

#include <iostream>

using namespace gafro;
using examples::str;

int main()
{
    // The tool: the approach axis, the tool z axis through the TCP, in the end-effector frame.
    const Line<double> tool(Point<double>(0.0, 0.0, 0.0), Point<double>(0.0, 0.0, 0.1));
    // The target: the approach axis at the reference configuration, with the same orientation.
    const Line<double> moved = examples::moved(examples::referenceConfiguration(), tool);
    const Eigen::Vector3d u = moved.getDirection(), a = moved.getClosestPointToOrigin();
    const Line<double> target(Point<double>(Eigen::Vector3d(a - 0.2 * u)), Point<double>(Eigen::Vector3d(a + 0.3 * u)));
    std::cout << "tool line (gripper axis) along " << str(tool.getDirection()) << " -> target line through " << str(a) << " along " << str(u) << "\n";

    const InverseKinematicsResult<double, 7> result = examples::reach(tool, target);
    const Line<double> axis = examples::moved(result.q, tool);
    std::cout << "gripper axis at the solution: along " << str(axis.getDirection()) << ", through " << str(axis.getClosestPointToOrigin()) << "\n";
    return result.converged() ? 0 : 1;
}
