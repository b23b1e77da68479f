// classify against primitives built by the brute-force reference algebra (reference_algebra.hpp) from random
// Euclidean data: it finds the kind and grade they were built as and the parameters they were built from, for any
// non-zero factor, near degeneracy, far from the origin and in float, and says why for what is no primitive.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "reference_algebra.hpp"
#include "test_support.hpp"

using namespace gafro;
using namespace gafro::test::reference;
using Eigen::Vector3d;

namespace
{
    /// The factors every primitive is built with: any non-zero multiple is the same primitive.
    constexpr std::array<double, 4> factors = { 1.0, -3.7, 0.02, -250.0 };

    Classification<double> classifyDense(const Dense &x)
    {
        return classify(fromDense(x));
    }

    Classification<float> classifyInFloat(const Dense &x)
    {
        return classify(MultivectorFromMask<float, 0xFFFFFFFFu>(x.cast<float>()));
    }

    template <class T>
    ::testing::AssertionResult is(const Classification<T> &c, MultivectorKind kind, int grade)
    {
        if (c.kind == kind && c.grades == std::vector<int>{ grade })
        {
            return ::testing::AssertionSuccess();
        }
        std::string grades;
        for (int g : c.grades)
        {
            grades += (grades.empty() ? "" : ", ") + std::to_string(g);
        }
        return ::testing::AssertionFailure() << "expected a " << kindName(kind) << " of grade " << grade << ", found a " << kindName(c.kind)
                                             << " of grades (" << grades << ")" << (c.reason.empty() ? std::string() : ": " + c.reason);
    }

    template <class D>
    ::testing::AssertionResult within(const Eigen::MatrixBase<D> &x, const Vector3d &expected, double tolerance)
    {
        const Vector3d found = x.template cast<double>();
        const double difference = (found - expected).norm();
        if (difference <= tolerance)
        {
            return ::testing::AssertionSuccess();
        }
        return ::testing::AssertionFailure() << "(" << found.transpose() << ") differs from (" << expected.transpose() << ") by " << difference
                                             << " > " << tolerance;
    }

    // ---- primitives in the reference algebra -------------------------------------------------------------

    Dense referenceEuclidean(const Vector3d &x)
    {
        Dense v = Dense::Zero();
        v(blades::e1) = x.x();
        v(blades::e2) = x.y();
        v(blades::e3) = x.z();
        return v;
    }

    Dense referencePair(const Vector3d &a, const Vector3d &b)
    {
        return referenceOuter(referencePoint(a), referencePoint(b));
    }

    Dense referenceLine(const Vector3d &a, const Vector3d &b)
    {
        return referenceOuter(referencePair(a, b), referenceBlade(blades::ei));
    }

    Dense referenceCircle(const std::array<Vector3d, 3> &p)
    {
        return referenceOuter(referencePair(p[0], p[1]), referencePoint(p[2]));
    }

    Dense referencePlane(const std::array<Vector3d, 3> &p)
    {
        return referenceOuter(referenceCircle(p), referenceBlade(blades::ei));
    }

    Dense referenceSphere(const std::array<Vector3d, 4> &p)
    {
        return referenceOuter(referenceCircle({ p[0], p[1], p[2] }), referencePoint(p[3]));
    }

    /// e0 + c + 0.5 (|c|^2 - r2) ei.
    Dense referenceDualSphere(const Vector3d &c, double r2)
    {
        Dense x = referencePoint(c);
        x(blades::ei) -= 0.5 * r2;
        return x;
    }

    /// n + d ei.
    Dense referenceDualPlane(const Vector3d &n, double d)
    {
        Dense x = referenceEuclidean(n);
        x(blades::ei) = d;
        return x;
    }

    /// X I with I = e0123i.
    Dense referenceUndual(const Dense &x)
    {
        return referenceGeometric(x, referenceBlade(blades::e0123i));
    }

    /// Two unit vectors u, v with (u, v, n) right-handed and orthonormal (n unit).
    std::pair<Vector3d, Vector3d> frame(const Vector3d &n)
    {
        const Vector3d u = n.unitOrthogonal();
        return { u, n.cross(u) };
    }

