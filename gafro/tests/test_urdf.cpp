// The URDF loader: robots loaded from URDF against Orocos KDL on the same files, the robot-file writer's
// round trip, and a corpus of malformed descriptions that must each give a clear error.
#include "kdl_reference.hpp"

#include <filesystem>
#include <fstream>
#include <gafro/robot/SystemWriter.hxx>
#include <gafro/urdf.hpp>
#include <numbers>
#include <regex>

using namespace gafro;
using gafro_test::compareWithKdl;

namespace
{
    const std::string test_arm = std::string(GAFRO_TEST_DIRECTORY) + "/robots/test_arm.urdf";

    /// The robot file written from `system`, loaded back by the YAML loader.
    System<double> throughRobotFile(const System<double> &system)
    {
        return loadSystemFromString<double>(toRobotFile(system), "written robot file");
    }
}  // namespace

TEST(UrdfAgainstKdl, FrankaEmikaPanda)
{
    // The fingers (prismatic, the second following the first) held closed, as FrankaEmikaRobot holds them.
    const System<double> system = holdingJointsOffChain(loadSystemFromUrdf<double>(robotDirectory() + "/panda.urdf"), "panda_hand_tcp_joint");
    compareWithKdl<7>(Manipulator<double, 7>(system, "panda_hand_tcp_joint"), robotDirectory() + "/panda.urdf", "panda_link0", "panda_hand_tcp");
    compareWithKdl<7>(Manipulator<double, 7>(throughRobotFile(system), "panda_hand_tcp_joint"), robotDirectory() + "/panda.urdf", "panda_link0",
                      "panda_hand_tcp");
}

TEST(UrdfAgainstKdl, UniversalRobotsUR5)
{
    const System<double> system = loadSystemFromUrdf<double>(robotDirectory() + "/ur5.urdf");
    compareWithKdl<6>(Manipulator<double, 6>(system, "wrist_3_joint"), robotDirectory() + "/ur5.urdf", "base_link", "wrist_3_link");
    compareWithKdl<6>(Manipulator<double, 6>(throughRobotFile(system), "wrist_3_joint"), robotDirectory() + "/ur5.urdf", "base_link",
                      "wrist_3_link");
}

// Continuous and prismatic joints, an axis of norm != 1, a fixed joint mid-chain, rotated inertial
// origins and a fixed branch with mass off the chain.
TEST(UrdfAgainstKdl, TestArmWithEveryJointKind)
{
    const System<double> system = loadSystemFromUrdf<double>(test_arm);
    EXPECT_EQ(system.getJoint("elbow").getType(), JointType::continuous);
    EXPECT_EQ(system.getJoint("slide").getType(), JointType::prismatic);
    EXPECT_NEAR(system.getJoint("elbow").getAxis().norm(), 1.0, 1e-15);
    EXPECT_NEAR(system.getJoint("slide").getAxis().x(), 1.0, 1e-15);
    EXPECT_DOUBLE_EQ(system.getJoint("slide").getLimits().lower, -0.1);
    EXPECT_DOUBLE_EQ(system.getJoint("slide").getLimits().upper, 0.25);
    EXPECT_TRUE(std::isinf(system.getJoint("elbow").getLimits().upper));
    EXPECT_DOUBLE_EQ(system.getJoint("elbow").getLimits().velocity, 3.0);
    compareWithKdl<4>(Manipulator<double, 4>(system, "tool_joint"), test_arm, "base", "tool");
    compareWithKdl<4>(Manipulator<double, 4>(throughRobotFile(system), "tool_joint"), test_arm, "base", "tool");
}

