#pragma once

#include <cmath>
#include <gafro/robot/algorithm/RigidBodyModel.hpp>

namespace gafro::detail
{
    template <class T>
    Eigen::Matrix<T, 3, 3> skew(const Eigen::Matrix<T, 3, 1> &v)
    {
        Eigen::Matrix<T, 3, 3> m;
        m << T(0), -v.z(), v.y(), v.z(), T(0), -v.x(), -v.y(), v.x(), T(0);
        return m;
    }

    template <class T>
    GAFRO_ALWAYS_INLINE Vector6<T> SpatialTransform<T>::applyMotion(const Vector6<T> &m) const
    {
        Vector6<T> out;
        const Eigen::Matrix<T, 3, 1> w = m.template head<3>();
        out.template head<3>() = E * w;
        out.template tail<3>() = E * (m.template tail<3>() - r.cross(w));
        return out;
    }

    template <class T>
    GAFRO_ALWAYS_INLINE Vector6<T> SpatialTransform<T>::applyTransposeForce(const Vector6<T> &f) const
    {
        Vector6<T> out;
        const Eigen::Matrix<T, 3, 1> force = E.transpose() * f.template tail<3>();
        out.template head<3>() = E.transpose() * f.template head<3>() + r.cross(force);
        out.template tail<3>() = force;
        return out;
    }

    template <class T>
    Matrix6<T> SpatialTransform<T>::applyTransposeInertia(const Matrix6<T> &inertia) const
    {
        Matrix6<T> x = Matrix6<T>::Zero();
        x.template topLeftCorner<3, 3>() = E;
        x.template bottomRightCorner<3, 3>() = E;
        x.template bottomLeftCorner<3, 3>() = -E * skew<T>(r);
        return x.transpose() * inertia * x;
    }

    template <class T>
    GAFRO_ALWAYS_INLINE Vector6<T> crossMotion(const Vector6<T> &v, const Vector6<T> &m)
    {
        const Eigen::Matrix<T, 3, 1> w = v.template head<3>(), u = v.template tail<3>();
        Vector6<T> out;
        out.template head<3>() = w.cross(Eigen::Matrix<T, 3, 1>(m.template head<3>()));
        out.template tail<3>() = w.cross(Eigen::Matrix<T, 3, 1>(m.template tail<3>())) + u.cross(Eigen::Matrix<T, 3, 1>(m.template head<3>()));
        return out;
    }

    template <class T>
    GAFRO_ALWAYS_INLINE Vector6<T> crossForce(const Vector6<T> &v, const Vector6<T> &f)
    {
        const Eigen::Matrix<T, 3, 1> w = v.template head<3>(), u = v.template tail<3>();
        Vector6<T> out;
        out.template head<3>() = w.cross(Eigen::Matrix<T, 3, 1>(f.template head<3>())) + u.cross(Eigen::Matrix<T, 3, 1>(f.template tail<3>()));
        out.template tail<3>() = w.cross(Eigen::Matrix<T, 3, 1>(f.template tail<3>()));
        return out;
    }

    template <class T>
    GAFRO_ALWAYS_INLINE Vector6<T> RigidInertia<T>::operator*(const Vector6<T> &v) const
    {
        const Eigen::Matrix<T, 3, 1> w = v.template head<3>(), u = v.template tail<3>();
        Vector6<T> f;
        f.template head<3>() = rotational * w + h.cross(u);
        f.template tail<3>() = mass * u - h.cross(w);
        return f;
    }

    template <class T>
    GAFRO_ALWAYS_INLINE RigidInertia<T> RigidInertia<T>::toParent(const SpatialTransform<T> &x) const
    {
        // Child origin at p = r in the parent, child axes R = E^T: I' = R I R^T - m [p]^2 - [p][Rh] - [Rh][p].
        const Eigen::Matrix<T, 3, 3> r = x.E.transpose();
        const Eigen::Matrix<T, 3, 1> rh = r * h;
        const Eigen::Matrix<T, 3, 3> px = skew<T>(x.r), rhx = skew<T>(rh);
        RigidInertia out;
        out.mass = mass;
        out.h = rh + mass * x.r;
        out.rotational = r * rotational * x.E - mass * px * px - px * rhx - rhx * px;
        return out;
    }

