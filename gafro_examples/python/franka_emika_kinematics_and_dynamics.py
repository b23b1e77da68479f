"""Tutorial 10: kinematics and dynamics of the Franka Emika Panda.

FrankaEmikaRobot() is the 7-joint Manipulator of gafro/robots/panda.yaml, with the end effector at the
tool centre point (panda_hand_tcp_joint, 0.1034 m beyond the hand). Besides the kinematics of tutorials
8 and 9 a Manipulator has the rigid-body dynamics of its links:
  getMassMatrix(q)                                         M(q), by the composite-rigid-body algorithm
  computeJointTorques(q, dq, ddq, gravity, wrench)         inverse dynamics (recursive Newton-Euler):
                                                           tau = M(q) ddq + c(q, dq) + g(q) - J^T F
  computeJointAccelerations(q, dq, tau, gravity, wrench)   forward dynamics (articulated-body algorithm)
The optional wrench F (end_effector_wrench=) is applied by the environment to the end effector, in the
end-effector frame about its origin. Each has a batch form for many configurations at once, rows of an
(n, 7) array: getEEMotorBatch, getJacobianBatch, getMassMatrixBatch, computeJointTorquesBatch, ...
"""


import numpy as np
from gafro import FrankaEmikaRobot, Wrench

from example_support import fmt

robot = FrankaEmikaRobot()
gravity = [0, 0, -9.81]
zero = np.zeros(7)

# The "ready" configuration of the Panda, a named configuration of its robot file (from franka_ros).
q = robot.getNamedConfiguration("ready")
print(f"q = {fmt(q)}")

# Kinematics: the tool centre point, pointing down, and the Jacobian of its twist.
print(f"tool centre point pose:\n{fmt(robot.getEEMotor(q).toTransformationMatrix())}")
print(f"geometric Jacobian (world), rows e12, e13, e23, e1i, e2i, e3i:\n{fmt(robot.getEEGeometricJacobian(q))}")
# The poses of many configurations in one call: where the TCP can be.
Q = robot.getRandomConfigurations(1000, 1)
tcp = robot.getEEMotorBatch(Q)[:, :3, 3]
print(f"1000 random configurations: the TCP at most {fmt(np.linalg.norm(tcp, axis=1).max())} m from the base origin")

# The mass matrix: symmetric and positive definite.
M = robot.getMassMatrix(q)
print(f"\nmass matrix M(q):\n{fmt(M)}")
print(f"its eigenvalues: {fmt(np.linalg.eigvalsh(M))}")

# Gravity: the torques that hold the arm still, g(q) = ID(q, 0, 0).
g = robot.computeJointTorques(q, zero, zero, gravity=gravity)
print(f"\ngravity torques g(q): {fmt(g)} Nm")
# Over the 1000 configurations: the largest holding torque of each joint.
holding_torques = robot.computeJointTorquesBatch(Q, np.zeros_like(Q), np.zeros_like(Q), gravity=gravity)
print(f"largest |g(q)| of 1000 random configurations: {fmt(np.abs(holding_torques).max(axis=0))} Nm")

# Inverse dynamics of a motion, and forward dynamics back: FD(q, dq, ID(q, dq, ddq)) = ddq.
dq = np.array([0.3, -0.5, 0.4, 0.6, -0.7, 0.2, 0.9])
ddq = np.array([1.0, -0.8, 0.5, 1.2, -1.5, 0.7, -0.4])
tau = robot.computeJointTorques(q, dq, ddq, gravity=gravity)
print(f"\ndq  = {fmt(dq)}\nddq = {fmt(ddq)}")
print(f"tau = ID(q, dq, ddq) = {fmt(tau)}")
print(f"FD(q, dq, tau) = {fmt(robot.computeJointAccelerations(q, dq, tau, gravity=gravity))}")
# The Coriolis and centrifugal torques: ID with zero acceleration, less gravity.
print(f"c(q, dq) = {fmt(robot.computeJointTorques(q, dq, zero, gravity=gravity) - g)}")

# A wrench on the tool centre point (torque and force in its frame): the torques it costs, -J^T F.
wrench = Wrench([0.5, 1.0, -0.3], [5.0, -3.0, -20.0])
holding = robot.computeJointTorques(q, zero, zero, gravity=gravity, end_effector_wrench=wrench)
print(f"\ntorques of the wrench: {fmt(holding - g)}")
# The holding torques keep the arm still against gravity and the wrench.
ddq_held = robot.computeJointAccelerations(q, zero, holding, gravity=gravity, end_effector_wrench=wrench)
print(f"FD(q, 0, holding torques, with the wrench) = {fmt(ddq_held)}")
