// rosrun gafro_ros primitive_publisher: see gafro_ros/primitive_publisher.hpp and the README.
#include <gafro_ros/primitive_publisher.hpp>
#include <iostream>

int main(int argc, char **argv)
{
    ros::init(argc, argv, "primitive_publisher");
    try
    {
        gafro_ros::PrimitivePublisher publisher(ros::NodeHandle(), ros::NodeHandle("~"));
        ros::spin();
    }
    catch (const std::exception &e)
    {
        // Printed directly as well: the process ends now, before rosconsole's output may reach the terminal.
        std::cerr << "primitive_publisher: " << e.what() << std::endl;
        ROS_FATAL("primitive_publisher: %s", e.what());
        return 1;
    }
    return 0;
}
