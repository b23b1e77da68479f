// Tutorial 13 (line - point): inverse kinematics of the Franka Emika Panda, the approach axis of the tool through a point.
//
// The approach axis of the tool, a line, is brought through a target point, say an object the tool is to
// point at: two constraints, the residual the point's offset from the tool line. The distance along the
// axis is free, and since the line is infinite the point may as well end up behind the TCP. How these tasks
// are built and solved: inverse_kinematics_example.hpp.
#include "inverse_kinematics_example.hpp"

#include <gafro/optimization.hpp>

#include <iostream>

using namespace gafro;
using examples::str;

int main()
{
    // The tool: the approach axis, the tool z axis through the TCP, in the end-effector frame.
    const Line<double> tool(Point<double>(0.0, 0.0, 0.0), Point<double>(0.0, 0.0, 0.1));
    // The target: the point 25 cm ahead of the TCP at the reference configuration.
    const Point<double> target = examples::moved(examples::referenceConfiguration(), Point<double>(0.0, 0.0, 0.25));
    std::cout << "tool line (gripper axis) along " << str(tool.getDirection()) << " -> target point " << str(target.getEuclideanPoint()) << "\n";

    const InverseKinematicsResult<double, 7> result = examples::reach(tool, target);
    const Line<double> axis = examples::moved(result.q, tool);
    const Eigen::Vector3d tcp = examples::panda().getEEMotor(result.q).getTranslation();
    std::cout << "gripper axis at the solution: along " << str(axis.getDirection()) << ", distance of the target from it " << str(distance(target, axis))
              << " m\nthe target lies " << str(axis.getDirection().dot(target.getEuclideanPoint() - tcp)) << " m along the axis from the TCP (negative: behind it)\n";
    return result.converged() ? 0 : 1;
}
