// Tutorial 7: loading a robot System from a YAML robot file.
//
// gafro describes robots in a small YAML format (schema: gafro/robots/README.md), close to URDF:
//   name: <robot name>
//   links:   a list of {name, inertial: {origin, mass, inertia: [ixx, ixy, ixz, iyy, iyz, izz]}, visual}
//   joints:  a list of {name, type (fixed | revolute | continuous | prismatic), parent, child,
//            origin: {xyz, rpy}, axis, limits: {lower, upper, velocity, effort}}
// As in URDF, a joint origin places the joint frame in the parent link frame, with the rotation
// R = Rz(yaw) Ry(pitch) Rx(roll) of rpy = [roll, pitch, yaw]; the inertial origin places the centre of
// mass frame (in which the tensor is given) in the link frame. Revolute and prismatic joints need limits.
//
// loadSystemFromString<T>(yaml, source) reads YAML text and loadSystem<T>(path) a file; both return a
// finalized System and throw RobotFileError, whose message names the source, the line and the problem.
// The robots shipped with gafro (panda.yaml, ur5.yaml) lie in robotDirectory().
//
// This program loads a small arm from a YAML text embedded below and compares its link poses with the
// closed-form kinematics of its joints; then it loads the shipped UR5 and checks the poses of its first
// links against the URDF transforms composed by Eigen; finally it shows the errors of broken robot files.

#include "example_support.hpp"

#include <gafro/robot.hpp>

#include <Eigen/Geometry>
#include <cmath>
#include <exception>
#include <iostream>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

using namespace gafro;
using examples::ErrorLog;
using examples::maxAbsDiff;

