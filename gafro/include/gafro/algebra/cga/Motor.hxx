#pragma once

#include <cmath>
#include <gafro/algebra/cga/MotorKernels.hpp>
#include <gafro/algebra/cga/Motor.hpp>
#include <gafro/algebra/cga/Rotor.hxx>
#include <gafro/algebra/cga/Translator.hxx>
#include <stdexcept>

namespace gafro
{
    namespace detail
    {
        template <class T>
        Eigen::Matrix<T, 3, 3> hat(const Eigen::Matrix<T, 3, 1> &v)
        {
            Eigen::Matrix<T, 3, 3> m;
            m << T(0), -v.z(), v.y(), v.z(), T(0), -v.x(), -v.y(), v.x(), T(0);
            return m;
        }

        /// Coefficients of the SO(3) and SE(3) series, each with its Taylor branch near zero.
        template <class T>
        struct ScrewCoefficients
        {
            T a;   // (1 - cos t) / t^2
            T b;   // (t - sin t) / t^3
            T c;   // (1 - (t / 2) cot(t / 2)) / t^2
            T q2;  // (t^2 + 2 cos t - 2) / (2 t^4)
            T q3;  // (2 t - 3 sin t + t cos t) / (2 t^5)

            explicit ScrewCoefficients(const T &theta2)
            {
                using std::cos;
                using std::sin;
                using std::sqrt;
                if (valueOf(theta2) < Tolerance<T>::seriesAngle() * Tolerance<T>::seriesAngle())
                {
                    const T t4 = theta2 * theta2;
                    const T t6 = t4 * theta2;
                    a = T(1) / T(2) - theta2 / T(24) + t4 / T(720) - t6 / T(40320);
                    b = T(1) / T(6) - theta2 / T(120) + t4 / T(5040) - t6 / T(362880);
                    c = T(1) / T(12) + theta2 / T(720) + t4 / T(30240) + t6 / T(1209600);
                    q2 = T(1) / T(24) - theta2 / T(720) + t4 / T(40320) - t6 / T(3628800);
                    q3 = T(1) / T(120) - theta2 / T(2520) + t4 / T(120960) - t6 / T(9979200);
                }
                else
                {
                    const T t = sqrt(theta2);
                    const T s = sin(t);
                    const T co = cos(t);
                    // Two divisions instead of six: 1 / t = t / t^2, and the powers of 1 / t^2.
                    const T inverse2 = T(1) / theta2;
                    const T inverse_t = t * inverse2;
                    const T half_inverse4 = T(0.5) * inverse2 * inverse2;
                    a = (T(1) - co) * inverse2;
                    b = (t - s) * inverse2 * inverse_t;
                    c = (T(1) - T(0.5) * t * s / (T(1) - co)) * inverse2;
                    q2 = (theta2 + T(2) * co - T(2)) * half_inverse4;
                    q3 = (T(2) * t - T(3) * s + t * co) * half_inverse4 * inverse_t;
                }
            }
        };

        /// Left Jacobian of SO(3), I + a [w] + b [w]^2.
        template <class T>
        Eigen::Matrix<T, 3, 3> so3LeftJacobian(const Eigen::Matrix<T, 3, 3> &w, const ScrewCoefficients<T> &k)
        {
            return Eigen::Matrix<T, 3, 3>::Identity() + k.a * w + k.b * w * w;
        }

        /// The coupling block Q(rho, phi) of the SE(3) left Jacobian (Barfoot and Furgale, IEEE T-RO 2014),
        ///   Q = [r]/2 + b ([w][r] + [r][w] + [w][r][w]) + q2 ([w]^2[r] + [r][w]^2 - 3 [w][r][w])
        ///       + q3 ([w][r][w]^2 + [w]^2[r][w]),
        /// with the products of skew matrices in closed form (c = w.r, u = w x r): [w][r] = r w^T - c I,
        /// [r][w] = w r^T - c I, [w][r][w] = -c [w], [w]^2[r] = u w^T - c [w], [r][w]^2 = -w u^T - c [w] and
        /// [w][r][w]^2 = [w]^2[r][w] = -c [w]^2: outer products instead of seven 3x3 matrix products.
        template <class T>
        Eigen::Matrix<T, 3, 3> se3Coupling(const Eigen::Matrix<T, 3, 1> &r, const Eigen::Matrix<T, 3, 1> &w, const ScrewCoefficients<T> &k)
        {
            const T c = w.dot(r);
            const Eigen::Matrix<T, 3, 1> u = w.cross(r);
            const Eigen::Matrix<T, 3, 3> hw = hat<T>(w);
            Eigen::Matrix<T, 3, 3> q = T(0.5) * hat<T>(r);
            q.noalias() += k.b * (r * w.transpose() + w * r.transpose());
            q.noalias() += k.q2 * (u * w.transpose() - w * u.transpose());
            q.noalias() -= (T(2) * k.q3 * c) * (w * w.transpose());
            q += (k.q2 * c - k.b * c) * hw;
            q.diagonal().array() += T(2) * k.q3 * c * w.squaredNorm() - T(2) * k.b * c;
            return q;
        }

