// Real vendors' URDF files (robots/real, see SOURCES.md there) and hand-written edge cases of real files,
// each loaded and compared with Orocos KDL's whole tree built by kdl_parser from the same file: every link's
// pose, the Jacobian of each leaf, RNEA, the mass matrix (KDL's tree RNEA column by column) and forward
// dynamics. kdl_parser treats mimic joints as independent joints: KDL's values are compared in the
// independent coordinates through the coupling G (dq_all = G dq, tau = G^T tau_all). The same through the
// robot-file writer and the YAML loader.
#include "random_configuration.hpp"

#include <filesystem>
#include <fstream>
#include <gafro/robot.hpp>
#include <gafro/robot/SystemWriter.hxx>
#include <gafro/urdf.hpp>
#include <gtest/gtest.h>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/tree.hpp>
#include <kdl/treefksolverpos_recursive.hpp>
#include <kdl/treeidsolver_recursive_newton_euler.hpp>
#include <kdl/treejnttojacsolver.hpp>
#include <kdl_parser/kdl_parser.hpp>
#include <numbers>
#include <random>

using namespace gafro;

namespace
{
    const std::string real_directory = std::string(GAFRO_TEST_DIRECTORY) + "/robots/real/";

    Eigen::Matrix4d toMatrix(const KDL::Frame &frame)
    {
        Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
        for (int r = 0; r < 3; ++r)
        {
            for (int c = 0; c < 3; ++c)
            {
                m(r, c) = frame.M(r, c);
            }
            m(r, 3) = frame.p(r);
        }
        return m;
    }

    using gafro::test::randomConfiguration;

    /// KDL's joint arrays indexed by gafro's moving joints.
    struct KdlTree
    {
        KDL::Tree tree;
        std::vector<unsigned> index;  // per gafro moving joint: KDL's q_nr
        Eigen::MatrixXd g;             // KDL joints x gafro independent joints

        KdlTree(const std::string &urdf, const System<double> &system)
        {
            EXPECT_TRUE(kdl_parser::treeFromFile(urdf, tree)) << urdf;
            std::map<std::string, unsigned> q_nr;
            for (const auto &[name, element] : tree.getSegments())
            {
                const KDL::Segment &segment = GetTreeElementSegment(element);
                if (segment.getJoint().getType() != KDL::Joint::None)
                {
                    q_nr[segment.getJoint().getName()] = GetTreeElementQNr(element);
                }
            }
            EXPECT_EQ(q_nr.size(), system.getMovingJointNames().size()) << "KDL's joints are gafro's moving joints";
            EXPECT_EQ(tree.getNrOfJoints(), system.getMovingJointNames().size());
            const Eigen::MatrixXd coupling = system.getCouplingMatrix();
            g = Eigen::MatrixXd::Zero(tree.getNrOfJoints(), system.getDoF());
            for (const std::string &name : system.getMovingJointNames())
            {
                EXPECT_TRUE(q_nr.count(name)) << "KDL has no joint '" << name << "'";
                index.push_back(q_nr[name]);
                g.row(q_nr[name]) = coupling.row(static_cast<Eigen::Index>(index.size() - 1));
            }
        }

        /// gafro's moving-joint values in KDL's order.
        KDL::JntArray toKdl(const Eigen::VectorXd &all) const
        {
            KDL::JntArray out(tree.getNrOfJoints());
            for (std::size_t k = 0; k < index.size(); ++k)
            {
                out(index[k]) = all(static_cast<Eigen::Index>(k));
            }
            return out;
        }

        /// Joint torques of KDL's tree RNEA, reduced to the independent coordinates (G^T tau_all).
        Eigen::VectorXd torques(const System<double> &system, const Eigen::VectorXd &q, const Eigen::VectorXd &dq, const Eigen::VectorXd &ddq,
                                const KDL::Vector &gravity) const
        {
            KDL::TreeIdSolver_RNE id(tree, gravity);
            const Eigen::VectorXd q_all = system.getMovingJointPositions(q);
            KDL::JntArray kq = toKdl(q_all), kdq(tree.getNrOfJoints()), kddq(tree.getNrOfJoints()), tau(tree.getNrOfJoints());
            kdq.data = g * dq;
            kddq.data = g * ddq;
            EXPECT_GE(id.CartToJnt(kq, kdq, kddq, KDL::WrenchMap(), tau), 0);
            return g.transpose() * tau.data;
        }
    };

