// Robot files that cannot silently change the physics: a corpus of YAML robot files, each breaking one rule,
// and the error each must give (RobotFileError, `file:line:` of the element, the words that name the problem);
// normalised joint axes; unknown names in calls.
#include <gafro/gafro.hpp>
#include <gafro/robot/SystemLoader.hxx>
#include <gafro/robot/SystemWriter.hxx>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>

using namespace gafro;

namespace
{
    /// A valid two-link arm; the tests below break one line of it at a time.
    const std::string arm = R"(name: arm
links:
  - name: base
  - name: upper
    inertial:
      origin: {xyz: [0, 0, 0.1], rpy: [0, 0, 0]}
      mass: 1.5
      inertia: [0.01, 0, 0, 0.01, 0, 0.01]
    visual:
      - type: cylinder
        origin: {xyz: [0, 0, 0.1]}
        radius: 0.05
        length: 0.2
joints:
  - name: shoulder
    type: revolute
    parent: base
    child: upper
    origin: {xyz: [0, 0, 0.2], rpy: [0, 0, 0]}
    axis: [0, 0, 1]
    limits: {lower: -2, upper: 2, velocity: 1, effort: 10}
)";

    /// `text` with the one occurrence of `from` replaced by `to`.
    std::string edited(const std::string &text, const std::string &from, const std::string &to)
    {
        const std::size_t at = text.find(from);
        EXPECT_NE(at, std::string::npos) << "'" << from << "' is not in the text";
        EXPECT_EQ(text.find(from, at + 1), std::string::npos) << "'" << from << "' is in the text twice";
        std::string out = text;
        return at == std::string::npos ? out : out.replace(at, from.size(), to);
    }

    /// The arm with one line replaced; the line the error must name carries the comment "# <-".
    std::string armWith(const std::string &from, const std::string &to)
    {
        return edited(arm, from, to);
    }

    /// The line (from 1) marked with "# <-".
    int markedLine(const std::string &text)
    {
        const std::size_t at = text.find("# <-");
        EXPECT_NE(at, std::string::npos) << "no line is marked in:\n" << text;
        return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
    }

    /// Loading `yaml` as `source` must throw a RobotFileError that starts with "source:line: " (the marked
    /// line) and holds each of `words`.
    void expectError(const std::string &yaml, const std::string &source, const std::vector<std::string> &words)
    {
        SCOPED_TRACE(source);
        const int line = markedLine(yaml);
        try
        {
            (void)loadSystemFromString<double>(yaml, source);
            ADD_FAILURE() << source << " loaded without an error:\n" << yaml;
        }
        catch (const RobotFileError &e)
        {
            const std::string message = e.what();
            const std::string prefix = source + ":" + std::to_string(line) + ": ";
            EXPECT_EQ(message.rfind(prefix, 0), 0u) << "expected the prefix '" << prefix << "' in: " << message;
            for (const std::string &w : words)
            {
                EXPECT_NE(message.find(w), std::string::npos) << "expected '" << w << "' in: " << message;
            }
        }
        catch (const std::exception &e)
        {
            ADD_FAILURE() << source << ": not a RobotFileError: " << e.what();
        }
    }

    /// The message of the SystemError that `call` throws.
    template <class Call>
    std::string systemErrorOf(Call call)
    {
        try
        {
            call();
        }
        catch (const SystemError &e)
        {
            return e.what();
        }
        catch (const std::exception &e)
        {
            return std::string("not a SystemError: ") + e.what();
        }
        return "no exception";
    }
}  // namespace

TEST(RobotFileCorpus, TheArmOfTheCorpusLoads)
{
    const System<double> system = loadSystemFromString<double>(arm, "arm.yaml");
    EXPECT_EQ(system.getDoF(), 1);
    EXPECT_DOUBLE_EQ(system.getLink("upper").getInertia().mass(), 1.5);
    EXPECT_DOUBLE_EQ(system.getJoint("shoulder").getLimits().effort, 10.0);
    EXPECT_DOUBLE_EQ(system.getLink("upper").getVisuals().at(0).parameters.at("radius").at(0), 0.05);
}

