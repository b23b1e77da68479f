#include <Eigen/Geometry>
#include <gafro_ros/marker_controls.hpp>
#include <tf2_eigen/tf2_eigen.h>

namespace gafro_ros
{
    visualization_msgs::InteractiveMarkerControl axisControl(const char *name, double x, double y, double z, std::uint8_t mode)
    {
        visualization_msgs::InteractiveMarkerControl control;
        control.name = name;
        // The control's axis is the x axis of its orientation: the rotation taking x onto (x, y, z).
        const Eigen::Quaterniond q = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitX(), Eigen::Vector3d(x, y, z));
        control.orientation = tf2::toMsg(q);
        control.interaction_mode = mode;
        return control;
    }

}  // namespace gafro_ros