    /// Three points of the circle of centre c, unit normal n and radius r, counter-clockwise about n.
    std::array<Vector3d, 3> onCircle(const Vector3d &c, const Vector3d &n, double r)
    {
        const auto [u, v] = frame(n);
        std::array<Vector3d, 3> p;
        for (int k = 0; k < 3; ++k)
        {
            const double a = 0.4 + 2.1 * k;
            p[k] = c + r * (std::cos(a) * u + std::sin(a) * v);
        }
        return p;
    }

    /// Four points of the sphere of centre c and radius r: a regular tetrahedron in the frame of n.
    std::array<Vector3d, 4> onSphere(const Vector3d &c, double r, const Vector3d &n)
    {
        const auto [u, v] = frame(n);
        constexpr double corners[4][3] = { { 1, 1, 1 }, { 1, -1, -1 }, { -1, 1, -1 }, { -1, -1, 1 } };
        std::array<Vector3d, 4> p;
        for (int k = 0; k < 4; ++k)
        {
            p[k] = c + (r / std::sqrt(3.0)) * (corners[k][0] * u + corners[k][1] * v + corners[k][2] * n);
        }
        return p;
    }

    /// Three points spanning the plane n . x = d (n unit), with (x2 - x1) x (x3 - x1) along +n.
    std::array<Vector3d, 3> onPlane(const Vector3d &n, double d, const Vector3d &offset)
    {
        const auto [u, v] = frame(n);
        const Vector3d o = d * n + offset - offset.dot(n) * n;
        return { Vector3d(o + u), Vector3d(o + v), Vector3d(o - u - v) };
    }
}  // namespace

TEST(Classification, PrimitivesBuiltFromRandomDataComeBackWithTheirParameters)
{
    gafro::test::Random random(1);
    const double tolerance = 1e-9;
    for (int trial = 0; trial < 200; ++trial)
    {
        const double w = factors[trial % factors.size()];
        const double sign = w > 0 ? 1.0 : -1.0;
        SCOPED_TRACE("trial " + std::to_string(trial) + ", factor " + std::to_string(w));

        const Vector3d x = random.vector();
        Classification<double> c = classifyDense(w * referencePoint(x));
        EXPECT_TRUE(is(c, MultivectorKind::point, 1));
        EXPECT_TRUE(within(c.position, x, tolerance));
        EXPECT_TRUE(c.reason.empty());

        // A negative factor swaps the points of a pair and turns lines, circles and planes around.
        const Vector3d a = random.vector();
        Vector3d b = random.vector();
        while ((b - a).norm() < 0.3)
        {
            b = random.vector();
        }
        c = classifyDense(w * referencePair(a, b));
        EXPECT_TRUE(is(c, MultivectorKind::point_pair, 2));
        EXPECT_TRUE(within(c.first, sign > 0 ? a : b, tolerance));
        EXPECT_TRUE(within(c.second, sign > 0 ? b : a, tolerance));

        const Vector3d u = (b - a).normalized();
        c = classifyDense(w * referenceLine(a, b));
        EXPECT_TRUE(is(c, MultivectorKind::line, 3));
        EXPECT_TRUE(within(c.direction, sign * u, tolerance));
        EXPECT_TRUE(within(c.point, a - a.dot(u) * u, tolerance));

        const Vector3d centre = random.vector();
        const Vector3d n = random.unit();
        const double r = random.uniform(0.2, 2.0);
        c = classifyDense(w * referenceCircle(onCircle(centre, n, r)));
        EXPECT_TRUE(is(c, MultivectorKind::circle, 3));
        EXPECT_TRUE(within(c.center, centre, tolerance));
        EXPECT_TRUE(within(c.normal, sign * n, tolerance));
        EXPECT_NEAR(c.radius, r, tolerance);
        EXPECT_NEAR(c.squared_radius, r * r, tolerance);
        EXPECT_FALSE(c.imaginary());

        const double d = random.uniform(-3.0, 3.0);
        c = classifyDense(w * referencePlane(onPlane(n, d, random.vector())));
        EXPECT_TRUE(is(c, MultivectorKind::plane, 4));
        EXPECT_TRUE(within(c.normal, sign * n, tolerance));
        EXPECT_NEAR(c.distance, sign * d, tolerance);

        c = classifyDense(w * referenceSphere(onSphere(centre, r, n)));
        EXPECT_TRUE(is(c, MultivectorKind::sphere, 4));
        EXPECT_TRUE(within(c.center, centre, tolerance));
        EXPECT_NEAR(c.radius, r, tolerance);
        EXPECT_NEAR(c.squared_radius, r * r, tolerance);
    }
}

