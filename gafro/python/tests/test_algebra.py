"""The algebra from Python against references computed with numpy alone: the products of general multivectors
against an implementation in an orthonormal basis, rotors and motors against rotation and transformation matrices,
the primitives against their Euclidean constructions."""

import copy
import pickle

import numpy as np
import pytest

import gafro
import reference

B = gafro.blades


def random_multivector(rng, blades=range(32)):
    c = np.zeros(32)
    for b in blades:
        c[b] = rng.uniform(-1, 1)
    return gafro.Multivector(c)


def unit_motor(rng):
    axis = rng.normal(size=3)
    return gafro.Motor(gafro.Translator(rng.uniform(-1, 1, 3)), gafro.Rotor.fromAxisAngle(axis, rng.uniform(-3, 3)))


# --------------------------------------------------------------------------------------------------------------------
# Blades and general multivectors


def test_blades_are_the_bitmasks_of_the_null_basis():
    assert (B.scalar, B.e0, B.e1, B.e2, B.e3, B.ei) == (0, 1, 2, 4, 8, 16)
    assert B.e12 == 6 and B.e0123i == 31 and B.count == 32
    assert gafro.bladeName(B.e23) == "e23" and gafro.bladeName(0) == "scalar"
    assert gafro.grade("e123i") == 4 and gafro.grade(B.e0) == 1


@pytest.mark.parametrize("kind,operator", [("geometric", "*"), ("outer", "^"), ("inner", "|")])
def test_products_of_general_multivectors_match_the_orthonormal_basis(rng, kind, operator):
    for _ in range(3):
        a, b = random_multivector(rng), random_multivector(rng)
        result = {"*": a * b, "^": a ^ b, "|": a | b}[operator]
        assert isinstance(result, gafro.Multivector)
        np.testing.assert_allclose(result.vector(), reference.product(kind, a.vector(), b.vector()), atol=1e-12)


def test_contractions_and_scalar_product_match_the_orthonormal_basis(rng):
    a, b = random_multivector(rng), random_multivector(rng)
    np.testing.assert_allclose(gafro.leftContraction(a, b).vector(), reference.product("left", a.vector(), b.vector()), atol=1e-12)
    np.testing.assert_allclose(gafro.rightContraction(a, b).vector(), reference.product("right", a.vector(), b.vector()), atol=1e-12)
    assert gafro.scalarProduct(a, b) == pytest.approx(reference.product("geometric", a.vector(), b.vector())[0], abs=1e-12)


def test_metric_of_the_null_basis():
    e0, ei, e1 = (gafro.Multivector.blade(name) for name in ("e0", "ei", "e1"))
    assert gafro.scalarProduct(e0, ei) == -1.0
    assert gafro.scalarProduct(e0, e0) == 0.0 and gafro.scalarProduct(ei, ei) == 0.0
    assert gafro.scalarProduct(e1, e1) == 1.0
    # e0 ^ e1 is the blade e01, e1 ^ e0 its negative.
    assert (e0 ^ e1).get("e01") == 1.0 and (e1 ^ e0).get("e01") == -1.0


