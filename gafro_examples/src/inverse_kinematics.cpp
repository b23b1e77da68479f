// Tutorial 12: inverse kinematics of the Franka Emika Panda towards a pose.
//
// Inverse kinematics looks for a joint vector q whose end-effector motor M(q) equals a target motor T.
// gafro writes the mismatch as the residual
//
//     r(q) = log(~T M(q))     (Motor::Generator coordinates e12, e13, e23, e1i, e2i, e3i)
//
// the screw that takes the target frame to the end-effector frame, seen in the target frame: its
// rotational part (e12, e13, e23) has the length of the rotation angle in radians, the translational part
// (e1i, e2i, e3i) is in metres, and r = 0 exactly when the end effector is at the target.
// SingleManipulatorMotorCost holds this residual, its exact Jacobian dr/dq = Jlog(r) Jb (Jb the body
// Jacobian), the value 0.5 |r|^2, the gradient J^T r and the Gauss-Newton Hessian J^T J.
//
// solveInverseKinematics minimises 0.5 |r|^2 within the joint limits with a bounded Gauss-Newton /
// Levenberg-Marquardt iteration: each step solves (J^T J + lambda I) dq = -J^T r, the damping lambda
// shrinks while the steps are good (Gauss-Newton) and grows when they fail (gradient descent), joints at a
// limit are held there, and no joint moves more than max_step at once. When a start does not converge or
// stops making progress far from the target, further starts are tried (options.restarts, 50 by default: the
// middle of the joint ranges, then random configurations).
//
// The target is made reachable by construction: the pose of a random configuration. The program checks the
// cost at the start (its gradient against central differences of its value, its Jacobian and Hessian
// against central differences of the residual, the residual against the matrix exponential of the twist),
// then solves from another start and checks the solution independently of gafro: the pose of the Panda's
// Denavit-Hartenberg chain at the solution against the target, as 4x4 matrices, as a position error in
// metres and a rotation angle in radians computed with Eigen, and the joint limits.

#include "example_support.hpp"

#include <gafro/robot.hpp>

#include <Eigen/Geometry>
#include <unsupported/Eigen/MatrixFunctions>
#include <algorithm>
#include <cmath>
#include <exception>
#include <iostream>
#include <limits>
#include <numbers>

using namespace gafro;
using examples::ErrorLog;
using examples::maxAbsDiff;

namespace
{
    using Robot = FrankaEmikaRobot<double>;
    using Vector7 = Robot::Vector;

    using examples::dhPose;

    /// The rotation angle of R_a^T R_b, in [0, pi].
    double rotationAngle(const Eigen::Matrix3d &a, const Eigen::Matrix3d &b)
    {
        return Eigen::AngleAxisd(Eigen::Matrix3d(a.transpose() * b)).angle();
    }

    /// How far q lies outside the joint limits (0 when within).
    double limitViolation(const Robot &robot, const Vector7 &q)
    {
        return std::max({ 0.0, (robot.getJointLimitsMin() - q).maxCoeff(), (q - robot.getJointLimitsMax()).maxCoeff() });
    }
}  // namespace

