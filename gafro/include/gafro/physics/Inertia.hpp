// Rigid-body inertia.
#pragma once

#include <Eigen/Core>
#include <gafro/algebra/cga/Motor.hpp>
#include <string>

namespace gafro
{
    /// Mass, centre of mass c (in the body frame) and inertia tensor about the centre of mass (body axes).
    template <class T>
    class Inertia
    {
      public:
        using Vector3 = Eigen::Matrix<T, 3, 1>;
        using Matrix3 = Eigen::Matrix<T, 3, 3>;

        /// Zero inertia (a massless body).
        Inertia();
        Inertia(const T &mass, const Vector3 &center_of_mass, const Matrix3 &tensor_about_center_of_mass);

        [[nodiscard]] const T &mass() const;
        [[nodiscard]] const Vector3 &centerOfMass() const;
        [[nodiscard]] const Matrix3 &tensorAboutCenterOfMass() const;

        /// The tensor about the frame origin, I_c + m (|c|^2 1 - c c^T).
        [[nodiscard]] Matrix3 tensorAboutOrigin() const;

        /// The same body described in the frame in which `pose` is this body frame's pose.
        [[nodiscard]] Inertia transformed(const Motor<T> &pose) const;

        /// Two rigidly joined bodies described in one frame.
        Inertia operator+(const Inertia &other) const;

        /// The 6x6 spatial inertia about the frame origin, acting on (angular, linear) velocities.
        [[nodiscard]] Eigen::Matrix<T, 6, 6> spatialMatrix() const;

        /// Throws std::invalid_argument naming `owner` when the mass is negative or not finite, the tensor
        /// is not symmetric, not positive semi-definite, or its principal moments break the triangle
        /// inequality (I1 + I2 >= I3).
        void validate(const std::string &owner) const;

      private:
        T mass_;
        Vector3 center_;
        Matrix3 tensor_;
    };

}  // namespace gafro
