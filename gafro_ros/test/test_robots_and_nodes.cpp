// Robots from URDF text and robot_description, the solver behind the inverse-kinematics node, robots as rviz markers,
// the primitive list of the primitive publisher, and the urdf_to_yaml converter (run as a program).
#include "kdl_frame.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gafro/urdf.hpp>
#include <gafro_ros/inverse_kinematics_solver.hpp>
#include <gafro_ros/primitive_publisher.hpp>
#include <gafro_ros/robot_description.hpp>
#include <gafro_ros/robot_markers.hpp>
#include <gtest/gtest.h>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl_parser/kdl_parser.hpp>
#include <map>
#include <optional>
#include <random>
#include <sstream>

namespace
{
    const std::string robots = GAFRO_ROBOT_DIRECTORY;
    const std::string test_directory = GAFRO_ROS_TEST_DIRECTORY;
    /// The real vendors' URDF files of gafro's tests (see SOURCES.md there).
    const std::string real_robots = test_directory + "/../../gafro/tests/robots/real";

    std::string read(const std::string &path)
    {
        std::ifstream file(path);
        std::stringstream s;
        s << file.rdbuf();
        return s.str();
    }

    /// Runs a command; returns its exit status and what it printed (stdout and stderr).
    std::pair<int, std::string> run(const std::string &command)
    {
        const std::string output = (std::filesystem::temp_directory_path() / ("gafro_ros_test_" + std::to_string(::getpid()) + ".out")).string();
        const int status = std::system((command + " > " + output + " 2>&1").c_str());
        const std::string printed = read(output);
        std::filesystem::remove(output);
        return { WEXITSTATUS(status), printed };
    }

    /// The end-effector pose by Orocos KDL on the same URDF: an oracle independent of gafro.
    Eigen::Isometry3d kdlPose(const std::string &urdf, const std::string &tip, const Eigen::VectorXd &q)
    {
        KDL::Tree tree;
        EXPECT_TRUE(kdl_parser::treeFromFile(urdf, tree));
        KDL::Chain chain;
        EXPECT_TRUE(tree.getChain(tree.getRootSegment()->first, tip, chain));
        KDL::ChainFkSolverPos_recursive fk(chain);
        KDL::JntArray kq(static_cast<unsigned>(q.size()));
        kq.data = q;
        KDL::Frame f;
        fk.JntToCart(kq, f);
        return gafro_ros_test::toIsometry(f);
    }
}  // namespace

namespace
{
    /// 20 random configurations within the solver's limits: their poses (by KDL) solved from the middle of the
    /// limits with the defaults, each solution's pose checked by KDL.
    void expectSolvesRandomPoses(const gafro_ros::ManipulatorSolver &solver, const std::string &urdf, const std::string &tip, unsigned seed)
    {
        const gafro::InverseKinematicsOptions<double> options;  // the defaults
        std::mt19937 rng(seed);
        for (int k = 0; k < 20; ++k)
        {
            Eigen::VectorXd q(solver.getDoF());
            for (int i = 0; i < solver.getDoF(); ++i)
            {
                q(i) = std::uniform_real_distribution<double>(solver.getJointLimitsMin()(i), solver.getJointLimitsMax()(i))(rng);
            }
            const Eigen::Isometry3d target = kdlPose(urdf, tip, q);
            const gafro_ros::InverseKinematicsSolution s = solver.solve(gafro::Motor<double>(target), solver.getNeutralConfiguration(), options);
            ASSERT_TRUE(s.success()) << s.status;
            EXPECT_LT((kdlPose(urdf, tip, s.q).matrix() - target.matrix()).cwiseAbs().maxCoeff(), 1e-8);
        }
    }
}  // namespace

TEST(UrdfToYaml, RegeneratesTheShippedRobotFiles)
{
    const std::filesystem::path folder = std::filesystem::temp_directory_path() / ("gafro_ros_urdf_to_yaml_" + std::to_string(::getpid()));
    std::filesystem::create_directories(folder);
    for (const std::string robot : { "panda", "ur5" })
    {
        // The converter names its input by file name: convert a copy with the shipped name.
        const std::string yaml = (folder / (robot + ".yaml")).string();
        const auto [status, printed] = run(std::string(URDF_TO_YAML) + " " + robots + "/" + robot + ".urdf " + yaml);
        EXPECT_EQ(status, 0) << printed;
        EXPECT_NE(printed.find("wrote " + yaml + ": robot '" + robot + "'"), std::string::npos) << printed;
        EXPECT_EQ(read(yaml), read(robots + "/" + robot + ".yaml")) << robot << ".yaml is not the converter's output: regenerate it";
    }
    std::filesystem::remove_all(folder);
}

