// Tutorial 10: kinematics and dynamics of the Franka Emika Panda.
//
// FrankaEmikaRobot<T> is the Manipulator<T, 7> of gafro/robots/panda.yaml, with the end effector at the
// tool centre point (panda_hand_tcp_joint, 0.1034 m beyond the hand). Besides the kinematics of tutorials
// 8 and 9 a Manipulator has the rigid-body dynamics of its links:
//   getMassMatrix(q)                              M(q), by the composite-rigid-body algorithm
//   computeJointTorques(q, dq, ddq, g, &wrench)   inverse dynamics (recursive Newton-Euler):
//                                                 tau = M(q) ddq + c(q, dq) + g(q) - J^T F
//   computeJointAccelerations(q, dq, tau, g, &w)  forward dynamics (articulated-body algorithm)
// The optional wrench F is applied by the environment to the end effector, in the end-effector frame about
// its origin.
#include "example_support.hpp"

#include <gafro/robot.hpp>

#include <Eigen/Eigenvalues>
#include <iostream>

using namespace gafro;
using examples::str;

int main()
{
    using Robot = FrankaEmikaRobot<double>;
    using Vector7 = Robot::Vector;
    const Robot robot;
    const Eigen::Vector3d gravity(0.0, 0.0, -9.81);
    const Vector7 zero = Vector7::Zero();

    // The "ready" configuration of the Panda, a named configuration of its robot file (from franka_ros).
    const Vector7 q = robot.getNamedConfiguration("ready");
    std::cout << "q = " << str(q) << "\n";

    // Kinematics: the tool centre point, pointing down, and the Jacobian of its twist.
    std::cout << "tool centre point pose:\n" << str(robot.getEEMotor(q).toTransformationMatrix()) << "\n";
    std::cout << "geometric Jacobian (world), rows e12, e13, e23, e1i, e2i, e3i:\n" << str(robot.getEEGeometricJacobian(q)) << "\n";

    // The mass matrix: symmetric and positive definite.
    const Robot::Matrix M = robot.getMassMatrix(q);
    std::cout << "\nmass matrix M(q):\n" << str(M) << "\n";
    std::cout << "its eigenvalues: " << str(Eigen::SelfAdjointEigenSolver<Robot::Matrix>(M).eigenvalues()) << "\n";

    // Gravity: the torques that hold the arm still, g(q) = ID(q, 0, 0).
    const Vector7 g = robot.computeJointTorques(q, zero, zero, gravity);
    std::cout << "\ngravity torques g(q): " << str(g) << " Nm\n";

    // Inverse dynamics of a motion, and forward dynamics back: FD(q, dq, ID(q, dq, ddq)) = ddq.
    const Vector7 dq = (Vector7() << 0.3, -0.5, 0.4, 0.6, -0.7, 0.2, 0.9).finished();
    const Vector7 ddq = (Vector7() << 1.0, -0.8, 0.5, 1.2, -1.5, 0.7, -0.4).finished();
    const Vector7 tau = robot.computeJointTorques(q, dq, ddq, gravity);
    std::cout << "\ndq  = " << str(dq) << "\nddq = " << str(ddq) << "\n";
    std::cout << "tau = ID(q, dq, ddq) = " << str(tau) << "\n";
    std::cout << "FD(q, dq, tau) = " << str(robot.computeJointAccelerations(q, dq, tau, gravity)) << "\n";
    // The Coriolis and centrifugal torques: ID with zero acceleration, less gravity.
    std::cout << "c(q, dq) = " << str(Vector7(robot.computeJointTorques(q, dq, zero, gravity) - g)) << "\n";

    // A wrench on the tool centre point (force and torque in its frame): the torques it costs, -J^T F.
    const Wrench<double> wrench(Eigen::Vector3d(0.5, 1.0, -0.3), Eigen::Vector3d(5.0, -3.0, -20.0));
    const Vector7 holding = robot.computeJointTorques(q, zero, zero, gravity, &wrench);
    std::cout << "\ntorques of the wrench: " << str(Vector7(holding - g)) << "\n";
    // The holding torques keep the arm still against gravity and the wrench.
    std::cout << "FD(q, 0, holding torques, with the wrench) = " << str(robot.computeJointAccelerations(q, zero, holding, gravity, &wrench)) << "\n";
    return 0;
}
