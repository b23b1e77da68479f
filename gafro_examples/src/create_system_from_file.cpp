// Tutorial 7: loading a robot System from a YAML robot file.
//
// gafro's robot files are YAML, close to URDF (the schema is in gafro/robots/README.md): a name, a list of
// links {name, inertial: {origin, mass, inertia: [ixx, ixy, ixz, iyy, iyz, izz]}} and a list of joints
// {name, type (fixed, revolute, continuous, prismatic), parent, child, origin: {xyz, rpy}, axis, limits}.
// As in URDF a joint origin places the joint frame in the parent link frame, with R = Rz(yaw) Ry(pitch)
// Rx(roll). loadSystemFromString(text, source) reads YAML text, loadSystem(path) a file; both return a
// finalized System, or throw a RobotFileError that names the source, the line and the problem. The robots
// shipped with gafro (panda.yaml, ur5.yaml) lie in robotDirectory().
#include "example_support.hpp"

#include <gafro/robot.hpp>

#include <iostream>
#include <string>

using namespace gafro;
using examples::str;

namespace
{
    // A turret that pans about z, 0.3 m above the base, and an arm that slides out along x in front of it.
    const std::string pan_slider = R"(
name: pan_slider
links:
  - name: base_link
  - name: turret
    inertial: {origin: {xyz: [0.0, 0.0, 0.1]}, mass: 2.0, inertia: [0.01, 0.0, 0.0, 0.01, 0.0, 0.005]}
  - name: slider
    inertial: {origin: {xyz: [0.05, 0.0, 0.0]}, mass: 0.5, inertia: [0.0001, 0.0, 0.0, 0.0005, 0.0, 0.0005]}
joints:
  - name: pan
    type: revolute
    parent: base_link
    child: turret
    origin: {xyz: [0.0, 0.0, 0.3]}
    axis: [0.0, 0.0, 1.0]
    limits: {lower: -3.0, upper: 3.0, velocity: 2.0, effort: 40.0}
  - name: extend
    type: prismatic
    parent: turret
    child: slider
    origin: {xyz: [0.25, 0.0, 0.0], rpy: [0.0, 0.0, 0.0]}
    axis: [1.0, 0.0, 0.0]
    limits: {lower: 0.0, upper: 0.2, velocity: 0.5, effort: 100.0}
)";

    void describe(const System<double> &system)
    {
        std::cout << system.getName() << ": root link " << system.getRootLink() << ", " << system.getLinks().size() << " links, "
                  << system.getDoF() << " degrees of freedom\n";
        for (const std::string &name : system.getJointNames())
        {
            const Joint<double> &joint = system.getJoint(name);
            std::cout << "  " << name << " (" << toString(joint.getType()) << ", axis " << str(joint.getAxis()) << ", limits ["
                      << str(joint.getLimits().lower) << ", " << str(joint.getLimits().upper) << "])\n";
        }
    }
}  // namespace

int main()
{
    // A robot from YAML text.
    const System<double> robot = loadSystemFromString<double>(pan_slider, "pan_slider (embedded)");
    describe(robot);
    std::cout << "  slider: mass " << str(robot.getLink("slider").getInertia().mass()) << " kg, centre of mass "
              << str(robot.getLink("slider").getInertia().centerOfMass()) << "\n";
    // Turned by 90 degrees and slid out by 0.1 m, the slider is 0.35 m from the pan axis, on the y axis.
    const System<double>::Vector q = (System<double>::Vector(2) << 1.5707963267948966, 0.1).finished();
    std::cout << "  slider at q = " << str(q) << ": " << str(robot.computeLinkMotor("slider", q).getTranslation()) << "\n";

    // A shipped robot file.
    const System<double> ur5 = loadSystem<double>(robotDirectory() + "/ur5.yaml");
    std::cout << "\n";
    describe(ur5);

    // A broken file: the message names the source, the line and the key.
    try
    {
        (void)loadSystemFromString<double>("links:\n  - name: a\n    inertial: {mass: heavy, inertia: [1, 0, 0, 1, 0, 1]}\njoints: []\n", "broken.yaml");
    }
    catch (const RobotFileError &error)
    {
        std::cout << "\nRobotFileError: " << error.what() << "\n";
    }
    return 0;
}