TEST(UrdfToYaml, FailsCleanlyWithoutWritingAnything)
{
    const std::filesystem::path folder = std::filesystem::temp_directory_path() / ("gafro_ros_urdf_to_yaml_bad_" + std::to_string(::getpid()));
    std::filesystem::create_directories(folder);
    const std::string bad = (folder / "bad.urdf").string();
    std::ofstream(bad) << "<robot name=\"r\">\n  <link name=\"a\"/>\n  <link name=\"b\"/>\n"
                          "  <joint name=\"j\" type=\"floating\"><parent link=\"a\"/><child link=\"b\"/></joint>\n</robot>\n";
    const std::string out = (folder / "out.yaml").string();
    auto [status, printed] = run(std::string(URDF_TO_YAML) + " " + bad + " " + out);
    EXPECT_NE(status, 0);
    EXPECT_NE(printed.find(bad + ":4: joint 'j': floating joints are not supported"), std::string::npos) << printed;
    EXPECT_FALSE(std::filesystem::exists(out));
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(folder), std::filesystem::directory_iterator()), 1);  // no temporary left

    std::ofstream(bad) << "<robot name=\"r\" xmlns:xacro=\"http://www.ros.org/wiki/xacro\">\n  <xacro:include filename=\"arm.xacro\"/>\n</robot>\n";
    std::tie(status, printed) = run(std::string(URDF_TO_YAML) + " " + bad + " " + out);
    EXPECT_NE(status, 0);
    EXPECT_NE(printed.find("is xacro, not URDF: expand the file first"), std::string::npos) << printed;
    EXPECT_FALSE(std::filesystem::exists(out));

    std::tie(status, printed) = run(std::string(URDF_TO_YAML) + " " + (folder / "missing.urdf").string() + " " + out);
    EXPECT_NE(status, 0);
    EXPECT_NE(printed.find("missing.urdf: cannot open the URDF file"), std::string::npos) << printed;

    std::tie(status, printed) = run(std::string(URDF_TO_YAML));
    EXPECT_EQ(status, 2);
    EXPECT_NE(printed.find("usage: urdf_to_yaml [--inertia warn|strict|balance|ignore] INPUT.urdf OUTPUT.yaml"), std::string::npos) << printed;
    std::tie(status, printed) = run(std::string(URDF_TO_YAML) + " --inertia sometimes " + bad + " " + out);
    EXPECT_EQ(status, 2);
    EXPECT_NE(printed.find("--inertia takes warn, strict, balance or ignore"), std::string::npos) << printed;
    std::tie(status, printed) = run(std::string(URDF_TO_YAML) + " --help");
    EXPECT_EQ(status, 0) << printed;
    EXPECT_NE(printed.find("usage: urdf_to_yaml"), std::string::npos) << printed;
    std::filesystem::remove_all(folder);
}

// Each real vendor file converts, and the YAML loader reads the output back into the same system (the
// Panda's mimic fingers included).
TEST(UrdfToYaml, ConvertsTheRealRobots)
{
    const std::filesystem::path folder = std::filesystem::temp_directory_path() / ("gafro_ros_urdf_to_yaml_real_" + std::to_string(::getpid()));
    std::filesystem::create_directories(folder);
    for (const std::string robot : { "franka_panda", "ur10", "kuka_iiwa7", "solo12", "nao" })
    {
        const std::string urdf = real_robots + "/" + robot + ".urdf", yaml = (folder / (robot + ".yaml")).string();
        const auto [status, printed] = run(std::string(URDF_TO_YAML) + " " + urdf + " " + yaml);
        ASSERT_EQ(status, 0) << printed;
        const gafro::System<double> original = gafro::loadSystemFromUrdf<double>(urdf), back = gafro::loadSystem<double>(yaml);
        ASSERT_EQ(back.getJointNames(), original.getJointNames()) << robot;
        ASSERT_EQ(back.getMovingJointNames(), original.getMovingJointNames()) << robot;
        EXPECT_EQ(back.getCouplingMatrix(), original.getCouplingMatrix()) << robot;
        std::mt19937 rng(5);
        for (int sample = 0; sample < 20; ++sample)
        {
            Eigen::VectorXd q(original.getDoF());
            for (int i = 0; i < q.size(); ++i)
            {
                const auto &l = original.getJoint(original.getJointNames()[static_cast<std::size_t>(i)]).getLimits();
                q(i) = std::uniform_real_distribution<double>(std::max(l.lower, -3.0), std::min(l.upper, 3.0))(rng);
            }
            const auto a = original.computeLinkMotors(q), b = back.computeLinkMotors(q);
            for (std::size_t l = 0; l < a.size(); ++l)
            {
                ASSERT_LT((a[l].toTransformationMatrix() - b[l].toTransformationMatrix()).cwiseAbs().maxCoeff(), 1e-12)
                  << robot << ", link " << original.getLinks()[l].getName();
            }
            const Eigen::VectorXd dq = Eigen::VectorXd::Constant(q.size(), 0.3);
            EXPECT_LT((original.computeJointTorques(q, dq, dq) - back.computeJointTorques(q, dq, dq)).cwiseAbs().maxCoeff(), 1e-9) << robot;
        }
    }
    std::filesystem::remove_all(folder);
}