        /// The translation t = -2 U ~R of a unit motor M = R + U ei with coefficients m = (s, b12, b13, b23,
        /// u1, u2, u3, u0): the vector part of U ~R written out (scalar code: no temporaries in memory).
        template <class T>
        GAFRO_ALWAYS_INLINE void motorTranslation(const T *m, T &x, T &y, T &z)
        {
            const T &s = m[0], &b12 = m[1], &b13 = m[2], &b23 = m[3], &u1 = m[4], &u2 = m[5], &u3 = m[6], &u0 = m[7];
            x = T(-2) * (s * u1 + b12 * u2 + b13 * u3 + b23 * u0);
            y = T(-2) * (s * u2 - b12 * u1 + b23 * u3 - b13 * u0);
            z = T(-2) * (s * u3 - b13 * u1 - b23 * u2 + b12 * u0);
        }

        /// atan for floating-point scalars; Eigen's AutoDiffScalar offers only atan2.
        template <class T>
        T arctan(const T &x)
        {
            if constexpr (std::is_floating_point_v<T>)
            {
                return std::atan(x);
            }
            else
            {
                using std::atan2;
                return atan2(x, T(1));
            }
        }

        /// Generator coordinates (e12, e13, e23, e1i, e2i, e3i) to twist coordinates (v, w).
        template <class T>
        Eigen::Matrix<T, 6, 6> generatorToTwist()
        {
            Eigen::Matrix<T, 6, 6> p = Eigen::Matrix<T, 6, 6>::Zero();
            p(0, 3) = p(1, 4) = p(2, 5) = T(1);
            p(3, 2) = T(1);
            p(4, 1) = T(-1);
            p(5, 0) = T(1);
            return p;
        }
    }  // namespace detail

    template <class T>
    Motor<T>::Generator::Generator(const T &e12, const T &e13, const T &e23, const T &e1i, const T &e2i, const T &e3i)
      : GBase((typename GBase::Parameters() << e12, e13, e23, e1i, e2i, e3i).finished())
    {}

    template <class T>
    Motor<T>::Motor() : Base((typename Base::Parameters() << T(1), T(0), T(0), T(0), T(0), T(0), T(0), T(0)).finished())
    {}

    template <class T>
    Motor<T>::Motor(const Translator<T> &translator, const Rotor<T> &rotor) : Base(translator * rotor)
    {}

    template <class T>
    Motor<T>::Motor(const Rotor<T> &rotor) : Base(rotor)
    {}

    template <class T>
    Motor<T>::Motor(const Translator<T> &translator) : Base(translator)
    {}

    template <class T>
    Motor<T>::Motor(const Eigen::Transform<T, 3, Eigen::Isometry> &transform)
      : Motor(Translator<T>(Eigen::Matrix<T, 3, 1>(transform.translation())), Rotor<T>(Eigen::Quaternion<T>(transform.linear())))
    {}

    template <class T>
    Motor<T>::Motor(const Eigen::Matrix<T, 4, 4> &matrix)
    {
        using std::abs;
        const Eigen::Matrix<T, 3, 3> r = matrix.template topLeftCorner<3, 3>();
        const auto error = valueOf(T((r.transpose() * r - Eigen::Matrix<T, 3, 3>::Identity()).cwiseAbs().maxCoeff()));
        const auto row = valueOf(T((matrix.template bottomRows<1>() - Eigen::Matrix<T, 1, 4>(T(0), T(0), T(0), T(1))).cwiseAbs().maxCoeff()));
        const auto tolerance = Tolerance<T>::degenerate();
        if (error > tolerance || valueOf(T(r.determinant())) < 0 || row > tolerance)
        {
            throw std::invalid_argument("Motor(Matrix4): not a rigid transformation (|R^T R - I| = " + std::to_string(error) +
                                        ", det R = " + std::to_string(valueOf(T(r.determinant()))) +
                                        ", last row off (0, 0, 0, 1) by " + std::to_string(row) + ")");
        }
        *this = Motor(Translator<T>(Eigen::Matrix<T, 3, 1>(matrix.template topRightCorner<3, 1>())),
                      Rotor<T>(Eigen::Quaternion<T>(r)));
    }

