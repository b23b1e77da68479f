// The double-precision manipulator of 7 joints, compiled once for the users of gafro::io (CompiledRobots.hpp).
#include <gafro/robot.hpp>

namespace gafro
{
    template class Manipulator<double, 7>;
}  // namespace gafro