    /// Every link's pose, each leaf's Jacobian, RNEA, the mass matrix and forward dynamics against KDL's tree.
    void compareTreeWithKdl(const System<double> &system, const std::string &urdf, int samples)
    {
        SCOPED_TRACE(urdf);
        const KdlTree kdl(urdf, system);
        KDL::TreeFkSolverPos_recursive fk(kdl.tree);
        KDL::TreeJntToJacSolver jacobian(kdl.tree);
        std::vector<std::string> leaves;
        for (const Link<double> &link : system.getLinks())
        {
            bool leaf = link.getName() != system.getRootLink();
            for (const Joint<double> &joint : system.getJoints())
            {
                leaf = leaf && joint.getParentLink() != link.getName();
            }
            if (leaf)
            {
                leaves.push_back(link.getName());
            }
        }
        ASSERT_FALSE(leaves.empty());
        const int n = system.getDoF();
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> u(-2.0, 2.0);
        for (int sample = 0; sample < samples; ++sample)
        {
            const Eigen::VectorXd q = randomConfiguration(system, rng);
            Eigen::VectorXd dq(n), ddq(n);
            for (int i = 0; i < n; ++i)
            {
                dq(i) = u(rng);
                ddq(i) = u(rng);
            }
            const KDL::JntArray kq = kdl.toKdl(system.getMovingJointPositions(q));

            const std::vector<Motor<double>> poses = system.computeLinkMotors(q);
            for (std::size_t l = 0; l < system.getLinks().size(); ++l)
            {
                const std::string &name = system.getLinks()[l].getName();
                if (name == system.getRootLink())
                {
                    continue;
                }
                KDL::Frame frame;
                ASSERT_GE(fk.JntToCart(kq, frame, name), 0) << name;
                ASSERT_LT((poses[l].toTransformationMatrix() - toMatrix(frame)).cwiseAbs().maxCoeff(), 1e-9) << "pose of link " << name << ", sample " << sample;
            }

            for (const std::string &leaf : leaves)
            {
                KDL::Jacobian kj(kdl.tree.getNrOfJoints());
                ASSERT_GE(jacobian.JntToJac(kq, kj, leaf), 0) << leaf;
                const Eigen::MatrixXd expected = kj.data * kdl.g;
                const Eigen::MatrixXd actual = ScrewLayout<double>::toLinearAngular(system.computeLinkJacobian(leaf, q));
                ASSERT_LT((actual - expected).cwiseAbs().maxCoeff(), 1e-9) << "Jacobian of leaf " << leaf << ", sample " << sample;
            }

            const Eigen::VectorXd tau = system.computeJointTorques(q, dq, ddq);
            const Eigen::VectorXd kdl_tau = kdl.torques(system, q, dq, ddq, KDL::Vector(0, 0, -9.81));
            ASSERT_LT((tau - kdl_tau).cwiseAbs().maxCoeff(), 1e-9 * (1 + kdl_tau.cwiseAbs().maxCoeff())) << "RNEA, sample " << sample;

            // KDL's tree has no mass-matrix solver: column i is its RNEA without gravity and velocity for ddq = e_i.
            const Eigen::MatrixXd m = system.getMassMatrix(q);
            Eigen::MatrixXd expected_m(n, n);
            for (int i = 0; i < n; ++i)
            {
                expected_m.col(i) = kdl.torques(system, q, Eigen::VectorXd::Zero(n), Eigen::VectorXd::Unit(n, i), KDL::Vector::Zero());
            }
            ASSERT_LT((m - expected_m).cwiseAbs().maxCoeff(), 1e-9 * (1 + expected_m.cwiseAbs().maxCoeff())) << "mass matrix, sample " << sample;

            // Forward dynamics: KDL's inverse dynamics of the accelerations found gives the torques back.
            const Eigen::VectorXd acceleration = system.computeJointAccelerations(q, dq, tau);
            ASSERT_TRUE(acceleration.allFinite());
            const Eigen::VectorXd back = kdl.torques(system, q, dq, acceleration, KDL::Vector(0, 0, -9.81));
            ASSERT_LT((back - tau).cwiseAbs().maxCoeff(), 1e-8 * (1 + tau.cwiseAbs().maxCoeff())) << "forward dynamics, sample " << sample;
        }
    }

    /// The robot file written from `system`, read back by the YAML loader.
    System<double> throughRobotFile(const System<double> &system)
    {
        return loadSystemFromString<double>(toRobotFile(system), "written robot file");
    }

    struct RealRobot
    {
        const char *file;
        int dof;        // independent moving joints
        int moving;     // all moving joints
        int followers;  // mimic joints
    };

    // The counts are those SOURCES.md states of each file.
    const RealRobot real_robots[] = {
        { "franka_panda.urdf", 8, 9, 1 }, { "ur10.urdf", 6, 6, 0 }, { "kuka_iiwa7.urdf", 7, 7, 0 }, { "solo12.urdf", 12, 12, 0 }, { "nao.urdf", 25, 42, 17 },
    };
}  // namespace

