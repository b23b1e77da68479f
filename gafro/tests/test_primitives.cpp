// Primitives and incidence against Euclidean closed forms, over float, double and AutoDiffScalar.
#include "test_support.hpp"

using namespace gafro;
using namespace gafro::test;

template <class T>
class Primitives : public ::testing::Test
{};
TYPED_TEST_SUITE(Primitives, ScalarTypes);

namespace
{
    /// Circumcentre of three points (closed form from the perpendicular-bisector equations).
    Eigen::Vector3d circumcenter(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Eigen::Vector3d &c)
    {
        const Eigen::Vector3d ab = b - a, ac = c - a, n = ab.cross(ac);
        return a + (ac.squaredNorm() * n.cross(ab) + ab.squaredNorm() * ac.cross(n)) / (2 * n.squaredNorm());
    }

    /// Centre of the sphere through four points: solves 2 (xk - x0) . c = |xk|^2 - |x0|^2.
    Eigen::Vector3d circumsphereCenter(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Eigen::Vector3d &c, const Eigen::Vector3d &d)
    {
        Eigen::Matrix3d m;
        m.row(0) = 2 * (b - a);
        m.row(1) = 2 * (c - a);
        m.row(2) = 2 * (d - a);
        const Eigen::Vector3d rhs(b.squaredNorm() - a.squaredNorm(), c.squaredNorm() - a.squaredNorm(), d.squaredNorm() - a.squaredNorm());
        return m.fullPivLu().solve(rhs);
    }

    template <class T, class X>
    double maxAbs(const X &x)
    {
        double m = 0;
        for (int k = 0; k < x.size; ++k)
        {
            m = std::max(m, std::abs(value(x.vector()(k))));
        }
        return m;
    }
}  // namespace

TYPED_TEST(Primitives, PointsAreNullAndTheInnerProductIsTheDistance)
{
    using T = TypeParam;
    Random random(21);
    for (int k = 0; k < samples; ++k)
    {
        const Eigen::Vector3d a = random.vector(), b = random.vector();
        const Point<T> p(cast<T>(a)), q(cast<T>(b));
        ASSERT_NEAR(value((p * p).template value<blades::scalar>()), 0.0, tolerance<T>() * 10);
        ASSERT_NEAR(value((p | q).template value<blades::scalar>()), -0.5 * (a - b).squaredNorm(), tolerance<T>() * 10);
        ASSERT_NEAR(value(distance(p, q)), (a - b).norm(), tolerance<T>() * 10);
        ASSERT_LT((values<T, 3, 1>(Point<T>(p * T(3)).getEuclideanPoint()) - a).norm(), tolerance<T>() * 10);
    }
}

TYPED_TEST(Primitives, AccessorsMatchClosedForms)
{
    using T = TypeParam;
    Random random(22);
    const double tol = std::is_same_v<T, float> ? 5e-2 : 1e-7;  // float: ill-conditioned random constructions
    int checked = 0;
    for (int k = 0; k < samples; ++k)
    {
        const Eigen::Vector3d a = random.vector(), b = random.vector(), c = random.vector(), d = random.vector();
        const Eigen::Vector3d n = (b - a).cross(c - a);
        const double volume = std::abs((b - a).dot((c - a).cross(d - a)));
        if ((b - a).norm() < 0.3 || n.norm() < 0.3 || volume < 0.3)
        {
            continue;  // well-conditioned samples only; degenerate input has its own test
        }
        ++checked;
        const Point<T> pa(cast<T>(a)), pb(cast<T>(b)), pc(cast<T>(c)), pd(cast<T>(d));

        const auto [p1, p2] = PointPair<T>(pa, pb).getPoints();
        ASSERT_LT((values<T, 3, 1>(p1.getEuclideanPoint()) - a).norm(), tol);
        ASSERT_LT((values<T, 3, 1>(p2.getEuclideanPoint()) - b).norm(), tol);
        ASSERT_NEAR(value(PointPair<T>(pa, pb).getRadius()), 0.5 * (a - b).norm(), tol);
        ASSERT_LT((values<T, 3, 1>(PointPair<T>(pa, pb).getCenter()) - 0.5 * (a + b)).norm(), tol);

        const Line<T> line(pa, pb);
        ASSERT_LT((values<T, 3, 1>(line.getDirection()) - (b - a).normalized()).norm(), tol);
        ASSERT_LT((values<T, 3, 1>(line.getMoment()) - a.cross((b - a).normalized())).norm(), tol);

        const Plane<T> plane(pa, pb, pc);
        ASSERT_LT((values<T, 3, 1>(plane.getNormal()) - n.normalized()).norm(), tol);
        ASSERT_NEAR(value(plane.getDistance()), n.normalized().dot(a), tol);

        const Circle<T> circle(pa, pb, pc);
        const Eigen::Vector3d cc = circumcenter(a, b, c);
        ASSERT_LT((values<T, 3, 1>(circle.getCenter()) - cc).norm(), tol * (1 + cc.norm()));
        ASSERT_NEAR(value(circle.getRadius()), (cc - a).norm(), tol * (1 + cc.norm()));
        ASSERT_LT((values<T, 3, 1>(circle.getPlane().getNormal()) - n.normalized()).norm(), tol);

        // A sphere through four random points is equidistant from them.
        const Sphere<T> sphere(pa, pb, pc, pd);
        const Eigen::Vector3d sc = circumsphereCenter(a, b, c, d);
        const Eigen::Vector3d center = values<T, 3, 1>(sphere.getCenter());
        const double r = value(sphere.getRadius());
        const double scale = 1 + sc.norm();
        ASSERT_LT((center - sc).norm(), tol * scale);
        for (const Eigen::Vector3d &x : { a, b, c, d })
        {
            ASSERT_NEAR((center - x).norm(), r, tol * scale);
        }
        const Sphere<T> from_centre(Point<T>(cast<T>(sc)), T((sc - a).norm()));
        ASSERT_NEAR(value(from_centre.getRadius()), (sc - a).norm(), tol * scale);
    }
    EXPECT_GT(checked, samples / 4);
}

