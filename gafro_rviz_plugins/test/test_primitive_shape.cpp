// Reading messages into shapes: typed messages keep their meaning, bad ones are refused naming the field,
// and a multivector built by gafro from points is recognised as what it was built as, with Euclidean data
// that matches the points it was built from.
#include <gafro/gafro.hpp>
#include <gafro_ros/conversions.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "../../gafro_ros/test/geometry_messages.hpp"
#include "primitive_shape.hpp"

using namespace gafro_rviz_plugins;
using gafro::Point;

namespace
{
    using gafro_ros_test::pointMsg;
    using gafro_ros_test::vectorMsg;

    template <class M>
    gafro_msgs::Multivector multivector(const M &object, double weight = 1.0)
    {
        return gafro_ros::toMsg(typename M::Base(weight * object.vector()));
    }

    /// Three points on the circle of centre c, unit normal n, radius r (counter-clockwise about n).
    std::array<Point<double>, 3> onCircle(const Vector3 &c, const Vector3 &n, double r)
    {
        const Vector3 u = n.unitOrthogonal();
        const Vector3 v = n.cross(u);
        std::array<Point<double>, 3> p;
        for (int k = 0; k < 3; ++k)
        {
            const double a = 0.4 + 2.1 * k;
            const Vector3 x = c + r * (std::cos(a) * u + std::sin(a) * v);
            p[k] = Point<double>(x.x(), x.y(), x.z());
        }
        return p;
    }

    Point<double> P(const Vector3 &x)
    {
        return Point<double>(x.x(), x.y(), x.z());
    }
}  // namespace

TEST(ReadTyped, FieldsBecomeShapes)
{
    gafro_msgs::Circle circle;
    circle.center = pointMsg(1, 2, 3);
    circle.normal = vectorMsg(0, 0, 2);  // normalised on reading
    circle.radius = 0.5;
    const Reading r = read(circle);
    ASSERT_EQ(r.shapes.size(), 1u);
    ASSERT_TRUE(r.problems.empty());
    const auto &s = std::get<CircleShape>(r.shapes[0]);
    EXPECT_EQ(s.center, Vector3(1, 2, 3));
    EXPECT_EQ(s.normal, Vector3(0, 0, 1));
    EXPECT_EQ(s.radius, 0.5);

    gafro_msgs::Plane plane;
    plane.normal = vectorMsg(0, 3, 4);
    plane.distance = 10;
    const Reading rp = read(plane);
    const auto &p = std::get<PlaneShape>(rp.shapes.at(0));
    EXPECT_LT((p.normal - Vector3(0, 0.6, 0.8)).norm(), 1e-15);
    EXPECT_DOUBLE_EQ(p.distance, 2.0);  // the same points: (3y + 4z = 10) = (0.6y + 0.8z = 2)

    gafro_msgs::Line line;
    line.point = pointMsg(1, 0, 0);
    line.direction = vectorMsg(0, -5, 0);
    const Reading rl = read(line);
    const auto &l = std::get<LineShape>(rl.shapes.at(0));
    EXPECT_EQ(l.direction, Vector3(0, -1, 0));
}

TEST(ReadTyped, BadMessagesAreProblemsNamingTheField)
{
    gafro_msgs::Sphere sphere;
    sphere.radius = std::numeric_limits<double>::quiet_NaN();
    Reading r = read(sphere);
    EXPECT_TRUE(r.shapes.empty());
    ASSERT_EQ(r.problems.size(), 1u);
    EXPECT_NE(r.problems[0].find("gafro_msgs/Sphere.radius"), std::string::npos) << r.problems[0];

    sphere.radius = -0.5;
    r = read(sphere);
    EXPECT_TRUE(r.shapes.empty());
    EXPECT_NE(r.problems.at(0).find("gafro_msgs/Sphere.radius is -0.5: an imaginary sphere"), std::string::npos) << r.problems[0];

    gafro_msgs::Line line;
    line.direction = vectorMsg(0, 0, 0);
    r = read(line);
    EXPECT_TRUE(r.shapes.empty());
    EXPECT_NE(r.problems.at(0).find("gafro_msgs/Line.direction"), std::string::npos) << r.problems[0];

    gafro_msgs::PointPair pair;
    pair.first = pointMsg(1, 1, 1);
    pair.second = pointMsg(1, 1, 1);
    EXPECT_TRUE(read(pair).shapes.empty());

    gafro_msgs::Point p;
    p.position.y = std::numeric_limits<double>::infinity();
    r = read(p);
    EXPECT_NE(r.problems.at(0).find("gafro_msgs/Point.position"), std::string::npos) << r.problems[0];
}