    template <class T>
    Rotor<T> Motor<T>::getRotor() const
    {
        return Rotor<T>(typename Rotor<T>::Parameters(this->vector().template head<4>()));
    }

    template <class T>
    Eigen::Matrix<T, 3, 1> Motor<T>::getTranslation() const
    {
        // M = R + U ei with U = -0.5 t R, so t = -2 U ~R.
        Eigen::Matrix<T, 3, 1> t;
        detail::motorTranslation(this->vector().data(), t.x(), t.y(), t.z());
        return t;
    }

    template <class T>
    Translator<T> Motor<T>::getTranslator() const
    {
        return Translator<T>(getTranslation());
    }

    template <class T>
    Eigen::Matrix<T, 4, 4> Motor<T>::toTransformationMatrix() const
    {
        Eigen::Matrix<T, 4, 4> m = Eigen::Matrix<T, 4, 4>::Identity();
        m.template topLeftCorner<3, 3>() = getRotor().toRotationMatrix();
        m.template topRightCorner<3, 1>() = getTranslation();
        return m;
    }

    template <class T>
    Eigen::Transform<T, 3, Eigen::Isometry> Motor<T>::toIsometry() const
    {
        return Eigen::Transform<T, 3, Eigen::Isometry>(toTransformationMatrix());
    }

    template <class T>
    Motor<T> Motor<T>::exp(const Generator &generator)
    {
        const auto &g = generator.vector();
        const Eigen::Matrix<T, 3, 1> w = ScrewLayout<T>::angular(g);
        const Eigen::Matrix<T, 3, 1> v = ScrewLayout<T>::linear(g);
        const detail::ScrewCoefficients<T> k(w.squaredNorm());
        const Eigen::Matrix<T, 3, 1> wv = w.cross(v);
        const Eigen::Matrix<T, 3, 1> t = v + k.a * wv + k.b * w.cross(wv);
        const Rotor<T> rotor = Rotor<T>::exp(typename Rotor<T>::Generator(g(0), g(1), g(2)));
        return Motor(Translator<T>(t), rotor);
    }

