// Conversions, tf2 and joint states: round trips, the meaning of the fields, and every bad input.
#include "geometry_messages.hpp"
#include <gafro/gafro.hpp>
#include <gafro/physics/Twist.hxx>
#include <gafro_ros/conversions.hpp>
#include <gafro_ros/joint_state.hpp>
#include <gafro_ros/tf2.hpp>
#include <gtest/gtest.h>
#include <random>
#include <tf2_ros/buffer.h>

using namespace gafro;
using gafro_ros::fromMsg;
using gafro_ros::toMsg;

namespace
{
    using Vector3 = Eigen::Vector3d;

    struct Random
    {
        std::mt19937_64 rng{ 7 };
        std::uniform_real_distribution<double> u{ -2.0, 2.0 };

        Vector3 vector()
        {
            return Vector3(u(rng), u(rng), u(rng));
        }
        Vector3 unit()
        {
            Vector3 v;
            do
            {
                v = vector();
            } while (v.norm() < 0.1);
            return v.normalized();
        }
        double positive()
        {
            return 0.05 + std::abs(u(rng));
        }
        Motor<double> motor()
        {
            const Eigen::Quaterniond q(Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng)).normalized());
            return Motor<double>(Translator<double>(vector()), Rotor<double>(q));
        }
    };

    Vector3 position(const geometry_msgs::Point &p)
    {
        return Vector3(p.x, p.y, p.z);
    }
    Vector3 position(const geometry_msgs::Vector3 &p)
    {
        return Vector3(p.x, p.y, p.z);
    }

    /// max |a - s b| for the s > 0 that best matches b to a: primitives are equal up to a positive weight.
    template <class M>
    double differenceUpToPositiveScale(const M &a, const M &b)
    {
        const auto x = a.vector(), y = b.vector();
        const double s = x.dot(y) / y.dot(y);
        EXPECT_GT(s, 0) << "opposite orientations";
        return (x - s * y).cwiseAbs().maxCoeff() / x.cwiseAbs().maxCoeff();
    }

    using gafro_ros_test::pointMsg;
    using gafro_ros_test::vectorMsg;

    /// Expects fromMsg to throw std::invalid_argument whose message contains `field`.
    template <class Primitive, class Message>
    void expectRejected(const Message &message, const std::string &field)
    {
        Primitive p;
        try
        {
            fromMsg(message, p);
            ADD_FAILURE() << "accepted a message with a bad " << field;
        }
        catch (const std::invalid_argument &e)
        {
            EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
        }
    }

    constexpr int samples = 10000;
    constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();
    constexpr double inf = std::numeric_limits<double>::infinity();
}  // namespace

TEST(Conversions, FieldsMeanWhatTheMessagesSay)
{
    Random r;
    for (int k = 0; k < 1000; ++k)
    {
        const Vector3 a = r.vector(), b = r.vector(), c = r.vector();
        // Point: the position.
        EXPECT_LT((position(toMsg(Point<double>(a)).position) - a).norm(), 1e-14);
        // Sphere from centre c and radius r gives c and r.
        const double radius = r.positive();
        const gafro_msgs::Sphere sphere = toMsg(Sphere<double>(Point<double>(c), radius));
        EXPECT_LT((position(sphere.center) - c).norm(), 1e-12);
        EXPECT_NEAR(sphere.radius, radius, 1e-12);
        // Point pair: its two points, in order.
        const gafro_msgs::PointPair pair = toMsg(PointPair<double>(Point<double>(a), Point<double>(b)));
        EXPECT_LT((position(pair.first) - a).norm(), 1e-10);
        EXPECT_LT((position(pair.second) - b).norm(), 1e-10);
        // Line through a and b: the point closest to the origin and the unit direction from a to b.
        const gafro_msgs::Line line = toMsg(Line<double>(Point<double>(a), Point<double>(b)));
        const Vector3 d = (b - a).normalized();
        const Vector3 closest = a - a.dot(d) * d;
        EXPECT_LT((position(line.point) - closest).norm(), 1e-12);
        EXPECT_LT((position(line.direction) - d).norm(), 1e-12);
        // Plane through a, b, c: the right-hand normal and n.x = distance for its points.
        const gafro_msgs::Plane plane = toMsg(Plane<double>(Point<double>(a), Point<double>(b), Point<double>(c)));
        const Vector3 n = (b - a).cross(c - a).normalized();
        EXPECT_LT((position(plane.normal) - n).norm(), 1e-10);
        EXPECT_NEAR(plane.distance, n.dot(a), 1e-10);
        // Circle through a, b, c: the circumcentre, the right-hand normal, the circumradius.
        const Vector3 ab = b - a, ac = c - a, w = ab.cross(ac);
        const Vector3 centre = a + (ac.squaredNorm() * w.cross(ab) + ab.squaredNorm() * ac.cross(w)) / (2 * w.squaredNorm());
        const gafro_msgs::Circle circle = toMsg(Circle<double>(Point<double>(a), Point<double>(b), Point<double>(c)));
        const double scale = 1 + centre.norm();
        EXPECT_LT((position(circle.center) - centre).norm(), 1e-9 * scale * scale);
        EXPECT_LT((position(circle.normal) - n).norm(), 1e-10);
        EXPECT_NEAR(circle.radius, (centre - a).norm(), 1e-9 * scale * scale);
    }
}

