"""Tutorial 13 (line - line): inverse kinematics of the Franka Emika Panda, the approach axis of the tool onto
a line.

The approach axis of the tool is brought onto a target line, oriented: the residual (d - d*, m - m*)
compares the unit directions and the moments. Coincidence of two lines is four constraints (the six
residual components are tied by |d| = 1 and d.m = 0); the rotation about the axis and the position of
the TCP along it are free. How these tasks are built and solved: inverse_kinematics_example.py.
"""

import sys

from gafro import Line, Point

from example_support import fmt
from inverse_kinematics_example import REFERENCE, moved, reach

# The tool: the approach axis, the tool z axis through the TCP, in the end-effector frame.
tool = Line(Point(0, 0, 0), Point(0, 0, 0.1))
# The target: the approach axis at the reference configuration, with the same orientation.
reference_axis = moved(REFERENCE, tool)
u, a = reference_axis.getDirection(), reference_axis.getClosestPointToOrigin()
target = Line(Point(a - 0.2 * u), Point(a + 0.3 * u))
print(f"tool line (gripper axis) along {fmt(tool.getDirection())} -> target line through {fmt(a)} along {fmt(u)}")

result = reach(tool, target)
axis = moved(result.q, tool)
print(f"gripper axis at the solution: along {fmt(axis.getDirection())}, through {fmt(axis.getClosestPointToOrigin())}")
sys.exit(0 if result.converged() else 1)
