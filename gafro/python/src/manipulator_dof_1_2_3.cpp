// The kinematics and dynamics of manipulators with 1, 2 and 3 moving joints; System<double> and the robot-file loaders.
#include "manipulator.hxx"

template class gafro::System<double>;
template gafro::System<double> gafro::loadSystem<double>(const std::string &, const gafro::RobotFileOptions &);
template gafro::System<double> gafro::loadSystemFromString<double>(const std::string &, const std::string &, const gafro::RobotFileOptions &);

GAFRO_PYTHON_INSTANTIATE_MANIPULATOR(1)
GAFRO_PYTHON_INSTANTIATE_MANIPULATOR(2)
GAFRO_PYTHON_INSTANTIATE_MANIPULATOR(3)
