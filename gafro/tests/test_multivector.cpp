// The Multivector class: storage, result types of expressions, inverse, dual, norms, printing.
#include "test_support.hpp"

#include <sstream>

using namespace gafro;
using namespace gafro::test;

// Result blade sets are computed at compile time.
static_assert(std::is_same_v<decltype((std::declval<Point<double>>() ^ std::declval<Point<double>>()).evaluate()), PointPair<double>::Base>,
              "point ^ point is a point pair");
static_assert(std::is_same_v<decltype((std::declval<Motor<double>>() * std::declval<Motor<double>>()).evaluate()), Motor<double>::Base::Base>,
              "the motors are closed under the geometric product");
static_assert(decltype(std::declval<Point<double>>() | std::declval<Point<double>>())::blade_mask == 1u, "point . point is a scalar");
static_assert(MultivectorFromMask<double, 0b10110u>::size == 3, "a mask names its blades");
static_assert(Motor<double>::bladeList()[7] == blades::e123i, "blades are stored in ascending order");

TEST(Multivector, StorageAccessAndConstruction)
{
    Multivector<double, blades::e1, blades::e23, blades::e0123i> x;
    EXPECT_EQ(x.vector(), Eigen::Vector3d::Zero());
    x.set<blades::e23>(2.5);
    EXPECT_EQ(x.get<blades::e23>(), 2.5);
    EXPECT_EQ(x.vector()(1), 2.5);
    EXPECT_TRUE(x.has(blades::e0123i));
    EXPECT_FALSE(x.has(blades::e2));
    // From an expression with a subset of the blades; the other blades are zero.
    const Multivector<double, blades::e1> e1(Eigen::Matrix<double, 1, 1>(3.0));
    const Multivector<double, blades::e1, blades::e23, blades::e0123i> y = e1 * 2.0;
    EXPECT_EQ(y.vector(), Eigen::Vector3d(6.0, 0.0, 0.0));
    x += y;
    EXPECT_EQ(x.vector(), Eigen::Vector3d(6.0, 2.5, 0.0));
    x *= 2.0;
    EXPECT_EQ(x.vector(), Eigen::Vector3d(12.0, 5.0, 0.0));
}

TEST(Multivector, InverseOfVersorsBladesAndGeneralMultivectors)
{
    Random random(31);
    for (int k = 0; k < 1000; ++k)
    {
        const Motor<double> m(Translator<double>(random.vector()), Rotor<double>::fromAxisAngle(random.unit(), random.uniform(0, M_PI)));
        const Motor<double> mi = Motor<double>::Base(m.inverse());
        const Motor<double> one = m * mi;
        EXPECT_NEAR(one.get<blades::scalar>(), 1.0, 1e-12);
        EXPECT_LT(one.vector().tail<7>().cwiseAbs().maxCoeff(), 1e-12);
        // A general even multivector: the linear-solve path.
        Multivector<double, blades::scalar, blades::e12, blades::e13, blades::e23, blades::e1i, blades::e2i, blades::e3i, blades::e123i> g(
          Eigen::Matrix<double, 8, 1>::Random() + Eigen::Matrix<double, 8, 1>::Unit(0) * 3.0);
        const auto product = (g * g.inverse()).evaluate();
        EXPECT_NEAR(product.get<blades::scalar>(), 1.0, 1e-10);
    }
    // A sphere's inverse is S / S^2.
    const Sphere<double> s(Point<double>(1, 2, 3), 0.7);
    EXPECT_NEAR((s * s.inverse()).evaluate().get<blades::scalar>(), 1.0, 1e-12);
    // Null and zero multivectors have none.
    EXPECT_THROW((void)Point<double>(1, 2, 3).inverse(), std::domain_error);
    EXPECT_THROW((void)Motor<double>::Base().inverse(), std::domain_error);
    // 1 + e1 has no inverse ((1 + e1)(1 - e1) = 0).
    const Multivector<double, blades::scalar, blades::e1> idempotent(Eigen::Vector2d(1.0, 1.0));
    EXPECT_THROW((void)idempotent.inverse(), std::domain_error);
}

TEST(Multivector, DualConventionAndNorms)
{
    // e1* = e1 I^-1 = -e1 e0123i.
    const Vector<double> e1(1.0, 0.0, 0.0);
    const auto d = e1.dual();
    EXPECT_EQ(d.get<blades::e023i>(), 1.0);  // -e1 e0 e1 e2 e3 ei = e0 e2 e3 ei
    // The dual of a plane is its normal vector (up to weight), of a sphere its centre-radius vector.
    const Sphere<double> s(Point<double>(0, 0, 0), 2.0);
    EXPECT_NEAR(s.getRadius(), 2.0, 1e-12);
    const Rotor<double> r = Rotor<double>::fromAxisAngle(Eigen::Vector3d::UnitX(), 1.0);
    EXPECT_NEAR(r.norm(), 1.0, 1e-15);
    EXPECT_NEAR(r.squaredNorm(), 1.0, 1e-15);
    EXPECT_NEAR(Vector<double>(3.0, 4.0, 0.0).norm(), 5.0, 1e-15);
    EXPECT_NEAR(Vector<double>(3.0, 4.0, 0.0).normalized().get<blades::e1>(), 0.6, 1e-15);
    EXPECT_THROW((void)Point<double>(1, 1, 1).Base::normalized(), std::domain_error);  // null: no reverse norm
}

TEST(Multivector, GradeSelectionAndSingleBladeEvaluation)
{
    const Motor<double> m(Translator<double>(Eigen::Vector3d(1, 2, 3)), Rotor<double>::fromAxisAngle(Eigen::Vector3d::UnitZ(), 0.5));
    const auto bivector = m.grade<2>();
    static_assert(decltype(bivector)::size == 6, "a motor has six bivector blades");
    EXPECT_EQ(bivector.get<blades::e12>(), m.get<blades::e12>());
    // One blade of a product equals that blade of the evaluated product.
    const Point<double> p(0.5, -1, 2);
    const auto product = m * p * m.reverse();
    EXPECT_DOUBLE_EQ(product.get<blades::e1>(), product.evaluate().get<blades::e1>());
}

TEST(Multivector, Printing)
{
    std::ostringstream s;
    s << Point<double>(1, 0, 0);
    EXPECT_EQ(s.str(), "1 e0 + 1 e1 + 0.5 ei");
    std::ostringstream z;
    z << Multivector<double, blades::e1>();
    EXPECT_EQ(z.str(), "0");
    EXPECT_EQ(bladeName(blades::e0123i), "e0123i");
    EXPECT_EQ(bladeName(blades::scalar), "scalar");
}
