"""Tutorial 6: building a robot System in code.

A System is a tree of rigid links connected by joints, both added by value (a copy). A Link has a name and
an Inertia (mass, centre of mass, inertia tensor about it, in the link frame). A Joint (FixedJoint,
RevoluteJoint, ContinuousJoint, PrismaticJoint) names its parent and child link and has a frame, the Motor
that places it in the parent link frame; a revolute joint turns about its axis in that frame: the child link
sits at frame * Rotor(axis, q). finalize() validates the tree (existing links, one parent joint per link, one
root, valid inertias, ordered limits) and prepares the kinematics and dynamics, or raises a
gafro.RobotSystemError (a ValueError) naming the problem.
"""

import math
import sys

import numpy as np
import gafro
from gafro import FixedJoint, Inertia, JointLimits, Link, Motor, RevoluteJoint, Rotor, System, Translator

from example_support import fmt


def rod(mass, length):
    """A uniform rod of the mass and length along the x axis of its link frame (radius 2 cm)."""
    transverse = mass * (3 * 0.02**2 + length**2) / 12
    return Inertia(mass, [0.5 * length, 0, 0], np.diag([0.5 * mass * 0.02**2, transverse, transverse]))


def make_arm():
    """A planar arm: base -> shoulder -> upper_arm (0.5 m) -> elbow -> forearm (0.4 m) -> tool_joint -> tool."""
    arm = System("planar_arm")
    arm.addLink(Link("base"))
    for name, inertia in (("upper_arm", rod(2.0, 0.5)), ("forearm", rod(1.5, 0.4))):
        link = Link(name)
        link.setInertia(inertia)
        arm.addLink(link)
    # The shoulder turns about z, 0.1 m above the base; the elbow at the tip of the upper arm.
    for name, parent, child, offset in (("shoulder", "base", "upper_arm", [0, 0, 0.1]),
                                        ("elbow", "upper_arm", "forearm", [0.5, 0, 0])):
        joint = RevoluteJoint(name)
        joint.setParentLink(parent)
        joint.setChildLink(child)
        joint.setFrame(Motor(Translator(offset)))
        joint.setAxis([0, 0, 1])
        joint.setLimits(JointLimits(lower=-2.8, upper=2.8, velocity=2.0, effort=50.0))
        arm.addJoint(joint)
    # The tool at the tip of the forearm, turned so that its z axis points along it. Parent and child can
    # also be named on the system, after the joint was added.
    tool_joint = FixedJoint("tool_joint")
    tool_joint.setFrame(Motor(Translator([0.4, 0, 0]), Rotor.fromAxisAngle([0, 1, 0], 0.5 * math.pi)))
    arm.addLink(Link("tool"))
    arm.addJoint(tool_joint)
    arm.setJointParent("tool_joint", "forearm")
    arm.setJointChild("tool_joint", "tool")
    return arm


arm = make_arm()
arm.finalize()  # before it the system has no kinematics: a call would raise
print(f"root link: {arm.getRootLink()}, degrees of freedom: {arm.getDoF()}")
# The joints in the order of the tree; the moving ones (getJointNames()) give the order of q.
for joint in arm.getJoints():
    kind = gafro.toString(joint.getType())
    print(f"  joint {joint.getName()} ({kind}): {joint.getParentLink()} -> {joint.getChildLink()}")

# Link poses at a joint vector, ordered as getJointNames(): the shoulder at 90 degrees, the elbow at -90.
q = np.array([0.5 * math.pi, -0.5 * math.pi])
print(f"q = {fmt(q)}")
for link in ("upper_arm", "forearm", "tool"):
    print(f"  {link} at {fmt(arm.computeLinkMotor(link, q).getTranslation())}")
# One joint's motion alone: the forearm in the frame of the upper arm, with the elbow at 0.7 rad.
elbow = arm.getJoint("elbow").getMotor(0.7)
print(f"elbow motor at 0.7: {fmt(elbow)}, angle {fmt(elbow.getRotor().angle())}, "
      f"translation {fmt(elbow.getTranslation())}")

# finalize() rejects a link that no joint attaches: it would be a second root.
unattached = make_arm()
unattached.addLink(Link("camera"))
try:
    unattached.finalize()
except gafro.RobotSystemError as error:
    print(f"\na system with an unattached link: SystemError: {error}")
else:
    sys.exit("finalize() accepted a system of two trees")
