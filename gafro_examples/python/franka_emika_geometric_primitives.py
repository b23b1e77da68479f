"""Tutorial 11: geometric primitives attached to the end effector of the Franka Emika Panda.

The end-effector motor M = getEEMotor(q) is the pose of the tool centre point (TCP) frame in the base
frame. Geometry rigidly attached to the tool is easiest to describe in the TCP frame: the TCP itself, the
approach axis (the tool z axis), the plane between the fingers, a sphere around a grasped ball, the rim of
a cup in the gripper. M.apply(X) = M X ~M moves any of them to the base frame in one step and returns the
primitive's own type, whose direction, normal, centre or radius reads as before. Any link pose of the
robot (computeLinkMotor) moves primitives alike.
"""

import math

import numpy as np
from gafro import Circle, FrankaEmikaRobot, Line, Plane, Point, Sphere, distance, intersect

from example_support import fmt

robot = FrankaEmikaRobot()

# The primitives in the TCP frame.
tcp = Point()  # the origin e0
approach = Line(Point(0, 0, 0), Point(0, 0, 0.1))
finger_plane = Plane(Point(0, 0, 0), Point(0, 0.1, 0), Point(0, 0, 0.1))
ball = Sphere(Point(0, 0, 0.03), 0.04)
rim = Circle(Point(0.03, 0, 0.06), Point(0, 0.03, 0.06), Point(-0.03, 0, 0.06))
print(f"in the TCP frame: finger plane normal {fmt(finger_plane.getNormal())}, cup rim radius {fmt(rim.getRadius())}")

# The Panda reaching forward and down.
q = np.array([0, -0.25, 0, -0.75, 0, 0.5, 0.25]) * math.pi
M = robot.getEEMotor(q)
print(f"q = {fmt(q)}\nend-effector motor M = {fmt(M)}")

# Moved to the base frame.
approach_world = M.apply(approach)
plane_world = M.apply(finger_plane)
ball_world = M.apply(ball)
rim_world = M.apply(rim)
print("\nin the base frame")
print(f"  TCP: {fmt(M.apply(tcp).getEuclideanPoint())}")
print(f"  approach axis: direction {fmt(approach_world.getDirection())}")
print(f"  finger plane: normal {fmt(plane_world.getNormal())}, distance {fmt(plane_world.getDistance())}")
print(f"  ball: centre {fmt(ball_world.getCenter())}, radius {fmt(ball_world.getRadius())}")
print(f"  cup rim: centre {fmt(rim_world.getCenter())}, radius {fmt(rim_world.getRadius())}, "
      f"normal {fmt(rim_world.getPlane().getNormal())}")

# Where does the approach axis meet the table z = 0?
hit = intersect(approach_world, Plane.fromNormalAndDistance([0, 0, 1], 0.0))
print(f"  the approach axis meets the table z = 0 at {fmt(hit.getEuclideanPoint())}")

# Does the ball touch an obstacle, a sphere of 10 cm radius? The signed distance of the two surfaces is
# the distance of the centres less both radii.
obstacle = Sphere(Point(0.55, 0.25, 0.2), 0.1)
gap = distance(Point(ball_world.getCenter()), obstacle) - ball_world.getRadius()
print(f"  gap between the ball and the obstacle: {fmt(gap)} m ({'overlap' if gap < 0 else 'free'})")

# A point of the left finger, given in the finger's own frame.
finger = robot.computeLinkMotor("panda_leftfinger", q)
print(f"  left fingertip: {fmt(finger.apply(Point(0, 0.01, 0.045)).getEuclideanPoint())}")

# The inverse motion brings the rim back to the TCP frame.
print(f"  ~M applied to the moved rim: centre {fmt(M.inverse().apply(rim_world).getCenter())}")