TEST(RobotDescription, PackageUrisResolveThroughRosPackages)
{
    EXPECT_EQ(gafro_ros::resolvePackageUri("meshes/a.stl"), std::optional<std::string>("meshes/a.stl"));
    EXPECT_EQ(gafro_ros::resolvePackageUri("file:///tmp/a.stl"), std::optional<std::string>("/tmp/a.stl"));
    const std::optional<std::string> resolved = gafro_ros::resolvePackageUri("package://gafro_ros/test/x.stl");
    ASSERT_TRUE(resolved.has_value());
    EXPECT_TRUE(std::filesystem::equivalent(std::filesystem::path(*resolved).parent_path(), test_directory));
    EXPECT_FALSE(gafro_ros::resolvePackageUri("package://no_such_package_anywhere/x.stl").has_value());

    std::vector<std::string> unresolved;
    const std::string text = gafro_ros::resolvePackageUris(
      "<mesh filename=\"package://gafro_ros/test/x.stl\"/><mesh filename=\"package://no_such_package_anywhere/y.stl\"/>", &unresolved);
    EXPECT_EQ(text.find("package://gafro_ros"), std::string::npos) << text;
    EXPECT_NE(text.find("package://no_such_package_anywhere/y.stl"), std::string::npos) << text;
    EXPECT_EQ(unresolved, (std::vector<std::string>{ "package://no_such_package_anywhere/y.stl" }));
}

TEST(ManipulatorSolver, HoldsMovingJointsOffTheChain)
{
    // The shipped Panda with the first finger's limits [0.01, 0.04]: the arm is solved, the finger held at the
    // limit nearest to 0 and its follower at the same opening, and the pose checked by KDL on the original file
    // (the fingers are off the chain).
    std::string text = read(robots + "/panda.urdf");
    const std::string first_finger = "<joint name=\"panda_finger_joint1\" type=\"prismatic\">";
    ASSERT_NE(text.find(first_finger), std::string::npos);
    const std::size_t limits = text.find("lower=\"0.0\" upper=\"0.04\"", text.find(first_finger));
    ASSERT_NE(limits, std::string::npos);
    text.replace(limits, std::string("lower=\"0.0\"").size(), "lower=\"0.01\"");
    const gafro::System<double> gripper = gafro::loadSystemFromUrdfString<double>(text, "panda with a narrower finger");
    EXPECT_EQ(gripper.getDoF(), 8);
    const gafro_ros::ManipulatorSolver solver(gripper, "panda_hand_tcp_joint");
    EXPECT_EQ(solver.getDoF(), 7);
    EXPECT_EQ(solver.getHeldJoints(), (std::vector<std::string>{ "panda_finger_joint1", "panda_finger_joint2" }));
    EXPECT_EQ(solver.getHeldPositions(), (std::vector<double>{ 0.01, 0.01 }));
    Eigen::VectorXd q(7);
    q << 0.3, -0.4, 0.2, -2.0, 0.1, 1.8, 0.5;
    const Eigen::Isometry3d target = kdlPose(robots + "/panda.urdf", "panda_hand_tcp", q);
    const gafro::InverseKinematicsOptions<double> options;  // the defaults
    const gafro_ros::InverseKinematicsSolution s = solver.solve(gafro::Motor<double>(target), solver.getNeutralConfiguration(), options);
    ASSERT_TRUE(s.success()) << s.status;
    EXPECT_LT((kdlPose(robots + "/panda.urdf", "panda_hand_tcp", s.q).matrix() - target.matrix()).cwiseAbs().maxCoeff(), 1e-8);
}

