// Loading systems from URDF robot descriptions (compiled in gafro::io where tinyxml2 is found; target gafro::urdf).
#pragma once

#include <gafro/robot/SystemLoader.hpp>
#include <string>

namespace gafro
{
    /// A finalized System from a URDF file. Fixed, revolute, continuous and prismatic joints are modelled,
    /// with their limits; joint axes are normalised (as URDF parsers and KDL do; a zero axis is an error);
    /// each link's inertial block (with a rotated origin) becomes its inertia in the link frame; visual
    /// shapes (box, cylinder, sphere, mesh file name and scale) are kept in order. A moving joint with a
    /// <mimic> (multiplier and offset default to 1 and 0) follows its master (Joint::setMimic); on a fixed
    /// joint a mimic is ignored. Floating and planar joints are not modelled: they are an error naming the
    /// joint. Inertias follow options.inertia (InertiaPolicy).
    ///
    /// Every problem throws RobotFileError whose message starts with `file:line:`, the line of the element
    /// (or of its part: <limit>, <mass>) it is about, and names the element: XML that is not well formed, a
    /// root element that is not `robot`, unexpanded xacro, what is not URDF ("not a valid URDF robot: ...": a
    /// required attribute missing, a word for a number, a joint to a missing link, no root or two), values outside RobotFileLimits (a coordinate
    /// beyond 1e6 m, a negative velocity limit), invalid inertias, and what System::finalize finds (lower above upper), at its element's line.
    template <class T>
    System<T> loadSystemFromUrdf(const std::string &path, const RobotFileOptions &options = {});

    /// The same from the XML text; `source` names it in messages (a file name, "robot_description").
    template <class T>
    System<T> loadSystemFromUrdfString(const std::string &xml, const std::string &source = "<string>", const RobotFileOptions &options = {});

    /// The reader itself, compiled in gafro::io (the templates above read in double and convert).
    template <>
    System<double> loadSystemFromUrdf<double>(const std::string &path, const RobotFileOptions &options);
    template <>
    System<double> loadSystemFromUrdfString<double>(const std::string &xml, const std::string &source, const RobotFileOptions &options);

    /// Adds the group states of an SRDF (MoveIt's semantic description: `<group_state name="ready" group="arm">` with
    /// `<joint name="..." value="..."/>`) to a finalized system as named configurations (System::setNamedConfiguration);
    /// states of one name in several groups (an arm's and a hand's) are one configuration. Throws RobotFileError naming
    /// file and line: XML that is not well formed, a root that is not `robot`, a joint without a numeric value, one joint
    /// given two values, and what setNamedConfiguration refuses (an unknown joint, a fixed or following one, a position
    /// outside the limits) at the joint's line.
    void addNamedConfigurationsFromSrdf(System<double> &system, const std::string &path);
    /// The same from the XML text; `source` names it in messages.
    void addNamedConfigurationsFromSrdfString(System<double> &system, const std::string &xml, const std::string &source = "<string>");

}  // namespace gafro
