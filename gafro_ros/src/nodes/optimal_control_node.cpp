// rosrun gafro_ros optimal_control_node: see gafro_ros/optimal_control_node.hpp and the README.
#include <gafro_ros/optimal_control_node.hpp>

#include "node_main.hpp"

int main(int argc, char **argv)
{
    return gafro_ros::runNode<gafro_ros::OptimalControlNode>(argc, argv, "optimal_control_node");
}
