// The algebra of the tutorials against Euclidean closed forms computed with Eigen: products of multivectors
// (tutorial multivector), primitives and their accessors (geometric_primitives), incidence, projection,
// reflection, intersection and distance (geometric_primitives_incidence), exponentials and logarithms of
// versors (versor_log_exp_map) and versors moving primitives (versors_transforming_geometric_primitives).
#include "test_support.hpp"

#include <functional>
#include <numbers>
#include <unsupported/Eigen/MatrixFunctions>

using namespace gafro;

namespace
{
    constexpr double tol = 1e-9;

    template <class A, class B>
    double maxAbsDiff(const A &a, const B &b)
    {
        return (a - b).cwiseAbs().maxCoeff();
    }

    /// The largest coefficient of a multivector expression.
    template <class E>
    double maxCoefficient(const E &e)
    {
        return e.evaluate().maxAbsCoefficient();
    }

    Eigen::Vector3d bivector(const auto &x)
    {
        return Eigen::Vector3d(x.template get<blades::e12>(), x.template get<blades::e13>(), x.template get<blades::e23>());
    }

    using Vector3 = Multivector<double, blades::e1, blades::e2, blades::e3>;
    using General = Multivector<double, blades::scalar, blades::e1, blades::e2, blades::e12, blades::e3, blades::e13, blades::e23, blades::e123>;

    /// The circumcentre of three points, from c = x3 + ((|a|^2 b - |b|^2 a) x (a x b)) / (2 |a x b|^2), a = x1 - x3, b = x2 - x3.
    Eigen::Vector3d circumcenter(const Eigen::Vector3d &x1, const Eigen::Vector3d &x2, const Eigen::Vector3d &x3)
    {
        const Eigen::Vector3d a = x1 - x3, b = x2 - x3;
        return x3 + (a.squaredNorm() * b - b.squaredNorm() * a).cross(a.cross(b)) / (2.0 * a.cross(b).squaredNorm());
    }

    /// The 4x4 twist matrix [[w]x, v; 0, 0] of a motor generator, with w = ScrewLayout::angular, v = ::linear.
    Eigen::Matrix4d twistMatrix(const Motor<double>::Generator &g)
    {
        const Eigen::Vector3d w = ScrewLayout<double>::angular(g.vector()), v = ScrewLayout<double>::linear(g.vector());
        Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
        m.topLeftCorner<3, 3>() << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
        m.topRightCorner<3, 1>() = v;
        return m;
    }

    /// cos(theta / 2) - sin(theta / 2) (n_z e12 - n_y e13 + n_x e23) as (scalar, e12, e13, e23).
    Eigen::Vector4d rotorClosedForm(const Eigen::Vector3d &axis, double angle)
    {
        const double c = std::cos(0.5 * angle), s = std::sin(0.5 * angle);
        return Eigen::Vector4d(c, -s * axis.z(), s * axis.y(), -s * axis.x());
    }
}  // namespace

TEST(MultivectorClosedForms, SumsAndOuterProductsOfVectors)
{
    const Eigen::Vector3d p(1.0, 2.0, -0.5), q(-0.3, 0.7, 1.5), r(0.2, -1.1, 0.4);
    const Vector3 a(p), b(q), c(r);
    EXPECT_LT(maxAbsDiff((a + b).evaluate().vector(), p + q), tol);
    EXPECT_LT(maxAbsDiff((a - b).evaluate().vector(), p - q), tol);
    // a ^ b: the 2x2 minors, antisymmetric; a ^ b ^ c = det[a b c] e123.
    const Eigen::Vector3d minors(p.x() * q.y() - p.y() * q.x(), p.x() * q.z() - p.z() * q.x(), p.y() * q.z() - p.z() * q.y());
    EXPECT_LT(maxAbsDiff(bivector((a ^ b).evaluate()), minors), tol);
    EXPECT_LT(maxCoefficient((a ^ b) + (b ^ a)), tol);
    Eigen::Matrix3d columns;
    columns << p, q, r;
    EXPECT_NEAR((a ^ b ^ c).evaluate().get<blades::e123>(), columns.determinant(), tol);
    // a + (a ^ b) keeps the blades of both.
    const auto mixed = (a + (a ^ b)).evaluate();
    EXPECT_LT(maxAbsDiff(Eigen::Vector3d(mixed.get<blades::e1>(), mixed.get<blades::e2>(), mixed.get<blades::e3>()), p), tol);
    EXPECT_LT(maxAbsDiff(bivector(mixed), minors), tol);
}

