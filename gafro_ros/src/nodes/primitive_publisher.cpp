// rosrun gafro_ros primitive_publisher: see gafro_ros/primitive_publisher.hpp and the README.
#include <gafro_ros/primitive_publisher.hpp>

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
        ROS_FATAL("primitive_publisher: %s", e.what());
        return 1;
    }
    return 0;
}