    template <class T>
    auto Motor<T>::log() const -> Generator
    {
        using std::sqrt;
        // Normalise to a unit motor with a non-negative scalar part (M and -M are the same motion).
        // Scalar locals throughout: an Eigen copy scaled in place stalls store forwarding.
        T m[8];
        for (int k = 0; k < 8; ++k)
        {
            m[k] = this->vector()(k);
        }
        const T n2 = m[0] * m[0] + m[1] * m[1] + m[2] * m[2] + m[3] * m[3];
        using std::abs;
        // For an (almost) unit motor, 1 / sqrt(n2) = 1.5 - 0.5 n2 up to (n2 - 1)^2: saves a square root
        // and a division on the common path.
        using std::isfinite;
        if (!(valueOf(n2) > 0) || !isfinite(valueOf(n2)))
        {
            throw std::domain_error("Motor::log: the rotor part (scalar, e12, e13, e23) is zero or not finite, so this is not a "
                                    "motion and has no logarithm");
        }
        T inverse = abs(valueOf(n2) - 1) < Tolerance<T>::degenerate() * 1e-1 ? T(T(1.5) - T(0.5) * n2) : T(T(1) / sqrt(n2));
        if (valueOf(m[0]) < 0)
        {
            inverse = -inverse;
        }
        for (int k = 0; k < 8; ++k)
        {
            m[k] *= inverse;
        }
        const T &w = m[0];
        const T s2 = m[1] * m[1] + m[2] * m[2] + m[3] * m[3];  // sin^2(theta / 2)
        T factor;                                              // theta / sin(theta / 2)
        T c;                                                   // (1 - (theta / 2) cot(theta / 2)) / theta^2
        const T limit = Tolerance<T>::seriesAngle() * T(0.5);
        if (valueOf(s2) < valueOf(T(limit * limit)))
        {
            // Series in sin^2(theta / 2) and theta^2; multiplications by the constants' reciprocals (their
            // rounding is far below the truncation error) instead of divisions.
            factor = T(2) * (T(1) + s2 * T(1.0 / 6.0) + s2 * s2 * T(3.0 / 40.0) + s2 * s2 * s2 * T(5.0 / 112.0));
            const T theta2 = factor * factor * s2;
            c = T(1.0 / 12.0) + theta2 * T(1.0 / 720.0) + theta2 * theta2 * T(1.0 / 30240.0) + theta2 * theta2 * theta2 * T(1.0 / 1209600.0);
        }
        else
        {
            const T s = sqrt(s2);
            // theta / 2 = atan2(s, w) with w >= 0; glibc's atan is several times faster than its atan2. One
            // division on either branch: below pi / 2, 1 / (s w) gives both s / w and 1 / s.
            T theta, inverse_s;
            if (valueOf(s) < valueOf(w))
            {
                const T r = T(1) / (s * w);
                inverse_s = w * r;
                theta = T(2) * detail::arctan(T(s2 * r));
            }
            else
            {
                inverse_s = T(1) / s;
                theta = T(M_PI) - T(2) * detail::arctan(T(w * inverse_s));
            }
            factor = theta * inverse_s;
            // cot(theta / 2) = w / s: no trigonometric call beyond the arctangent.
            c = (T(1) - T(0.5) * factor * w) / (theta * theta);
        }
        const T g12 = -factor * m[1], g13 = -factor * m[2], g23 = -factor * m[3];
        const T wx = g23, wy = -g13, wz = g12;  // rotation vector
        T tx, ty, tz;
        detail::motorTranslation(m, tx, ty, tz);
        // v = t - 0.5 w x t + c w x (w x t)
        const T ax = wy * tz - wz * ty, ay = wz * tx - wx * tz, az = wx * ty - wy * tx;
        const T bx = wy * az - wz * ay, by = wz * ax - wx * az, bz = wx * ay - wy * ax;
        return Generator(g12, g13, g23, tx - T(0.5) * ax + c * bx, ty - T(0.5) * ay + c * by, tz - T(0.5) * az + c * bz);
    }

    template <class T>
    auto Motor<T>::expJacobian(const Generator &generator) -> Jacobian
    {
        const Eigen::Matrix<T, 6, 6> p = detail::generatorToTwist<T>();
        const Eigen::Matrix<T, 6, 1> xi = p * generator.vector();
        // Right Jacobian J_r(xi) = J_l(-xi).
        const Eigen::Matrix<T, 3, 1> r = -xi.template head<3>();
        const Eigen::Matrix<T, 3, 1> wv = -xi.template tail<3>();
        const Eigen::Matrix<T, 3, 3> w = detail::hat<T>(wv);
        const detail::ScrewCoefficients<T> k(xi.template tail<3>().squaredNorm());
        Jacobian j = Jacobian::Zero();
        j.template topLeftCorner<3, 3>() = detail::so3LeftJacobian(w, k);
        j.template bottomRightCorner<3, 3>() = j.template topLeftCorner<3, 3>();
        j.template topRightCorner<3, 3>() = detail::se3Coupling<T>(r, wv, k);
        return p.transpose() * j * p;
    }

    template <class T>
    auto Motor<T>::logJacobian() const -> Jacobian
    {
        return logJacobian(log());
    }

    template <class T>
    auto Motor<T>::logJacobian(const Generator &generator) -> Jacobian
    {
        // xi = P g with P the signed permutation of generatorToTwist: xi_k = sign(k) g_source(k).
        constexpr int source[6] = { 3, 4, 5, 2, 1, 0 };
        constexpr int sign[6] = { 1, 1, 1, 1, -1, 1 };
        Eigen::Matrix<T, 6, 1> xi;
        for (int k = 0; k < 6; ++k)
        {
            xi(k) = T(sign[k]) * generator.vector()(source[k]);
        }
        const Eigen::Matrix<T, 3, 1> r = -xi.template head<3>();
        const Eigen::Matrix<T, 3, 1> wv = -xi.template tail<3>();
        const Eigen::Matrix<T, 3, 3> w = detail::hat<T>(wv);
        const detail::ScrewCoefficients<T> k(xi.template tail<3>().squaredNorm());
        // Inverse of the SO(3) left Jacobian: I - [w] / 2 + c [w]^2.
        const Eigen::Matrix<T, 3, 3> inverse = Eigen::Matrix<T, 3, 3>::Identity() - T(0.5) * w + k.c * w * w;
        Jacobian j = Jacobian::Zero();
        j.template topLeftCorner<3, 3>() = inverse;
        j.template bottomRightCorner<3, 3>() = inverse;
        j.template topRightCorner<3, 3>() = -inverse * detail::se3Coupling<T>(r, wv, k) * inverse;
        // P^T j P by reindexing: (P^T j P)(a, b) = sign(a) sign(b) j(row(a), row(b)), row the inverse of source.
        constexpr int row[6] = { 5, 4, 3, 0, 1, 2 };
        constexpr int column_sign[6] = { 1, -1, 1, 1, 1, 1 };
        Jacobian out;
        for (int b = 0; b < 6; ++b)
        {
            for (int a = 0; a < 6; ++a)
            {
                out(a, b) = T(column_sign[a] * column_sign[b]) * j(row[a], row[b]);
            }
        }
        return out;
    }