TYPED_TEST(Primitives, PointsOnAPrimitiveHaveAZeroOuterProduct)
{
    using T = TypeParam;
    Random random(23);
    const double tol = std::is_same_v<T, float> ? 1e-3 : 1e-9;
    for (int k = 0; k < samples; ++k)
    {
        const Eigen::Vector3d a = random.vector(), b = random.vector(), c = random.vector(), d = random.vector();
        const Point<T> pa(cast<T>(a)), pb(cast<T>(b)), pc(cast<T>(c)), pd(cast<T>(d));
        const double s = random.uniform(-2, 2), t = random.uniform(-2, 2);
        const Point<T> on_line(cast<T>(Eigen::Vector3d(a + s * (b - a))));
        const Point<T> on_plane(cast<T>(Eigen::Vector3d(a + s * (b - a) + t * (c - a))));
        const Line<T> line(pa, pb);
        const Plane<T> plane(pa, pb, pc);
        const Sphere<T> sphere(Point<T>(cast<T>(a)), T(1.5));
        const Point<T> on_sphere(cast<T>(Eigen::Vector3d(a + 1.5 * random.unit())));
        const Circle<T> circle(pa, pb, pc);
        const double scale = 1 + a.squaredNorm() + b.squaredNorm() + c.squaredNorm();
        ASSERT_LT(maxAbs<T>((on_line ^ line).evaluate()), tol * scale * scale);
        ASSERT_LT(maxAbs<T>((on_plane ^ plane).evaluate()), tol * scale * scale);
        ASSERT_LT(maxAbs<T>((on_sphere ^ sphere).evaluate()), tol * scale * scale);
        ASSERT_LT(maxAbs<T>((pc ^ circle).evaluate()), tol * scale * scale);
        // And off it they do not vanish.
        const Point<T> off(cast<T>(Eigen::Vector3d(a + 1.5 * random.unit() * 1.2)));
        ASSERT_GT(maxAbs<T>((off ^ sphere).evaluate()), 1e-3);
        (void)pd;
    }
}

TYPED_TEST(Primitives, DegenerateInputThrowsInsteadOfReturningNaN)
{
    using T = TypeParam;
    const Point<T> a(T(1), T(2), T(3)), b(T(2), T(3), T(4)), c(T(3), T(4), T(5)), d(T(1), T(0), T(0));
    EXPECT_THROW((void)PointPair<T>(a, a).getPoints(), std::domain_error);
    EXPECT_THROW((void)Line<T>(a, a).getDirection(), std::domain_error);
    EXPECT_THROW((void)Plane<T>(a, b, c).getNormal(), std::domain_error);   // collinear
    EXPECT_THROW((void)Circle<T>(a, b, c).getCenter(), std::domain_error);  // collinear: a line
    const Point<T> e(T(0), T(0), T(0)), f(T(1), T(0), T(0)), g(T(0), T(1), T(0)), h(T(1), T(1), T(0));
    EXPECT_THROW((void)Sphere<T>(e, f, g, h).getCenter(), std::domain_error);  // coplanar: a plane
    EXPECT_THROW((void)Sphere<T>(e, f, g, h).getRadius(), std::domain_error);
    EXPECT_THROW((void)Point<T>(Point<T>() * T(0)).getEuclideanPoint(), std::domain_error);
    EXPECT_THROW((void)a.inverse(), std::domain_error);  // a point is null
    (void)d;
}

