// Robots loaded from robot files against references computed without gafro: a pan-tilt arm with a telescopic
// forearm read from YAML text against the closed form of its joints (the tutorial create_system_from_file), and
// the shipped UR5 against the URDF transforms composed by Eigen and its published Denavit-Hartenberg parameters,
// with its world-aligned Jacobian against finite differences and the classic Jacobian of revolute joints (the
// tutorial create_manipulator_from_file). The robot-file errors are in RobotFiles.MalformedFilesAreRejectedWithFileLineAndKey.
#include <gafro/robot.hpp>
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <numbers>
#include <vector>

using namespace gafro;

namespace
{
    template <class A, class B>
    double maxAbsDiff(const A &a, const B &b)
    {
        return (a - b).cwiseAbs().maxCoeff();
    }

    // "pan" turns about z 0.3 m above the base, "tilt" about y another 0.2 m higher, "extend" slides the slider
    // along x from 0.25 m in front of the tilt axis, and the tool sits 0.1 m beyond the slider, pitched by pi/2
    // so that its z axis points along the arm.
    const char *const desk_arm = R"(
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
        return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix();
    }

    Eigen::Matrix3d rotationZ(double a)
    {
        return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    }

    /// A URDF origin: translate by xyz, rotate by Rz(yaw) Ry(pitch) Rx(roll).
    Eigen::Isometry3d urdfOrigin(const Eigen::Vector3d &xyz, const Eigen::Vector3d &rpy)
    {
        Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
        t.translate(xyz);
        t.rotate(Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                 Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()));
        return t;
    }

    using UR5Arm = Manipulator<double, 6>;

    /// The UR5's DH frames (a, d, alpha; T_i = Rz(q_i) Tz(d_i) Tx(a_i) Rx(alpha_i)) in the base_link of ur5.yaml,
    /// which is the DH base turned by pi about z: frames[0] the DH base, frames[i] the frame after joint i.
    std::vector<Eigen::Isometry3d> dhFrames(const UR5Arm::Vector &q)
    {
        constexpr double pi = std::numbers::pi;
        const double a[6] = { 0.0, -0.425, -0.39225, 0.0, 0.0, 0.0 };
        const double d[6] = { 0.089159, 0.0, 0.0, 0.10915, 0.09465, 0.0823 };
        const double alpha[6] = { 0.5 * pi, 0.0, 0.0, 0.5 * pi, -0.5 * pi, 0.0 };
        std::vector<Eigen::Isometry3d> frames;
        Eigen::Isometry3d t(Eigen::AngleAxisd(pi, Eigen::Vector3d::UnitZ()));
        frames.push_back(t);
        for (int i = 0; i < 6; ++i)
        {
            t.rotate(Eigen::AngleAxisd(q(i), Eigen::Vector3d::UnitZ()));
            t.translate(Eigen::Vector3d(a[i], 0.0, d[i]));
            t.rotate(Eigen::AngleAxisd(alpha[i], Eigen::Vector3d::UnitX()));
            frames.push_back(t);
        }
        return frames;
    }

    const UR5Arm &ur5()
    {
        static const UR5Arm robot(loadSystem<double>(robotDirectory() + "/ur5.yaml"), "wrist_3_joint");
        return robot;
    }

    std::vector<UR5Arm::Vector> ur5Configurations()
    {
        constexpr double pi = std::numbers::pi;
        std::vector<UR5Arm::Vector> qs{ UR5Arm::Vector::Zero(), (UR5Arm::Vector() << 0.0, -0.5 * pi, 0.0, -0.5 * pi, 0.0, 0.0).finished(),
                                        (UR5Arm::Vector() << 0.3, -1.2, 1.5, -1.9, -1.57, 0.4).finished() };
        for (const std::uint64_t seed : { 1u, 2u, 3u })
        {
            qs.push_back(ur5().getRandomConfiguration(seed));
        }
        return qs;
    }
}  // namespace