TEST(UrdfLoader, KeepsVisualsInOrder)
{
    const System<double> system = loadSystemFromUrdf<double>(test_arm);
    const auto &upper = system.getLink("upper").getVisuals();
    ASSERT_EQ(upper.size(), 2u);
    EXPECT_EQ(upper[0].type, "box");
    EXPECT_EQ(upper[0].parameters.at("size"), (std::vector<double>{ 0.06, 0.06, 0.3 }));
    EXPECT_NEAR(upper[0].origin.getTranslation().z(), 0.15, 1e-15);
    EXPECT_EQ(upper[1].type, "sphere");
    EXPECT_EQ(upper[1].parameters.at("radius"), (std::vector<double>{ 0.05 }));
    const auto &base = system.getLink("base").getVisuals();
    ASSERT_EQ(base.size(), 1u);
    EXPECT_EQ(base[0].parameters.at("radius"), (std::vector<double>{ 0.08 }));
    EXPECT_EQ(base[0].parameters.at("length"), (std::vector<double>{ 0.1 }));
    const auto &carriage = system.getLink("carriage").getVisuals();
    ASSERT_EQ(carriage.size(), 1u);
    EXPECT_EQ(carriage[0].filename, "package://gafro/meshes/carriage.stl");
    EXPECT_EQ(carriage[0].parameters.at("scale"), (std::vector<double>{ 0.001, 0.001, 0.001 }));

    // The writer keeps them, in order.
    const System<double> again = throughRobotFile(system);
    ASSERT_EQ(again.getLink("upper").getVisuals().size(), 2u);
    EXPECT_EQ(again.getLink("upper").getVisuals()[1].type, "sphere");
    EXPECT_EQ(again.getLink("carriage").getVisuals()[0].filename, "package://gafro/meshes/carriage.stl");
}

TEST(UrdfLoader, WriterRoundTripIsStable)
{
    // Writing what was read back gives the same text: the written numbers absorb the rounding.
    const System<double> system = loadSystemFromUrdf<double>(test_arm);
    const std::string once = toRobotFile(system);
    EXPECT_EQ(toRobotFile(throughRobotFile(system)), once);
}

TEST(UrdfLoader, SaveSystemWritesAtomically)
{
    const std::filesystem::path folder = std::filesystem::temp_directory_path() / ("gafro_test_save_" + std::to_string(::getpid()));
    std::filesystem::create_directories(folder);
    const std::string path = (folder / "arm.yaml").string();
    saveSystem(loadSystemFromUrdf<double>(test_arm), path, "test arm");
    EXPECT_EQ(loadSystem<double>(path).getDoF(), 4);
    // Only the file itself is left, no temporary beside it.
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(folder), std::filesystem::directory_iterator()), 1);
    EXPECT_THROW((void)saveSystem(loadSystemFromUrdf<double>(test_arm), (folder / "missing" / "arm.yaml").string()), RobotFileError);
    std::filesystem::remove_all(folder);
}

namespace
{
    struct MalformedCase
    {
        const char *what;
        std::string xml;
        std::string expected;  // in the message, after "<source>:"
    };

