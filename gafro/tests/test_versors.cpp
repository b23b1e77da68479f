// Rotors, translators, motors and dilators against Eigen's rotations, isometries and matrix exponential,
// and exp/log and their Jacobians against finite differences and automatic differentiation.
#include "test_support.hpp"

#include <unsupported/Eigen/MatrixFunctions>

using namespace gafro;
using namespace gafro::test;

template <class T>
class Versors : public ::testing::Test
{};
TYPED_TEST_SUITE(Versors, ScalarTypes);

namespace
{
    template <class T>
    Motor<T> motorOf(const Eigen::Isometry3d &t)
    {
        const Eigen::Quaterniond q(t.linear());
        const Rotor<T> r(Eigen::Quaternion<T>(T(q.w()), T(q.x()), T(q.y()), T(q.z())));
        return Motor<T>(Translator<T>(cast<T>(t.translation())), r);
    }

    template <class T>
    typename Motor<T>::Generator generatorOf(const Eigen::Matrix<double, 6, 1> &g)
    {
        return typename Motor<T>::Generator(T(g(0)), T(g(1)), T(g(2)), T(g(3)), T(g(4)), T(g(5)));
    }

    /// A generator whose rotation has the given angle about a random axis.
    Eigen::Matrix<double, 6, 1> generatorWithAngle(Random &random, double angle)
    {
        const Eigen::Vector3d n = random.unit();
        Eigen::Matrix<double, 6, 1> g;
        g << angle * n.z(), -angle * n.y(), angle * n.x(), random.vector();
        return g;
    }

    template <class T, class M>
    double motorDistance(const M &a, const M &b)
    {
        return values<T, 8, 1>(Eigen::Matrix<T, 8, 1>(a.vector() - b.vector())).cwiseAbs().maxCoeff();
    }

    /// The 4x4 matrix exponential of the twist of a generator (w = (g23, -g13, g12), v = (g1i, g2i, g3i)).
    Eigen::Matrix4d twistExponential(const Eigen::Matrix<double, 6, 1> &g)
    {
        Eigen::Matrix4d x = Eigen::Matrix4d::Zero();
        const Eigen::Vector3d w(g(2), -g(1), g(0));
        x(0, 1) = -w.z();
        x(0, 2) = w.y();
        x(1, 0) = w.z();
        x(1, 2) = -w.x();
        x(2, 0) = -w.y();
        x(2, 1) = w.x();
        x.topRightCorner<3, 1>() = g.tail<3>();
        return x.exp();
    }
}  // namespace

TYPED_TEST(Versors, RotorConventions)
{
    using T = TypeParam;
    const double a = 0.7;
    const Point<T> x(T(1), T(0), T(0));
    // Rotor({1, 0, 0}, a): B = e12, a turn by +a about +z.
    const Eigen::Vector3d z = values<T, 3, 1>(Rotor<T>(typename Rotor<T>::Generator(T(1), T(0), T(0)), T(a)).apply(x).getEuclideanPoint());
    EXPECT_NEAR((z - Eigen::Vector3d(std::cos(a), std::sin(a), 0)).norm(), 0, tolerance<T>());
    // The rotor of a unit axis n and Eigen's AngleAxis agree on the rotation matrix and the quaternion.
    Random random(1);
    for (int k = 0; k < samples; ++k)
    {
        const Eigen::Vector3d n = random.unit();
        const double angle = random.uniform(-M_PI, M_PI);
        const Rotor<T> r = Rotor<T>::fromAxisAngle(cast<T>(n), T(angle));
        const Eigen::Matrix3d expected = Eigen::AngleAxisd(angle, n).toRotationMatrix();
        ASSERT_LT((values<T, 3, 3>(r.toRotationMatrix()) - expected).cwiseAbs().maxCoeff(), tolerance<T>());
        const Eigen::Vector3d y = random.vector();
        ASSERT_LT((values<T, 3, 1>(r.apply(Point<T>(cast<T>(y))).getEuclideanPoint()) - expected * y).norm(), 10 * tolerance<T>());
        const Rotor<T> back(r.quaternion());
        ASSERT_LT(motorDistance<T>(Motor<T>(back), Motor<T>(r)), tolerance<T>());
        ASSERT_NEAR(value(r.angle()), std::abs(angle), 10 * tolerance<T>());
    }
}

