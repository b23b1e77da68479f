// rosrun gafro_ros inverse_kinematics_node: see gafro_ros/inverse_kinematics_node.hpp and the README.
#include <gafro_ros/inverse_kinematics_node.hpp>

#include "node_main.hpp"

int main(int argc, char **argv)
{
    return gafro_ros::runNode<gafro_ros::InverseKinematicsNode>(argc, argv, "inverse_kinematics_node");
}
