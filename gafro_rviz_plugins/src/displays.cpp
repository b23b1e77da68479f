// All eight display classes in one translation unit: each is a constructor of one line, and the rviz and
// Ogre headers the template needs cost more to compile than everything else here.
#include "displays.hpp"

#include <pluginlib/class_list_macros.hpp>

#include "primitive_display.hxx"

namespace gafro_rviz_plugins
{
    template class PrimitiveDisplay<gafro_msgs::PointStamped>;
    template class PrimitiveDisplay<gafro_msgs::PointPairStamped>;
    template class PrimitiveDisplay<gafro_msgs::LineStamped>;
    template class PrimitiveDisplay<gafro_msgs::CircleStamped>;
    template class PrimitiveDisplay<gafro_msgs::PlaneStamped>;
    template class PrimitiveDisplay<gafro_msgs::SphereStamped>;
    template class PrimitiveDisplay<gafro_msgs::MultivectorStamped>;
    template class PrimitiveDisplay<gafro_msgs::PrimitivesStamped>;

    PointDisplay::PointDisplay() : PrimitiveDisplay(point_size | resolution | sphere_style, QColor(255, 0, 0)) {}
    PointPairDisplay::PointPairDisplay() : PrimitiveDisplay(point_size | line_width | resolution | sphere_style, QColor(255, 255, 0)) {}
    LineDisplay::LineDisplay() : PrimitiveDisplay(line_length | line_width, QColor(0, 255, 0)) {}
    CircleDisplay::CircleDisplay() : PrimitiveDisplay(line_width | resolution, QColor(0, 255, 255)) {}
    PlaneDisplay::PlaneDisplay() : PrimitiveDisplay(plane_size, QColor(0, 0, 255)) {}
    SphereDisplay::SphereDisplay() : PrimitiveDisplay(resolution | sphere_style, QColor(255, 0, 255)) {}
    MultivectorDisplay::MultivectorDisplay() : PrimitiveDisplay(all_features, QColor(255, 128, 0)) {}
    PrimitivesDisplay::PrimitivesDisplay() : PrimitiveDisplay(all_features, QColor(255, 255, 255)) {}
}  // namespace gafro_rviz_plugins

PLUGINLIB_EXPORT_CLASS(gafro_rviz_plugins::PointDisplay, rviz::Display)
PLUGINLIB_EXPORT_CLASS(gafro_rviz_plugins::PointPairDisplay, rviz::Display)
PLUGINLIB_EXPORT_CLASS(gafro_rviz_plugins::LineDisplay, rviz::Display)
PLUGINLIB_EXPORT_CLASS(gafro_rviz_plugins::CircleDisplay, rviz::Display)
PLUGINLIB_EXPORT_CLASS(gafro_rviz_plugins::PlaneDisplay, rviz::Display)
PLUGINLIB_EXPORT_CLASS(gafro_rviz_plugins::SphereDisplay, rviz::Display)
PLUGINLIB_EXPORT_CLASS(gafro_rviz_plugins::MultivectorDisplay, rviz::Display)
PLUGINLIB_EXPORT_CLASS(gafro_rviz_plugins::PrimitivesDisplay, rviz::Display)