TYPED_TEST(Versors, TranslatorMovesByPlusT)
{
    using T = TypeParam;
    const Translator<T> t(typename Translator<T>::Generator(T(1), T(-2), T(0.5)));
    const Eigen::Vector3d moved = values<T, 3, 1>(t.apply(Point<T>(T(0.5), T(0.5), T(0.5))).getEuclideanPoint());
    EXPECT_NEAR((moved - Eigen::Vector3d(1.5, -1.5, 1.0)).norm(), 0, tolerance<T>());
    EXPECT_NEAR((values<T, 3, 1>(t.getTranslation()) - Eigen::Vector3d(1, -2, 0.5)).norm(), 0, tolerance<T>());
}

TYPED_TEST(Versors, MotorAgreesWithIsometryOnPointsLinesPlanesSpheres)
{
    using T = TypeParam;
    Random random(2);
    const double tol = 20 * tolerance<T>();
    for (int k = 0; k < samples; ++k)
    {
        const Eigen::Isometry3d iso = random.isometry();
        const Motor<T> m = motorOf<T>(iso);
        // Motor(T, R) rotates, then translates: the same as the isometry.
        ASSERT_LT((values<T, 4, 4>(m.toTransformationMatrix()) - iso.matrix()).cwiseAbs().maxCoeff(), tol);
        // M ~M = 1.
        const Multivector<T, blades::scalar, blades::e12, blades::e13, blades::e23, blades::e1i, blades::e2i, blades::e3i, blades::e123i> one =
          m * m.reverse();
        ASSERT_NEAR(value(one.template get<blades::scalar>()), 1.0, tol);
        ASSERT_LT((values<T, 8, 1>(Eigen::Matrix<T, 8, 1>(one.vector())).template tail<7>().cwiseAbs().maxCoeff()), tol);

        const Eigen::Vector3d a = random.vector(), b = random.vector(), c = random.vector(), d = random.vector();
        const Point<T> pa(cast<T>(a)), pb(cast<T>(b)), pc(cast<T>(c)), pd(cast<T>(d));

        // Points: the closed form, the general sandwich and the isometry agree.
        const Point<T> moved = m.apply(pa);
        const Point<T> general = selectBlades<Point<T>::blade_mask>(sandwich(m, pa));
        ASSERT_LT((values<T, 5, 1>(Eigen::Matrix<T, 5, 1>(moved.vector() - general.vector()))).cwiseAbs().maxCoeff(), tol);
        ASSERT_LT((values<T, 3, 1>(moved.getEuclideanPoint()) - iso * a).norm(), tol);
        ASSERT_NEAR(value(moved.squaredNorm()), 0.0, tol * (1 + (iso * a).squaredNorm()));

        // Lines: direction and moment transform as Pluecker coordinates.
        const Line<T> line = m.apply(Line<T>(pa, pb));
        const Eigen::Vector3d dir = (b - a).normalized();
        ASSERT_LT((values<T, 3, 1>(line.getDirection()) - iso.linear() * dir).norm(), tol);
        ASSERT_LT((values<T, 3, 1>(line.getMoment()) - (iso * a).cross(iso.linear() * dir)).norm(), 10 * tol);

        // Planes: the normal rotates, the plane contains the moved points.
        const Plane<T> plane = m.apply(Plane<T>(pa, pb, pc));
        const Eigen::Vector3d n = (iso.linear() * (b - a).cross(c - a)).normalized();
        ASSERT_LT((values<T, 3, 1>(plane.getNormal()) - n).norm(), 10 * tol);
        ASSERT_NEAR(value(plane.getDistance()), n.dot(iso * a), 10 * tol);

        // Spheres: the centre moves, the radius stays.
        const Sphere<T> sphere(Point<T>(cast<T>(a)), T(0.5 + std::abs(b.x())));
        const Sphere<T> moved_sphere = m.apply(sphere);
        ASSERT_LT((values<T, 3, 1>(moved_sphere.getCenter()) - iso * a).norm(), 10 * tol);
        ASSERT_NEAR(value(moved_sphere.getRadius()), 0.5 + std::abs(b.x()), 10 * tol);
        (void)pd;
    }
}