// franka_description's Panda: the second finger mimics the first. Both are held off the chain, the follower at
// its coupled value; the arm is solved and checked by KDL on the same file.
TEST(ManipulatorSolver, ServesTheRealPandaWithItsMimicFingers)
{
    const std::string urdf = real_robots + "/franka_panda.urdf";
    const gafro::System<double> panda = gafro::loadSystemFromUrdf<double>(urdf);
    EXPECT_EQ(panda.getDoF(), 8);
    const gafro_ros::ManipulatorSolver solver(panda, "panda_hand_tcp_joint");
    EXPECT_EQ(solver.getDoF(), 7);
    EXPECT_EQ(solver.getHeldJoints(), (std::vector<std::string>{ "panda_finger_joint1", "panda_finger_joint2" }));
    EXPECT_EQ(solver.getHeldPositions(), (std::vector<double>{ 0.0, 0.0 }));
    expectSolvesRandomPoses(solver, urdf, "panda_hand_tcp", 11);
}

TEST(ManipulatorSolver, SolvesThePandaFromItsUrdfCheckedByKdl)
{
    const std::string urdf = robots + "/panda.urdf";
    const gafro_ros::ManipulatorSolver solver(gafro::loadSystemFromUrdf<double>(urdf), "panda_hand_tcp_joint");
    EXPECT_EQ(solver.getDoF(), 7);
    EXPECT_EQ(solver.getRootLink(), "panda_link0");
    EXPECT_EQ(solver.getEELink(), "panda_hand_tcp");
    expectSolvesRandomPoses(solver, urdf, "panda_hand_tcp", 3);
    const gafro::InverseKinematicsOptions<double> options;  // the defaults
    // A point tool onto a plane target: the tool point reached lies on the plane (KDL's pose).
    const gafro::Plane<double> plane = gafro::Plane<double>::fromNormalAndDistance(Eigen::Vector3d(0, 0, 1), 0.3);
    const gafro_ros::InverseKinematicsSolution s =
      solver.solve(gafro::Point<double>(0, 0, 0.05), plane, solver.getNeutralConfiguration(), options);
    ASSERT_TRUE(s.success()) << s.status;
    EXPECT_NEAR((kdlPose(urdf, "panda_hand_tcp", s.q) * Eigen::Vector3d(0, 0, 0.05)).z(), 0.3, 1e-8);
    // Unsupported pairs and unsuitable chains say so.
    try
    {
        solver.solve(gafro::Plane<double>(plane), gafro::Sphere<double>(gafro::Point<double>(), 1.0), solver.getNeutralConfiguration(), options);
        ADD_FAILURE() << "a plane onto a sphere was accepted";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_NE(std::string(e.what()).find("a plane tool onto a sphere target is not supported"), std::string::npos) << e.what();
    }
    const gafro::System<double> panda = gafro::loadSystemFromUrdf<double>(urdf);
    // A chain of any length: to the fourth joint, the joints beyond it held (and the fingers, the second coupled).
    const gafro_ros::ManipulatorSolver elbow(panda, "panda_joint4");
    EXPECT_EQ(elbow.getDoF(), 4);
    EXPECT_EQ(elbow.getHeldJoints(), (std::vector<std::string>{ "panda_joint5", "panda_joint6", "panda_joint7", "panda_finger_joint1", "panda_finger_joint2" }));
    EXPECT_THROW((void)gafro_ros::ManipulatorSolver(panda, "no_such_joint"), std::invalid_argument);
    EXPECT_THROW((void)gafro_ros::ManipulatorSolver::onlyLeafJoint(panda), std::invalid_argument);  // hand_tcp and two fingers
    EXPECT_EQ(gafro_ros::ManipulatorSolver::onlyLeafJoint(gafro::loadSystemFromUrdf<double>(robots + "/ur5.urdf")), "wrist_3_joint");
}

namespace
{
    /// A configuration of the shipped Panda away from zero in every joint, by name; KDL knows no mimic joints, so the
    /// second finger, which mimics the first, is given its position too.
    const std::map<std::string, double> panda_positions = {
        { "panda_joint1", 0.4 }, { "panda_joint2", -0.6 }, { "panda_joint3", 0.5 },         { "panda_joint4", -2.0 },       { "panda_joint5", 0.7 },
        { "panda_joint6", 1.9 }, { "panda_joint7", -0.8 }, { "panda_finger_joint1", 0.03 }, { "panda_finger_joint2", 0.03 }
    };

    /// The joint vector of `robot` (getJointNames() order) at `positions`.
    Eigen::VectorXd configurationOf(const gafro::System<double> &robot, const std::map<std::string, double> &positions)
    {
        Eigen::VectorXd q(robot.getDoF());
        for (int i = 0; i < robot.getDoF(); ++i)
        {
            q(i) = positions.at(robot.getJointNames()[static_cast<std::size_t>(i)]);
        }
        return q;
    }

