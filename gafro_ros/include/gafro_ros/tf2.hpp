// tf2 for gafro's Stamped messages: tf2_ros::Buffer::transform(sphere_stamped, "world") and friends.
#pragma once

#include <gafro/algebra/cga/Motor.hpp>
#include <gafro_msgs/PrimitivesStamped.h>
#include <gafro_ros/primitives.hpp>  // and the Stamped message of each entry
#include <geometry_msgs/TransformStamped.h>
#include <tf2/convert.h>

/// For each Stamped message M: tf2::getTimestamp(m), tf2::getFrameId(m) and tf2::doTransform(in, out, t),
/// which moves the primitive by the transform's motor (Motor::apply) and stamps it with the transform's
/// frame and time. A Multivector is moved grade by grade, so any multivector moves exactly; its result
/// lists every blade of the grades the input has. doTransform throws std::invalid_argument (from fromMsg)
/// for a message that holds no valid primitive.
namespace tf2
{
#define GAFRO_ROS_DECLARE_TF2(Message)                                                                                                              \
    template <>                                                                                                                                     \
    const ros::Time &getTimestamp(const Message &message);                                                                                         \
    template <>                                                                                                                                     \
    const std::string &getFrameId(const Message &message);                                                                                         \
    template <>                                                                                                                                     \
    void doTransform(const Message &in, Message &out, const geometry_msgs::TransformStamped &transform);

    GAFRO_ROS_DECLARE_TF2(gafro_msgs::PointStamped)
    GAFRO_ROS_DECLARE_TF2(gafro_msgs::PointPairStamped)
    GAFRO_ROS_DECLARE_TF2(gafro_msgs::LineStamped)
    GAFRO_ROS_DECLARE_TF2(gafro_msgs::CircleStamped)
    GAFRO_ROS_DECLARE_TF2(gafro_msgs::PlaneStamped)
    GAFRO_ROS_DECLARE_TF2(gafro_msgs::SphereStamped)
    GAFRO_ROS_DECLARE_TF2(gafro_msgs::MultivectorStamped)
    GAFRO_ROS_DECLARE_TF2(gafro_msgs::PrimitivesStamped)

#undef GAFRO_ROS_DECLARE_TF2
}  // namespace tf2

namespace gafro_ros
{
    /// The unstamped messages moved by a motor, as doTransform does it.
    gafro_msgs::Primitives transformed(const gafro_msgs::Primitives &primitives, const gafro::Motor<double> &motor);
    gafro_msgs::Multivector transformed(const gafro_msgs::Multivector &multivector, const gafro::Motor<double> &motor);
    /// A primitive moved by a motor (Motor::apply; a multivector grade by grade, as above).
    Primitive transformed(const Primitive &primitive, const gafro::Motor<double> &motor);
}  // namespace gafro_ros