    const std::string arm_head = R"(<robot name="r">
  <link name="a"/>
  <link name="b"/>
)";

    std::vector<MalformedCase> malformedCorpus()
    {
        return {
            { "empty text", "", "not well-formed XML" },
            { "unclosed element", "<robot name=\"r\">\n  <link name=\"a\">\n</robot>\n", "not well-formed XML" },
            { "not a robot", "<model name=\"r\"/>", "expected the root element <robot>, got <model>" },
            { "xacro macro", "<robot name=\"r\" xmlns:xacro=\"http://www.ros.org/wiki/xacro\">\n  <xacro:macro name=\"m\"/>\n</robot>",
              "2: <xacro:macro> is xacro, not URDF" },
            { "xacro expression", arm_head + "  <joint name=\"j\" type=\"fixed\"><origin xyz=\"${l} 0 0\"/><parent link=\"a\"/><child link=\"b\"/></joint>\n</robot>",
              "4: <origin> is xacro" },
            { "floating joint", arm_head + "  <joint name=\"j\" type=\"floating\"><parent link=\"a\"/><child link=\"b\"/></joint>\n</robot>",
              "4: joint 'j': floating joints are not supported" },
            { "planar joint", arm_head + "  <joint name=\"j\" type=\"planar\"><parent link=\"a\"/><child link=\"b\"/></joint>\n</robot>",
              "4: joint 'j': planar joints are not supported" },
            { "mimic of an unknown joint", arm_head + "  <joint name=\"j\" type=\"continuous\"><parent link=\"a\"/><child link=\"b\"/>\n    <mimic joint=\"k\"/></joint>\n</robot>",
              "4: joint 'j': it mimics joint 'k', which does not exist" },
            { "mimic cycle", "<robot name=\"r\">\n  <link name=\"a\"/>\n  <link name=\"b\"/>\n  <link name=\"c\"/>\n"
                             "  <joint name=\"j\" type=\"continuous\"><parent link=\"a\"/><child link=\"b\"/><mimic joint=\"k\"/></joint>\n"
                             "  <joint name=\"k\" type=\"continuous\"><parent link=\"b\"/><child link=\"c\"/><mimic joint=\"j\" multiplier=\"2\"/></joint>\n</robot>",
              "5: joint 'j': its mimic joints form a cycle ('j' -> 'k' -> 'j')" },
            { "absurd mimic multiplier", arm_head + "  <link name=\"c\"/>\n  <joint name=\"j\" type=\"continuous\"><parent link=\"a\"/><child link=\"b\"/></joint>\n"
                                         "  <joint name=\"k\" type=\"continuous\"><parent link=\"b\"/><child link=\"c\"/>\n    <mimic joint=\"j\" multiplier=\"1e9\"/></joint>\n</robot>",
              "7: joint 'k': mimic multiplier must be in [-1000, 1000], got 1e9" },
            { "revolute without limits", arm_head + "  <joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/></joint>\n</robot>",
              "4: not a valid URDF robot" },
            { "missing child link", arm_head + "  <joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child link=\"c\"/></joint>\n</robot>",
              "not a valid URDF robot" },
            { "two roots", arm_head + "</robot>", "2: not a valid URDF robot: Failed to find root link: Two root links found: [a] and [b]" },
            { "a cycle", "<robot name=\"r\">\n  <link name=\"a\"/>\n  <link name=\"b\"/>\n"
                         "  <joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>\n"
                         "  <joint name=\"k\" type=\"fixed\"><parent link=\"b\"/><child link=\"a\"/></joint>\n</robot>",
              "not a valid URDF robot" },
            { "zero axis", arm_head + "  <joint name=\"j\" type=\"continuous\"><parent link=\"a\"/><child link=\"b\"/><axis xyz=\"0 0 0\"/></joint>\n</robot>",
              "4: joint 'j': the axis must be a non-zero finite vector" },
            { "garbage number", arm_head + "  <joint name=\"j\" type=\"fixed\"><origin xyz=\"1 two 3\"/><parent link=\"a\"/><child link=\"b\"/></joint>\n</robot>",
              "not a valid URDF robot" },
            { "negative mass", "<robot name=\"r\">\n  <link name=\"a\">\n    <inertial><mass value=\"-1\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial>\n  </link>\n</robot>",
              "3: link 'a': mass must be in [0, 1e6] kg, got -1" },
            { "inertia breaking the triangle inequality", "<robot name=\"r\">\n  <link name=\"a\">\n    <inertial><mass value=\"1\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"5\"/></inertial>\n  </link>\n</robot>",
              "3: link 'a'" },
            { "link defined twice", "<robot name=\"r\">\n  <link name=\"a\"/>\n  <link name=\"a\"/>\n</robot>", "3: link 'a' is defined twice (first at line 2)" },
            { "NaN axis", arm_head + "  <joint name=\"j\" type=\"continuous\"><parent link=\"a\"/><child link=\"b\"/><axis xyz=\"0 nan 1\"/></joint>\n</robot>",
              "4: not a valid URDF robot" },
            { "absurd origin", arm_head + "  <joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/>\n    <origin xyz=\"0 0 1e308\"/></joint>\n</robot>",
              "5: joint 'j': origin xyz must be in [-1e6, 1e6] m, got 1e308" },
            { "negative velocity limit", arm_head + "  <joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>\n    <limit lower=\"-1\" upper=\"1\" velocity=\"-2\" effort=\"1\"/></joint>\n</robot>",
              "5: joint 'j': velocity limit must be >= 0, got -2" },
            { "negative effort limit", arm_head + "  <joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>\n    <limit lower=\"-1\" upper=\"1\" velocity=\"2\" effort=\"-1\"/></joint>\n</robot>",
              "5: joint 'j': effort limit must be >= 0, got -1" },
            { "lower limit above upper (found by finalize)", arm_head + "  <joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>\n    <limit lower=\"1\" upper=\"-1\" velocity=\"2\" effort=\"1\"/></joint>\n</robot>",
              "4: joint 'j': lower limit 1 is above upper limit -1" },
            { "absurd mass", "<robot name=\"r\">\n  <link name=\"a\">\n    <inertial>\n      <mass value=\"2e7\"/>\n      <inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial>\n  </link>\n</robot>",
              "4: link 'a': mass must be in [0, 1e6] kg, got 2e7" },
            { "negative visual radius", "<robot name=\"r\">\n  <link name=\"a\">\n    <visual>\n      <geometry><sphere radius=\"-1\"/></geometry></visual>\n  </link>\n</robot>",
              "4: link 'a': visual radius must be in [0, 1e6] m, got -1" },
            // Found by fuzzing: tinyxml2 keeps a bare '&' in a name, urdfdom's reading drops it (was a segmentation fault).
            { "bare ampersand in a joint name", arm_head + "  <joint name=\"j&\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>\n</robot>",
              "4: joint 'j&': urdfdom reads this name differently" },
            { "joint without a name", arm_head + "  <joint type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>\n</robot>", "4: <joint> without a name" },
        };
    }
}  // namespace

