"""Optimal control of the Franka Emika Panda: the tool point reaches a sphere in one second, from rest at the "ready"
configuration, driven by joint torques within the effort limits.

The state is x = (q, v), the control the torques u; the horizon is 100 nodes of 0.01 s of the Panda's forward
dynamics (semi-implicit Euler). The cost keeps the torques near gravity compensation, the posture near the start and
the joints away from their limits, and brings the tool onto the sphere at the last node (ShootingCostWeights).
Box-FDDP (solveOptimalControl) solves it from the task's warm start, and the cost after each iteration is printed.
"""

import sys

import numpy as np
from gafro import FrankaEmikaRobot, Point, SingleManipulatorTarget, Sphere, solveOptimalControl

from example_support import fmt

robot = FrankaEmikaRobot()
ready = robot.getNamedConfiguration("ready")
x0 = np.concatenate([ready, np.zeros(7)])  # at rest

# The tool: a point 5 cm beyond the TCP along the tool z axis. The target: a sphere of 5 cm radius.
tool = Point(0.0, 0.0, 0.05)
target = Sphere(Point(0.4, 0.2, 0.5), 0.05)
task = SingleManipulatorTarget(robot, tool, target)
nodes, dt = 100, 0.01
print(f"tool point {fmt(tool.getEuclideanPoint())} -> sphere, centre {fmt(target.getCenter())}, radius "
      f"{fmt(target.getRadius())}; {nodes} nodes of {fmt(dt)} s")

result = solveOptimalControl(robot, task, x0, nodes=nodes, dt=dt)
for i, cost in enumerate(result.costs):
    print(f"iteration {i:2d}  cost {cost:.6e}")
error = result.residual  # |r| of the task at the last state
# The box of the controls: each joint's effort limit of the robot file.
effort = np.array([robot.getJoint(name).getLimits().effort for name in robot.getJointNames()])
largest_torque = np.abs(result.us / effort).max()
print(f"status: {result.status} after {result.iterations} iterations")
print(f"final tool error {error:.2e} m, largest torque {100.0 * largest_torque:.0f} % of its effort limit")
print(f"tool within 0.1 mm of the sphere: {'yes' if error <= 1e-4 else 'no'}")
sys.exit(0 if error <= 1e-4 else 1)
