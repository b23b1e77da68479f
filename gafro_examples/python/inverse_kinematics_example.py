"""What the inverse-kinematics tutorials share (inverse_kinematics.py and inverse_kinematics_<tool>_<target>.py),
and the one place that says how they work.

Inverse kinematics looks for a joint vector q that brings the end effector to a target. gafro states
the mismatch as a residual r(q), zero exactly at the target, and minimises 0.5 |r|^2:
  - towards a pose T (a Motor, or a 4x4 matrix): r(q) = log(~T M(q)), the screw that takes the target
    frame to the end-effector frame M(q), six constraints (radians and metres);
  - towards a primitive (SingleManipulatorTarget(robot, tool, target)): a tool primitive, given in the
    end-effector frame and moved by M(q), brought onto a target primitive in the base frame. The residual
    of each pair is a Euclidean quantity (a distance, an offset, a difference of directions), zero exactly
    when the incidence holds. A task of fewer than six constraints leaves the Panda (seven joints) more
    freedom: the solution is one of many.
solveInverseKinematics(robot, target, q0) minimises 0.5 |r|^2 within the joint limits, by a bounded
Gauss-Newton / Levenberg-Marquardt iteration: each step solves (J^T J + lambda I) dq = -J^T r with the exact
Jacobian J of the residual; the damping lambda shrinks while steps succeed and grows when they fail; joints
at a limit are held there, and no joint moves more than max_step at once. A start that does not converge is
followed by others (InverseKinematicsOptions.restarts: the middle of the joint ranges, then random
configurations). The result says converged when |r| <= tolerance (1e-10).

Each tutorial builds its target from the tool moved by the end-effector pose of one random configuration
(the reference, seed 7), so that the target is reachable, and solves from the Panda's "ready"
configuration. It prints the task, the solver's result and the tool at the solution; it exits with 0 when
the solver converged.
"""


import numpy as np
import gafro

from example_support import fmt

PANDA = gafro.FrankaEmikaRobot()

# The configuration whose end-effector pose places the targets.
REFERENCE = PANDA.getRandomConfiguration(7)

# The Panda's "ready" configuration (a named configuration of its robot file), where every solve starts.
READY = PANDA.getNamedConfiguration("ready")


def solve_from_ready(target, residual):
    """Solves from the "ready" configuration with the default options and prints the result; residual(q) is
    the residual r(q) of the task, printed at the start."""
    print(f"start (ready): q0 = {fmt(READY)}, residual |r(q0)| = {fmt(np.linalg.norm(residual(READY)))}")
    result = gafro.solveInverseKinematics(PANDA, target, READY)
    print(f"status: {gafro.toString(result.status)}")
    print(f"iterations: {result.iterations}, restarts: {result.restarts}")
    print("residual |r| " + ("<= 1e-10" if result.residual <= 1e-10 else f"= {fmt(result.residual)}"))
    print(f"solution q = {fmt(result.q)}")
    return result


def reach(tool, target):
    """solve_from_ready towards a primitive: the tool brought onto the target."""
    task = gafro.SingleManipulatorTarget(PANDA, tool, target)
    return solve_from_ready(task, task.getError)


def moved(q, tool):
    """The tool where the configuration q puts it."""
    return PANDA.getEEMotor(q).apply(tool)