TEST(MultivectorClosedForms, InnerGeometricProductsAndContraction)
{
    const Eigen::Vector3d p(1.0, 2.0, -0.5), q(-0.3, 0.7, 1.5), r(0.2, -1.1, 0.4);
    const Vector3 a(p), b(q), c(r);
    EXPECT_NEAR((a | b).evaluate().get<blades::scalar>(), p.dot(q), tol);
    const Multivector<double, blades::e0> e0(Eigen::Matrix<double, 1, 1>(1.0));
    const Multivector<double, blades::ei> ei(Eigen::Matrix<double, 1, 1>(1.0));
    EXPECT_NEAR((e0 | ei).evaluate().get<blades::scalar>(), -1.0, tol);
    EXPECT_LT(maxCoefficient(e0 | e0), tol);
    EXPECT_LT(maxCoefficient(ei | ei), tol);
    // c _| (a ^ b) = (c.a) b - (c.b) a.
    EXPECT_LT(maxAbsDiff(leftContraction(c, a ^ b).evaluate().vector(), Eigen::Vector3d(r.dot(p) * q - r.dot(q) * p)), tol);
    // a b = a.b + a ^ b; a b + b a = 2 a.b; a a = |a|^2; (a b) c = a (b c).
    const auto ab = (a * b).evaluate();
    const Eigen::Vector3d minors(p.x() * q.y() - p.y() * q.x(), p.x() * q.z() - p.z() * q.x(), p.y() * q.z() - p.z() * q.y());
    EXPECT_NEAR(ab.get<blades::scalar>(), p.dot(q), tol);
    EXPECT_LT(maxAbsDiff(bivector(ab), minors), tol);
    const auto symmetric = (a * b + b * a).evaluate();
    EXPECT_NEAR(symmetric.get<blades::scalar>(), 2.0 * p.dot(q), tol);
    EXPECT_LT(bivector(symmetric).cwiseAbs().maxCoeff(), tol);
    EXPECT_NEAR((a * a).evaluate().get<blades::scalar>(), p.squaredNorm(), tol);
    EXPECT_LT(maxCoefficient((a * b) * c - a * (b * c)), tol);
    // <a b>_2 is the outer product.
    EXPECT_LT(maxAbsDiff(selectGrade<2>(a * b).evaluate().vector(), minors), tol);
}

TEST(MultivectorClosedForms, ReverseInverseGradesAndNorms)
{
    const Eigen::Vector3d p(1.0, 2.0, -0.5), q(-0.3, 0.7, 1.5);
    const Vector3 a(p), b(q);
    General::Parameters x;
    x << 2.0, 0.5, -1.0, 0.25, 0.75, -0.4, 0.3, 0.6;
    const General X(x);
    // ~X: the grade signs (-1)^(g(g-1)/2) of scalar, e1, e2, e12, e3, e13, e23, e123; ~(a b) = b a.
    General::Parameters signs;
    signs << 1, 1, 1, -1, 1, -1, -1, -1;
    EXPECT_LT(maxAbsDiff(X.reverse().vector(), General::Parameters(signs.cwiseProduct(x))), tol);
    EXPECT_LT(maxCoefficient(reverse(a * b) - b * a), tol);
    // a^-1 = a / |a|^2; (s + y)^-1 = (s - y) / (s^2 - |y|^2); X X^-1 = X^-1 X = 1.
    EXPECT_LT(maxAbsDiff(a.inverse().vector(), Eigen::Vector3d(p / p.squaredNorm())), tol);
    using ScalarVector = Multivector<double, blades::scalar, blades::e1, blades::e2, blades::e3>;
    const double s = 2.0;
    const Eigen::Vector3d y(0.3, -0.4, 1.2);
    const ScalarVector Y(Eigen::Vector4d(s, y.x(), y.y(), y.z()));
    EXPECT_LT(maxAbsDiff(Y.inverse().vector(), Eigen::Vector4d(Eigen::Vector4d(s, -y.x(), -y.y(), -y.z()) / (s * s - y.squaredNorm()))), tol);
    const Multivector<double, blades::scalar> one(1.0);
    EXPECT_LT(maxCoefficient(X * X.inverse() - one), tol);
    EXPECT_LT(maxCoefficient(X.inverse() * X - one), tol);
    // Grades: the parts of X, summing to X.
    EXPECT_LT(maxAbsDiff(X.grade<1>().vector(), Eigen::Vector3d(0.5, -1.0, 0.75)), tol);
    EXPECT_LT(maxAbsDiff(X.grade<2>().vector(), Eigen::Vector3d(0.25, -0.4, 0.3)), tol);
    EXPECT_LT(maxCoefficient(X.grade<0>() + X.grade<1>() + X.grade<2>() + X.grade<3>() - X), tol);
    // |a|, |a ^ b| = |a x b|, a / |a|.
    EXPECT_NEAR(a.norm(), p.norm(), tol);
    EXPECT_NEAR((a ^ b).evaluate().norm(), p.cross(q).norm(), tol);
    EXPECT_LT(maxAbsDiff(a.normalized().vector(), p.normalized()), tol);
}