TEST(Conversions, MessagesRoundTripWithinOneInATrillion)
{
    Random r;
    for (int k = 0; k < samples; ++k)
    {
        // message -> gafro -> message
        gafro_msgs::Point point;
        point.position = pointMsg(r.u(r.rng), r.u(r.rng), r.u(r.rng));
        Point<double> p;
        fromMsg(point, p);
        ASSERT_LT((position(toMsg(p).position) - position(point.position)).norm(), 1e-12);

        // Two points at least 0.5 apart (closer pairs lose digits to the squared distance they are decoded from).
        gafro_msgs::PointPair pair;
        const Vector3 first = r.vector();
        const Vector3 second = first + (0.5 + std::abs(r.u(r.rng))) * r.unit();
        pair.first = pointMsg(first.x(), first.y(), first.z());
        pair.second = pointMsg(second.x(), second.y(), second.z());
        PointPair<double> pp;
        fromMsg(pair, pp);
        const gafro_msgs::PointPair pair2 = toMsg(pp);
        ASSERT_LT((position(pair2.first) - first).norm(), 1e-12) << k;
        ASSERT_LT((position(pair2.second) - second).norm(), 1e-12) << k;

        // Twists, wrenches and multivectors are copied: exactly.
        const Twist<double> twist(r.vector(), r.vector());
        Twist<double> twist2;
        fromMsg(toMsg(twist), twist2);
        ASSERT_EQ(twist2.vector(), twist.vector());
        const Wrench<double> wrench(r.vector(), r.vector());
        Wrench<double> wrench2;
        fromMsg(toMsg(wrench), wrench2);
        ASSERT_EQ(wrench2.vector(), wrench.vector());
        const Motor<double> motor = r.motor();
        Motor<double> motor2;
        fromMsg(toMsg(static_cast<const Motor<double>::Base &>(motor)), motor2);
        ASSERT_EQ(motor2.vector(), motor.vector());

        gafro_msgs::Line line;
        const Vector3 d = r.unit();
        const Vector3 q = r.vector();
        line.point = pointMsg(0, 0, 0);
        const Vector3 closest = q - q.dot(d) * d;
        line.point = pointMsg(closest.x(), closest.y(), closest.z());
        line.direction = vectorMsg(d.x(), d.y(), d.z());
        Line<double> l;
        fromMsg(line, l);
        const gafro_msgs::Line line2 = toMsg(l);
        ASSERT_LT((position(line2.point) - closest).norm(), 1e-12);
        ASSERT_LT((position(line2.direction) - d).norm(), 1e-12);

        gafro_msgs::Plane plane;
        const Vector3 n = r.unit();
        plane.normal = vectorMsg(n.x(), n.y(), n.z());
        plane.distance = r.u(r.rng);
        Plane<double> e;
        fromMsg(plane, e);
        const gafro_msgs::Plane plane2 = toMsg(e);
        ASSERT_LT((position(plane2.normal) - n).norm(), 1e-12);
        ASSERT_NEAR(plane2.distance, plane.distance, 1e-12);

        // Spheres and circles, real and imaginary (negative radius).
        for (const double sign : { 1.0, -1.0 })
        {
            gafro_msgs::Sphere sphere;
            const Vector3 c = r.vector();
            sphere.center = pointMsg(c.x(), c.y(), c.z());
            sphere.radius = sign * r.positive();
            Sphere<double> s;
            fromMsg(sphere, s);
            const gafro_msgs::Sphere sphere2 = toMsg(s);
            ASSERT_LT((position(sphere2.center) - c).norm(), 1e-12);
            ASSERT_NEAR(sphere2.radius, sphere.radius, 1e-12);

            gafro_msgs::Circle circle;
            const Vector3 m = r.unit();
            circle.center = sphere.center;
            circle.normal = vectorMsg(m.x(), m.y(), m.z());
            circle.radius = sign * r.positive();
            Circle<double> o;
            fromMsg(circle, o);
            const gafro_msgs::Circle circle2 = toMsg(o);
            ASSERT_LT((position(circle2.center) - c).norm(), 1e-12) << k;
            ASSERT_LT((position(circle2.normal) - m).norm(), 1e-12) << k;
            ASSERT_NEAR(circle2.radius, circle.radius, 1e-12) << k;
        }
    }
}

