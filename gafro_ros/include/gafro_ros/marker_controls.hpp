// The pieces of the nodes' rviz markers: colours, and the axis controls of interactive markers.
#pragma once

#include <cstdint>
#include <std_msgs/ColorRGBA.h>
#include <visualization_msgs/InteractiveMarkerControl.h>

namespace gafro_ros
{
    /// A marker's colour, each component in [0, 1].
    std_msgs::ColorRGBA colour(double r, double g, double b, double a);

    /// A control named `name` of mode `mode` (MOVE_AXIS, ROTATE_AXIS) along or about the axis (x, y, z) of the
    /// interactive marker's frame.
    visualization_msgs::InteractiveMarkerControl axisControl(const char *name, double x, double y, double z, std::uint8_t mode);

}  // namespace gafro_ros