namespace
{
    // A pan-tilt arm with a telescopic forearm: "pan" turns about z at 0.3 m above the base, "tilt" about
    // y another 0.2 m higher, "extend" slides the slider along x from 0.25 m in front of the tilt axis,
    // and the tool sits 0.1 m beyond the slider, pitched by pi/2 so that its z axis points along the arm.
    const char *const desk_arm_yaml = R"(
name: desk_arm
links:
  - name: base_link
  - name: turret
    inertial:
      origin: {xyz: [0.0, 0.0, 0.1]}
      mass: 2.0
      inertia: [0.010, 0.0, 0.0, 0.010, 0.0, 0.005]
  - name: upper_arm
    inertial:
      origin: {xyz: [0.125, 0.0, 0.0], rpy: [0.0, 0.0, 0.0]}
      mass: 1.2
      inertia: [0.0005, 0.0, 0.0, 0.0065, 0.0, 0.0065]
  - name: slider
    inertial:
      origin: {xyz: [0.05, 0.0, 0.0]}
      mass: 0.5
      inertia: [0.0001, 0.0, 0.0, 0.0005, 0.0, 0.0005]
  - name: tool
joints:
  - name: pan
    type: revolute
    parent: base_link
    child: turret
    origin: {xyz: [0.0, 0.0, 0.3]}
    axis: [0.0, 0.0, 1.0]
    limits: {lower: -3.0, upper: 3.0, velocity: 2.0, effort: 40.0}
  - name: tilt
    type: revolute
    parent: turret
    child: upper_arm
    origin: {xyz: [0.0, 0.0, 0.2]}
    axis: [0.0, 1.0, 0.0]
    limits: {lower: -1.5, upper: 1.5, velocity: 2.0, effort: 40.0}
  - name: extend
    type: prismatic
    parent: upper_arm
    child: slider
    origin: {xyz: [0.25, 0.0, 0.0]}
    axis: [1.0, 0.0, 0.0]
    limits: {lower: 0.0, upper: 0.2, velocity: 0.5, effort: 100.0}
  - name: tool_joint
    type: fixed
    parent: slider
    child: tool
    origin: {xyz: [0.1, 0.0, 0.0], rpy: [0.0, 1.5707963267948966, 0.0]}
)";

    Eigen::Matrix3d rotationY(double a)
    {
        Eigen::Matrix3d r;
        r << std::cos(a), 0.0, std::sin(a), 0.0, 1.0, 0.0, -std::sin(a), 0.0, std::cos(a);
        return r;
    }

    Eigen::Matrix3d rotationZ(double a)
    {
        Eigen::Matrix3d r;
        r << std::cos(a), -std::sin(a), 0.0, std::sin(a), std::cos(a), 0.0, 0.0, 0.0, 1.0;
        return r;
    }

    std::string str(const Eigen::Vector3d &v)
    {
        // (rounding-level values, such as -1e-17, print as 0)
        const auto clean = [](double x) { return std::abs(x) < 5e-7 ? 0.0 : x; };
        return "(" + std::to_string(clean(v.x())) + ", " + std::to_string(clean(v.y())) + ", " + std::to_string(clean(v.z())) + ")";
    }

    /// A URDF origin as an Eigen transform: translate by xyz, rotate by Rz(yaw) Ry(pitch) Rx(roll).
    Eigen::Isometry3d urdfOrigin(const Eigen::Vector3d &xyz, const Eigen::Vector3d &rpy)
    {
        Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
        t.translate(xyz);
        t.rotate(Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                 Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()));
        return t;
    }

    void printSystem(const System<double> &system)
    {
        std::cout << "name: " << system.getName() << "\n";
        std::cout << "root link: " << system.getRootLink() << "\n";
        std::cout << "links: " << system.getLinks().size() << ", joints: " << system.getJoints().size() << "\n";
        std::cout << "degrees of freedom: " << system.getDoF() << "\n";
        std::cout << "moving joints (the order of q):\n";
        for (const std::string &name : system.getJointNames())
        {
            const Joint<double> &joint = system.getJoint(name);
            std::cout << "  " << name << " (" << toString(joint.getType()) << ", " << joint.getParentLink() << " -> " << joint.getChildLink()
                      << ", axis " << str(joint.getAxis()) << ", limits [" << joint.getLimits().lower << ", " << joint.getLimits().upper << "])\n";
        }
    }

    /// Loads a robot text that must be rejected, prints the RobotFileError message and records whether the
    /// loader did reject it (0) or not (infinity).
    template <class Load>
    void expectRobotFileError(const std::string &what, Load load, ErrorLog &log)
    {
        bool rejected = false;
        try
        {
            load();
        }
        catch (const RobotFileError &error)
        {
            rejected = true;
            std::cout << what << ":\n    RobotFileError: " << error.what() << "\n";
        }
        if (!rejected)
        {
            std::cout << what << ": loaded without error\n";
        }
        log.add("the loader rejects " + what + " (0: rejected)", rejected ? 0.0 : std::numeric_limits<double>::infinity());
    }

    /// The embedded arm with one line replaced (the first occurrence of `from` by `to`).
    std::string brokenArm(const std::string &from, const std::string &to)
    {
        std::string text = desk_arm_yaml;
        const auto at = text.find(from);
        if (at == std::string::npos)
        {
            throw std::logic_error("brokenArm: '" + from + "' is not in the robot text");
        }
        return text.replace(at, from.size(), to);
    }
}  // namespace