TEST(Conversions, PrimitivesRoundTripUpToTheirWeight)
{
    Random r;
    for (int k = 0; k < samples; ++k)
    {
        const Point<double> a(r.vector()), b(r.vector()), c(r.vector());
        const auto round = [](const auto &x) {
            std::decay_t<decltype(x)> y;
            fromMsg(toMsg(x), y);
            return y;
        };
        ASSERT_LT(differenceUpToPositiveScale(a, round(a)), 1e-12);
        const PointPair<double> pp(a, b);
        ASSERT_LT(differenceUpToPositiveScale(pp, round(pp)), 1e-10);
        const Line<double> l(a, b);
        ASSERT_LT(differenceUpToPositiveScale(l, round(l)), 1e-12);
        const Plane<double> e(a, b, c);
        ASSERT_LT(differenceUpToPositiveScale(e, round(e)), 1e-10);
        const Sphere<double> s(Point<double>(r.vector()), r.positive());
        ASSERT_LT(differenceUpToPositiveScale(s, round(s)), 1e-12);
        const Circle<double> o(a, b, c);
        ASSERT_LT(differenceUpToPositiveScale(o, round(o)), 1e-8);
    }
}

TEST(Conversions, MultivectorsTravelExactly)
{
    Random r;
    const Motor<double> m = r.motor();
    const gafro_msgs::Multivector message = toMsg(static_cast<const Motor<double>::Base &>(m));
    EXPECT_EQ(message.blades, (std::vector<std::uint8_t>{ 0, 6, 10, 12, 18, 20, 24, 30 }));  // scalar, e12, e13, e23, e1i, e2i, e3i, e123i
    Motor<double> back;
    fromMsg(message, back);
    EXPECT_EQ(back.vector(), m.vector());
    // Any multivector with blades of the type's, in any order; listed zeros of other blades are accepted.
    gafro_msgs::Multivector point;
    point.blades = { 16, 2, 1, 31 };
    point.values = { 0.5, 3.0, 1.0, 0.0 };
    Point<double> p;
    fromMsg(point, p);
    EXPECT_EQ(p.vector(), (Eigen::Matrix<double, 5, 1>() << 1.0, 3.0, 0, 0, 0.5).finished());
    // Blades the type does not have.
    point.values[3] = 1e-300;
    expectRejected<Point<double>>(point, "blade 31");
    gafro_msgs::Multivector bad;
    bad.blades = { 1, 2 };
    bad.values = { 1.0 };
    expectRejected<Point<double>>(bad, "blades[] has 2 entries and values[] 1");
    bad.values = { 1.0, not_a_number };
    expectRejected<Point<double>>(bad, "values[1]");
    bad.blades = { 1, 1 };
    bad.values = { 1.0, 2.0 };
    expectRejected<Point<double>>(bad, "a second time");
    bad.blades = { 1, 32 };
    expectRejected<Point<double>>(bad, "blades[1] is 32");
}

