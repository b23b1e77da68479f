# Many primitives of mixed kinds at once, for scenes: each list may be empty.
Point[] points
PointPair[] point_pairs
Line[] lines
Circle[] circles
Plane[] planes
Sphere[] spheres
Multivector[] multivectors