    /// The frame of `link` in the root link's frame by Orocos KDL, the joints at `positions` by name.
    KDL::Frame kdlLinkFrame(const KDL::Tree &tree, const std::string &link, const std::map<std::string, double> &positions)
    {
        const std::string root = tree.getRootSegment()->first;
        if (link == root)
        {
            return KDL::Frame::Identity();
        }
        KDL::Chain chain;
        EXPECT_TRUE(tree.getChain(root, link, chain)) << link;
        KDL::JntArray q(chain.getNrOfJoints());
        unsigned j = 0;
        for (unsigned s = 0; s < chain.getNrOfSegments(); ++s)
        {
            const KDL::Joint &joint = chain.getSegment(s).getJoint();
            if (joint.getType() != KDL::Joint::Fixed)
            {
                q(j++) = positions.at(joint.getName());
            }
        }
        KDL::ChainFkSolverPos_recursive fk(chain);
        KDL::Frame f;
        EXPECT_GE(fk.JntToCart(q, f), 0) << link;
        return f;
    }

    /// A marker's pose as an isometry, written out with Eigen (no gafro_ros conversion).
    Eigen::Isometry3d isometryOf(const visualization_msgs::Marker &marker)
    {
        const geometry_msgs::Pose &p = marker.pose;
        Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
        x.linear() = Eigen::Quaterniond(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z).normalized().toRotationMatrix();
        x.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
        return x;
    }

    /// The index in robotPoseMarkers' array of visual k of `link`: the visuals of the links before it come first.
    std::size_t markerIndex(const gafro::System<double> &robot, const std::string &link, std::size_t k)
    {
        std::size_t index = 0;
        for (const gafro::Link<double> &l : robot.getLinks())
        {
            if (l.getName() == link)
            {
                return index + k;
            }
            index += l.getVisuals().size();
        }
        ADD_FAILURE() << "no link " << link;
        return index;
    }

    std_msgs::ColorRGBA testColour()
    {
        std_msgs::ColorRGBA c;
        c.r = 0.25f;
        c.g = 0.5f;
        c.b = 0.75f;
        c.a = 0.5f;
        return c;
    }

    /// The marker of visual k of `link` is a `type` of `scale` at the link's frame by KDL composed with `origin`, the
    /// visual's origin as the URDF file writes it.
    void expectVisualAt(const visualization_msgs::MarkerArray &markers, const gafro::System<double> &robot, const KDL::Tree &tree,
                        const std::string &link, std::size_t k, const KDL::Frame &origin, int type, const Eigen::Vector3d &scale)
    {
        const std::size_t index = markerIndex(robot, link, k);
        ASSERT_LT(index, markers.markers.size()) << link;
        const visualization_msgs::Marker &marker = markers.markers[index];
        EXPECT_EQ(marker.type, type) << link << " visual " << k;
        EXPECT_LT((Eigen::Vector3d(marker.scale.x, marker.scale.y, marker.scale.z) - scale).cwiseAbs().maxCoeff(), 1e-12) << link;
        const Eigen::Isometry3d expected = gafro_ros_test::toIsometry(kdlLinkFrame(tree, link, panda_positions) * origin);
        EXPECT_LT((isometryOf(marker).matrix() - expected.matrix()).cwiseAbs().maxCoeff(), 1e-9) << link << " visual " << k;
    }
}  // namespace