TEST(Conversions, BadMessagesAreRejectedNamingTheField)
{
    gafro_msgs::Point point;
    point.position = pointMsg(not_a_number, 0, 0);
    expectRejected<Point<double>>(point, "gafro_msgs/Point.position");
    gafro_msgs::PointPair pair;
    pair.first = pointMsg(0, 0, 0);
    pair.second = pointMsg(0, inf, 0);
    expectRejected<PointPair<double>>(pair, "gafro_msgs/PointPair.second");
    pair.second = pair.first;
    expectRejected<PointPair<double>>(pair, "the same point");
    gafro_msgs::Line line;
    line.direction = vectorMsg(0, 0, 0);
    expectRejected<Line<double>>(line, "gafro_msgs/Line.direction");
    line.direction = vectorMsg(1, 0, 0);
    line.point = pointMsg(0, not_a_number, 0);
    expectRejected<Line<double>>(line, "gafro_msgs/Line.point");
    gafro_msgs::Circle circle;
    circle.normal = vectorMsg(0, 0, 0);
    circle.radius = 1;
    expectRejected<Circle<double>>(circle, "gafro_msgs/Circle.normal");
    circle.normal = vectorMsg(0, 0, 1);
    circle.radius = inf;
    expectRejected<Circle<double>>(circle, "gafro_msgs/Circle.radius");
    gafro_msgs::Plane plane;
    expectRejected<Plane<double>>(plane, "gafro_msgs/Plane.normal");
    plane.normal = vectorMsg(0, 0, 1);
    plane.distance = not_a_number;
    expectRejected<Plane<double>>(plane, "gafro_msgs/Plane.distance");
    gafro_msgs::Sphere sphere;
    sphere.radius = not_a_number;
    expectRejected<Sphere<double>>(sphere, "gafro_msgs/Sphere.radius");
    geometry_msgs::Pose pose;
    pose.orientation.w = 0;
    expectRejected<Motor<double>>(pose, "geometry_msgs/Pose.orientation");
    pose.orientation.w = 1;
    pose.position.x = not_a_number;
    expectRejected<Motor<double>>(pose, "geometry_msgs/Pose.position");
    geometry_msgs::Transform transform;
    transform.rotation.w = not_a_number;
    expectRejected<Motor<double>>(transform, "geometry_msgs/Transform.rotation");
    geometry_msgs::Twist twist;
    twist.angular.z = inf;
    expectRejected<Twist<double>>(twist, "geometry_msgs/Twist.angular");
    geometry_msgs::Wrench wrench;
    wrench.force.x = not_a_number;
    expectRejected<Wrench<double>>(wrench, "geometry_msgs/Wrench.force");
}

TEST(Conversions, NonUnitDirectionsAndQuaternionsAreNormalised)
{
    gafro_msgs::Line line;
    line.direction = vectorMsg(0, 0, 5);
    line.point = pointMsg(1, 0, 0);
    Line<double> l;
    fromMsg(line, l);
    EXPECT_LT((l.getDirection() - Vector3::UnitZ()).norm(), 1e-15);
    EXPECT_LT((l.getClosestPointToOrigin() - Vector3::UnitX()).norm(), 1e-15);
    geometry_msgs::Pose pose;
    pose.orientation.w = 2;  // the identity, not normalised
    pose.orientation.z = 2;  // together: 90 degrees about z
    Motor<double> m;
    fromMsg(pose, m);
    EXPECT_LT((m.apply(Point<double>(1, 0, 0)).getEuclideanPoint() - Vector3(0, 1, 0)).norm(), 1e-15);
}

