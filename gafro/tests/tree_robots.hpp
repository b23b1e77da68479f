// A 9-joint chain inside a tree, built from a real arm: franka_description's Panda (with its hand) on a lift and
// a turning torso that also carries a panning head, the shape of a mobile manipulator's torso and arm (PR2: 8
// joints, TALOS: 9). Shared by the tests and the inverse-kinematics benchmark.
#pragma once

#include <gafro/robot.hpp>
#include <numbers>

namespace gafro_test
{
    /// The Panda of `panda_urdf_system` mounted on a prismatic lift (0 to 0.5 m) and a torso turning about z
    /// (+-2.8 rad), with a head joint off the chain; the chain to `panda_hand_tcp_joint` has 9 joints.
    inline gafro::System<double> liftTorsoPanda(const gafro::System<double> &panda)
    {
        using namespace gafro;
        System<double> robot("lift_torso_panda");
        for (const char *name : { "base", "lift", "torso", "head" })
        {
            Link<double> link(name);
            link.setInertia(Inertia<double>(5.0, Eigen::Vector3d(0, 0, 0.1), Eigen::Vector3d(0.1, 0.1, 0.05).asDiagonal()));
            robot.addLink(link);
        }
        PrismaticJoint<double> lift("lift_joint");
        lift.setParentLink("base");
        lift.setChildLink("lift");
        lift.setFrame(Motor<double>(Translator<double>(Eigen::Vector3d(0, 0, 0.4))));
        lift.setAxis(Eigen::Vector3d::UnitZ());
        lift.setLimits({ 0.0, 0.5, 0.2, 500.0 });
        robot.addJoint(lift);
        RevoluteJoint<double> torso("torso_joint");
        torso.setParentLink("lift");
        torso.setChildLink("torso");
        torso.setFrame(Motor<double>(Translator<double>(Eigen::Vector3d(0, 0, 0.2))));
        torso.setAxis(Eigen::Vector3d::UnitZ());
        torso.setLimits({ -2.8, 2.8, 1.0, 100.0 });
        robot.addJoint(torso);
        RevoluteJoint<double> head("head_joint");
        head.setParentLink("torso");
        head.setChildLink("head");
        head.setFrame(Motor<double>(Translator<double>(Eigen::Vector3d(0, 0, 0.5))));
        head.setAxis(Eigen::Vector3d::UnitZ());
        head.setLimits({ -1.5, 1.5, 1.0, 10.0 });
        robot.addJoint(head);
        for (const Link<double> &link : panda.getLinks())
        {
            robot.addLink(link);
        }
        for (const Joint<double> &joint : panda.getJoints())
        {
            robot.addJoint(joint);
        }
        FixedJoint<double> mount("arm_mount_joint");
        mount.setParentLink("torso");
        mount.setChildLink(panda.getRootLink());
        // The arm sideways at shoulder height, turned as a torso's arm is.
        mount.setFrame(Motor<double>(Translator<double>(Eigen::Vector3d(0.1, 0.2, 0.3)), Rotor<double>::fromAxisAngle(Eigen::Vector3d::UnitX(), -0.5 * std::numbers::pi)));
        robot.addJoint(mount);
        robot.finalize();
        return robot;
    }
}  // namespace gafro_test
