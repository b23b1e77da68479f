#include <cmath>
#include <gafro/gafro.hpp>
#include <gafro/physics/Twist.hxx>
#include <gafro_ros/conversions.hpp>
#include <ros/console.h>
#include <tf2_eigen/tf2_eigen.h>

namespace gafro_ros
{
    namespace
    {
        using Vector3 = Eigen::Vector3d;

        [[noreturn]] void invalid(const std::string &message)
        {
            throw std::invalid_argument(message);
        }

        /// Builds a primitive from checked values: what the algebra still refuses (a circle whose weight is lost to
        /// rounding beside a far centre) and what overflows (a point's e_inf coefficient is |x|^2 / 2) is an
        /// invalid_argument naming the message type, never a domain_error or a primitive of infinities.
        template <class Build>
        auto built(const char *type, Build build)
        {
            try
            {
                auto x = build();
                if (!x.vector().allFinite())
                {
                    invalid(std::string(type) + ": the values are too large for a finite " + type +
                            " (a squared coordinate or radius overflows a double); expected magnitudes below about 1e150");
                }
                return x;
            }
            catch (const std::domain_error &e)
            {
                invalid(std::string(type) + ": " + e.what());
            }
        }

        double finite(double value, const char *field)
        {
            if (!std::isfinite(value))
            {
                invalid(std::string(field) + ": expected a finite number, got " + std::to_string(value));
            }
            return value;
        }

        template <class Message>
        Vector3 finiteVector(const Message &v, const char *field)
        {
            // Constructed from the fields, not through tf2::fromMsg: the benchmark measured that twice as slow here.
            const Vector3 x(v.x, v.y, v.z);
            if (!x.allFinite())
            {
                invalid(std::string(field) + ": expected finite coordinates, got (" + std::to_string(v.x) + ", " + std::to_string(v.y) + ", " +
                        std::to_string(v.z) + ")");
            }
            return x;
        }

        template <class Message>
        Vector3 unitVector(const Message &v, const char *field)
        {
            const Vector3 x = finiteVector(v, field);
            // Scaled by its largest component first: components near the limits of a double (subnormal 1e-320,
            // 1e300) neither underflow to a zero length, nor overflow, nor lose their precision in the division.
            const double largest = x.cwiseAbs().maxCoeff();
            if (!(largest > 0))
            {
                invalid(std::string(field) + ": expected a non-zero vector, got (0, 0, 0)");
            }
            const Vector3 scaled = x / largest;
            return scaled / scaled.norm();
        }

        // geometry_msgs from Eigen through tf2_eigen, by the message type wanted (tf2::toMsg of a Vector3d is a Point).
        geometry_msgs::Point pointMsg(const Vector3 &x)
        {
            return tf2::toMsg(x);
        }

        geometry_msgs::Vector3 vectorMsg(const Vector3 &x)
        {
            geometry_msgs::Vector3 v;
            tf2::toMsg(x, v);
            return v;
        }

        /// r for r^2 >= 0, -sqrt(-r^2) for an imaginary primitive.
        double signedRadius(double squared_radius)
        {
            return squared_radius >= 0 ? std::sqrt(squared_radius) : -std::sqrt(-squared_radius);
        }

        double squaredRadius(double signed_radius)
        {
            return signed_radius >= 0 ? signed_radius * signed_radius : -signed_radius * signed_radius;
        }

        gafro::Rotor<double> rotorFromQuaternion(const geometry_msgs::Quaternion &q, const char *field)
        {
            const Eigen::Vector4d x(q.w, q.x, q.y, q.z);
            if (!x.allFinite())
            {
                invalid(std::string(field) + ": expected a finite quaternion");
            }
            const double n = x.norm();
            if (!(n > 0))
            {
                invalid(std::string(field) + ": expected a non-zero quaternion, got (0, 0, 0, 0)");
            }
            if (std::abs(n - 1) > 1e-6)
            {
                // Accepted as the rotation it stands for (tf2 and rviz normalise too); a note for those who debug.
                ROS_DEBUG_NAMED("gafro_ros", "%s: a quaternion of norm %g, normalised", field, n);
            }
            return gafro::Rotor<double>(Eigen::Quaterniond(x(0) / n, x(1) / n, x(2) / n, x(3) / n));
        }

        geometry_msgs::Quaternion quaternionMsg(const gafro::Rotor<double> &rotor)
        {
            const Eigen::Quaterniond q = rotor.quaternion();
            return tf2::toMsg(q);
        }
    }  // namespace

    gafro_msgs::Point toMsg(const gafro::Point<double> &point)
    {
        gafro_msgs::Point message;
        message.position = pointMsg(point.getEuclideanPoint());
        return message;
    }