TEST(Classification, DualSpheresAndDualPlanes)
{
    gafro::test::Random random(2);
    const double tolerance = 1e-9;
    for (int trial = 0; trial < 100; ++trial)
    {
        const double w = factors[trial % factors.size()];
        const double sign = w > 0 ? 1.0 : -1.0;
        SCOPED_TRACE("trial " + std::to_string(trial) + ", factor " + std::to_string(w));

        const Vector3d centre = random.vector();
        const double r = random.uniform(0.1, 3.0);
        Classification<double> c = classifyDense(w * referenceDualSphere(centre, r * r));
        EXPECT_TRUE(is(c, MultivectorKind::dual_sphere, 1));
        EXPECT_TRUE(within(c.center, centre, tolerance));
        EXPECT_NEAR(c.radius, r, tolerance);
        EXPECT_NEAR(c.squared_radius, r * r, tolerance);
        EXPECT_FALSE(c.imaginary());

        // The sphere of points at squared distance -r^2 from the centre.
        c = classifyDense(w * referenceDualSphere(centre, -r * r));
        EXPECT_TRUE(is(c, MultivectorKind::dual_sphere, 1));
        EXPECT_TRUE(within(c.center, centre, tolerance));
        EXPECT_NEAR(c.squared_radius, -r * r, tolerance);
        EXPECT_NEAR(c.radius, r, tolerance);
        EXPECT_TRUE(c.imaginary());

        const Vector3d n = random.unit();
        const double d = random.uniform(-3.0, 3.0);
        c = classifyDense(w * referenceDualPlane(n, d));
        EXPECT_TRUE(is(c, MultivectorKind::dual_plane, 1));
        EXPECT_TRUE(within(c.normal, sign * n, tolerance));
        EXPECT_NEAR(c.distance, sign * d, tolerance);
    }
    const Classification<double> c = classifyDense(referenceBlade(blades::ei, -2.5));
    EXPECT_TRUE(is(c, MultivectorKind::point_at_infinity, 1));
    EXPECT_TRUE(c.reason.empty());
}

TEST(Classification, ImaginarySpheresAndCircles)
{
    gafro::test::Random random(3);
    const double tolerance = 1e-9;
    for (int trial = 0; trial < 50; ++trial)
    {
        const double w = factors[trial % factors.size()];
        SCOPED_TRACE("trial " + std::to_string(trial) + ", factor " + std::to_string(w));
        const Vector3d centre = random.vector();
        const Vector3d n = random.unit();
        const double r = random.uniform(0.2, 2.0);
        const Dense dual = referenceDualSphere(centre, -r * r);

        Classification<double> c = classifyDense(w * referenceUndual(dual));
        EXPECT_TRUE(is(c, MultivectorKind::sphere, 4));
        EXPECT_TRUE(c.imaginary());
        EXPECT_TRUE(within(c.center, centre, tolerance));
        EXPECT_NEAR(c.squared_radius, -r * r, tolerance);
        EXPECT_NEAR(c.radius, r, tolerance);

        // Its meet with a plane through its centre.
        c = classifyDense(w * referenceUndual(referenceOuter(dual, referenceDualPlane(n, n.dot(centre)))));
        EXPECT_TRUE(is(c, MultivectorKind::circle, 3));
        EXPECT_TRUE(c.imaginary());
        EXPECT_TRUE(within(c.center, centre, tolerance));
        EXPECT_NEAR(std::abs(c.normal.dot(n)), 1.0, tolerance);
        EXPECT_NEAR(c.squared_radius, -r * r, tolerance);
    }
}

