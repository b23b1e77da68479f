// Tutorial 13 (point - pointpair): inverse kinematics of the Franka Emika Panda, a point of the tool onto either point of a pair.
//
// A point pair is a 0-sphere: the tool point is brought onto whichever of its two points is nearer, the
// residual p - (the nearer point). Both points are reachable (the tool point at two random configurations);
// the solver may end at either. How these tasks are built and solved: inverse_kinematics_example.hpp.
#include "inverse_kinematics_example.hpp"

#include <gafro/optimization.hpp>

#include <algorithm>
#include <cstdint>
#include <iostream>

using namespace gafro;
using examples::str;

int main()
{
    // The tool: a point 5 cm beyond the TCP along the tool z axis, in the end-effector frame.
    const Point<double> tool(0.0, 0.0, 0.05);
    // The target: the tool point at the reference configuration, and at another random one (seed 8).
    const Point<double> first = examples::moved(examples::referenceConfiguration(), tool);
    const Point<double> second = examples::moved(examples::panda().getRandomConfiguration(std::uint64_t(8)), tool);
    const PointPair<double> target(first, second);
    std::cout << "tool point " << str(tool.getEuclideanPoint()) << " -> target point pair " << str(first.getEuclideanPoint()) << " and "
              << str(second.getEuclideanPoint()) << "\n";

    const InverseKinematicsResult<double, 7> result = examples::reach(tool, target);
    const Point<double> p = examples::moved(result.q, tool);
    const double to_first = distance(p, first), to_second = distance(p, second);
    std::cout << "tool point at the solution: " << str(p.getEuclideanPoint()) << ", distances from the two points " << str(to_first) << " m and "
              << str(to_second) << " m\ndistance from the nearer point " << str(std::min(to_first, to_second)) << " m\n";
    return result.converged() ? 0 : 1;
}
