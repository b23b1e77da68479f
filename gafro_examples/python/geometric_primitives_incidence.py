"""Tutorial 3: incidence relations of the geometric primitives.

In CGA the incidences of Euclidean geometry are algebraic identities:
  - a point X lies on a primitive A exactly when X ^ A = 0;
  - primitives meet in the dual representation, A v B = (A* ^ B*) I: a line and a plane in a flat point,
    two planes in a line, two spheres in a circle, a line and a sphere in a point pair;
  - the reflection in a plane is a sandwich product, and moves every primitive at once;
  - the inner product of two points is -0.5 times their squared distance.
gafro offers these as meet, intersect, reflect, project and distance; an intersection that does not exist
is None.
"""

from gafro import Circle, Line, Plane, Point, Sphere, distance, intersect, meet, project, reflect

from example_support import fmt

# The plane z = 1, a line through the origin, the sphere of radius 2 about the origin, a circle in z = 0.
E = Plane(Point(0, 0, 1), Point(1, 0, 1), Point(0, 1, 1))
L = Line(Point(0, 0, 0), Point(1, 1, 2))
S = Sphere(Point(0, 0, 0), 2.0)
C = Circle(Point(2, 0, 0), Point(0, 2, 0), Point(-2, 0, 0))
X = Point(1, 2, 3)
print(f"plane E: normal {fmt(E.getNormal())}, distance {fmt(E.getDistance())}")
print(f"line L: direction {fmt(L.getDirection())}")
print(f"sphere S: centre {fmt(S.getCenter())}, radius {fmt(S.getRadius())}")
print(f"point X: {fmt(X.getEuclideanPoint())}")

# A point on a primitive has a zero outer product with it; off it, X ^ A is the primitive through both.
print("\nincidence")
print(f"  Point(0.5, 0.5, 1) ^ L = {fmt(Point(0.5, 0.5, 1) ^ L)}")
print(f"  Point(3, -2, 1) ^ E = {fmt(Point(3, -2, 1) ^ E)}")
print(f"  Point(0, -2, 0) ^ C = {fmt(Point(0, -2, 0) ^ C)}")
print(f"  Point(0, 0, 2) ^ S = {fmt(Point(0, 0, 2) ^ S)}")
print(f"  X ^ L (the plane through X and L) = {fmt(X ^ L)}")
# X . S* with the dual sphere of unit weight is the power 0.5 (r^2 - |x - c|^2): negative outside.
print(f"  X | S* = {fmt(X | S.getDual().withUnitWeight())}")

# The nearest point of a primitive.
print("\nprojections of X")
for name, A in (("E", E), ("L", L), ("S", S)):
    print(f"  onto {name}: {fmt(project(X, A).getEuclideanPoint())}")

# The mirror image in E, for any primitive: the reflected sphere keeps its radius.
print("\nreflections in E")
print(f"  X: {fmt(reflect(E, X).getEuclideanPoint())}")
print(f"  L: direction {fmt(reflect(E, L).getDirection())}")
S_mirrored = reflect(E, S)
print(f"  S: centre {fmt(S_mirrored.getCenter())}, radius {fmt(S_mirrored.getRadius())}")

# Intersections.
print("\nintersections")
print(f"  meet(L, E), a flat point: {fmt(meet(L, E))}")
print(f"  intersect(L, E): {fmt(intersect(L, E).getEuclideanPoint())}")
EE = intersect(E, Plane.fromNormalAndDistance([1, 0, 0], 0.5))
print(f"  E and the plane x = 0.5: a line along {fmt(EE.getDirection())} through {fmt(EE.getClosestPointToOrigin())}")
SS = intersect(S, Sphere(Point(2, 0, 0), 2.0))
print(f"  S and the sphere of radius 2 about (2, 0, 0): a circle, centre {fmt(SS.getCenter())}, "
      f"radius {fmt(SS.getRadius())}")
A, B = intersect(L, S).getPoints()
print(f"  L and S: the points {fmt(A.getEuclideanPoint())} and {fmt(B.getEuclideanPoint())}")
# Parallel flats, and a line that misses the sphere, do not meet.
parallel = Line(Point(0, 0, 3), Point(1, 0, 3))
print(f"  a line parallel to E meets it: {intersect(parallel, E) is not None}")
print(f"  the line through (0, 0, 3) along e1 meets S: {intersect(parallel, S) is not None}")

# Distances: signed for the plane (the side of the normal is positive) and the sphere (outside positive).
print("\ndistances of X")
print(f"  to Point(1, 2, 0): {fmt(distance(X, Point(1, 2, 0)))}")
print(f"  to E: {fmt(distance(X, E))},  to L: {fmt(distance(X, L))},  to S: {fmt(distance(X, S))}")
