// What the inverse-kinematics tutorials share (inverse_kinematics.cpp and inverse_kinematics_<tool>_<target>.cpp),
// and the one place that says how they work.
//
// Inverse kinematics looks for a joint vector q that brings the end effector to a target. gafro states
// the mismatch as a residual r(q), zero exactly at the target, and minimises 0.5 |r|^2:
//   - towards a pose T (SingleManipulatorMotorCost): r(q) = log(~T M(q)), the screw that takes the target
//     frame to the end-effector frame M(q), six constraints (radians and metres);
//   - towards a primitive (SingleManipulatorTarget<T, N, Tool, Target>): a tool primitive, given in the
//     end-effector frame and moved by M(q), brought onto a target primitive in the base frame. The residual
//     of each pair is a Euclidean quantity (a distance, an offset, a difference of directions: the table in
//     SingleManipulatorTarget.hpp), zero exactly when the incidence holds. A task of fewer than six
//     constraints leaves the Panda (seven joints) more freedom: the solution is one of many.
// solveInverseKinematics minimises 0.5 |r|^2 within the joint limits, by a bounded Gauss-Newton /
// Levenberg-Marquardt iteration: each step solves (J^T J + lambda I) dq = -J^T r with the exact Jacobian J of
// the residual; the damping lambda shrinks while steps succeed and grows when they fail; joints at a limit
// are held there, and no joint moves more than max_step at once. A start that does not converge is followed
// by others (options.restarts: the middle of the joint ranges, then random configurations). The result says
// converged when |r| <= tolerance (1e-10).
//
// Each tutorial builds its target from the tool moved by the end-effector pose of one random configuration
// (the reference, seed 7), so that the target is reachable, and solves from the Panda's "ready"
// configuration. It prints the task, the solver's result and the tool at the solution; it exits with 0 when
// the solver converged.
#pragma once

#include "example_support.hpp"

#include <gafro/optimization.hpp>

#include <cstdint>
#include <iostream>

namespace examples
{
    using Panda = gafro::FrankaEmikaRobot<double>;

    inline const Panda &panda()
    {
        static const Panda robot;
        return robot;
    }

    /// The configuration whose end-effector pose places the targets.
    inline Panda::Vector referenceConfiguration()
    {
        return panda().getRandomConfiguration(std::uint64_t(7));
    }

    /// The Panda's "ready" configuration (a named configuration of its robot file), where every solve starts.
    inline Panda::Vector ready()
    {
        return panda().getNamedConfiguration("ready");
    }

    /// Solves from the "ready" configuration with the default options and prints the result.
    template <class Cost>
    gafro::InverseKinematicsResult<double, 7> solveFromReady(const Cost &cost)
    {
        const Panda::Vector q0 = ready();
        std::cout << "start (ready): q0 = " << str(q0) << ", residual |r(q0)| = " << str(cost.getError(q0).norm()) << "\n";
        const gafro::InverseKinematicsResult<double, 7> result = gafro::solveInverseKinematics(panda(), cost, q0);
        std::cout << "status: " << gafro::toString(result.status) << "\n";
        std::cout << "iterations: " << result.iterations << ", restarts: " << result.restarts << "\n";
        std::cout << "residual |r| " << (result.residual <= 1e-10 ? "<= 1e-10" : "= " + str(result.residual)) << "\n";
        std::cout << "solution q = " << str(result.q) << "\n";
        return result;
    }

    /// solveFromReady towards a primitive: the tool brought onto the target.
    template <class Tool, class Target>
    gafro::InverseKinematicsResult<double, 7> reach(const Tool &tool, const Target &target)
    {
        return solveFromReady(gafro::SingleManipulatorTarget<double, 7, Tool, Target>(panda(), tool, target));
    }

    /// The tool where the configuration q puts it.
    template <class Tool>
    Tool moved(const Panda::Vector &q, const Tool &tool)
    {
        return panda().getEEMotor(q).apply(tool);
    }
}  // namespace examples