TEST(MultivectorClosedForms, DualityWithThePseudoscalar)
{
    const Vector3 a(Eigen::Vector3d(1.0, 2.0, -0.5)), b(Eigen::Vector3d(-0.3, 0.7, 1.5));
    const Multivector<double, blades::e0123i> I(Eigen::Matrix<double, 1, 1>(1.0));
    EXPECT_LT(maxCoefficient(I * I + Multivector<double, blades::scalar>(1.0)), tol);  // I^2 = -1
    EXPECT_LT(maxCoefficient(a.dual().dual() + a), tol);                               // a** = -a
    // (a ^ b)* = a _| b*: duality exchanges the outer product and the contraction.
    EXPECT_LT(maxCoefficient((a ^ b).evaluate().dual() - leftContraction(a, b.dual())), tol);
}

TEST(PrimitiveClosedForms, PointPairLineCirclePlaneSphereAccessors)
{
    const Eigen::Vector3d x1(1.0, 0.5, -0.2), x2(-0.4, 2.0, 0.3), x3(0.7, -1.0, 1.1);
    const Point<double> P1(x1), P2(x2), P3(x3);
    // A direction v ^ ei is a DirectionVector.
    const Multivector<double, blades::ei> ei(Eigen::Matrix<double, 1, 1>(1.0));
    EXPECT_LT(maxCoefficient((Vector<double>(0.0, 1.0, 2.0) ^ ei) - DirectionVector<double>(Eigen::Vector3d(0.0, 1.0, 2.0))), tol);
    // The weight of a point is divided out.
    EXPECT_LT(maxAbsDiff(Point<double>(3.0 * P1).getEuclideanPoint(), x1), tol);

    const PointPair<double> pair(P1, P2);
    EXPECT_LT(maxAbsDiff(pair.getCenter(), Eigen::Vector3d(0.5 * (x1 + x2))), tol);
    EXPECT_NEAR(pair.getRadius(), 0.5 * (x1 - x2).norm(), tol);

    const Line<double> line(P1, P2);
    const Eigen::Vector3d d = (x2 - x1).normalized();
    EXPECT_LT(maxAbsDiff(line.getDirection(), d), tol);
    EXPECT_LT(maxAbsDiff(line.getMoment(), x1.cross(d)), tol);
    EXPECT_LT(maxAbsDiff(line.getMoment(), x2.cross(d)), tol);
    EXPECT_LT(maxAbsDiff(line.getClosestPointToOrigin(), Eigen::Vector3d(x1 - x1.dot(d) * d)), tol);

    const Circle<double> circle(P1, P2, P3);
    const Eigen::Vector3d centre = circumcenter(x1, x2, x3), normal = (x2 - x1).cross(x3 - x1).normalized();
    EXPECT_LT(maxAbsDiff(circle.getCenter(), centre), tol);
    EXPECT_NEAR(circle.getRadius(), (x1 - centre).norm(), tol);
    EXPECT_LT(maxAbsDiff(circle.getPlane().getNormal(), normal), tol);
    EXPECT_NEAR(circle.getPlane().getDistance(), normal.dot(x1), tol);

    const Plane<double> plane(P1, P2, P3);
    EXPECT_LT(maxAbsDiff(plane.getNormal(), normal), tol);
    EXPECT_NEAR(plane.getDistance(), normal.dot(x1), tol);
    // From the normal and distance: the same plane up to a positive weight.
    const Plane<double> from_normal = Plane<double>::fromNormalAndDistance(normal, normal.dot(x1));
    EXPECT_LT(maxAbsDiff(Eigen::Vector4d(from_normal.vector() / from_normal.norm()), Eigen::Vector4d(plane.vector() / plane.norm())), tol);

    // A sphere through four points of the sphere (c, r); its dual is C - 0.5 r^2 ei up to weight; Sphere(c, r)
    // is the same sphere up to weight and orientation.
    const Eigen::Vector3d c(0.5, -1.0, 2.0);
    const double r = 1.5;
    const auto on = [&](const Eigen::Vector3d &v) { return Point<double>(Eigen::Vector3d(c + r * v.normalized())); };
    const Sphere<double> sphere(on(Eigen::Vector3d(1.0, 0.2, -0.3)), on(Eigen::Vector3d(-0.5, 1.0, 0.4)), on(Eigen::Vector3d(0.1, -0.7, 1.0)),
                                on(Eigen::Vector3d(-0.6, -0.6, -1.0)));
    EXPECT_LT(maxAbsDiff(sphere.getCenter(), c), tol);
    EXPECT_NEAR(sphere.getRadius(), r, tol);
    const Point<double> dual = sphere.getDual();
    Eigen::Matrix<double, 5, 1> dual_closed_form;
    dual_closed_form << 1.0, c, 0.5 * (c.squaredNorm() - r * r);
    EXPECT_LT(maxAbsDiff(Eigen::Matrix<double, 5, 1>(dual.vector() / dual.weight()), dual_closed_form), tol);
    const Sphere<double> from_centre(Point<double>(c), r);
    EXPECT_LT(maxAbsDiff(from_centre.getCenter(), c), tol);
    EXPECT_NEAR(from_centre.getRadius(), r, tol);
    const Eigen::Matrix<double, 5, 1> u = sphere.vector() / sphere.norm(), v = from_centre.vector() / from_centre.norm();
    EXPECT_LT(std::min(maxAbsDiff(u, v), maxAbsDiff(u, Eigen::Matrix<double, 5, 1>(-v))), tol);
}