// Named configurations (an SRDF's group states): read, written back, and every mistake at its line.
TEST(RobotFileCorpus, NamedConfigurationsAreReadCheckedAndWritten)
{
    const std::string with = arm + "configurations:\n  up: {shoulder: 1.25}\n  home: {}\n";
    const System<double> system = loadSystemFromString<double>(with, "configured.yaml");
    EXPECT_EQ(system.getNamedConfigurationNames(), (std::vector<std::string>{ "home", "up" }));
    EXPECT_DOUBLE_EQ(system.getNamedConfiguration("up")(0), 1.25);
    // A joint the configuration does not give is at 0 clamped into its limits [-2, 2].
    EXPECT_DOUBLE_EQ(system.getNamedConfiguration("home")(0), 0.0);
    EXPECT_NE(systemErrorOf([&] { (void)system.getNamedConfiguration("uo"); }).find("no configuration 'uo'; nearest: up"), std::string::npos);
    const System<double> again = loadSystemFromString<double>(toRobotFile(system), "written.yaml");
    EXPECT_EQ(again.getNamedConfigurations(), system.getNamedConfigurations());
    // A float system converted from the file keeps them.
    EXPECT_FLOAT_EQ(loadSystemFromString<float>(with, "configured.yaml").getNamedConfiguration("up")(0), 1.25f);

    expectError(arm + "configurations:\n  up: {elbow: 1}  # <-\n", "unknown.yaml",
                { "configuration 'up': no joint 'elbow'; the joints are: shoulder" });
    expectError(arm + "configurations:\n  up: {shoulder: 3}  # <-\n", "range.yaml",
                { "configuration 'up': joint 'shoulder' at 3 is outside its limits [-2, 2]" });
    expectError(arm + "configurations:\n  up: {shoulder: one}  # <-\n", "number.yaml", { "expected a number, got 'one'" });
    expectError(arm + "configurations:\n  up: {shoulder: 1}\n  up: {shoulder: 0}  # <-\n", "twice.yaml", { "configuration 'up' is defined twice" });
    expectError(arm + "configurations:\n  up: {shoulder: 1, shoulder: 0}  # <-\n", "joint_twice.yaml", { "joint 'shoulder' is given twice" });
    expectError(arm + "configurations: [up]  # <-\n", "list.yaml", { "key 'configurations': expected a map from names to maps {joint: position}" });
}

// The four silent changes of the issue: each key is unknown, named with its line and the nearest valid key.
TEST(RobotFileCorpus, InertiaForInertialIsAnUnknownKey)
{
    expectError(armWith("    inertial:\n", "    inertia:  # <-\n"), "inertia.yaml",
                { "unknown key 'inertia' in link 'upper'", "did you mean 'inertial'?", "(valid keys: name, inertial, visual)" });
}

TEST(RobotFileCorpus, OrignOnAJointIsAnUnknownKey)
{
    expectError(armWith("    origin: {xyz: [0, 0, 0.2], rpy: [0, 0, 0]}\n", "    orign: {xyz: [0, 0, 0.2], rpy: [0, 0, 0]}  # <-\n"), "orign.yaml",
                { "unknown key 'orign' in joint 'shoulder'", "did you mean 'origin'?", "(valid keys: name, type, parent, child, origin, axis, limits, mimic)" });
}

TEST(RobotFileCorpus, LowrOnAPrismaticJointIsAnUnknownKey)
{
    std::string yaml = armWith("    type: revolute\n", "    type: prismatic\n");
    yaml = edited(yaml, "    limits: {lower: -2, upper: 2, velocity: 1, effort: 10}\n", "    limits: {lowr: -0.1, upper: 0.2}  # <-\n");
    expectError(yaml, "lowr.yaml", { "unknown key 'lowr' in the limits of joint 'shoulder'", "did you mean 'lower'?", "(valid keys: lower, upper, velocity, effort)" });
}

TEST(RobotFileCorpus, RpInAnInertialIsAnUnknownKey)
{
    expectError(armWith("      mass: 1.5\n", "      rp: [0, 0, 1]  # <-\n      mass: 1.5\n"), "rp.yaml",
                { "unknown key 'rp' in the inertial of link 'upper'", "did you mean 'origin: {rpy: ...}'?", "(valid keys: origin, mass, inertia)" });
}