TYPED_TEST(Versors, CompositionIsTheMatrixProduct)
{
    using T = TypeParam;
    Random random(3);
    for (int k = 0; k < 1000; ++k)
    {
        const Eigen::Isometry3d a = random.isometry(), b = random.isometry();
        const Motor<T> ab = motorOf<T>(a) * motorOf<T>(b);
        ASSERT_LT((values<T, 4, 4>(ab.toTransformationMatrix()) - (a * b).matrix()).cwiseAbs().maxCoeff(), 20 * tolerance<T>());
        ASSERT_LT((values<T, 4, 4>(motorOf<T>(a).inverse().toTransformationMatrix()) - a.inverse().matrix()).cwiseAbs().maxCoeff(),
                  20 * tolerance<T>());
    }
}

TYPED_TEST(Versors, ExpIsTheMatrixExponentialOfTheTwist)
{
    using T = TypeParam;
    Random random(4);
    const std::vector<double> angles = { 0.0, 1e-8, 1e-4, 1e-3, 0.5, 2.0, M_PI - 1e-6, M_PI };
    for (int k = 0; k < 2000; ++k)
    {
        const double angle = k < static_cast<int>(angles.size()) ? angles[k] : random.uniform(0, M_PI);
        const Eigen::Matrix<double, 6, 1> g = generatorWithAngle(random, angle);
        const Motor<T> m = Motor<T>::exp(generatorOf<T>(g));
        ASSERT_LT((values<T, 4, 4>(m.toTransformationMatrix()) - twistExponential(g)).cwiseAbs().maxCoeff(), 20 * tolerance<T>())
          << "angle " << angle;
    }
    // The rotor and translator conventions are special cases.
    const Motor<T> rotation = Motor<T>::exp(typename Motor<T>::Generator(T(0.3), T(0), T(0), T(0), T(0), T(0)));
    EXPECT_LT(motorDistance<T>(rotation, Motor<T>(Rotor<T>(typename Rotor<T>::Generator(T(1), T(0), T(0)), T(0.3)))), tolerance<T>());
    const Motor<T> translation = Motor<T>::exp(typename Motor<T>::Generator(T(0), T(0), T(0), T(1), T(2), T(3)));
    EXPECT_LT(motorDistance<T>(translation, Motor<T>(Translator<T>(typename Translator<T>::Generator(T(1), T(2), T(3))))), tolerance<T>());
}

TYPED_TEST(Versors, LogInvertsExpIncludingZeroAndPi)
{
    using T = TypeParam;
    Random random(5);
    const std::vector<double> angles = { 0.0, 1e-8, 1e-6, 1e-3, 1.0, M_PI - 1e-3, M_PI - 1e-6, M_PI };
    for (int k = 0; k < samples; ++k)
    {
        const double angle = k < static_cast<int>(angles.size()) ? angles[k] : random.uniform(0, M_PI);
        const Eigen::Matrix<double, 6, 1> g = generatorWithAngle(random, angle);
        const Motor<T> m = Motor<T>::exp(generatorOf<T>(g));
        const Eigen::Matrix<double, 6, 1> back = values<T, 6, 1>(Eigen::Matrix<T, 6, 1>(m.log().vector()));
        if (angle < M_PI - 1e-3 || !std::is_same_v<T, float>)
        {
            // At exactly pi the axis sign is free: B and -B give the same rotor up to sign.
            if (angle == M_PI)
            {
                const Motor<T> again = Motor<T>::exp(generatorOf<T>(back));
                ASSERT_LT((values<T, 4, 4>(again.toTransformationMatrix()) - values<T, 4, 4>(m.toTransformationMatrix())).cwiseAbs().maxCoeff(),
                          50 * tolerance<T>());
            }
            else
            {
                const double tol = (std::is_same_v<T, float> ? 50.0 : 1.0) * tolerance<T>() * (angle > M_PI - 1e-5 ? 1e3 : 1.0);
                ASSERT_LT((back - g).cwiseAbs().maxCoeff(), tol) << "angle " << angle;
            }
        }
        // exp(log M) = M for M with a non-negative scalar part, -M otherwise (the same motion).
        const Motor<T> again = Motor<T>::exp(m.log());
        const double sign = value(m.vector()(0)) < 0 ? -1.0 : 1.0;
        ASSERT_LT((values<T, 8, 1>(Eigen::Matrix<T, 8, 1>(again.vector())) - sign * values<T, 8, 1>(Eigen::Matrix<T, 8, 1>(m.vector())))
                    .cwiseAbs()
                    .maxCoeff(),
                  20 * tolerance<T>());
        // The half motion squared is the motion (a geodesic).
        const typename Motor<T>::Generator half(Eigen::Matrix<T, 6, 1>(T(0.5) * m.log().vector()));
        const Motor<T> h = Motor<T>::exp(half);
        const Motor<T> squared = h * h;
        ASSERT_LT((values<T, 4, 4>(squared.toTransformationMatrix()) - values<T, 4, 4>(m.toTransformationMatrix())).cwiseAbs().maxCoeff(),
                  20 * tolerance<T>());
    }
}

