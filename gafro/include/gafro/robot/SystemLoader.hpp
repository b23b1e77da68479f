// Loading systems from YAML robot files (schema: gafro/robots/README.md). The readers are compiled in the
// library gafro::io (CMake target; pkg-config gafro), which links yaml-cpp; gafro::gafro itself needs neither.
#pragma once

#include <gafro/robot/System.hpp>
#include <stdexcept>
#include <string>

namespace gafro
{
    /// A robot file that cannot be used. The message starts with `file:line: `, the line of the key or of
    /// the link or joint entry it is about, and names the element, the key and what was expected (for an
    /// unknown key, the nearest valid one; for a value out of range, the accepted range).
    class RobotFileError : public std::runtime_error
    {
      public:
        using std::runtime_error::runtime_error;
    };

    /// Options of the robot-file loaders (YAML and URDF).
    struct RobotFileOptions
    {
        /// Inertia tensors that break positive semi-definiteness or the triangle inequality slightly load with
        /// a warning (System::getWarnings, naming file, line, link and the violation) by default.
        InertiaPolicy inertia = InertiaPolicy::warn;
        /// URDF only: a joint's `<safety_controller soft_lower_limit soft_upper_limit>` (the range a real robot's
        /// controller accepts, tighter than `<limit>` on a Franka) become its position limits, intersected with
        /// `<limit>`. A safety controller with an empty soft range (URDF reads missing attributes as 0) is
        /// ignored with a warning (System::getWarnings); an intersection that is empty is an error.
        bool soft_limits = false;
    };

    /// Reads and finalizes the system described by a YAML robot file (schema: gafro/robots/README.md): unknown
    /// and repeated keys, numbers that are not whole numbers and values outside RobotFileLimits are errors.
    /// Throws RobotFileError, for every problem.
    template <class T>
    System<T> loadSystem(const std::string &path, const RobotFileOptions &options = {});

    /// The same from YAML text; `source` names it in error messages.
    template <class T>
    System<T> loadSystemFromString(const std::string &yaml, const std::string &source = "<string>", const RobotFileOptions &options = {});

    /// The readers themselves, compiled in gafro::io (the templates above read in double and convert).
    template <>
    System<double> loadSystem<double>(const std::string &path, const RobotFileOptions &options);
    template <>
    System<double> loadSystemFromString<double>(const std::string &yaml, const std::string &source, const RobotFileOptions &options);

    /// The directory of the shipped robot files: $GAFRO_ROBOT_DIRECTORY when set (an error when it does not
    /// hold them), else the one the CMake target names, else the one beside the headers
    /// (<prefix>/share/gafro/robots for <prefix>/include). Throws RobotFileError naming the places tried.
    std::string robotDirectory();

}  // namespace gafro