TEST(RobotFileCorpus, UnknownKeysAreRejectedAtEveryLevel)
{
    expectError(edited(arm, "links:\n", "link:  # <-\n"), "top.yaml", { "unknown key 'link' in the robot file; did you mean 'links'?" });
    expectError(armWith("        radius: 0.05\n", "        radus: 0.05  # <-\n"), "visual.yaml",
                { "unknown key 'radus' in visual 1 of link 'upper' (a cylinder); did you mean 'radius'?", "(valid keys: type, origin, radius, length)" });
    expectError(armWith("        origin: {xyz: [0, 0, 0.1]}\n", "        origin: {xzy: [0, 0, 0.1]}  # <-\n"), "origin.yaml",
                { "unknown key 'xzy' in the origin of visual 1 of link 'upper'; did you mean 'xyz'?" });
    // Far from every valid key: no suggestion, the valid keys.
    const std::string message_words = "unknown key 'colour' in joint 'shoulder' (valid keys:";
    expectError(armWith("    axis: [0, 0, 1]\n", "    axis: [0, 0, 1]\n    colour: red  # <-\n"), "far.yaml", { message_words });
}

TEST(RobotFileCorpus, DuplicateKeysAreAnError)
{
    // yaml-cpp keeps the first of two equal keys: mass 100 would be dropped without a word.
    expectError(armWith("      mass: 1.5\n", "      mass: 1.5\n      mass: 100  # <-\n"), "mass.yaml",
                { "duplicate key 'mass' in the inertial of link 'upper' (first at line 7" });
    expectError(armWith("    limits: {lower: -2, upper: 2, velocity: 1, effort: 10}\n", "    limits: {lower: -2, upper: 2, upper: 3}  # <-\n"), "limits.yaml",
                { "duplicate key 'upper' in the limits of joint 'shoulder'" });
    expectError(arm + "name: other  # <-\n", "top.yaml", { "duplicate key 'name' in the robot file (first at line 1" });
    expectError(armWith("    child: upper\n", "    child: upper\n    child: base  # <-\n"), "joint.yaml", { "duplicate key 'child' in joint 'shoulder'" });
}

TEST(RobotFileCorpus, MissingEmptyListOrPartialLimitsAreTheSameError)
{
    const std::string limits = "    limits: {lower: -2, upper: 2, velocity: 1, effort: 10}\n";
    const std::string needs = "(a revolute joint needs limits: {lower: ..., upper: ...}";
    std::string missing = edited(armWith(limits, ""), "  - name: shoulder\n", "  - name: shoulder  # <-\n");
    expectError(missing, "missing.yaml", { "joint 'shoulder': missing key 'limits'", needs });
    expectError(armWith(limits, "    limits:  # <-\n"), "empty.yaml", { "joint 'shoulder': key 'limits' is empty", needs });
    expectError(armWith(limits, "    limits: {}  # <-\n"), "braces.yaml", { "joint 'shoulder': key 'limits' has no 'lower' and no 'upper'", needs });
    expectError(armWith(limits, "    limits: [-2, 2]  # <-\n"), "list.yaml", { "joint 'shoulder': key 'limits' is a list", needs });
    expectError(armWith(limits, "    limits: {lower: -2}  # <-\n"), "lower.yaml", { "joint 'shoulder': key 'limits' has no 'upper'", needs });
    expectError(armWith(limits, "    limits:  # <-\n      upper: 2\n"), "upper.yaml", { "joint 'shoulder': key 'limits' has no 'lower'", needs });
    // A prismatic joint alike; a continuous joint needs none.
    expectError(edited(armWith("    type: revolute\n", "    type: prismatic\n"), limits, "    limits: {}  # <-\n"), "prismatic.yaml",
                { "(a prismatic joint needs limits: {lower: ..., upper: ...}" });
    const System<double> continuous = loadSystemFromString<double>(edited(armWith("    type: revolute\n", "    type: continuous\n"), limits, ""), "c.yaml");
    EXPECT_TRUE(std::isinf(continuous.getJoint("shoulder").getLimits().upper));
}

