"""Tutorial 13 (point - pointpair): inverse kinematics of the Franka Emika Panda, a point of the tool onto either
point of a pair.

A point pair is a 0-sphere: the tool point is brought onto whichever of its two points is nearer, the
residual p - (the nearer point). Both points are reachable (the tool point at two random configurations);
the solver may end at either. How these tasks are built and solved: inverse_kinematics_example.py.
"""

import sys

from gafro import Point, PointPair, distance

from example_support import fmt
from inverse_kinematics_example import PANDA, REFERENCE, moved, reach

# The tool: a point 5 cm beyond the TCP along the tool z axis, in the end-effector frame.
tool = Point(0, 0, 0.05)
# The target: the tool point at the reference configuration, and at another random one (seed 8).
first = moved(REFERENCE, tool)
second = moved(PANDA.getRandomConfiguration(8), tool)
target = PointPair(first, second)
print(f"tool point {fmt(tool.getEuclideanPoint())} -> target point pair {fmt(first.getEuclideanPoint())} "
      f"and {fmt(second.getEuclideanPoint())}")

result = reach(tool, target)
p = moved(result.q, tool)
to_first, to_second = distance(p, first), distance(p, second)
print(f"tool point at the solution: {fmt(p.getEuclideanPoint())}, distances from the two points {fmt(to_first)} m "
      f"and {fmt(to_second)} m")
print(f"distance from the nearer point {fmt(min(to_first, to_second))} m")
sys.exit(0 if result.converged() else 1)
