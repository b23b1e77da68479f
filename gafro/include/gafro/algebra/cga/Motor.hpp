// Motors: rigid body motions.
#pragma once

#include <Eigen/Geometry>
#include <gafro/algebra/cga/Point.hpp>
#include <gafro/algebra/cga/Rotor.hpp>
#include <gafro/algebra/cga/ScrewLayout.hpp>
#include <gafro/algebra/cga/Translator.hpp>

namespace gafro
{
    /// M = T R: the rotation R followed by the translation T. Composition is the geometric product:
    /// (M1 * M2).apply(X) = M1.apply(M2.apply(X)), like the matrix product of their transforms.
    ///
    /// Exponential and logarithm are the screw-motion (SE(3) geodesic) maps. A generator
    /// g = (g12, g13, g23, g1i, g2i, g3i) (Motor::Generator, blades e12, e13, e23, e1i, e2i, e3i) maps to
    /// exp(g) = exp_GA(-g / 2). It corresponds to the twist (v, w) of se(3) with angular part
    /// w = (g23, -g13, g12) and linear part v = (g1i, g2i, g3i), and exp(g) is the motion of the matrix
    /// exponential of [[w]x, v; 0, 0]. Pure rotations and translations give the Rotor and Translator
    /// conventions: exp((a, 0, 0, 0, 0, 0)) = Rotor({1, 0, 0}, a) and exp((0, 0, 0, t)) = Translator(t).
    template <class T>
    class Motor : public Versor<Motor<T>, T, blades::scalar, blades::e12, blades::e13, blades::e23, blades::e1i, blades::e2i, blades::e3i,
                                blades::e123i>
    {
      public:
        using Base = Versor<Motor<T>, T, blades::scalar, blades::e12, blades::e13, blades::e23, blades::e1i, blades::e2i, blades::e3i,
                            blades::e123i>;
        using Base::Base;
        /// From the Multivector of the same blades (inherited constructors do not cover it).
        Motor(const Base &other) : Base(other)
        {}

        class Generator : public Multivector<T, blades::e12, blades::e13, blades::e23, blades::e1i, blades::e2i, blades::e3i>
        {
          public:
            using GBase = Multivector<T, blades::e12, blades::e13, blades::e23, blades::e1i, blades::e2i, blades::e3i>;
            using GBase::GBase;
            /// From the Multivector of the same blades (inherited constructors do not cover it).
            Generator(const GBase &other) : GBase(other)
            {}
            Generator() = default;
            Generator(const T &e12, const T &e13, const T &e23, const T &e1i, const T &e2i, const T &e3i);
        };

        /// 6x6 Jacobians in generator coordinates.
        using Jacobian = Eigen::Matrix<T, 6, 6>;

        /// The identity.
        Motor();
        Motor(const Translator<T> &translator, const Rotor<T> &rotor);
        explicit Motor(const Rotor<T> &rotor);
        explicit Motor(const Translator<T> &translator);
        explicit Motor(const Eigen::Transform<T, 3, Eigen::Isometry> &transform);

        /// From a homogeneous 4x4 matrix. Throws std::invalid_argument when its rotation block is not
        /// orthonormal with determinant 1 or its last row is not (0, 0, 0, 1).
        explicit Motor(const Eigen::Matrix<T, 4, 4> &matrix);

        [[nodiscard]] Rotor<T> getRotor() const;
        [[nodiscard]] Translator<T> getTranslator() const;
        [[nodiscard]] Eigen::Matrix<T, 3, 1> getTranslation() const;

        [[nodiscard]] Eigen::Matrix<T, 4, 4> toTransformationMatrix() const;
        [[nodiscard]] Eigen::Transform<T, 3, Eigen::Isometry> toIsometry() const;

        /// The screw-motion exponential of a generator (see the class comment).
        [[nodiscard]] static Motor exp(const Generator &generator);

        /// The generator g with exp(g) = M when M's scalar part is >= 0, and = -M (the same motion)
        /// otherwise; its rotation angle |(g12, g13, g23)| lies in [0, pi]. A motor that is not unit is
        /// normalised first. Throws std::domain_error when the rotor part (scalar, e12, e13, e23) is zero or
        /// not finite (no motion has it).
        [[nodiscard]] Generator log() const;

        /// The right Jacobian of exp: exp(g + d) = exp(g) * exp(J(g) d) to first order in d.
        [[nodiscard]] static Jacobian expJacobian(const Generator &generator);

        /// The Jacobian of log under right perturbation: log(M * exp(d)) = log(M) + J d to first order.
        /// It is the inverse of expJacobian(log()).
        [[nodiscard]] Jacobian logJacobian() const;

        /// logJacobian() from this motor's log(), when the caller has it already.
        [[nodiscard]] static Jacobian logJacobian(const Generator &generator);

        /// The unit motor nearest to this one: the rotor part (scalar, e12, e13, e23) scaled to unit norm,
        /// then the dual part (e1i, e2i, e3i, e123i) projected orthogonally onto the plane on which the e123i
        /// part of M ~M vanishes. Both conditions together make M ~M = 1 exactly in exact arithmetic;
        /// Multivector::normalized only divides by the scalar norm and leaves the e123i drift of long chains of
        /// products in place. Throws std::domain_error when the rotor part is zero or not finite.
        [[nodiscard]] Motor projected() const;

        /// M X ~M as X's type. Grade-1 objects (points, dual spheres and planes) take a closed form: rotate
        /// by the rotor, then translate (about 60 flops instead of a general double product).
        template <class X>
            requires std::is_base_of_v<detail::MultivectorTag, X>
        [[nodiscard]] GAFRO_ALWAYS_INLINE X apply(const X &object) const;
    };

}  // namespace gafro
