"""Tutorial 2: the geometric primitives of conformal geometric algebra.

A Euclidean point x is the null vector P(x) = e0 + x + 0.5 |x|^2 ei, and the other primitives are outer
products of points. The outer product of k points is the round through them; the factor ei (the point
at infinity) makes it flat:
    point pair  P1 ^ P2            line   P1 ^ P2 ^ ei
    circle      P1 ^ P2 ^ P3       plane  P1 ^ P2 ^ P3 ^ ei
    sphere      P1 ^ P2 ^ P3 ^ P4
gafro has a class for each, whose constructor is that outer product and whose accessors read back the
Euclidean parameters, as numpy arrays.
"""

import numpy as np
from gafro import Circle, Line, Multivector, Plane, Point, PointPair, Sphere, Vector

from example_support import fmt

ei = Multivector.blade("ei")
x1, x2, x3 = np.array([1.0, 0.0, 0.0]), np.array([0.0, 1.0, 0.0]), np.array([0.0, 0.0, 1.0])

# A point and its definition; a multiple of it is the same point (getEuclideanPoint divides by the weight).
P1, P2, P3 = Point(x1), Point(x2), Point(x3)
print(f"point       P1 = {fmt(P1)}")
print(f"            e0 + x1 + 0.5 |x1|^2 ei = {fmt(Point() + Vector(x1) + 0.5 * (x1 @ x1) * ei)}")
print(f"            (3 P1).getEuclideanPoint() = {fmt((3 * P1).getEuclideanPoint())}")
# Points are null, and P1 . P2 = -0.5 |x1 - x2|^2.
print(f"            P1 | P1 = {fmt(P1 | P1)},  P1 | P2 = {fmt(P1 | P2)}")

# A point pair: the two points back, its centre and radius.
pair = PointPair(P1, P2)
Q1, Q2 = pair.getPoints()
print(f"\npoint pair  P1 ^ P2 = {fmt(pair)}")
print(f"            points {fmt(Q1.getEuclideanPoint())} and {fmt(Q2.getEuclideanPoint())}, "
      f"centre {fmt(pair.getCenter())}, radius {fmt(pair.getRadius())}")

# A line: its direction and moment x1 x d (Pluecker coordinates), and the point nearest to the origin.
line = Line(P1, P2)
print(f"\nline        P1 ^ P2 ^ ei = {fmt(line)}")
print(f"            direction {fmt(line.getDirection())}, moment {fmt(line.getMoment())}, "
      f"closest point to the origin {fmt(line.getClosestPointToOrigin())}")

# A circle: centre, radius, and the plane it lies in.
circle = Circle(P1, P2, P3)
print(f"\ncircle      P1 ^ P2 ^ P3 = {fmt(circle)}")
print(f"            centre {fmt(circle.getCenter())}, radius {fmt(circle.getRadius())}, "
      f"plane normal {fmt(circle.getPlane().getNormal())}")

# A plane: the unit normal n and the distance d of {x : n.x = d}; the same plane from n and d.
plane = Plane(P1, P2, P3)
print(f"\nplane       P1 ^ P2 ^ P3 ^ ei = {fmt(plane)}")
print(f"            normal {fmt(plane.getNormal())}, distance {fmt(plane.getDistance())}")
print(f"            Plane.fromNormalAndDistance(e3, 0.5) = {fmt(Plane.fromNormalAndDistance(x3, 0.5))}")

# A sphere through four points, and the same sphere from its centre and radius.
c, r = np.array([0.5, -1.0, 2.0]), 1.5
sphere = Sphere(Point(c + r * x1), Point(c + r * x2), Point(c + r * x3), Point(c - r * x1))
print(f"\nsphere      S1 ^ S2 ^ S3 ^ S4 = {fmt(sphere)}")
print(f"            centre {fmt(sphere.getCenter())}, radius {fmt(sphere.getRadius())}")
# Its dual is the centre point shifted along ei by the radius: C - 0.5 r^2 ei (up to weight).
print(f"            dual, with unit weight: {fmt(sphere.getDual().withUnitWeight())}")
print(f"            Sphere(Point(c), r) = {fmt(Sphere(Point(c), r))}")
