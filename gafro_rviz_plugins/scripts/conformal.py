"""A brute-force outer product in gafro's null basis, independent of gafro (for tests and example scenes).

A multivector is a dict {blade: coefficient}; a blade is the bitmask of its vectors e0 = 1, e1 = 2, e2 = 4,
e3 = 8, ei = 16, the outer product of its vectors in ascending order (as gafro_msgs/Multivector).
"""
import itertools


def blade_sign(a, b):
    """The sign of moving the vectors of blade b past those of blade a into ascending order."""
    swaps = 0
    a >>= 1
    while a:
        swaps += bin(a & b).count("1")
        a >>= 1
    return -1.0 if swaps % 2 else 1.0


def outer(x, y):
    result = {}
    for (a, u), (b, v) in itertools.product(x.items(), y.items()):
        if a & b == 0:
            result[a | b] = result.get(a | b, 0.0) + blade_sign(a, b) * u * v
    return result


def point(p):
    """The conformal point e0 + p + |p|^2 / 2 ei."""
    return {1: 1.0, 2: p[0], 4: p[1], 8: p[2], 16: 0.5 * (p[0] ** 2 + p[1] ** 2 + p[2] ** 2)}


def join(*points):
    """P1 ^ P2 ^ ... of Euclidean points (two: a point pair, three: a circle, four: a sphere)."""
    result = point(points[0])
    for p in points[1:]:
        result = outer(result, point(p))
    return result


def blades_and_values(multivector, floor=1e-15):
    blades = sorted(b for b in multivector if abs(multivector[b]) > floor)
    return blades, [multivector[b] for b in blades]
