"""Tutorial 9: a Manipulator from a robot file, the UR5.

Any finalized System whose moving joints form one chain becomes a Manipulator once its end-effector joint
is named: here the UR5 of gafro/robots/ur5.yaml, with the end effector at wrist_3_joint (the end-effector
frame is its child link, wrist_3_link). gafro also ships this robot as gafro.UR5().
Orocos KDL and Pinocchio write the world-aligned Jacobian with the rows (v, w): the velocity of the
end-effector origin, then the angular velocity, both in base axes. ScrewLayout.toLinearAngular turns
gafro's twist rows (e12, e13, e23, e1i, e2i, e3i) into that order.
"""

import os

import numpy as np
import gafro
from gafro import ReferenceFrame, ScrewLayout

from example_support import fmt

robot = gafro.Manipulator(gafro.loadSystem(os.path.join(gafro.robotDirectory(), "ur5.yaml")), "wrist_3_joint")
print(f"UR5: root link {robot.getRootLink()}, end-effector joint {robot.getEEJoint()}")
print("joints: " + " ".join(robot.getJointNames()))
print(f"limits: {fmt(robot.getJointLimitsMin())} to {fmt(robot.getJointLimitsMax())}")

# The end-effector pose at a working configuration.
q = np.array([0.3, -1.2, 1.5, -1.9, -1.57, 0.4])
print(f"\nq = {fmt(q)}")
print(f"end-effector pose:\n{fmt(robot.getEEMotor(q).toTransformationMatrix())}")

# The world-aligned Jacobian in KDL's row order (v; w).
J = ScrewLayout.toLinearAngular(robot.getJacobian(q, ReferenceFrame.local_world_aligned))
print(f"world-aligned Jacobian, rows vx, vy, vz, wx, wy, wz:\n{fmt(J)}")
# Its singular values tell how well the arm can move in every direction here (a zero one: a singularity).
print(f"singular values: {fmt(np.linalg.svd(J, compute_uv=False))}")

# The velocity of the end-effector origin for a joint velocity: the linear rows times dq.
dq = np.array([0.2, -0.1, 0.3, 0.5, -0.4, 0.6])
print(f"end-effector velocity for dq = {fmt(dq)}: {fmt(J[:3] @ dq)} m/s")

# At the zero configuration the arm is stretched out and loses a direction.
J0 = robot.getJacobian(np.zeros(6), ReferenceFrame.world)
print(f"\nsingular values at q = 0: {fmt(np.linalg.svd(J0, compute_uv=False))}")
