// From gafro_msgs messages to what the displays draw: Euclidean shapes in the message's frame, each
// message checked as gafro_ros::fromMsg checks it, a multivector recognised as the primitive it is.
// No OGRE here: this is what the unit tests exercise.
#pragma once

#include <gafro_msgs/Circle.h>
#include <gafro_msgs/Line.h>
#include <gafro_msgs/Multivector.h>
#include <gafro_msgs/Plane.h>
#include <gafro_msgs/Point.h>
#include <gafro_msgs/PointPair.h>
#include <gafro_msgs/Primitives.h>
#include <gafro_msgs/Sphere.h>

#include <string>
#include <variant>
#include <vector>

#include "geometry.hpp"

namespace gafro_rviz_plugins
{
    struct PointShape
    {
        Vector3 position;
    };

    struct PointPairShape
    {
        Vector3 first;
        Vector3 second;
    };

    /// direction: unit.
    struct LineShape
    {
        Vector3 point;
        Vector3 direction;
    };

    /// normal: unit; radius > 0.
    struct CircleShape
    {
        Vector3 center;
        Vector3 normal;
        double radius;
    };

    /// The points x with normal . x = distance; normal: unit.
    struct PlaneShape
    {
        Vector3 normal;
        double distance;
    };

    /// radius > 0.
    struct SphereShape
    {
        Vector3 center;
        double radius;
    };

    using Shape = std::variant<PointShape, PointPairShape, LineShape, CircleShape, PlaneShape, SphereShape>;

    /// What one message holds, ready to draw.
    struct Reading
    {
        /// The drawable shapes, in the order of the message.
        std::vector<Shape> shapes;
        /// One line per element that is not drawn, naming it and saying why.
        std::vector<std::string> problems;
        /// For a multivector: what it was recognised as ("a circle (grade 3)", "gafro_msgs/Multivector: a
        /// multivector of mixed grades (0, 2, 4), even like a versor (rotor, translator, motor): not a
        /// primitive, nothing is drawn").
        std::string description;
    };

    /// A multivector is recognised as a primitive when rebuilding that primitive from the Euclidean data
    /// read off it gives the multivector back up to a scalar factor, with a relative error below this.
    inline constexpr double recognition_tolerance = 1e-6;
    /// A grade-1 multivector with weight w (its e0 coefficient) is the point c when its squared radius
    /// |c|^2 - 2 b / w is below this times 1 + |c|^2 (0.1 mm at 10 m); otherwise the dual of a sphere.
    inline constexpr double point_tolerance = 1e-10;
    /// A weight below this times the largest coefficient is zero: the vector is the dual of a plane.
    inline constexpr double weight_floor = 1e-9;

    Reading read(const gafro_msgs::Point &message);
    Reading read(const gafro_msgs::PointPair &message);
    Reading read(const gafro_msgs::Line &message);
    Reading read(const gafro_msgs::Circle &message);
    Reading read(const gafro_msgs::Plane &message);
    Reading read(const gafro_msgs::Sphere &message);
    Reading read(const gafro_msgs::Multivector &message);
    /// Every element of every list; problems name the list and index ("spheres[3]: ...").
    Reading read(const gafro_msgs::Primitives &message);

    /// "point", "point pair", "line", "circle", "plane", "sphere".
    const char *kindName(const Shape &shape);
}  // namespace gafro_rviz_plugins