// The Panda's visual shapes at a configuration away from zero: one marker per <visual> of the file, each at its link's
// frame by KDL composed with its origin; three of them (a cylinder turned about x, a box, a finger's tilted box on the
// prismatic joint off the arm's chain) with the origin, type and size written out from the URDF file.
TEST(RobotMarkers, ThePandaAtAConfigurationCheckedByKdl)
{
    const std::string urdf = robots + "/panda.urdf";
    const gafro::System<double> panda = gafro::loadSystemFromUrdf<double>(urdf);
    KDL::Tree tree;
    ASSERT_TRUE(kdl_parser::treeFromFile(urdf, tree));
    const Eigen::VectorXd q = configurationOf(panda, panda_positions);
    const visualization_msgs::MarkerArray markers = gafro_ros::robotPoseMarkers(panda, q, "test", testColour());

    const std::string text = read(urdf);
    std::size_t visuals = 0;
    for (std::size_t at = text.find("<visual>"); at != std::string::npos; at = text.find("<visual>", at + 1))
    {
        ++visuals;
    }
    EXPECT_EQ(visuals, 33u);
    ASSERT_EQ(markers.markers.size(), visuals);

    std::size_t index = 0;
    for (const gafro::Link<double> &link : panda.getLinks())
    {
        const Eigen::Isometry3d frame = gafro_ros_test::toIsometry(kdlLinkFrame(tree, link.getName(), panda_positions));
        for (const gafro::LinkVisual<double> &visual : link.getVisuals())
        {
            const visualization_msgs::Marker &marker = markers.markers[index];
            EXPECT_EQ(marker.header.frame_id, "panda_link0");
            EXPECT_EQ(marker.ns, "test");
            EXPECT_EQ(marker.id, static_cast<int>(index));
            EXPECT_EQ(marker.action, visualization_msgs::Marker::ADD);
            EXPECT_FLOAT_EQ(marker.color.b, 0.75f);
            EXPECT_FLOAT_EQ(marker.color.a, 0.5f);
            const Eigen::Isometry3d expected = frame * visual.origin.toIsometry();
            EXPECT_LT((isometryOf(marker).matrix() - expected.matrix()).cwiseAbs().maxCoeff(), 1e-9) << link.getName();
            ++index;
        }
    }

    using visualization_msgs::Marker;
    expectVisualAt(markers, panda, tree, "panda_link4", 3, KDL::Frame(KDL::Rotation::RPY(1.5707963267948966, 0, 0), KDL::Vector(-0.0825, 0.05, 0)),
                   Marker::CYLINDER, Eigen::Vector3d(0.12, 0.12, 0.1));
    expectVisualAt(markers, panda, tree, "panda_link6", 1, KDL::Frame(KDL::Vector(0.044, 0, 0)), Marker::CUBE, Eigen::Vector3d(0.088, 0.1, 0.1));
    expectVisualAt(markers, panda, tree, "panda_leftfinger", 2,
                   KDL::Frame(KDL::Rotation::RPY(0.5235987755982988, 0, 0), KDL::Vector(0, 15.9e-3, 28.35e-3)), Marker::CUBE,
                   Eigen::Vector3d(17.5e-3, 7e-3, 23.5e-3));
}

// Spheres and meshes (the shipped robots have none): their sizes, the mesh's file as a URI rviz loads, and shapes that
// cannot be drawn left out.
TEST(RobotMarkers, SpheresMeshesAndShapesLeftOut)
{
    using visualization_msgs::Marker;
    gafro::LinkVisual<double> sphere;
    sphere.type = "sphere";
    sphere.parameters["radius"] = { 0.1 };
    const std::optional<Marker> ball = gafro_ros::visualMarker(sphere, gafro::Motor<double>(), testColour());
    ASSERT_TRUE(ball.has_value());
    EXPECT_EQ(ball->type, Marker::SPHERE);
    EXPECT_DOUBLE_EQ(ball->scale.z, 0.2);

    gafro::LinkVisual<double> mesh;
    mesh.type = "mesh";
    mesh.filename = "/opt/robot/meshes/link1.dae";
    mesh.parameters["scale"] = { 0.001, 0.002, 0.003 };
    const std::optional<Marker> shape = gafro_ros::visualMarker(mesh, gafro::Motor<double>(), testColour());
    ASSERT_TRUE(shape.has_value());
    EXPECT_EQ(shape->type, Marker::MESH_RESOURCE);
    EXPECT_EQ(shape->mesh_resource, "file:///opt/robot/meshes/link1.dae");
    EXPECT_FALSE(shape->mesh_use_embedded_materials);
    EXPECT_DOUBLE_EQ(shape->scale.y, 0.002);
    mesh.filename = "package://robot_description/meshes/link1.dae";
    mesh.parameters.clear();
    const std::optional<Marker> unscaled = gafro_ros::visualMarker(mesh, gafro::Motor<double>(), testColour());
    ASSERT_TRUE(unscaled.has_value());
    EXPECT_EQ(unscaled->mesh_resource, mesh.filename);
    EXPECT_DOUBLE_EQ(unscaled->scale.x, 1.0);

    gafro::LinkVisual<double> capsule;
    capsule.type = "capsule";
    capsule.parameters["radius"] = { 0.1 };
    EXPECT_FALSE(gafro_ros::visualMarker(capsule, gafro::Motor<double>(), testColour()).has_value());
    gafro::LinkVisual<double> box;
    box.type = "box";
    box.parameters["size"] = { 0.1, 0.2 };
    EXPECT_FALSE(gafro_ros::visualMarker(box, gafro::Motor<double>(), testColour()).has_value());
}

