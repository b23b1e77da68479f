// The inverse kinematics of gafro.Manipulator, any number of joints decided at run time.
#include "inverse_kinematics.hxx"

GAFRO_PYTHON_INSTANTIATE_INVERSE_KINEMATICS(Eigen::Dynamic)
