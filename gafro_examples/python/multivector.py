"""Tutorial 1: multivectors and their products.

gafro works in the conformal geometric algebra G(4,1) of Euclidean space. Its 32 basis blades are outer
products of five basis vectors: e0 (the origin), e1, e2, e3 (the Euclidean directions) and ei (the point
at infinity), with e1.e1 = e2.e2 = e3.e3 = 1, e0.ei = -1 and e0.e0 = ei.ei = 0.
In Python a gafro.Multivector holds all 32 blades; the named types (Vector, Point, Line, Motor, ...) hold
only their own, as in C++. ^ is the outer product, | the inner product and * the geometric product.
"""

import sys

from gafro import Multivector, Point, Vector, leftContraction

from example_support import fmt

# Three Euclidean vectors, e1, e2 and e3 parts.
a, b, c = Vector(1, 2, 0), Vector(0, 1, 3), Vector(1, 0, 1)
print(f"a = {fmt(a)},  b = {fmt(b)},  c = {fmt(c)}")
print(f"a + b = {fmt(a + b)}")

# The outer product: a ^ b is the oriented plane of a and b (its coefficients are the 2x2 minors);
# it is antisymmetric, and three vectors give their volume det[a b c] times e123.
print("\nouter product")
print(f"  a ^ b = {fmt(a ^ b)}")
print(f"  b ^ a = {fmt(b ^ a)}")
print(f"  a ^ b ^ c = {fmt(a ^ b ^ c)}")

# The inner product: for vectors, the metric. The null vectors e0 and ei are not orthonormal.
e0, ei = Multivector.blade("e0"), Multivector.blade("ei")
print("\ninner product")
print(f"  a | b = {fmt(a | b)}")
print(f"  e0 | ei = {fmt(e0 | ei)},  e0 | e0 = {fmt(e0 | e0)},  ei | ei = {fmt(ei | ei)}")
# The left contraction lowers the grade: c _| (a ^ b) = (c.a) b - (c.b) a.
print(f"  c _| (a ^ b) = {fmt(leftContraction(c, a ^ b))}")

# The geometric product of two vectors is the inner plus the outer product: a scalar and a bivector.
print("\ngeometric product")
print(f"  a * b = {fmt(a * b)}")
print(f"  a * a = {fmt(a * a)}   (|a|^2)")

# A general multivector from {blade: coefficient}: a scalar, vector, bivector and trivector part.
X = Multivector({"scalar": 2, "e1": 0.5, "e2": -1, "e12": 0.25, "e3": 0.75, "e13": -0.5, "e23": 0.25, "e123": 0.5})
print(f"\nX = {fmt(X)}")
# The grade parts of X; they sum to X.
print(f"  <X>_0 = {fmt(X.grade(0))},  <X>_1 = {fmt(X.grade(1))}")
print(f"  <X>_2 = {fmt(X.grade(2))},  <X>_3 = {fmt(X.grade(3))}")
# The reverse flips the sign of the grades 2 and 3: (-1)^(g(g-1)/2).
print(f"  ~X = {fmt(X.reverse())}")
# The inverse: X * X^-1 = 1 (a vector's is a / |a|^2; a general multivector's solves a linear system).
print(f"  X^-1 = {fmt(X.inverse())}")
print(f"  X * X^-1 = {fmt(X * X.inverse())}")
print(f"  a^-1 = {fmt(a.inverse())}")
# A conformal point is a null vector (P . P = 0): it has no inverse.
try:
    Point(1, 2, 3).inverse()
except ValueError:
    print("  Point(1, 2, 3).inverse() raises ValueError: a point is null")
else:
    sys.exit("Point(1, 2, 3).inverse() returned, but a point has no inverse")

# The dual X* = X I^-1 with the pseudoscalar I = e0123i, I^2 = -1: grade g becomes grade 5 - g.
I = Multivector.blade("e0123i")
print("\ndual")
print(f"  I * I = {fmt(I * I)}")
print(f"  e1* = {fmt(Multivector.blade('e1').dual())}")
print(f"  (a ^ b)* = {fmt((a ^ b).dual())}")

# The norm sqrt(|<X ~X>_0|): a vector's length, the area |a x b| of a ^ b; zero for a point.
print("\nnorm")
print(f"  |a| = {fmt(a.norm())},  |a ^ b| = {fmt((a ^ b).norm())}")
print(f"  <P ~P>_0 of Point(1, 2, 3) = {fmt(Point(1, 2, 3).squaredNorm())}")
