// The double-precision joints, links and systems, compiled once for the users of gafro::io (CompiledRobots.hpp).
#include <gafro/robot.hpp>

namespace gafro
{
    template class Joint<double>;
    template class Link<double>;
    template class System<double>;
}  // namespace gafro