    void fromMsg(const gafro_msgs::Point &message, gafro::Point<double> &point)
    {
        point = built("gafro_msgs/Point", [&] { return gafro::Point<double>(finiteVector(message.position, "gafro_msgs/Point.position")); });
    }

    gafro_msgs::PointPair toMsg(const gafro::PointPair<double> &point_pair)
    {
        std::pair<gafro::Point<double>, gafro::Point<double>> points;
        try
        {
            points = point_pair.getPoints();
        }
        catch (const std::domain_error &e)
        {
            throw std::domain_error(std::string(e.what()) + "; gafro_msgs/PointPair holds real pairs only: send it as a gafro_msgs/Multivector");
        }
        gafro_msgs::PointPair message;
        message.first = pointMsg(points.first.getEuclideanPoint());
        message.second = pointMsg(points.second.getEuclideanPoint());
        return message;
    }

    void fromMsg(const gafro_msgs::PointPair &message, gafro::PointPair<double> &point_pair)
    {
        const Vector3 a = finiteVector(message.first, "gafro_msgs/PointPair.first");
        const Vector3 b = finiteVector(message.second, "gafro_msgs/PointPair.second");
        if (a == b)
        {
            invalid("gafro_msgs/PointPair: first and second are the same point: a pair needs two distinct points");
        }
        point_pair = built("gafro_msgs/PointPair", [&] { return gafro::PointPair<double>(gafro::Point<double>(a), gafro::Point<double>(b)); });
    }

    gafro_msgs::Line toMsg(const gafro::Line<double> &line)
    {
        gafro_msgs::Line message;
        message.point = pointMsg(line.getClosestPointToOrigin());
        message.direction = vectorMsg(line.getDirection());
        return message;
    }

    void fromMsg(const gafro_msgs::Line &message, gafro::Line<double> &line)
    {
        const Vector3 p = finiteVector(message.point, "gafro_msgs/Line.point");
        line = built("gafro_msgs/Line", [&] { return gafro::Line<double>::fromPointAndDirection(p, unitVector(message.direction, "gafro_msgs/Line.direction")); });
    }

    gafro_msgs::Circle toMsg(const gafro::Circle<double> &circle)
    {
        gafro_msgs::Circle message;
        message.center = pointMsg(circle.getCenter());
        message.normal = vectorMsg(circle.getNormal());
        message.radius = signedRadius(circle.getSquaredRadius());
        return message;
    }

    void fromMsg(const gafro_msgs::Circle &message, gafro::Circle<double> &circle)
    {
        const Vector3 c = finiteVector(message.center, "gafro_msgs/Circle.center");
        const Vector3 n = unitVector(message.normal, "gafro_msgs/Circle.normal");
        const double r = finite(message.radius, "gafro_msgs/Circle.radius");
        circle = built("gafro_msgs/Circle", [&] { return gafro::Circle<double>::fromCenterNormalAndSquaredRadius(c, n, squaredRadius(r)); });
    }

    gafro_msgs::Plane toMsg(const gafro::Plane<double> &plane)
    {
        gafro_msgs::Plane message;
        message.normal = vectorMsg(plane.getNormal());
        message.distance = plane.getDistance();
        return message;
    }

    void fromMsg(const gafro_msgs::Plane &message, gafro::Plane<double> &plane)
    {
        // The points x with normal . x = distance, for a normal of any non-zero length: the same plane as
        // (normal, distance) / |normal| (the length computed without under- or overflow).
        const Vector3 n = unitVector(message.normal, "gafro_msgs/Plane.normal");
        const Vector3 raw(message.normal.x, message.normal.y, message.normal.z);
        const double largest = raw.cwiseAbs().maxCoeff();
        const double distance = finite(message.distance, "gafro_msgs/Plane.distance") / largest / (raw / largest).norm();
        if (!std::isfinite(distance))
        {
            invalid("gafro_msgs/Plane: distance / |normal| is not finite (" + std::to_string(message.distance) +
                    " over a normal of length below 1e-300): the plane is too far from the origin");
        }
        plane = built("gafro_msgs/Plane", [&] { return gafro::Plane<double>::fromNormalAndDistance(n, distance); });
    }

    gafro_msgs::Sphere toMsg(const gafro::Sphere<double> &sphere)
    {
        gafro_msgs::Sphere message;
        message.center = pointMsg(sphere.getCenter());
        message.radius = signedRadius(sphere.getSquaredRadius());
        return message;
    }

    void fromMsg(const gafro_msgs::Sphere &message, gafro::Sphere<double> &sphere)
    {
        const Vector3 c = finiteVector(message.center, "gafro_msgs/Sphere.center");
        const double r = finite(message.radius, "gafro_msgs/Sphere.radius");
        sphere = built("gafro_msgs/Sphere", [&] { return gafro::Sphere<double>::fromCenterAndSquaredRadius(c, squaredRadius(r)); });
    }