TEST(Classification, TinyRadii)
{
    // The coefficients of a round primitive of radius r at c hold r in differences of size r^2 against |c|^2: its
    // parameters are conditioned by (|c| / r)^2, about 2e6 here. They come out good to about 1e-10 and are asserted to
    // 1e-7 (a radius of 1e-3 to 0.01 %).
    const Vector3d centre(0.6, -1.1, 0.8);
    const Vector3d n = Vector3d(1, 2, 2) / 3;
    const double r = 1e-3;
    Classification<double> c = classifyDense(referenceCircle(onCircle(centre, n, r)));
    EXPECT_TRUE(is(c, MultivectorKind::circle, 3));
    EXPECT_TRUE(within(c.center, centre, 1e-7));
    EXPECT_TRUE(within(c.normal, n, 1e-7));
    EXPECT_NEAR(c.radius, r, 1e-7);

    c = classifyDense(referenceSphere(onSphere(centre, r, n)));
    EXPECT_TRUE(is(c, MultivectorKind::sphere, 4));
    EXPECT_TRUE(within(c.center, centre, 1e-7));
    EXPECT_NEAR(c.radius, r, 1e-7);

    c = classifyDense(referencePair(centre - r * n, centre + r * n));
    EXPECT_TRUE(is(c, MultivectorKind::point_pair, 2));
    EXPECT_TRUE(within(c.first, centre - r * n, 1e-7));
    EXPECT_TRUE(within(c.second, centre + r * n, 1e-7));

    // A dual sphere is a point when its squared radius is below Tolerance<double>::classificationPoint() (1 + |c|^2),
    // 3.2e-10 here: a radius of 1e-4 is a sphere, one of 1e-6 a point.
    c = classifyDense(referenceDualSphere(centre, 1e-8));
    EXPECT_TRUE(is(c, MultivectorKind::dual_sphere, 1));
    EXPECT_NEAR(c.radius, 1e-4, 1e-9);
    c = classifyDense(referenceDualSphere(centre, 1e-12));
    EXPECT_TRUE(is(c, MultivectorKind::point, 1));
    EXPECT_TRUE(within(c.position, centre, 1e-9));

    // e0123 is the undual of e0: the sphere of radius 0 about the origin.
    c = classifyDense(referenceBlade(blades::e0123));
    EXPECT_TRUE(is(c, MultivectorKind::sphere, 4));
    EXPECT_EQ(c.squared_radius, 0.0);
    EXPECT_TRUE(within(c.center, Vector3d::Zero(), 1e-15));
}

TEST(Classification, FarFromTheOrigin)
{
    // At 1e5 the ei coefficient of a point is 5e9. The reference computes exactly with the integer data used here
    // (products stay below 2^53), so that what is tested is classify, not the rounding of the reference; the
    // parameters are asserted to 1e-9 of the distance.
    const Vector3d p(100000, -70001, 30003);
    const double scale = p.norm();

    // The line through p along d, P ^ d ^ ei.
    const Vector3d d(2, -1, 2);
    Classification<double> c = classifyDense(referenceOuter(referenceOuter(referencePoint(p), referenceEuclidean(d)), referenceBlade(blades::ei)));
    EXPECT_TRUE(is(c, MultivectorKind::line, 3));
    EXPECT_TRUE(within(c.direction, d / 3, 1e-9));
    EXPECT_TRUE(within(c.point, p - p.dot(d / 3) * d / 3, 1e-9 * scale));

    // The plane through p spanned by u and v, P ^ u ^ v ^ ei.
    const Vector3d u(1, 2, -1), v(0, 1, 3);
    const Vector3d n = u.cross(v).normalized();
    c = classifyDense(
      referenceOuter(referenceOuter(referenceOuter(referencePoint(p), referenceEuclidean(u)), referenceEuclidean(v)), referenceBlade(blades::ei)));
    EXPECT_TRUE(is(c, MultivectorKind::plane, 4));
    EXPECT_TRUE(within(c.normal, n, 1e-9));
    EXPECT_NEAR(c.distance, n.dot(p), 1e-9 * scale);

    // Circles of radius 3 and 3e4 about a centre at 7.5e4: the meet of a sphere and a plane through its centre.
    const Vector3d centre(60000, -40000, 20000), m(1, 2, 2);
    for (double r : { 3.0, 30000.0 })
    {
        SCOPED_TRACE("radius " + std::to_string(r));
        c = classifyDense(referenceUndual(referenceOuter(referenceDualSphere(centre, r * r), referenceDualPlane(m, m.dot(centre)))));
        EXPECT_TRUE(is(c, MultivectorKind::circle, 3));
        EXPECT_TRUE(within(c.center, centre, 1e-9 * centre.norm()));
        EXPECT_NEAR(std::abs(c.normal.dot(m / 3)), 1.0, 1e-9);
        EXPECT_NEAR(c.radius, r, 1e-9 * centre.norm());
    }

    c = classifyDense(referenceDualPlane(n, 1e5));
    EXPECT_TRUE(is(c, MultivectorKind::dual_plane, 1));
    EXPECT_NEAR(c.distance, 1e5, 1e-9 * 1e5);

    // A point of unit weight has a weight above Tolerance<double>::classificationWeight() times its ei coefficient up
    // to about 4.5e4 from the origin (Classification.hpp).
    const Vector3d q(10000, -7001, 3003);
    c = classifyDense(referencePoint(q));
    EXPECT_TRUE(is(c, MultivectorKind::point, 1));
    EXPECT_TRUE(within(c.position, q, 1e-9 * q.norm()));
}