TEST(Conversions, MotorsAsPosesAndTransformsMatchEigen)
{
    Random r;
    for (int k = 0; k < 1000; ++k)
    {
        const Motor<double> m = r.motor();
        const geometry_msgs::Pose pose = toMsg(m);
        // Independent: the pose applied by Eigen to a point equals the motor's sandwich.
        const Eigen::Isometry3d iso = Eigen::Translation3d(pose.position.x, pose.position.y, pose.position.z) *
                                      Eigen::Quaterniond(pose.orientation.w, pose.orientation.x, pose.orientation.y, pose.orientation.z);
        const Vector3 x = r.vector();
        ASSERT_LT((iso * x - m.apply(Point<double>(x)).getEuclideanPoint()).norm(), 1e-12);
        Motor<double> back;
        fromMsg(pose, back);
        ASSERT_LT(std::min((back.vector() - m.vector()).norm(), (back.vector() + m.vector()).norm()), 1e-12);
        geometry_msgs::Transform t;
        toMsg(m, t);
        fromMsg(t, back);
        ASSERT_LT(std::min((back.vector() - m.vector()).norm(), (back.vector() + m.vector()).norm()), 1e-12);
    }
}

TEST(Conversions, TwistsAndWrenchesKeepLinearAndAngular)
{
    const Twist<double> twist(Vector3(1, 2, 3), Vector3(4, 5, 6));
    const geometry_msgs::Twist t = toMsg(twist);
    EXPECT_EQ(position(t.angular), Vector3(1, 2, 3));
    EXPECT_EQ(position(t.linear), Vector3(4, 5, 6));
    Twist<double> back;
    fromMsg(t, back);
    EXPECT_EQ(back.vector(), twist.vector());
    const Wrench<double> wrench(Vector3(1, 2, 3), Vector3(4, 5, 6));
    const geometry_msgs::Wrench w = toMsg(wrench);
    EXPECT_EQ(position(w.torque), Vector3(1, 2, 3));
    EXPECT_EQ(position(w.force), Vector3(4, 5, 6));
    Wrench<double> wback;
    fromMsg(w, wback);
    EXPECT_EQ(wback.vector(), wrench.vector());
}

TEST(Conversions, ImaginaryPointPairsHaveNoTypedMessage)
{
    // The pair of a sphere and a line that misses it: imaginary.
    const Sphere<double> s(Point<double>(), 1.0);
    const Line<double> l(Point<double>(0, 0, 2), Point<double>(1, 0, 2));
    const PointPair<double> pp(meet(s, l));
    EXPECT_THROW((void)toMsg(pp), std::domain_error);
}

namespace
{
    geometry_msgs::TransformStamped transformMsg(const Motor<double> &m, const std::string &parent, const std::string &child)
    {
        geometry_msgs::TransformStamped t;
        t.header.frame_id = parent;
        t.child_frame_id = child;
        t.header.stamp = ros::Time(10);
        gafro_ros::toMsg(m, t.transform);
        return t;
    }
}  // namespace

