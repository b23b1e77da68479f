"""Tutorial 13 (point - sphere): inverse kinematics of the Franka Emika Panda, a point of the tool onto a sphere.

The tool point is brought onto a sphere of 15 cm radius: one constraint, the signed distance |p - c| - r.
How these tasks are built and solved: inverse_kinematics_example.py.
"""

import sys

import numpy as np
from gafro import Point, Sphere, distance

from example_support import fmt
from inverse_kinematics_example import REFERENCE, moved, reach

# The tool: a point 5 cm beyond the TCP along the tool z axis, in the end-effector frame.
tool = Point(0, 0, 0.05)
# The target: a sphere through where the reference configuration puts the tool point.
x = moved(REFERENCE, tool).getEuclideanPoint()
target = Sphere(Point(x + 0.15 * np.array([1.0, -1.0, 1.0]) / np.sqrt(3.0)), 0.15)
print(f"tool point {fmt(tool.getEuclideanPoint())} -> target sphere, centre {fmt(target.getCenter())}, "
      f"radius {fmt(target.getRadius())}")

result = reach(tool, target)
p = moved(result.q, tool)
print(f"tool point at the solution: {fmt(p.getEuclideanPoint())}, "
      f"distance from the sphere {fmt(distance(p, target))} m")
sys.exit(0 if result.converged() else 1)