TEST(RobotFileCorpus, ValuesOfTheWrongKindAreRobotFileErrorsWithTheFile)
{
    // `limits: 5` was a bare YAML::BadSubscript without the file name.
    expectError(armWith("    limits: {lower: -2, upper: 2, velocity: 1, effort: 10}\n", "    limits: 5  # <-\n"), "five.yaml",
                { "joint 'shoulder': key 'limits' is '5'", "needs limits" });
    std::string continuous = armWith("    type: revolute\n", "    type: continuous\n");
    continuous = edited(continuous, "    limits: {lower: -2, upper: 2, velocity: 1, effort: 10}\n", "    limits: 5  # <-\n");
    expectError(continuous, "continuous.yaml", { "joint 'shoulder': key 'limits': expected a map with lower, upper, velocity and effort, got '5'" });
    expectError(armWith("    inertial:\n      origin: {xyz: [0, 0, 0.1], rpy: [0, 0, 0]}\n      mass: 1.5\n      inertia: [0.01, 0, 0, 0.01, 0, 0.01]\n",
                        "    inertial: 5  # <-\n"),
                "inertial.yaml", { "link 'upper': key 'inertial': expected a map with 'mass', 'inertia' and 'origin', got '5'" });
    expectError(armWith("    origin: {xyz: [0, 0, 0.2], rpy: [0, 0, 0]}\n", "    origin: [0, 0, 0.2]  # <-\n"), "origin.yaml",
                { "joint 'shoulder': key 'origin': expected a map with 'xyz' and 'rpy', got a list of 3" });
    expectError(armWith("    axis: [0, 0, 1]\n", "    axis: 1  # <-\n"), "axis.yaml", { "joint 'shoulder': key 'axis': expected a list of 3 numbers, got '1'" });
    expectError("links: 5  # <-\njoints: []\n", "links.yaml", { "key 'links': expected a list of links (at least one), got '5'" });
    expectError("- 1  # <-\n- 2\n", "list.yaml", { "the robot file: expected a map with the keys 'links' and 'joints', got a list of 2" });
    expectError(armWith("      mass: 1.5\n", "      mass: 1.5: 2  # <-\n"), "syntax.yaml", { "not valid YAML" });
}

TEST(RobotFileCorpus, AbsurdValuesAreRejectedWithTheAcceptedRange)
{
    // 1e308 m gives a NaN mass matrix (its square overflows).
    expectError(armWith("    origin: {xyz: [0, 0, 0.2], rpy: [0, 0, 0]}\n", "    origin: {xyz: [0, 0, 1e308], rpy: [0, 0, 0]}  # <-\n"), "xyz.yaml",
                { "the origin of joint 'shoulder': xyz must be in [-1e6, 1e6] m, got 1e308" });
    expectError(armWith("      mass: 1.5\n", "      mass: -1  # <-\n"), "negative_mass.yaml", { "the inertial of link 'upper': mass must be in [0, 1e6] kg, got -1" });
    expectError(armWith("      mass: 1.5\n", "      mass: 2e7  # <-\n"), "heavy.yaml", { "mass must be in [0, 1e6] kg, got 2e7" });
    expectError(armWith("      inertia: [0.01, 0, 0, 0.01, 0, 0.01]\n", "      inertia: [1e300, 0, 0, 1e300, 0, 1e300]  # <-\n"), "inertia.yaml",
                { "inertia must be in [-1e12, 1e12] kg m^2, got 1e300" });
    // Degrees for radians.
    expectError(armWith("    origin: {xyz: [0, 0, 0.2], rpy: [0, 0, 0]}\n", "    origin: {xyz: [0, 0, 0.2], rpy: [0, 0, 90]}  # <-\n"), "degrees.yaml",
                { "rpy must be in [-12.5664, 12.5664] rad, got 90" });
    expectError(armWith("        radius: 0.05\n", "        radius: -0.05  # <-\n"), "radius.yaml", { "visual 1 of link 'upper': radius must be in [0, 1e6] m, got -0.05" });
    // Beyond the range of double.
    expectError(armWith("    limits: {lower: -2, upper: 2, velocity: 1, effort: 10}\n", "    limits: {lower: -1e400, upper: 2}  # <-\n"), "huge.yaml",
                { "the limits of joint 'shoulder': lower limit must be in [-1e6, 1e6] rad, got -1e400" });
    expectError(armWith("      mass: 1.5\n", "      mass: .inf  # <-\n"), "inf.yaml", { "key 'mass': expected a finite number, got '.inf'" });
}

TEST(RobotFileCorpus, NegativeVelocityAndEffortLimitsAreRejected)
{
    const std::string limits = "    limits: {lower: -2, upper: 2, velocity: 1, effort: 10}\n";
    expectError(armWith(limits, "    limits: {lower: -2, upper: 2, velocity: -2, effort: 10}  # <-\n"), "velocity.yaml",
                { "the limits of joint 'shoulder': velocity limit must be >= 0 (or absent), got -2" });
    expectError(armWith(limits, "    limits: {lower: -2, upper: 2, velocity: 1, effort: -0.5}  # <-\n"), "effort.yaml",
                { "the limits of joint 'shoulder': effort limit must be >= 0 (or absent), got -0.5" });
    // Absent: no limit.
    const System<double> system = loadSystemFromString<double>(armWith(limits, "    limits: {lower: -2, upper: 2}\n"), "absent.yaml");
    EXPECT_TRUE(std::isinf(system.getJoint("shoulder").getLimits().velocity));
}

