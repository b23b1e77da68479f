"""Tutorial 13 (point - circle): inverse kinematics of the Franka Emika Panda, a point of the tool onto a circle.

The tool point is brought onto a horizontal ring of 10 cm radius: two constraints, the residual (height
above the circle's plane, in-plane distance from the centre - radius). How these tasks are built and
solved: inverse_kinematics_example.py.
"""

import sys

import numpy as np
from gafro import Circle, Point, distance

from example_support import fmt
from inverse_kinematics_example import REFERENCE, moved, reach

# The tool: a point 5 cm beyond the TCP along the tool z axis, in the end-effector frame.
tool = Point(0, 0, 0.05)
# The target: the ring through where the reference configuration puts the tool point, centred 10 cm
# from it along -x, through two more points a quarter turn away.
x = moved(REFERENCE, tool).getEuclideanPoint()
c, y = x - np.array([0.1, 0.0, 0.0]), np.array([0.0, 0.1, 0.0])
target = Circle(Point(x), Point(c + y), Point(c - y))
print(f"tool point {fmt(tool.getEuclideanPoint())} -> target circle, centre {fmt(target.getCenter())}, "
      f"radius {fmt(target.getRadius())}, normal {fmt(target.getPlane().getNormal())}")

result = reach(tool, target)
p = moved(result.q, tool)
print(f"tool point at the solution: {fmt(p.getEuclideanPoint())}, distance from the circle's plane "
      f"{fmt(distance(p, target.getPlane()))} m, from its centre {fmt(distance(p, Point(target.getCenter())))} m")
sys.exit(0 if result.converged() else 1)