TEST(ReadMultivector, EachPrimitiveIsRecognisedWithTheDataItWasBuiltFrom)
{
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1.5, 1.5);
    auto random = [&] { return Vector3(u(rng), u(rng), u(rng)); };
    for (int trial = 0; trial < 20; ++trial)
    {
        // Any weight, including a negative one, is the same primitive.
        const double weight = trial % 2 ? -2.7 : 0.3;

        const Vector3 x = random();
        Reading r = read(multivector(P(x), weight));
        ASSERT_EQ(r.shapes.size(), 1u) << r.description;
        EXPECT_LT((std::get<PointShape>(r.shapes[0]).position - x).norm(), 1e-9);
        EXPECT_EQ(r.description, "a point (grade 1)");

        const Vector3 a = random(), b = random();
        r = read(multivector(gafro::PointPair<double>(P(a), P(b)), weight));
        ASSERT_EQ(r.shapes.size(), 1u) << r.description;
        const auto &pp = std::get<PointPairShape>(r.shapes[0]);
        EXPECT_LT(std::min((pp.first - a).norm() + (pp.second - b).norm(), (pp.first - b).norm() + (pp.second - a).norm()), 1e-8);
        EXPECT_EQ(r.description, "a point pair (grade 2)");

        r = read(multivector(gafro::Line<double>(P(a), P(b)), weight));
        ASSERT_EQ(r.shapes.size(), 1u) << r.description;
        const auto &l = std::get<LineShape>(r.shapes[0]);
        EXPECT_LT((l.point - a).cross(l.direction).norm(), 1e-9);  // through a and b
        EXPECT_LT((l.point - b).cross(l.direction).norm(), 1e-9);
        EXPECT_EQ(r.description, "a line (grade 3)");

        const Vector3 c = random();
        const Vector3 n = random().normalized();
        const double radius = 0.2 + std::abs(u(rng));
        const auto q = onCircle(c, n, radius);
        r = read(multivector(gafro::Circle<double>(q[0], q[1], q[2]), weight));
        ASSERT_EQ(r.shapes.size(), 1u) << r.description;
        const auto &ci = std::get<CircleShape>(r.shapes[0]);
        EXPECT_LT((ci.center - c).norm(), 1e-8);
        EXPECT_NEAR(ci.radius, radius, 1e-8);
        EXPECT_NEAR(std::abs(ci.normal.dot(n)), 1.0, 1e-8);
        EXPECT_EQ(r.description, "a circle (grade 3)");

        const Vector3 e = random();
        r = read(multivector(gafro::Plane<double>(P(a), P(b), P(e)), weight));
        ASSERT_EQ(r.shapes.size(), 1u) << r.description;
        const auto &pl = std::get<PlaneShape>(r.shapes[0]);
        for (const Vector3 &v : { a, b, e })
        {
            EXPECT_NEAR(pl.normal.dot(v), pl.distance, 1e-8);
        }
        EXPECT_EQ(r.description, "a plane (grade 4)");

        // A sphere through four points of a known sphere.
        std::array<Point<double>, 4> s;
        for (auto &p : s)
        {
            p = P(c + radius * random().normalized());
        }
        r = read(multivector(gafro::Sphere<double>(s[0], s[1], s[2], s[3]), weight));
        ASSERT_EQ(r.shapes.size(), 1u) << r.description;
        const auto &sp = std::get<SphereShape>(r.shapes[0]);
        EXPECT_LT((sp.center - c).norm(), 1e-6);
        EXPECT_NEAR(sp.radius, radius, 1e-6);
        EXPECT_EQ(r.description, "a sphere (grade 4)");
    }
}