int main()
{
    ErrorLog log;
    try
    {
        std::cout << "=== A robot from YAML text: loadSystemFromString ===\n";
        const System<double> arm = loadSystemFromString<double>(desk_arm_yaml, "desk_arm (embedded)");
        printSystem(arm);

        // What the file says, read back.
        const Inertia<double> &upper_arm = arm.getLink("upper_arm").getInertia();
        std::cout << "upper_arm: mass " << upper_arm.mass() << " kg, centre of mass " << str(upper_arm.centerOfMass()) << "\n";
        log.add("upper_arm mass = 1.2", std::abs(upper_arm.mass() - 1.2));
        log.add("upper_arm centre of mass = (0.125, 0, 0)", maxAbsDiff(upper_arm.centerOfMass(), Eigen::Vector3d(0.125, 0.0, 0.0)));
        log.add("upper_arm tensor = diag(0.0005, 0.0065, 0.0065)",
                maxAbsDiff(upper_arm.tensorAboutCenterOfMass(), Eigen::Vector3d(0.0005, 0.0065, 0.0065).asDiagonal().toDenseMatrix()));
        const JointLimits<double> &extend_limits = arm.getJoint("extend").getLimits();
        log.add("extend limits = (0, 0.2, 0.5, 100)",
                maxAbsDiff(Eigen::Vector4d(extend_limits.lower, extend_limits.upper, extend_limits.velocity, extend_limits.effort),
                           Eigen::Vector4d(0.0, 0.2, 0.5, 100.0)));
        log.add("the moving joints are pan, tilt, extend (0: yes)",
                arm.getJointNames() == std::vector<std::string>{ "pan", "tilt", "extend" } ? 0.0 : std::numeric_limits<double>::infinity());

        std::cout << "\n=== Its link poses against the closed form ===\n";
        // With L = 0.25 + d + 0.1 and the pan-tilt rotation Rz(q1) Ry(q2):
        //   tool position  (c1 c2 L, s1 c2 L, 0.5 - s2 L),  tool rotation  Rz(q1) Ry(q2 + pi/2).
        const std::vector<Eigen::Vector3d> configurations{ Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(0.7, 0.0, 0.1),
                                                           Eigen::Vector3d(-1.3, 0.6, 0.15), Eigen::Vector3d(2.5, -1.2, 0.05) };
        for (const Eigen::Vector3d &c : configurations)
        {
            const System<double>::Vector q = c;
            const double q1 = c(0), q2 = c(1), d = c(2);
            const double L = 0.25 + d + 0.1;
            const Motor<double> tool = arm.computeLinkMotor("tool", q);
            const Eigen::Vector3d tool_position(std::cos(q1) * std::cos(q2) * L, std::sin(q1) * std::cos(q2) * L, 0.5 - std::sin(q2) * L);
            std::cout << "q = " << q.transpose() << ": tool at " << str(tool.getTranslation()) << ", closed form " << str(tool_position) << "\n";
            log.add("tool position against (c1 c2 L, s1 c2 L, 0.5 - s2 L)", maxAbsDiff(tool.getTranslation(), tool_position));
            log.add("tool rotation against Rz(q1) Ry(q2 + pi/2)",
                    maxAbsDiff(tool.getRotor().toRotationMatrix(), Eigen::Matrix3d(rotationZ(q1) * rotationY(q2 + 0.5 * std::numbers::pi))));
            // The slider: the same without the last 0.1 m, and the rotation of the upper arm.
            const Motor<double> slider = arm.computeLinkMotor("slider", q);
            const double Ls = 0.25 + d;
            log.add("slider pose against the closed form",
                    std::max(maxAbsDiff(slider.getTranslation(),
                                        Eigen::Vector3d(std::cos(q1) * std::cos(q2) * Ls, std::sin(q1) * std::cos(q2) * Ls, 0.5 - std::sin(q2) * Ls)),
                             maxAbsDiff(slider.getRotor().toRotationMatrix(), Eigen::Matrix3d(rotationZ(q1) * rotationY(q2)))));
            // The turret only turns about z at the height of the pan joint.
            const Motor<double> turret = arm.computeLinkMotor("turret", q);
            log.add("turret pose against (0, 0, 0.3), Rz(q1)",
                    std::max(maxAbsDiff(turret.getTranslation(), Eigen::Vector3d(0.0, 0.0, 0.3)),
                             maxAbsDiff(turret.getRotor().toRotationMatrix(), rotationZ(q1))));
        }

        std::cout << "\n=== A shipped robot file: loadSystem(robotDirectory() + \"/ur5.yaml\") ===\n";
        std::cout << "robot directory: " << robotDirectory() << "\n";
        const System<double> ur5 = loadSystem<double>(robotDirectory() + "/ur5.yaml");
        printSystem(ur5);
        double ur5_mass = 0.0;
        for (const Link<double> &link : ur5.getLinks())
        {
            ur5_mass += link.getInertia().mass();
        }
        std::cout << "total mass: " << ur5_mass << " kg\n";
        log.add("UR5 has 6 degrees of freedom", std::abs(ur5.getDoF() - 6.0));

        // The first links against the URDF transforms of ur5.yaml composed by Eigen: base_link_inertia is
        // base_link turned by pi about z; then shoulder_pan_joint (0.089159 m up, about z) and
        // shoulder_lift_joint (roll pi/2, about z).
        const System<double>::Vector q_ur5 = (System<double>::Vector(6) << 0.4, -1.1, 1.3, -0.6, 0.9, 0.2).finished();
        const Eigen::Isometry3d base_inertia = urdfOrigin(Eigen::Vector3d::Zero(), Eigen::Vector3d(0.0, 0.0, std::numbers::pi));
        const Eigen::Isometry3d shoulder =
          base_inertia * urdfOrigin(Eigen::Vector3d(0.0, 0.0, 0.089159), Eigen::Vector3d::Zero()) * Eigen::AngleAxisd(q_ur5(0), Eigen::Vector3d::UnitZ());
        const Eigen::Isometry3d upper_arm_link =
          shoulder * urdfOrigin(Eigen::Vector3d::Zero(), Eigen::Vector3d(0.5 * std::numbers::pi, 0.0, 0.0)) * Eigen::AngleAxisd(q_ur5(1), Eigen::Vector3d::UnitZ());
        const Eigen::Isometry3d forearm_link =
          upper_arm_link * urdfOrigin(Eigen::Vector3d(-0.425, 0.0, 0.0), Eigen::Vector3d::Zero()) * Eigen::AngleAxisd(q_ur5(2), Eigen::Vector3d::UnitZ());
        std::cout << "q = " << q_ur5.transpose() << "\n";
        std::cout << "forearm_link at " << str(ur5.computeLinkMotor("forearm_link", q_ur5).getTranslation()) << ", Eigen "
                  << str(forearm_link.translation()) << "\n";
        log.add("UR5 shoulder_link pose against Eigen",
                maxAbsDiff(ur5.computeLinkMotor("shoulder_link", q_ur5).toTransformationMatrix(), shoulder.matrix()));
        // (ur5.yaml writes pi/2 as 1.570796327: the poses agree to about 1e-10)
        log.add("UR5 upper_arm_link pose against Eigen",
                maxAbsDiff(ur5.computeLinkMotor("upper_arm_link", q_ur5).toTransformationMatrix(), upper_arm_link.matrix()));
        log.add("UR5 forearm_link pose against Eigen",
                maxAbsDiff(ur5.computeLinkMotor("forearm_link", q_ur5).toTransformationMatrix(), forearm_link.matrix()));
        // The elbow is 0.425 m from the shoulder and the wrist_1 joint 0.39225 m further along the forearm:
        // their distance does not depend on q.
        const double upper_arm_length = (ur5.computeLinkMotor("forearm_link", q_ur5).getTranslation() -
                                         ur5.computeLinkMotor("upper_arm_link", q_ur5).getTranslation())
                                          .norm();
        std::cout << "distance shoulder - elbow: " << upper_arm_length << " m\n";
        log.add("distance shoulder - elbow = 0.425", std::abs(upper_arm_length - 0.425));

        std::cout << "\n=== Broken robot files: RobotFileError ===\n";
        expectRobotFileError(
          "text that is not YAML", [] { loadSystemFromString<double>("links: [\n  - name: a\n joints: {", "not_yaml.yaml"); }, log);
        expectRobotFileError(
          "a revolute joint without limits",
          [] { loadSystemFromString<double>(brokenArm("    limits: {lower: -1.5, upper: 1.5, velocity: 2.0, effort: 40.0}\n", ""), "no_limits.yaml"); },
          log);
        expectRobotFileError(
          "an unknown joint type", [] { loadSystemFromString<double>(brokenArm("type: prismatic", "type: telescopic"), "bad_type.yaml"); }, log);
        expectRobotFileError(
          "a joint to a link that is not defined", [] { loadSystemFromString<double>(brokenArm("child: tool", "child: gripper"), "dangling.yaml"); },
          log);
        expectRobotFileError(
          "a mass that is not a number", [] { loadSystemFromString<double>(brokenArm("mass: 1.2", "mass: heavy"), "bad_mass.yaml"); }, log);
        expectRobotFileError(
          "an axis of two numbers", [] { loadSystemFromString<double>(brokenArm("axis: [0.0, 1.0, 0.0]", "axis: [0.0, 1.0]"), "bad_axis.yaml"); },
          log);
        expectRobotFileError("a file that does not exist", [] { loadSystem<double>(robotDirectory() + "/no_such_robot.yaml"); }, log);
    }
    catch (const std::exception &error)
    {
        std::cout << "error: " << error.what() << "\n";
        log.max_error = std::numeric_limits<double>::infinity();
    }

    const double max_error = std::isnan(log.max_error) ? std::numeric_limits<double>::infinity() : log.max_error;
    std::cout << "check create_system_from_file: max error " << max_error << std::endl;
    return max_error < 1e-6 ? 0 : 1;
}
