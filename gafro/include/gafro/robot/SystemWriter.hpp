// Writing systems as YAML robot files (schema: gafro/robots/README.md); compiled in gafro::io.
#pragma once

#include <gafro/robot/System.hpp>
#include <string>

namespace gafro
{
    /// The robot file of a system: links (inertia as mass, centre of mass and tensor about it in the link
    /// axes; visuals), joints (origin as xyz and URDF roll-pitch-yaw, axis, the finite limits), in the
    /// system's order. loadSystem reads it back into the same system up to rounding: numbers are written
    /// with 15 significant digits where that is within 4 units in the last place of the value (so that
    /// 0.3 computed as 0.30000000000000004 reads 0.3), else exactly; coordinates of origins are written to
    /// within 1e-15 (metres, radians). Writing what was read back gives the same text. `comment` (without '#') heads the file when given.
    template <class T>
    std::string toRobotFile(const System<T> &system, const std::string &comment = "");

    /// Writes toRobotFile(system) to `path` atomically: a temporary file beside it, renamed at the end, so
    /// that `path` is never left half written. Throws RobotFileError naming the path when it cannot.
    template <class T>
    void saveSystem(const System<T> &system, const std::string &path, const std::string &comment = "");

    /// The writer itself, compiled in gafro::io (other scalar types are written through System::cast<double>).
    template <>
    std::string toRobotFile<double>(const System<double> &system, const std::string &comment);
    template <>
    void saveSystem<double>(const System<double> &system, const std::string &path, const std::string &comment);

}  // namespace gafro