    template <class T>
    RigidInertia<T> &RigidInertia<T>::operator+=(const RigidInertia &other)
    {
        mass += other.mass;
        h += other.h;
        rotational += other.rotational;
        return *this;
    }

    template <class T>
    GAFRO_ALWAYS_INLINE RigidInertia<T> rigidInertiaOf(const Body<T> &b)
    {
        RigidInertia<T> i;
        i.mass = b.mass;
        i.h = b.first_moment;
        i.rotational = b.rotational;
        return i;
    }

    /// X^T I X for a general symmetric 6x6 I = [A B; B^T C], by 3x3 blocks: X = diag(E, E) [1 0; -[r] 1], so with
    /// A', B', C' the blocks rotated by E the result is [A' - B'[r] + [r](B'^T - C'[r]), B' + [r]C'; B'^T - C'[r], C'].
    template <class T>
    Matrix6<T> articulatedToParent(const SpatialTransform<T> &x, const Matrix6<T> &i)
    {
        const Eigen::Matrix<T, 3, 3> a = x.E.transpose() * i.template topLeftCorner<3, 3>() * x.E;
        const Eigen::Matrix<T, 3, 3> b = x.E.transpose() * i.template topRightCorner<3, 3>() * x.E;
        const Eigen::Matrix<T, 3, 3> c = x.E.transpose() * i.template bottomRightCorner<3, 3>() * x.E;
        const Eigen::Matrix<T, 3, 3> rx = skew<T>(x.r);
        const Eigen::Matrix<T, 3, 3> lower = b.transpose() - c * rx;
        Matrix6<T> out;
        out.template topLeftCorner<3, 3>() = a - b * rx + rx * lower;
        out.template topRightCorner<3, 3>() = b + rx * c;
        out.template bottomLeftCorner<3, 3>() = lower;
        out.template bottomRightCorner<3, 3>() = c;
        return out;
    }

    template <class T>
    GAFRO_ALWAYS_INLINE Vector6<T> motionSubspace(const Body<T> &body)
    {
        Vector6<T> s = Vector6<T>::Zero();
        if (body.type == JointType::prismatic)
        {
            s.template tail<3>() = body.axis;
        }
        else
        {
            s.template head<3>() = body.axis;
        }
        return s;
    }

    template <class T, int N>
    void RigidBodyModel<T, N>::prepare()
    {
        for (Body<T> &b : bodies)
        {
            b.origin_rotation = b.origin.getRotor().toRotationMatrix();
            b.origin_translation = b.origin.getTranslation();
            b.spatial_inertia = b.inertia.spatialMatrix();
            b.mass = b.inertia.mass();
            b.first_moment = b.inertia.mass() * b.inertia.centerOfMass();
            b.rotational = b.inertia.tensorAboutOrigin();
            b.axis_index = -1;
            for (int k = 0; k < 3; ++k)
            {
                if (b.type != JointType::prismatic && valueOf(b.axis(k)) == 1 && valueOf(T(b.axis.squaredNorm())) == 1)
                {
                    b.axis_index = k;
                }
            }
            // origin * Rotor(axis, q) = cos(q/2) origin + sin(q/2) origin * (-B) for the axis bivector B.
            const typename Rotor<T>::Generator generator(b.axis.z(), -b.axis.y(), b.axis.x());
            const Motor<T> minus_b(Multivector<T, blades::scalar, blades::e12, blades::e13, blades::e23>(
              typename Multivector<T, blades::scalar, blades::e12, blades::e13, blades::e23>::Parameters(T(0), -generator.vector()(0),
                                                                                                           -generator.vector()(1),
                                                                                                           -generator.vector()(2))));
            b.rotation_generator = Motor<T>(b.origin * minus_b);
        }
    }

