// The library's products against an independent brute-force algebra (reference_algebra.hpp).
//
// The reference works with dense 32-component multivectors in the orthonormal basis e1, e2, e3, e+, e-
// (e+^2 = 1, e-^2 = -1), where the geometric product of basis blades is the classic bitmask rule: the
// XOR of the masks, the sign of the reordering, and the metric signs of the shared vectors. The null
// basis enters only through e0 = (e- - e+) / 2 and ei = e- + e+. No table or code of the library is used.
#include <Eigen/Dense>
#include <bit>
#include <gafro/gafro.hpp>
#include <gtest/gtest.h>
#include <random>

#include "reference_algebra.hpp"

using namespace gafro::test::reference;

namespace
{
    Dense randomIntegerMultivector(std::mt19937 &rng)
    {
        std::uniform_int_distribution<int> d(-4, 4);
        Dense x;
        for (int k = 0; k < 32; ++k)
        {
            x(k) = d(rng);
        }
        return x;
    }
}  // namespace

TEST(ReferenceAlgebra, BasisChangeIsExact)
{
    EXPECT_EQ(basis().to_null * basis().to_orthonormal, (Eigen::Matrix<double, 32, 32>::Identity()));
}

TEST(ReferenceAlgebra, MetricOfTheNullBasis)
{
    const auto dot = [](int a, int b) { return referenceProduct(nullVector(a), nullVector(b), 2)(0); };
    EXPECT_EQ(dot(0, 0), 0.0);
    EXPECT_EQ(dot(4, 4), 0.0);
    EXPECT_EQ(dot(0, 4), -1.0);
    EXPECT_EQ(dot(1, 1), 1.0);
    EXPECT_EQ(dot(1, 2), 0.0);
}

TEST(ReferenceAlgebra, EveryBasisBladePairAgreesForEveryProduct)
{
    for (int a = 0; a < 32; ++a)
    {
        for (int b = 0; b < 32; ++b)
        {
            Dense x = Dense::Zero(), y = Dense::Zero();
            x(a) = 1.0;
            y(b) = 1.0;
            const Full fx = fromDense(x), fy = fromDense(y);
            const std::string where = gafro::bladeName(a) + " with " + gafro::bladeName(b);
            EXPECT_EQ(denseOf(fx * fy), referenceNullProduct(x, y, 0)) << "geometric product of " << where;
            EXPECT_EQ(denseOf(fx ^ fy), referenceNullProduct(x, y, 1)) << "outer product of " << where;
            EXPECT_EQ(denseOf(fx | fy), referenceNullProduct(x, y, 2)) << "inner product of " << where;
            EXPECT_EQ(denseOf(gafro::leftContraction(fx, fy)), referenceNullProduct(x, y, 3)) << "left contraction of " << where;
            EXPECT_EQ(denseOf(gafro::rightContraction(fx, fy)), referenceNullProduct(x, y, 4)) << "right contraction of " << where;
        }
    }
}

TEST(ReferenceAlgebra, DenseProductsOfRandomIntegerMultivectors)
{
    std::mt19937 rng(7);
    for (int trial = 0; trial < 50; ++trial)
    {
        const Dense x = randomIntegerMultivector(rng), y = randomIntegerMultivector(rng);
        const Full fx = fromDense(x), fy = fromDense(y);
        EXPECT_EQ(denseOf(fx * fy), referenceNullProduct(x, y, 0));
        EXPECT_EQ(denseOf(fx ^ fy), referenceNullProduct(x, y, 1));
        EXPECT_EQ(denseOf(fx | fy), referenceNullProduct(x, y, 2));
        // Nested expressions: (x y) z and x + y z - z.
        const Dense z = randomIntegerMultivector(rng);
        const Full fz = fromDense(z);
        EXPECT_EQ(denseOf(fx * fy * fz), referenceNullProduct(referenceNullProduct(x, y, 0), z, 0));
        EXPECT_EQ(denseOf(fx + fy * fz - fz), Dense(x + referenceNullProduct(y, z, 0) - z));
    }
}

