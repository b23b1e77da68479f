// The inverse kinematics of the fixed-size UR5 and Franka Emika Panda.
#include "inverse_kinematics.hxx"

GAFRO_PYTHON_INSTANTIATE_INVERSE_KINEMATICS(6)
GAFRO_PYTHON_INSTANTIATE_INVERSE_KINEMATICS(7)
