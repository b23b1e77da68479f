// Manipulator<T, Eigen::Dynamic>: chains whose number of joints is known at run time. The same kinematics,
// Jacobians, dynamics and inverse kinematics as the fixed-size manipulator of the same chain, and the chains of
// real vendors' robots (robots/real, SOURCES.md there) against Orocos KDL, their other joints held.
#include "kdl_reference.hpp"
#include "tree_robots.hpp"

#include <gafro/optimization.hpp>
#include <gafro/urdf.hpp>

using namespace gafro;
using gafro_test::compareWithKdl;

namespace
{
    const std::string real_directory = std::string(GAFRO_TEST_DIRECTORY) + "/robots/real/";
    using DynamicManipulator = Manipulator<double, Eigen::Dynamic>;
}  // namespace

TEST(RunTimeSizeManipulator, EqualsTheFixedSizePanda)
{
    const FrankaEmikaRobot<double> fixed;
    const DynamicManipulator dynamic(holdingJointsOffChain(loadSystem<double>(robotDirectory() + "/panda.yaml"), "panda_hand_tcp_joint"),
                                     "panda_hand_tcp_joint");
    ASSERT_EQ(dynamic.dof(), 7);
    EXPECT_EQ(dynamic.getJointLimitsMin(), Eigen::VectorXd(fixed.getJointLimitsMin()));
    EXPECT_EQ(dynamic.getJointLimitsMax(), Eigen::VectorXd(fixed.getJointLimitsMax()));
    std::mt19937 rng(21);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int sample = 0; sample < 200; ++sample)
    {
        const Eigen::Matrix<double, 7, 1> q = fixed.getRandomConfiguration(rng);
        const Eigen::VectorXd qd = q;
        Eigen::Matrix<double, 7, 1> dq, ddq;
        for (int i = 0; i < 7; ++i)
        {
            dq(i) = u(rng);
            ddq(i) = u(rng);
        }
        ASSERT_LT((dynamic.getEEMotor(qd).vector() - fixed.getEEMotor(q).vector()).cwiseAbs().maxCoeff(), 1e-14);
        for (int i = 0; i < 7; ++i)
        {
            ASSERT_LT((dynamic.getJointMotor(i, qd).vector() - fixed.getJointMotor(i, q).vector()).cwiseAbs().maxCoeff(), 1e-14);
        }
        for (const ReferenceFrame frame : { ReferenceFrame::world, ReferenceFrame::local, ReferenceFrame::local_world_aligned })
        {
            ASSERT_LT((dynamic.getJacobian(qd, frame) - fixed.getJacobian(q, frame)).cwiseAbs().maxCoeff(), 1e-13) << static_cast<int>(frame);
        }
        ASSERT_LT((dynamic.getEEAnalyticJacobian(qd) - fixed.getEEAnalyticJacobian(q)).cwiseAbs().maxCoeff(), 1e-13);
        const Eigen::VectorXd tau = dynamic.computeJointTorques(qd, Eigen::VectorXd(dq), Eigen::VectorXd(ddq));
        ASSERT_LT((tau - fixed.computeJointTorques(q, dq, ddq)).cwiseAbs().maxCoeff(), 1e-10);
        ASSERT_LT((dynamic.getMassMatrix(qd) - fixed.getMassMatrix(q)).cwiseAbs().maxCoeff(), 1e-12);
        ASSERT_LT((dynamic.computeJointAccelerations(qd, Eigen::VectorXd(dq), tau) - Eigen::VectorXd(ddq)).cwiseAbs().maxCoeff(), 1e-8);
    }
    EXPECT_THROW((void)dynamic.getJointMotor(7, Eigen::VectorXd::Zero(7)), std::out_of_range);
}