TEST(PrimitiveClosedForms, IncidenceProjectionReflectionIntersectionDistance)
{
    const Eigen::Vector3d x1(1.0, 0.5, -0.2), x2(-0.4, 2.0, 0.3), x3(0.7, -1.0, 1.1);
    const Plane<double> E{ Point<double>(x1), Point<double>(x2), Point<double>(x3) };
    const Eigen::Vector3d n = (x2 - x1).cross(x3 - x1).normalized();
    const double delta = n.dot(x1);
    const Eigen::Vector3d a1(-1.0, 0.5, 0.3), a2(2.0, 1.0, -0.5);
    const Line<double> L{ Point<double>(a1), Point<double>(a2) };
    const Eigen::Vector3d d = (a2 - a1).normalized();
    const Eigen::Vector3d c(0.5, -1.0, 2.0);
    const double r = 1.5;
    const Sphere<double> S(Point<double>(c), r);
    const Circle<double> C{ Point<double>(x1), Point<double>(x2), Point<double>(x3) };
    const Eigen::Vector3d x(1.5, -0.5, 2.5);
    const Point<double> X(x);

    // Points on a primitive: X ^ A = 0.
    EXPECT_LT(maxCoefficient(Point<double>(Eigen::Vector3d(a1 + 0.37 * (a2 - a1))) ^ L), tol);
    EXPECT_LT(maxCoefficient(Point<double>(Eigen::Vector3d(x1 + 0.3 * (x2 - x1) - 0.8 * (x3 - x1))) ^ E), tol);
    const Eigen::Vector3d centre = circumcenter(x1, x2, x3), u = (x1 - centre).normalized(), v = n.cross(u);
    const double radius = (x1 - centre).norm();
    EXPECT_LT(maxCoefficient(Point<double>(Eigen::Vector3d(centre + radius * (std::cos(2.0) * u + std::sin(2.0) * v))) ^ C), tol);
    EXPECT_LT(maxCoefficient(Point<double>(Eigen::Vector3d(c + r * Eigen::Vector3d(-0.2, 0.9, 0.4).normalized())) ^ S), tol);
    // The power of a point: X . S* = 0.5 (r^2 - |x - c|^2) for the dual sphere of unit weight.
    EXPECT_NEAR((X | S.getDual().withUnitWeight()).evaluate().get<blades::scalar>(), 0.5 * (r * r - (x - c).squaredNorm()), tol);

    // Projections, and they lie on the primitive.
    EXPECT_LT(maxAbsDiff(project(X, E).getEuclideanPoint(), Eigen::Vector3d(x - (n.dot(x) - delta) * n)), tol);
    EXPECT_LT(maxAbsDiff(project(X, L).getEuclideanPoint(), Eigen::Vector3d(a1 + d * d.dot(x - a1))), tol);
    EXPECT_LT(maxAbsDiff(project(X, S).getEuclideanPoint(), Eigen::Vector3d(c + r * (x - c).normalized())), tol);
    EXPECT_LT(maxCoefficient(project(X, E) ^ E), tol);
    EXPECT_LT(maxCoefficient(project(X, L) ^ L), tol);
    EXPECT_LT(maxCoefficient(project(X, S) ^ S), tol);

    // Reflections in E: points mirrored, the reflected line through the mirrored points, spheres keep their radius.
    const auto mirror = [&](const Eigen::Vector3d &y) -> Eigen::Vector3d { return y - 2.0 * (n.dot(y) - delta) * n; };
    EXPECT_LT(maxAbsDiff(reflect(E, X).getEuclideanPoint(), mirror(x)), tol);
    EXPECT_LT(maxCoefficient(reflect(E, L) - Line<double>(Point<double>(mirror(a1)), Point<double>(mirror(a2)))), tol);
    EXPECT_LT(maxAbsDiff(reflect(E, L).getDirection(), Eigen::Vector3d(d - 2.0 * n.dot(d) * n)), tol);
    EXPECT_LT(maxAbsDiff(reflect(E, S).getCenter(), mirror(c)), tol);
    EXPECT_NEAR(reflect(E, S).getRadius(), r, tol);

    // Line and plane; a parallel line does not meet the plane.
    const auto LE = intersect(L, E);
    ASSERT_TRUE(LE.has_value());
    EXPECT_LT(maxAbsDiff(LE->getEuclideanPoint(), Eigen::Vector3d(a1 + d * (delta - n.dot(a1)) / n.dot(d))), tol);
    EXPECT_FALSE(intersect(Line<double>(Point<double>(a1), Point<double>(Eigen::Vector3d(a1 + (x2 - x1)))), E).has_value());
    // Two planes: a line along n1 x n2 through ((d1 - d2 k) n1 + (d2 - d1 k) n2) / (1 - k^2), k = n1.n2.
    const Eigen::Vector3d n2 = Eigen::Vector3d(-0.3, 1.0, 0.2).normalized();
    const double delta2 = -0.4, k = n.dot(n2);
    const auto EE = intersect(E, Plane<double>::fromNormalAndDistance(n2, delta2));
    ASSERT_TRUE(EE.has_value());
    const Eigen::Vector3d axis = n.cross(n2).normalized();
    EXPECT_LT(std::min(maxAbsDiff(EE->getDirection(), axis), maxAbsDiff(EE->getDirection(), Eigen::Vector3d(-axis))), tol);
    EXPECT_LT(maxAbsDiff(EE->getClosestPointToOrigin(), Eigen::Vector3d(((delta - delta2 * k) * n + (delta2 - delta * k) * n2) / (1.0 - k * k))), tol);
    EXPECT_FALSE(intersect(E, Plane<double>::fromNormalAndDistance(n, delta + 1.0)).has_value());
    // Two spheres: the circle at a = (D^2 + r1^2 - r2^2) / (2 D) from c1 along c2 - c1, of radius sqrt(r1^2 - a^2).
    const Eigen::Vector3d c2(1.5, 0.0, 2.5);
    const double r2 = 1.2;
    const auto SS = intersect(S, Sphere<double>(Point<double>(c2), r2));
    ASSERT_TRUE(SS.has_value());
    const double D = (c2 - c).norm(), along = (D * D + r * r - r2 * r2) / (2.0 * D);
    const Eigen::Vector3d towards = (c2 - c) / D, expected_centre = c + along * towards;
    const double expected_radius = std::sqrt(r * r - along * along);
    EXPECT_LT(maxAbsDiff(SS->getCenter(), expected_centre), tol);
    EXPECT_NEAR(SS->getRadius(), expected_radius, tol);
    const Eigen::Vector3d circle_normal = SS->getPlane().getNormal();
    EXPECT_LT(std::min(maxAbsDiff(circle_normal, towards), maxAbsDiff(circle_normal, Eigen::Vector3d(-towards))), tol);
    EXPECT_LT(maxCoefficient(Point<double>(Eigen::Vector3d(expected_centre + expected_radius * towards.unitOrthogonal())) ^ *SS), tol);
    EXPECT_FALSE(intersect(S, Sphere<double>(Point<double>(Eigen::Vector3d(c + Eigen::Vector3d(5.0, 0.0, 0.0))), 1.0)).has_value());
    // Line and sphere: the roots of t^2 + 2 t e.(b - c) + |b - c|^2 - r^2 = 0, points on both.
    const Eigen::Vector3d b = c + Eigen::Vector3d(0.3, 0.2, 0.0), e = Eigen::Vector3d(1.0, 0.5, -0.2).normalized();
    const Line<double> through(Point<double>(b), Point<double>(Eigen::Vector3d(b + e)));
    const auto LS = intersect(through, S);
    ASSERT_TRUE(LS.has_value());
    const double half = e.dot(b - c), root = std::sqrt(half * half - ((b - c).squaredNorm() - r * r));
    const Eigen::Vector3d t1 = b + (-half - root) * e, t2 = b + (-half + root) * e;
    const auto [Q1, Q2] = LS->getPoints();
    const Eigen::Vector3d q1 = Q1.getEuclideanPoint(), q2 = Q2.getEuclideanPoint();
    EXPECT_LT(std::min(std::max(maxAbsDiff(q1, t1), maxAbsDiff(q2, t2)), std::max(maxAbsDiff(q1, t2), maxAbsDiff(q2, t1))), tol);
    EXPECT_LT(std::max({ maxCoefficient(Q1 ^ through), maxCoefficient(Q2 ^ through), maxCoefficient(Q1 ^ S), maxCoefficient(Q2 ^ S) }), tol);
    EXPECT_FALSE(intersect(Line<double>(Point<double>(Eigen::Vector3d(c + Eigen::Vector3d(0.0, 0.0, 3.0))),
                                        Point<double>(Eigen::Vector3d(c + Eigen::Vector3d(1.0, 0.0, 3.0)))),
                           S)
                   .has_value());

    // Distances: point-point, signed point-plane n.x - delta, point-line |(x - a1) x d|, signed point-sphere |x - c| - r.
    const Eigen::Vector3d y(-0.5, 1.5, 0.0);
    EXPECT_NEAR(distance(X, Point<double>(y)), (x - y).norm(), tol);
    EXPECT_NEAR(distance(X, E), n.dot(x) - delta, tol);
    EXPECT_NEAR(distance(X, L), (x - a1).cross(d).norm(), tol);
    EXPECT_NEAR(distance(X, S), (x - c).norm() - r, tol);
}

