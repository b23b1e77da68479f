// Rigid-body inertia.
#pragma once

#include <Eigen/Core>
#include <gafro/algebra/cga/Motor.hpp>
#include <string>

namespace gafro
{
    /// What a robot-file loader does with an inertia tensor whose principal moments break positive
    /// semi-definiteness or the triangle inequality by a slight amount (Tolerance::slightInertiaViolation;
    /// larger violations, negative masses and non-finite values are always errors).
    enum class InertiaPolicy
    {
        /// Accept the tensor as written and report a warning (the default: as Pinocchio and KDL load such files).
        warn,
        /// Refuse the file (as System::finalize does for a system built in code).
        strict,
        /// Replace the principal moments by their mean (MuJoCo's balanceinertia) and report a warning.
        balance,
        /// For kinematics only (inverse kinematics, conversion of the geometry): any invalid tensor, slight or
        /// not, is dropped (the link loads without inertia) with a warning; slight ones are kept as warn does.
        ignore
    };

    const char *toString(InertiaPolicy policy);

    /// What Inertia::diagnose finds.
    struct InertiaDiagnosis
    {
        enum class Severity
        {
            valid,
            slight,  // a violation within Tolerance::slightInertiaViolation
            invalid
        };
        Severity severity = Severity::valid;
        /// Empty when valid, else what is wrong, with the values ("the principal moments (...) break ...").
        std::string problem;
    };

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
        /// With `accept_slight`, a slight violation (InertiaDiagnosis::Severity::slight) is accepted.
        void validate(const std::string &owner, bool accept_slight = false) const;

        /// Classifies the inertia (see InertiaDiagnosis); never throws.
        [[nodiscard]] InertiaDiagnosis diagnose() const;

        /// The same mass and centre, the tensor's principal moments replaced by their mean where they break the
        /// triangle inequality or positive semi-definiteness (MuJoCo's balanceinertia); a valid inertia unchanged.
        [[nodiscard]] Inertia balanced() const;

      private:
        T mass_;
        Vector3 center_;
        Matrix3 tensor_;
    };

}  // namespace gafro
