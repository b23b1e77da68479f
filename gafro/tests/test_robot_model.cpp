// Systems built in code and from files: validation, robot-file errors, Jacobians against finite
// differences, and dynamics against closed forms.
#include <gafro/robot.hpp>
#include <gtest/gtest.h>
#include <unistd.h>

using namespace gafro;

namespace
{
    Link<double> link(const std::string &name, double mass = 1.0, const Eigen::Vector3d &com = Eigen::Vector3d(0.5, 0, 0), double tensor = 0.01)
    {
        Link<double> l(name);
        l.setInertia(Inertia<double>(mass, com, Eigen::Matrix3d::Identity() * tensor));
        return l;
    }

    Joint<double> revolute(const std::string &name, const std::string &parent, const std::string &child, const Eigen::Vector3d &offset)
    {
        RevoluteJoint<double> j(name);
        j.setParentLink(parent);
        j.setChildLink(child);
        j.setAxis(Eigen::Vector3d::UnitZ());
        j.setFrame(Motor<double>(Translator<double>(offset)));
        j.setLimits(JointLimits<double>{ -3.0, 3.0, 1.0, 1.0 });
        return j;
    }

    /// A planar two-link arm in the x-y plane: links of length 1, point-like masses m at their tips
    /// (tiny inertia), joints about z.
    System<double> planarArm()
    {
        System<double> s("planar");
        s.addLink(link("base", 0.0, Eigen::Vector3d::Zero(), 0.0));
        s.addLink(link("upper", 2.0, Eigen::Vector3d(1, 0, 0)));
        s.addLink(link("lower", 1.0, Eigen::Vector3d(1, 0, 0)));
        s.addLink(link("tool", 0.0, Eigen::Vector3d::Zero(), 0.0));
        s.addJoint(revolute("shoulder", "base", "upper", Eigen::Vector3d::Zero()));
        s.addJoint(revolute("elbow", "upper", "lower", Eigen::Vector3d(1, 0, 0)));
        FixedJoint<double> tool("tool_joint");
        tool.setParentLink("lower");
        tool.setChildLink("tool");
        tool.setFrame(Motor<double>(Translator<double>(Eigen::Vector3d(1, 0, 0))));
        s.addJoint(tool);
        s.finalize();
        return s;
    }

    std::string errorOf(System<double> s)
    {
        try
        {
            s.finalize();
        }
        catch (const SystemError &e)
        {
            return e.what();
        }
        return "";
    }

    std::string fileErrorOf(const std::string &yaml)
    {
        try
        {
            loadSystemFromString<double>(yaml, "broken.yaml");
        }
        catch (const RobotFileError &e)
        {
            return e.what();
        }
        return "";
    }
}  // namespace

TEST(SystemFromCode, ForwardKinematicsAndDynamicsOfAPlanarArm)
{
    const Manipulator<double, 2> arm(planarArm(), "tool_joint");
    const double a = 0.3, b = -0.7;
    const Eigen::Vector2d q(a, b);
    const Eigen::Vector3d tip = arm.getEEMotor(q).getTranslation();
    EXPECT_NEAR(tip.x(), std::cos(a) + std::cos(a + b), 1e-12);
    EXPECT_NEAR(tip.y(), std::sin(a) + std::sin(a + b), 1e-12);
    // Static torques with gravity along -y: tau1 = g (m1 cos a + m2 (cos a + cos(a+b))), tau2 = g m2 cos(a+b), plus
    // the tiny rotational inertias, which gravity does not load.
    const double g = 9.81;
    const Eigen::Vector2d tau = arm.computeJointTorques(q, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), Eigen::Vector3d(0, -g, 0));
    EXPECT_NEAR(tau(0), g * (2.0 * std::cos(a) + 1.0 * (std::cos(a) + std::cos(a + b))), 1e-12);
    EXPECT_NEAR(tau(1), g * 1.0 * std::cos(a + b), 1e-12);
    // Gravity along z (the joint axes) loads no joint; the default gravity is (0, 0, -9.81).
    EXPECT_LT(arm.computeJointTorques(q, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()).cwiseAbs().maxCoeff(), 1e-12);
    // Mass matrix of point masses: M11 = m1 + m2 (2 + 2 cos b) + inertias, M12 = m2 (1 + cos b) + I2, M22 = m2 + I2.
    const Eigen::Matrix2d m = arm.getMassMatrix(q);
    EXPECT_NEAR(m(0, 0), 2.0 + 1.0 * (2 + 2 * std::cos(b)) + 0.02, 1e-12);
    EXPECT_NEAR(m(0, 1), 1.0 * (1 + std::cos(b)) + 0.01, 1e-12);
    EXPECT_NEAR(m(1, 1), 1.0 + 0.01, 1e-12);
    // The dynamic-size System gives the same answers as the fixed-size Manipulator.
    const System<double> system = planarArm();
    const Eigen::VectorXd qd = q;
    EXPECT_LT((system.getMassMatrix(qd) - Eigen::MatrixXd(m)).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_LT((system.computeLinkMotor("tool", qd).getTranslation() - tip).norm(), 1e-14);
}

