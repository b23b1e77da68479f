#include "primitive_shape.hpp"

#include <gafro/gafro.hpp>
#include <gafro_ros/conversions.hpp>

#include <bit>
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

        template <class Message>
        std::string radiusProblem(const Message &m, const char *type, const char *kind)
        {
            if (m.radius < 0)
            {
                return std::string(type) + ".radius is " + number(m.radius) + ": an imaginary " + kind + " (squared radius " +
                       number(-m.radius * m.radius) + ") has no real points, nothing is drawn";
            }
            if (m.radius == 0)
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
            return radiusProblem(m, "gafro_msgs/Circle", "circle");
        }

        std::string problemOf(const gafro_msgs::Sphere &m)
        {
            return radiusProblem(m, "gafro_msgs/Sphere", "sphere");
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

        // ---- recognising a multivector ---------------------------------------------------------------

        int grade(int blade)
        {
            return std::popcount(static_cast<unsigned>(blade));
        }

        constexpr int e0 = 1, ei = 16, e0123 = 15;

        gafro_msgs::Multivector messageOf(const Coefficients &c, int wanted_grade, bool with_ei_only, double floor)
        {
            gafro_msgs::Multivector m;
            for (int b = 0; b < 32; ++b)
            {
                if (grade(b) == wanted_grade && std::abs(c(b)) > floor && (!with_ei_only || (b & ei)))
                {
                    m.blades.push_back(static_cast<std::uint8_t>(b));
                    m.values.push_back(c(b));
                }
            }
            return m;
        }

        template <class Gafro>
        Coefficients coefficientsOf(const Gafro &object)
        {
            return gafro_ros::coefficients(gafro_ros::toMsg(static_cast<const typename Gafro::Base &>(object)));
        }

        /// |c - s w| / |c| for the best factor s.
        double mismatch(const Coefficients &c, const Coefficients &w)
        {
            const double ww = w.squaredNorm();
            if (ww == 0)
            {
                return 1.0;
            }
            return (c - (c.dot(w) / ww) * w).norm() / c.norm();
        }

        /// The shape of the typed primitive `Gafro` read off c (restricted to its grade), if rebuilding it
        /// from the shape's message gives c back.
        template <class Gafro>
        bool recognise(const Coefficients &c, int g, bool with_ei_only, double floor, const char *kind, Reading &reading)
        {
            Gafro object;
            try
            {
                gafro_ros::fromMsg(messageOf(c, g, with_ei_only, floor), object);
                const auto message = gafro_ros::toMsg(object);
                Gafro rebuilt;
                gafro_ros::fromMsg(message, rebuilt);
                if (mismatch(c, coefficientsOf(rebuilt)) > recognition_tolerance)
                {
                    return false;
                }
                reading.description = std::string("a ") + kind + " (grade " + std::to_string(g) + ")";
                if (std::string problem = problemOf(message); !problem.empty())
                {
                    problem = "gafro_msgs/Multivector: " + reading.description + " that is not drawn: " + problem;
                    reading.description = problem;
                    reading.problems.push_back(problem);
                    return true;
                }
                reading.shapes.push_back(shapeOf(message));
                return true;
            }
            catch (const std::exception &)
            {
                // Euclidean data that cannot be read off (an imaginary pair, a zero direction): not this kind.
                return false;
            }
        }

        void recogniseVector(const Coefficients &c, double floor, Reading &reading)
        {
            // X = a e0 + x + b ei. a != 0: a point when X^2 = 0, else the dual of a sphere of squared radius
            // |x/a|^2 - 2 b/a. a = 0: the dual of the plane x . p = b.
            const double a = c(e0);
            const Vector3 x(c(2), c(4), c(8));
            const double b = c(ei);
            if (std::abs(a) > weight_floor * c.cwiseAbs().maxCoeff())
            {
                const Vector3 centre = x / a;
                const double r2 = centre.squaredNorm() - 2.0 * b / a;
                if (std::abs(r2) <= point_tolerance * (1.0 + centre.squaredNorm()))
                {
                    reading.description = "a point (grade 1)";
                    reading.shapes.push_back(PointShape{ centre });
                }
                else if (r2 > 0)
                {
                    reading.description = "the dual of a sphere (grade 1), drawn as the sphere";
                    reading.shapes.push_back(SphereShape{ centre, std::sqrt(r2) });
                }
                else
                {
                    reading.description = "gafro_msgs/Multivector: the dual of an imaginary sphere (grade 1, squared radius " + number(r2) +
                                          "): it has no real points, nothing is drawn";
                    reading.problems.push_back(reading.description);
                }
                return;
            }
            if (x.norm() > floor)
            {
                reading.description = "the dual of a plane (grade 1), drawn as the plane";
                const double largest = x.cwiseAbs().maxCoeff();
                const double distance = b / largest / (x / largest).norm();
                if (!std::isfinite(distance))
                {
                    reading.description = "gafro_msgs/Multivector: the dual of a plane (grade 1) too far from the origin to draw";
                    reading.problems.push_back(reading.description);
                    return;
                }
                reading.shapes.push_back(PlaneShape{ unit(x), distance });
                return;
            }
            reading.description = "gafro_msgs/Multivector: a multiple of ei, the point at infinity (grade 1): nothing is drawn";
            reading.problems.push_back(reading.description);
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
        const double scale = c.cwiseAbs().maxCoeff();
        if (scale == 0)
        {
            reading.description = "gafro_msgs/Multivector: the zero multivector: nothing is drawn";
            reading.problems.push_back(reading.description);
            return reading;
        }
        // Coefficients below this are roundoff of the others.
        const double floor = 1e-12 * scale;
        std::vector<int> grades;
        for (int g = 0; g <= 5; ++g)
        {
            for (int b = 0; b < 32; ++b)
            {
                if (grade(b) == g && std::abs(c(b)) > floor)
                {
                    grades.push_back(g);
                    break;
                }
            }
        }
        if (grades.size() != 1)
        {
            std::string list;
            bool even = true;
            for (int g : grades)
            {
                list += (list.empty() ? "" : ", ") + std::to_string(g);
                even = even && g % 2 == 0;
            }
            reading.description = std::string("gafro_msgs/Multivector: a multivector of mixed grades (") + list + ")" +
                                  (even ? ", even like a versor (rotor, translator, motor)" : "") + ": not a primitive, nothing is drawn";
            reading.problems.push_back(reading.description);
            return reading;
        }
        const int g = grades.front();
        bool found = false;
        switch (g)
        {
            case 1:
                recogniseVector(c, floor, reading);
                return reading;
            case 2:
                found = recognise<gafro::PointPair<double>>(c, 2, false, floor, "point pair", reading);
                break;
            case 3:
            {
                double without_ei = 0;
                for (int b = 0; b < 32; ++b)
                {
                    if (grade(b) == 3 && !(b & ei))
                    {
                        without_ei = std::max(without_ei, std::abs(c(b)));
                    }
                }
                found = without_ei <= recognition_tolerance * scale ? recognise<gafro::Line<double>>(c, 3, true, floor, "line", reading)
                                                                     : recognise<gafro::Circle<double>>(c, 3, false, floor, "circle", reading);
                break;
            }
            case 4:
                found = std::abs(c(e0123)) <= recognition_tolerance * scale
                          ? recognise<gafro::Plane<double>>(c, 4, true, floor, "plane", reading)
                          : recognise<gafro::Sphere<double>>(c, 4, false, floor, "sphere", reading);
                break;
            default:
                break;
        }
        if (!found)
        {
            static const char *const what[] = { "a scalar", "", "a grade-2 multivector that is not a real point pair (an imaginary pair, a dual line, a bivector)",
                                                "a grade-3 multivector that is neither a line nor a circle",
                                                "a grade-4 multivector that is neither a plane nor a sphere", "a multiple of the pseudoscalar" };
            reading.description = std::string("gafro_msgs/Multivector: ") + what[g] + ": nothing is drawn";
            reading.problems.push_back(reading.description);
        }
        return reading;
    }

    Reading read(const gafro_msgs::Primitives &message)
    {
        Reading reading;
        auto add = [&reading](const auto &list, const char *name) {
            for (std::size_t k = 0; k < list.size(); ++k)
            {
                Reading one = read(list[k]);
                reading.shapes.insert(reading.shapes.end(), one.shapes.begin(), one.shapes.end());
                for (const std::string &p : one.problems)
                {
                    reading.problems.push_back(std::string(name) + "[" + std::to_string(k) + "]: " + p);
                }
            }
        };
        add(message.points, "points");
        add(message.point_pairs, "point_pairs");
        add(message.lines, "lines");
        add(message.circles, "circles");
        add(message.planes, "planes");
        add(message.spheres, "spheres");
        add(message.multivectors, "multivectors");
        return reading;
    }

    const char *kindName(const Shape &shape)
    {
        static const char *const names[] = { "point", "point pair", "line", "circle", "plane", "sphere" };
        return names[shape.index()];
    }
}  // namespace gafro_rviz_plugins