    template <class T>
    Motor<T> Motor<T>::projected() const
    {
        using std::isfinite;
        using std::sqrt;
        Eigen::Matrix<T, 8, 1> m = this->vector();
        const T n2 = m.template head<4>().squaredNorm();
        if (!(valueOf(n2) > 0) || !isfinite(valueOf(n2)))
        {
            throw std::domain_error("Motor::projected: the rotor part (scalar, e12, e13, e23) is zero or not finite, so no motor is "
                                    "near this multivector");
        }
        m *= T(1) / sqrt(n2);
        // With r = (s, e12, e13, e23) and u = (e1i, e2i, e3i, e123i), the e123i part of M ~M is 2 (g . u) for
        // g = (-e23, e13, -e12, s). |g| = |r| = 1 after the scaling, so subtracting (g . u) g from u is the
        // orthogonal projection onto g . u = 0, and it leaves the rotor part unchanged.
        const T g[4] = { -m(3), m(2), -m(1), m(0) };
        const T c = g[0] * m(4) + g[1] * m(5) + g[2] * m(6) + g[3] * m(7);
        for (int k = 0; k < 4; ++k)
        {
            m(4 + k) -= c * g[k];
        }
        return Motor(m);
    }

    template <class T>
    template <class X>
        requires std::is_base_of_v<detail::MultivectorTag, X>
    GAFRO_ALWAYS_INLINE X Motor<T>::apply(const X &object) const
    {
        if constexpr (X::blade_mask == Point<T>::blade_mask)
        {
#if defined(GAFRO_VECTOR_KERNELS) && defined(__AVX__)
            if constexpr (std::is_same_v<T, double>)
            {
                X result;
                detail::MotorPointSandwichKernel::evaluate(this->vector().data(), object.vector().data(), result.vector().data());
                return result;
            }
            else
#endif
            {
                // Y = w e0 + y + h ei. R Y ~R = w e0 + R y ~R + h ei, then the translation by t gives
                // w e0 + (y' + w t) + (h + y'.t + 0.5 w t^2) ei. Written in scalars: Eigen temporaries here
                // cost store-forwarding stalls that triple the time.
                const auto &m = this->vector();
                const auto &p = object.vector();
                const T &s = m(0);
                const T qx = -m(3), qy = m(2), qz = -m(1);  // quaternion vector part of the rotor
                const T &yx = p(1), &yy = p(2), &yz = p(3);
                const T cx = T(2) * (qy * yz - qz * yy);
                const T cy = T(2) * (qz * yx - qx * yz);
                const T cz = T(2) * (qx * yy - qy * yx);
                const T rx = yx + s * cx + (qy * cz - qz * cy);
                const T ry = yy + s * cy + (qz * cx - qx * cz);
                const T rz = yz + s * cz + (qx * cy - qy * cx);
                T tx, ty, tz;
                detail::motorTranslation(m.data(), tx, ty, tz);
                const T &w = p(0);
                X result;  // written in place: a copy from a temporary vector would stall store forwarding
                auto &out = result.vector();
                out(0) = w;
                out(1) = rx + w * tx;
                out(2) = ry + w * ty;
                out(3) = rz + w * tz;
                out(4) = p(4) + (rx * tx + ry * ty + rz * tz) + T(0.5) * w * (tx * tx + ty * ty + tz * tz);
                return result;
            }
        }
        else
        {
            return Base::apply(object);
        }
    }

}  // namespace gafro