TEST(SystemFromCode, AnEndEffectorWrenchLoadsTheJointsThroughTheTransposedJacobian)
{
    const FrankaEmikaRobot<double> robot;
    std::mt19937 rng(5);
    for (int k = 0; k < 100; ++k)
    {
        const Eigen::Matrix<double, 7, 1> q = robot.getRandomConfiguration(rng);
        const Eigen::Vector3d torque = Eigen::Vector3d::Random(), force = Eigen::Vector3d::Random();
        const Wrench<double> w(torque, force);
        const Eigen::Matrix<double, 7, 1> zero = Eigen::Matrix<double, 7, 1>::Zero();
        const Eigen::Matrix<double, 7, 1> tau = robot.computeJointTorques(q, zero, zero, Eigen::Vector3d::Zero(), &w);
        // Static, no gravity: the environment's wrench w on the EE needs tau = -J^T w, with the body Jacobian
        // in the EE frame (angular part (g23, -g13, g12), linear part the EE origin's velocity).
        const auto j = robot.getEEFrameJacobian(q);
        for (int i = 0; i < 7; ++i)
        {
            const Eigen::Vector3d omega(j(2, i), -j(1, i), j(0, i));
            const Eigen::Vector3d v = j.col(i).tail<3>();
            ASSERT_NEAR(tau(i), -(torque.dot(omega) + force.dot(v)), 1e-12);
        }
        // Forward dynamics holds the arm still when tau balances the wrench.
        ASSERT_LT(robot.computeJointAccelerations(q, zero, tau, Eigen::Vector3d::Zero(), &w).cwiseAbs().maxCoeff(), 1e-9);
        // Gravity changes the torques by g(q), which RNEA with zero velocity and acceleration returns.
        const Eigen::Matrix<double, 7, 1> with_gravity = robot.computeJointTorques(q, zero, zero, Eigen::Vector3d(0, 0, -9.81), &w);
        const Eigen::Matrix<double, 7, 1> gravity_only = robot.computeJointTorques(q, zero, zero);
        ASSERT_LT((with_gravity - tau - gravity_only).cwiseAbs().maxCoeff(), 1e-10);
        ASSERT_GT(gravity_only.cwiseAbs().maxCoeff(), 1.0);
    }
}

