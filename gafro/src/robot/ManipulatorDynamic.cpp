// The double-precision manipulator with a run-time number of joints (a robot_description's chain), and the fixing of
// the joints off a chain, compiled once for the users of gafro::io (CompiledRobots.hpp).
#include <gafro/robot.hpp>

namespace gafro
{
    template System<double> holdingJointsOffChain(const System<double> &, const std::string &, std::vector<std::pair<std::string, double>> *);
    template class Manipulator<double, Eigen::Dynamic>;
}  // namespace gafro
