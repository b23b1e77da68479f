// Twists (spatial velocities) and wrenches (spatial forces).
#pragma once

#include <gafro/algebra/cga/Motor.hpp>

namespace gafro
{
    /// A twist as a bivector, in the blades of Motor::Generator: angular velocity w in
    /// (e23, -e13, e12) = (wx, wy, wz) and linear velocity v of the point at the frame origin in
    /// (e1i, e2i, e3i). Motor::exp of (dt times) a twist is the motion it generates.
    ///
    /// toEigen() is the 6-vector (w, v), angular first. ROS geometry_msgs/Twist and KDL::Twist order the
    /// same numbers linear first: use toLinearAngular() for them.
    template <class T>
    class Twist : public Multivector<T, blades::e12, blades::e13, blades::e23, blades::e1i, blades::e2i, blades::e3i>
    {
      public:
        using Base = Multivector<T, blades::e12, blades::e13, blades::e23, blades::e1i, blades::e2i, blades::e3i>;
        using Base::Base;
        Twist() = default;
        Twist(const Base &other) : Base(other)
        {}

        Twist(const Eigen::Matrix<T, 3, 1> &angular, const Eigen::Matrix<T, 3, 1> &linear);

        /// From (w, v), angular first.
        static Twist fromEigen(const Eigen::Matrix<T, 6, 1> &angular_linear);

        Eigen::Matrix<T, 3, 1> angular() const;
        Eigen::Matrix<T, 3, 1> linear() const;

        /// (w, v).
        Eigen::Matrix<T, 6, 1> toEigen() const;
        /// (v, w), the order of KDL::Twist and geometry_msgs/Twist.
        Eigen::Matrix<T, 6, 1> toLinearAngular() const;
    };

    /// A wrench as a bivector in the same layout as Twist: torque n about the frame origin in
    /// (e23, -e13, e12) and force f in (e1i, e2i, e3i). toEigen() is (n, f); KDL::Wrench and
    /// geometry_msgs/Wrench order force first: toLinearAngular().
    template <class T>
    class Wrench : public Multivector<T, blades::e12, blades::e13, blades::e23, blades::e1i, blades::e2i, blades::e3i>
    {
      public:
        using Base = Multivector<T, blades::e12, blades::e13, blades::e23, blades::e1i, blades::e2i, blades::e3i>;
        using Base::Base;
        Wrench() = default;
        Wrench(const Base &other) : Base(other)
        {}

        Wrench(const Eigen::Matrix<T, 3, 1> &torque, const Eigen::Matrix<T, 3, 1> &force);

        static Wrench fromEigen(const Eigen::Matrix<T, 6, 1> &torque_force);

        Eigen::Matrix<T, 3, 1> torque() const;
        Eigen::Matrix<T, 3, 1> force() const;

        /// (n, f).
        Eigen::Matrix<T, 6, 1> toEigen() const;
        /// (f, n).
        Eigen::Matrix<T, 6, 1> toLinearAngular() const;

        /// The same wrench expressed in the frame whose pose (in the current frame) is `frame`: the torque is
        /// taken about the new origin.
        Wrench expressedIn(const Motor<T> &frame) const;
    };

}  // namespace gafro