TEST(VersorClosedForms, RotorAndTranslatorExpLog)
{
    const Eigen::Vector3d n = Eigen::Vector3d(1.0, 2.0, -0.5).normalized();
    const auto generator = [&](double angle) { return Rotor<double>::Generator(angle * n.z(), -angle * n.y(), angle * n.x()); };
    const double theta = 1.2;
    const Rotor<double> R = Rotor<double>::exp(generator(theta));
    EXPECT_LT(maxAbsDiff(R.vector(), rotorClosedForm(n, theta)), tol);
    EXPECT_LT(maxAbsDiff(R.toRotationMatrix(), Eigen::AngleAxisd(theta, n).toRotationMatrix()), tol);
    EXPECT_NEAR((R * R.reverse()).evaluate().get<blades::scalar>(), 1.0, tol);
    EXPECT_LT(maxAbsDiff(Rotor<double>::fromAxisAngle(n, theta).vector(), rotorClosedForm(n, theta)), tol);
    EXPECT_LT(maxAbsDiff(Rotor<double>(Eigen::Quaterniond(Eigen::AngleAxisd(theta, n))).vector(), rotorClosedForm(n, theta)), tol);
    EXPECT_LT(maxAbsDiff(Rotor<double>(Rotor<double>::Generator(1.0, 0.0, 0.0), 0.8).toRotationMatrix(),
                         Eigen::AngleAxisd(0.8, Eigen::Vector3d::UnitZ()).toRotationMatrix()),
              tol);  // Rotor({1, 0, 0}, a) turns by +a about +z
    EXPECT_LT(maxAbsDiff(R.log().vector(), generator(theta).vector()), tol);
    EXPECT_NEAR(R.angle(), theta, tol);
    // A turn by 4 rad: the logarithm is the turn by 4 - 2 pi, the same rotation.
    const Rotor<double> big = Rotor<double>::exp(generator(4.0));
    EXPECT_LT(maxAbsDiff(big.log().vector(), generator(4.0 - 2.0 * std::numbers::pi).vector()), tol);
    EXPECT_LT(maxAbsDiff(Rotor<double>::exp(big.log()).toRotationMatrix(), Eigen::AngleAxisd(4.0, n).toRotationMatrix()), tol);
    // A tiny turn (the series branches of exp and log).
    const double tiny = 1e-5;
    EXPECT_LT(maxAbsDiff(Rotor<double>::exp(generator(tiny)).vector(), rotorClosedForm(n, tiny)), tol);
    EXPECT_LT(maxAbsDiff(Rotor<double>::exp(generator(tiny)).log().vector(), generator(tiny).vector()) / tiny, tol);

    // T = exp(t) = 1 - 0.5 t ei; log(T) = t; T moves the origin to t.
    const Eigen::Vector3d t(0.3, -1.2, 2.0);
    const Translator<double> T = Translator<double>::exp(Translator<double>::Generator(t.x(), t.y(), t.z()));
    EXPECT_LT(maxAbsDiff(T.vector(), Eigen::Vector4d(1.0, -0.5 * t.x(), -0.5 * t.y(), -0.5 * t.z())), tol);
    EXPECT_LT(maxAbsDiff(T.log().vector(), t), tol);
    EXPECT_LT(maxAbsDiff(T.getTranslation(), t), tol);
    EXPECT_LT(maxAbsDiff(T.apply(Point<double>()).getEuclideanPoint(), t), tol);

    // The dilator exp(l) = cosh(l / 2) + sinh(l / 2) e0i scales by e^l.
    const double l = std::log(2.5);
    const Dilator<double> dilator = Dilator<double>::exp(l);
    EXPECT_LT(maxAbsDiff(dilator.vector(), Eigen::Vector2d(std::cosh(0.5 * l), std::sinh(0.5 * l))), tol);
    EXPECT_NEAR(dilator.log(), l, tol);
    EXPECT_NEAR(dilator.getScale(), 2.5, tol);
}

