// Optimal control of the Franka Emika Panda: the tool point reaches a sphere in one second, from rest at the "ready"
// configuration, driven by joint torques within the effort limits.
//
// The state is x = (q, v), the control the torques u; the horizon is 100 nodes of 0.01 s of the Panda's forward
// dynamics (semi-implicit Euler). The cost keeps the torques near gravity compensation, the posture near the start and
// the joints away from their limits, and brings the tool onto the sphere at the last node (ShootingCostWeights).
// Box-FDDP solves it from rest, printing the cost after each iteration.
#include "example_support.hpp"

#include <gafro/optimization.hpp>

#include <algorithm>
#include <cstdio>
#include <iostream>

using namespace gafro;
using examples::str;

int main()
{
    const FrankaEmikaRobot<double> robot;
    const Eigen::Matrix<double, 7, 1> ready = robot.getNamedConfiguration("ready");
    Eigen::Matrix<double, 14, 1> x0;
    x0 << ready, Eigen::Matrix<double, 7, 1>::Zero();  // at rest

    // The tool: a point 5 cm beyond the TCP along the tool z axis. The target: a sphere of 5 cm radius.
    const Point<double> tool(0.0, 0.0, 0.05);
    const Sphere<double> target(Point<double>(0.4, 0.2, 0.5), 0.05);
    using Task = SingleManipulatorTarget<double, 7, Point<double>, Sphere<double>>;
    const ManipulatorShootingProblem<double, 7, Task> problem(robot, Task(robot, tool, target), x0);
    std::cout << "tool point " << str(tool.getEuclideanPoint()) << " -> sphere, centre " << str(target.getCenter()) << ", radius "
              << str(target.getRadius()) << "; " << problem.nodes() << " nodes of " << str(problem.dt()) << " s\n";

    const BoxFddpResult<double, 7> result = solveBoxFddp(problem);
    for (std::size_t i = 0; i < result.costs.size(); ++i)
    {
        std::printf("iteration %2zu  cost %.6e\n", i, double(result.costs[i]));
    }
    const double error = problem.taskResidual(result.xs.back());
    double largest_torque = 0.0;
    for (const Eigen::Matrix<double, 7, 1> &u : result.us)
    {
        largest_torque = std::max(largest_torque, u.cwiseQuotient(problem.getControlUpperBound()).cwiseAbs().maxCoeff());
    }
    std::cout << "status: " << toString(result.status) << " after " << result.iterations << " iterations\n";
    std::printf("final tool error %.2e m, largest torque %.0f %% of its effort limit\n", error, 100.0 * largest_torque);
    std::cout << "tool within 0.1 mm of the sphere: " << (error <= 1e-4 ? "yes" : "no") << "\n";
    return error <= 1e-4 ? 0 : 1;
}
