// Rotors: rotations about axes through the origin.
#pragma once

#include <Eigen/Geometry>
#include <gafro/algebra/cga/ScrewLayout.hpp>
#include <gafro/algebra/cga/Versor.hpp>

namespace gafro
{
    /// R = cos(angle / 2) - sin(angle / 2) B for a unit Euclidean bivector B. B = e12 turns by +angle
    /// about +z, B = e23 about +x and B = -e13 about +y: the generator of a rotation about the unit axis
    /// n is B = n_z e12 - n_y e13 + n_x e23. As a quaternion, R = w - z e12 + y e13 - x e23.
    template <class T>
    class Rotor : public Versor<Rotor<T>, T, blades::scalar, blades::e12, blades::e13, blades::e23>
    {
      public:
        using Base = Versor<Rotor<T>, T, blades::scalar, blades::e12, blades::e13, blades::e23>;
        using Base::Base;
        /// From the Multivector of the same blades (inherited constructors do not cover it).
        Rotor(const Base &other) : Base(other)
        {}

        /// The Euclidean bivector b12 e12 + b13 e13 + b23 e23 of a rotation. As an argument of exp its
        /// norm is the angle.
        class Generator : public Multivector<T, blades::e12, blades::e13, blades::e23>
        {
          public:
            using GBase = Multivector<T, blades::e12, blades::e13, blades::e23>;
            using GBase::GBase;
            /// From the Multivector of the same blades (inherited constructors do not cover it).
            Generator(const GBase &other) : GBase(other)
            {}
            Generator() = default;
            Generator(const T &e12, const T &e13, const T &e23);
        };

        /// The identity.
        Rotor();

        /// cos(angle / 2) - sin(angle / 2) B / |B|; the identity when B = 0.
        Rotor(const Generator &bivector, const T &angle);

        explicit Rotor(const Eigen::Quaternion<T> &quaternion);

        /// Rotation by `angle` about `axis` (right hand), the axis normalised first.
        [[nodiscard]] static Rotor fromAxisAngle(const Eigen::Matrix<T, 3, 1> &axis, const T &angle);

        /// exp(-B / 2) = cos(|B| / 2) - sin(|B| / 2) B / |B|.
        [[nodiscard]] static Rotor exp(const Generator &generator);

        /// The generator B with exp(B) = +-R and angle |B| in [0, pi] (the shorter rotation; R and -R are
        /// the same rotation).
        [[nodiscard]] Generator log() const;

        /// Rotation angle in [0, pi].
        [[nodiscard]] T angle() const;

        [[nodiscard]] Eigen::Quaternion<T> quaternion() const;
        [[nodiscard]] Eigen::Matrix<T, 3, 3> toRotationMatrix() const;
    };

}  // namespace gafro
