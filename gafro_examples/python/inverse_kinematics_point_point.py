"""Tutorial 13 (point - point): inverse kinematics of the Franka Emika Panda, a point of the tool onto a point.

Three constraints, the residual p - x in metres: the position of the tool point is prescribed, its
orientation is free. How these tasks are built and solved: inverse_kinematics_example.py.
"""

import sys

from gafro import Point, distance

from example_support import fmt
from inverse_kinematics_example import REFERENCE, moved, reach

# The tool: a point 5 cm beyond the TCP along the tool z axis, in the end-effector frame. It lies on the
# axis of joint 7, which therefore does not move it.
tool = Point(0, 0, 0.05)
# The target: where the reference configuration puts the tool point.
target = moved(REFERENCE, tool)
print(f"tool point {fmt(tool.getEuclideanPoint())} -> target point {fmt(target.getEuclideanPoint())}")

result = reach(tool, target)
p = moved(result.q, tool)
print(f"tool point at the solution: {fmt(p.getEuclideanPoint())}, "
      f"distance from the target {fmt(distance(p, target))} m")
sys.exit(0 if result.converged() else 1)