TEST(ReadMultivector, DualFormsAndNonPrimitivesSayWhatTheyAre)
{
    // The dual sphere c + (|c|^2 - r^2)/2 ei, written by hand in the null basis (e0 = 1, e1 = 2, e2 = 4, e3 = 8, ei = 16).
    gafro_msgs::Multivector dual;
    dual.blades = { 1, 2, 4, 8, 16 };
    dual.values = { 1, 1, 0, 0, 0.5 * (1 - 0.25) };
    Reading r = read(dual);
    ASSERT_EQ(r.shapes.size(), 1u) << r.description;
    EXPECT_NEAR(std::get<SphereShape>(r.shapes[0]).radius, 0.5, 1e-12);
    EXPECT_NE(r.description.find("dual of a sphere"), std::string::npos);

    // A sphere of 5 mm radius 10 m away is a sphere, not a point.
    dual.blades = { 1, 2, 16 };
    dual.values = { 1, 10, 0.5 * (100 - 0.005 * 0.005) };
    r = read(dual);
    ASSERT_EQ(r.shapes.size(), 1u) << r.description;
    EXPECT_NEAR(std::get<SphereShape>(r.shapes[0]).radius, 0.005, 1e-9);

    // n + d ei: the plane z = 2.
    dual.blades = { 8, 16 };
    dual.values = { 3, 6 };
    r = read(dual);
    ASSERT_EQ(r.shapes.size(), 1u) << r.description;
    EXPECT_NEAR(std::get<PlaneShape>(r.shapes[0]).distance, 2.0, 1e-12);

    // A motor: grades 0, 2, 4.
    const gafro::Motor<double> motor(gafro::Translator<double>(Vector3(1, 2, 3)), gafro::Rotor<double>(Eigen::Quaterniond(0.8, 0.6, 0, 0)));
    r = read(gafro_ros::toMsg(static_cast<const gafro::Motor<double>::Base &>(motor)));
    EXPECT_TRUE(r.shapes.empty());
    EXPECT_NE(r.description.find("mixed grades (0, 2"), std::string::npos) << r.description;
    EXPECT_NE(r.description.find("versor"), std::string::npos) << r.description;

    // A Euclidean bivector squares to a negative number: no real point pair.
    gafro_msgs::Multivector bivector;
    bivector.blades = { 6 };
    bivector.values = { 1 };
    r = read(bivector);
    EXPECT_TRUE(r.shapes.empty());
    EXPECT_NE(r.description.find("not a real point pair"), std::string::npos) << r.description;

    // A generic grade-3 element is no blade: neither line nor circle.
    gafro_msgs::Multivector trivector;
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int b = 0; b < 32; ++b)
    {
        if (std::popcount(static_cast<unsigned>(b)) == 3)
        {
            trivector.blades.push_back(static_cast<std::uint8_t>(b));
            trivector.values.push_back(u(rng));
        }
    }
    r = read(trivector);
    EXPECT_TRUE(r.shapes.empty());
    EXPECT_NE(r.description.find("neither a line nor a circle"), std::string::npos) << r.description;

    gafro_msgs::Multivector zero;
    EXPECT_TRUE(read(zero).shapes.empty());
    EXPECT_NE(read(zero).description.find("zero multivector"), std::string::npos);

    gafro_msgs::Multivector bad;
    bad.blades = { 40 };
    bad.values = { 1 };
    r = read(bad);
    EXPECT_TRUE(r.shapes.empty());
    EXPECT_NE(r.problems.at(0).find("blades[0]"), std::string::npos) << r.problems[0];

    // An imaginary sphere (the sphere of points at squared distance -1 from the origin).
    dual.blades = { 1, 16 };
    dual.values = { 1, 0.5 };
    r = read(dual);
    EXPECT_TRUE(r.shapes.empty());
    EXPECT_NE(r.description.find("imaginary sphere"), std::string::npos) << r.description;
}

TEST(ReadPrimitives, EveryListIsReadAndProblemsNameTheElement)
{
    gafro_msgs::Primitives message;
    message.points.resize(2);
    message.spheres.resize(2);
    message.spheres[0].radius = 1;
    message.spheres[1].radius = std::numeric_limits<double>::quiet_NaN();
    message.multivectors.push_back(multivector(P(Vector3(1, 2, 3))));
    const Reading r = read(message);
    EXPECT_EQ(r.shapes.size(), 4u);
    ASSERT_EQ(r.problems.size(), 1u);
    EXPECT_EQ(r.problems[0].rfind("spheres[1]: gafro_msgs/Sphere.radius", 0), 0u) << r.problems[0];
    EXPECT_STREQ(kindName(r.shapes[3]), "point");
    EXPECT_STREQ(kindName(r.shapes[2]), "sphere");
}

// The fuzz target rviz_messages (fuzz/harnesses/rviz_messages.cpp, compiled into this suite): its contract holds on every
// input of its corpus and on every input that ever broke it (fuzz/regressions/rviz_messages); scripts/run_fuzzers.sh
// runs the long campaigns.
#include "../../fuzz/harnesses/rviz_messages.cpp"
#include "../../fuzz/harnesses/replay.hpp"

GAFRO_FUZZ_REPLAY_TEST(TheDisplaysReadingKeepsItsContractOnTheCorpusAndEveryRegression, "rviz_messages")
