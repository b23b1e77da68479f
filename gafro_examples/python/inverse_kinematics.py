"""Tutorial 12: inverse kinematics of the Franka Emika Panda towards a pose.

The residual is r(q) = log(~T M(q)) in Motor.Generator coordinates (e12, e13, e23, e1i, e2i, e3i): the
screw that takes the target frame T to the end-effector frame M(q), seen from the target frame. Its
rotational part has the length of the rotation angle between the frames, in radians; the translational
part is in metres. solveInverseKinematics takes the target pose as a Motor (or a 4x4 matrix) and minimises
0.5 |r|^2 with the exact Jacobian of r; solveInverseKinematicsBatch solves many poses in one call. How the
solver works: inverse_kinematics_example.py.
"""

import sys

import numpy as np
from gafro import solveInverseKinematicsBatch

from example_support import fmt
from inverse_kinematics_example import PANDA, READY, REFERENCE, solve_from_ready

# A reachable target: the end-effector pose of the reference configuration.
target = PANDA.getEEMotor(REFERENCE)
print(f"reference configuration: {fmt(REFERENCE)}")
print(f"target pose:\n{fmt(target.toTransformationMatrix())}")


def residual(q):
    """r(q) = log(~T M(q)), a numpy 6-vector."""
    return (target.reverse() * PANDA.getEEMotor(q)).log().vector()


# The residual at the start: the rotation angle and the linear part of the screw between the frames.
r0 = residual(READY)
print(f"residual at the start r(q0) = {fmt(r0)}: rotation by {fmt(np.linalg.norm(r0[:3]))} rad, "
      f"linear part {fmt(np.linalg.norm(r0[3:]))} m")
result = solve_from_ready(target, residual)

# The Panda has one joint more than a pose needs: the solution need not be the reference configuration.
print(f"distance from the reference configuration |q - q_ref| = {fmt(np.linalg.norm(result.q - REFERENCE))}")
print(f"end-effector pose at the solution:\n{fmt(PANDA.getEEMotor(result.q).toTransformationMatrix())}")
print(f"residual log(~T M(q)) at the solution: {fmt(residual(result.q))}")

# Many poses in one call: the poses of 100 random configurations, an (n, 4, 4) array, each solved from "ready".
targets = PANDA.getEEMotorBatch(PANDA.getRandomConfigurations(100, 8))
batch = solveInverseKinematicsBatch(PANDA, targets, READY)
reached = np.count_nonzero(batch.converged())
error = np.abs(PANDA.getEEMotorBatch(batch.q) - targets).max()
print(f"\nbatch of {len(targets)} poses from the same start, {batch.iterations.min()} to {batch.iterations.max()} "
      f"iterations each: {reached} of {len(targets)} reached")
print(f"largest difference of the reached and the target matrices: {fmt(error)}")
sys.exit(0 if result.converged() and reached == len(targets) else 1)
