// Conversions between gafro's objects and ROS messages, in the manner of tf2's toMsg/fromMsg.
#pragma once

#include <gafro/algebra/cga/Circle.hpp>
#include <gafro/algebra/cga/Line.hpp>
#include <gafro/algebra/cga/Motor.hpp>
#include <gafro/algebra/cga/Plane.hpp>
#include <gafro/algebra/cga/PointPair.hpp>
#include <gafro/algebra/cga/Sphere.hpp>
#include <gafro/physics/Twist.hpp>
#include <gafro_msgs/Circle.h>
#include <gafro_msgs/Line.h>
#include <gafro_msgs/Multivector.h>
#include <gafro_msgs/Plane.h>
#include <gafro_msgs/Point.h>
#include <gafro_msgs/PointPair.h>
#include <gafro_msgs/Sphere.h>
#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Transform.h>
#include <geometry_msgs/Twist.h>
#include <geometry_msgs/Wrench.h>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

/// Messages carry primitives in the normalised, readable form that gafro_msgs documents. toMsg writes
/// that form (it throws std::domain_error where the primitive has none: a flat circle, a point at
/// infinity, an imaginary point pair, which travel as a Multivector). fromMsg throws
/// std::invalid_argument naming the field for a NaN or infinite value, a zero direction, normal or
/// quaternion, or a multivector whose blades and values do not match; non-unit directions, normals and
/// quaternions are normalised.
namespace gafro_ros
{
    gafro_msgs::Point toMsg(const gafro::Point<double> &point);
    void fromMsg(const gafro_msgs::Point &message, gafro::Point<double> &point);

    gafro_msgs::PointPair toMsg(const gafro::PointPair<double> &point_pair);
    void fromMsg(const gafro_msgs::PointPair &message, gafro::PointPair<double> &point_pair);

    gafro_msgs::Line toMsg(const gafro::Line<double> &line);
    void fromMsg(const gafro_msgs::Line &message, gafro::Line<double> &line);

    gafro_msgs::Circle toMsg(const gafro::Circle<double> &circle);
    void fromMsg(const gafro_msgs::Circle &message, gafro::Circle<double> &circle);

    gafro_msgs::Plane toMsg(const gafro::Plane<double> &plane);
    void fromMsg(const gafro_msgs::Plane &message, gafro::Plane<double> &plane);

    gafro_msgs::Sphere toMsg(const gafro::Sphere<double> &sphere);
    void fromMsg(const gafro_msgs::Sphere &message, gafro::Sphere<double> &sphere);

    /// Any gafro multivector, exactly: its blades in storage order with their coefficients.
    template <int... blades>
    gafro_msgs::Multivector toMsg(const gafro::Multivector<double, blades...> &multivector);

    /// Into a typed gafro object: every blade of the message must be one of the type's, or have the value
    /// 0 (std::invalid_argument otherwise, naming the blade); blades the message does not list are 0.
    template <int... blades>
    void fromMsg(const gafro_msgs::Multivector &message, gafro::Multivector<double, blades...> &multivector);

    /// Checks a Multivector message (lengths equal, blades in [0, 31] and each once, values finite) and
    /// returns its 32 coefficients indexed by blade.
    Eigen::Matrix<double, 32, 1> coefficients(const gafro_msgs::Multivector &message);

    /// Motor <-> Pose and Transform (the pose of a frame is the motor that moves the parent frame onto it).
    geometry_msgs::Pose toMsg(const gafro::Motor<double> &motor);
    geometry_msgs::Transform &toMsg(const gafro::Motor<double> &motor, geometry_msgs::Transform &transform);
    void fromMsg(const geometry_msgs::Pose &message, gafro::Motor<double> &motor);
    void fromMsg(const geometry_msgs::Transform &message, gafro::Motor<double> &motor);

    /// Twist: geometry_msgs' linear is gafro's linear(), angular is angular(). Wrench: force and torque.
    geometry_msgs::Twist toMsg(const gafro::Twist<double> &twist);
    void fromMsg(const geometry_msgs::Twist &message, gafro::Twist<double> &twist);
    geometry_msgs::Wrench toMsg(const gafro::Wrench<double> &wrench);
    void fromMsg(const geometry_msgs::Wrench &message, gafro::Wrench<double> &wrench);

    // ------------------------------------------------------------------------------------------------

    template <int... blades>
    gafro_msgs::Multivector toMsg(const gafro::Multivector<double, blades...> &multivector)
    {
        gafro_msgs::Multivector message;
        message.blades = { static_cast<std::uint8_t>(blades)... };
        message.values.assign(multivector.vector().data(), multivector.vector().data() + sizeof...(blades));
        return message;
    }

    namespace detail
    {
        /// Throws std::invalid_argument for entry k of a Multivector message that is not a valid blade and
        /// value (`seen`: the blades of the entries before it).
        void checkMultivectorEntry(const gafro_msgs::Multivector &message, std::size_t k, std::uint32_t seen);
        [[noreturn]] void multivectorLengthMismatch(const gafro_msgs::Multivector &message);
        [[noreturn]] void bladeNotInType(int blade);
    }  // namespace detail

    template <int... blades>
    void fromMsg(const gafro_msgs::Multivector &message, gafro::Multivector<double, blades...> &multivector)
    {
        using Type = gafro::Multivector<double, blades...>;
        if (message.blades.size() != message.values.size())
        {
            detail::multivectorLengthMismatch(message);
        }
        // Storage index of each blade of the type, -1 for the others.
        static constexpr auto index = [] {
            std::array<int, 32> x{};
            x.fill(-1);
            int k = 0;
            ((x[blades] = k++), ...);
            return x;
        }();
        typename Type::Parameters parameters = Type::Parameters::Zero();
        std::uint32_t seen = 0;
        for (std::size_t k = 0; k < message.blades.size(); ++k)
        {
            const unsigned b = message.blades[k];
            const double v = message.values[k];
            if (b > 31 || ((seen >> b) & 1u) || !std::isfinite(v))
            {
                detail::checkMultivectorEntry(message, k, seen);
            }
            seen |= 1u << b;
            if (index[b] >= 0)
            {
                parameters(index[b]) = v;
            }
            else if (v != 0)
            {
                detail::bladeNotInType(static_cast<int>(b));
            }
        }
        multivector = Type(parameters);
    }

}  // namespace gafro_ros