TYPED_TEST(Primitives, IntersectionsProjectionsReflectionsAndDistances)
{
    using T = TypeParam;
    Random random(24);
    const double tol = std::is_same_v<T, float> ? 2e-2 : 1e-8;
    int plane_pairs = 0, line_plane_pairs = 0;
    for (int k = 0; k < 2000; ++k)
    {
        const Eigen::Vector3d n = random.unit(), m = random.unit();
        const double dn = random.uniform(-1, 1), dm = random.uniform(-1, 1);
        if (std::abs(n.dot(m)) > 0.9)
        {
            continue;  // nearly parallel planes; counted below
        }
        ++plane_pairs;
        const Plane<T> pn = Plane<T>::fromNormalAndDistance(cast<T>(n), T(dn));
        const Plane<T> pm = Plane<T>::fromNormalAndDistance(cast<T>(m), T(dm));
        ASSERT_LT((values<T, 3, 1>(pn.getNormal()) - n).norm(), tol);
        ASSERT_NEAR(value(pn.getDistance()), dn, tol);

        // Line and plane.
        const Eigen::Vector3d a = random.vector(), dir = random.unit();
        if (std::abs(dir.dot(n)) < 0.2)
        {
            continue;  // a line nearly parallel to the plane; counted below
        }
        ++line_plane_pairs;
        const Line<T> line(Point<T>(cast<T>(a)), Point<T>(cast<T>(Eigen::Vector3d(a + dir))));
        const auto hit = intersect(line, pn);
        ASSERT_TRUE(hit.has_value());
        const Eigen::Vector3d expected = a + dir * (dn - n.dot(a)) / n.dot(dir);
        ASSERT_LT((values<T, 3, 1>(hit->getEuclideanPoint()) - expected).norm(), tol * (1 + expected.norm()));

        // Plane and plane: a line in both.
        const auto both = intersect(pn, pm);
        ASSERT_TRUE(both.has_value());
        const Eigen::Vector3d on = values<T, 3, 1>(both->getClosestPointToOrigin());
        ASSERT_NEAR(n.dot(on), dn, tol * 10);
        ASSERT_NEAR(m.dot(on), dm, tol * 10);
        const Eigen::Vector3d line_direction = values<T, 3, 1>(both->getDirection());
        ASSERT_LT(line_direction.cross(n.cross(m).normalized()).norm(), tol * 10);

        // Projection, reflection and distance with respect to the plane.
        const Eigen::Vector3d x = random.vector();
        const Point<T> px(cast<T>(x));
        const double signed_distance = n.dot(x) - dn;
        ASSERT_NEAR(value(distance(px, pn)), signed_distance, tol);
        ASSERT_LT((values<T, 3, 1>(project(px, pn).getEuclideanPoint()) - (x - signed_distance * n)).norm(), tol * 10);
        ASSERT_LT((values<T, 3, 1>(reflect(pn, px).getEuclideanPoint()) - (x - 2 * signed_distance * n)).norm(), tol * 10);

        // Point and line.
        const Eigen::Vector3d foot = a + dir * dir.dot(x - a);
        ASSERT_LT((values<T, 3, 1>(project(px, line).getEuclideanPoint()) - foot).norm(), tol * 10);
        ASSERT_NEAR(value(distance(px, line)), (x - foot).norm(), tol * 10);

        // Line and sphere, sphere and sphere, point and sphere.
        const double r = 1.0 + random.uniform(0, 1);
        const Sphere<T> sphere(Point<T>(cast<T>(a)), T(r));
        const auto pair = intersect(line, sphere);  // the line passes through the centre
        ASSERT_TRUE(pair.has_value());
        const auto [q1, q2] = pair->getPoints();
        ASSERT_NEAR((values<T, 3, 1>(q1.getEuclideanPoint()) - a).norm(), r, tol * 10);
        ASSERT_NEAR((values<T, 3, 1>(q2.getEuclideanPoint()) - a).norm(), r, tol * 10);
        const Line<T> far_line(Point<T>(cast<T>(Eigen::Vector3d(a + 3 * r * n.cross(dir).normalized()))),
                               Point<T>(cast<T>(Eigen::Vector3d(a + 3 * r * n.cross(dir).normalized() + dir))));
        ASSERT_FALSE(intersect(far_line, sphere).has_value());

        const double gap = random.uniform(0.2, 1.5) * r;
        const Sphere<T> other(Point<T>(cast<T>(Eigen::Vector3d(a + gap * n))), T(r));
        const auto circle = intersect(sphere, other);
        ASSERT_TRUE(circle.has_value());
        ASSERT_NEAR(value(circle->getRadius()), std::sqrt(r * r - 0.25 * gap * gap), tol * 10);
        ASSERT_LT((values<T, 3, 1>(circle->getCenter()) - (a + 0.5 * gap * n)).norm(), tol * 10);
        const Sphere<T> apart(Point<T>(cast<T>(Eigen::Vector3d(a + 3 * r * n))), T(r));
        ASSERT_FALSE(intersect(sphere, apart).has_value());

        ASSERT_NEAR(value(distance(px, sphere)), (x - a).norm() - r, tol * 10);
        const Eigen::Vector3d nearest = a + r * (x - a).normalized();
        ASSERT_LT((values<T, 3, 1>(project(px, sphere).getEuclideanPoint()) - nearest).norm(), tol * 10);
    }
    // Parallel flats do not meet.
    const Plane<T> p0 = Plane<T>::fromNormalAndDistance(Eigen::Matrix<T, 3, 1>(T(0), T(0), T(1)), T(0));
    const Plane<T> p1 = Plane<T>::fromNormalAndDistance(Eigen::Matrix<T, 3, 1>(T(0), T(0), T(1)), T(1));
    EXPECT_FALSE(intersect(p0, p1).has_value());
    const Line<T> parallel(Point<T>(T(0), T(0), T(2)), Point<T>(T(1), T(0), T(2)));
    EXPECT_FALSE(intersect(parallel, p0).has_value());
    // The skipped samples are the few near-parallel ones: most samples are checked.
    EXPECT_GT(plane_pairs, 1500);
    EXPECT_GT(line_plane_pairs, 1000);
}