// A motion as ghosts: the columns evenly spaced along it, a DELETEALL first, each pose in its namespace, the colour
// from grey-blue at the start to orange at the end.
TEST(RobotMarkers, AMotionIsDrawnAsFadingPosesAfterADeleteAll)
{
    using Columns = std::vector<Eigen::Index>;
    EXPECT_EQ(gafro_ros::evenlySpacedColumns(101, 5), (Columns{ 0, 25, 50, 75, 100 }));
    EXPECT_EQ(gafro_ros::evenlySpacedColumns(11, 4), (Columns{ 0, 3, 7, 10 }));
    EXPECT_EQ(gafro_ros::evenlySpacedColumns(3, 5), (Columns{ 0, 1, 2 }));
    EXPECT_EQ(gafro_ros::evenlySpacedColumns(10, 1), (Columns{ 9 }));
    EXPECT_TRUE(gafro_ros::evenlySpacedColumns(10, 0).empty());
    EXPECT_TRUE(gafro_ros::evenlySpacedColumns(0, 5).empty());

    const gafro::System<double> panda = gafro::loadSystemFromUrdf<double>(robots + "/panda.urdf");
    const Eigen::VectorXd end = configurationOf(panda, panda_positions);
    Eigen::MatrixXd configurations(panda.getDoF(), 3);
    configurations << Eigen::VectorXd::Zero(panda.getDoF()), 0.5 * end, end;
    const visualization_msgs::MarkerArray ghosts = gafro_ros::ghostMarkers(panda, configurations);
    const std::size_t per_pose = gafro_ros::robotPoseMarkers(panda, end, "", testColour()).markers.size();
    ASSERT_EQ(ghosts.markers.size(), 1 + 3 * per_pose);
    EXPECT_EQ(ghosts.markers.front().action, visualization_msgs::Marker::DELETEALL);
    for (std::size_t k = 0; k < 3; ++k)
    {
        const visualization_msgs::Marker &first = ghosts.markers[1 + k * per_pose];
        EXPECT_EQ(first.ns, "pose_" + std::to_string(k));
        EXPECT_EQ(first.id, 0);
        EXPECT_EQ(ghosts.markers[k * per_pose + per_pose].ns, "pose_" + std::to_string(k));
    }
    // The last pose is the motion's end.
    const visualization_msgs::MarkerArray at_end = gafro_ros::robotPoseMarkers(panda, end, "pose_2", gafro_ros::ghostColour(1.0));
    EXPECT_LT((isometryOf(ghosts.markers.back()).matrix() - isometryOf(at_end.markers.back()).matrix()).cwiseAbs().maxCoeff(), 1e-12);

    const std_msgs::ColorRGBA start = ghosts.markers[1].color, last = ghosts.markers.back().color;
    EXPECT_GT(start.b, start.g);
    EXPECT_GT(start.g, start.r);
    EXPECT_GT(last.r, last.g);
    EXPECT_GT(last.g, last.b);
    EXPECT_GE(start.a, 0.35f);
    EXPECT_LE(last.a, 0.6f);
    EXPECT_GT(last.a, start.a);
    EXPECT_FLOAT_EQ(ghosts.markers[1 + per_pose].color.r, gafro_ros::ghostColour(0.5).r);
}

namespace
{
    XmlRpc::XmlRpcValue numbers(std::initializer_list<double> x)
    {
        XmlRpc::XmlRpcValue v;
        v.setSize(static_cast<int>(x.size()));
        int k = 0;
        for (double e : x)
        {
            v[k++] = e;
        }
        return v;
    }
}  // namespace

