"""Tutorial 13 (line - point): inverse kinematics of the Franka Emika Panda, the approach axis of the tool through
a point.

The approach axis of the tool, a line, is brought through a target point, say an object the tool is to
point at: two constraints, the residual the point's offset from the tool line. The distance along the
axis is free, and since the line is infinite the point may as well end up behind the TCP. How these tasks
are built and solved: inverse_kinematics_example.py.
"""

import sys

from gafro import Line, Point, distance

from example_support import fmt
from inverse_kinematics_example import PANDA, REFERENCE, moved, reach

# The tool: the approach axis, the tool z axis through the TCP, in the end-effector frame.
tool = Line(Point(0, 0, 0), Point(0, 0, 0.1))
# The target: the point 25 cm ahead of the TCP at the reference configuration.
target = moved(REFERENCE, Point(0, 0, 0.25))
print(f"tool line (gripper axis) along {fmt(tool.getDirection())} -> target point {fmt(target.getEuclideanPoint())}")

result = reach(tool, target)
axis = moved(result.q, tool)
tcp = PANDA.getEEMotor(result.q).getTranslation()
ahead = axis.getDirection() @ (target.getEuclideanPoint() - tcp)
print(f"the target lies {fmt(ahead)} m along the axis from the TCP (negative: behind it)")
print(f"gripper axis at the solution: along {fmt(axis.getDirection())}, distance of the target from it "
      f"{fmt(distance(target, axis))} m")
sys.exit(0 if result.converged() else 1)