// Real URDFs write axes such as 0 0.7071 0.7071: normalised, as URDF parsers and KDL do, and the joint turns
// about the unit axis.
TEST(UrdfLoader, AnAxisOfAnyLengthIsNormalised)
{
    const std::string xml = arm_head + "  <joint name=\"j\" type=\"continuous\"><parent link=\"a\"/><child link=\"b\"/>\n"
                                       "    <origin xyz=\"0.1 0 0.2\"/><axis xyz=\"0 0.7071 0.7071\"/></joint>\n</robot>";
    const System<double> system = loadSystemFromUrdfString<double>(xml, "oblique.urdf");
    const Eigen::Vector3d unit = Eigen::Vector3d(0, 1, 1).normalized();
    EXPECT_LT((system.getJoint("j").getAxis() - unit).norm(), 1e-15);
    for (const double q : { -2.1, -0.5, 0.3, 1.2 })
    {
        const Motor<double> m = system.computeLinkMotor("b", Eigen::VectorXd::Constant(1, q));
        EXPECT_LT((m.getRotor().toRotationMatrix() - Eigen::AngleAxisd(q, unit).toRotationMatrix()).cwiseAbs().maxCoeff(), 1e-12) << "q = " << q;
        EXPECT_LT((m.getTranslation() - Eigen::Vector3d(0.1, 0, 0.2)).norm(), 1e-12);
    }
}

TEST(UrdfLoader, MalformedDescriptionsGiveClearErrors)
{
    for (const MalformedCase &c : malformedCorpus())
    {
        try
        {
            loadSystemFromUrdfString<double>(c.xml, "bad.urdf");
            ADD_FAILURE() << c.what << ": loaded without an error";
        }
        catch (const RobotFileError &e)
        {
            const std::string message = e.what();
            EXPECT_EQ(message.rfind("bad.urdf:", 0), 0u) << c.what << ": " << message;
            // Every message names a line, and the line of the element when the case states it.
            EXPECT_TRUE(std::regex_search(message, std::regex("^bad\\.urdf:[0-9]+: "))) << c.what << ": no line in: " << message;
            if (std::isdigit(static_cast<unsigned char>(c.expected[0])))
            {
                EXPECT_EQ(message.rfind("bad.urdf:" + c.expected, 0), 0u) << c.what << ": expected 'bad.urdf:" << c.expected << "' at the start of: " << message;
            }
            EXPECT_NE(message.find(c.expected), std::string::npos) << c.what << ": expected '" << c.expected << "' in: " << message;
        }
    }
}

TEST(UrdfLoader, MissingFileIsAnError)
{
    EXPECT_THROW(
      {
          try
          {
              loadSystemFromUrdf<double>("/nonexistent/robot.urdf");
          }
          catch (const RobotFileError &e)
          {
              EXPECT_STREQ(e.what(), "/nonexistent/robot.urdf: cannot open the URDF file");
              throw;
          }
      },
      RobotFileError);
}

