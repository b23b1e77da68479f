// libFuzzer harness: the rviz displays' message reading (gafro_rviz_plugins::read) on a gafro_msgs/Primitives
// deserialised from arbitrary bytes. The contract: every shape read is finite and as its type states (unit
// directions and normals, positive radii), every element that is not drawn has a problem line, and nothing throws.
#include "contract.hpp"

#include <cmath>
#include <primitive_shape.hpp>
#include <ros/serialization.h>

#include "bounded_allocation.hpp"

namespace
{
    using gafro_fuzz::require;

    bool finite(const gafro_rviz_plugins::Vector3 &v)
    {
        return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
    }

    std::string text(const gafro_rviz_plugins::Vector3 &v)
    {
        char buffer[128];
        std::snprintf(buffer, sizeof buffer, "(%.17g, %.17g, %.17g)", v.x(), v.y(), v.z());
        return buffer;
    }

    bool unit(const gafro_rviz_plugins::Vector3 &v)
    {
        return finite(v) && std::abs(v.norm() - 1) < 1e-6;
    }

    void check(const gafro_rviz_plugins::Shape &shape)
    {
        using namespace gafro_rviz_plugins;
        std::visit(
          [](const auto &s) {
              using S = std::decay_t<decltype(s)>;
              if constexpr (std::is_same_v<S, PointShape>)
                  require(finite(s.position), "a point shape is finite");
              else if constexpr (std::is_same_v<S, PointPairShape>)
                  require(finite(s.first) && finite(s.second), "a point pair shape is finite");
              else if constexpr (std::is_same_v<S, LineShape>)
                  require(finite(s.point) && unit(s.direction), "a line shape is finite with a unit direction: point " + text(s.point) + ", direction " +
                                                                   text(s.direction));
              else if constexpr (std::is_same_v<S, CircleShape>)
                  require(finite(s.center) && unit(s.normal) && std::isfinite(s.radius) && s.radius > 0, "a circle shape: unit normal, radius > 0");
              else if constexpr (std::is_same_v<S, PlaneShape>)
                  require(unit(s.normal) && std::isfinite(s.distance), "a plane shape: unit normal, finite distance");
              else
                  require(finite(s.center) && std::isfinite(s.radius) && s.radius > 0, "a sphere shape: radius > 0");
          },
          shape);
    }
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    if (size > (1u << 20))
    {
        return 0;
    }
    const gafro_fuzz::BoundedScope bounded;
    gafro_msgs::Primitives message;
    try
    {
        ros::serialization::IStream stream(const_cast<std::uint8_t *>(data), static_cast<std::uint32_t>(size));
        ros::serialization::deserialize(stream, message);
    }
    catch (const ros::serialization::StreamOverrunException &)
    {
        return 0;
    }
    catch (const std::bad_alloc &)
    {
        return 0;
    }
    catch (const std::length_error &)
    {
        return 0;
    }
    const std::size_t elements = message.points.size() + message.point_pairs.size() + message.lines.size() + message.circles.size() +
                                 message.planes.size() + message.spheres.size() + message.multivectors.size();
    const gafro_rviz_plugins::Reading reading = gafro_rviz_plugins::read(message);
    for (const auto &shape : reading.shapes)
    {
        check(shape);
    }
    // A multivector may stand for several shapes (none for one that is not a primitive): at least every element
    // is accounted for, drawn or with a problem line.
    require(reading.shapes.size() + reading.problems.size() >= elements - message.multivectors.size(), "every element is drawn or has a problem");
    return 0;
}
