// Tutorial 6: building a robot System in code.
//
// A gafro System is a tree of rigid links connected by joints, both added by value:
//   - a Link has a name, an Inertia (mass, centre of mass and inertia tensor in the link frame) and
//     optionally a visual;
//   - a Joint (FixedJoint, RevoluteJoint, ContinuousJoint, PrismaticJoint) names its parent and child
//     link, and has a frame: the Motor that places the joint (and the child link at q = 0) in the parent
//     link frame. A moving joint turns about (or slides along) its unit axis, given in the joint frame,
//     so the child link pose in the parent link frame is  frame * Rotor(axis, q)  for a revolute joint.
// finalize() validates the tree (existing links, one parent joint per link, one root, unit axes, valid
// inertias, ordered limits) and prepares the kinematics and dynamics. Invalid systems are rejected with
// a SystemError that names the element and the problem.
//
// This program builds a planar arm of three revolute joints about z, with a fixed tool joint at the end,
// and compares the link poses it computes with the closed-form forward kinematics of a planar arm:
//   p_k = (sum_{i<k} l_i cos(q_1 + ... + q_i), sum_{i<k} l_i sin(q_1 + ... + q_i), h),
//   R_k = Rz(q_1 + ... + q_k).

#include "example_support.hpp"

#include <gafro/robot.hpp>

#include <Eigen/Geometry>
#include <cmath>
#include <exception>
#include <functional>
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
    constexpr double base_height = 0.1;               // height of the first joint above the base link
    const std::vector<double> lengths{ 0.5, 0.4, 0.3 };  // link lengths l1, l2, l3
    const std::vector<double> masses{ 2.0, 1.5, 1.0 };   // link masses

    /// A uniform rod of length l and mass m along the x axis of its link frame (radius 2 cm).
    Inertia<double> rod(double m, double l)
    {
        const double r = 0.02;
        const double axial = 0.5 * m * r * r;
        const double transverse = m * (3.0 * r * r + l * l) / 12.0;
        return Inertia<double>(m, Eigen::Vector3d(0.5 * l, 0.0, 0.0), Eigen::Vector3d(axial, transverse, transverse).asDiagonal().toDenseMatrix());
    }

    /// The planar arm: base -> joint1 -> link1 -> joint2 -> link2 -> joint3 -> link3 -> tool_joint -> tool.
    /// The joints turn about z; the tool frame sits at the tip of link3 with its z axis along the link.
    System<double> makePlanarArm()
    {
        System<double> system("planar_arm");

        system.addLink(Link<double>("base"));
        for (int k = 0; k < 3; ++k)
        {
            Link<double> link("link" + std::to_string(k + 1));
            link.setInertia(rod(masses[k], lengths[k]));
            system.addLink(link);
        }
        system.addLink(Link<double>("tool"));

        const JointLimits<double> limits{ .lower = -2.8, .upper = 2.8, .velocity = 2.0, .effort = 50.0 };
        for (int k = 0; k < 3; ++k)
        {
            RevoluteJoint<double> joint("joint" + std::to_string(k + 1));
            // Joint 1 sits above the base; joint k + 1 at the tip of link k.
            const Eigen::Vector3d offset = k == 0 ? Eigen::Vector3d(0.0, 0.0, base_height) : Eigen::Vector3d(lengths[k - 1], 0.0, 0.0);
            joint.setFrame(Motor<double>(Translator<double>(offset)));
            joint.setAxis(Eigen::Vector3d::UnitZ());
            joint.setLimits(limits);
            // Parent and child can be set on the joint before adding it ...
            joint.setParentLink(k == 0 ? "base" : "link" + std::to_string(k));
            joint.setChildLink("link" + std::to_string(k + 1));
            system.addJoint(joint);
        }

        // ... or afterwards, by name, on the system.
        FixedJoint<double> tool_joint("tool_joint");
        // Rotate by pi/2 about y (tool z along the link x), then translate to the tip of link3.
        tool_joint.setFrame(Motor<double>(Translator<double>(Eigen::Vector3d(lengths[2], 0.0, 0.0)),
                                          Rotor<double>::fromAxisAngle(Eigen::Vector3d::UnitY(), 0.5 * std::numbers::pi)));
        system.addJoint(tool_joint);
        system.setJointParent("tool_joint", "link3");
        system.setJointChild("tool_joint", "tool");

        return system;
    }

    Eigen::Matrix3d rotationZ(double angle)
    {
        return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    }

    /// Closed-form poses of the link frames of the planar arm: index 0 = base, 1..3 = link1..3, 4 = tool.
    std::vector<Eigen::Isometry3d> closedFormPoses(const Eigen::Vector3d &q)
    {
        std::vector<Eigen::Isometry3d> poses(5, Eigen::Isometry3d::Identity());
        double angle = 0.0, x = 0.0, y = 0.0;
        for (int k = 0; k < 3; ++k)
        {
            if (k > 0)
            {
                x += lengths[k - 1] * std::cos(angle);
                y += lengths[k - 1] * std::sin(angle);
            }
            angle += q(k);
            poses[k + 1].linear() = rotationZ(angle);
            poses[k + 1].translation() = Eigen::Vector3d(x, y, base_height);
        }
        x += lengths[2] * std::cos(angle);
        y += lengths[2] * std::sin(angle);
        // Rz(a) Ry(pi/2): the tool x axis points down (-z), its z axis along the last link.
        const double c = std::cos(angle), s = std::sin(angle);
        poses[4].linear() << 0.0, -s, c, 0.0, c, s, -1.0, 0.0, 0.0;
        poses[4].translation() = Eigen::Vector3d(x, y, base_height);
        return poses;
    }

    std::string str(const Eigen::Vector3d &v)
    {
        // (rounding-level values, such as -1e-17, print as 0)
        const auto clean = [](double x) { return std::abs(x) < 5e-7 ? 0.0 : x; };
        return "(" + std::to_string(clean(v.x())) + ", " + std::to_string(clean(v.y())) + ", " + std::to_string(clean(v.z())) + ")";
    }

    /// Runs finalize() on a system that must be rejected, prints the SystemError message and records
    /// whether finalize() did reject it (0) or not (infinity).
    void expectRejected(const std::string &what, System<double> system, ErrorLog &log)
    {
        bool rejected = false;
        try
        {
            system.finalize();
        }
        catch (const SystemError &error)
        {
            rejected = true;
            std::cout << what << ": SystemError: " << error.what() << "\n";
        }
        if (!rejected)
        {
            std::cout << what << ": finalize() accepted it\n";
        }
        log.add("finalize() rejects " + what + " (0: rejected)", rejected && !system.isFinalized() ? 0.0 : std::numeric_limits<double>::infinity());
    }
}  // namespace

