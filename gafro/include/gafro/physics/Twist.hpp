// Twists (spatial velocities) and wrenches (spatial forces).
#pragma once

#include <gafro/algebra/cga/Motor.hpp>
#include <gafro/algebra/cga/ScrewLayout.hpp>

namespace gafro
{
    /// A twist as a bivector, in the blades and layout of Motor::Generator (ScrewLayout): angular velocity w
    /// and linear velocity v of the point at the frame origin. Motor::exp of (dt times) a twist is the motion it generates.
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
        [[nodiscard]] static Twist fromEigen(const Eigen::Matrix<T, 6, 1> &angular_linear);

        [[nodiscard]] Eigen::Matrix<T, 3, 1> angular() const;
        [[nodiscard]] Eigen::Matrix<T, 3, 1> linear() const;

        /// (w, v).
        [[nodiscard]] Eigen::Matrix<T, 6, 1> toEigen() const;
        /// (v, w), the order of KDL::Twist and geometry_msgs/Twist.
        [[nodiscard]] Eigen::Matrix<T, 6, 1> toLinearAngular() const;
    };

    /// A wrench as a bivector in the same layout as Twist (ScrewLayout): torque n about the frame origin and
    /// force f. toEigen() is (n, f); KDL::Wrench and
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

        [[nodiscard]] static Wrench fromEigen(const Eigen::Matrix<T, 6, 1> &torque_force);

        [[nodiscard]] Eigen::Matrix<T, 3, 1> torque() const;
        [[nodiscard]] Eigen::Matrix<T, 3, 1> force() const;

        /// (n, f).
        [[nodiscard]] Eigen::Matrix<T, 6, 1> toEigen() const;
        /// (f, n).
        [[nodiscard]] Eigen::Matrix<T, 6, 1> toLinearAngular() const;

        /// The same wrench expressed in the frame whose pose (in the current frame) is `frame`: the torque is
        /// taken about the new origin.
        [[nodiscard]] Wrench expressedIn(const Motor<T> &frame) const;
    };

}  // namespace gafro