TYPED_TEST(Versors, RotorAndTranslatorLogExp)
{
    using T = TypeParam;
    Random random(6);
    for (int k = 0; k < samples; ++k)
    {
        const double angle = k == 0 ? 0.0 : random.uniform(0, M_PI - 1e-3);
        const Eigen::Vector3d n = random.unit();
        const typename Rotor<T>::Generator b(T(angle * n.z()), T(-angle * n.y()), T(angle * n.x()));
        const Rotor<T> r = Rotor<T>::exp(b);
        ASSERT_LT((values<T, 3, 1>(Eigen::Matrix<T, 3, 1>(r.log().vector() - b.vector()))).cwiseAbs().maxCoeff(), 20 * tolerance<T>());
        ASSERT_LT((values<T, 3, 3>(r.toRotationMatrix()) - Eigen::AngleAxisd(angle, n).toRotationMatrix()).cwiseAbs().maxCoeff(),
                  10 * tolerance<T>());
        const typename Translator<T>::Generator t(cast<T>(random.vector()));
        ASSERT_LT((values<T, 3, 1>(Eigen::Matrix<T, 3, 1>(Translator<T>::exp(t).log().vector() - t.vector()))).cwiseAbs().maxCoeff(),
                  tolerance<T>());
    }
}

TEST(VersorJacobians, ExpAndLogJacobiansMatchCentralDifferences)
{
    Random random(7);
    const std::vector<double> angles = { 0.0, 1e-9, 1e-5, 1e-3, 0.0105, 0.0115, 0.02, 0.3, 1.5, 3.0, M_PI - 1e-4 };
    for (int k = 0; k < 400; ++k)
    {
        const double angle = k < static_cast<int>(angles.size()) ? angles[k] : random.uniform(0, M_PI - 1e-3);
        const Eigen::Matrix<double, 6, 1> g = generatorWithAngle(random, angle);
        const Motor<double> m = Motor<double>::exp(generatorOf<double>(g));
        const Motor<double>::Jacobian j = Motor<double>::expJacobian(generatorOf<double>(g));
        const Motor<double>::Jacobian jlog = m.logJacobian();
        const double h = 1e-6;
        Motor<double>::Jacobian fd_exp, fd_log;
        for (int c = 0; c < 6; ++c)
        {
            Eigen::Matrix<double, 6, 1> dg = Eigen::Matrix<double, 6, 1>::Zero();
            dg(c) = h;
            // exp(g + d) = exp(g) exp(J d): J d = log(exp(g)^-1 exp(g + d)).
            const Motor<double> plus = m.inverse() * Motor<double>::exp(generatorOf<double>(g + dg));
            const Motor<double> minus = m.inverse() * Motor<double>::exp(generatorOf<double>(g - dg));
            fd_exp.col(c) = (plus.log().vector() - minus.log().vector()) / (2 * h);
            // log(M exp(d)) = log(M) + J d.
            const Motor<double> right_plus = m * Motor<double>::exp(generatorOf<double>(dg));
            const Motor<double> right_minus = m * Motor<double>::exp(generatorOf<double>(-dg));
            fd_log.col(c) = (right_plus.log().vector() - right_minus.log().vector()) / (2 * h);
        }
        ASSERT_LT((j - fd_exp).cwiseAbs().maxCoeff(), 1e-7) << "angle " << angle;
        ASSERT_LT((jlog - fd_log).cwiseAbs().maxCoeff(), 1e-6 * (1 + fd_log.cwiseAbs().maxCoeff())) << "angle " << angle;
        ASSERT_LT((jlog * j - Motor<double>::Jacobian::Identity()).cwiseAbs().maxCoeff(), 1e-9) << "angle " << angle;
    }
    // At the identity both Jacobians are the identity.
    EXPECT_EQ(Motor<double>::expJacobian(Motor<double>::Generator()), (Motor<double>::Jacobian::Identity()));
}

