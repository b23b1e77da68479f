// Tutorial 12: inverse kinematics of the Franka Emika Panda towards a pose.
//
// The residual is r(q) = log(~T M(q)) in Motor::Generator coordinates (e12, e13, e23, e1i, e2i, e3i): the
// screw that takes the target frame T to the end-effector frame M(q), seen from the target frame. Its
// rotational part has the length of the rotation angle between the frames, in radians; the translational
// part is in metres. SingleManipulatorMotorCost holds it with its exact Jacobian, the value 0.5 |r|^2, the
// gradient J^T r and the Gauss-Newton Hessian J^T J. How the solver works: inverse_kinematics_example.hpp.
#include "inverse_kinematics_example.hpp"

#include <gafro/optimization.hpp>

#include <iostream>

using namespace gafro;
using examples::str;

int main()
{
    // A reachable target: the end-effector pose of the reference configuration.
    const Motor<double> target = examples::panda().getEEMotor(examples::referenceConfiguration());
    std::cout << "reference configuration: " << str(examples::referenceConfiguration()) << "\n";
    std::cout << "target pose:\n" << str(target.toTransformationMatrix()) << "\n";

    // The cost at the start: the rotation angle and the linear part of the screw between the frames.
    const SingleManipulatorMotorCost<double, 7> cost(examples::panda(), target);
    const SingleManipulatorMotorCost<double, 7>::Residual r0 = cost.getError(examples::ready());
    std::cout << "residual at the start r(q0) = " << str(r0) << ": rotation by " << str(r0.head<3>().norm()) << " rad, linear part "
              << str(r0.tail<3>().norm()) << " m\n";
    const InverseKinematicsResult<double, 7> result = examples::solveFromReady(cost);

    // The Panda has one joint more than a pose needs: the solution need not be the reference configuration.
    const Motor<double> reached = examples::panda().getEEMotor(result.q);
    std::cout << "distance from the reference configuration |q - q_ref| = " << str((result.q - examples::referenceConfiguration()).norm()) << "\n";
    std::cout << "end-effector pose at the solution:\n" << str(reached.toTransformationMatrix()) << "\n";
    std::cout << "residual log(~T M(q)) at the solution: " << str(cost.getError(result.q)) << "\n";
    return result.converged() ? 0 : 1;
}