TEST(ReferenceAlgebra, PrimitiveConstructorsAreTheOuterProductsOfTheReference)
{
    // Points from their definition e0 + x + 0.5 |x|^2 ei, written in the coefficients of gafro's blades (the
    // index of a blade is its bitmask: e0 = 1, e1 = 2, e2 = 4, e3 = 8, ei = 16), and each primitive constructor
    // against the reference's outer products of them (exact: integer and half-integer coefficients).
    using namespace gafro;
    const auto point = [](double x, double y, double z) {
        Dense v = Dense::Zero();
        v(1) = 1.0;
        v(2) = x;
        v(4) = y;
        v(8) = z;
        v(16) = 0.5 * (x * x + y * y + z * z);
        return v;
    };
    const auto outer = [](const Dense &x, const Dense &y) { return referenceNullProduct(x, y, 1); };
    const Eigen::Vector3d a(1, 2, 0), b(-1, 0, 2), c(3, -1, 1), d(2, 1, -1);
    const Point<double> pa(a), pb(b), pc(c), pd(d);
    const Dense ra = point(a.x(), a.y(), a.z()), rb = point(b.x(), b.y(), b.z()), rc = point(c.x(), c.y(), c.z()), rd = point(d.x(), d.y(), d.z());
    Dense ei = Dense::Zero();
    ei(16) = 1.0;
    EXPECT_EQ(denseOf(pa), ra);
    EXPECT_EQ(denseOf(PointPair<double>(pa, pb)), outer(ra, rb));
    EXPECT_EQ(denseOf(Line<double>(pa, pb)), outer(outer(ra, rb), ei));
    EXPECT_EQ(denseOf(Circle<double>(pa, pb, pc)), outer(outer(ra, rb), rc));
    EXPECT_EQ(denseOf(Plane<double>(pa, pb, pc)), outer(outer(outer(ra, rb), rc), ei));
    EXPECT_EQ(denseOf(Sphere<double>(pa, pb, pc, pd)), outer(outer(outer(ra, rb), rc), rd));
}

TEST(ReferenceAlgebra, SparseTypesAgreeWithTheDenseReference)
{
    using namespace gafro;
    std::mt19937 rng(11);
    std::uniform_int_distribution<int> d(-4, 4);
    for (int trial = 0; trial < 50; ++trial)
    {
        Motor<double> m;
        Point<double> p;
        Line<double> l;
        for (int k = 0; k < 8; ++k)
        {
            m.vector()(k) = d(rng);
        }
        for (int k = 0; k < 5; ++k)
        {
            p.vector()(k) = d(rng);
        }
        for (int k = 0; k < 6; ++k)
        {
            l.vector()(k) = d(rng);
        }
        const Dense dm = toDense(Full(m)), dp = toDense(Full(p)), dl = toDense(Full(l));
        EXPECT_EQ(denseOf(m * p), referenceNullProduct(dm, dp, 0));
        EXPECT_EQ(denseOf(p ^ l), referenceNullProduct(dp, dl, 1));
        EXPECT_EQ(denseOf(p | l), referenceNullProduct(dp, dl, 2));
        EXPECT_EQ(denseOf(sandwich(m, l)), referenceNullProduct(referenceNullProduct(dm, dl, 0), toDense(Full(m.reverse())), 0));
        // Motor * motor into a Motor takes the vectorised kernel where there is one; it must agree too.
        Motor<double> m2;
        for (int k = 0; k < 8; ++k)
        {
            m2.vector()(k) = d(rng);
        }
        const Motor<double> mm = m * m2;
        EXPECT_EQ(toDense(Full(mm)), referenceNullProduct(dm, toDense(Full(m2)), 0));
        // Evaluating a single blade of a nested product gives the same value as evaluating the whole.
        const auto expression = m * l * m.reverse();
        EXPECT_EQ(expression.get<blades::e12i>(), denseOf(expression)(blades::e12i));
    }
}

TEST(ReferenceAlgebra, UnaryOperations)
{
    std::mt19937 rng(3);
    Dense pseudoscalar = Dense::Zero();
    pseudoscalar(31) = 1.0;
    for (int trial = 0; trial < 50; ++trial)
    {
        const Dense x = randomIntegerMultivector(rng);
        const Full fx = fromDense(x);

        // Reverse: in the orthonormal basis, each blade of grade g times (-1)^(g(g-1)/2).
        Dense reversed = basis().to_orthonormal * x;
        for (int k = 0; k < 32; ++k)
        {
            const int g = std::popcount(static_cast<unsigned>(k));
            reversed(k) *= ((g * (g - 1) / 2) % 2 == 0) ? 1.0 : -1.0;
        }
        EXPECT_EQ(toDense(fx.reverse()), Dense(basis().to_null * reversed));

        // Dual X I^-1 with I^-1 computed in the reference: I I^-1 = 1 and I^2 = -1, so I^-1 = -I.
        const Dense i2 = referenceNullProduct(pseudoscalar, pseudoscalar, 0);
        EXPECT_EQ(i2(0), -1.0);
        EXPECT_EQ(toDense(Full(fx.dual())), referenceNullProduct(x, Dense(-pseudoscalar), 0));

        // Grade selection.
        const Dense g2 = toDense(Full(fx.grade<2>()));
        for (int k = 0; k < 32; ++k)
        {
            EXPECT_EQ(g2(k), std::popcount(static_cast<unsigned>(k)) == 2 ? x(k) : 0.0);
        }

        // Inverse of a general multivector (the linear-solve path): X X^-1 = 1 in the reference.
        const Dense inverse = toDense(fx.inverse());
        Dense one = Dense::Zero();
        one(0) = 1.0;
        EXPECT_LT((referenceNullProduct(x, inverse, 0) - one).cwiseAbs().maxCoeff(), 1e-12);
        EXPECT_LT((referenceNullProduct(inverse, x, 0) - one).cwiseAbs().maxCoeff(), 1e-12);
    }
}