TEST(SystemFromCode, JacobiansMatchFiniteDifferencesOfTheForwardKinematics)
{
    const UR5<double> robot;
    std::mt19937 rng(6);
    const double h = 1e-6;
    for (int k = 0; k < 200; ++k)
    {
        // Include a singular configuration: the UR5's wrist with joint 5 at zero.
        Eigen::Matrix<double, 6, 1> q = robot.getRandomConfiguration(rng);
        if (k == 0)
        {
            q << 0.3, -1.0, 1.2, 0.1, 0.0, 0.7;
        }
        const Motor<double> m = robot.getEEMotor(q);
        const auto geometric = robot.getEEGeometricJacobian(q);
        const auto frame = robot.getEEFrameJacobian(q);
        const auto analytic = robot.getEEAnalyticJacobian(q);
        const auto aligned = robot.getJacobian(q, ReferenceFrame::local_world_aligned);
        for (int i = 0; i < 6; ++i)
        {
            Eigen::Matrix<double, 6, 1> dq = Eigen::Matrix<double, 6, 1>::Zero();
            dq(i) = h;
            const Motor<double> plus = robot.getEEMotor(q + dq), minus = robot.getEEMotor(q - dq);
            // Spatial: M(q + h) ~M(q) = exp(h L_i); body: ~M(q) M(q + h) = exp(h ~M L_i M).
            const Eigen::Matrix<double, 6, 1> spatial = (Motor<double>(plus * m.reverse()).log().vector() - Motor<double>(minus * m.reverse()).log().vector()) / (2 * h);
            const Eigen::Matrix<double, 6, 1> body = (Motor<double>(m.reverse() * plus).log().vector() - Motor<double>(m.reverse() * minus).log().vector()) / (2 * h);
            ASSERT_LT((geometric.col(i) - spatial).cwiseAbs().maxCoeff(), 1e-8) << "joint " << i;
            ASSERT_LT((frame.col(i) - body).cwiseAbs().maxCoeff(), 1e-8) << "joint " << i;
            ASSERT_LT((analytic.col(i) - (plus.vector() - minus.vector()) / (2 * h)).cwiseAbs().maxCoeff(), 1e-8) << "joint " << i;
            // Local, world-aligned: the velocity of the end-effector origin and the angular velocity in root axes,
            // here from differences of the 4x4 matrices alone (R(q + h) R(q - h)^T is a rotation by 2 h w).
            const Eigen::Matrix4d tp = plus.toTransformationMatrix(), tm = minus.toTransformationMatrix();
            const Eigen::Vector3d velocity = (tp.topRightCorner<3, 1>() - tm.topRightCorner<3, 1>()) / (2 * h);
            const Eigen::Matrix3d turn = tp.topLeftCorner<3, 3>() * tm.topLeftCorner<3, 3>().transpose();
            const Eigen::Vector3d omega = Eigen::Vector3d(turn(2, 1) - turn(1, 2), turn(0, 2) - turn(2, 0), turn(1, 0) - turn(0, 1)) / (4 * h);
            const Eigen::Matrix<double, 6, 1> column = aligned.col(i);
            ASSERT_LT((Eigen::Vector3d(column(3), column(4), column(5)) - velocity).cwiseAbs().maxCoeff(), 1e-8) << "joint " << i;
            ASSERT_LT((Eigen::Vector3d(column(2), -column(1), column(0)) - omega).cwiseAbs().maxCoeff(), 1e-8) << "joint " << i;
        }
        // The one entry point and the paper's names are the same Jacobians, and the motor it hands back is the
        // end-effector motor.
        Motor<double> ee;
        EXPECT_EQ(robot.getJacobian(q, ReferenceFrame::world, &ee), geometric);
        EXPECT_LT((ee.vector() - m.vector()).cwiseAbs().maxCoeff(), 1e-15);
        EXPECT_EQ(robot.getJacobian(q, ReferenceFrame::local, &ee), frame);
        EXPECT_LT((ee.vector() - m.vector()).cwiseAbs().maxCoeff(), 1e-15);
    }
}

TEST(SystemFromCode, AManipulatorAndItsSystemHaveTheSameDynamics)
{
    // Manipulator's fixed-size dynamics beside System's (reached through a System&, or on the manipulator with
    // dynamic-size vectors): the same numbers either way.
    const UR5<double> robot;
    const System<double> &system = robot;
    std::mt19937 rng(8);
    std::normal_distribution<double> n;
    for (int k = 0; k < 20; ++k)
    {
        const Eigen::Matrix<double, 6, 1> q = robot.getRandomConfiguration(rng);
        const Eigen::Matrix<double, 6, 1> dq = Eigen::Matrix<double, 6, 1>::NullaryExpr([&] { return n(rng); });
        const Eigen::Matrix<double, 6, 1> ddq = Eigen::Matrix<double, 6, 1>::NullaryExpr([&] { return n(rng); });
        const Eigen::VectorXd qx = q, dqx = dq, ddqx = ddq;
        const Eigen::Matrix<double, 6, 1> tau = robot.computeJointTorques(q, dq, ddq);
        EXPECT_LT((system.computeJointTorques(qx, dqx, ddqx) - tau).cwiseAbs().maxCoeff(), 1e-10);
        EXPECT_LT((robot.computeJointTorques(qx, dqx, ddqx) - tau).cwiseAbs().maxCoeff(), 1e-10);
        EXPECT_LT((system.computeJointAccelerations(qx, dqx, Eigen::VectorXd(tau)) - ddqx).cwiseAbs().maxCoeff(), 1e-8);
        EXPECT_LT((robot.computeJointAccelerations(q, dq, tau) - ddq).cwiseAbs().maxCoeff(), 1e-8);
        EXPECT_LT((system.getMassMatrix(qx) - robot.getMassMatrix(q)).cwiseAbs().maxCoeff(), 1e-12);
    }
}

