"""Tutorial 8: a Manipulator from a System built in code.

A Manipulator is a System whose moving joints form one chain from the root link to an end-effector joint;
its joint vectors are numpy arrays of that length. Its kinematics:
  getEEMotor(q)                       the pose of the end-effector frame (the child link of that joint)
  getJacobian(q, frame)               6 x n, column i the twist of the end effector for a unit speed of
                                      joint i, rows (e12, e13, e23, e1i, e2i, e3i) as in Motor.Generator:
                                      angular velocity w as (wz, -wy, wx), then a linear velocity v.
    ReferenceFrame.world              (getEEGeometricJacobian) screws at the base origin: v is the velocity
                                      of the point of the moving body that is at the base origin
    ReferenceFrame.local              (getEEFrameJacobian) the same seen from the end-effector frame
    ReferenceFrame.local_world_aligned  v of the end-effector origin, both in base axes
ScrewLayout.angular(J) and ScrewLayout.linear(J) read w and v out of a screw or of each column of J.
"""

import math

import numpy as np
from gafro import (FixedJoint, Inertia, JointLimits, Link, Manipulator, Motor, ReferenceFrame, RevoluteJoint, Rotor,
                   ScrewLayout, System, Translator)

from example_support import fmt


def make_arm():
    """The planar arm of tutorial 6: two rods (0.5 m and 0.4 m long) turning about z, and a tool at the tip."""
    arm = System("planar_arm")
    arm.addLink(Link("base"))
    links, joints, length, mass = ["base", "upper_arm", "forearm"], ["shoulder", "elbow"], [0.5, 0.4], [2.0, 1.5]
    for k in range(2):
        link = Link(links[k + 1])
        transverse = mass[k] * (3 * 0.02**2 + length[k] ** 2) / 12
        moments = np.diag([0.5 * mass[k] * 0.02**2, transverse, transverse])
        link.setInertia(Inertia(mass[k], [0.5 * length[k], 0, 0], moments))
        arm.addLink(link)
        joint = RevoluteJoint(joints[k])
        joint.setParentLink(links[k])
        joint.setChildLink(links[k + 1])
        joint.setFrame(Motor(Translator([0, 0, 0.1] if k == 0 else [length[0], 0, 0])))
        joint.setAxis([0, 0, 1])
        joint.setLimits(JointLimits(lower=-2.8, upper=2.8, velocity=2.0, effort=50.0))
        arm.addJoint(joint)
    arm.addLink(Link("tool"))
    tool_joint = FixedJoint("tool_joint")
    tool_joint.setParentLink("forearm")
    tool_joint.setChildLink("tool")
    tool_joint.setFrame(Motor(Translator([length[1], 0, 0]), Rotor.fromAxisAngle([0, 1, 0], 0.5 * math.pi)))
    arm.addJoint(tool_joint)
    arm.finalize()
    return arm


# The chain from the base to tool_joint: two moving joints.
arm = Manipulator(make_arm(), "tool_joint")
print(f"end-effector joint: {arm.getEEJoint()}, "
      f"limits {fmt(arm.getJointLimitsMin())} to {fmt(arm.getJointLimitsMax())}")

# The elbow bent by 90 degrees: the tool at (0.5, 0.4, 0.1), its z axis along +y.
q = np.array([0.0, 0.5 * math.pi])
ee = arm.getEEMotor(q)
tool_z = ee.getRotor().toRotationMatrix()[:, 2]
print(f"q = {fmt(q)}: end effector at {fmt(ee.getTranslation())}, tool z axis {fmt(tool_z)}")

# The Jacobians. In the world frame a joint about z through p has w = z and v = -z x p.
print(f"\ngetJacobian(q, world), rows e12, e13, e23, e1i, e2i, e3i:\n{fmt(arm.getJacobian(q, ReferenceFrame.world))}")
print(f"getJacobian(q, local):\n{fmt(arm.getJacobian(q, ReferenceFrame.local))}")
# World aligned: the velocity of the tool origin, z x (p_tool - p_joint), for each joint (the columns).
aligned = arm.getJacobian(q, ReferenceFrame.local_world_aligned)
for i, (w, v) in enumerate(zip(ScrewLayout.angular(aligned).T, ScrewLayout.linear(aligned).T)):
    print(f"joint {i + 1} (world aligned): w = {fmt(w)}, v = {fmt(v)}")

# The dynamics of the rods: the mass matrix M(q), and the torques that hold the arm against gravity when
# it is mounted on a wall (gravity along -y, in the plane of motion).
print(f"\nmass matrix M(q):\n{fmt(arm.getMassMatrix(q))}")
zero = np.zeros(2)
print(f"gravity torques, gravity along -y: {fmt(arm.computeJointTorques(q, zero, zero, gravity=[0, -9.81, 0]))}")
# With the default gravity (0, 0, -9.81), along the joint axes, the joints carry no load.
print(f"gravity torques, gravity along -z: {fmt(arm.computeJointTorques(q, zero, zero))}")
