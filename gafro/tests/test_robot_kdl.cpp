// Kinematics and dynamics of the shipped robots against Orocos KDL built from the same URDF files.
#include "kdl_reference.hpp"

using namespace gafro;
using gafro_test::compareWithKdl;

TEST(RobotAgainstKdl, FrankaEmikaPanda)
{
    const FrankaEmikaRobot<double> robot;
    compareWithKdl<7>(robot, robotDirectory() + "/panda.urdf", "panda_link0", "panda_hand_tcp");
}

TEST(RobotAgainstKdl, UniversalRobotsUR5)
{
    const UR5<double> robot;
    compareWithKdl<6>(robot, robotDirectory() + "/ur5.urdf", "base_link", "wrist_3_link");
}