int main()
{
    ErrorLog log;
    try
    {
        std::cout << "=== A planar arm built in code ===\n";
        System<double> arm = makePlanarArm();
        std::cout << "finalized before finalize(): " << std::boolalpha << arm.isFinalized() << "\n";
        arm.finalize();
        std::cout << "finalized after finalize(): " << arm.isFinalized() << "\n";
        std::cout << "root link: " << arm.getRootLink() << "\n";
        std::cout << "degrees of freedom: " << arm.getDoF() << "\n";
        std::cout << "moving joints (the order of q):";
        for (const std::string &name : arm.getJointNames())
        {
            std::cout << " " << name;
        }
        std::cout << "\n";
        for (const Joint<double> &joint : arm.getJoints())
        {
            std::cout << "  joint " << joint.getName() << " (" << toString(joint.getType()) << "): " << joint.getParentLink() << " -> "
                      << joint.getChildLink() << ", frame translation " << str(joint.getFrame().getTranslation()) << "\n";
        }
        double total_mass = 0.0;
        for (const Link<double> &link : arm.getLinks())
        {
            total_mass += link.getInertia().mass();
        }
        std::cout << "total mass: " << total_mass << " kg\n";
        log.add("sum of link masses = 4.5 kg", std::abs(total_mass - 4.5));

        std::cout << "\n=== Link poses against the closed-form planar kinematics ===\n";
        const std::vector<Eigen::Vector3d> configurations{ Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(0.5 * std::numbers::pi, 0.0, 0.0),
                                                           Eigen::Vector3d(0.3, -0.8, 1.2), Eigen::Vector3d(-1.1, 2.0, -0.4) };
        const std::vector<std::string> link_names{ "base", "link1", "link2", "link3", "tool" };
        for (const Eigen::Vector3d &q3 : configurations)
        {
            const System<double>::Vector q = q3;
            std::cout << "q = " << q.transpose() << "\n";
            const std::vector<Eigen::Isometry3d> expected = closedFormPoses(q3);
            double position_error = 0.0, rotation_error = 0.0;
            for (std::size_t k = 0; k < link_names.size(); ++k)
            {
                const Motor<double> pose = arm.computeLinkMotor(link_names[k], q);
                const Eigen::Isometry3d iso = pose.toIsometry();
                std::cout << "  " << link_names[k] << ": position " << str(iso.translation()) << "\n";
                position_error = std::max(position_error, maxAbsDiff(iso.translation(), expected[k].translation()));
                rotation_error = std::max(rotation_error, maxAbsDiff(iso.linear(), expected[k].linear()));
            }
            const Eigen::Vector3d tool = arm.computeLinkMotor("tool", q).getTranslation();
            const double a1 = q3(0), a2 = q3(0) + q3(1), a3 = q3.sum();
            const Eigen::Vector3d tool_closed_form(lengths[0] * std::cos(a1) + lengths[1] * std::cos(a2) + lengths[2] * std::cos(a3),
                                                   lengths[0] * std::sin(a1) + lengths[1] * std::sin(a2) + lengths[2] * std::sin(a3), base_height);
            std::cout << "  tool position, closed form: " << str(tool_closed_form) << "\n";
            log.add("tool position against l1 c1 + l2 c12 + l3 c123, l1 s1 + l2 s12 + l3 s123", maxAbsDiff(tool, tool_closed_form));
            log.add("link positions against the closed form", position_error);
            log.add("link orientations against Rz(q1 + ... + qk)", rotation_error);
            // computeLinkMotors returns all poses at once, in the order of getLinks().
            const std::vector<Motor<double>> all = arm.computeLinkMotors(q);
            double all_error = 0.0;
            for (std::size_t k = 0; k < all.size(); ++k)
            {
                all_error = std::max(all_error, maxAbsDiff(all[k].toIsometry().matrix(), expected[k].matrix()));
            }
            log.add("computeLinkMotors against the closed form", all_error);
        }

        // The motion of one joint alone: the pose of link2 in the frame of link1 is joint2's motor.
        const Motor<double> joint2_motor = arm.getJoint("joint2").getMotor(0.7);
        Eigen::Isometry3d joint2_expected = Eigen::Isometry3d::Identity();
        joint2_expected.translate(Eigen::Vector3d(lengths[0], 0.0, 0.0)).rotate(rotationZ(0.7));
        std::cout << "\njoint2 motor at q = 0.7 (link2 in the link1 frame): " << joint2_motor << "\n";
        log.add("Joint::getMotor(0.7) against Eigen translate(l1) * Rz(0.7)", maxAbsDiff(joint2_motor.toIsometry().matrix(), joint2_expected.matrix()));

        std::cout << "\n=== finalize() rejects invalid systems ===\n";
        {
            // A joint whose child link was never added: the child dangles.
            System<double> dangling = makePlanarArm();
            FixedJoint<double> gripper_joint("gripper_joint");
            gripper_joint.setParentLink("tool");
            gripper_joint.setChildLink("gripper");
            dangling.addJoint(gripper_joint);
            expectRejected("a joint to a missing child link", dangling, log);
        }
        {
            // A link that no joint connects: a second root.
            System<double> unattached = makePlanarArm();
            unattached.addLink(Link<double>("camera"));
            expectRejected("an unattached link", unattached, log);
        }
        {
            // A revolute axis that is not a unit vector.
            System<double> bad_axis("bad_axis");
            bad_axis.addLink(Link<double>("a"));
            bad_axis.addLink(Link<double>("b"));
            RevoluteJoint<double> joint("hinge");
            joint.setAxis(Eigen::Vector3d(0.0, 0.0, 2.0));
            joint.setParentLink("a");
            joint.setChildLink("b");
            bad_axis.addJoint(joint);
            expectRejected("a non-unit joint axis", bad_axis, log);
        }
        {
            // An inertia tensor whose principal moments break the triangle inequality.
            System<double> bad_inertia = makePlanarArm();
            Link<double> plate("plate");
            plate.setInertia(Inertia<double>(1.0, Eigen::Vector3d::Zero(), Eigen::Vector3d(0.1, 0.1, 0.5).asDiagonal().toDenseMatrix()));
            bad_inertia.addLink(plate);
            FixedJoint<double> plate_joint("plate_joint");
            plate_joint.setParentLink("tool");
            plate_joint.setChildLink("plate");
            bad_inertia.addJoint(plate_joint);
            expectRejected("an impossible inertia", bad_inertia, log);
        }
        {
            // Two joints with the same child: a link with two parents (a closed loop).
            System<double> two_parents = makePlanarArm();
            FixedJoint<double> extra("extra_joint");
            extra.setParentLink("base");
            extra.setChildLink("link3");
            two_parents.addJoint(extra);
            expectRejected("a link with two parent joints", two_parents, log);
        }
    }
    catch (const std::exception &error)
    {
        std::cout << "error: " << error.what() << "\n";
        log.max_error = std::numeric_limits<double>::infinity();
    }

    const double max_error = std::isnan(log.max_error) ? std::numeric_limits<double>::infinity() : log.max_error;
    std::cout << "check create_system_from_code: max error " << max_error << std::endl;
    return max_error < 1e-6 ? 0 : 1;
}
