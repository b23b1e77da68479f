// Tutorial 9: a Manipulator from a robot file, the UR5.
//
// Any finalized System whose moving joints form one chain becomes a Manipulator<T, N> once the end
// effector joint is named: here the UR5 of gafro/robots/ur5.yaml with its end effector at "wrist_3_joint"
// (the end-effector frame is its child link, wrist_3_link). gafro also ships this robot as UR5<T>.
//
// The UR5 is a classic arm with published Denavit-Hartenberg parameters (a, d, alpha per joint):
//   a = (0, -0.425, -0.39225, 0, 0, 0), d = (0.089159, 0, 0, 0.10915, 0.09465, 0.0823),
//   alpha = (pi/2, 0, 0, pi/2, -pi/2, 0),   T_i = Rz(q_i) Tz(d_i) Tx(a_i) Rx(alpha_i).
// In ur5.yaml (from the ROS-Industrial URDF) the base_link is turned by pi about z against the DH base,
// and wrist_3_link is the DH frame 6: T_ee = Rz(pi) T_1 ... T_6. The program compares the end-effector
// pose with this product, and the world-aligned Jacobian [v; w] (velocity of the end-effector origin and
// angular velocity, both in base axes) with central finite differences of the pose and with the
// classic Jacobian of revolute joints, [z_i x (p - o_i); z_i], from the DH frames.

#include "example_support.hpp"

#include <gafro/robot.hpp>

#include <Eigen/Geometry>
#include <Eigen/SVD>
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
    using Robot = Manipulator<double, 6>;

    /// The DH frames of the UR5 in the base_link of ur5.yaml: frames[0] is the DH base, frames[i] the
    /// frame after joint i.
    std::vector<Eigen::Isometry3d> dhFrames(const Robot::Vector &q)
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

    /// [z_{i-1} x (p - o_{i-1}); z_{i-1}]: the DH joint i turns about the z axis of frame i - 1.
    Eigen::Matrix<double, 6, 6> dhJacobian(const Robot::Vector &q)
    {
        const std::vector<Eigen::Isometry3d> frames = dhFrames(q);
        const Eigen::Vector3d p = frames.back().translation();
        Eigen::Matrix<double, 6, 6> j;
        for (int i = 0; i < 6; ++i)
        {
            const Eigen::Vector3d z = frames[i].linear().col(2);
            j.col(i) << z.cross(p - frames[i].translation()), z;
        }
        return j;
    }

    /// Central differences of the end-effector pose: d(position)/dq_i and the angular velocity of the
    /// rotation, from the rotation vector of R(q + h e_i) R(q - h e_i)^T divided by 2 h.
    Eigen::Matrix<double, 6, 6> finiteDifferenceJacobian(const Robot &robot, const Robot::Vector &q, double h)
    {
        Eigen::Matrix<double, 6, 6> j;
        for (int i = 0; i < 6; ++i)
        {
            const Robot::Vector dq = h * Robot::Vector::Unit(i);
            const Eigen::Isometry3d plus = robot.getEEMotor(q + dq).toIsometry();
            const Eigen::Isometry3d minus = robot.getEEMotor(q - dq).toIsometry();
            const Eigen::AngleAxisd rotation(Eigen::Matrix3d(plus.linear() * minus.linear().transpose()));
            j.col(i) << (plus.translation() - minus.translation()) / (2.0 * h), rotation.angle() * rotation.axis() / (2.0 * h);
        }
        return j;
    }

    /// For printing: rounding-level entries (such as 1e-17 or the 2e-10 of rounded angles) as 0.
    template <class M>
    auto cleaned(const M &m)
    {
        return m.unaryExpr([](double x) { return std::abs(x) < 5e-7 ? 0.0 : x; }).eval();
    }

    std::string str(const Eigen::Vector3d &v)
    {
        // (rounding-level values, such as -1e-17, print as 0)
        const auto clean = [](double x) { return std::abs(x) < 5e-7 ? 0.0 : x; };
        return "(" + std::to_string(clean(v.x())) + ", " + std::to_string(clean(v.y())) + ", " + std::to_string(clean(v.z())) + ")";
    }
}  // namespace

