// geometry_msgs points and vectors from three numbers, written out by hand: the tests build their messages with these
// (no gafro_ros conversion under test takes part).
#pragma once

#include <geometry_msgs/Point.h>
#include <geometry_msgs/Vector3.h>

namespace gafro_ros_test
{
    inline geometry_msgs::Point pointMsg(double x, double y, double z)
    {
        geometry_msgs::Point p;
        p.x = x;
        p.y = y;
        p.z = z;
        return p;
    }

    inline geometry_msgs::Vector3 vectorMsg(double x, double y, double z)
    {
        geometry_msgs::Vector3 v;
        v.x = x;
        v.y = y;
        v.z = z;
        return v;
    }
}  // namespace gafro_ros_test
