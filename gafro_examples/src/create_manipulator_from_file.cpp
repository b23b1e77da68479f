// Tutorial 9: a Manipulator from a robot file, the UR5.
//
// Any finalized System whose moving joints form one chain becomes a Manipulator<T, N> once its end-effector
// joint is named: here the UR5 of gafro/robots/ur5.yaml, with the end effector at wrist_3_joint (the
// end-effector frame is its child link, wrist_3_link). gafro also ships this robot as UR5<T>.
// Orocos KDL and Pinocchio write the world-aligned Jacobian with the rows (v, w): the velocity of the
// end-effector origin, then the angular velocity, both in base axes. ScrewLayout<T>::toLinearAngular turns
// gafro's twist rows (e12, e13, e23, e1i, e2i, e3i) into that order.
#include "example_support.hpp"

#include <gafro/robot.hpp>

#include <Eigen/SVD>
#include <iostream>
#include <string>

using namespace gafro;
using examples::str;

int main()
{
    using Robot = Manipulator<double, 6>;
    const Robot robot(loadSystem<double>(robotDirectory() + "/ur5.yaml"), "wrist_3_joint");
    std::cout << "UR5: root link " << robot.getRootLink() << ", end-effector joint " << robot.getEEJoint() << "\njoints:";
    for (const std::string &name : robot.getJointNames())
    {
        std::cout << " " << name;
    }
    std::cout << "\nlimits: " << str(robot.getJointLimitsMin()) << " to " << str(robot.getJointLimitsMax()) << "\n";

    // The end-effector pose at a working configuration.
    const Robot::Vector q = (Robot::Vector() << 0.3, -1.2, 1.5, -1.9, -1.57, 0.4).finished();
    const Motor<double> ee = robot.getEEMotor(q);
    std::cout << "\nq = " << str(q) << "\n";
    std::cout << "end-effector pose:\n" << str(ee.toTransformationMatrix()) << "\n";

    // The world-aligned Jacobian in KDL's row order (v; w).
    const Eigen::Matrix<double, 6, 6> J = ScrewLayout<double>::toLinearAngular(robot.getJacobian(q, ReferenceFrame::local_world_aligned));
    std::cout << "world-aligned Jacobian, rows vx, vy, vz, wx, wy, wz:\n" << str(J) << "\n";
    // Its singular values tell how well the arm can move in every direction here (a zero one: a singularity).
    std::cout << "singular values: " << str(Eigen::JacobiSVD<Eigen::Matrix<double, 6, 6>>(J).singularValues()) << "\n";

    // The velocity of the end-effector origin for a joint velocity: the linear rows times dq.
    const Robot::Vector dq = (Robot::Vector() << 0.2, -0.1, 0.3, 0.5, -0.4, 0.6).finished();
    std::cout << "end-effector velocity for dq = " << str(dq) << ": " << str(Eigen::Vector3d(J.topRows<3>() * dq)) << " m/s\n";

    // At the zero configuration the arm is stretched out and loses a direction.
    std::cout << "\nsingular values at q = 0: "
              << str(Eigen::JacobiSVD<Eigen::Matrix<double, 6, 6>>(robot.getJacobian(Robot::Vector::Zero(), ReferenceFrame::world)).singularValues())
              << "\n";
    return 0;
}