TEST(RobotFileCorpus, NumbersAreParsedWhole)
{
    expectError(armWith("        radius: 0.05\n", "        radius: 0.05abc  # <-\n"), "visual.yaml", { "key 'radius': expected a number, got '0.05abc'" });
    expectError(armWith("        length: 0.2\n", "        length: 0.2 m  # <-\n"), "unit.yaml", { "key 'length': expected a number, got '0.2 m'" });
    expectError(armWith("      mass: 1.5\n", "      mass: 0x10  # <-\n"), "hex.yaml", { "key 'mass': expected a number, got '0x10'" });
    expectError(armWith("      mass: 1.5\n", "      mass: 1,5  # <-\n"), "comma.yaml", { "key 'mass': expected a number, got '1,5'" });
    expectError(armWith("      mass: 1.5\n", "      mass: nan  # <-\n"), "nan.yaml", { "key 'mass': expected a number, got 'nan'" });
    // What YAML and people write for numbers is read: signs, exponents, a leading point, quotes.
    const System<double> system = loadSystemFromString<double>(armWith("      mass: 1.5\n", "      mass: '+.15e1'\n"), "signs.yaml");
    EXPECT_DOUBLE_EQ(system.getLink("upper").getInertia().mass(), 1.5);
}

TEST(RobotFileCorpus, ErrorsFoundByFinalizeHaveTheLineOfTheirElement)
{
    expectError(edited(armWith("    child: upper\n", "    child: uper\n"), "  - name: shoulder\n", "  - name: shoulder  # <-\n"), "typo.yaml",
                { "joint 'shoulder': its child link 'uper' does not exist; nearest: upper" });
    expectError(edited(armWith("{lower: -2, upper: 2,", "{lower: 2, upper: -2,"), "  - name: shoulder\n", "  - name: shoulder  # <-\n"), "order.yaml",
                { "joint 'shoulder': lower limit 2 is above upper limit -2" });
    // Two roots: the line of the second.
    expectError(edited(arm, "joints:\n", "  - name: camera  # <-\njoints:\n"), "roots.yaml", { "several root links ('base', 'camera')" });
    // The message of the second joint names the first: the line is that of the second, whose error it is.
    const std::string two = arm + "  - name: elbow  # <-\n    type: fixed\n    parent: base\n    child: upper\n";
    expectError(two, "two.yaml", { "joint 'elbow': link 'upper' is already the child of joint 'shoulder'" });
    const std::string inertia = armWith("      inertia: [0.01, 0, 0, 0.01, 0, 0.01]\n", "      inertia: [0.01, 0, 0, 0.01, 0, 0.05]\n");
    expectError(edited(inertia, "    inertial:\n", "    inertial:  # <-\n"), "inertia.yaml", { "link 'upper'", "triangle inequality" });
}

TEST(RobotFileCorpus, AFileNamesItsPath)
{
    const std::filesystem::path folder = std::filesystem::temp_directory_path() / ("gafro_test_robot_files_" + std::to_string(::getpid()));
    std::filesystem::create_directories(folder);
    const std::string path = (folder / "broken.yaml").string();
    std::ofstream(path) << armWith("      mass: 1.5\n", "      mass: 1.5\n      mass: 100\n");
    try
    {
        (void)loadSystem<double>(path);
        ADD_FAILURE() << "loaded";
    }
    catch (const RobotFileError &e)
    {
        EXPECT_EQ(std::string(e.what()).rfind(path + ":8: duplicate key 'mass'", 0), 0u) << e.what();
    }
    std::filesystem::remove_all(folder);
    // A second document would be ignored by a plain load.
    expectError(arm + "---\nname: other  # <-\n", "two_documents.yaml", { "a robot file is one YAML document; this is a second one" });
    expectError(arm + "...\n# a comment\n\nname: other  # <-\n", "after_end.yaml", { "a robot file is one YAML document; this is a second one" });
    // Found by fuzzing: yaml-cpp 0.7's LoadAll never returns on the one-byte file "," (its memory grows without bound).
    expectError(",  # <-\n", "comma.yaml", { "expected a map" });
    expectError("---\n---\nname: other  # <-\n", "empty_first.yaml", { "a robot file is one YAML document; this is a second one" });
}