TEST(Classification, RoundingResiduesOfOtherGradesAreIgnored)
{
    // Below Tolerance<double>::classificationFloor() times the largest coefficient a coefficient is a residue, above it
    // a grade of its own.
    const auto q = onCircle(Vector3d(0.5, 0.2, -0.3), Vector3d(0, 0.6, 0.8), 0.7);
    const Dense circle = referenceCircle(q);
    const double largest = circle.cwiseAbs().maxCoeff();
    Dense x = circle;
    x(blades::scalar) = 1e-13 * largest;
    x(blades::e0123i) = -1e-13 * largest;
    Classification<double> c = classifyDense(x);
    EXPECT_TRUE(is(c, MultivectorKind::circle, 3));
    EXPECT_TRUE(within(c.center, Vector3d(0.5, 0.2, -0.3), 1e-9));
    EXPECT_NEAR(c.radius, 0.7, 1e-9);

    x(blades::scalar) = 1e-11 * largest;
    c = classifyDense(x);
    EXPECT_EQ(c.kind, MultivectorKind::none);
    EXPECT_EQ(c.grades, (std::vector<int>{ 0, 3 }));
    EXPECT_EQ(c.reason, "a multivector of mixed grades (0, 3): not a primitive");
}

TEST(Classification, WhatIsNoPrimitiveSaysWhy)
{
    const auto none = [](const Dense &x, std::vector<int> grades, const std::string &reason) {
        const Classification<double> c = classifyDense(x);
        EXPECT_EQ(c.kind, MultivectorKind::none) << kindName(c.kind);
        EXPECT_EQ(c.grades, grades);
        EXPECT_EQ(c.reason, reason);
        EXPECT_EQ(c.grade(), grades.size() == 1 ? grades.front() : -1);
    };
    none(Dense::Zero(), {}, "the zero multivector");
    Dense not_finite = referencePoint(Vector3d(1, 2, 3));
    not_finite(blades::e2) = std::numeric_limits<double>::quiet_NaN();
    none(not_finite, {}, "a multivector with a coefficient that is not finite");

    // A rotor cos(a/2) - sin(a/2) e12 and a motor: even, like every versor.
    const Dense rotor = referenceBlade(blades::scalar, std::cos(0.35)) + referenceBlade(blades::e12, -std::sin(0.35));
    none(rotor, { 0, 2 }, "a multivector of mixed grades (0, 2), even like a versor (rotor, translator, motor): not a primitive");
    const Dense translator = referenceBlade(blades::scalar) + referenceBlade(blades::e1i, -0.5) + referenceBlade(blades::e3i, 1.5);
    none(referenceGeometric(translator, rotor), { 0, 2, 4 },
         "a multivector of mixed grades (0, 2, 4), even like a versor (rotor, translator, motor): not a primitive");
    none(referencePoint(Vector3d(1, 0, 0)) + referenceLine(Vector3d(0, 1, 0), Vector3d(0, 0, 1)), { 1, 3 },
         "a multivector of mixed grades (1, 3): not a primitive");

    none(referenceBlade(blades::scalar, 2.0), { 0 }, "a scalar");
    none(referenceBlade(blades::e0123i, -1.0), { 5 }, "a multiple of the pseudoscalar");
    // A Euclidean bivector squares to a negative number; the meet of a sphere and a line that misses it is an
    // imaginary pair.
    const std::string no_pair = "a grade-2 multivector that is not a real point pair (an imaginary pair, a dual line, a bivector)";
    none(referenceBlade(blades::e12), { 2 }, no_pair);
    const Dense line_dual = -referenceUndual(referenceLine(Vector3d(0, 0, 2), Vector3d(1, 0, 2)));  // L I^-1 = -L I
    none(referenceUndual(referenceOuter(line_dual, referenceDualSphere(Vector3d::Zero(), 1.0))), { 2 }, no_pair);
    // A sum of trivectors that is no blade.
    Dense trivector = Dense::Zero();
    const double values[] = { 0.3, -0.8, 0.5, 0.9, -0.2, 0.7, -0.6, 0.4, 0.1, -0.5 };
    int k = 0;
    for (int b = 0; b < blades::count; ++b)
    {
        if (gafro::grade(b) == 3)
        {
            trivector(b) = values[k++];
        }
    }
    none(trivector, { 3 }, "a grade-3 multivector that is neither a line nor a circle");
    // e123i is the undual of ei: a plane at infinity, with no normal.
    none(referenceBlade(blades::e123i), { 4 }, "a grade-4 multivector that is neither a plane nor a sphere");

    // And the same line through the origin, which is a real pair.
    const Dense through = -referenceUndual(referenceLine(Vector3d(0, 0, 0.5), Vector3d(1, 0, 0.5)));
    const Classification<double> pair = classifyDense(referenceUndual(referenceOuter(through, referenceDualSphere(Vector3d::Zero(), 1.0))));
    EXPECT_TRUE(is(pair, MultivectorKind::point_pair, 2));
    const Vector3d x(std::sqrt(0.75), 0, 0.5), y(-std::sqrt(0.75), 0, 0.5);
    EXPECT_LT(std::min((pair.first - x).norm() + (pair.second - y).norm(), (pair.first - y).norm() + (pair.second - x).norm()), 1e-12);
}

