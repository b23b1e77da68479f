// The kinematics and dynamics of the fixed-size UR5 and Franka Emika Panda (gafro.UR5, gafro.FrankaEmikaRobot: the
// allocation-free path).
#include "manipulator.hxx"

GAFRO_PYTHON_INSTANTIATE_MANIPULATOR(6)
GAFRO_PYTHON_INSTANTIATE_MANIPULATOR(7)

namespace gafro_python
{
    std::unique_ptr<AnyManipulator> makeUR5(const std::string &end_effector_joint)
    {
        return std::make_unique<ManipulatorImpl<6>>(gafro::UR5<double>(end_effector_joint));
    }

    std::unique_ptr<AnyManipulator> makeFrankaEmikaRobot(const std::string &end_effector_joint)
    {
        return std::make_unique<ManipulatorImpl<7>>(gafro::FrankaEmikaRobot<double>(end_effector_joint));
    }

}  // namespace gafro_python
