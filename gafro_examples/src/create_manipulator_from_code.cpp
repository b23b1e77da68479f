// Tutorial 8: a Manipulator from a System built in code.
//
// A Manipulator<T, N> is a System whose N moving joints form one chain from the root link to an end-effector
// joint; joint vectors and matrices become fixed-size Eigen types. Its kinematics:
//   getEEMotor(q)                       the pose of the end-effector frame (the child link of that joint)
//   getJacobian(q, frame)               6 x N, column i the twist of the end effector for a unit speed of
//                                       joint i, rows (e12, e13, e23, e1i, e2i, e3i) as in Motor::Generator:
//                                       angular velocity w as (wz, -wy, wx), then a linear velocity v.
//     ReferenceFrame::world             (getEEGeometricJacobian) screws at the base origin: v is the velocity
//                                       of the point of the moving body that is at the base origin
//     ReferenceFrame::local             (getEEFrameJacobian) the same seen from the end-effector frame
//     ReferenceFrame::local_world_aligned  v of the end-effector origin, both in base axes
// ScrewLayout<T>::angular(column) and ::linear(column) read w and v out of a column.
#include "example_support.hpp"

#include <gafro/robot.hpp>

#include <iostream>
#include <numbers>

using namespace gafro;
using examples::str;

namespace
{
    /// The planar arm of tutorial 6: two rods (0.5 m and 0.4 m long) turning about z, and a tool at the tip.
    System<double> makeArm()
    {
        System<double> arm("planar_arm");
        arm.addLink(Link<double>("base"));
        const double length[2] = { 0.5, 0.4 }, mass[2] = { 2.0, 1.5 };
        const char *links[3] = { "base", "upper_arm", "forearm" }, *joints[2] = { "shoulder", "elbow" };
        for (int k = 0; k < 2; ++k)
        {
            Link<double> link(links[k + 1]);
            const double transverse = mass[k] * (3.0 * 0.02 * 0.02 + length[k] * length[k]) / 12.0;
            link.setInertia(Inertia<double>(mass[k], Eigen::Vector3d(0.5 * length[k], 0.0, 0.0),
                                            Eigen::Vector3d(0.5 * mass[k] * 0.02 * 0.02, transverse, transverse).asDiagonal().toDenseMatrix()));
            arm.addLink(link);
            RevoluteJoint<double> joint(joints[k]);
            joint.setParentLink(links[k]);
            joint.setChildLink(links[k + 1]);
            joint.setFrame(Motor<double>(Translator<double>(k == 0 ? Eigen::Vector3d(0.0, 0.0, 0.1) : Eigen::Vector3d(length[0], 0.0, 0.0))));
            joint.setAxis(Eigen::Vector3d::UnitZ());
            joint.setLimits({ .lower = -2.8, .upper = 2.8, .velocity = 2.0, .effort = 50.0 });
            arm.addJoint(joint);
        }
        arm.addLink(Link<double>("tool"));
        FixedJoint<double> tool_joint("tool_joint");
        tool_joint.setParentLink("forearm");
        tool_joint.setChildLink("tool");
        tool_joint.setFrame(Motor<double>(Translator<double>(Eigen::Vector3d(length[1], 0.0, 0.0)),
                                          Rotor<double>::fromAxisAngle(Eigen::Vector3d::UnitY(), 0.5 * std::numbers::pi)));
        arm.addJoint(tool_joint);
        arm.finalize();
        return arm;
    }
}  // namespace

int main()
{
    using Arm = Manipulator<double, 2>;
    // The chain from the base to tool_joint; N must be its number of moving joints (std::invalid_argument otherwise).
    const Arm arm(makeArm(), "tool_joint");
    std::cout << "end-effector joint: " << arm.getEEJoint() << ", limits " << str(arm.getJointLimitsMin()) << " to " << str(arm.getJointLimitsMax()) << "\n";

    // The elbow bent by 90 degrees: the tool at (0.5, 0.4, 0.1), its z axis along +y.
    const Arm::Vector q(0.0, 0.5 * std::numbers::pi);
    const Motor<double> ee = arm.getEEMotor(q);
    std::cout << "q = " << str(q) << ": end effector at " << str(ee.getTranslation()) << ", tool z axis "
              << str(Eigen::Vector3d(ee.getRotor().toRotationMatrix().col(2))) << "\n";

    // The Jacobians. In the world frame a joint about z through p has w = z and v = -z x p.
    std::cout << "\ngetJacobian(q, world), rows e12, e13, e23, e1i, e2i, e3i:\n" << str(arm.getJacobian(q, ReferenceFrame::world)) << "\n";
    std::cout << "getJacobian(q, local):\n" << str(arm.getJacobian(q, ReferenceFrame::local)) << "\n";
    // World aligned: the velocity of the tool origin, z x (p_tool - p_joint), for each joint.
    const Arm::GeometricJacobian aligned = arm.getJacobian(q, ReferenceFrame::local_world_aligned);
    for (int i = 0; i < 2; ++i)
    {
        std::cout << "joint " << i + 1 << " (world aligned): w = " << str(ScrewLayout<double>::angular(aligned.col(i))) << ", v = "
                  << str(ScrewLayout<double>::linear(aligned.col(i))) << "\n";
    }

    // The dynamics of the rods: the mass matrix M(q), and the torques that hold the arm against gravity when
    // it is mounted on a wall (gravity along -y, in the plane of motion).
    std::cout << "\nmass matrix M(q):\n" << str(arm.getMassMatrix(q)) << "\n";
    const Arm::Vector zero = Arm::Vector::Zero();
    std::cout << "gravity torques, gravity along -y: " << str(arm.computeJointTorques(q, zero, zero, Eigen::Vector3d(0.0, -9.81, 0.0))) << "\n";
    // With the default gravity (0, 0, -9.81), along the joint axes, the joints carry no load.
    std::cout << "gravity torques, gravity along -z: " << str(arm.computeJointTorques(q, zero, zero)) << "\n";
    return 0;
}
