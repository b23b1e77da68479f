// Tutorial 6: building a robot System in code.
//
// A System is a tree of rigid links connected by joints, both added by value. A Link has a name and an Inertia
// (mass, centre of mass, inertia tensor about it, in the link frame). A Joint (FixedJoint, RevoluteJoint,
// ContinuousJoint, PrismaticJoint) names its parent and child link and has a frame, the Motor that places it in
// the parent link frame; a revolute joint turns about its axis in that frame: the child link sits at
// frame * Rotor(axis, q). finalize() validates the tree (existing links, one parent joint per link, one root,
// valid inertias, ordered limits) and prepares the kinematics and dynamics, or throws a SystemError naming the problem.
#include "example_support.hpp"

#include <gafro/robot.hpp>

#include <iostream>
#include <numbers>

using namespace gafro;
using examples::str;

namespace
{
    /// A uniform rod of mass m and length l along the x axis of its link frame (radius 2 cm).
    Inertia<double> rod(double m, double l)
    {
        const Eigen::Vector3d moments(0.5 * m * 0.02 * 0.02, m * (3.0 * 0.02 * 0.02 + l * l) / 12.0, m * (3.0 * 0.02 * 0.02 + l * l) / 12.0);
        return Inertia<double>(m, Eigen::Vector3d(0.5 * l, 0.0, 0.0), moments.asDiagonal().toDenseMatrix());
    }

    /// A planar arm: base -> shoulder -> upper_arm (0.5 m) -> elbow -> forearm (0.4 m) -> tool_joint -> tool.
    System<double> makeArm()
    {
        System<double> arm("planar_arm");
        arm.addLink(Link<double>("base"));
        Link<double> upper_arm("upper_arm"), forearm("forearm");
        upper_arm.setInertia(rod(2.0, 0.5));
        forearm.setInertia(rod(1.5, 0.4));
        arm.addLink(upper_arm);
        arm.addLink(forearm);
        // The shoulder turns about z, 0.1 m above the base; the elbow at the tip of the upper arm.
        RevoluteJoint<double> shoulder("shoulder"), elbow("elbow");
        shoulder.setParentLink("base");
        shoulder.setChildLink("upper_arm");
        shoulder.setFrame(Motor<double>(Translator<double>(Eigen::Vector3d(0.0, 0.0, 0.1))));
        elbow.setParentLink("upper_arm");
        elbow.setChildLink("forearm");
        elbow.setFrame(Motor<double>(Translator<double>(Eigen::Vector3d(0.5, 0.0, 0.0))));
        for (RevoluteJoint<double> *joint : { &shoulder, &elbow })
        {
            joint->setAxis(Eigen::Vector3d::UnitZ());
            joint->setLimits({ .lower = -2.8, .upper = 2.8, .velocity = 2.0, .effort = 50.0 });
            arm.addJoint(*joint);
        }
        // The tool at the tip of the forearm, turned so that its z axis points along it. Parent and child can
        // also be named on the system, after the joint was added.
        FixedJoint<double> tool_joint("tool_joint");
        tool_joint.setFrame(Motor<double>(Translator<double>(Eigen::Vector3d(0.4, 0.0, 0.0)),
                                          Rotor<double>::fromAxisAngle(Eigen::Vector3d::UnitY(), 0.5 * std::numbers::pi)));
        arm.addLink(Link<double>("tool"));
        arm.addJoint(tool_joint);
        arm.setJointParent("tool_joint", "forearm");
        arm.setJointChild("tool_joint", "tool");
        return arm;
    }
}  // namespace

int main()
{
    System<double> arm = makeArm();
    arm.finalize();  // before it the system has no kinematics: a call would throw
    std::cout << "root link: " << arm.getRootLink() << ", degrees of freedom: " << arm.getDoF() << "\n";
    // The joints in the order of the tree; the moving ones (getJointNames()) give the order of q.
    for (const Joint<double> &joint : arm.getJoints())
    {
        std::cout << "  joint " << joint.getName() << " (" << toString(joint.getType()) << "): " << joint.getParentLink() << " -> "
                  << joint.getChildLink() << "\n";
    }

    // Link poses at a joint vector, ordered as getJointNames(): the shoulder at 90 degrees, the elbow at -90.
    const System<double>::Vector q = Eigen::Vector2d(0.5 * std::numbers::pi, -0.5 * std::numbers::pi);
    std::cout << "q = " << str(q) << "\n";
    for (const char *link : { "upper_arm", "forearm", "tool" })
    {
        std::cout << "  " << link << " at " << str(arm.computeLinkMotor(link, q).getTranslation()) << "\n";
    }
    // One joint's motion alone: the forearm in the frame of the upper arm, with the elbow at 0.7 rad.
    const Motor<double> elbow = arm.getJoint("elbow").getMotor(0.7);
    std::cout << "elbow motor at 0.7: " << str(elbow) << ", angle " << str(elbow.getRotor().angle()) << ", translation " << str(elbow.getTranslation()) << "\n";
    // finalize() rejects a link that no joint attaches: it would be a second root.
    System<double> unattached = makeArm();
    unattached.addLink(Link<double>("camera"));
    try
    {
        unattached.finalize();
    }
    catch (const SystemError &error)
    {
        std::cout << "\na system with an unattached link: SystemError: " << error.what() << "\n";
    }
    return 0;
}