TEST(PrimitivesFarFromTheOrigin, AccessorsAndIntersectionsWorkTenThousandUnitsAway)
{
    // Weights are compared with the blades that do not grow with the distance from the origin, so far
    // primitives are not mistaken for degenerate ones.
    const Eigen::Vector3d o(1.2e4, -0.8e4, 0.5e4);
    const Point<double> a(o), b(Eigen::Vector3d(o + Eigen::Vector3d(1, 0, 0))), c(Eigen::Vector3d(o + Eigen::Vector3d(0, 1, 0)));
    EXPECT_NEAR(distance(a, b), 1.0, 1e-6);
    EXPECT_LT((Circle<double>(a, b, c).getCenter() - (o + Eigen::Vector3d(0.5, 0.5, 0))).norm(), 1e-4);
    EXPECT_LT((Sphere<double>(a, 1.0).getCenter() - o).norm(), 1e-6);
    EXPECT_NEAR(Sphere<double>(a, 1.0).getRadius(), 1.0, 1e-4);
    const Line<double> line(a, Point<double>(Eigen::Vector3d(o + Eigen::Vector3d(0, 0, 1))));
    const Plane<double> plane = Plane<double>::fromNormalAndDistance(Eigen::Vector3d::UnitZ(), o.z() + 2.0);
    const auto hit = intersect(line, plane);
    ASSERT_TRUE(hit.has_value());
    EXPECT_LT((hit->getEuclideanPoint() - (o + Eigen::Vector3d(0, 0, 2))).norm(), 1e-6);
    const auto both = intersect(plane, Plane<double>::fromNormalAndDistance(Eigen::Vector3d::UnitX(), o.x()));
    ASSERT_TRUE(both.has_value());
    EXPECT_NEAR(both->getClosestPointToOrigin().x(), o.x(), 1e-6);
    const auto circle = intersect(Sphere<double>(a, 1.0), Sphere<double>(b, 1.0));
    ASSERT_TRUE(circle.has_value());
    EXPECT_NEAR(circle->getRadius(), std::sqrt(0.75), 1e-4);
}