TEST(RealRobots, EachLoadsAndEqualsKdlsTree)
{
    for (const RealRobot &robot : real_robots)
    {
        const std::string urdf = real_directory + robot.file;
        const System<double> system = loadSystemFromUrdf<double>(urdf);
        EXPECT_EQ(system.getDoF(), robot.dof) << robot.file;
        EXPECT_EQ(static_cast<int>(system.getMovingJointNames().size()), robot.moving) << robot.file;
        int followers = 0;
        for (const std::string &j : system.getMovingJointNames())
        {
            followers += system.getJoint(j).isFollower();
        }
        EXPECT_EQ(followers, robot.followers) << robot.file;
        EXPECT_EQ(system.hasFollowers(), robot.followers > 0);
        compareTreeWithKdl(system, urdf, 100);
    }
}

TEST(RealRobots, TheWrittenRobotFileLoadsBackIntoTheSameSystem)
{
    for (const RealRobot &robot : real_robots)
    {
        const std::string urdf = real_directory + robot.file;
        const System<double> system = loadSystemFromUrdf<double>(urdf);
        const System<double> back = throughRobotFile(system);
        EXPECT_EQ(back.getJointNames(), system.getJointNames()) << robot.file;
        EXPECT_EQ(back.getMovingJointNames(), system.getMovingJointNames()) << robot.file;
        compareTreeWithKdl(back, urdf, 20);
    }
}

TEST(RealRobots, ThePandasFingersFollowEachOther)
{
    const System<double> panda = loadSystemFromUrdf<double>(real_directory + "franka_panda.urdf");
    const Joint<double> &second = panda.getJoint("panda_finger_joint2");
    ASSERT_TRUE(second.isFollower());
    EXPECT_EQ(second.getMimic()->joint, "panda_finger_joint1");
    EXPECT_EQ(second.getMimic()->multiplier, 1.0);
    EXPECT_EQ(second.getMimic()->offset, 0.0);
    const std::vector<std::string> &names = panda.getJointNames();
    EXPECT_EQ(std::count(names.begin(), names.end(), "panda_finger_joint2"), 0) << "a follower is no coordinate";
    Eigen::VectorXd q = Eigen::VectorXd::Zero(panda.getDoF());
    const auto finger = std::find(names.begin(), names.end(), "panda_finger_joint1") - names.begin();
    q(finger) = 0.03;
    q(3) = -1.5;  // joint 4's range excludes 0
    const Eigen::VectorXd all = panda.getMovingJointPositions(q);
    const std::vector<std::string> &moving = panda.getMovingJointNames();
    const auto second_index = std::find(moving.begin(), moving.end(), "panda_finger_joint2") - moving.begin();
    EXPECT_EQ(all(second_index), 0.03);
    // Both fingers open by 3 cm from the hand's centre plane, in opposite directions (the second finger's axis is -y).
    const Motor<double> hand = panda.computeLinkMotor("panda_hand", q);
    const Eigen::Vector3d left = Motor<double>(hand.inverse() * panda.computeLinkMotor("panda_leftfinger", q)).getTranslation();
    const Eigen::Vector3d right = Motor<double>(hand.inverse() * panda.computeLinkMotor("panda_rightfinger", q)).getTranslation();
    EXPECT_NEAR(left.y(), 0.03, 1e-12);
    EXPECT_NEAR(right.y(), -0.03, 1e-12);
}

// The shipped Panda is franka_description's: FrankaEmikaRobot's TCP (the shipped panda.yaml, fingers held) is
// panda_hand_tcp of the unedited franka_description file, computed by KDL.
TEST(RealRobots, FrankaEmikaRobotsTcpIsFrankaDescriptions)
{
    const FrankaEmikaRobot<double> robot;
    KDL::Tree tree;
    ASSERT_TRUE(kdl_parser::treeFromFile(real_directory + "franka_panda.urdf", tree));
    KDL::Chain chain;
    ASSERT_TRUE(tree.getChain("panda_link0", "panda_hand_tcp", chain));
    ASSERT_EQ(chain.getNrOfJoints(), 7u);
    KDL::ChainFkSolverPos_recursive fk(chain);
    std::mt19937 rng(31);
    for (int sample = 0; sample < 1000; ++sample)
    {
        const Eigen::Matrix<double, 7, 1> q = robot.getRandomConfiguration(rng);
        KDL::JntArray kq(7);
        kq.data = q;
        KDL::Frame frame;
        ASSERT_GE(fk.JntToCart(kq, frame), 0);
        ASSERT_LT((robot.getEEMotor(q).toTransformationMatrix() - toMatrix(frame)).cwiseAbs().maxCoeff(), 1e-12) << "sample " << sample;
    }
}