int main()
{
    ErrorLog log;
    try
    {
        std::cout << "=== The UR5 from ur5.yaml as a Manipulator<double, 6> ===\n";
        const std::string path = robotDirectory() + "/ur5.yaml";
        std::cout << "robot file: " << path << "\n";
        const Robot robot(loadSystem<double>(path), "wrist_3_joint");
        std::cout << "root link: " << robot.getRootLink() << ", end-effector joint: " << robot.getEEJoint() << " (EE link "
                  << robot.getJoint(robot.getEEJoint()).getChildLink() << ")\n";
        std::cout << "joints:";
        for (const std::string &name : robot.getJointNames())
        {
            std::cout << " " << name;
        }
        std::cout << "\n";
        std::cout << "limits min: " << robot.getJointLimitsMin().transpose() << "\n";
        std::cout << "limits max: " << robot.getJointLimitsMax().transpose() << "\n";

        // (ur5.yaml writes some angles with 9 to 10 digits, e.g. pi/2 as 1.570796327: the poses agree
        // with the exact DH parameters to about 1e-9.)
        const double pi = std::numbers::pi;
        std::vector<std::pair<std::string, Robot::Vector>> configurations{
            { "zero", Robot::Vector::Zero() },
            { "upright", (Robot::Vector() << 0.0, -0.5 * pi, 0.0, -0.5 * pi, 0.0, 0.0).finished() },
            { "working pose", (Robot::Vector() << 0.3, -1.2, 1.5, -1.9, -1.57, 0.4).finished() },
        };
        for (const std::uint64_t seed : { 1u, 2u, 3u })
        {
            configurations.emplace_back("random (seed " + std::to_string(seed) + ")", robot.getRandomConfiguration(seed));
        }

        for (const auto &[name, q] : configurations)
        {
            std::cout << "\n=== " << name << ": q = " << q.transpose() << " ===\n";
            const Motor<double> ee = robot.getEEMotor(q);
            const Eigen::Isometry3d pose = ee.toIsometry();
            const Eigen::Isometry3d dh = dhFrames(q).back();
            std::cout << "EE motor: " << ee << "\n";
            std::cout << "EE position " << str(pose.translation()) << ", DH " << str(dh.translation()) << "\n";
            std::cout << "EE rotation:\n" << cleaned(pose.linear()) << "\n";
            log.add("EE position against the DH product", maxAbsDiff(pose.translation(), dh.translation()));
            log.add("EE rotation against the DH product", maxAbsDiff(pose.linear(), dh.linear()));

            const Eigen::Matrix<double, 6, 6> J = robot.getEEWorldAlignedJacobian(q);
            std::cout << "world-aligned Jacobian [v; w]:\n" << cleaned(J) << "\n";
            const Eigen::Matrix<double, 6, 6> J_fd = finiteDifferenceJacobian(robot, q, 1e-6);
            log.add("world-aligned Jacobian, linear rows, against finite differences of the EE position",
                    maxAbsDiff(J.topRows<3>(), J_fd.topRows<3>()));
            log.add("world-aligned Jacobian, angular rows, against finite differences of the EE rotation",
                    maxAbsDiff(J.bottomRows<3>(), J_fd.bottomRows<3>()));
            log.add("world-aligned Jacobian against [z_i x (p - o_i); z_i] of the DH frames", maxAbsDiff(J, dhJacobian(q)));

            // How well conditioned the arm is here (the zero and upright configurations are singular).
            const Eigen::JacobiSVD<Eigen::Matrix<double, 6, 6>> svd(J);
            std::cout << "singular values of J: " << svd.singularValues().transpose() << "\n";

            // The velocity of the end-effector origin for a joint velocity, against a finite difference
            // along it.
            const Robot::Vector dq = (Robot::Vector() << 0.2, -0.1, 0.3, 0.5, -0.4, 0.6).finished();
            const double dt = 1e-6;
            const Eigen::Vector3d velocity_fd =
              (robot.getEEMotor(q + dt * dq).getTranslation() - robot.getEEMotor(q - dt * dq).getTranslation()) / (2.0 * dt);
            const Eigen::Vector3d velocity = J.topRows<3>() * dq;
            std::cout << "EE velocity for dq = " << dq.transpose() << ": " << str(velocity) << "\n";
            log.add("EE velocity J dq against d(position)/dt", maxAbsDiff(velocity, velocity_fd));
        }
    }
    catch (const std::exception &error)
    {
        std::cout << "error: " << error.what() << "\n";
        log.max_error = std::numeric_limits<double>::infinity();
    }

    const double max_error = std::isnan(log.max_error) ? std::numeric_limits<double>::infinity() : log.max_error;
    std::cout << "check create_manipulator_from_file: max error " << max_error << std::endl;
    return max_error < 1e-6 ? 0 : 1;
}