TEST(UrdfLoader, SoftLimitsOfTheSafetyControllerAreTheLimitsWhenAsked)
{
    const std::string panda = robotDirectory() + "/panda.urdf";
    RobotFileOptions soft;
    soft.soft_limits = true;
    const System<double> hard_system = loadSystemFromUrdf<double>(panda);
    const System<double> soft_system = loadSystemFromUrdf<double>(panda, soft);
    // franka_description's panda_joint4: limit [-3.1416, -0.4], soft [-3.0718, -0.0698];
    // the intersection is [-3.0718, -0.4]. panda_joint6: limit [-0.0873, 3.8223], soft [-0.0175, 3.7525].
    EXPECT_DOUBLE_EQ(hard_system.getJoint("panda_joint4").getLimits().lower, -3.1416);
    EXPECT_DOUBLE_EQ(soft_system.getJoint("panda_joint4").getLimits().lower, -3.0718);
    EXPECT_DOUBLE_EQ(soft_system.getJoint("panda_joint4").getLimits().upper, -0.4);
    EXPECT_DOUBLE_EQ(soft_system.getJoint("panda_joint6").getLimits().lower, -0.0175);
    EXPECT_DOUBLE_EQ(soft_system.getJoint("panda_joint6").getLimits().upper, 3.7525);
    EXPECT_DOUBLE_EQ(soft_system.getJoint("panda_joint1").getLimits().upper, 2.8973);
    // Joints without a safety controller (the fingers) keep their limits; velocities and efforts are untouched.
    EXPECT_DOUBLE_EQ(soft_system.getJoint("panda_finger_joint1").getLimits().upper, 0.04);
    EXPECT_DOUBLE_EQ(soft_system.getJoint("panda_joint1").getLimits().velocity, 2.5);

    const auto arm = [](const std::string &safety) {
        return "<robot name=\"r\">\n<link name=\"a\"/>\n<link name=\"b\"/>\n<joint name=\"j\" type=\"revolute\">\n<parent link=\"a\"/>\n"
               "<child link=\"b\"/>\n<axis xyz=\"0 0 1\"/>\n<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>\n" +
               safety + "\n</joint>\n</robot>\n";
    };
    // An empty soft range (urdfdom reads absent attributes as 0) is ignored with a warning naming the line.
    const System<double> empty = loadSystemFromUrdfString<double>(arm("<safety_controller k_velocity=\"1\"/>"), "r.urdf", soft);
    EXPECT_DOUBLE_EQ(empty.getJoint("j").getLimits().lower, -1.0);
    ASSERT_EQ(empty.getWarnings().size(), 1u);
    EXPECT_EQ(empty.getWarnings()[0].rfind("r.urdf:9: joint 'j': the safety controller's soft range [0, 0] is empty", 0), 0u)
      << empty.getWarnings()[0];
    // A soft range wider than the hard one is cut to it; one outside it is an error at its line.
    const System<double> wide =
      loadSystemFromUrdfString<double>(arm("<safety_controller k_velocity=\"1\" soft_lower_limit=\"-2\" soft_upper_limit=\"0.5\"/>"), "r.urdf", soft);
    EXPECT_DOUBLE_EQ(wide.getJoint("j").getLimits().lower, -1.0);
    EXPECT_DOUBLE_EQ(wide.getJoint("j").getLimits().upper, 0.5);
    try
    {
        (void)loadSystemFromUrdfString<double>(arm("<safety_controller k_velocity=\"1\" soft_lower_limit=\"2\" soft_upper_limit=\"3\"/>"), "r.urdf", soft);
        ADD_FAILURE() << "a soft range outside the limits loaded";
    }
    catch (const RobotFileError &e)
    {
        EXPECT_EQ(std::string(e.what()).rfind("r.urdf:9: joint 'j': the soft range [2, 3] lies outside the limit range [-1, 1]", 0), 0u) << e.what();
    }
    // Without the option the safety controller changes nothing.
    EXPECT_DOUBLE_EQ(loadSystemFromUrdfString<double>(arm("<safety_controller k_velocity=\"1\" soft_lower_limit=\"2\" soft_upper_limit=\"3\"/>"), "r.urdf")
                       .getJoint("j").getLimits().lower, -1.0);
}

// The fuzz target urdf_loader (fuzz/harnesses/urdf_loader.cpp, compiled into this suite): its contract holds on every
// input of its corpus and on every input that ever broke it (fuzz/regressions/urdf_loader); scripts/run_fuzzers.sh
// runs the long campaigns.
#include "../../fuzz/harnesses/urdf_loader.cpp"
#include "../../fuzz/harnesses/replay.hpp"

GAFRO_FUZZ_REPLAY_TEST(TheUrdfLoaderKeepsItsContractOnTheCorpusAndEveryRegression, "urdf_loader")