TEST(VersorClosedForms, MotorExpLogAgainstTheMatrixExponential)
{
    const Motor<double>::Generator g(0.4, -0.7, 0.9, 0.5, -1.0, 1.5);
    const Motor<double> M = Motor<double>::exp(g);
    EXPECT_LT(maxAbsDiff(M.toTransformationMatrix(), Eigen::Matrix4d(twistMatrix(g).exp())), tol);
    EXPECT_LT(maxAbsDiff((M * M.reverse()).evaluate().vector(), Eigen::Matrix<double, 8, 1>::Unit(0)), tol);
    EXPECT_LT(maxAbsDiff(M.log().vector(), g.vector()), tol);
    EXPECT_LT(maxAbsDiff(Motor<double>::exp(M.log()).vector(), M.vector()), tol);
    // log(M) against Eigen's matrix logarithm of the 4x4 transform.
    const Eigen::Matrix4d xi = M.toTransformationMatrix().log();
    EXPECT_LT(maxAbsDiff(M.log().vector(), ScrewLayout<double>::coefficients(Eigen::Vector3d(xi(2, 1), xi(0, 2), xi(1, 0)), Eigen::Vector3d(xi.block<3, 1>(0, 3)))),
              tol);
    // Pure rotation and translation generators give the rotor and the translator.
    const Eigen::Vector3d t(0.3, -1.2, 2.0);
    Eigen::Matrix<double, 8, 1> rotation = Eigen::Matrix<double, 8, 1>::Zero(), translation = Eigen::Matrix<double, 8, 1>::Zero();
    rotation.head<4>() = rotorClosedForm(Eigen::Vector3d::UnitZ(), 0.8);
    translation(0) = 1.0;
    translation.segment<3>(4) = -0.5 * t;
    EXPECT_LT(maxAbsDiff(Motor<double>::exp(Motor<double>::Generator(0.8, 0.0, 0.0, 0.0, 0.0, 0.0)).vector(), rotation), tol);
    EXPECT_LT(maxAbsDiff(Motor<double>::exp(Motor<double>::Generator(0.0, 0.0, 0.0, t.x(), t.y(), t.z())).vector(), translation), tol);
    // Motor(T, R) rotates, then translates; exp(log) of it against Eigen.
    const Eigen::Vector3d n = Eigen::Vector3d(1.0, 2.0, -0.5).normalized();
    const Motor<double> TR(Translator<double>(t), Rotor<double>::fromAxisAngle(n, 1.2));
    Eigen::Isometry3d expected = Eigen::Isometry3d::Identity();
    expected.translate(t);
    expected.rotate(Eigen::AngleAxisd(1.2, n));
    EXPECT_LT(maxAbsDiff(TR.toTransformationMatrix(), expected.matrix()), tol);
    EXPECT_LT(maxAbsDiff(Eigen::Matrix4d(twistMatrix(TR.log()).exp()), expected.matrix()), tol);
    // Near a half turn.
    const Motor<double>::Generator near_pi(3.1 * n.z(), -3.1 * n.y(), 3.1 * n.x(), 0.2, 0.4, -0.3);
    EXPECT_LT(maxAbsDiff(Motor<double>::exp(near_pi).toTransformationMatrix(), Eigen::Matrix4d(twistMatrix(near_pi).exp())), tol);
    EXPECT_LT(maxAbsDiff(Motor<double>::exp(near_pi).log().vector(), near_pi.vector()), tol);
    // exp(0.5 log M) squared is M, rotates by half the angle, and is the exponential of half the twist;
    // exp(s log M) is Eigen's exponential of s times the twist.
    const Motor<double> H = Motor<double>::exp(Motor<double>::Generator(0.5 * M.log()));
    const Motor<double> HH = H * H;
    EXPECT_LT(maxAbsDiff(HH.vector(), M.vector()), tol);
    EXPECT_LT(maxAbsDiff(H.toTransformationMatrix(), Eigen::Matrix4d((0.5 * twistMatrix(g)).exp())), tol);
    EXPECT_NEAR(H.getRotor().angle(), 0.5 * M.getRotor().angle(), tol);
    for (const double s : { 0.0, 0.25, 0.75, 1.0 })
    {
        const Motor<double> Ms = Motor<double>::exp(Motor<double>::Generator(s * M.log()));
        EXPECT_LT(maxAbsDiff(Ms.toTransformationMatrix(), Eigen::Matrix4d((s * twistMatrix(g)).exp())), tol) << "s = " << s;
    }
}

