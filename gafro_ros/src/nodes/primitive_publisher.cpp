// rosrun gafro_ros primitive_publisher: see gafro_ros/primitive_publisher.hpp and the README.
#include <gafro_ros/primitive_publisher.hpp>

#include "node_main.hpp"

int main(int argc, char **argv)
{
    return gafro_ros::runNode<gafro_ros::PrimitivePublisher>(argc, argv, "primitive_publisher");
}
