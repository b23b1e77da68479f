"""Tutorial 13 (point - line): inverse kinematics of the Franka Emika Panda, a point of the tool onto a line.

The tool point is brought onto a rail parallel to the y axis: two constraints (the residual
(1 - d d^T)(p - a) has three components, but its part along d is always zero); the tool point may slide
along the rail. How these tasks are built and solved: inverse_kinematics_example.py.
"""

import sys

import numpy as np
from gafro import Line, Point, distance

from example_support import fmt
from inverse_kinematics_example import REFERENCE, moved, reach

# The tool: a point 5 cm beyond the TCP along the tool z axis, in the end-effector frame.
tool = Point(0, 0, 0.05)
# The target: the rail through where the reference configuration puts the tool point.
x = moved(REFERENCE, tool).getEuclideanPoint()
y = np.array([0.0, 1.0, 0.0])
target = Line(Point(x - 0.2 * y), Point(x + 0.3 * y))
print(f"tool point {fmt(tool.getEuclideanPoint())} -> target line through {fmt(target.getClosestPointToOrigin())} "
      f"along {fmt(target.getDirection())}")

result = reach(tool, target)
p = moved(result.q, tool)
print(f"tool point at the solution: {fmt(p.getEuclideanPoint())}, distance from the line {fmt(distance(p, target))} m")
sys.exit(0 if result.converged() else 1)
