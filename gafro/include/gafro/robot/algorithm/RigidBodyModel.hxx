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
    GAFRO_ALWAYS_INLINE Vector6<T> SpatialTransform<T>::applyTransposeForce(const Vector6<T> &f) const
    {
        Vector6<T> out;
        const Eigen::Matrix<T, 3, 1> force = E.transpose() * f.template tail<3>();
        out.template head<3>() = E.transpose() * f.template head<3>() + r.cross(force);
        out.template tail<3>() = force;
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

    /// The recursions below keep motions and forces as pairs of 3-vectors: mixing 3-wide writes into
    /// 6-vectors with 4-wide reads of them stalls store forwarding and cost more than the arithmetic.
    template <class T>
    struct Pair3
    {
        Eigen::Matrix<T, 3, 1> top, bottom;  // (w, v) for a motion, (n, f) for a force
    };

    /// X m for a motion m = (w, v).
    template <class T>
    GAFRO_ALWAYS_INLINE Pair3<T> transformMotion(const SpatialTransform<T> &x, const Pair3<T> &m)
    {
        return { x.E * m.top, x.E * (m.bottom - x.r.cross(m.top)) };
    }

    /// parent += X^T f for a force f = (n, f) on the child.
    template <class T>
    GAFRO_ALWAYS_INLINE void addTransposeForce(const SpatialTransform<T> &x, const Pair3<T> &f, Pair3<T> &parent)
    {
        const Eigen::Matrix<T, 3, 1> force = x.E.transpose() * f.bottom;
        parent.top += x.E.transpose() * f.top + x.r.cross(force);
        parent.bottom += force;
    }

    /// I m for a rigid inertia (m, h, I about the origin) and a motion (w, v).
    template <class T>
    GAFRO_ALWAYS_INLINE Pair3<T> inertiaTimes(const Body<T> &b, const Pair3<T> &m)
    {
        return { b.rotational * m.top + b.first_moment.cross(m.bottom), b.mass * m.bottom - b.first_moment.cross(m.top) };
    }

    /// v x* f.
    template <class T>
    GAFRO_ALWAYS_INLINE Pair3<T> crossForce(const Pair3<T> &v, const Pair3<T> &f)
    {
        return { v.top.cross(f.top) + v.bottom.cross(f.bottom), v.top.cross(f.bottom) };
    }

    template <class T>
    Vector6<T> toVector6(const Pair3<T> &p)
    {
        Vector6<T> out;
        out << p.top, p.bottom;
        return out;
    }

    template <class T>
    Pair3<T> toPair3(const Vector6<T> &v)
    {
        return { v.template head<3>(), v.template tail<3>() };
    }

    template <class T, int N>
    auto RigidBodyModel<T, N>::inverseDynamics(const Vector &q, const Vector &dq, const Vector &ddq, const Eigen::Matrix<T, 3, 1> &gravity,
                                               const BodyArray<Vector6<T>, N> *external) const -> Vector
    {
        using Vector3 = Eigen::Matrix<T, 3, 1>;
        const int n = size();
        BodyArray<SpatialTransform<T>, N> x;
        BodyArray<Pair3<T>, N> v, a, f;
        if constexpr (N == Eigen::Dynamic)
        {
            x.resize(n);
            v.resize(n);
            a.resize(n);
            f.resize(n);
        }
        for (int i = 0; i < n; ++i)
        {
            const Body<T> &b = bodies[i];
            x[i] = jointTransform(i, q(i));
            Pair3<T> vi, ai;
            if (b.parent < 0)
            {
                // The base is at rest and accelerates by -g: gravity enters as a fictitious base acceleration.
                vi = { Vector3::Zero(), Vector3::Zero() };
                ai = { Vector3::Zero(), -(x[i].E * gravity) };
            }
            else
            {
                vi = transformMotion(x[i], v[b.parent]);
                ai = transformMotion(x[i], a[b.parent]);
            }
            // v += S dq, a += S ddq + v x (S dq).
            const Vector3 sdq = b.axis * dq(i), sddq = b.axis * ddq(i);
            if (b.type == JointType::prismatic)
            {
                vi.bottom += sdq;
                ai.bottom += sddq + vi.top.cross(sdq);
            }
            else
            {
                ai.top += sddq + vi.top.cross(sdq);
                ai.bottom += vi.bottom.cross(sdq);
                vi.top += sdq;
            }
            v[i] = vi;
            a[i] = ai;
            const Pair3<T> momentum = inertiaTimes(b, vi);
            const Pair3<T> ia = inertiaTimes(b, ai);
            const Pair3<T> bias = crossForce(vi, momentum);
            f[i] = { ia.top + bias.top, ia.bottom + bias.bottom };
            if (external)
            {
                f[i].top -= (*external)[i].template head<3>();
                f[i].bottom -= (*external)[i].template tail<3>();
            }
        }
        Vector tau(n);
        for (int i = n - 1; i >= 0; --i)
        {
            const Body<T> &b = bodies[i];
            tau(i) = b.axis.dot(b.type == JointType::prismatic ? f[i].bottom : f[i].top);
            if (b.parent >= 0)
            {
                addTransposeForce(x[i], f[i], f[b.parent]);
            }
        }
        return tau;
    }

    template <class T, int N>
    auto RigidBodyModel<T, N>::forwardDynamics(const Vector &q, const Vector &dq, const Vector &tau, const Eigen::Matrix<T, 3, 1> &gravity,
                                               const BodyArray<Vector6<T>, N> *external) const -> Vector
    {
        using Vector3 = Eigen::Matrix<T, 3, 1>;
        const int n = size();
        BodyArray<SpatialTransform<T>, N> x;
        BodyArray<Pair3<T>, N> v, c, pa, a;
        BodyArray<Vector6<T>, N> u6;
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
            Pair3<T> vi = b.parent < 0 ? Pair3<T>{ Vector3::Zero(), Vector3::Zero() } : transformMotion(x[i], v[b.parent]);
            // c = v x (S dq) with v the body velocity (the joint's own part drops out of the cross product).
            const Vector3 sdq = b.axis * dq(i);
            if (b.type == JointType::prismatic)
            {
                c[i] = { Vector3::Zero(), vi.top.cross(sdq) };
                vi.bottom += sdq;
            }
            else
            {
                c[i] = { vi.top.cross(sdq), vi.bottom.cross(sdq) };
                vi.top += sdq;
            }
            v[i] = vi;
            ia[i] = b.spatial_inertia;
            pa[i] = crossForce(vi, inertiaTimes(b, vi));
            if (external)
            {
                pa[i].top -= (*external)[i].template head<3>();
                pa[i].bottom -= (*external)[i].template tail<3>();
            }
        }
        for (int i = n - 1; i >= 0; --i)
        {
            const Body<T> &b = bodies[i];
            const bool prismatic = b.type == JointType::prismatic;
            // U = IA S, D = S^T U, u = tau - S^T pA.
            u6[i] = prismatic ? Vector6<T>(ia[i].template rightCols<3>() * b.axis) : Vector6<T>(ia[i].template leftCols<3>() * b.axis);
            d[i] = b.axis.dot(prismatic ? Vector3(u6[i].template tail<3>()) : Vector3(u6[i].template head<3>()));
            u[i] = tau(i) - b.axis.dot(prismatic ? pa[i].bottom : pa[i].top);
            if (b.parent >= 0)
            {
                const Vector6<T> scaled = u6[i] / d[i];
                const Matrix6<T> articulated = ia[i] - scaled * u6[i].transpose();
                const Vector6<T> bias = toVector6(pa[i]) + articulated * toVector6(c[i]) + scaled * u[i];
                ia[b.parent] += articulatedToParent(x[i], articulated);
                addTransposeForce(x[i], toPair3(bias), pa[b.parent]);
            }
        }
        Vector ddq(n);
        for (int i = 0; i < n; ++i)
        {
            const Body<T> &b = bodies[i];
            Pair3<T> ai = b.parent < 0 ? Pair3<T>{ Vector3::Zero(), -(x[i].E * gravity) } : transformMotion(x[i], a[b.parent]);
            ai.top += c[i].top;
            ai.bottom += c[i].bottom;
            ddq(i) = (u[i] - u6[i].template head<3>().dot(ai.top) - u6[i].template tail<3>().dot(ai.bottom)) / d[i];
            const Vector3 sddq = b.axis * ddq(i);
            if (b.type == JointType::prismatic)
            {
                ai.bottom += sddq;
            }
            else
            {
                ai.top += sddq;
            }
            a[i] = ai;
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