TEST(RunTimeSizeManipulator, SolvesInverseKinematicsAsTheFixedSizeDoes)
{
    const FrankaEmikaRobot<double> fixed;
    const DynamicManipulator dynamic(holdingJointsOffChain(loadSystem<double>(robotDirectory() + "/panda.yaml"), "panda_hand_tcp_joint"),
                                     "panda_hand_tcp_joint");
    const InverseKinematicsOptions<double> options;  // the defaults
    std::mt19937 rng(5);
    int converged = 0;
    const int samples = 200;
    for (int sample = 0; sample < samples; ++sample)
    {
        const Motor<double> target = fixed.getEEMotor(fixed.getRandomConfiguration(rng));
        const Eigen::Matrix<double, 7, 1> start = fixed.getRandomConfiguration(rng);
        const auto a = solveInverseKinematics(fixed, target, start, options);
        const auto b = solveInverseKinematics(dynamic, target, Eigen::VectorXd(start), options);
        EXPECT_EQ(a.status, b.status) << "sample " << sample;
        if (b.status == InverseKinematicsStatus::converged)
        {
            ++converged;
            EXPECT_LT((fixed.getEEMotor(Eigen::Matrix<double, 7, 1>(b.q)).toTransformationMatrix() - target.toTransformationMatrix()).cwiseAbs().maxCoeff(), 1e-9);
            EXPECT_TRUE((b.q.array() >= dynamic.getJointLimitsMin().array()).all() && (b.q.array() <= dynamic.getJointLimitsMax().array()).all());
        }
    }
    EXPECT_GE(converged, samples - 1);
    // The residuals and Jacobians of primitive pairs equal the fixed-size ones.
    const Eigen::Matrix<double, 7, 1> q = fixed.getRandomConfiguration(std::uint64_t(9));
    const auto samePair = [&](const auto &tool, const auto &target) {
        using Tool = std::decay_t<decltype(tool)>;
        using Target = std::decay_t<decltype(target)>;
        const SingleManipulatorTarget<double, 7, Tool, Target> a(fixed, tool, target);
        const SingleManipulatorTarget<double, Eigen::Dynamic, Tool, Target> b(dynamic, tool, target);
        typename decltype(a)::Residual ra, rb;
        typename decltype(a)::Jacobian ja;
        typename decltype(b)::Jacobian jb;
        a.getErrorAndJacobian(q, ra, ja);
        b.getErrorAndJacobian(Eigen::VectorXd(q), rb, jb);
        EXPECT_LT((ra - rb).cwiseAbs().maxCoeff(), 1e-14);
        ASSERT_EQ(jb.cols(), 7);
        EXPECT_LT((ja - jb).cwiseAbs().maxCoeff(), 1e-13);
    };
    const Point<double> p(0.3, 0.2, 0.4);
    const Line<double> line(Point<double>(0.5, 0, 0), Point<double>(0.5, 0, 1));
    samePair(Point<double>(0, 0, 0.05), p);
    samePair(Point<double>(0, 0, 0.05), line);
    samePair(Point<double>(0, 0, 0.05), Plane<double>::fromNormalAndDistance(Eigen::Vector3d(0, 0, 1), 0.3));
    samePair(Point<double>(0, 0, 0.05), Sphere<double>(p, 0.2));
    samePair(Line<double>(Point<double>(), Point<double>(0, 0, 1)), line);
    samePair(Line<double>(Point<double>(), Point<double>(0, 0, 1)), p);
    // A primitive target: the tool point onto a plane.
    const Plane<double> plane = Plane<double>::fromNormalAndDistance(Eigen::Vector3d(0, 0, 1), 0.3);
    const SingleManipulatorTarget<double, Eigen::Dynamic, Point<double>, Plane<double>> cost(dynamic, Point<double>(0, 0, 0.05), plane);
    const auto r = solveInverseKinematics(dynamic, cost, Eigen::VectorXd(0.5 * (dynamic.getJointLimitsMin() + dynamic.getJointLimitsMax())), options);
    ASSERT_EQ(r.status, InverseKinematicsStatus::converged);
    EXPECT_NEAR((Eigen::Isometry3d(dynamic.getEEMotor(r.q).toTransformationMatrix()) * Eigen::Vector3d(0, 0, 0.05)).z(), 0.3, 1e-9);
    // Joint vectors of the wrong size are errors that say so, also before the target is looked at.
    EXPECT_THROW((void)dynamic.getEEMotor(Eigen::VectorXd::Zero(6)), std::invalid_argument);
    EXPECT_THROW((void)dynamic.getJacobian(Eigen::VectorXd::Zero(8), ReferenceFrame::world), std::invalid_argument);
    Motor<double> not_a_motion = fixed.getEEMotor(Eigen::Matrix<double, 7, 1>::Zero());
    not_a_motion.vector()(7) = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW((void)solveInverseKinematics(dynamic, not_a_motion, Eigen::VectorXd(Eigen::VectorXd::Zero(3)), options), std::invalid_argument);
    // A start of the wrong size is an error that says so.
    try
    {
        (void)solveInverseKinematics(dynamic, fixed.getEEMotor(Eigen::Matrix<double, 7, 1>::Zero()), Eigen::VectorXd(Eigen::VectorXd::Zero(6)), options);
        ADD_FAILURE() << "no error";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_NE(std::string(e.what()).find("q0 has size 6, expected 7"), std::string::npos) << e.what();
    }
}

