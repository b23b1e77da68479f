// Tutorial 10: kinematics and dynamics of the Franka Emika Panda.
//
// FrankaEmikaRobot<T> is the Manipulator<T, 7> of gafro/robots/panda.yaml with its end effector at the
// tool centre point (joint panda_hand_tcp_joint, 0.1034 m beyond the hand). Besides the kinematics of
// tutorials 8 and 9 a Manipulator has the rigid-body dynamics of its links:
//   getMassMatrix(q)                               M(q), composite-rigid-body algorithm (CRBA)
//   computeJointTorques(q, dq, ddq, g, &wrench)    inverse dynamics, recursive Newton-Euler (RNEA):
//                                                  tau = M(q) ddq + c(q, dq) + g(q) - J^T F
//   computeJointAccelerations(q, dq, tau, g, &w)   forward dynamics, articulated-body algorithm (ABA)
// where the optional wrench F is applied by the environment to the end effector, given in the
// end-effector frame about its origin.
//
// The program checks each result against something computed differently:
//   - the EE pose against the Panda's published (modified) Denavit-Hartenberg parameters,
//   - the Jacobians against central finite differences of the EE pose,
//   - M(q): symmetric, positive definite (Eigen LLT), and 0.5 dq^T M dq against the kinetic energy of the
//     links, sum 0.5 (m |v_c|^2 + w^T I w), with link velocities from finite differences of their poses,
//   - g(q) against the gradient of the potential energy -sum m g . c(q) (finite differences),
//   - c(q, dq) against the Christoffel form  Mdot dq - 0.5 d(dq^T M dq)/dq  from finite differences of M,
//   - the identities FD(q, dq, ID(q, dq, ddq)) = ddq and M ddq + ID(q, dq, 0) = ID(q, dq, ddq), and ABA
//     against M^-1 (tau - ID(q, dq, 0)) solved by Eigen,
//   - the torques of an end-effector wrench against -J^T F by virtual work.

#include "example_support.hpp"

#include <gafro/robot.hpp>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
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
    using Robot = FrankaEmikaRobot<double>;
    using JointVector = Robot::Vector;
    using JointMatrix = Robot::Matrix;

    using examples::dhPose;

    /// The angular velocity w with R(t + dt) R(t - dt)^T = exp(2 dt [w]x).
    Eigen::Vector3d angularVelocity(const Eigen::Matrix3d &plus, const Eigen::Matrix3d &minus, double dt)
    {
        const Eigen::AngleAxisd rotation(Eigen::Matrix3d(plus * minus.transpose()));
        return rotation.angle() * rotation.axis() / (2.0 * dt);
    }

    /// Central differences of the EE pose along each joint: the world-aligned Jacobian [v; w].
    Eigen::Matrix<double, 6, 7> finiteDifferenceWorldAligned(const Robot &robot, const JointVector &q, double h)
    {
        Eigen::Matrix<double, 6, 7> j;
        for (int i = 0; i < 7; ++i)
        {
            const Eigen::Isometry3d plus = robot.getEEMotor(q + h * JointVector::Unit(i)).toIsometry();
            const Eigen::Isometry3d minus = robot.getEEMotor(q - h * JointVector::Unit(i)).toIsometry();
            j.col(i) << (plus.translation() - minus.translation()) / (2.0 * h), angularVelocity(plus.linear(), minus.linear(), h);
        }
        return j;
    }

    /// Kinetic energy of all links moving with dq at q, from finite differences of the link poses.
    double kineticEnergy(const Robot &robot, const JointVector &q, const JointVector &dq, double dt)
    {
        double energy = 0.0;
        const System<double>::Vector q_plus = q + dt * dq, q_minus = q - dt * dq;
        for (const Link<double> &link : robot.getLinks())
        {
            const Inertia<double> &inertia = link.getInertia();
            if (inertia.mass() <= 0.0)
            {
                continue;
            }
            const Eigen::Isometry3d pose = robot.computeLinkMotor(link.getName(), q).toIsometry();
            const Eigen::Isometry3d plus = robot.computeLinkMotor(link.getName(), q_plus).toIsometry();
            const Eigen::Isometry3d minus = robot.computeLinkMotor(link.getName(), q_minus).toIsometry();
            const Eigen::Vector3d v = (plus * inertia.centerOfMass() - minus * inertia.centerOfMass()) / (2.0 * dt);
            const Eigen::Vector3d w = angularVelocity(plus.linear(), minus.linear(), dt);
            const Eigen::Matrix3d tensor = pose.linear() * inertia.tensorAboutCenterOfMass() * pose.linear().transpose();
            energy += 0.5 * inertia.mass() * v.squaredNorm() + 0.5 * w.dot(tensor * w);
        }
        return energy;
    }

    /// Potential energy -sum m g . c of the links.
    double potentialEnergy(const Robot &robot, const JointVector &q, const Eigen::Vector3d &gravity)
    {
        double energy = 0.0;
        for (const Link<double> &link : robot.getLinks())
        {
            const Inertia<double> &inertia = link.getInertia();
            const Eigen::Vector3d c = robot.computeLinkMotor(link.getName(), System<double>::Vector(q)).toIsometry() * inertia.centerOfMass();
            energy -= inertia.mass() * gravity.dot(c);
        }
        return energy;
    }

    /// Coriolis and centrifugal torques from the mass matrix alone (Lagrange):
    /// c = Mdot dq - 0.5 d(dq^T M dq)/dq, both derivatives by central differences of M.
    JointVector christoffelTorques(const Robot &robot, const JointVector &q, const JointVector &dq, double h)
    {
        const JointMatrix m_dot = (robot.getMassMatrix(q + h * dq) - robot.getMassMatrix(q - h * dq)) / (2.0 * h);
        JointVector gradient;
        for (int i = 0; i < 7; ++i)
        {
            const JointVector e = h * JointVector::Unit(i);
            gradient(i) = (dq.dot(robot.getMassMatrix(q + e) * dq) - dq.dot(robot.getMassMatrix(q - e) * dq)) / (2.0 * h);
        }
        return m_dot * dq - 0.5 * gradient;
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

    /// Largest absolute entry, at least 1: the scale for relative comparisons of torques.
    double scaleOf(const JointVector &v)
    {
        return std::max(1.0, v.cwiseAbs().maxCoeff());
    }
}  // namespace

