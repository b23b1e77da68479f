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

    Reading read(const gafro_msgs::Point &message);
    Reading read(const gafro_msgs::PointPair &message);
    Reading read(const gafro_msgs::Line &message);
    Reading read(const gafro_msgs::Circle &message);
    Reading read(const gafro_msgs::Plane &message);
    Reading read(const gafro_msgs::Sphere &message);
    /// What gafro::classify finds the multivector to be (gafro/algebra/cga/Classification.hpp, with the
    /// tolerances of gafro::Tolerance<double>), drawn as that primitive; a dual sphere or plane is drawn as the
    /// sphere or plane. Imaginary circles and spheres, and those of no extent, are problems as in the typed
    /// messages.
    Reading read(const gafro_msgs::Multivector &message);
    /// Every element of every list; problems name the list and index ("spheres[3]: ...").
    Reading read(const gafro_msgs::Primitives &message);

    /// "point", "point pair", "line", "circle", "plane", "sphere".
    const char *kindName(const Shape &shape);
}  // namespace gafro_rviz_plugins