TEST(Classification, FloatScalars)
{
    // The reference's primitives rounded to float, classified in float with its tolerances.
    gafro::test::Random random(6);
    const double tolerance = gafro::test::tolerance<float>();
    for (int trial = 0; trial < 50; ++trial)
    {
        const double w = trial % 2 ? -2.0 : 1.0;
        const double sign = w > 0 ? 1.0 : -1.0;
        SCOPED_TRACE("trial " + std::to_string(trial) + ", factor " + std::to_string(w));

        const Vector3d x = random.vector(1.0);
        Classification<float> c = classifyInFloat(w * referencePoint(x));
        EXPECT_TRUE(is(c, MultivectorKind::point, 1));
        EXPECT_TRUE(within(c.position, x, tolerance));

        const Vector3d a = random.vector(1.0);
        Vector3d b = random.vector(1.0);
        while ((b - a).norm() < 0.5)
        {
            b = random.vector(1.0);
        }
        c = classifyInFloat(w * referencePair(a, b));
        EXPECT_TRUE(is(c, MultivectorKind::point_pair, 2));
        EXPECT_TRUE(within(c.first, sign > 0 ? a : b, tolerance));
        EXPECT_TRUE(within(c.second, sign > 0 ? b : a, tolerance));

        const Vector3d u = (b - a).normalized();
        c = classifyInFloat(w * referenceLine(a, b));
        EXPECT_TRUE(is(c, MultivectorKind::line, 3));
        EXPECT_TRUE(within(c.direction, sign * u, tolerance));
        EXPECT_TRUE(within(c.point, a - a.dot(u) * u, tolerance));

        const Vector3d centre = random.vector(1.0);
        const Vector3d n = random.unit();
        const double r = random.uniform(0.5, 1.0);
        c = classifyInFloat(w * referenceCircle(onCircle(centre, n, r)));
        EXPECT_TRUE(is(c, MultivectorKind::circle, 3));
        EXPECT_TRUE(within(c.center, centre, tolerance));
        EXPECT_TRUE(within(c.normal, sign * n, tolerance));
        EXPECT_NEAR(c.radius, r, tolerance);

        const double d = random.uniform(-1.0, 1.0);
        c = classifyInFloat(w * referencePlane(onPlane(n, d, random.vector(1.0))));
        EXPECT_TRUE(is(c, MultivectorKind::plane, 4));
        EXPECT_TRUE(within(c.normal, sign * n, tolerance));
        EXPECT_NEAR(c.distance, sign * d, tolerance);

        c = classifyInFloat(w * referenceSphere(onSphere(centre, r, n)));
        EXPECT_TRUE(is(c, MultivectorKind::sphere, 4));
        EXPECT_TRUE(within(c.center, centre, tolerance));
        EXPECT_NEAR(c.radius, r, tolerance);

        c = classifyInFloat(w * referenceDualSphere(centre, r * r));
        EXPECT_TRUE(is(c, MultivectorKind::dual_sphere, 1));
        EXPECT_TRUE(within(c.center, centre, tolerance));
        EXPECT_NEAR(c.radius, r, tolerance);

        c = classifyInFloat(w * referenceDualPlane(n, d));
        EXPECT_TRUE(is(c, MultivectorKind::dual_plane, 1));
        EXPECT_TRUE(within(c.normal, sign * n, tolerance));
        EXPECT_NEAR(c.distance, sign * d, tolerance);
    }
}