TEST(VersorJacobians, AutomaticDifferentiationThroughExpAndLogIncludingSeriesBranches)
{
    // d/dg log(exp(g)) = I, differentiated by AutoDiffScalar through both series branches and closed forms.
    Random random(8);
    const std::vector<double> angles = { 0.0, 1e-8, 1e-4, 0.0105, 0.0115, 0.7, 2.5 };
    for (double angle : angles)
    {
        const Eigen::Matrix<double, 6, 1> g = generatorWithAngle(random, angle);
        typename Motor<AutoDiff>::Generator ga;
        for (int c = 0; c < 6; ++c)
        {
            ga.vector()(c) = AutoDiff(g(c), 6, c);
        }
        const auto back = Motor<AutoDiff>::exp(ga).log();
        Eigen::Matrix<double, 6, 6> d;
        for (int r = 0; r < 6; ++r)
        {
            d.row(r) = back.vector()(r).derivatives().transpose();
        }
        EXPECT_LT((d - Eigen::Matrix<double, 6, 6>::Identity()).cwiseAbs().maxCoeff(), 1e-8) << "angle " << angle;
    }
}

TEST(Versors, MotorFromMatrixRejectsNonRigidInput)
{
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m(0, 0) = 2.0;
    EXPECT_THROW((void)Motor<double>{ m }, std::invalid_argument);
    Eigen::Matrix4d reflection = Eigen::Matrix4d::Identity();
    reflection(2, 2) = -1.0;
    EXPECT_THROW((void)Motor<double>{ reflection }, std::invalid_argument);
    Eigen::Matrix4d ok = Eigen::Matrix4d::Identity();
    ok.topRightCorner<3, 1>() = Eigen::Vector3d(1, 2, 3);
    EXPECT_NO_THROW((void)Motor<double>{ ok });
}

TEST(Versors, DilatorScalesAboutTheOrigin)
{
    Random random(9);
    for (int k = 0; k < 1000; ++k)
    {
        const double s = random.uniform(0.1, 5.0);
        const Eigen::Vector3d x = random.vector();
        const Dilator<double> d(s);
        EXPECT_LT((d.apply(Point<double>(x)).getEuclideanPoint() - s * x).norm(), 1e-12);
        EXPECT_NEAR(d.getScale(), s, 1e-12);
    }
    EXPECT_THROW((void)Dilator<double>(-1.0), std::invalid_argument);
}