TEST(UnknownNames, CallsListTheNearestNames)
{
    const std::string yaml = edited(arm, "joints:\n", "  - name: fore\njoints:\n") + "  - name: elbow\n    type: fixed\n    parent: upper\n    child: fore\n";
    System<double> s = loadSystemFromString<double>(yaml, "arm.yaml");
    EXPECT_EQ(systemErrorOf([&] { (void)s.getJoint("shoulderr"); }), "System::getJoint: no joint 'shoulderr'; nearest: shoulder");
    EXPECT_EQ(systemErrorOf([&] { (void)s.getLink("uper"); }), "System::getLink: no link 'uper'; nearest: upper");
    EXPECT_EQ(systemErrorOf([&] { (void)s.getJoint("gripper_joint"); }), "System::getJoint: no joint 'gripper_joint'; the joints are: shoulder, elbow");
    EXPECT_EQ(systemErrorOf([&] { (void)s.getKinematicChain("arm"); }), "System::getKinematicChain: no chain 'arm' (there are no chains)");
    EXPECT_EQ(systemErrorOf([&] { s.setJointParent("elbw", "upper"); }), "System::setJointParent: no joint 'elbw'; nearest: elbow");
    EXPECT_EQ(systemErrorOf([&] { s.addKinematicChain("arm", "elbo"); }), "System::addKinematicChain: no joint 'elbo'; nearest: elbow");
    EXPECT_EQ(systemErrorOf([&] { (void)s.computeLinkMotor("foree", Eigen::VectorXd::Zero(1)); }), "System::getLink: no link 'foree'; nearest: fore");
}

TEST(UnknownNames, ThePandaSuggestsItsNeighbouringJoints)
{
    const System<double> panda = loadSystem<double>(robotDirectory() + "/panda.yaml");
    EXPECT_EQ(systemErrorOf([&] { (void)panda.getJoint("panda_joint9"); }),
              "System::getJoint: no joint 'panda_joint9'; nearest: panda_joint8, panda_joint7, panda_joint6");
    EXPECT_EQ(systemErrorOf([&] { (void)panda.getLink("panda_lnik3"); }), "System::getLink: no link 'panda_lnik3'; nearest: panda_link3, panda_link2, panda_link4");
}

TEST(UnknownNames, NearestNamesByEditDistance)
{
    EXPECT_EQ(editDistance("inertia", "inertial"), 1u);
    EXPECT_EQ(editDistance("orign", "origin"), 1u);
    EXPECT_EQ(editDistance("lowr", "lower"), 1u);
    EXPECT_EQ(editDistance("xzy", "xyz"), 1u);  // a swap of adjacent characters
    EXPECT_EQ(editDistance("", "abc"), 3u);
    EXPECT_EQ(editDistance("kitten", "sitting"), 3u);
    EXPECT_TRUE(isCloseName("rp", "rpy"));
    EXPECT_FALSE(isCloseName("rp", "mass"));
    EXPECT_FALSE(isCloseName("colour", "child"));
    const std::vector<std::string> joints = { "panda_joint1", "panda_joint2", "panda_joint3", "panda_joint4", "panda_joint5", "panda_joint6",
                                              "panda_joint7", "panda_hand_joint" };
    EXPECT_EQ(nearestNames("panda_joint8", joints), (std::vector<std::string>{ "panda_joint7", "panda_joint6", "panda_joint5" }));
    EXPECT_EQ(unknownNameMessage("joint", "joints", "panda_joint8", joints), "no joint 'panda_joint8'; nearest: panda_joint7, panda_joint6, panda_joint5");
}

