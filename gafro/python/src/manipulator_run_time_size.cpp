// The kinematics and dynamics of gafro.Manipulator, any number of joints decided at run time
// (Manipulator<double, Eigen::Dynamic>); System<double> and the robot-file loaders.
#include "manipulator.hxx"

template class gafro::System<double>;
template gafro::System<double> gafro::loadSystem<double>(const std::string &, const gafro::RobotFileOptions &);
template gafro::System<double> gafro::loadSystemFromString<double>(const std::string &, const std::string &, const gafro::RobotFileOptions &);

GAFRO_PYTHON_INSTANTIATE_MANIPULATOR(Eigen::Dynamic)
