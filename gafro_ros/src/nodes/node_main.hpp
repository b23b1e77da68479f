// The main of each node: ros::init, the node's object on the public and private node handles, ros::spin. A node that
// cannot start (its constructor throws) ends the process with exit code 1 and the reason.
#pragma once

#include <exception>
#include <iostream>
#include <ros/ros.h>

namespace gafro_ros
{
    /// Runs Node(ros::NodeHandle(), ros::NodeHandle("~")) as the node `name` until ROS shuts down.
    template <class Node>
    int runNode(int argc, char **argv, const char *name)
    {
        ros::init(argc, argv, name);
        try
        {
            Node node(ros::NodeHandle(), ros::NodeHandle("~"));
            ros::spin();
        }
        catch (const std::exception &e)
        {
            // Printed directly as well: the process ends now, before rosconsole's output may reach the terminal.
            std::cerr << name << ": " << e.what() << std::endl;
            ROS_FATAL("%s: %s", name, e.what());
            return 1;
        }
        return 0;
    }
}  // namespace gafro_ros
