"""Tutorial 7: loading a robot System from a YAML robot file.

gafro's robot files are YAML, close to URDF (the schema is in gafro/robots/README.md): a name, a list of
links {name, inertial: {origin, mass, inertia: [ixx, ixy, ixz, iyy, iyz, izz]}} and a list of joints
{name, type (fixed, revolute, continuous, prismatic), parent, child, origin: {xyz, rpy}, axis, limits}.
As in URDF a joint origin places the joint frame in the parent link frame, with R = Rz(yaw) Ry(pitch)
Rx(roll). loadSystemFromString(text, source) reads YAML text, loadSystem(path) a file; both return a
finalized System, or raise a gafro.RobotFileError (a RuntimeError) that names the source, the line and the
problem. The robots shipped with gafro (panda.yaml, ur5.yaml) lie in robotDirectory().
"""

import math
import os
import sys

import numpy as np
import gafro

from example_support import fmt

# A turret that pans about z, 0.3 m above the base, and an arm that slides out along x in front of it.
PAN_SLIDER = """
name: pan_slider
links:
  - name: base_link
  - name: turret
    inertial: {origin: {xyz: [0.0, 0.0, 0.1]}, mass: 2.0, inertia: [0.01, 0.0, 0.0, 0.01, 0.0, 0.005]}
  - name: slider
    inertial: {origin: {xyz: [0.05, 0.0, 0.0]}, mass: 0.5, inertia: [0.0001, 0.0, 0.0, 0.0005, 0.0, 0.0005]}
joints:
  - name: pan
    type: revolute
    parent: base_link
    child: turret
    origin: {xyz: [0.0, 0.0, 0.3]}
    axis: [0.0, 0.0, 1.0]
    limits: {lower: -3.0, upper: 3.0, velocity: 2.0, effort: 40.0}
  - name: extend
    type: prismatic
    parent: turret
    child: slider
    origin: {xyz: [0.25, 0.0, 0.0], rpy: [0.0, 0.0, 0.0]}
    axis: [1.0, 0.0, 0.0]
    limits: {lower: 0.0, upper: 0.2, velocity: 0.5, effort: 100.0}
"""


def describe(system):
    print(f"{system.getName()}: root link {system.getRootLink()}, {len(system.getLinks())} links, "
          f"{system.getDoF()} degrees of freedom")
    for name in system.getJointNames():
        joint = system.getJoint(name)
        limits = joint.getLimits()
        print(f"  {name} ({gafro.toString(joint.getType())}, axis {fmt(joint.getAxis())}, "
              f"limits [{fmt(limits.lower)}, {fmt(limits.upper)}])")


# A robot from YAML text.
robot = gafro.loadSystemFromString(PAN_SLIDER, "pan_slider (embedded)")
describe(robot)
slider = robot.getLink("slider").getInertia()
print(f"  slider: mass {fmt(slider.mass())} kg, centre of mass {fmt(slider.centerOfMass())}")
# Turned by 90 degrees and slid out by 0.1 m, the slider is 0.35 m from the pan axis, on the y axis.
q = np.array([0.5 * math.pi, 0.1])
print(f"  slider at q = {fmt(q)}: {fmt(robot.computeLinkMotor('slider', q).getTranslation())}")

# A shipped robot file.
ur5 = gafro.loadSystem(os.path.join(gafro.robotDirectory(), "ur5.yaml"))
print()
describe(ur5)

# A broken file: the message names the source, the line and the key.
try:
    broken = "links:\n  - name: a\n    inertial: {mass: heavy, inertia: [1, 0, 0, 1, 0, 1]}\njoints: []\n"
    gafro.loadSystemFromString(broken, "broken.yaml")
except gafro.RobotFileError as error:
    print(f"\nRobotFileError: {error}")
else:
    sys.exit("a robot file of mass 'heavy' was accepted")