    template <class T, int N>
    GAFRO_ALWAYS_INLINE SpatialTransform<T> RigidBodyModel<T, N>::jointTransform(int i, const T &q) const
    {
        using std::cos;
        using std::sin;
        const Body<T> &b = bodies[i];
        SpatialTransform<T> x;
        if (b.type == JointType::prismatic)
        {
            x.E = b.origin_rotation.transpose();
            x.r = b.origin_translation + b.origin_rotation * (b.axis * q);
        }
        else if (b.axis_index >= 0)
        {
            // Rotation about a coordinate axis: two columns of the origin rotation mix, one stays.
            const T c = cos(q), s = sin(q);
            const int i = (b.axis_index + 1) % 3, j = (b.axis_index + 2) % 3;
            Eigen::Matrix<T, 3, 3> rotation;
            rotation.col(b.axis_index) = b.origin_rotation.col(b.axis_index);
            rotation.col(i) = c * b.origin_rotation.col(i) + s * b.origin_rotation.col(j);
            rotation.col(j) = c * b.origin_rotation.col(j) - s * b.origin_rotation.col(i);
            x.E = rotation.transpose();
            x.r = b.origin_translation;
        }
        else
        {
            // Rodrigues: R(a, q) = I + sin q [a] + (1 - cos q) [a]^2.
            const Eigen::Matrix<T, 3, 3> k = skew<T>(b.axis);
            const Eigen::Matrix<T, 3, 3> rotation = Eigen::Matrix<T, 3, 3>::Identity() + sin(q) * k + (T(1) - cos(q)) * k * k;
            x.E = (b.origin_rotation * rotation).transpose();
            x.r = b.origin_translation;
        }
        return x;
    }

    template <class T, int N>
    GAFRO_ALWAYS_INLINE Motor<T> RigidBodyModel<T, N>::jointMotor(int i, const T &q) const
    {
        using std::cos;
        using std::sin;
        const Body<T> &b = bodies[i];
        if (b.type == JointType::prismatic)
        {
            return Motor<T>(Translator<T>(Eigen::Matrix<T, 3, 1>(b.origin_rotation * (b.axis * q) + b.origin_translation)) * b.origin.getRotor());
        }
        const T c = cos(T(0.5) * q), s = sin(T(0.5) * q);
        return Motor<T>(typename Motor<T>::Parameters(c * b.origin.vector() + s * b.rotation_generator.vector()));
    }

    template <class T, int N>
    BodyArray<Vector6<T>, N> RigidBodyModel<T, N>::makeForces() const
    {
        BodyArray<Vector6<T>, N> f;
        if constexpr (N == Eigen::Dynamic)
        {
            f.resize(bodies.size());
        }
        for (auto &x : f)
        {
            x.setZero();
        }
        return f;
    }

    template <class T, int N>
    auto RigidBodyModel<T, N>::inverseDynamics(const Vector &q, const Vector &dq, const Vector &ddq, const Eigen::Matrix<T, 3, 1> &gravity,
                                               const BodyArray<Vector6<T>, N> *external) const -> Vector
    {
        const int n = size();
        BodyArray<SpatialTransform<T>, N> x;
        BodyArray<Vector6<T>, N> v, a, f;
        if constexpr (N == Eigen::Dynamic)
        {
            x.resize(n);
            v.resize(n);
            a.resize(n);
            f.resize(n);
        }
        Vector6<T> base_acceleration = Vector6<T>::Zero();
        base_acceleration.template tail<3>() = -gravity;
        for (int i = 0; i < n; ++i)
        {
            const Body<T> &b = bodies[i];
            x[i] = jointTransform(i, q(i));
            const Vector6<T> s = motionSubspace(b);
            const Vector6<T> vj = s * dq(i);
            if (b.parent < 0)
            {
                v[i] = vj;
                a[i] = x[i].applyMotion(base_acceleration) + s * ddq(i);
            }
            else
            {
                v[i] = x[i].applyMotion(v[b.parent]) + vj;
                a[i] = x[i].applyMotion(a[b.parent]) + s * ddq(i) + crossMotion(v[i], vj);
            }
            const RigidInertia<T> inertia = rigidInertiaOf(b);
            f[i] = inertia * a[i] + crossForce(v[i], Vector6<T>(inertia * v[i]));
            if (external)
            {
                f[i] -= (*external)[i];
            }
        }
        Vector tau(n);
        for (int i = n - 1; i >= 0; --i)
        {
            const Body<T> &b = bodies[i];
            tau(i) = motionSubspace(b).dot(f[i]);
            if (b.parent >= 0)
            {
                f[b.parent] += x[i].applyTransposeForce(f[i]);
            }
        }
        return tau;
    }