    namespace detail
    {
        void checkMultivectorEntry(const gafro_msgs::Multivector &message, std::size_t k, std::uint32_t seen)
        {
            const int b = message.blades[k];
            if (b > 31)
            {
                invalid("gafro_msgs/Multivector: blades[" + std::to_string(k) + "] is " + std::to_string(b) +
                        ": expected a blade bitmask in [0, 31] (e0 = 1, e1 = 2, e2 = 4, e3 = 8, ei = 16)");
            }
            if ((seen >> b) & 1u)
            {
                invalid("gafro_msgs/Multivector: blades[" + std::to_string(k) + "] lists blade " + std::to_string(b) + " a second time");
            }
            if (!std::isfinite(message.values[k]))
            {
                invalid("gafro_msgs/Multivector: values[" + std::to_string(k) + "] is " + std::to_string(message.values[k]) +
                        ": expected a finite number");
            }
        }

        void multivectorLengthMismatch(const gafro_msgs::Multivector &message)
        {
            invalid("gafro_msgs/Multivector: blades[] has " + std::to_string(message.blades.size()) + " entries and values[] " +
                    std::to_string(message.values.size()) + ": expected one value per blade");
        }

        void bladeNotInType(int blade)
        {
            invalid("gafro_msgs/Multivector: blades[] holds blade " + std::to_string(blade) +
                    " with a non-zero value, which the target type does not have");
        }
    }  // namespace detail

    Eigen::Matrix<double, 32, 1> coefficients(const gafro_msgs::Multivector &message)
    {
        if (message.blades.size() != message.values.size())
        {
            detail::multivectorLengthMismatch(message);
        }
        Eigen::Matrix<double, 32, 1> all = Eigen::Matrix<double, 32, 1>::Zero();
        std::uint32_t seen = 0;
        for (std::size_t k = 0; k < message.blades.size(); ++k)
        {
            detail::checkMultivectorEntry(message, k, seen);
            seen |= 1u << message.blades[k];
            all(message.blades[k]) = message.values[k];
        }
        return all;
    }

    geometry_msgs::Pose toMsg(const gafro::Motor<double> &motor)
    {
        geometry_msgs::Pose pose;
        pose.position = pointMsg(motor.getTranslation());
        pose.orientation = quaternionMsg(motor.getRotor());
        return pose;
    }

    geometry_msgs::Transform &toMsg(const gafro::Motor<double> &motor, geometry_msgs::Transform &transform)
    {
        transform.translation = vectorMsg(motor.getTranslation());
        transform.rotation = quaternionMsg(motor.getRotor());
        return transform;
    }

    void fromMsg(const geometry_msgs::Pose &message, gafro::Motor<double> &motor)
    {
        const Vector3 t = finiteVector(message.position, "geometry_msgs/Pose.position");
        motor = built("geometry_msgs/Pose", [&] {
            return gafro::Motor<double>(gafro::Translator<double>(t), rotorFromQuaternion(message.orientation, "geometry_msgs/Pose.orientation"));
        });
    }

    void fromMsg(const geometry_msgs::Transform &message, gafro::Motor<double> &motor)
    {
        const Vector3 t = finiteVector(message.translation, "geometry_msgs/Transform.translation");
        motor = built("geometry_msgs/Transform", [&] {
            return gafro::Motor<double>(gafro::Translator<double>(t), rotorFromQuaternion(message.rotation, "geometry_msgs/Transform.rotation"));
        });
    }

    geometry_msgs::Twist toMsg(const gafro::Twist<double> &twist)
    {
        geometry_msgs::Twist message;
        message.linear = vectorMsg(twist.linear());
        message.angular = vectorMsg(twist.angular());
        return message;
    }

    void fromMsg(const geometry_msgs::Twist &message, gafro::Twist<double> &twist)
    {
        twist = gafro::Twist<double>(finiteVector(message.angular, "geometry_msgs/Twist.angular"), finiteVector(message.linear, "geometry_msgs/Twist.linear"));
    }

    geometry_msgs::Wrench toMsg(const gafro::Wrench<double> &wrench)
    {
        geometry_msgs::Wrench message;
        message.force = vectorMsg(wrench.force());
        message.torque = vectorMsg(wrench.torque());
        return message;
    }

    void fromMsg(const geometry_msgs::Wrench &message, gafro::Wrench<double> &wrench)
    {
        wrench = gafro::Wrench<double>(finiteVector(message.torque, "geometry_msgs/Wrench.torque"), finiteVector(message.force, "geometry_msgs/Wrench.force"));
    }

}  // namespace gafro_ros
