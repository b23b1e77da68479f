// The inverse kinematics of manipulators with 1 to 4 moving joints (several sizes share one unit: most of a unit's
// time goes to the algebra of the costs, which they share).
#include "inverse_kinematics.hxx"

GAFRO_PYTHON_INSTANTIATE_INVERSE_KINEMATICS(1)
GAFRO_PYTHON_INSTANTIATE_INVERSE_KINEMATICS(2)
GAFRO_PYTHON_INSTANTIATE_INVERSE_KINEMATICS(3)
GAFRO_PYTHON_INSTANTIATE_INVERSE_KINEMATICS(4)