TEST(RobotFileReferences, AnArmFromYamlTextHasTheKinematicsOfItsJoints)
{
    const System<double> arm = loadSystemFromString<double>(desk_arm, "desk_arm (embedded)");
    const Inertia<double> &upper_arm = arm.getLink("upper_arm").getInertia();
    EXPECT_NEAR(upper_arm.mass(), 1.2, 1e-12);
    EXPECT_LT(maxAbsDiff(upper_arm.centerOfMass(), Eigen::Vector3d(0.125, 0.0, 0.0)), 1e-12);
    EXPECT_LT(maxAbsDiff(upper_arm.tensorAboutCenterOfMass(), Eigen::Matrix3d(Eigen::Vector3d(0.0005, 0.0065, 0.0065).asDiagonal())), 1e-12);
    const JointLimits<double> &limits = arm.getJoint("extend").getLimits();
    EXPECT_EQ(Eigen::Vector4d(limits.lower, limits.upper, limits.velocity, limits.effort), Eigen::Vector4d(0.0, 0.2, 0.5, 100.0));
    EXPECT_EQ(arm.getJointNames(), (std::vector<std::string>{ "pan", "tilt", "extend" }));

    // With L = 0.25 + d + 0.1 and the pan-tilt rotation Rz(q1) Ry(q2): the tool at (c1 c2 L, s1 c2 L, 0.5 - s2 L),
    // turned by Rz(q1) Ry(q2 + pi/2); the slider the same without the 0.1 m, turned by Rz(q1) Ry(q2); the turret at
    // (0, 0, 0.3), turned by Rz(q1).
    for (const Eigen::Vector3d &c : { Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(0.7, 0.0, 0.1), Eigen::Vector3d(-1.3, 0.6, 0.15),
                                      Eigen::Vector3d(2.5, -1.2, 0.05) })
    {
        const System<double>::Vector q = c;
        const double q1 = c(0), q2 = c(1), d = c(2);
        const auto along = [&](double length) {
            return Eigen::Vector3d(std::cos(q1) * std::cos(q2) * length, std::sin(q1) * std::cos(q2) * length, 0.5 - std::sin(q2) * length);
        };
        const Motor<double> tool = arm.computeLinkMotor("tool", q), slider = arm.computeLinkMotor("slider", q), turret = arm.computeLinkMotor("turret", q);
        EXPECT_LT(maxAbsDiff(tool.getTranslation(), along(0.25 + d + 0.1)), 1e-9);
        EXPECT_LT(maxAbsDiff(tool.getRotor().toRotationMatrix(), Eigen::Matrix3d(rotationZ(q1) * rotationY(q2 + 0.5 * std::numbers::pi))), 1e-9);
        EXPECT_LT(maxAbsDiff(slider.getTranslation(), along(0.25 + d)), 1e-9);
        EXPECT_LT(maxAbsDiff(slider.getRotor().toRotationMatrix(), Eigen::Matrix3d(rotationZ(q1) * rotationY(q2))), 1e-9);
        EXPECT_LT(maxAbsDiff(turret.getTranslation(), Eigen::Vector3d(0.0, 0.0, 0.3)), 1e-9);
        EXPECT_LT(maxAbsDiff(turret.getRotor().toRotationMatrix(), rotationZ(q1)), 1e-9);
    }
}

TEST(RobotFileReferences, TheShippedUR5AgainstItsUrdfTransforms)
{
    const System<double> ur5_system = loadSystem<double>(robotDirectory() + "/ur5.yaml");
    // base_link_inertia is base_link turned by pi about z; then shoulder_pan_joint (0.089159 m up, about z),
    // shoulder_lift_joint (roll pi/2, about z) and elbow_joint (-0.425 m along x, about z).
    const System<double>::Vector q = (System<double>::Vector(6) << 0.4, -1.1, 1.3, -0.6, 0.9, 0.2).finished();
    constexpr double pi = std::numbers::pi;
    const Eigen::Isometry3d base = urdfOrigin(Eigen::Vector3d::Zero(), Eigen::Vector3d(0.0, 0.0, pi));
    const Eigen::Isometry3d shoulder = base * urdfOrigin(Eigen::Vector3d(0.0, 0.0, 0.089159), Eigen::Vector3d::Zero()) * Eigen::AngleAxisd(q(0), Eigen::Vector3d::UnitZ());
    const Eigen::Isometry3d upper_arm = shoulder * urdfOrigin(Eigen::Vector3d::Zero(), Eigen::Vector3d(0.5 * pi, 0.0, 0.0)) * Eigen::AngleAxisd(q(1), Eigen::Vector3d::UnitZ());
    const Eigen::Isometry3d forearm = upper_arm * urdfOrigin(Eigen::Vector3d(-0.425, 0.0, 0.0), Eigen::Vector3d::Zero()) * Eigen::AngleAxisd(q(2), Eigen::Vector3d::UnitZ());
    // (ur5.yaml writes pi/2 as 1.570796327: the poses agree to about 1e-10.)
    EXPECT_LT(maxAbsDiff(ur5_system.computeLinkMotor("shoulder_link", q).toTransformationMatrix(), shoulder.matrix()), 1e-9);
    EXPECT_LT(maxAbsDiff(ur5_system.computeLinkMotor("upper_arm_link", q).toTransformationMatrix(), upper_arm.matrix()), 1e-9);
    EXPECT_LT(maxAbsDiff(ur5_system.computeLinkMotor("forearm_link", q).toTransformationMatrix(), forearm.matrix()), 1e-9);
    // The elbow is 0.425 m from the shoulder, whatever q.
    EXPECT_NEAR((ur5_system.computeLinkMotor("forearm_link", q).getTranslation() - ur5_system.computeLinkMotor("upper_arm_link", q).getTranslation()).norm(),
                0.425, 1e-12);
}