TEST(SystemFromCode, RandomConfigurationsLieWithinTheLimitsAndRepeatWithTheSeed)
{
    const FrankaEmikaRobot<double> robot;
    for (std::uint64_t seed = 0; seed < 100; ++seed)
    {
        const auto q = robot.getRandomConfiguration(seed);
        EXPECT_TRUE((q.array() >= robot.getJointLimitsMin().array()).all());
        EXPECT_TRUE((q.array() <= robot.getJointLimitsMax().array()).all());
        EXPECT_EQ(q, robot.getRandomConfiguration(seed));
    }
    EXPECT_EQ(robot.getJointLimitsMax()(3), -0.4);  // panda_joint4's upper limit in panda.urdf
}

TEST(SystemValidation, EachViolationNamesTheElement)
{
    const auto base = [] {
        System<double> s("s");
        s.addLink(link("a"));
        s.addLink(link("b"));
        return s;
    };
    {
        System<double> s = base();
        EXPECT_THROW((void)s.addLink(link("a")), SystemError);
    }
    {
        System<double> s = base();
        s.addJoint(revolute("j", "a", "missing", Eigen::Vector3d::Zero()));
        EXPECT_NE(errorOf(s).find("joint 'j': its child link 'missing' does not exist"), std::string::npos) << errorOf(s);
    }
    {
        System<double> s = base();
        s.addJoint(revolute("j", "nowhere", "b", Eigen::Vector3d::Zero()));
        EXPECT_NE(errorOf(s).find("parent link 'nowhere'"), std::string::npos);
    }
    {
        System<double> s = base();  // no joint: two roots
        EXPECT_NE(errorOf(s).find("several root links ('a', 'b')"), std::string::npos) << errorOf(s);
    }
    {
        System<double> s = base();  // a -> b -> a: a cycle, so no root
        s.addJoint(revolute("ab", "a", "b", Eigen::Vector3d::Zero()));
        s.addJoint(revolute("ba", "b", "a", Eigen::Vector3d::Zero()));
        EXPECT_NE(errorOf(s).find("cycle"), std::string::npos) << errorOf(s);
    }
    {
        System<double> s = base();
        s.addLink(link("c"));
        s.addLink(link("d"));
        s.addJoint(revolute("ab", "a", "b", Eigen::Vector3d::Zero()));
        s.addJoint(revolute("cd", "c", "d", Eigen::Vector3d::Zero()));
        s.addJoint(revolute("dc", "d", "c", Eigen::Vector3d::Zero()));  // a detached cycle c -> d -> c
        EXPECT_NE(errorOf(s).find("link 'c'"), std::string::npos) << errorOf(s);
    }
    {
        System<double> s("s");
        s.addLink(link("a"));
        s.addLink(link("b", -1.0));
        s.addJoint(revolute("j", "a", "b", Eigen::Vector3d::Zero()));
        EXPECT_NE(errorOf(s).find("link 'b': mass must be a finite number >= 0, got -1"), std::string::npos) << errorOf(s);
    }
    {
        System<double> s("s");
        s.addLink(link("a"));
        Link<double> b("b");
        b.setInertia(Inertia<double>(1.0, Eigen::Vector3d::Zero(), Eigen::Vector3d(1.0, 1.0, 3.0).asDiagonal()));
        s.addLink(b);
        s.addJoint(revolute("j", "a", "b", Eigen::Vector3d::Zero()));
        EXPECT_NE(errorOf(s).find("triangle inequality"), std::string::npos) << errorOf(s);
        Link<double> c("c");
        c.setInertia(Inertia<double>(1.0, Eigen::Vector3d::Zero(), Eigen::Vector3d(1.0, -1.0, 1.0).asDiagonal()));
        System<double> t("t");
        t.addLink(link("a"));
        t.addLink(c);
        t.addJoint(revolute("j", "a", "c", Eigen::Vector3d::Zero()));
        EXPECT_NE(errorOf(t).find("not positive semi-definite"), std::string::npos) << errorOf(t);
    }
    {
        // An axis of any length is normalised; a zero axis is an error.
        System<double> s = base();
        Joint<double> j = revolute("j", "a", "b", Eigen::Vector3d::Zero());
        j.setAxis(Eigen::Vector3d(0, 0, 2));
        EXPECT_EQ(j.getAxis(), Eigen::Vector3d(0, 0, 1));
        j.setAxis(Eigen::Vector3d::Zero());
        s.addJoint(j);
        EXPECT_NE(errorOf(s).find("joint 'j': the axis must be a non-zero finite vector, got (0, 0, 0)"), std::string::npos) << errorOf(s);
    }
    {
        System<double> s = base();
        Joint<double> j = revolute("j", "a", "b", Eigen::Vector3d::Zero());
        j.setLimits(JointLimits<double>{ -1.0, 1.0, -2.0, 1.0 });
        s.addJoint(j);
        EXPECT_NE(errorOf(s).find("joint 'j': velocity limit must be >= 0"), std::string::npos) << errorOf(s);
    }
    {
        System<double> s = base();
        Joint<double> j = revolute("j", "a", "b", Eigen::Vector3d::Zero());
        j.setLimits(JointLimits<double>{ 1.0, -1.0, 1.0, 1.0 });
        s.addJoint(j);
        EXPECT_NE(errorOf(s).find("lower limit 1 is above upper limit -1"), std::string::npos) << errorOf(s);
    }
    // Arguments of the wrong size are rejected with expected and actual sizes.
    const System<double> arm = planarArm();
    try
    {
        (void)arm.getMassMatrix(Eigen::VectorXd::Zero(3));
        FAIL() << "no exception";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_NE(std::string(e.what()).find("q has size 3, expected 2"), std::string::npos) << e.what();
    }
    EXPECT_THROW((void)(Manipulator<double, 3>(planarArm(), "tool_joint")), std::invalid_argument);
}

