// The pieces of the nodes' rviz markers: the axis controls of interactive markers.
#pragma once

#include <cstdint>
#include <gafro_ros/robot_markers.hpp>  // colour
#include <std_msgs/ColorRGBA.h>
#include <visualization_msgs/InteractiveMarkerControl.h>

namespace gafro_ros
{
    /// A control named `name` of mode `mode` (MOVE_AXIS, ROTATE_AXIS) along or about the axis (x, y, z) of the
    /// interactive marker's frame.
    visualization_msgs::InteractiveMarkerControl axisControl(const char *name, double x, double y, double z, std::uint8_t mode);

}  // namespace gafro_ros
