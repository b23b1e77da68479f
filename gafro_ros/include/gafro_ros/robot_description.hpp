// Systems from the robot_description parameter, and package:// resolution.
#pragma once

#include <gafro/robot/SystemLoader.hpp>
#include <ros/node_handle.h>
#include <optional>
#include <string>
#include <vector>

namespace gafro_ros
{
    /// The file path of a `package://name/path` or `file:///path` URI; other strings are returned as they
    /// are. Empty when the package is not found.
    std::optional<std::string> resolvePackageUri(const std::string &uri);

    /// The URDF text with every `filename="package://..."` that resolves replaced by its file path; the
    /// URIs that do not resolve (their package is not installed) are kept and listed in `unresolved`.
    std::string resolvePackageUris(const std::string &urdf, std::vector<std::string> *unresolved = nullptr);

    /// A finalized System from the URDF in a parameter (default: robot_description), package:// mesh
    /// URIs resolved where they can be. Throws gafro::RobotFileError naming the parameter when it is
    /// missing, not a string, or not a valid robot (with the loader's message and line). The loader's warnings
    /// (inertias accepted under options.inertia) are on the system (getWarnings).
    gafro::System<double> loadSystemFromParameter(const ros::NodeHandle &node, const std::string &parameter = "robot_description",
                                                  std::vector<std::string> *unresolved = nullptr, const gafro::RobotFileOptions &options = {});

}  // namespace gafro_ros