int main()
{
    ErrorLog log;
    try
    {
        const Robot robot;
        const double pi = std::numbers::pi;

        // A reachable target: the pose of a random configuration within the limits.
        const Vector7 q_reference = robot.getRandomConfiguration(std::uint64_t(7));
        const Motor<double> target = robot.getEEMotor(q_reference);
        const Eigen::Matrix4d target_matrix = dhPose(q_reference).matrix();
        std::cout << "=== Target pose ===\n";
        std::cout << "reference configuration (seed 7): " << q_reference.transpose() << "\n";
        std::cout << "target motor: " << target << "\n";
        std::cout << "target pose:\n" << target_matrix << "\n";
        log.add("target motor against the DH pose of the reference configuration", maxAbsDiff(target.toTransformationMatrix(), target_matrix));

        // The start: the "ready" configuration.
        const Vector7 q0 = (Vector7() << 0.0, -0.25 * pi, 0.0, -0.75 * pi, 0.0, 0.5 * pi, 0.25 * pi).finished();
        const SingleManipulatorMotorCost<double, 7> cost(robot, target);

        // --- The cost at the start ---
        std::cout << "\n=== The cost at the start q0 = " << q0.transpose() << " ===\n";
        const SingleManipulatorMotorCost<double, 7>::Residual r0 = cost.getError(q0);
        const double value = cost.getValue(q0);
        const Vector7 gradient = cost.getGradient(q0);
        const Eigen::Matrix<double, 7, 7> hessian = cost.getHessian(q0);
        const SingleManipulatorMotorCost<double, 7>::Jacobian jacobian = cost.getJacobian(q0);
        std::cout << "residual r = log(~T M(q0)): " << r0.transpose() << "\n";
        std::cout << "value 0.5 |r|^2: " << value << "\n";
        std::cout << "gradient J^T r: " << gradient.transpose() << "\n";
        std::cout << "Gauss-Newton Hessian J^T J:\n" << hessian << "\n";

        // The meaning of the residual: the twist (w, v) with w = (g23, -g13, g12), v = (g1i, g2i, g3i), whose
        // matrix exponential is the relative pose T^-1 M(q0); |w| is the rotation angle between the frames.
        const Eigen::Matrix4d start_matrix = dhPose(q0).matrix();
        const Eigen::Vector3d w(r0(2), -r0(1), r0(0));
        const Eigen::Vector3d v = r0.tail<3>();
        Eigen::Matrix4d twist = Eigen::Matrix4d::Zero();
        twist.block<3, 3>(0, 0) << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
        twist.block<3, 1>(0, 3) = v;
        const Eigen::Matrix4d relative = target_matrix.inverse() * start_matrix;
        const double start_angle = rotationAngle(target_matrix.block<3, 3>(0, 0), start_matrix.block<3, 3>(0, 0));
        std::cout << "start: position error " << (start_matrix.block<3, 1>(0, 3) - target_matrix.block<3, 1>(0, 3)).norm()
                  << " m, rotation angle error " << start_angle << " rad\n";
        log.add("matrix exponential of the residual twist against T^-1 M(q0)", maxAbsDiff(Eigen::Matrix4d(twist.exp()), relative));
        log.add("|rotational part of r| against the rotation angle", std::abs(w.norm() - start_angle));
        log.add("value against 0.5 |r|^2", std::abs(value - 0.5 * r0.squaredNorm()));

        // Central differences: of the value for the gradient, of the residual for the Jacobian.
        const double step = 1e-6;
        Vector7 gradient_fd;
        SingleManipulatorMotorCost<double, 7>::Jacobian jacobian_fd;
        for (int i = 0; i < 7; ++i)
        {
            Vector7 dq = Vector7::Zero();
            dq(i) = step;
            gradient_fd(i) = (cost.getValue(q0 + dq) - cost.getValue(q0 - dq)) / (2.0 * step);
            jacobian_fd.col(i) = (cost.getError(q0 + dq) - cost.getError(q0 - dq)) / (2.0 * step);
        }
        std::cout << "gradient by central differences: " << gradient_fd.transpose() << "\n";
        log.add("gradient against central differences of getValue", maxAbsDiff(gradient, gradient_fd));
        log.add("Jacobian against central differences of getError", maxAbsDiff(jacobian, jacobian_fd));
        log.add("Hessian against J^T J of the finite-difference Jacobian", maxAbsDiff(hessian, Eigen::Matrix<double, 7, 7>(jacobian_fd.transpose() * jacobian_fd)));

        // --- Solve ---
        const InverseKinematicsResult<double, 7> result = solveInverseKinematics(robot, cost, q0);  // the default options
        std::cout << "\n=== Gauss-Newton / Levenberg-Marquardt ===\n";
        std::cout << "status: " << toString(result.status) << "\n";
        std::cout << "iterations: " << result.iterations << " (restarts used: " << result.restarts << ")\n";
        std::cout << "residual |r|: " << result.residual << "\n";
        std::cout << "solution q: " << result.q.transpose() << "\n";
        std::cout << "(the Panda is redundant: the solution need not be the reference configuration, |q - q_ref| = "
                  << (result.q - q_reference).norm() << ")\n";
        log.add("status is converged (inf otherwise)", result.converged() ? 0.0 : std::numeric_limits<double>::infinity());
        log.add("reported residual against |r| recomputed at the solution", std::abs(result.residual - cost.getError(result.q).norm()));

        // --- Independent checks of the solution, with Eigen and the DH chain ---
        const Eigen::Matrix4d solution_matrix = dhPose(result.q).matrix();
        std::cout << "EE pose at the solution:\n" << solution_matrix << "\n";
        const double position_error = (solution_matrix.block<3, 1>(0, 3) - target_matrix.block<3, 1>(0, 3)).norm();
        const double angle_error = rotationAngle(target_matrix.block<3, 3>(0, 0), solution_matrix.block<3, 3>(0, 0));
        std::cout << "position error " << position_error << " m, rotation angle error " << angle_error << " rad\n";
        log.add("EE pose at the solution against the target, 4x4 matrices", maxAbsDiff(solution_matrix, target_matrix));
        log.add("position error in m", position_error);
        log.add("rotation angle error in rad", angle_error);
        log.add("getEEMotor at the solution against the DH pose", maxAbsDiff(robot.getEEMotor(result.q).toTransformationMatrix(), solution_matrix));
        log.add("solution within the joint limits (violation)", limitViolation(robot, result.q));
    }
    catch (const std::exception &error)
    {
        std::cout << "error: " << error.what() << "\n";
        log.max_error = std::numeric_limits<double>::infinity();
    }
    catch (...)
    {
        std::cout << "error: unknown exception\n";
        log.max_error = std::numeric_limits<double>::infinity();
    }

    const double max_error = std::isnan(log.max_error) ? std::numeric_limits<double>::infinity() : log.max_error;
    std::cout << "check inverse_kinematics: max error " << max_error << std::endl;
    return max_error < 1e-6 ? 0 : 1;
}