TEST(RunTimeSizeManipulator, ChainsOfRealRobotsAgainstKdl)
{
    struct Chain
    {
        const char *file;
        const char *end_effector_joint;
        int dof;
    };
    // Arms from their root, a leg of the quadruped and an arm of the humanoid from its torso; the other joints
    // held (0 clamped into their limits, followers coupled), in gafro as in the KDL chain's inertias.
    for (const Chain &c : { Chain{ "franka_panda.urdf", "panda_hand_tcp_joint", 7 }, Chain{ "ur10.urdf", "ee_fixed_joint", 6 },
                            Chain{ "kuka_iiwa7.urdf", "iiwa_joint_ee", 7 }, Chain{ "solo12.urdf", "FL_ANKLE", 3 }, Chain{ "nao.urdf", "LWristYaw", 5 } })
    {
        SCOPED_TRACE(c.file);
        const std::string urdf = real_directory + c.file;
        const System<double> system = loadSystemFromUrdf<double>(urdf);
        std::vector<std::pair<std::string, double>> held;
        const DynamicManipulator chain(holdingJointsOffChain(system, c.end_effector_joint, &held), c.end_effector_joint);
        ASSERT_EQ(chain.dof(), c.dof);
        const std::map<std::string, double> held_positions(held.begin(), held.end());
        compareWithKdl<Eigen::Dynamic>(chain, urdf, system.getRootLink(), system.getJoint(c.end_effector_joint).getChildLink(), held_positions, 200);
    }
}

TEST(RunTimeSizeManipulator, RefusesWhatIsNoChain)
{
    const System<double> panda = loadSystemFromUrdf<double>(real_directory + "franka_panda.urdf");
    try
    {
        (void)DynamicManipulator(panda, "panda_hand_tcp_joint");
        ADD_FAILURE() << "fingers off the chain were accepted";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_NE(std::string(e.what()).find("panda_finger_joint"), std::string::npos) << e.what();
    }
    try
    {
        (void)DynamicManipulator(holdingJointsOffChain(panda, "panda_joint8"), "panda_joint8");
        (void)DynamicManipulator(panda.withJointsFixed({ "panda_finger_joint1" }, Eigen::VectorXd::Zero(8)).withJointsFixed(
                                   { "panda_joint1", "panda_joint2", "panda_joint3", "panda_joint4", "panda_joint5", "panda_joint6", "panda_joint7" },
                                   Eigen::VectorXd::Zero(7)),
                                 "panda_hand_tcp_joint");
        ADD_FAILURE() << "a chain without moving joints was accepted";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_NE(std::string(e.what()).find("has 0 moving joints"), std::string::npos) << e.what();
    }
}

namespace
{
    /// Successes of the call without options towards `samples` random reachable poses: from random starts (ours)
    /// and from the middle of the limits (TRAC-IK's protocol), a pose within 1e-5 counted as reached.
    std::pair<int, int> solveRandomPoses(const DynamicManipulator &robot, int samples)
    {
        std::mt19937 rng(99);
        const Eigen::VectorXd middle = 0.5 * (robot.getJointLimitsMin() + robot.getJointLimitsMax());
        int random_starts = 0, middle_starts = 0;
        for (int k = 0; k < samples; ++k)
        {
            const Motor<double> target = robot.getEEMotor(robot.getRandomConfiguration(rng));
            const auto reached = [&](const InverseKinematicsResult<double, Eigen::Dynamic> &r) {
                const Eigen::Matrix4d error = robot.getEEMotor(r.q).toTransformationMatrix() - target.toTransformationMatrix();
                return r.status == InverseKinematicsStatus::converged && error.cwiseAbs().maxCoeff() <= 1e-5;
            };
            random_starts += reached(solveInverseKinematics(robot, target, robot.getRandomConfiguration(rng)));
            middle_starts += reached(solveInverseKinematics(robot, target, middle));
        }
        return { random_starts, middle_starts };
    }
}  // namespace

// The acceptance of the run-time-size path: at least 99.9 % of random reachable poses on a 7-joint arm, a 6-joint
// arm and a 9-joint chain inside a tree, with the defaults.
TEST(RunTimeSizeManipulator, InverseKinematicsSucceedsOnArmsAndTreeChains)
{
    const System<double> panda = loadSystemFromUrdf<double>(real_directory + "franka_panda.urdf");
    const System<double> ur10 = loadSystemFromUrdf<double>(real_directory + "ur10.urdf");
    const System<double> tree = gafro_test::liftTorsoPanda(panda);
    struct Case
    {
        const char *name;
        DynamicManipulator robot;
    };
    const Case cases[] = {
        { "Panda", DynamicManipulator(holdingJointsOffChain(panda, "panda_hand_tcp_joint"), "panda_hand_tcp_joint") },
        { "UR10", DynamicManipulator(holdingJointsOffChain(ur10, "ee_fixed_joint"), "ee_fixed_joint") },
        { "lift, torso and Panda", DynamicManipulator(holdingJointsOffChain(tree, "panda_hand_tcp_joint"), "panda_hand_tcp_joint") },
    };
    EXPECT_EQ(cases[2].robot.dof(), 9);
    const int samples = 1000;
    for (const Case &c : cases)
    {
        const auto [random_starts, middle_starts] = solveRandomPoses(c.robot, samples);
        EXPECT_GE(random_starts, samples - 1) << c.name << ", random starts";
        EXPECT_GE(middle_starts, samples - 1) << c.name << ", starts at the middle of the limits";
    }
}
