// libFuzzer harness: every fromMsg of gafro_ros (and fromJointState) on messages deserialised from arbitrary
// bytes with ROS serialisation (the first byte picks the type, the rest is the message's wire format). The
// contract: a conversion either gives a finite object or throws std::invalid_argument naming the message
// type's field; deserialisation that runs out of bytes is ROS's own error and ends the case.
#include "contract.hpp"

#include <gafro/gafro.hpp>
#include <gafro_ros/conversions.hpp>
#include <gafro_ros/joint_state.hpp>
#include <ros/serialization.h>

#include "bounded_allocation.hpp"

namespace
{
    using gafro_fuzz::require;

    template <class Message>
    bool deserialise(const std::uint8_t *data, std::size_t size, Message &message)
    {
        try
        {
            ros::serialization::IStream stream(const_cast<std::uint8_t *>(data), static_cast<std::uint32_t>(size));
            ros::serialization::deserialize(stream, message);
            return true;
        }
        catch (const ros::serialization::StreamOverrunException &)
        {
            return false;
        }
        catch (const std::bad_alloc &)
        {
            return false;  // a length prefix of gigabytes: ROS's reader allocates before it reads
        }
        catch (const std::length_error &)
        {
            return false;
        }
    }

    /// Runs a conversion: a finite result or an invalid_argument whose message names `field` (a message type).
    template <class Convert>
    void converted(const char *field, Convert convert)
    {
        try
        {
            const auto vector = convert();
            require(vector.allFinite(), std::string(field) + ": an accepted message gives a finite object");
        }
        catch (const std::invalid_argument &e)
        {
            require(std::string(e.what()).find(field) != std::string::npos,
                    std::string("a refusal names the message type ") + field + ": " + e.what());
        }
    }

    template <class Object, class Message>
    void primitive(const std::uint8_t *data, std::size_t size, const char *field)
    {
        Message message;
        if (deserialise(data, size, message))
        {
            converted(field, [&] {
                Object x;
                gafro_ros::fromMsg(message, x);
                return x.vector();
            });
        }
    }
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    if (size == 0 || size > (1u << 20))
    {
        return 0;
    }
    const gafro_fuzz::BoundedScope bounded;
    const std::uint8_t kind = data[0] % 13;
    ++data;
    --size;
    switch (kind)
    {
        case 0:
            primitive<gafro::Point<double>, gafro_msgs::Point>(data, size, "gafro_msgs/Point");
            break;
        case 1:
            primitive<gafro::PointPair<double>, gafro_msgs::PointPair>(data, size, "gafro_msgs/PointPair");
            break;
        case 2:
            primitive<gafro::Line<double>, gafro_msgs::Line>(data, size, "gafro_msgs/Line");
            break;
        case 3:
            primitive<gafro::Circle<double>, gafro_msgs::Circle>(data, size, "gafro_msgs/Circle");
            break;
        case 4:
            primitive<gafro::Plane<double>, gafro_msgs::Plane>(data, size, "gafro_msgs/Plane");
            break;
        case 5:
            primitive<gafro::Sphere<double>, gafro_msgs::Sphere>(data, size, "gafro_msgs/Sphere");
            break;
        case 6:
            primitive<gafro::Motor<double>, gafro_msgs::Multivector>(data, size, "gafro_msgs/Multivector");
            break;
        case 7:
            primitive<gafro::Point<double>, gafro_msgs::Multivector>(data, size, "gafro_msgs/Multivector");
            break;
        case 8:
            primitive<gafro::Motor<double>, geometry_msgs::Pose>(data, size, "geometry_msgs/Pose");
            break;
        case 9:
            primitive<gafro::Motor<double>, geometry_msgs::Transform>(data, size, "geometry_msgs/Transform");
            break;
        case 10:
            primitive<gafro::Twist<double>, geometry_msgs::Twist>(data, size, "geometry_msgs/Twist");
            break;
        case 11:
            primitive<gafro::Wrench<double>, geometry_msgs::Wrench>(data, size, "geometry_msgs/Wrench");
            break;
        default: {
            sensor_msgs::JointState message;
            if (deserialise(data, size, message))
            {
                converted("sensor_msgs/JointState", [&] { return gafro_ros::fromJointState(message, { "a", "b", "c" }); });
            }
        }
    }
    return 0;
}
