// rosrun gafro_ros inverse_kinematics_node: see gafro_ros/inverse_kinematics_node.hpp and the README.
#include <gafro_ros/inverse_kinematics_node.hpp>
#include <iostream>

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
        // Printed directly as well: the process ends now, before rosconsole's output may reach the terminal.
        std::cerr << "inverse_kinematics_node: " << e.what() << std::endl;
        ROS_FATAL("inverse_kinematics_node: %s", e.what());
        return 1;
    }
    return 0;
}