namespace
{
    /// What real files contain, in one file: mimic chains with negative multipliers and offsets, a follower of a
    /// follower of a fixed joint, `<axis xyz="0 0 0">` on fixed joints, `<joint>` elements inside
    /// `<transmission>` and `<gazebo>`, joints listed before the joint attaching their parent, a link and a
    /// joint with the same name, `/` in names, numbers like 9E-06, .649 and 30., an identity written as rpy
    /// (pi, pi, pi), continuous joints with and without <limit>, zero-mass frame links and limits excluding 0.
    const char *edge_cases = R"(<?xml version="1.0"?>
<robot name="edge_cases">
  <link name="base"/>
  <joint name="arm/elbow" type="revolute">
    <parent link="upper"/><child link="fore"/>
    <origin xyz=".649 0 0" rpy="3.141592653589793 3.141592653589793 3.141592653589793"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.2" upper="2.5" velocity="30." effort="100"/>
  </joint>
  <transmission name="t1">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="arm/elbow"><hardwareInterface>EffortJointInterface</hardwareInterface></joint>
    <actuator name="m1"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
  <gazebo reference="arm/elbow"><joint name="arm/elbow"/></gazebo>
  <joint name="upper" type="continuous">
    <parent link="base"/><child link="upper"/>
    <origin xyz="0 0 0.3"/>
    <axis xyz="0 0 2"/>
  </joint>
  <link name="upper">
    <inertial><origin xyz="0.3 0 0" rpy="0.1 0.2 0.3"/><mass value="2.5"/>
      <inertia ixx="9E-03" ixy="1e-4" ixz="0" iyy="0.04" iyz="0" izz="0.045"/></inertial>
  </link>
  <link name="fore">
    <inertial><origin xyz="0.2 0 0"/><mass value="1.2"/><inertia ixx="2e-3" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial>
  </link>
  <joint name="wrist" type="continuous">
    <parent link="fore"/><child link="hand"/>
    <origin xyz="0.4 0 0"/>
    <axis xyz="1 0 0"/>
    <limit effort="10" velocity="5"/>
  </joint>
  <link name="hand">
    <inertial><mass value="0.5"/><inertia ixx="1e-3" ixy="0" ixz="0" iyy="1e-3" iyz="0" izz="1e-3"/></inertial>
  </link>
  <joint name="tool_frame_joint" type="fixed">
    <parent link="hand"/><child link="tool_frame"/>
    <origin xyz="0.1 0 0"/>
    <axis xyz="0 0 0"/>
  </joint>
  <link name="tool_frame">
    <inertial><mass value="0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>
  <joint name="finger_a" type="prismatic">
    <parent link="hand"/><child link="finger_a"/>
    <origin xyz="0.05 0.01 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" velocity="0.2" effort="20"/>
  </joint>
  <link name="finger_a">
    <inertial><mass value="0.05"/><inertia ixx="9E-06" ixy="0" ixz="0" iyy="9E-06" iyz="0" izz="9E-06"/></inertial>
  </link>
  <joint name="finger_b" type="prismatic">
    <parent link="hand"/><child link="finger_b"/>
    <origin xyz="0.05 -0.01 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.04" upper="0" velocity="0.2" effort="20"/>
    <mimic joint="finger_a" multiplier="-1"/>
  </joint>
  <link name="finger_b">
    <inertial><mass value="0.05"/><inertia ixx="9E-06" ixy="0" ixz="0" iyy="9E-06" iyz="0" izz="9E-06"/></inertial>
  </link>
  <joint name="finger_b_tip" type="revolute">
    <parent link="finger_b"/><child link="finger_b_tip"/>
    <origin xyz="0 0 0.02"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/>
    <mimic joint="finger_b" multiplier="-2.5" offset="0.1"/>
  </joint>
  <link name="finger_b_tip">
    <inertial><mass value="0.01"/><inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/></inertial>
  </link>
  <joint name="camera_mount" type="fixed">
    <parent link="upper"/><child link="camera_mount"/>
    <origin xyz="0.1 0.05 0"/>
    <axis xyz="0 0 0"/>
    <mimic joint="upper"/>
  </joint>
  <link name="camera_mount"/>
  <joint name="camera_tilt" type="revolute">
    <parent link="camera_mount"/><child link="camera"/>
    <origin xyz="0 0 0.02"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5" upper="0.5" velocity="1" effort="1"/>
    <mimic joint="camera_mount" multiplier="3" offset="0.25"/>
  </joint>
  <link name="camera">
    <inertial><mass value="0.1"/><inertia ixx="1e-5" ixy="0" ixz="0" iyy="1e-5" iyz="0" izz="1e-5"/></inertial>
  </link>
</robot>
)";

    std::string writeTemporary(const std::string &name, const std::string &text)
    {
        const std::string path = (std::filesystem::temp_directory_path() / name).string();
        std::ofstream(path) << text;
        return path;
    }
}  // namespace