def test_reverse_dual_grade_and_inverse(rng):
    x = random_multivector(rng)
    signs = np.array([1.0 if (gafro.grade(b) * (gafro.grade(b) - 1) // 2) % 2 == 0 else -1.0 for b in range(32)])
    np.testing.assert_allclose(x.reverse().vector(), signs * x.vector())
    minus_pseudoscalar = gafro.Multivector.blade("e0123i", -1.0)
    np.testing.assert_allclose(x.dual().vector(), reference.product("geometric", x.vector(), minus_pseudoscalar.vector()), atol=1e-12)
    np.testing.assert_allclose(gafro.undual(x.dual()).vector(), x.vector(), atol=1e-12)
    parts = sum((x.grade(g).vector() for g in range(6)), np.zeros(32))
    np.testing.assert_allclose(parts, x.vector())
    one = (x * x.inverse()).vector()
    np.testing.assert_allclose(one, np.eye(32)[0], atol=1e-9)


def test_multivector_constructors_and_indexing():
    x = gafro.Multivector({"e1": 2.0, B.ei: -1.0, "scalar": 0.5})
    assert x["e1"] == 2.0 and x[B.ei] == -1.0 and x.get(0) == 0.5
    x["e12"] = 3.0
    x.set("e3", 4.0)
    assert x.get(B.e12) == 3.0 and x.vector()[B.e3] == 4.0
    assert gafro.Multivector(2.5).vector()[0] == 2.5
    assert len(x) == 32 and gafro.Multivector.size == 32 and gafro.Multivector.bladeList() == list(range(32))
    assert str(gafro.Multivector({"e1": 1, "e12": -0.5})) == "1 e1 - 0.5 e12"
    assert repr(gafro.Multivector()) == "Multivector(0)"


def test_vector_is_a_view_of_the_coefficients():
    p = gafro.Point(1, 2, 3)
    v = p.vector()
    v[1] = 5.0
    assert p.getEuclideanPoint()[0] == 5.0
    del p
    assert v[1] == 5.0  # the view keeps its object alive


def test_every_type_converts_to_and_from_the_general_multivector(rng):
    for x in [gafro.Point(1, 2, 3), unit_motor(rng), gafro.Line(gafro.Point(0, 0, 0), gafro.Point(1, 2, 3)), gafro.Rotor()]:
        full = gafro.Multivector(x)
        back = type(x)(full)
        assert type(back) is type(x)
        np.testing.assert_array_equal(back.vector(), x.vector())
        for k, b in enumerate(type(x).bladeList()):
            assert full.vector()[b] == x.vector()[k]


def test_mixed_products_go_through_the_general_multivector(rng):
    p, m = gafro.Point(1, 2, 3), unit_motor(rng)
    line = gafro.Line(gafro.Point(0, 0, 0), gafro.Point(0, 0, 1))
    for a, b in [(p, line), (m, p), (line, m)]:
        np.testing.assert_allclose((a * b).vector(), (gafro.Multivector(a) * gafro.Multivector(b)).vector())
        np.testing.assert_allclose((a ^ b).vector(), (gafro.Multivector(a) ^ gafro.Multivector(b)).vector())
        assert isinstance(a | b, gafro.Multivector)


def test_linear_operations_keep_the_type():
    p, q = gafro.Point(1, 2, 3), gafro.Point(0, 1, 0)
    for x in [2 * p, p * 2, p / 2, -p, p + q, p - q, +p]:
        assert type(x) is gafro.Point
    np.testing.assert_allclose((p + q).vector(), p.vector() + q.vector())
    np.testing.assert_allclose((p / 2).vector(), p.vector() / 2)
    assert type(p + gafro.Line()) is gafro.Multivector
    assert type(gafro.Multivector(p) + p) is gafro.Multivector


def test_numpy_arrays_do_not_broadcast_over_multivectors():
    with pytest.raises(TypeError):
        np.ones(3) * gafro.Motor()
    assert type(np.float64(2.0) * gafro.Motor()) is gafro.Motor


def test_pickle_and_copy_keep_type_and_coefficients(rng):
    for x in [unit_motor(rng), gafro.Point(1, 2, 3), gafro.Motor.Generator(1, 2, 3, 4, 5, 6), random_multivector(rng)]:
        for y in [pickle.loads(pickle.dumps(x)), copy.copy(x), copy.deepcopy(x)]:
            assert type(y) is type(x) and y is not x
            np.testing.assert_array_equal(y.vector(), x.vector())


# --------------------------------------------------------------------------------------------------------------------
# Versors against matrices


def test_rotor_against_rotation_matrices(rng):
    for _ in range(5):
        axis, angle = rng.normal(size=3), rng.uniform(-3, 3)
        r = gafro.Rotor.fromAxisAngle(axis, angle)
        np.testing.assert_allclose(r.toRotationMatrix(), reference.rotation(axis, angle), atol=1e-12)
        assert r.angle() == pytest.approx(abs(angle))
        w, x, y, z = r.quaternion()
        np.testing.assert_allclose(reference.quaternion_matrix(w, x, y, z), r.toRotationMatrix(), atol=1e-12)
        np.testing.assert_allclose(gafro.Rotor.fromQuaternion([w, x, y, z]).vector(), r.vector(), atol=1e-12)
        np.testing.assert_allclose(gafro.Rotor.exp(r.log()).toRotationMatrix(), r.toRotationMatrix(), atol=1e-12)
    # The generator (e12, e13, e23) = (1, 0, 0) turns about +z.
    np.testing.assert_allclose(gafro.Rotor([1, 0, 0], 0.5).toRotationMatrix(), reference.rotation([0, 0, 1], 0.5), atol=1e-12)
    np.testing.assert_allclose(gafro.Rotor(gafro.Rotor.Generator(0, 0, 1), 0.5).toRotationMatrix(), reference.rotation([1, 0, 0], 0.5), atol=1e-12)


def test_motor_against_homogeneous_matrices(rng):
    for _ in range(5):
        axis, angle, t = rng.normal(size=3), rng.uniform(-3, 3), rng.uniform(-1, 1, 3)
        m = gafro.Motor(gafro.Translator(t), gafro.Rotor.fromAxisAngle(axis, angle))
        T = reference.transform(reference.rotation(axis, angle), t)
        np.testing.assert_allclose(m.toTransformationMatrix(), T, atol=1e-12)
        np.testing.assert_allclose(m.getTranslation(), t, atol=1e-12)
        np.testing.assert_allclose(gafro.Motor(T).toTransformationMatrix(), T, atol=1e-12)
        np.testing.assert_allclose(m.inverse().toTransformationMatrix(), np.linalg.inv(T), atol=1e-12)
        np.testing.assert_allclose(m.reverse().toTransformationMatrix(), np.linalg.inv(T), atol=1e-12)
        n = unit_motor(rng)
        np.testing.assert_allclose((m * n).toTransformationMatrix(), T @ n.toTransformationMatrix(), atol=1e-12)
        x = rng.uniform(-2, 2, 3)
        np.testing.assert_allclose(m.apply(gafro.Point(x)).getEuclideanPoint(), T[:3, :3] @ x + t, atol=1e-12)
        line = gafro.Line.fromPointAndDirection([0, 0, 0], [1, 0, 0])
        np.testing.assert_allclose(m.apply(line).getDirection(), T[:3, 0], atol=1e-12)


def test_closed_products_keep_the_versor_types(rng):
    r, t, m, d = gafro.Rotor.fromAxisAngle([0, 0, 1], 0.3), gafro.Translator([1, 0, 0]), unit_motor(rng), gafro.Dilator(2.0)
    assert type(r * r) is gafro.Rotor and type(t * t) is gafro.Translator and type(m * m) is gafro.Motor
    for a, b in [(r, t), (t, r), (m, r), (r, m), (t, m), (m, t)]:
        product = a * b
        assert type(product) is gafro.Motor
        np.testing.assert_allclose(product.vector(), gafro.Motor(gafro.Multivector(a) * gafro.Multivector(b)).vector(), atol=1e-12)
    assert type(d * d) is gafro.Dilator and (d * d).getScale() == pytest.approx(4.0)
    assert type(gafro.Point() * gafro.Point()) is gafro.Multivector
    assert type(r.reverse()) is gafro.Rotor and type(m.inverse()) is gafro.Motor


def test_apply_keeps_the_type_of_the_object(rng):
    m = unit_motor(rng)
    p1, p2, p3, p4 = (gafro.Point(*x) for x in rng.uniform(-1, 1, (4, 3)))
    for x in [p1, gafro.PointPair(p1, p2), gafro.Line(p1, p2), gafro.Circle(p1, p2, p3), gafro.Plane(p1, p2, p3),
              gafro.Sphere(p1, p2, p3, p4), gafro.Vector(1, 2, 3), gafro.Motor(), gafro.Multivector(p1), gafro.Motor.Generator(1, 2, 3, 4, 5, 6)]:
        y = m.apply(x)
        assert type(y) is type(x)
        # Through the general multivector: M X ~M.
        full = gafro.Multivector(m) * gafro.Multivector(x) * gafro.Multivector(m.reverse())
        np.testing.assert_allclose(y.vector(), [full.vector()[b] for b in type(x).bladeList()], atol=1e-12)
    s = gafro.Sphere(gafro.Point(1, 0, 0), 0.5)
    moved = m.apply(s)
    np.testing.assert_allclose(moved.getCenter(), m.apply(gafro.Point(1, 0, 0)).getEuclideanPoint(), atol=1e-12)
    assert moved.getRadius() == pytest.approx(0.5)
    assert type(gafro.Dilator(2.0).apply(p1)) is gafro.Point
    np.testing.assert_allclose(gafro.Dilator(2.0).apply(p1).withUnitWeight().getEuclideanPoint(), 2 * p1.getEuclideanPoint(), atol=1e-12)


def test_motor_exp_is_the_se3_exponential(rng):
    for _ in range(5):
        w, v = rng.uniform(-2, 2, 3), rng.uniform(-1, 1, 3)
        g = gafro.ScrewLayout.coefficients(w, v)
        m = gafro.Motor.exp(g)
        np.testing.assert_allclose(m.toTransformationMatrix(), reference.se3_exp(w, v), atol=1e-12)
        np.testing.assert_allclose(gafro.Motor.exp(gafro.Motor.Generator(g)).vector(), m.vector())
        if np.linalg.norm(w) < np.pi:
            np.testing.assert_allclose(m.log().vector(), g, atol=1e-10)
        np.testing.assert_allclose(gafro.Motor.exp(m.log()).toTransformationMatrix(), m.toTransformationMatrix(), atol=1e-12)
    m = unit_motor(rng)
    np.testing.assert_allclose(m.logJacobian() @ gafro.Motor.expJacobian(m.log()), np.eye(6), atol=1e-9)
    np.testing.assert_allclose(gafro.Motor.logJacobian(m.log()), m.logJacobian(), atol=1e-12)
    drifted = gafro.Motor.fromVector(m.vector() * 1.01 + 1e-3)
    projected = drifted.projected()
    assert (projected * projected.reverse()).vector()[0] == pytest.approx(1.0)
    assert abs((projected * projected.reverse()).vector()[7]) < 1e-12


def test_translator_and_dilator():
    t = gafro.Translator([1, 2, 3])
    np.testing.assert_allclose(t.getTranslation(), [1, 2, 3])
    np.testing.assert_allclose(t.vector(), [1, -0.5, -1, -1.5])
    np.testing.assert_allclose(gafro.Translator(gafro.Translator.Generator(1, 2, 3)).vector(), t.vector())
    np.testing.assert_allclose(gafro.Translator.exp(t.log()).vector(), t.vector())
    d = gafro.Dilator(3.0)
    assert d.getScale() == pytest.approx(3.0) and gafro.Dilator.exp(d.log()).getScale() == pytest.approx(3.0)


def test_twists_wrenches_and_the_screw_layout(rng):
    w, v = rng.normal(size=3), rng.normal(size=3)
    g = gafro.ScrewLayout.coefficients(w, v)
    np.testing.assert_allclose(g, [w[2], -w[1], w[0], v[0], v[1], v[2]])
    np.testing.assert_allclose(gafro.ScrewLayout.angular(g), w)
    np.testing.assert_allclose(gafro.ScrewLayout.linear(g), v)
    np.testing.assert_allclose(gafro.ScrewLayout.toLinearAngular(g), np.concatenate([v, w]))
    J = np.stack([g, 2 * g], axis=1)
    np.testing.assert_allclose(gafro.ScrewLayout.angular(J), np.stack([w, 2 * w], axis=1))
    np.testing.assert_allclose(gafro.ScrewLayout.toLinearAngular(J)[:, 1], 2 * np.concatenate([v, w]))
    twist = gafro.Twist(w, v)
    np.testing.assert_allclose(twist.toEigen(), np.concatenate([w, v]))
    np.testing.assert_allclose(twist.vector(), g)
    wrench = gafro.Wrench([0, 0, 1], [1, 0, 0])
    np.testing.assert_allclose(wrench.toLinearAngular(), [1, 0, 0, 0, 0, 1])
    # The same force seen from a frame one metre along y: the torque about the new origin gains (−y) × f.
    moved = wrench.expressedIn(gafro.Motor(gafro.Translator([0, 1, 0])))
    np.testing.assert_allclose(moved.force(), [1, 0, 0], atol=1e-12)
    np.testing.assert_allclose(moved.torque(), [0, 0, 1] + np.cross([0, -1, 0], [1, 0, 0]), atol=1e-12)


# --------------------------------------------------------------------------------------------------------------------
# Primitives against their Euclidean constructions


def test_point():
    p = gafro.Point(1, 2, 3)
    np.testing.assert_allclose(p.vector(), [1, 1, 2, 3, 7])
    np.testing.assert_allclose(p.getEuclideanPoint(), [1, 2, 3])
    np.testing.assert_allclose(gafro.Point(np.array([1, 2, 3])).vector(), p.vector())
    assert (3 * p).weight() == 3 and np.allclose((3 * p).withUnitWeight().vector(), p.vector())
    assert gafro.distance(p, gafro.Point()) == pytest.approx(np.sqrt(14))
    assert gafro.scalarProduct(p, p) == pytest.approx(0.0)
    np.testing.assert_allclose(gafro.Point().vector(), [1, 0, 0, 0, 0])


def test_sphere_through_four_points(rng):
    center, radius = rng.uniform(-1, 1, 3), 0.7
    directions = rng.normal(size=(4, 3))
    points = [gafro.Point(center + radius * d / np.linalg.norm(d)) for d in directions]
    s = gafro.Sphere(*points)
    np.testing.assert_allclose(s.getCenter(), center, atol=1e-10)
    assert s.getRadius() == pytest.approx(radius)
    np.testing.assert_allclose((points[0] ^ points[1] ^ points[2] ^ points[3]).vector()[list(gafro.Sphere.bladeList())], s.vector())
    assert type(gafro.Sphere(points[0] ^ points[1] ^ points[2] ^ points[3])) is gafro.Sphere
    outside = gafro.Point(center + [2 * radius, 0, 0])
    assert gafro.distance(outside, s) == pytest.approx(radius)
    np.testing.assert_allclose(gafro.project(outside, s).getEuclideanPoint(), center + [radius, 0, 0], atol=1e-10)
    imaginary = gafro.Sphere.fromCenterAndSquaredRadius([0, 0, 0], -1.0)
    assert imaginary.getSquaredRadius() == pytest.approx(-1.0)


def test_circle_plane_line_and_point_pair(rng):
    x1, x2, x3 = rng.uniform(-1, 1, (3, 3))
    p1, p2, p3 = gafro.Point(x1), gafro.Point(x2), gafro.Point(x3)
    # The circumcentre in the plane of the three points.
    a, b = x2 - x1, x3 - x1
    n = np.cross(a, b)
    center = x1 + (np.dot(b, b) * np.cross(n, a) + np.dot(a, a) * np.cross(b, n)) / (2 * np.dot(n, n))
    c = gafro.Circle(p1, p2, p3)
    np.testing.assert_allclose(c.getCenter(), center, atol=1e-10)
    assert c.getRadius() == pytest.approx(np.linalg.norm(x1 - center))
    np.testing.assert_allclose(c.getNormal(), n / np.linalg.norm(n), atol=1e-10)
    plane = gafro.Plane(p1, p2, p3)
    np.testing.assert_allclose(plane.getNormal(), n / np.linalg.norm(n), atol=1e-10)
    assert plane.getDistance() == pytest.approx(np.dot(n / np.linalg.norm(n), x1))
    np.testing.assert_allclose(c.getPlane().getNormal(), plane.getNormal(), atol=1e-10)
    line = gafro.Line(p1, p2)
    d = (x2 - x1) / np.linalg.norm(x2 - x1)
    np.testing.assert_allclose(line.getDirection(), d, atol=1e-12)
    np.testing.assert_allclose(line.getMoment(), np.cross(x1, d), atol=1e-12)
    closest = x1 - np.dot(x1, d) * d
    np.testing.assert_allclose(line.getClosestPointToOrigin(), closest, atol=1e-12)
    assert gafro.distance(gafro.Point(), line) == pytest.approx(np.linalg.norm(closest))
    pair = gafro.PointPair(p1, p2)
    first, second = pair.getPoints()
    np.testing.assert_allclose(first.getEuclideanPoint(), x1, atol=1e-10)
    np.testing.assert_allclose(second.getEuclideanPoint(), x2, atol=1e-10)
    np.testing.assert_allclose(pair.getCenter(), (x1 + x2) / 2, atol=1e-10)
    assert pair.getRadius() == pytest.approx(np.linalg.norm(x2 - x1) / 2)


def test_intersections_projections_and_reflections():
    plane = gafro.Plane.fromNormalAndDistance([0, 0, 1], 1.0)
    line = gafro.Line.fromPointAndDirection([1, 2, 0], [0, 0, 1])
    np.testing.assert_allclose(gafro.intersect(line, plane).getEuclideanPoint(), [1, 2, 1], atol=1e-12)
    assert gafro.intersect(gafro.Line.fromPointAndDirection([0, 0, 0], [1, 0, 0]), plane) is None
    meet = gafro.intersect(plane, gafro.Plane.fromNormalAndDistance([1, 0, 0], 0.5))
    assert type(meet) is gafro.Line
    np.testing.assert_allclose(np.abs(meet.getDirection()), [0, 1, 0], atol=1e-12)
    s1, s2 = gafro.Sphere(gafro.Point(0, 0, 0), 1.0), gafro.Sphere(gafro.Point(1, 0, 0), 1.0)
    circle = gafro.intersect(s1, s2)
    np.testing.assert_allclose(circle.getCenter(), [0.5, 0, 0], atol=1e-12)
    assert circle.getRadius() == pytest.approx(np.sqrt(0.75))
    pair = gafro.intersect(gafro.Line.fromPointAndDirection([0, 0, 0], [1, 0, 0]), s1)
    xs = sorted(p.getEuclideanPoint()[0] for p in pair.getPoints())
    np.testing.assert_allclose(xs, [-1, 1], atol=1e-12)
    assert gafro.intersect(gafro.Line.fromPointAndDirection([0, 0, 5], [1, 0, 0]), s1) is None
    p = gafro.Point(3, 4, 5)
    np.testing.assert_allclose(gafro.project(p, plane).getEuclideanPoint(), [3, 4, 1], atol=1e-12)
    np.testing.assert_allclose(gafro.project(p, line).getEuclideanPoint(), [1, 2, 5], atol=1e-12)
    np.testing.assert_allclose(gafro.reflect(plane, p).withUnitWeight().getEuclideanPoint(), [3, 4, -3], atol=1e-12)
    assert gafro.distance(p, plane) == pytest.approx(4.0)
    assert type(gafro.meet(line, plane)) is gafro.Multivector


# --------------------------------------------------------------------------------------------------------------------
# Representations


def test_representations_are_readable():
    assert repr(gafro.Point(1, 2, 3)) == "Point(1, 2, 3)"
    assert str(gafro.Point(1, 2, 3)) == "1 e0 + 1 e1 + 2 e2 + 3 e3 + 7 ei"
    assert repr(2 * gafro.Point(1, 0, 0)) == "Point(2 e0 + 2 e1 + 1 ei)"
    m = gafro.Motor(gafro.Translator([1, 2, 3]), gafro.Rotor.fromAxisAngle([0, 0, 1], 0.5))
    assert repr(m) == "Motor(rotation angle 0.5 about (0, 0, 1), translation (1, 2, 3))"
    assert repr(gafro.Motor()) == "Motor(no rotation, translation (0, 0, 0))"
    assert repr(gafro.Rotor.fromAxisAngle([1, 0, 0], 0.25)) == "Rotor(rotation angle 0.25 about (1, 0, 0))"
    assert repr(gafro.Translator([1, 0, 0])) == "Translator(translation (1, 0, 0))"
    assert repr(gafro.Sphere(gafro.Point(1, 0, 0), 0.5)) == "Sphere(center (1, 0, 0), radius 0.5)"
    assert repr(gafro.Plane.fromNormalAndDistance([0, 0, 1], 2)) == "Plane(normal (0, 0, 1), distance 2)"
    assert repr(gafro.Line.fromPointAndDirection([0, 1, 0], [1, 0, 0])) == "Line(through (0, 1, 0), direction (1, 0, 0))"
    assert repr(gafro.Vector(1, 2, 3)) == "Vector(1, 2, 3)"
    assert repr(gafro.Dilator(2)) == "Dilator(scale 2)"
    assert repr(gafro.Line()) == "Line(0)"  # degenerate: the coefficients
    assert repr(gafro.Motor.Generator(1, 0, 0, 0, 0, 2)) == "Motor.Generator(1 e12 + 2 e3i)"


def test_classify_says_what_a_multivector_is():
    # A sphere through four points: its centre and radius by the closed form |x - c| = r (points on the unit sphere
    # about (1, 2, 3), scaled by -2.5 so that the factor is not 1).
    c = np.array([1.0, 2.0, 3.0])
    points = [c + d for d in ([1, 0, 0], [0, 1, 0], [0, 0, 1], [-1, 0, 0])]
    sphere = gafro.Sphere(*[gafro.Point(*p) for p in points])
    what = gafro.classify(sphere * -2.5)
    assert what["kind"] == "sphere" and what["grades"] == [4]
    assert np.abs(what["center"] - c).max() < 1e-12 and abs(what["radius"] - 1) < 1e-12 and not what["imaginary"]
    point = gafro.classify(gafro.Point(1, 2, 3))
    assert point["kind"] == "point" and np.abs(point["position"] - [1, 2, 3]).max() < 1e-12
    rotor = gafro.classify(gafro.Rotor())
    assert rotor["kind"] == "none" and "reason" in rotor
