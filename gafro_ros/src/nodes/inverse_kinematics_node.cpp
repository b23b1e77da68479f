// rosrun gafro_ros inverse_kinematics_node: see gafro_ros/inverse_kinematics_node.hpp and the README.
#include <gafro_ros/inverse_kinematics_node.hpp>

int main(int argc, char **argv)
{
    ros::init(argc, argv, "inverse_kinematics_node");
    try
    {
        gafro_ros::InverseKinematicsNode node(ros::NodeHandle(), ros::NodeHandle("~"));
        ros::spin();
    }
    catch (const std::exception &e)
    {
        ROS_FATAL("inverse_kinematics_node: %s", e.what());
        return 1;
    }
    return 0;
}