TEST(RealRobots, EdgeCasesOfRealFiles)
{
    const std::string path = writeTemporary("gafro_edge_cases.urdf", edge_cases);
    const System<double> system = loadSystemFromUrdf<double>(path);
    EXPECT_EQ(system.getJointNames(), (std::vector<std::string>{ "upper", "arm/elbow", "wrist", "finger_a" }));
    EXPECT_EQ(system.getMovingJointNames().size(), 7u);
    EXPECT_TRUE(system.hasLink("upper") && system.hasJoint("upper"));
    EXPECT_DOUBLE_EQ(system.getJoint("arm/elbow").getLimits().velocity, 30.0);
    EXPECT_TRUE(std::isinf(system.getJoint("upper").getLimits().upper)) << "a continuous joint without <limit>";
    EXPECT_DOUBLE_EQ(system.getJoint("wrist").getLimits().effort, 10.0);
    // The follower of a follower: finger_b_tip = -2.5 (-finger_a) + 0.1; camera_tilt follows a fixed joint: 0.25.
    const Eigen::MatrixXd g = system.getCouplingMatrix();
    const std::vector<std::string> &moving = system.getMovingJointNames();
    const auto row = [&](const std::string &name) { return std::find(moving.begin(), moving.end(), name) - moving.begin(); };
    EXPECT_EQ(g(row("finger_b"), 3), -1.0);
    EXPECT_EQ(g(row("finger_b_tip"), 3), 2.5);
    EXPECT_EQ(g.row(row("camera_tilt")).cwiseAbs().sum(), 0.0);
    const Eigen::Vector4d q(0.3, 1.0, -0.4, 0.02);
    const Eigen::VectorXd all = system.getMovingJointPositions(q);
    EXPECT_DOUBLE_EQ(all(row("finger_b_tip")), 2.5 * 0.02 + 0.1);
    EXPECT_DOUBLE_EQ(all(row("camera_tilt")), 0.25);
    compareTreeWithKdl(system, path, 100);
    compareTreeWithKdl(throughRobotFile(system), path, 20);
    std::filesystem::remove(path);
}