    template <class T, int N>
    auto RigidBodyModel<T, N>::forwardDynamics(const Vector &q, const Vector &dq, const Vector &tau, const Eigen::Matrix<T, 3, 1> &gravity,
                                               const BodyArray<Vector6<T>, N> *external) const -> Vector
    {
        const int n = size();
        BodyArray<SpatialTransform<T>, N> x;
        BodyArray<Vector6<T>, N> v, c, pa, u6, a;
        BodyArray<Matrix6<T>, N> ia;
        BodyArray<T, N> d, u;
        if constexpr (N == Eigen::Dynamic)
        {
            x.resize(n);
            v.resize(n);
            c.resize(n);
            pa.resize(n);
            u6.resize(n);
            a.resize(n);
            ia.resize(n);
            d.resize(n);
            u.resize(n);
        }
        for (int i = 0; i < n; ++i)
        {
            const Body<T> &b = bodies[i];
            x[i] = jointTransform(i, q(i));
            const Vector6<T> vj = motionSubspace(b) * dq(i);
            if (b.parent < 0)
            {
                v[i] = vj;
                c[i].setZero();
            }
            else
            {
                v[i] = x[i].applyMotion(v[b.parent]) + vj;
                c[i] = crossMotion(v[i], vj);
            }
            ia[i] = b.spatial_inertia;
            pa[i] = crossForce(v[i], Vector6<T>(rigidInertiaOf(b) * v[i]));
            if (external)
            {
                pa[i] -= (*external)[i];
            }
        }
        for (int i = n - 1; i >= 0; --i)
        {
            const Body<T> &b = bodies[i];
            const Vector6<T> s = motionSubspace(b);
            u6[i] = ia[i] * s;
            d[i] = s.dot(u6[i]);
            u[i] = tau(i) - s.dot(pa[i]);
            if (b.parent >= 0)
            {
                const Matrix6<T> articulated = ia[i] - u6[i] * u6[i].transpose() / d[i];
                const Vector6<T> bias = pa[i] + articulated * c[i] + u6[i] * (u[i] / d[i]);
                ia[b.parent] += articulatedToParent(x[i], articulated);
                pa[b.parent] += x[i].applyTransposeForce(bias);
            }
        }
        Vector6<T> base_acceleration = Vector6<T>::Zero();
        base_acceleration.template tail<3>() = -gravity;
        Vector ddq(n);
        for (int i = 0; i < n; ++i)
        {
            const Body<T> &b = bodies[i];
            const Vector6<T> parent_acceleration = b.parent < 0 ? base_acceleration : a[b.parent];
            a[i] = x[i].applyMotion(parent_acceleration) + c[i];
            ddq(i) = (u[i] - u6[i].dot(a[i])) / d[i];
            a[i] += motionSubspace(b) * ddq(i);
        }
        return ddq;
    }

    template <class T, int N>
    auto RigidBodyModel<T, N>::massMatrix(const Vector &q) const -> Matrix
    {
        const int n = size();
        BodyArray<SpatialTransform<T>, N> x;
        BodyArray<RigidInertia<T>, N> ic;
        if constexpr (N == Eigen::Dynamic)
        {
            x.resize(n);
            ic.resize(n);
        }
        for (int i = 0; i < n; ++i)
        {
            x[i] = jointTransform(i, q(i));
            ic[i] = rigidInertiaOf(bodies[i]);
        }
        for (int i = n - 1; i >= 0; --i)
        {
            if (bodies[i].parent >= 0)
            {
                ic[bodies[i].parent] += ic[i].toParent(x[i]);
            }
        }
        Matrix h(n, n);
        h.setZero();
        for (int i = 0; i < n; ++i)
        {
            Vector6<T> f = ic[i] * motionSubspace(bodies[i]);
            h(i, i) = motionSubspace(bodies[i]).dot(f);
            int j = i;
            while (bodies[j].parent >= 0)
            {
                f = x[j].applyTransposeForce(f);
                j = bodies[j].parent;
                h(i, j) = h(j, i) = motionSubspace(bodies[j]).dot(f);
            }
        }
        return h;
    }

    template <class T, int N>
    BodyArray<Motor<T>, N> RigidBodyModel<T, N>::bodyMotors(const Vector &q) const
    {
        const int n = size();
        BodyArray<Motor<T>, N> m;
        if constexpr (N == Eigen::Dynamic)
        {
            m.resize(n);
        }
        for (int i = 0; i < n; ++i)
        {
            const Motor<T> joint = jointMotor(i, q(i));
            m[i] = bodies[i].parent < 0 ? joint : Motor<T>(m[bodies[i].parent] * joint);
        }
        return m;
    }

}  // namespace gafro::detail