// Products, reverses and inverses of versors have the versor's type; general multivectors stay lazy.
namespace closure
{
    using M = Motor<double>;
    using R = Rotor<double>;
    using Tr = Translator<double>;
    using D = Dilator<double>;
    template <class A, class B>
    using Product = decltype(std::declval<A>() * std::declval<B>());
    static_assert(std::is_same_v<Product<M, M>, M>, "a motor times a motor is a motor");
    static_assert(std::is_same_v<Product<const M &, M &>, M>, "whatever the operands' value categories");
    static_assert(std::is_same_v<Product<M, R>, M> && std::is_same_v<Product<R, M>, M>, "motors and rotors compose to motors");
    static_assert(std::is_same_v<Product<M, Tr>, M> && std::is_same_v<Product<Tr, M>, M>, "motors and translators compose to motors");
    static_assert(std::is_same_v<Product<Tr, R>, M> && std::is_same_v<Product<R, Tr>, M>, "rotors and translators compose to motors");
    static_assert(std::is_same_v<Product<R, R>, R>, "a rotor times a rotor is a rotor");
    static_assert(std::is_same_v<Product<Tr, Tr>, Tr>, "a translator times a translator is a translator");
    static_assert(std::is_same_v<Product<D, D>, D>, "a dilator times a dilator is a dilator");
    static_assert(std::is_same_v<decltype(std::declval<M>().reverse()), M> && std::is_same_v<decltype(std::declval<M>().inverse()), M>,
                  "the reverse and the inverse of a motor are motors");
    static_assert(std::is_same_v<decltype(std::declval<R>().inverse()), R> && std::is_same_v<decltype(std::declval<Tr>().reverse()), Tr>,
                  "the reverse and the inverse of a rotor or translator have its type");
    static_assert(!std::is_base_of_v<detail::MultivectorTag, Product<M, Point<double>>>, "a motor times a point stays a lazy expression");
    static_assert(!std::is_base_of_v<detail::MultivectorTag, Product<M::Base, M::Base>>,
                  "products of general multivectors stay lazy, even with a motor's blades");
}  // namespace closure

TYPED_TEST(Versors, ClosedProductsActAsTheComposedMotions)
{
    using T = TypeParam;
    Random random(11);
    for (int k = 0; k < 200; ++k)
    {
        const Eigen::Isometry3d a = random.isometry(), b = random.isometry();
        const Motor<T> ma = motorOf<T>(a), mb = motorOf<T>(b);
        const Rotor<T> ra = ma.getRotor();
        const Translator<T> tb = mb.getTranslator();
        const Point<T> p(cast<T>(random.vector()));
        const auto check = [&](const auto &composed, const auto &first, const auto &second) {
            // (X Y).apply(P) = X.apply(Y.apply(P)), each side evaluated by another route.
            const Eigen::Matrix<T, 3, 1> lhs = composed.apply(p).getEuclideanPoint();
            const Eigen::Matrix<T, 3, 1> rhs = first.apply(second.apply(p)).getEuclideanPoint();
            return values<T, 3, 1>(Eigen::Matrix<T, 3, 1>(lhs - rhs)).cwiseAbs().maxCoeff();
        };
        ASSERT_LT(check(ma * mb, ma, mb), 50 * tolerance<T>());
        ASSERT_LT(check(ma * ra, ma, ra), 50 * tolerance<T>());
        ASSERT_LT(check(ra * mb, ra, mb), 50 * tolerance<T>());
        ASSERT_LT(check(tb * ra, tb, ra), 50 * tolerance<T>());
        ASSERT_LT(check(ra * tb, ra, tb), 50 * tolerance<T>());
        ASSERT_LT(check(ra * ra, ra, ra), 50 * tolerance<T>());
        ASSERT_LT(check(tb * tb, tb, tb), 50 * tolerance<T>());
        ASSERT_LT(check(ma * ma.inverse(), Motor<T>(), Motor<T>()), 50 * tolerance<T>());
    }
}

TEST(Versors, InverseIsExactForMotorsThatAreNotUnit)
{
    Random random(12);
    for (int k = 0; k < 100; ++k)
    {
        const Motor<double> m = Motor<double>(Motor<double>::Base(motorOf<double>(random.isometry()) * 2.5));
        const Motor<double> product = m * m.inverse();
        ASSERT_LT((product.vector() - Motor<double>().vector()).cwiseAbs().maxCoeff(), 1e-14);
        // ~M is the inverse only for unit motors: here it is off by the factor |M|^2 = 6.25.
        ASSERT_NEAR((m * m.reverse()).get<blades::scalar>(), 6.25, 1e-12);
    }
    EXPECT_THROW((void)Motor<double>(Motor<double>::Base()).inverse(), std::domain_error);
}