TEST(RobotFiles, MalformedFilesAreRejectedWithFileLineAndKey)
{
    alarm(60);  // a hang fails the test instead of blocking the suite
    const std::string good_links = "links:\n  - name: a\n  - name: b\n";
    struct Case
    {
        std::string yaml;
        std::string expected;
    };
    const std::vector<Case> cases = {
        { "links: [\n", "broken.yaml:2: not valid YAML" },
        { "- 1\n- 2\n", "broken.yaml:1: the robot file: expected a map with the keys 'links' and 'joints'" },
        { "joints: []\n", "missing key 'links'" },
        { good_links, "missing key 'joints'" },
        { good_links + "joints:\n  - name: j\n    type: spherical\n    parent: a\n    child: b\n",
          "broken.yaml:6: joint 'j': key 'type': unknown joint type 'spherical' (expected fixed, revolute, continuous or prismatic)" },
        { good_links + "joints:\n  - name: j\n    type: revolute\n    parent: a\n    child: b\n    axis: [0, 0, one]\n    limits: {lower: -1, upper: 1}\n",
          "broken.yaml:9: joint 'j': key 'axis': expected a number, got 'one'" },
        { good_links + "joints:\n  - name: j\n    type: revolute\n    parent: a\n    child: b\n    axis: [0, 1]\n    limits: {lower: -1, upper: 1}\n",
          "broken.yaml:9: joint 'j': key 'axis': expected a list of 3 numbers" },
        { good_links + "joints:\n  - name: j\n    type: revolute\n    parent: a\n    child: b\n    axis: [0, 0, 1]\n",
          "broken.yaml:5: joint 'j': missing key 'limits'" },
        { good_links + "joints:\n  - name: j\n    type: fixed\n    child: b\n", "joint 'j': missing key 'parent'" },
        { good_links + "joints:\n  - name: j\n    type: fixed\n    parent: a\n    child: c\n", "broken.yaml:5: joint 'j': its child link 'c' does not exist" },
        { good_links + "joints:\n  - name: j\n    type: fixed\n    parent: a\n    child: b\n  - name: k\n    type: fixed\n    parent: b\n    child: a\n",
          "cycle" },
        { "links:\n  - name: a\n    inertial: {mass: heavy, inertia: [1, 0, 0, 1, 0, 1]}\njoints: []\n",
          "broken.yaml:3: the inertial of link 'a': key 'mass': expected a number, got 'heavy'" },
        { "links:\n  - name: a\n    inertial: {mass: 1, inertia: [1, 0, 0, 1, 0, .nan]}\njoints: []\n", "key 'inertia': expected a finite number" },
        { "links:\n  - name: a\n  - name: a\njoints: []\n", "broken.yaml:3: link 'a' is defined twice (first at line 2)" },
    };
    for (const Case &c : cases)
    {
        const std::string message = fileErrorOf(c.yaml);
        EXPECT_NE(message.find(c.expected), std::string::npos) << "expected '" << c.expected << "' in '" << message << "' for:\n" << c.yaml;
    }
    try
    {
        loadSystem<double>("/nonexistent/robot.yaml");
        FAIL() << "no exception";
    }
    catch (const std::runtime_error &e)
    {
        EXPECT_EQ(std::string(e.what()), "/nonexistent/robot.yaml: cannot open the robot file");
    }
    alarm(0);
}

