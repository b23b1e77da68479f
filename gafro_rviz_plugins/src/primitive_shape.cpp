#include "primitive_shape.hpp"

#include <gafro/gafro.hpp>
#include <gafro_ros/conversions.hpp>
#include <gafro_ros/primitives.hpp>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace gafro_rviz_plugins
{
    namespace
    {
        using Coefficients = Eigen::Matrix<double, 32, 1>;

        Vector3 vector(const geometry_msgs::Point &p)
        {
            return { p.x, p.y, p.z };
        }

        Vector3 vector(const geometry_msgs::Vector3 &v)
        {
            return { v.x, v.y, v.z };
        }

        std::string number(double value)
        {
            std::ostringstream s;
            s << value;
            return s.str();
        }

        // The shape of a message already checked by gafro_ros::fromMsg; imaginary circles and spheres
        // (negative radius) and zero radii are problems, not shapes.
        /// v / |v| with v scaled by its largest component first, so that subnormal or huge components keep a unit
        /// result (v is not zero: the messages were checked).
        Vector3 unit(const Vector3 &v)
        {
            const Vector3 scaled = v / v.cwiseAbs().maxCoeff();
            return scaled / scaled.norm();
        }

        Shape shapeOf(const gafro_msgs::Point &m)
        {
            return PointShape{ vector(m.position) };
        }

        Shape shapeOf(const gafro_msgs::PointPair &m)
        {
            return PointPairShape{ vector(m.first), vector(m.second) };
        }

        Shape shapeOf(const gafro_msgs::Line &m)
        {
            return LineShape{ vector(m.point), unit(vector(m.direction)) };
        }

        Shape shapeOf(const gafro_msgs::Circle &m)
        {
            return CircleShape{ vector(m.center), unit(vector(m.normal)), m.radius };
        }

        Shape shapeOf(const gafro_msgs::Plane &m)
        {
            // The points x with normal . x = distance, as gafro_ros::fromMsg reads them: the distance along the unit
            // normal is distance / |normal| (the length computed without under- or overflow; fromMsg has refused a
            // quotient that is not finite).
            const Vector3 n = vector(m.normal);
            const double largest = n.cwiseAbs().maxCoeff();
            return PlaneShape{ unit(n), m.distance / largest / (n / largest).norm() };
        }

        Shape shapeOf(const gafro_msgs::Sphere &m)
        {
            return SphereShape{ vector(m.center), m.radius };
        }

        /// radius: as the messages carry it, negative for an imaginary primitive.
        std::string radiusProblem(double radius, const char *type, const char *kind)
        {
            if (radius < 0)
            {
                return std::string(type) + ".radius is " + number(radius) + ": an imaginary " + kind + " (squared radius " +
                       number(-radius * radius) + ") has no real points, nothing is drawn";
            }
            if (radius == 0)
            {
                return std::string(type) + ".radius is 0: a " + kind + " of no extent, nothing is drawn";
            }
            return {};
        }

        template <class Message>
        std::string problemOf(const Message &)
        {
            return {};
        }

        std::string problemOf(const gafro_msgs::Circle &m)
        {
            return radiusProblem(m.radius, "gafro_msgs/Circle", "circle");
        }

        std::string problemOf(const gafro_msgs::Sphere &m)
        {
            return radiusProblem(m.radius, "gafro_msgs/Sphere", "sphere");
        }

        template <class Message, class Gafro>
        Reading readTyped(const Message &message)
        {
            Reading reading;
            try
            {
                Gafro checked;
                gafro_ros::fromMsg(message, checked);
            }
            catch (const std::exception &e)
            {
                reading.problems.push_back(e.what());
                return reading;
            }
            if (std::string problem = problemOf(message); !problem.empty())
            {
                reading.problems.push_back(std::move(problem));
                return reading;
            }
            reading.shapes.push_back(shapeOf(message));
            return reading;
        }

        // ---- a multivector, as gafro::classify recognises it ---------------------------------------------

        /// A multivector that is not drawn: the description says why and is its problem.
        void notDrawn(const std::string &why, Reading &reading)
        {
            reading.description = "gafro_msgs/Multivector: " + why;
            reading.problems.push_back(reading.description);
        }

        void describeVector(const gafro::Classification<double> &c, Reading &reading)
        {
            switch (c.kind)
            {
                case gafro::MultivectorKind::point:
                    reading.description = "a point (grade 1)";
                    reading.shapes.push_back(PointShape{ c.position });
                    return;
                case gafro::MultivectorKind::dual_sphere:
                    if (c.imaginary())
                    {
                        notDrawn("the dual of an imaginary sphere (grade 1, squared radius " + number(c.squared_radius) +
                                   "): it has no real points, nothing is drawn",
                                 reading);
                        return;
                    }
                    reading.description = "the dual of a sphere (grade 1), drawn as the sphere";
                    reading.shapes.push_back(SphereShape{ c.center, c.radius });
                    return;
                case gafro::MultivectorKind::dual_plane:
                    if (!std::isfinite(c.distance))
                    {
                        notDrawn("the dual of a plane (grade 1) too far from the origin to draw", reading);
                        return;
                    }
                    reading.description = "the dual of a plane (grade 1), drawn as the plane";
                    reading.shapes.push_back(PlaneShape{ c.normal, c.distance });
                    return;
                default:
                    notDrawn("a multiple of ei, the point at infinity (grade 1): nothing is drawn", reading);
                    return;
            }
        }

        /// The shape of a primitive of grade 2 to 4 (none for a circle or sphere of no extent or an imaginary one,
        /// which are problems as the typed messages' are: radii are reported signed, negative when imaginary).
        void describeBlade(const gafro::Classification<double> &c, Reading &reading)
        {
            reading.description = std::string("a ") + gafro::kindName(c.kind) + " (grade " + std::to_string(c.grade()) + ")";
            const double signed_radius = c.imaginary() ? -c.radius : c.radius;
            std::string problem;
            switch (c.kind)
            {
                case gafro::MultivectorKind::point_pair:
                    reading.shapes.push_back(PointPairShape{ c.first, c.second });
                    break;
                case gafro::MultivectorKind::line:
                    reading.shapes.push_back(LineShape{ c.point, c.direction });
                    break;
                case gafro::MultivectorKind::circle:
                    problem = radiusProblem(signed_radius, "gafro_msgs/Circle", "circle");
                    if (problem.empty())
                    {
                        reading.shapes.push_back(CircleShape{ c.center, c.normal, c.radius });
                    }
                    break;
                case gafro::MultivectorKind::plane:
                    reading.shapes.push_back(PlaneShape{ c.normal, c.distance });
                    break;
                default:
                    problem = radiusProblem(signed_radius, "gafro_msgs/Sphere", "sphere");
                    if (problem.empty())
                    {
                        reading.shapes.push_back(SphereShape{ c.center, c.radius });
                    }
                    break;
            }
            if (!problem.empty())
            {
                notDrawn(reading.description + " that is not drawn: " + problem, reading);
            }
        }

        void describe(const gafro::Classification<double> &c, Reading &reading)
        {
            if (c.kind == gafro::MultivectorKind::none)
            {
                // The reason of mixed grades ends in "not a primitive", the others in the name of what was found.
                notDrawn(c.reason + (c.grades.size() > 1 ? ", " : ": ") + "nothing is drawn", reading);
            }
            else if (c.grade() == 1)
            {
                describeVector(c, reading);
            }
            else
            {
                describeBlade(c, reading);
            }
        }
    }  // namespace

    Reading read(const gafro_msgs::Point &message)
    {
        return readTyped<gafro_msgs::Point, gafro::Point<double>>(message);
    }

    Reading read(const gafro_msgs::PointPair &message)
    {
        return readTyped<gafro_msgs::PointPair, gafro::PointPair<double>>(message);
    }

    Reading read(const gafro_msgs::Line &message)
    {
        return readTyped<gafro_msgs::Line, gafro::Line<double>>(message);
    }

    Reading read(const gafro_msgs::Circle &message)
    {
        return readTyped<gafro_msgs::Circle, gafro::Circle<double>>(message);
    }

    Reading read(const gafro_msgs::Plane &message)
    {
        return readTyped<gafro_msgs::Plane, gafro::Plane<double>>(message);
    }

    Reading read(const gafro_msgs::Sphere &message)
    {
        return readTyped<gafro_msgs::Sphere, gafro::Sphere<double>>(message);
    }

    Reading read(const gafro_msgs::Multivector &message)
    {
        Reading reading;
        Coefficients c;
        try
        {
            c = gafro_ros::coefficients(message);
        }
        catch (const std::exception &e)
        {
            reading.description = "not a valid multivector";
            reading.problems.push_back(e.what());
            return reading;
        }
        describe(gafro::classify(gafro::MultivectorFromMask<double, 0xFFFFFFFFu>(c)), reading);
        return reading;
    }

    Reading read(const gafro_msgs::Primitives &message)
    {
        Reading reading;
        gafro_ros::forEachList(message, [&reading](const auto &list, const char *name) {
            for (std::size_t k = 0; k < list.size(); ++k)
            {
                Reading one = read(list[k]);
                reading.shapes.insert(reading.shapes.end(), one.shapes.begin(), one.shapes.end());
                for (const std::string &p : one.problems)
                {
                    reading.problems.push_back(std::string(name) + "[" + std::to_string(k) + "]: " + p);
                }
            }
        });
        return reading;
    }

    const char *kindName(const Shape &shape)
    {
        static const char *const names[] = { "point", "point pair", "line", "circle", "plane", "sphere" };
        return names[shape.index()];
    }
}  // namespace gafro_rviz_plugins