TEST(RobotFileReferences, TheShippedUR5AgainstItsDenavitHartenbergParameters)
{
    EXPECT_EQ(ur5().getJoint(ur5().getEEJoint()).getChildLink(), "wrist_3_link");
    for (const UR5Arm::Vector &q : ur5Configurations())
    {
        // The pose: ur5.yaml rounds some angles to 9 or 10 digits, so it agrees with the exact parameters to about 1e-9.
        const std::vector<Eigen::Isometry3d> frames = dhFrames(q);
        EXPECT_LT(maxAbsDiff(ur5().getEEMotor(q).toTransformationMatrix(), frames.back().matrix()), 1e-8) << q.transpose();

        // The world-aligned Jacobian (v; w) against [z_i x (p - o_i); z_i] of the DH frames (joint i turns about
        // the z axis of frame i - 1), and against central differences of the end-effector pose.
        const Eigen::Matrix<double, 6, 6> J = ScrewLayout<double>::toLinearAngular(ur5().getJacobian(q, ReferenceFrame::local_world_aligned));
        Eigen::Matrix<double, 6, 6> classic, fd;
        const double h = 1e-6;
        for (int i = 0; i < 6; ++i)
        {
            const Eigen::Vector3d z = frames[i].linear().col(2);
            classic.col(i) << z.cross(frames.back().translation() - frames[i].translation()), z;
            const Eigen::Isometry3d plus = ur5().getEEMotor(q + h * UR5Arm::Vector::Unit(i)).toIsometry();
            const Eigen::Isometry3d minus = ur5().getEEMotor(q - h * UR5Arm::Vector::Unit(i)).toIsometry();
            const Eigen::AngleAxisd rotation(Eigen::Matrix3d(plus.linear() * minus.linear().transpose()));
            fd.col(i) << (plus.translation() - minus.translation()) / (2.0 * h), rotation.angle() * rotation.axis() / (2.0 * h);
        }
        EXPECT_LT(maxAbsDiff(J, classic), 1e-8) << q.transpose();
        EXPECT_LT(maxAbsDiff(J, fd), 1e-6) << q.transpose();
        // The velocity of the end-effector origin, J dq, against a central difference along dq.
        const UR5Arm::Vector dq = (UR5Arm::Vector() << 0.2, -0.1, 0.3, 0.5, -0.4, 0.6).finished();
        const double dt = 1e-6;
        const Eigen::Vector3d velocity = (ur5().getEEMotor(q + dt * dq).getTranslation() - ur5().getEEMotor(q - dt * dq).getTranslation()) / (2.0 * dt);
        EXPECT_LT(maxAbsDiff(Eigen::Vector3d(J.topRows<3>() * dq), velocity), 1e-6);
    }
    // Stretched out (q = 0) the arm is singular: the Jacobian loses rank.
    const Eigen::FullPivLU<Eigen::Matrix<double, 6, 6>> stretched(ur5().getEEGeometricJacobian(UR5Arm::Vector::Zero()));
    EXPECT_EQ(stretched.rank(), 5);
}