TEST(RobotFiles, ShippedRobotsLoad)
{
    const System<double> panda = loadSystem<double>(robotDirectory() + "/panda.yaml");
    // franka_description's Panda: 7 arm joints and the first finger; the second finger follows it.
    EXPECT_EQ(panda.getDoF(), 8);
    EXPECT_EQ(panda.getMovingJointNames().size(), 9u);
    EXPECT_EQ(panda.getJoint("panda_finger_joint2").getMimic()->joint, "panda_finger_joint1");
    EXPECT_EQ(FrankaEmikaRobot<double>().getDoF(), 7) << "FrankaEmikaRobot holds the fingers";
    EXPECT_EQ(panda.getRootLink(), "panda_link0");
    const System<double> ur5 = loadSystem<double>(robotDirectory() + "/ur5.yaml");
    EXPECT_EQ(ur5.getDoF(), 6);
    EXPECT_EQ(ur5.getJointNames().front(), "shoulder_pan_joint");
}

TEST(SystemFromCode, PrismaticAndContinuousJointsAreDifferentiableAndDynamicallyConsistent)
{
    // A turntable (continuous, about z), a slider (prismatic, along an oblique axis) and an elbow
    // (revolute, about y), each link with an offset centre of mass.
    System<double> s("mixed");
    s.addLink(link("base", 0.0, Eigen::Vector3d::Zero(), 0.0));
    s.addLink(link("turntable", 2.0, Eigen::Vector3d(0.1, 0.0, 0.05)));
    s.addLink(link("slider", 1.5, Eigen::Vector3d(0.0, 0.2, 0.1)));
    s.addLink(link("forearm", 1.0, Eigen::Vector3d(0.3, 0.0, 0.0)));
    s.addLink(link("tool", 0.0, Eigen::Vector3d::Zero(), 0.0));
    ContinuousJoint<double> turn("turn");
    turn.setParentLink("base");
    turn.setChildLink("turntable");
    turn.setAxis(Eigen::Vector3d::UnitZ());
    s.addJoint(turn);
    PrismaticJoint<double> slide("slide");
    slide.setParentLink("turntable");
    slide.setChildLink("slider");
    slide.setAxis(Eigen::Vector3d(1.0, 0.0, 1.0).normalized());
    slide.setFrame(Motor<double>(Translator<double>(Eigen::Vector3d(0.2, 0.0, 0.3))));
    slide.setLimits(JointLimits<double>{ -0.5, 0.5, 1.0, 1.0 });
    s.addJoint(slide);
    Joint<double> elbow = revolute("elbow", "slider", "forearm", Eigen::Vector3d(0.0, 0.1, 0.2));
    elbow.setAxis(Eigen::Vector3d::UnitY());
    s.addJoint(elbow);
    FixedJoint<double> tool("tool_joint");
    tool.setParentLink("forearm");
    tool.setChildLink("tool");
    tool.setFrame(Motor<double>(Translator<double>(Eigen::Vector3d(0.5, 0.0, 0.0))));
    s.addJoint(tool);
    const Manipulator<double, 3> arm(s, "tool_joint");

    std::mt19937 rng(9);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double h = 1e-6;
    for (int k = 0; k < 100; ++k)
    {
        const Eigen::Vector3d q = arm.getRandomConfiguration(rng), dq(u(rng), u(rng), u(rng)), ddq(u(rng), u(rng), u(rng));
        const Motor<double> m = arm.getEEMotor(q);
        const auto geometric = arm.getEEGeometricJacobian(q);
        for (int i = 0; i < 3; ++i)
        {
            Eigen::Vector3d step = Eigen::Vector3d::Zero();
            step(i) = h;
            const Eigen::Matrix<double, 6, 1> spatial =
              (Motor<double>(arm.getEEMotor(q + step) * m.reverse()).log().vector() - Motor<double>(arm.getEEMotor(q - step) * m.reverse()).log().vector()) /
              (2 * h);
            ASSERT_LT((geometric.col(i) - spatial).cwiseAbs().maxCoeff(), 1e-8) << "joint " << i;
        }
        // The slider moves the tool along its axis, turned by the turntable.
        Eigen::Vector3d slid = q;
        slid(1) += 0.1;
        const Eigen::Vector3d axis = Eigen::AngleAxisd(q(0), Eigen::Vector3d::UnitZ()) * Eigen::Vector3d(1.0, 0.0, 1.0).normalized();
        ASSERT_LT((arm.getEEMotor(slid).getTranslation() - m.getTranslation() - 0.1 * axis).norm(), 1e-12);
        // Dynamics: M symmetric positive definite, M ddq + b = tau, FD(ID(ddq)) = ddq.
        const Eigen::Matrix3d mass = arm.getMassMatrix(q);
        ASSERT_LT((mass - mass.transpose()).cwiseAbs().maxCoeff(), 1e-12);
        ASSERT_EQ(Eigen::LLT<Eigen::Matrix3d>(mass).info(), Eigen::Success);
        const Eigen::Vector3d tau = arm.computeJointTorques(q, dq, ddq);
        ASSERT_LT((mass * ddq + arm.computeJointTorques(q, dq, Eigen::Vector3d::Zero()) - tau).cwiseAbs().maxCoeff(), 1e-10);
        ASSERT_LT((arm.computeJointAccelerations(q, dq, tau) - ddq).cwiseAbs().maxCoeff(), 1e-10);
        // Kinetic energy 0.5 dq^T M dq against the sum over links of 0.5 m |v_c|^2 + 0.5 w^T I w, from finite
        // differences of the link poses.
        double kinetic = 0.0;
        for (const std::string name : { "turntable", "slider", "forearm" })
        {
            const Motor<double> now = arm.computeLinkMotor(name, Eigen::VectorXd(q));
            const Motor<double> later = arm.computeLinkMotor(name, Eigen::VectorXd(q + h * dq));
            const Motor<double> earlier = arm.computeLinkMotor(name, Eigen::VectorXd(q - h * dq));
            const Inertia<double> &inertia = arm.getLink(name).getInertia();
            const auto centre = [&](const Motor<double> &pose) { return Eigen::Vector3d(pose.getRotor().toRotationMatrix() * inertia.centerOfMass() + pose.getTranslation()); };
            const Eigen::Vector3d vc = (centre(later) - centre(earlier)) / (2 * h);
            const Eigen::Matrix<double, 6, 1> body = (Motor<double>(now.reverse() * later).log().vector() - Motor<double>(now.reverse() * earlier).log().vector()) / (2 * h);
            const Eigen::Vector3d w(body(2), -body(1), body(0));  // body-frame angular velocity
            kinetic += 0.5 * inertia.mass() * vc.squaredNorm() + 0.5 * w.dot(inertia.tensorAboutCenterOfMass() * w);
        }
        ASSERT_NEAR(0.5 * dq.dot(mass * dq), kinetic, 1e-7);
    }
}
