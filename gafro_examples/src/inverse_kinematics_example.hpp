// What the tutorials inverse_kinematics_<tool>_<target>.cpp share: everything but their Task (the tool,
// the target and the Euclidean incidence check). The program checks the cost (zero at the reference
// configuration, its Jacobian against central differences at the start), solves from the "ready"
// configuration, and verifies the solution independently of gafro: the tool moved by the pose of the
// Panda's Denavit-Hartenberg chain (Eigen only) lies on the target, and the solution lies within the
// joint limits.
#pragma once

#include "example_support.hpp"

#include <gafro/robot.hpp>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <exception>
#include <iostream>
#include <limits>
#include <numbers>
#include <string>

using namespace gafro;
using examples::ErrorLog;
using examples::maxAbsDiff;
#include <type_traits>

namespace
{
    using Robot = FrankaEmikaRobot<double>;
    using Vector7 = Robot::Vector;

    using examples::dhPose;

    /// How far q lies outside the joint limits (0 when within).
    double limitViolation(const Robot &robot, const Vector7 &q)
    {
        return std::max({ 0.0, (robot.getJointLimitsMin() - q).maxCoeff(), (q - robot.getJointLimitsMax()).maxCoeff() });
    }

    /// The distance of the point x from the line through a with the unit direction d (not every task uses it).
    [[maybe_unused]] double distanceFromLine(const Eigen::Vector3d &x, const Eigen::Vector3d &a, const Eigen::Vector3d &d)
    {
        const Eigen::Vector3d offset = x - a;
        return (offset - d * d.dot(offset)).norm();
    }

    std::string str(const Eigen::Vector3d &v)
    {
        // (rounding-level values, such as -1e-17, print as 0)
        const auto clean = [](double x) { return std::abs(x) < 5e-7 ? 0.0 : x; };
        return "(" + std::to_string(clean(v.x())) + ", " + std::to_string(clean(v.y())) + ", " + std::to_string(clean(v.z())) + ")";
    }
}  // namespace

template <class Task>
int runInverseKinematicsExample(const std::string &name)
{
    ErrorLog log;
    try
    {
        const Robot robot;
        const double pi = std::numbers::pi;

        // The tool and a reachable target, built from the tool moved by the pose of a random configuration.
        const Vector7 q_reference = robot.getRandomConfiguration(std::uint64_t(7));
        const Task task(robot, q_reference);
        std::cout << "=== Tool and target ===\n";
        std::cout << "reference configuration (seed 7): " << q_reference.transpose() << "\n";
        task.print();
        task.checkTarget(log);
        log.add("the target is reachable: incidence error at the reference configuration", task.incidenceError(dhPose(q_reference)));

        // The cost, at the reference configuration and at the start.
        using Cost = SingleManipulatorTarget<double, 7, std::remove_cvref_t<decltype(task.tool)>, std::remove_cvref_t<decltype(task.target)>>;
        const Cost cost(robot, task.tool, task.target);
        const Vector7 q0 = (Vector7() << 0.0, -0.25 * pi, 0.0, -0.75 * pi, 0.0, 0.5 * pi, 0.25 * pi).finished();
        std::cout << "\n=== The cost (residual size " << Cost::residual_size << ") at the start q0 = " << q0.transpose() << " ===\n";
        std::cout << "residual: " << cost.getError(q0).transpose() << "\n";
        std::cout << "value 0.5 |r|^2: " << cost.getValue(q0) << "\n";
        std::cout << "incidence error at the start, " << task.incidence_label << ": " << task.incidenceError(dhPose(q0)) << "\n";
        log.add("cost residual at the reference configuration is zero", cost.getError(q_reference).norm());
        const double step = 1e-6;
        typename Cost::Jacobian jacobian_fd;
        for (int i = 0; i < 7; ++i)
        {
            Vector7 dq = Vector7::Zero();
            dq(i) = step;
            jacobian_fd.col(i) = (cost.getError(q0 + dq) - cost.getError(q0 - dq)) / (2.0 * step);
        }
        log.add("Jacobian at the start against central differences of getError", maxAbsDiff(cost.getJacobian(q0), jacobian_fd));

        // Solve.
        const InverseKinematicsResult<double, 7> result = solveInverseKinematics(robot, cost, q0);  // the default options
        std::cout << "\n=== Gauss-Newton / Levenberg-Marquardt ===\n";
        std::cout << "status: " << toString(result.status) << "\n";
        std::cout << "iterations: " << result.iterations << " (restarts used: " << result.restarts << ")\n";
        std::cout << "final residual |r|: " << result.residual << "\n";
        std::cout << "solution q: " << result.q.transpose() << "\n";
        log.add("status is converged (inf otherwise)", result.converged() ? 0.0 : std::numeric_limits<double>::infinity());
        log.add("reported residual against |r| recomputed at the solution", std::abs(result.residual - cost.getError(result.q).norm()));

        // Independent checks of the solution, with Eigen and the DH chain.
        const Eigen::Isometry3d solution_pose = dhPose(result.q);
        log.add("getEEMotor at the solution against the DH pose", maxAbsDiff(robot.getEEMotor(result.q).toTransformationMatrix(), solution_pose.matrix()));
        log.add("solution within the joint limits (violation)", limitViolation(robot, result.q));
        log.add("final incidence error: " + task.incidence_label, task.incidenceError(solution_pose, true));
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
    std::cout << "check " << name << ": max error " << max_error << std::endl;
    return max_error < 1e-6 ? 0 : 1;
}