TEST(RealRobots, MimicBlocksInRobotFiles)
{
    const std::string head = "links:\n  - name: a\n    inertial: {mass: 1, inertia: [1, 0, 0, 1, 0, 1]}\n  - name: b\n    inertial: {mass: 1, inertia: [1, 0, 0, 1, 0, 1]}\n"
                             "  - name: c\n    inertial: {mass: 1, inertia: [1, 0, 0, 1, 0, 1]}\njoints:\n"
                             "  - {name: j, type: continuous, parent: a, child: b, axis: [0, 0, 1]}\n";
    const System<double> s = loadSystemFromString<double>(head + "  - {name: k, type: continuous, parent: b, child: c, axis: [0, 0, 1], mimic: {joint: j, multiplier: -2, offset: 0.5}}\n");
    EXPECT_EQ(s.getDoF(), 1);
    EXPECT_DOUBLE_EQ(s.getMovingJointPositions(Eigen::VectorXd::Constant(1, 0.25))(1), 0.0);
    const auto error = [&](const std::string &joint_k) {
        try
        {
            (void)loadSystemFromString<double>(head + joint_k, "mimic.yaml");
        }
        catch (const RobotFileError &e)
        {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_EQ(error("  - {name: k, type: continuous, parent: b, child: c, axis: [0, 0, 1], mimic: {joint: q}}\n"),
              "mimic.yaml:10: joint 'k': it mimics joint 'q', which does not exist; nearest: k, j");
    EXPECT_NE(error("  - {name: k, type: continuous, parent: b, child: c, axis: [0, 0, 1], mimic: {joint: j, multipler: 2}}\n")
                .find("unknown key 'multipler' in the mimic of joint 'k'; did you mean 'multiplier'?"),
              std::string::npos);
    EXPECT_NE(error("  - {name: k, type: continuous, parent: b, child: c, axis: [0, 0, 1], mimic: {multiplier: 2}}\n").find("missing key 'joint'"),
              std::string::npos);
    EXPECT_NE(error("  - {name: k, type: continuous, parent: b, child: c, axis: [0, 0, 1], mimic: {joint: j, offset: nan}}\n").find("offset"),
              std::string::npos);
}

TEST(RealRobots, TheLinkJacobianEqualsTheManipulatorsInEachFrame)
{
    const FrankaEmikaRobot<double> panda;
    std::mt19937 rng(3);
    for (int sample = 0; sample < 100; ++sample)
    {
        const Eigen::Matrix<double, 7, 1> q = panda.getRandomConfiguration(rng);
        const std::string ee_link = panda.getJoint(panda.getEEJoint()).getChildLink();
        for (const ReferenceFrame frame : { ReferenceFrame::world, ReferenceFrame::local, ReferenceFrame::local_world_aligned })
        {
            const Eigen::MatrixXd expected = panda.getJacobian(q, frame);
            const Eigen::MatrixXd actual = panda.computeLinkJacobian(ee_link, Eigen::VectorXd(q), frame);
            ASSERT_LT((actual - expected).cwiseAbs().maxCoeff(), 1e-12) << "frame " << static_cast<int>(frame) << ", sample " << sample;
        }
    }
}

namespace
{
    std::string inertiaRobot(const std::string &izz)
    {
        return "<robot name=\"r\">\n  <link name=\"a\"/>\n  <link name=\"b\">\n    <inertial><mass value=\"1\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"" +
               izz + "\"/></inertial>\n  </link>\n  <joint name=\"j\" type=\"continuous\"><parent link=\"a\"/><child link=\"b\"/><axis xyz=\"0 0 1\"/></joint>\n</robot>\n";
    }

    std::string loadError(const std::string &xml, RobotFileOptions options)
    {
        try
        {
            (void)loadSystemFromUrdfString<double>(xml, "inertia.urdf", options);
        }
        catch (const RobotFileError &e)
        {
            return e.what();
        }
        return "no error";
    }
}  // namespace

// 1 + 1 < 2.1 breaks the triangle inequality by 0.1 / 4.1 = 2.4 % of the moments' sum: slight. 1 + 1 < 5: 43 %.
TEST(RealRobots, InertiaPolicy)
{
    const std::string slight = inertiaRobot("2.1"), gross = inertiaRobot("5");
    RobotFileOptions options;
    const System<double> warned = loadSystemFromUrdfString<double>(slight, "inertia.urdf");
    ASSERT_EQ(warned.getWarnings().size(), 1u);
    const std::string warning = warned.getWarnings().front();
    EXPECT_EQ(warning.rfind("inertia.urdf:4: link 'b': the principal moments", 0), 0u) << warning;
    EXPECT_NE(warning.find("break the triangle inequality I1 + I2 >= I3 by 2.43"), std::string::npos) << warning;
    EXPECT_NE(warning.find("loaded as written"), std::string::npos) << warning;
    EXPECT_DOUBLE_EQ(warned.getLink("b").getInertia().tensorAboutCenterOfMass()(2, 2), 2.1);

    options.inertia = InertiaPolicy::strict;
    EXPECT_NE(loadError(slight, options).find("inertia.urdf:4: link 'b': the principal moments"), std::string::npos);
    EXPECT_NE(loadError(slight, options).find("inertia policy 'strict'"), std::string::npos);

    options.inertia = InertiaPolicy::balance;
    const System<double> balanced = loadSystemFromUrdfString<double>(slight, "inertia.urdf", options);
    ASSERT_EQ(balanced.getWarnings().size(), 1u);
    EXPECT_NE(balanced.getWarnings().front().find("balanced"), std::string::npos);
    EXPECT_LT((balanced.getLink("b").getInertia().tensorAboutCenterOfMass() - Eigen::Matrix3d::Identity() * (4.1 / 3)).cwiseAbs().maxCoeff(), 1e-15);

    for (const InertiaPolicy policy : { InertiaPolicy::warn, InertiaPolicy::strict, InertiaPolicy::balance })
    {
        options.inertia = policy;
        EXPECT_EQ(loadError(gross, options).rfind("inertia.urdf:4: link 'b': the principal moments", 0), 0u) << toString(policy);
    }
    options.inertia = InertiaPolicy::ignore;
    const System<double> kinematic = loadSystemFromUrdfString<double>(gross, "inertia.urdf", options);
    ASSERT_EQ(kinematic.getWarnings().size(), 1u);
    EXPECT_NE(kinematic.getWarnings().front().find("without inertia"), std::string::npos);
    EXPECT_EQ(kinematic.getLink("b").getInertia().mass(), 0.0);
    // Negative masses stay errors under every policy.
    const std::string negative = "<robot name=\"r\">\n  <link name=\"a\">\n    <inertial><mass value=\"-1\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial>\n  </link>\n</robot>";
    EXPECT_NE(loadError(negative, options).find("mass must be in [0, 1e6] kg"), std::string::npos);
    // The YAML loader applies the same policy, at the inertial's line.
    const std::string yaml = "links:\n  - name: a\n  - name: b\n    inertial: {mass: 1, inertia: [1, 0, 0, 1, 0, 2.1]}\njoints:\n"
                             "  - {name: j, type: continuous, parent: a, child: b, axis: [0, 0, 1]}\n";
    const System<double> from_yaml = loadSystemFromString<double>(yaml, "inertia.yaml");
    ASSERT_EQ(from_yaml.getWarnings().size(), 1u);
    EXPECT_EQ(from_yaml.getWarnings().front().rfind("inertia.yaml:4: link 'b'", 0), 0u) << from_yaml.getWarnings().front();
    options.inertia = InertiaPolicy::strict;
    EXPECT_THROW((void)loadSystemFromString<double>(yaml, "inertia.yaml", options), RobotFileError);
    // A system built in code stays strict.
    System<double> code("code");
    code.addLink(Link<double>("a"));
    Link<double> b("b");
    Eigen::Matrix3d tensor = Eigen::Matrix3d::Identity();
    tensor(2, 2) = 2.1;
    b.setInertia(Inertia<double>(1.0, Eigen::Vector3d::Zero(), tensor));
    code.addLink(b);
    ContinuousJoint<double> j("j");
    j.setParentLink("a");
    j.setChildLink("b");
    j.setAxis(Eigen::Vector3d::UnitZ());
    code.addJoint(j);
    EXPECT_THROW(code.finalize(), SystemError);
    code.setInertiaPolicy(InertiaPolicy::warn);
    EXPECT_NO_THROW(code.finalize());
}

// A URDF without inertials (kinematics-only vendor files): kinematics work, forward dynamics refuses with the
// joint and link, in System and Manipulator, with and without followers; never NaN.
TEST(RealRobots, ForwardDynamicsOfASingularMassMatrixIsAnError)
{
    const std::string xml = "<robot name=\"kinematic\">\n  <link name=\"a\"/>\n  <link name=\"b\"/>\n  <link name=\"c\"/>\n"
                            "  <joint name=\"j1\" type=\"continuous\"><parent link=\"a\"/><child link=\"b\"/><axis xyz=\"0 0 1\"/></joint>\n"
                            "  <joint name=\"j2\" type=\"continuous\"><parent link=\"b\"/><child link=\"c\"/><origin xyz=\"0.5 0 0\"/><axis xyz=\"0 1 0\"/></joint>\n</robot>\n";
    const System<double> system = loadSystemFromUrdfString<double>(xml, "kinematic.urdf");
    const Eigen::VectorXd q = Eigen::Vector2d(0.3, -0.2), dq = Eigen::Vector2d(0.1, 0.2), tau = Eigen::Vector2d(1, 1);
    EXPECT_TRUE(system.computeLinkMotor("c", q).vector().allFinite());
    try
    {
        (void)system.computeJointAccelerations(q, dq, tau);
        ADD_FAILURE() << "no error";
    }
    catch (const SingularMassMatrixError &e)
    {
        EXPECT_EQ(e.joint(), "j2");
        EXPECT_EQ(e.link(), "c");
        EXPECT_NE(std::string(e.what()).find("joint 'j2' moves link 'c'"), std::string::npos) << e.what();
    }
    const Manipulator<double, 2> arm(system, "j2");
    EXPECT_THROW((void)arm.computeJointAccelerations(Eigen::Vector2d(q), Eigen::Vector2d(dq), Eigen::Vector2d(tau)), SingularMassMatrixError);

    // A mass at c only: j2 moves it, j1 too (0.5 m from its axis): regular. With followers: the reduced matrix.
    const std::string with_mass = "<robot name=\"k\">\n  <link name=\"a\"/>\n  <link name=\"b\"/>\n  <link name=\"c\">\n"
                                  "    <inertial><origin xyz=\"0.2 0 0\"/><mass value=\"1\"/><inertia ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"0\" iyz=\"0\" izz=\"0\"/></inertial></link>\n"
                                  "  <joint name=\"j1\" type=\"continuous\"><parent link=\"a\"/><child link=\"b\"/><axis xyz=\"0 0 1\"/></joint>\n"
                                  "  <joint name=\"j2\" type=\"continuous\"><parent link=\"b\"/><child link=\"c\"/><origin xyz=\"0.5 0 0\"/><axis xyz=\"1 0 0\"/></joint>\n</robot>\n";
    const System<double> point_mass = loadSystemFromUrdfString<double>(with_mass, "point_mass.urdf");
    // j2 turns about x through the mass's line: it moves no inertia.
    EXPECT_THROW((void)point_mass.computeJointAccelerations(q, dq, tau), SingularMassMatrixError);
    const std::string followed = xml.substr(0, xml.rfind("<axis xyz=\"0 1 0\"/>")) + "<axis xyz=\"0 1 0\"/><mimic joint=\"j1\"/></joint>\n</robot>\n";
    const System<double> coupled = loadSystemFromUrdfString<double>(followed, "followed.urdf");
    ASSERT_EQ(coupled.getDoF(), 1);
    EXPECT_THROW((void)coupled.computeJointAccelerations(Eigen::VectorXd::Constant(1, 0.1), Eigen::VectorXd::Zero(1), Eigen::VectorXd::Ones(1)),
                 SingularMassMatrixError);
}

namespace
{
    /// root -a-> l1 -b-> l2 -c-> l3, revolute about z, 0.5 m apart along x; b follows a (offset 0.3), c follows b.
    System<double> followerChain()
    {
        System<double> s("followers");
        for (const char *name : { "root", "l1", "l2", "l3" })
        {
            Link<double> link(name);
            link.setInertia(Inertia<double>(1.0, Eigen::Vector3d(0.1, 0, 0), Eigen::Matrix3d::Identity() * 0.01));
            s.addLink(link);
        }
        const char *links[] = { "root", "l1", "l2", "l3" };
        const char *names[] = { "a", "b", "c" };
        for (int k = 0; k < 3; ++k)
        {
            ContinuousJoint<double> j(names[k]);
            j.setParentLink(links[k]);
            j.setChildLink(links[k + 1]);
            j.setFrame(Motor<double>(Translator<double>(Eigen::Vector3d(k ? 0.5 : 0.0, 0, 0))));
            j.setAxis(Eigen::Vector3d::UnitZ());
            if (k == 1)
            {
                j.setMimic({ "a", 1.0, 0.3 });
            }
            if (k == 2)
            {
                j.setMimic({ "b", 1.0, 0.0 });
            }
            s.addJoint(j);
        }
        s.finalize();
        return s;
    }
}  // namespace

// A subtree below a follower's master: the followers (also the follower of the follower) stay where their coupling
// puts them for the master at 0.
TEST(RealRobots, ASubtreeKeepsFollowersOfAMasterAboveItWhereTheyWere)
{
    const System<double> s = followerChain();
    ASSERT_EQ(s.getDoF(), 1);
    const System<double> below = s.subtree("l1");
    EXPECT_EQ(below.getDoF(), 0);
    const Motor<double> l1 = s.computeLinkMotor("l1", Eigen::VectorXd::Zero(1));
    const Motor<double> expected(l1.inverse() * s.computeLinkMotor("l3", Eigen::VectorXd::Zero(1)));
    EXPECT_LT((below.computeLinkMotor("l3", Eigen::VectorXd::Zero(0)).toTransformationMatrix() - expected.toTransformationMatrix()).cwiseAbs().maxCoeff(), 1e-12);
}

// Off the chain: a follower of a fixed joint (it moves with nothing) is held too, so that the chain is a Manipulator.
TEST(RealRobots, HoldingJointsOffTheChainHoldsFollowersOfFixedJoints)
{
    const std::string xml = "<robot name=\"r\">\n  <link name=\"a\"/>\n  <link name=\"b\"/>\n  <link name=\"c\"/>\n  <link name=\"d\"/>\n"
                            "  <joint name=\"arm\" type=\"continuous\"><parent link=\"a\"/><child link=\"b\"/><axis xyz=\"0 0 1\"/></joint>\n"
                            "  <joint name=\"mount\" type=\"fixed\"><parent link=\"a\"/><child link=\"c\"/></joint>\n"
                            "  <joint name=\"finger\" type=\"continuous\"><parent link=\"c\"/><child link=\"d\"/><axis xyz=\"1 0 0\"/>"
                            "<mimic joint=\"mount\" offset=\"0.2\"/></joint>\n</robot>\n";
    const System<double> system = loadSystemFromUrdfString<double>(xml, "fixed_master.urdf");
    ASSERT_EQ(system.getDoF(), 1);
    std::vector<std::pair<std::string, double>> held;
    const Manipulator<double, 1> arm(holdingJointsOffChain(system, "arm", &held), "arm");
    EXPECT_EQ(held, (std::vector<std::pair<std::string, double>>{ { "finger", 0.2 } }));
    EXPECT_EQ(arm.getMovingJointNames(), (std::vector<std::string>{ "arm" }));
}

// A slightly negative principal moment must not hide a large triangle violation.
TEST(RealRobots, InertiaDiagnosisWeighsEveryViolation)
{
    const Inertia<double> both(1.0, Eigen::Vector3d::Zero(), Eigen::Vector3d(-0.01, 0.01, 1.0).asDiagonal().toDenseMatrix());
    EXPECT_EQ(both.diagnose().severity, InertiaDiagnosis::Severity::invalid) << both.diagnose().problem;
    EXPECT_NE(both.diagnose().problem.find("triangle"), std::string::npos) << both.diagnose().problem;
    const Inertia<double> slight(1.0, Eigen::Vector3d::Zero(), Eigen::Vector3d(-0.001, 1.0, 1.0).asDiagonal().toDenseMatrix());
    EXPECT_EQ(slight.diagnose().severity, InertiaDiagnosis::Severity::slight) << slight.diagnose().problem;
}