TEST(Tf2, DoTransformEqualsMotorApply)
{
    Random r;
    for (int k = 0; k < 200; ++k)
    {
        const Motor<double> m = r.motor();
        const geometry_msgs::TransformStamped t = transformMsg(m, "world", "sensor");
        const Point<double> a(r.vector()), b(r.vector()), c(r.vector());
        gafro_msgs::SphereStamped sphere, moved;
        sphere.header.frame_id = "sensor";
        sphere.sphere = toMsg(Sphere<double>(a, 0.3));
        tf2::doTransform(sphere, moved, t);
        EXPECT_EQ(moved.header.frame_id, "world");
        EXPECT_EQ(moved.header.stamp, ros::Time(10));
        const gafro_msgs::Sphere expected = toMsg(Sphere<double>(m.apply(Sphere<double>(a, 0.3))));
        ASSERT_LT((position(moved.sphere.center) - position(expected.center)).norm(), 1e-12);
        ASSERT_NEAR(moved.sphere.radius, 0.3, 1e-12);

        gafro_msgs::CircleStamped circle, circle_moved;
        circle.circle = toMsg(Circle<double>(a, b, c));
        tf2::doTransform(circle, circle_moved, t);
        const Circle<double> circle_expected = m.apply(Circle<double>(a, b, c));
        ASSERT_LT((position(circle_moved.circle.center) - circle_expected.getCenter()).norm(), 1e-8);
        ASSERT_LT((position(circle_moved.circle.normal) - circle_expected.getNormal()).norm(), 1e-10);

        ASSERT_NEAR(circle_moved.circle.radius, circle.circle.radius, 1e-9 * (1 + circle.circle.radius));

        // Independent of gafro: Eigen's isometry of the transform message.
        const auto &q = t.transform.rotation;
        const Eigen::Isometry3d iso = Eigen::Translation3d(position(t.transform.translation)) * Eigen::Quaterniond(q.w, q.x, q.y, q.z);

        gafro_msgs::LineStamped line, line_moved;
        line.line = toMsg(Line<double>(a, b));
        tf2::doTransform(line, line_moved, t);
        const Vector3 direction = iso.linear() * (b.getEuclideanPoint() - a.getEuclideanPoint()).normalized();
        const Vector3 through = iso * a.getEuclideanPoint();
        ASSERT_LT((position(line_moved.line.direction) - direction).norm(), 1e-12);
        ASSERT_LT((position(line_moved.line.point) - (through - through.dot(direction) * direction)).norm(), 1e-12);

        gafro_msgs::PlaneStamped plane, plane_moved;
        plane.plane = toMsg(Plane<double>(a, b, c));
        tf2::doTransform(plane, plane_moved, t);
        const Vector3 normal = iso.linear() * position(plane.plane.normal);
        ASSERT_LT((position(plane_moved.plane.normal) - normal).norm(), 1e-10);
        ASSERT_NEAR(plane_moved.plane.distance, normal.dot(iso * a.getEuclideanPoint()), 1e-10);

        gafro_msgs::PointStamped point, point_moved;
        point.point = toMsg(a);
        tf2::doTransform(point, point_moved, t);
        ASSERT_LT((position(point_moved.point.position) - iso * a.getEuclideanPoint()).norm(), 1e-12);

        gafro_msgs::PointPairStamped pair, pair_moved;
        pair.point_pair = toMsg(PointPair<double>(a, b));
        tf2::doTransform(pair, pair_moved, t);
        ASSERT_LT((position(pair_moved.point_pair.first) - iso * a.getEuclideanPoint()).norm(), 1e-9);
        ASSERT_LT((position(pair_moved.point_pair.second) - iso * b.getEuclideanPoint()).norm(), 1e-9);

        // A multivector of mixed grades moves grade by grade: a point plus a line.
        gafro_msgs::MultivectorStamped mv, mv_moved;
        const Line<double> line_ab(a, b);
        const gafro_msgs::Multivector line_blades = toMsg(static_cast<const Line<double>::Base &>(line_ab));
        mv.multivector = toMsg(static_cast<const Point<double>::Base &>(a));
        mv.multivector.blades.insert(mv.multivector.blades.end(), line_blades.blades.begin(), line_blades.blades.end());
        mv.multivector.values.insert(mv.multivector.values.end(), line_blades.values.begin(), line_blades.values.end());
        tf2::doTransform(mv, mv_moved, t);
        const Eigen::Matrix<double, 32, 1> all = gafro_ros::coefficients(mv_moved.multivector);
        const Point<double> pm = m.apply(a);
        const Line<double> lm = m.apply(line_ab);
        for (int i = 0; i < 5; ++i)
        {
            ASSERT_NEAR(all(Point<double>::bladeList()[i]), pm.vector()(i), 1e-12);
        }
        for (int i = 0; i < 6; ++i)
        {
            ASSERT_NEAR(all(Line<double>::bladeList()[i]), lm.vector()(i), 1e-12);
        }
        EXPECT_EQ(mv_moved.multivector.blades.size(), 5u + 10u);  // every blade of grades 1 (5) and 3 (10)
        for (const int blade : { 7, 11, 13, 14 })  // the grade-3 blades without ei, which a moved line has not
        {
            ASSERT_NEAR(all(blade), 0.0, 1e-12);
        }

        // Grades 2 and 4 of a multivector: a point pair and a sphere.
        gafro_msgs::MultivectorStamped pair_sphere, pair_sphere_moved;
        const PointPair<double> pp(a, b);
        const Sphere<double> ball(c, 0.4);
        pair_sphere.multivector = toMsg(static_cast<const PointPair<double>::Base &>(pp));
        const gafro_msgs::Multivector ball_blades = toMsg(static_cast<const Sphere<double>::Base &>(ball));
        pair_sphere.multivector.blades.insert(pair_sphere.multivector.blades.end(), ball_blades.blades.begin(), ball_blades.blades.end());
        pair_sphere.multivector.values.insert(pair_sphere.multivector.values.end(), ball_blades.values.begin(), ball_blades.values.end());
        tf2::doTransform(pair_sphere, pair_sphere_moved, t);
        const Eigen::Matrix<double, 32, 1> moved_blades = gafro_ros::coefficients(pair_sphere_moved.multivector);
        const PointPair<double> ppm = m.apply(pp);
        const Sphere<double> ballm = m.apply(ball);
        for (int i = 0; i < PointPair<double>::size; ++i)
        {
            ASSERT_NEAR(moved_blades(PointPair<double>::bladeList()[i]), ppm.vector()(i), 1e-12);
        }
        for (int i = 0; i < Sphere<double>::size; ++i)
        {
            ASSERT_NEAR(moved_blades(Sphere<double>::bladeList()[i]), ballm.vector()(i), 1e-12);
        }

        // In and out may be one message.
        gafro_msgs::SphereStamped same = sphere;
        tf2::doTransform(same, same, t);
        ASSERT_EQ(same.header.frame_id, "world");
        ASSERT_LT((position(same.sphere.center) - position(expected.center)).norm(), 1e-12);
    }
}