TEST(Classification, TypedMultivectors)
{
    // Any Multivector type, the primitives' classes and versors included.
    const Point<double> a(1, 0, 0), b(0, 1, 0), c(0, 0, 1), d(-1, 0, 0);
    Classification<double> k = classify(Sphere<double>(a, b, c, d));
    EXPECT_TRUE(is(k, MultivectorKind::sphere, 4));
    EXPECT_TRUE(within(k.center, Vector3d::Zero(), 1e-12));
    EXPECT_NEAR(k.radius, 1.0, 1e-12);

    k = classify(Line<double>(a, b));
    EXPECT_TRUE(is(k, MultivectorKind::line, 3));
    EXPECT_TRUE(within(k.direction, Vector3d(-1, 1, 0).normalized(), 1e-12));
    EXPECT_TRUE(within(k.point, Vector3d(0.5, 0.5, 0), 1e-12));

    k = classify(Circle<double>(a, b, c));
    EXPECT_TRUE(is(k, MultivectorKind::circle, 3));
    EXPECT_TRUE(within(k.center, Vector3d::Constant(1.0 / 3), 1e-12));
    EXPECT_TRUE(within(k.normal, Vector3d::Constant(1).normalized(), 1e-12));
    EXPECT_NEAR(k.squared_radius, 2.0 / 3, 1e-12);

    const Motor<double> motor(Translator<double>(Vector3d(1, 2, 3)), Rotor<double>(Eigen::Quaterniond(0.8, 0.6, 0, 0)));
    k = classify(motor);
    EXPECT_EQ(k.kind, MultivectorKind::none);
    EXPECT_EQ(k.grades, (std::vector<int>{ 0, 2, 4 }));
    EXPECT_EQ(k.reason, "a multivector of mixed grades (0, 2, 4), even like a versor (rotor, translator, motor): not a primitive");

    const Classification<float> f = classify(Point<float>(1.0f, -2.0f, 0.5f));
    EXPECT_TRUE(is(f, MultivectorKind::point, 1));
    EXPECT_TRUE(within(f.position, Vector3d(1, -2, 0.5), 1e-6));
    EXPECT_STREQ(kindName(MultivectorKind::point_pair), "point pair");
}