TEST(JointAxes, AnAxisOfAnyLengthIsNormalisedAndGivesTheRotationAboutTheUnitAxis)
{
    const System<double> system = loadSystemFromString<double>(armWith("    axis: [0, 0, 1]\n", "    axis: [0, 0.7071, 0.7071]\n"), "oblique.yaml");
    const Eigen::Vector3d axis = system.getJoint("shoulder").getAxis();
    const Eigen::Vector3d unit = Eigen::Vector3d(0, 1, 1).normalized();
    EXPECT_LT((axis - unit).norm(), 1e-15) << axis.transpose();
    // The link frame at q: translated by the origin (0, 0, 0.2), then turned by q about the unit axis.
    for (const double q : { -1.7, -0.3, 0.0, 0.4, 1.9 })
    {
        const Motor<double> m = system.computeLinkMotor("upper", Eigen::VectorXd::Constant(1, q));
        const Eigen::Matrix3d expected = Eigen::AngleAxisd(q, unit).toRotationMatrix();
        EXPECT_LT((m.getRotor().toRotationMatrix() - expected).cwiseAbs().maxCoeff(), 1e-12) << "q = " << q;
        EXPECT_LT((m.getTranslation() - Eigen::Vector3d(0, 0, 0.2)).norm(), 1e-12);
    }
    // A prismatic joint slides by q along the unit axis; a hand-built joint is normalised alike.
    std::string prismatic = armWith("    type: revolute\n", "    type: prismatic\n");
    prismatic = edited(prismatic, "    axis: [0, 0, 1]\n", "    axis: [0, 3, 4]\n");
    const System<double> slider = loadSystemFromString<double>(prismatic, "slider.yaml");
    EXPECT_LT((slider.computeLinkMotor("upper", Eigen::VectorXd::Constant(1, 0.5)).getTranslation() - Eigen::Vector3d(0, 0.3, 0.6)).norm(), 1e-12);
    RevoluteJoint<double> joint("j");
    joint.setAxis(Eigen::Vector3d(0, 2, 0));
    EXPECT_EQ(joint.getAxis(), Eigen::Vector3d(0, 1, 0));
    joint.setAxis(Eigen::Vector3d(1e200, 0, 1e200));
    EXPECT_LT((joint.getAxis() - Eigen::Vector3d(1, 0, 1).normalized()).norm(), 1e-15);
}

TEST(JointAxes, ZeroAndNonFiniteAxesAreRejected)
{
    expectError(armWith("    axis: [0, 0, 1]\n", "    axis: [0, 0, 0]  # <-\n"), "zero.yaml", { "joint 'shoulder': the axis must be a non-zero finite vector, got (0, 0, 0)" });
    expectError(armWith("    axis: [0, 0, 1]\n", "    axis: [0, .nan, 1]  # <-\n"), "nan.yaml", { "joint 'shoulder': key 'axis': expected a finite number, got '.nan'" });
    expectError(armWith("    axis: [0, 0, 1]\n", "    axis: [0, -.inf, 1]  # <-\n"), "inf.yaml", { "key 'axis': expected a finite number, got '-.inf'" });
    expectError(edited(armWith("    axis: [0, 0, 1]\n", ""), "  - name: shoulder\n", "  - name: shoulder  # <-\n"), "missing.yaml",
                { "joint 'shoulder': missing key 'axis'" });
    // Built in code: finalize rejects it, naming the joint.
    for (const Eigen::Vector3d &bad : { Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, std::nan(""), 1), Eigen::Vector3d(INFINITY, 0, 0) })
    {
        System<double> s("s");
        s.addLink(Link<double>("a"));
        s.addLink(Link<double>("b"));
        RevoluteJoint<double> j("j");
        j.setParentLink("a");
        j.setChildLink("b");
        j.setAxis(bad);
        s.addJoint(j);
        try
        {
            s.finalize();
            ADD_FAILURE() << "axis " << bad.transpose() << " accepted";
        }
        catch (const SystemError &e)
        {
            EXPECT_EQ(std::string(e.what()).rfind("joint 'j': the axis must be a non-zero finite vector, got (", 0), 0u) << e.what();
            EXPECT_EQ(e.element(), SystemError::Element::joint);
            EXPECT_EQ(e.elementName(), "j");
        }
    }
}

// The fuzz target yaml_loader (fuzz/harnesses/yaml_loader.cpp, compiled into this suite): its contract holds on every
// input of its corpus and on every input that ever broke it (fuzz/regressions/yaml_loader); scripts/run_fuzzers.sh
// runs the long campaigns.
#include "../../fuzz/harnesses/yaml_loader.cpp"
#include "../../fuzz/harnesses/replay.hpp"

GAFRO_FUZZ_REPLAY_TEST(TheYamlLoaderKeepsItsContractOnTheCorpusAndEveryRegression, "yaml_loader")