TEST(Tf2, BufferTransformWorksForStampedPrimitives)
{
    tf2_ros::Buffer buffer;
    const Motor<double> m(Translator<double>(Vector3(1, 2, 3)), Rotor<double>::fromAxisAngle(Vector3::UnitZ(), M_PI / 2));
    buffer.setTransform(transformMsg(m, "world", "sensor"), "test", true);
    gafro_msgs::SphereStamped sphere;
    sphere.header.frame_id = "sensor";
    sphere.header.stamp = ros::Time(0);
    sphere.sphere.center = pointMsg(1, 0, 0);
    sphere.sphere.radius = 0.5;
    const gafro_msgs::SphereStamped world = buffer.transform(sphere, "world");
    EXPECT_EQ(world.header.frame_id, "world");
    EXPECT_LT((position(world.sphere.center) - Vector3(1, 3, 3)).norm(), 1e-12);  // (1, 0, 0) turned to (0, 1, 0), moved by (1, 2, 3)
    EXPECT_NEAR(world.sphere.radius, 0.5, 1e-12);
    gafro_msgs::PrimitivesStamped scene;
    scene.header = sphere.header;
    scene.primitives.spheres.push_back(sphere.sphere);
    scene.primitives.points.push_back(toMsg(Point<double>(0, 0, 1)));
    const gafro_msgs::PrimitivesStamped scene_world = buffer.transform(scene, "world");
    EXPECT_LT((position(scene_world.primitives.points[0].position) - Vector3(1, 2, 4)).norm(), 1e-12);
    EXPECT_LT((position(scene_world.primitives.spheres[0].center) - Vector3(1, 3, 3)).norm(), 1e-12);
}

TEST(JointState, ByNameInAnyOrder)
{
    sensor_msgs::JointState message;
    message.name = { "c", "extra", "a", "b" };
    message.position = { 3, 99, 1, 2 };
    const Eigen::VectorXd q = gafro_ros::fromJointState(message, { "a", "b", "c" });
    EXPECT_EQ(q, Eigen::Vector3d(1, 2, 3));
    Eigen::Matrix<double, 3, 1> fixed;
    gafro_ros::fromJointState<3>(message, { "a", "b", "c" }, fixed);
    EXPECT_EQ(fixed, Eigen::Vector3d(1, 2, 3));
    const sensor_msgs::JointState back = gafro_ros::toJointState({ "a", "b", "c" }, q);
    EXPECT_EQ(back.name, (std::vector<std::string>{ "a", "b", "c" }));
    EXPECT_EQ(back.position, (std::vector<double>{ 1, 2, 3 }));
}

