"""Tutorial 13 (point - plane): inverse kinematics of the Franka Emika Panda, a point of the tool onto a plane.

The tool point is brought onto a tilted plane: one constraint, the signed distance n.p - delta. How these
tasks are built and solved: inverse_kinematics_example.py.
"""

import sys

import numpy as np
from gafro import Plane, Point, distance

from example_support import fmt
from inverse_kinematics_example import REFERENCE, moved, reach

# The tool: a point 5 cm beyond the TCP along the tool z axis, in the end-effector frame.
tool = Point(0, 0, 0.05)
# The target: a tilted plane through where the reference configuration puts the tool point.
x = moved(REFERENCE, tool).getEuclideanPoint()
target = Plane(Point(x), Point(x + np.array([0.3, 0.0, 0.1])), Point(x + np.array([0.0, 0.3, -0.05])))
print(f"tool point {fmt(tool.getEuclideanPoint())} -> target plane, normal {fmt(target.getNormal())}, "
      f"distance {fmt(target.getDistance())}")

result = reach(tool, target)
p = moved(result.q, tool)
print(f"tool point at the solution: {fmt(p.getEuclideanPoint())}, distance from the plane {fmt(distance(p, target))} m")
sys.exit(0 if result.converged() else 1)