namespace
{
    using Map = std::function<Eigen::Vector3d(const Eigen::Vector3d &)>;

    /// A versor moving the primitives through x1, x2, x3 (and the sphere (c, r)) against the primitives through
    /// the points moved by the Euclidean map f. The weight of a result is scale^k for a primitive of k points
    /// (1 for rigid motions; a dilator by s gives a point of weight 1 / s, a line of 1 / s, and so on).
    template <class V>
    void expectMovesLike(const V &versor, const Map &f, double s = 1.0)
    {
        const Eigen::Vector3d x1(1.0, 0.5, -0.2), x2(-0.4, 2.0, 0.3), x3(0.7, -1.0, 1.1), c(0.5, -1.0, 2.0);
        const double r = 1.5;
        const Point<double> P1(x1), P2(x2), P3(x3);
        const auto at = [&](const Eigen::Vector3d &x) { return Point<double>(f(x)); };

        const Point<double> P = versor.apply(P1);
        EXPECT_LT(maxAbsDiff(P.getEuclideanPoint(), f(x1)), tol);
        EXPECT_NEAR(P.weight(), 1.0 / s, tol);
        EXPECT_NEAR((P | P).evaluate().template get<blades::scalar>(), 0.0, tol);
        const Line<double> L = versor.apply(Line<double>(P1, P2));
        EXPECT_LT(maxCoefficient(s * L - Line<double>(at(x1), at(x2))), tol);
        EXPECT_LT(maxAbsDiff(L.getMoment(), Eigen::Vector3d(f(x1).cross(Eigen::Vector3d(f(x2) - f(x1)).normalized()))), tol);
        const Circle<double> C = versor.apply(Circle<double>(P1, P2, P3));
        EXPECT_LT(maxCoefficient(s * s * s * C - Circle<double>(at(x1), at(x2), at(x3))), tol);
        EXPECT_NEAR(C.getRadius(), s * Circle<double>(P1, P2, P3).getRadius(), tol);
        const Plane<double> E = versor.apply(Plane<double>(P1, P2, P3));
        EXPECT_LT(maxCoefficient(s * s * E - Plane<double>(at(x1), at(x2), at(x3))), tol);
        EXPECT_LT(maxAbsDiff(E.getNormal(), Eigen::Vector3d((f(x1 + Plane<double>(P1, P2, P3).getNormal()) - f(x1)) / s)), tol);
        EXPECT_NEAR(E.getDistance(), E.getNormal().dot(f(x1)), tol);
        const Sphere<double> S = versor.apply(Sphere<double>(Point<double>(c), r));
        EXPECT_LT(maxAbsDiff(S.getCenter(), f(c)), tol);
        EXPECT_NEAR(S.getRadius(), s * r, tol);
        if (s == 1.0)
        {
            EXPECT_LT(maxCoefficient(S - Sphere<double>(Point<double>(f(c)), r)), tol);
        }
    }
}  // namespace