TEST(JointState, BadStatesNameTheProblem)
{
    const auto expectMessage = [](const sensor_msgs::JointState &m, const std::vector<std::string> &names, const std::string &part) {
        try
        {
            gafro_ros::fromJointState(m, names);
            ADD_FAILURE() << "accepted; expected: " << part;
        }
        catch (const std::invalid_argument &e)
        {
            EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
        }
    };
    sensor_msgs::JointState m;
    m.name = { "a", "b" };
    m.position = { 1, 2 };
    expectMessage(m, { "a", "c" }, "no position for joint 'c' (the message has 'a', 'b')");
    m.position = { 1 };
    expectMessage(m, { "a" }, "name[] has 2 entries and position[] 1");
    m.name = { "a", "a" };
    m.position = { 1, 2 };
    expectMessage(m, { "a" }, "joint 'a' is listed twice");
    m.name = { "a", "b" };
    m.position = { not_a_number, 2 };
    expectMessage(m, { "a" }, "the position of joint 'a' is nan");
    Eigen::Matrix<double, 2, 1> q;
    m.position = { 1, 2 };
    EXPECT_THROW((void)gafro_ros::fromJointState<2>(m, { "a" }, q), std::invalid_argument);
}

int main(int argc, char **argv)
{
    testing::InitGoogleTest(&argc, argv);
    ros::Time::init();
    return RUN_ALL_TESTS();
}

// Finite values whose squares overflow (found by the ros_messages fuzz target): refused, never infinities.
TEST(Conversions, ValuesTooLargeForAFinitePrimitiveAreRefused)
{
    gafro_msgs::Sphere sphere;
    sphere.center.z = -2.7e154;
    sphere.radius = 0.5;
    gafro::Sphere<double> s;
    try
    {
        gafro_ros::fromMsg(sphere, s);
        ADD_FAILURE() << "a sphere about (0, 0, -2.7e154) was accepted";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_EQ(std::string(e.what()).rfind("gafro_msgs/Sphere: the values are too large for a finite gafro_msgs/Sphere", 0), 0u) << e.what();
    }
    gafro_msgs::Point point;
    point.position.x = 1e160;
    gafro::Point<double> p;
    EXPECT_THROW(gafro_ros::fromMsg(point, p), std::invalid_argument);
    point.position.x = 1e100;  // large, still representable
    gafro_ros::fromMsg(point, p);
    EXPECT_TRUE(p.vector().allFinite());
}

// A plane's normal of any length: the points with normal . x = distance (found by the rviz_messages fuzz target,
// where the displays and fromMsg read a non-unit normal differently). (0, 3, 4) . x = 10 is (0, 0.6, 0.8) . x = 2.
TEST(Conversions, APlaneOfANonUnitNormalIsThePlaneOfItsEquation)
{
    gafro_msgs::Plane message;
    message.normal.y = 3;
    message.normal.z = 4;
    message.distance = 10;
    gafro::Plane<double> plane;
    gafro_ros::fromMsg(message, plane);
    const gafro_msgs::Plane back = gafro_ros::toMsg(plane);
    EXPECT_NEAR(back.normal.y, 0.6, 1e-15);
    EXPECT_NEAR(back.normal.z, 0.8, 1e-15);
    EXPECT_NEAR(back.distance, 2.0, 1e-15);
    message.normal.y = 3e-320;
    message.normal.z = 0;
    message.distance = 1e300;
    EXPECT_THROW(gafro_ros::fromMsg(message, plane), std::invalid_argument);
}

// The fuzz target ros_messages (fuzz/harnesses/ros_messages.cpp, compiled into this suite): its contract holds on every
// input of its corpus and on every input that ever broke it (fuzz/regressions/ros_messages); scripts/run_fuzzers.sh
// runs the long campaigns.
#include "../../fuzz/harnesses/ros_messages.cpp"
#include "../../fuzz/harnesses/replay.hpp"

GAFRO_FUZZ_REPLAY_TEST(EveryFromMsgKeepsItsContractOnTheCorpusAndEveryRegression, "ros_messages")