int main()
{
    ErrorLog log;
    try
    {
        std::cout << "=== The Franka Emika Panda ===\n";
        const Robot robot;
        std::cout << "end-effector joint: " << robot.getEEJoint() << ", degrees of freedom: " << robot.getDoF() << "\n";
        double total_mass = 0.0;
        for (const Link<double> &link : robot.getLinks())
        {
            total_mass += link.getInertia().mass();
        }
        std::cout << "links: " << robot.getLinks().size() << ", total mass " << total_mass << " kg\n";

        const double pi = std::numbers::pi;
        const Eigen::Vector3d gravity(0.0, 0.0, -9.81);
        const std::vector<std::pair<std::string, JointVector>> configurations{
            { "ready", (JointVector() << 0.0, -0.25 * pi, 0.0, -0.75 * pi, 0.0, 0.5 * pi, 0.25 * pi).finished() },
            { "random (seed 5)", robot.getRandomConfiguration(std::uint64_t(5)) },
            { "random (seed 11)", robot.getRandomConfiguration(std::uint64_t(11)) },
        };
        const JointVector dq = (JointVector() << 0.3, -0.5, 0.4, 0.6, -0.7, 0.2, 0.9).finished();
        const JointVector ddq = (JointVector() << 1.0, -0.8, 0.5, 1.2, -1.5, 0.7, -0.4).finished();

        for (const auto &[name, q] : configurations)
        {
            std::cout << "\n=== " << name << ": q = " << q.transpose() << " ===\n";

            std::cout << "--- kinematics ---\n";
            const Motor<double> ee = robot.getEEMotor(q);
            const Eigen::Isometry3d dh = dhPose(q);
            std::cout << "EE motor: " << ee << "\n";
            std::cout << "EE position " << str(ee.getTranslation()) << ", DH " << str(dh.translation()) << "\n";
            log.add("EE pose against the modified DH parameters", maxAbsDiff(ee.toTransformationMatrix(), dh.matrix()));

            const double h = 1e-6;
            const Eigen::Matrix<double, 6, 7> J_world = robot.getEEWorldAlignedJacobian(q);
            const Eigen::Matrix<double, 6, 7> J_world_fd = finiteDifferenceWorldAligned(robot, q, h);
            std::cout << "world-aligned Jacobian [v; w]:\n" << cleaned(J_world) << "\n";
            log.add("world-aligned Jacobian against finite differences of the EE pose", maxAbsDiff(J_world, J_world_fd));
            // The spatial and body Jacobians against the logarithms of small motions, the analytic one against
            // the derivative of the motor coefficients.
            Robot::GeometricJacobian spatial_fd, body_fd;
            Robot::AnalyticJacobian analytic_fd;
            const Motor<double> ee_reverse(ee.reverse());
            for (int i = 0; i < 7; ++i)
            {
                const Motor<double> plus = robot.getEEMotor(q + h * JointVector::Unit(i)), minus = robot.getEEMotor(q - h * JointVector::Unit(i));
                spatial_fd.col(i) = (Motor<double>(plus * ee_reverse).log().vector() - Motor<double>(minus * ee_reverse).log().vector()) / (2.0 * h);
                body_fd.col(i) = (Motor<double>(ee_reverse * plus).log().vector() - Motor<double>(ee_reverse * minus).log().vector()) / (2.0 * h);
                analytic_fd.col(i) = (plus.vector() - minus.vector()) / (2.0 * h);
            }
            log.add("geometric Jacobian against log(M(q + h e_i) ~M(q)) / h", maxAbsDiff(robot.getEEGeometricJacobian(q), spatial_fd));
            log.add("frame Jacobian against log(~M(q) M(q + h e_i)) / h", maxAbsDiff(robot.getEEFrameJacobian(q), body_fd));
            log.add("analytic Jacobian against d(motor coefficients) / dq", maxAbsDiff(robot.getEEAnalyticJacobian(q), analytic_fd));

            std::cout << "--- mass matrix ---\n";
            const JointMatrix M = robot.getMassMatrix(q);
            std::cout << "M(q):\n" << M << "\n";
            const Eigen::LLT<JointMatrix> llt(M);
            const Eigen::Matrix<double, 7, 1> eigenvalues = Eigen::SelfAdjointEigenSolver<JointMatrix>(M).eigenvalues();
            std::cout << "eigenvalues of M: " << eigenvalues.transpose() << "\n";
            log.add("M is symmetric", maxAbsDiff(M, JointMatrix(M.transpose())));
            log.add("M is positive definite: Eigen LLT succeeds (0: yes)",
                    llt.info() == Eigen::Success && eigenvalues.minCoeff() > 0.0 ? 0.0 : std::numeric_limits<double>::infinity());
            const double kinetic = 0.5 * dq.dot(M * dq);
            const double kinetic_links = kineticEnergy(robot, q, dq, 1e-6);
            std::cout << "kinetic energy 0.5 dq^T M dq = " << kinetic << " J, sum over the links " << kinetic_links << " J\n";
            log.add("0.5 dq^T M dq against the kinetic energy of the links", std::abs(kinetic - kinetic_links));

            std::cout << "--- gravity ---\n";
            const JointVector g = robot.computeJointTorques(q, JointVector::Zero(), JointVector::Zero(), gravity);
            std::cout << "gravity torques g(q) = ID(q, 0, 0): " << g.transpose() << "\n";
            JointVector g_fd;
            const double hg = 1e-5;
            for (int i = 0; i < 7; ++i)
            {
                g_fd(i) = (potentialEnergy(robot, q + hg * JointVector::Unit(i), gravity) - potentialEnergy(robot, q - hg * JointVector::Unit(i), gravity)) /
                          (2.0 * hg);
            }
            log.add("g(q) against the gradient of the potential energy", maxAbsDiff(g, g_fd));
            log.add("no gravity: ID(q, 0, 0) = 0", robot.computeJointTorques(q, JointVector::Zero(), JointVector::Zero(), Eigen::Vector3d::Zero()).cwiseAbs().maxCoeff());

            std::cout << "--- inverse and forward dynamics ---\n";
            const JointVector tau = robot.computeJointTorques(q, dq, ddq, gravity);
            const JointVector bias = robot.computeJointTorques(q, dq, JointVector::Zero(), gravity);  // c(q, dq) + g(q)
            std::cout << "dq   = " << dq.transpose() << "\n";
            std::cout << "ddq  = " << ddq.transpose() << "\n";
            std::cout << "tau = ID(q, dq, ddq) = " << tau.transpose() << "\n";
            log.add("M ddq + ID(q, dq, 0) = ID(q, dq, ddq) (relative)", maxAbsDiff(JointVector(M * ddq + bias), tau) / scaleOf(tau));
            const JointVector coriolis = bias - g;
            std::cout << "Coriolis and centrifugal torques c(q, dq): " << coriolis.transpose() << "\n";
            log.add("c(q, dq) against Mdot dq - 0.5 d(dq^T M dq)/dq", maxAbsDiff(coriolis, christoffelTorques(robot, q, dq, 1e-5)));
            const JointVector ddq_back = robot.computeJointAccelerations(q, dq, tau, gravity);
            std::cout << "FD(q, dq, tau) = " << ddq_back.transpose() << "\n";
            log.add("FD(q, dq, ID(q, dq, ddq)) = ddq", maxAbsDiff(ddq_back, ddq));
            // A torque that is not the inverse dynamics of anything chosen: ABA against Eigen's solve.
            const JointVector tau_other = (JointVector() << 5.0, -20.0, 3.0, 10.0, -1.0, 2.0, 0.5).finished();
            const JointVector ddq_aba = robot.computeJointAccelerations(q, dq, tau_other, gravity);
            const JointVector ddq_solve = llt.solve(tau_other - bias);
            std::cout << "FD for tau = " << tau_other.transpose() << ": " << ddq_aba.transpose() << "\n";
            log.add("ABA against M^-1 (tau - ID(q, dq, 0)) by Eigen LLT (relative)", maxAbsDiff(ddq_aba, ddq_solve) / scaleOf(ddq_solve));

            std::cout << "--- an end-effector wrench ---\n";
            // The environment pushes on the tool centre point with a force and a torque given in the EE frame.
            const Eigen::Vector3d force(5.0, -3.0, -20.0), torque(0.5, 1.0, -0.3);
            const Wrench<double> wrench(torque, force);
            const JointVector tau_wrench = robot.computeJointTorques(q, JointVector::Zero(), JointVector::Zero(), gravity, &wrench) - g;
            // By virtual work the wrench (in base axes, about the EE origin) costs -J^T F, with J = [v; w] from
            // finite differences.
            const Eigen::Matrix3d rotation = ee.getRotor().toRotationMatrix();
            const Eigen::Matrix<double, 6, 1> wrench_world = (Eigen::Matrix<double, 6, 1>() << rotation * force, rotation * torque).finished();
            const JointVector tau_virtual_work = -J_world_fd.transpose() * wrench_world;
            std::cout << "torques of the wrench: " << tau_wrench.transpose() << "\n";
            std::cout << "-J^T F:                " << tau_virtual_work.transpose() << "\n";
            log.add("wrench torques against -J^T F (finite-difference J)", maxAbsDiff(tau_wrench, tau_virtual_work));
            // To hold the arm still against gravity and the wrench the motors apply g(q) - J^T F; then
            // the forward dynamics give zero acceleration.
            const JointVector holding = robot.computeJointTorques(q, JointVector::Zero(), JointVector::Zero(), gravity, &wrench);
            const JointVector ddq_hold = robot.computeJointAccelerations(q, JointVector::Zero(), holding, gravity, &wrench);
            log.add("FD with the wrench: the holding torques keep the arm still", ddq_hold.cwiseAbs().maxCoeff());
            const JointVector ddq_wrench = robot.computeJointAccelerations(q, dq, tau_other, gravity, &wrench);
            const JointVector ddq_wrench_solve = llt.solve(tau_other - robot.computeJointTorques(q, dq, JointVector::Zero(), gravity, &wrench));
            log.add("ABA with the wrench against M^-1 (tau - ID(q, dq, 0, F)) (relative)",
                    maxAbsDiff(ddq_wrench, ddq_wrench_solve) / scaleOf(ddq_wrench_solve));
        }
    }
    catch (const std::exception &error)
    {
        std::cout << "error: " << error.what() << "\n";
        log.max_error = std::numeric_limits<double>::infinity();
    }

    const double max_error = std::isnan(log.max_error) ? std::numeric_limits<double>::infinity() : log.max_error;
    std::cout << "check franka_emika_kinematics_and_dynamics: max error " << max_error << std::endl;
    return max_error < 1e-6 ? 0 : 1;
}