TEST(VersorClosedForms, VersorsMovePrimitivesLikeTheirEuclideanMaps)
{
    const Eigen::Vector3d n = Eigen::Vector3d(0.3, -1.0, 0.8).normalized(), t(1.0, -0.5, 2.0);
    const double theta = 0.9;
    const Eigen::Matrix3d rotation = Eigen::AngleAxisd(theta, n).toRotationMatrix();
    const Rotor<double> R = Rotor<double>::fromAxisAngle(n, theta);
    EXPECT_LT(maxAbsDiff(R.toRotationMatrix(), rotation), tol);
    expectMovesLike(R, [&](const Eigen::Vector3d &x) -> Eigen::Vector3d { return rotation * x; });
    const Translator<double> T(t);
    expectMovesLike(T, [&](const Eigen::Vector3d &x) -> Eigen::Vector3d { return x + t; });
    Eigen::Isometry3d iso = Eigen::Isometry3d::Identity();
    iso.translate(t);
    iso.rotate(Eigen::AngleAxisd(theta, n));
    const Motor<double> M(T, R);
    EXPECT_LT(maxAbsDiff(M.toIsometry().matrix(), iso.matrix()), tol);
    expectMovesLike(M, [&](const Eigen::Vector3d &x) -> Eigen::Vector3d { return iso * x; });
    expectMovesLike(Dilator<double>(2.0), [](const Eigen::Vector3d &x) -> Eigen::Vector3d { return 2.0 * x; }, 2.0);

    // Directions: rotated like vectors, unchanged by translations.
    const DirectionVector<double> v(0.2, 1.0, -0.7);
    EXPECT_LT(maxAbsDiff(R.apply(v).toEigen(), Eigen::Vector3d(rotation * v.toEigen())), tol);
    EXPECT_LT(maxAbsDiff(T.apply(v).toEigen(), v.toEigen()), tol);
    // Motor::apply's closed form for points equals the sandwich M P ~M.
    const Point<double> P(1.0, 0.5, -0.2);
    EXPECT_LT(maxCoefficient(M.apply(P) - Point<double>(selectBlades<Point<double>::blade_mask>(sandwich(M, P)))), tol);
    // Composition is the product of the isometries; ~M undoes M.
    Eigen::Isometry3d second = Eigen::Isometry3d::Identity();
    second.translate(Eigen::Vector3d(-0.3, 0.8, 0.1));
    second.rotate(Eigen::AngleAxisd(-1.4, Eigen::Vector3d(1.0, 1.0, 0.0).normalized()));
    const Motor<double> M21 = Motor<double>(second) * M;
    EXPECT_LT(maxAbsDiff(M21.apply(P).getEuclideanPoint(), Eigen::Vector3d(second * iso * P.getEuclideanPoint())), tol);
    EXPECT_LT(maxAbsDiff(M21.toIsometry().matrix(), (second * iso).matrix()), tol);
    EXPECT_LT(maxAbsDiff(M.inverse().apply(M.apply(P)).getEuclideanPoint(), P.getEuclideanPoint()), tol);
}