TEST(Versors, LogOfSomethingThatIsNoMotionThrows)
{
    const Motor<double> zero{ Motor<double>::Base() };
    EXPECT_THROW((void)zero.log(), std::domain_error);
    Eigen::Matrix<double, 8, 1> translation_only = Eigen::Matrix<double, 8, 1>::Zero();
    translation_only(4) = 1.0;  // e1i alone: the rotor part is zero
    EXPECT_THROW((void)Motor<double>(translation_only).log(), std::domain_error);
    Eigen::Matrix<double, 8, 1> nan = Motor<double>().vector();
    nan(0) = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW((void)Motor<double>(nan).log(), std::domain_error);
    EXPECT_THROW((void)zero.projected(), std::domain_error);
    // A scaled motion is still a motion: its logarithm is that of the unit motor.
    const Motor<double> m = motorOf<double>(Random(13).isometry());
    const Motor<double> scaled(Eigen::Matrix<double, 8, 1>(1e-3 * m.vector()));
    EXPECT_LT((scaled.log().vector() - m.log().vector()).cwiseAbs().maxCoeff(), 1e-13);
}

TEST(Versors, ProjectionOntoTheMotorManifold)
{
    Random random(14);
    const auto motorError = [](const Motor<double> &m) -> Eigen::Matrix<double, 8, 1> { return (m * m.reverse()).vector() - Motor<double>().vector(); };
    for (int k = 0; k < 200; ++k)
    {
        const Motor<double> m = motorOf<double>(random.isometry());
        // A unit motor is (to rounding) its own projection.
        ASSERT_LT((m.projected().vector() - m.vector()).cwiseAbs().maxCoeff(), 1e-15);
        // Off the manifold in both conditions: scaled, and with e123i moved by 0.5.
        Eigen::Matrix<double, 8, 1> off = 1.7 * m.vector();
        off(7) += 0.5;
        const Motor<double> p = Motor<double>(off).projected();
        ASSERT_LT(motorError(p).cwiseAbs().maxCoeff(), 1e-15);
        // The rotor part keeps its direction, and the dual part moves orthogonally to the constraint only
        // (so the projection of the projection is itself).
        ASSERT_LT((p.vector().head<4>() - m.vector().head<4>()).cwiseAbs().maxCoeff(), 1e-15);
        ASSERT_LT((p.projected().vector() - p.vector()).cwiseAbs().maxCoeff(), 1e-15);
    }
}

TEST(Versors, ProjectedCompositionsDoNotDrift)
{
    // 10^6 small random motions composed one after another (a random walk that stays within a few metres):
    // each product rounds, and the rounding accumulates in both conditions of a motor; the projection after
    // each step keeps M ~M = 1 to within 1e-14.
    Random random(15);
    std::vector<Motor<double>> steps;
    for (int k = 0; k < 4096; ++k)
    {
        Eigen::Matrix<double, 6, 1> g;
        g << 1e-2 * random.vector(), 1e-3 * random.vector();
        steps.push_back(Motor<double>::exp(generatorOf<double>(g)));
    }
    std::uniform_int_distribution<std::size_t> pick(0, steps.size() - 1);
    Motor<double> raw, projected;
    double worst = 0.0;
    for (int k = 0; k < 1000000; ++k)
    {
        const Motor<double> &step = steps[pick(random.engine())];
        raw = raw * step;
        projected = (projected * step).projected();
        if (k % 1000 == 999)
        {
            worst = std::max(worst, ((projected * projected.reverse()).vector() - Motor<double>().vector()).cwiseAbs().maxCoeff());
        }
    }
    EXPECT_LT(worst, 1e-14);
    const double drift = ((raw * raw.reverse()).vector() - Motor<double>().vector()).cwiseAbs().maxCoeff();
    EXPECT_GT(drift, worst) << "the unprojected chain should drift more than the projected one";
    // The projected chain is still the same motion as the raw one, to the accumulated rounding.
    EXPECT_LT((values<double, 4, 4>(raw.toTransformationMatrix()) - values<double, 4, 4>(projected.toTransformationMatrix())).cwiseAbs().maxCoeff(),
              1e-9);
}