// The group states of an SRDF become named configurations; franka_ros's "ready" is in the shipped files.
TEST(UrdfLoader, SrdfGroupStatesAreNamedConfigurations)
{
    System<double> panda = loadSystemFromUrdf<double>(robotDirectory() + "/panda.urdf");
    addNamedConfigurationsFromSrdf(panda, robotDirectory() + "/panda.srdf");
    // panda_moveit_config's ready state: -pi/4, -3 pi/4, pi/2 and pi/4 on joints 2, 4, 6 and 7.
    const double pi = std::numbers::pi;
    Eigen::VectorXd ready = Eigen::VectorXd::Zero(panda.getDoF());
    ready.head(7) << 0, -pi / 4, 0, -3 * pi / 4, 0, pi / 2, pi / 4;
    EXPECT_LT((panda.getNamedConfiguration("ready") - ready).cwiseAbs().maxCoeff(), 1e-15);
    // Through the YAML file (written with 15 digits where that is the value within 4 units in the last place).
    const FrankaEmikaRobot<double> robot;
    EXPECT_LT((robot.getNamedConfiguration("ready") - ready.head(7)).cwiseAbs().maxCoeff(), 1e-15);

    const std::string head = "<robot name=\"panda\">\n  <group_state name=\"ready\" group=\"arm\">\n";
    const auto error = [&](const std::string &xml) {
        try
        {
            addNamedConfigurationsFromSrdfString(panda, xml, "bad.srdf");
        }
        catch (const RobotFileError &e)
        {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_EQ(error(head + "    <joint name=\"panda_joint9\" value=\"0\"/>\n  </group_state>\n</robot>")
                .rfind("bad.srdf:3: System::setNamedConfiguration: configuration 'ready': no joint 'panda_joint9'", 0),
              0u);
    EXPECT_EQ(error(head + "    <joint name=\"panda_joint4\" value=\"0\"/>\n  </group_state>\n</robot>").rfind("bad.srdf:3: ", 0), 0u);
    EXPECT_NE(error(head + "    <joint name=\"panda_joint4\" value=\"0\"/>\n  </group_state>\n</robot>")
                .find("joint 'panda_joint4' at 0 is outside its limits [-3.1416, -0.4]"),
              std::string::npos);
    EXPECT_NE(
      error(head + "    <joint name=\"panda_finger_joint2\" value=\"0\"/>\n  </group_state>\n</robot>").find("follows joint 'panda_finger_joint1'"),
      std::string::npos);
    EXPECT_EQ(error(head + "    <joint name=\"panda_joint1\" value=\"x\"/>\n  </group_state>\n</robot>")
                .rfind("bad.srdf:3: group state 'ready': expected", 0),
              0u);
    EXPECT_EQ(error("<robot><group_state name=\"a\">").rfind("bad.srdf:1: not well-formed XML", 0), 0u);
    EXPECT_EQ(error("<model/>").rfind("bad.srdf:1: expected the root element <robot> of an SRDF, got <model>", 0), 0u);
}

// The reader against urdfdom (Debian's liburdfdom: the URDF reader of robot_state_publisher, kdl_parser and rviz),
// an independent reading of the same texts: the shipped and real vendors' files, the test arm, the malformed corpus
// and the fuzz corpus. What urdfdom refuses gafro refuses; what urdfdom reads without a complaint gafro reads (or
// refuses for a value a robot cannot have, never as "not valid URDF"), and what both read they read alike: names,
// kinds, links, frames, axes, limits, mimics, inertias, visual shapes.
#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

namespace
{
    /// What urdfdom reads of a text, and whether it complained while reading (it drops a broken <inertial> or
    /// <visual> with an error message and returns the rest).
    struct UrdfdomReading
    {
        urdf::ModelInterfaceSharedPtr model;
        bool complained = false;
    };

    class ComplaintCounter : public console_bridge::OutputHandler
    {
      public:
        void log(const std::string &, console_bridge::LogLevel level, const char *, int) override
        {
            complaints += level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR ? 1 : 0;
        }
        int complaints = 0;
    };

    UrdfdomReading readWithUrdfdom(const std::string &xml)
    {
        ComplaintCounter counter;
        console_bridge::useOutputHandler(&counter);
        UrdfdomReading reading;
        try
        {
            reading.model = urdf::parseURDF(xml);
        }
        catch (const std::exception &)
        {
            reading.model.reset();
        }
        console_bridge::restorePreviousOutputHandler();
        reading.complained = counter.complaints > 0;
        return reading;
    }

    Eigen::Matrix3d rotationOf(const urdf::Rotation &r)
    {
        return Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
    }

    void expectSamePose(const Motor<double> &m, const urdf::Pose &p, const std::string &what)
    {
        EXPECT_LT((m.getTranslation() - Eigen::Vector3d(p.position.x, p.position.y, p.position.z)).norm(), 1e-12) << what;
        EXPECT_LT((m.getRotor().toRotationMatrix() - rotationOf(p.rotation)).cwiseAbs().maxCoeff(), 1e-12) << what;
    }

    void expectSameJoint(const Joint<double> &j, const urdf::Joint &u, const std::string &what)
    {
        static const std::map<int, JointType> kinds = { { urdf::Joint::FIXED, JointType::fixed },
                                                        { urdf::Joint::REVOLUTE, JointType::revolute },
                                                        { urdf::Joint::CONTINUOUS, JointType::continuous },
                                                        { urdf::Joint::PRISMATIC, JointType::prismatic } };
        ASSERT_TRUE(kinds.count(u.type)) << what;
        EXPECT_EQ(j.getType(), kinds.at(u.type)) << what;
        EXPECT_EQ(j.getParentLink(), u.parent_link_name) << what;
        EXPECT_EQ(j.getChildLink(), u.child_link_name) << what;
        expectSamePose(j.getFrame(), u.parent_to_joint_origin_transform, what + " origin");
        if (!j.isMoving())
        {
            return;
        }
        const Eigen::Vector3d axis = Eigen::Vector3d(u.axis.x, u.axis.y, u.axis.z).normalized();
        EXPECT_LT((j.getAxis() - axis).norm(), 1e-15) << what;
        if (u.limits)
        {
            EXPECT_EQ(j.getLimits().velocity, u.limits->velocity) << what;
            EXPECT_EQ(j.getLimits().effort, u.limits->effort) << what;
            if (u.type != urdf::Joint::CONTINUOUS)
            {
                EXPECT_EQ(j.getLimits().lower, u.limits->lower) << what;
                EXPECT_EQ(j.getLimits().upper, u.limits->upper) << what;
            }
        }
        ASSERT_EQ(j.getMimic().has_value(), u.mimic != nullptr) << what;
        if (u.mimic)
        {
            EXPECT_EQ(j.getMimic()->joint, u.mimic->joint_name) << what;
            EXPECT_EQ(j.getMimic()->multiplier, u.mimic->multiplier) << what;
            EXPECT_EQ(j.getMimic()->offset, u.mimic->offset) << what;
        }
    }

    void expectSameLink(const Link<double> &l, const urdf::Link &u, const std::string &what)
    {
        if (u.inertial)
        {
            const urdf::Inertial &i = *u.inertial;
            const Inertia<double> &inertia = l.getInertia();
            EXPECT_EQ(inertia.mass(), i.mass) << what;
            if (i.mass > 0)
            {
                // The tensor about the centre of mass in the link's axes: R I R^T, R the inertial origin's rotation.
                Eigen::Matrix3d tensor;
                tensor << i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz;
                const Eigen::Matrix3d r = rotationOf(i.origin.rotation);
                const double scale = std::max(1.0, tensor.cwiseAbs().maxCoeff());
                EXPECT_LT((inertia.tensorAboutCenterOfMass() - r * tensor * r.transpose()).cwiseAbs().maxCoeff(), 1e-12 * scale) << what;
                EXPECT_LT((inertia.centerOfMass() - Eigen::Vector3d(i.origin.position.x, i.origin.position.y, i.origin.position.z)).norm(), 1e-12)
                  << what;
            }
        }
        std::vector<std::string> kinds;
        for (const urdf::VisualSharedPtr &v : u.visual_array)
        {
            static const std::map<int, std::string> names = { { urdf::Geometry::BOX, "box" },
                                                              { urdf::Geometry::CYLINDER, "cylinder" },
                                                              { urdf::Geometry::SPHERE, "sphere" },
                                                              { urdf::Geometry::MESH, "mesh" } };
            kinds.push_back(names.at(v->geometry->type));
        }
        std::vector<std::string> gafro_kinds;
        for (const LinkVisual<double> &v : l.getVisuals())
        {
            gafro_kinds.push_back(v.type);
        }
        EXPECT_EQ(gafro_kinds, kinds) << what;
        for (std::size_t k = 0; k < std::min(kinds.size(), l.getVisuals().size()); ++k)
        {
            expectSamePose(l.getVisuals()[k].origin, u.visual_array[k]->origin, what + " visual " + std::to_string(k + 1));
        }
    }

    /// The comparison of one text; returns what happened ("both read", "both refuse", ...) for the tally.
    std::string compareWithUrdfdom(const std::string &xml, const std::string &what)
    {
        const UrdfdomReading reference = readWithUrdfdom(xml);
        std::optional<System<double>> system;
        std::string refusal;
        try
        {
            system = loadSystemFromUrdfString<double>(xml, "x.urdf");
        }
        catch (const RobotFileError &e)
        {
            refusal = e.what();
        }
        if (!reference.model)
        {
            EXPECT_FALSE(system.has_value()) << what << ": urdfdom refuses it, gafro read it";
            return "both refuse";
        }
        if (!system)
        {
            EXPECT_TRUE(reference.complained || refusal.find("not a valid URDF robot") == std::string::npos)
              << what << ": urdfdom reads it without a complaint, gafro calls it not URDF: " << refusal;
            return reference.complained ? "urdfdom drops a part, gafro refuses" : "gafro refuses a value";
        }
        if (reference.complained)
        {
            return "urdfdom drops a part, gafro reads it";
        }
        EXPECT_EQ(system->getName(), reference.model->getName()) << what;
        EXPECT_EQ(system->getLinks().size(), reference.model->links_.size()) << what;
        EXPECT_EQ(system->getJoints().size(), reference.model->joints_.size()) << what;
        for (const auto &[name, joint] : reference.model->joints_)
        {
            EXPECT_TRUE(system->hasJoint(name)) << what << ": joint " << name;
            if (system->hasJoint(name))
            {
                expectSameJoint(system->getJoint(name), *joint, what + ": joint '" + name + "'");
            }
        }
        for (const auto &[name, link] : reference.model->links_)
        {
            EXPECT_TRUE(system->hasLink(name)) << what << ": link " << name;
            if (system->hasLink(name))
            {
                expectSameLink(system->getLink(name), *link, what + ": link '" + name + "'");
            }
        }
        return "both read";
    }

    std::string textOf(const std::filesystem::path &path)
    {
        std::ifstream in(path, std::ios::binary);
        return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    }
}  // namespace

TEST(UrdfAgainstUrdfdom, TheShippedAndRealFilesAreReadAlike)
{
    std::vector<std::filesystem::path> files = { test_arm, robotDirectory() + "/panda.urdf", robotDirectory() + "/ur5.urdf" };
    for (const auto &entry : std::filesystem::directory_iterator(std::string(GAFRO_TEST_DIRECTORY) + "/robots/real"))
    {
        if (entry.path().extension() == ".urdf")
        {
            files.push_back(entry.path());
        }
    }
    ASSERT_GE(files.size(), 8u);
    for (const auto &file : files)
    {
        EXPECT_EQ(compareWithUrdfdom(textOf(file), file.filename().string()), "both read") << file;
    }
}

TEST(UrdfAgainstUrdfdom, TheMalformedCorpusIsRefusedWhereUrdfdomRefusesIt)
{
    for (const MalformedCase &c : malformedCorpus())
    {
        compareWithUrdfdom(c.xml, c.what);
    }
}

TEST(UrdfAgainstUrdfdom, TheFuzzCorpusIsReadAlike)
{
    const std::filesystem::path fuzz(GAFRO_FUZZ_DIRECTORY);
    if (!std::filesystem::is_directory(fuzz))
    {
        GTEST_SKIP() << "no fuzz directory beside the package";
    }
    std::map<std::string, int> tally;
    for (const auto &directory : { fuzz / "corpus" / "urdf_loader", fuzz / "regressions" / "urdf_loader" })
    {
        for (const auto &entry : std::filesystem::directory_iterator(directory))
        {
            if (entry.is_regular_file() && entry.path().filename().string()[0] != '.')
            {
                ++tally[compareWithUrdfdom(textOf(entry.path()), entry.path().filename().string())];
            }
        }
    }
    for (const auto &[outcome, count] : tally)
    {
        std::printf("[ URDFDOM  ] %d inputs: %s\n", count, outcome.c_str());
    }
    EXPECT_GT(tally["both read"], 10);
    EXPECT_GT(tally["both refuse"], 10);
}
