"""Tutorial 5: versors transforming geometric primitives.

A versor V acts on any multivector X by the sandwich product X' = V X ~V. The sandwich is an
outermorphism, V (A ^ B) ~V = (V A ~V) ^ (V B ~V), so one formula moves every primitive: moving a line
P1 ^ P2 ^ ei is moving its points (rotations and translations leave ei as it is). V.apply(X) returns X's
own type: a rotated Point is a Point, a translated Circle a Circle.
"""

import math

from gafro import Circle, Dilator, DirectionVector, Line, Motor, Plane, Point, Rotor, Sphere, Translator

from example_support import fmt

P = Point(1, 0, 0)
L = Line(Point(1, 0, 0), Point(1, 1, 0))
C = Circle(Point(1, 0, 0), Point(0, 1, 0), Point(-1, 0, 0))
E = Plane.fromNormalAndDistance([1, 0, 0], 1.0)
S = Sphere(Point(1, 0, 0), 0.5)


def move_all(name, V):
    """Each primitive moved by the versor, read back by its accessors."""
    line, circle, plane, sphere = V.apply(L), V.apply(C), V.apply(E), V.apply(S)
    print(f"\n{name} = {fmt(V)}")
    print(f"  point (1, 0, 0) -> {fmt(V.apply(P).getEuclideanPoint())}")
    print(f"  line through (1, 0, 0) along e2 -> along {fmt(line.getDirection())}, "
          f"nearest the origin at {fmt(line.getClosestPointToOrigin())}")
    print(f"  unit circle in z = 0 -> centre {fmt(circle.getCenter())}, radius {fmt(circle.getRadius())}, "
          f"normal {fmt(circle.getPlane().getNormal())}")
    print(f"  plane x = 1 -> normal {fmt(plane.getNormal())}, distance {fmt(plane.getDistance())}")
    print(f"  sphere of radius 0.5 about (1, 0, 0) -> centre {fmt(sphere.getCenter())}, "
          f"radius {fmt(sphere.getRadius())}")


# A quarter turn about z, a translation by (0, 0, 2), and the motor of both: rotate, then translate.
R = Rotor.fromAxisAngle([0, 0, 1], 0.5 * math.pi)
T = Translator([0, 0, 2])
M = Motor(T, R)
move_all("rotor R (a quarter turn about z)", R)
move_all("translator T (by (0, 0, 2))", T)
move_all("motor M = T R", M)
# The same motion as a homogeneous matrix.
print(f"  M.toTransformationMatrix():\n{fmt(M.toTransformationMatrix())}")

# A direction v ^ ei has no position: rotations turn it, translations leave it.
v = DirectionVector(1, 0, 0)
print(f"\ndirection e1: rotated {fmt(R.apply(v).toEigen())}, translated {fmt(T.apply(v).toEigen())}")

# Composition is the geometric product (the product of motors is a motor): M2 M moves by M, then by M2.
M2 = Motor(Translator([1, 0, 0]))
print(f"(M2 M) applied to (1, 0, 0), M2 a translation by (1, 0, 0): {fmt((M2 * M).apply(P).getEuclideanPoint())}")
# The inverse undoes the motion.
print(f"~M applied to M P: {fmt(M.inverse().apply(M.apply(P)).getEuclideanPoint())}")

# A dilator scales by s about the origin. It is not rigid: D ei ~D = s ei, so a primitive comes back
# with another weight, which the accessors divide out.
D = Dilator(2.0)
move_all("dilator D (scale 2)", D)
print(f"  weight of the scaled point: {fmt(D.apply(P).weight())}   (1 / s)")