TEST(PrimitiveList, ParsesEveryKindAndNamesBadEntries)
{
    XmlRpc::XmlRpcValue list;
    list.setSize(3);
    list[0]["type"] = "sphere";
    list[0]["center"] = numbers({ 0.5, 0, 0.4 });
    list[0]["radius"] = 0.1;
    list[1]["type"] = "line";
    list[1]["point"] = numbers({ 0, 0, 0.3 });
    list[1]["direction"] = numbers({ 2, 0, 0 });
    list[1]["frame"] = "table";
    list[1]["topic"] = "edge";
    list[2]["type"] = "multivector";
    list[2]["blades"] = numbers({ 0, 6 });
    list[2]["values"] = numbers({ 1, 0.5 });
    const std::vector<gafro_ros::ListedPrimitive> parsed = gafro_ros::parsePrimitiveList(list, "world");
    ASSERT_EQ(parsed.size(), 3u);
    EXPECT_EQ(parsed[0].frame, "world");
    EXPECT_EQ(parsed[0].topic, "sphere");
    ASSERT_EQ(parsed[0].primitive.spheres.size(), 1u);
    EXPECT_EQ(parsed[0].primitive.spheres[0].radius, 0.1);
    EXPECT_EQ(parsed[1].frame, "table");
    EXPECT_EQ(parsed[1].topic, "edge");
    EXPECT_EQ(parsed[2].primitive.multivectors[0].blades, (std::vector<std::uint8_t>{ 0, 6 }));

    const auto expectMessage = [](XmlRpc::XmlRpcValue entry, const std::string &part) {
        XmlRpc::XmlRpcValue l;
        l.setSize(1);
        l[0] = entry;
        try
        {
            gafro_ros::parsePrimitiveList(l, "world");
            ADD_FAILURE() << "accepted; expected " << part;
        }
        catch (const std::invalid_argument &e)
        {
            EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
        }
    };
    XmlRpc::XmlRpcValue e;
    e["type"] = "sphere";
    e["center"] = numbers({ 0, 0 });
    e["radius"] = 1.0;
    expectMessage(e, "primitives[0] (sphere): key 'center': expected a list of 3 numbers");
    e["center"] = numbers({ 0, 0, 0 });
    e["radius"] = "big";
    expectMessage(e, "primitives[0] (sphere): key 'radius': expected a number");
    e["radius"] = 1.0;
    e["raduis"] = 1.0;
    expectMessage(e, "unknown key 'raduis'");
    XmlRpc::XmlRpcValue plane;
    plane["type"] = "plane";
    plane["normal"] = numbers({ 0, 0, 0 });
    plane["distance"] = 1.0;
    expectMessage(plane, "primitives[0] (plane): gafro_msgs/Plane.normal: expected a non-zero vector");
    XmlRpc::XmlRpcValue cube;
    cube["type"] = "cube";
    expectMessage(cube, "unknown type 'cube'");
}

// The README's rosrun command passes the list as a string: YAML text, read as the parameter server reads YAML.
TEST(PrimitiveList, ReadsTheListAsYamlText)
{
    const XmlRpc::XmlRpcValue list = gafro_ros::primitiveListFromYaml(
      "[{type: sphere, center: [0.5, 0, 0.4], radius: 0.1}, {type: line, point: [0, 0, 0.3], direction: [1, 0, 0], topic: \"edge\"}]", "~primitives");
    const std::vector<gafro_ros::ListedPrimitive> parsed = gafro_ros::parsePrimitiveList(list, "panda_link0");
    ASSERT_EQ(parsed.size(), 2u);
    ASSERT_EQ(parsed[0].primitive.spheres.size(), 1u);
    EXPECT_EQ(parsed[0].primitive.spheres[0].center.x, 0.5);
    EXPECT_EQ(parsed[0].primitive.spheres[0].radius, 0.1);
    EXPECT_EQ(parsed[0].frame, "panda_link0");
    EXPECT_EQ(parsed[1].topic, "edge");
    ASSERT_EQ(parsed[1].primitive.lines.size(), 1u);
    const auto refused = [](const std::string &text, const std::string &part) {
        try
        {
            (void)gafro_ros::parsePrimitiveList(gafro_ros::primitiveListFromYaml(text, "~primitives"), "world");
            ADD_FAILURE() << "accepted '" << text << "'";
        }
        catch (const std::invalid_argument &e)
        {
            EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
        }
    };
    refused("[{type: sphere, center: [0.5, 0, 0.4], radius: 0.1}", "~primitives: not YAML (line 1");
    refused("{type: sphere}", "~primitives: expected a list of primitives");
    refused(",", "~primitives: ");
    refused("[{type: sphere, center: [0.5, 0, 0.4], radius: \"0.1\"}]", "key 'radius': expected a number");
    refused("[{}]", "an empty map");
    refused(std::string(40, '[') + std::string(40, ']'), "nested deeper than 16 levels");
}

// The fuzz target primitive_list (fuzz/harnesses/primitive_list.cpp, compiled into this suite): its contract holds on every
// input of its corpus and on every input that ever broke it (fuzz/regressions/primitive_list); scripts/run_fuzzers.sh
// runs the long campaigns.
#include "../../fuzz/harnesses/primitive_list.cpp"
#include "../../fuzz/harnesses/replay.hpp"

GAFRO_FUZZ_REPLAY_TEST(ThePrimitiveListKeepsItsContractOnTheCorpusAndEveryRegression, "primitive_list")

int main(int argc, char **argv)
{
    testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
