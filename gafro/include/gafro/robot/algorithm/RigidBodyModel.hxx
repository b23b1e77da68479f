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
    GAFRO_ALWAYS_INLINE RigidInertia<T> RigidInertia<T>::toParent(const SpatialTransform<T> &x) const
    {
        // Child origin at p = r in the parent, child axes R = E^T: I' = R I R^T - m [p]^2 - [p][Rh] - [Rh][p].
        // With [a][b] = b a^T - (a.b) 1 the skew products are outer products.
        const Eigen::Matrix<T, 3, 3> r = x.E.transpose();
        const Eigen::Matrix<T, 3, 1> rh = r * h;
        const Eigen::Matrix<T, 3, 1> &p = x.r;
        const Eigen::Matrix<T, 3, 1> mp = mass * p;
        RigidInertia out;
        out.mass = mass;
        out.h = rh + mp;
        out.rotational.noalias() = r * rotational * x.E;
        out.rotational.noalias() -= (mp + rh) * p.transpose() + p * rh.transpose();
        out.rotational.diagonal().array() += mp.dot(p) + T(2) * p.dot(rh);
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

    /// The per-body workspace of an algorithm: `stack` (on the caller's stack) for a fixed N; for a run-time size one
    /// per thread and algorithm, grown by `grow(workspace, n)` to the largest model it has served, so that calls do
    /// not allocate. Every algorithm writes an entry before it reads it.
    template <int N, class Workspace, class Grow>
    Workspace &algorithmWorkspace(Workspace &stack, int n, Grow grow)
    {
        if constexpr (N == Eigen::Dynamic)
        {
            static thread_local Workspace shared;
            static thread_local int capacity = 0;
            if (capacity < n)
            {
                grow(shared, n);
                capacity = n;
            }
            return shared;
        }
        else
        {
            (void)n;
            (void)grow;
            return stack;
        }
    }

    template <class Bodies>
    void throwSingularBody(const Bodies &bodies, int body)
    {
        const auto &b = bodies[static_cast<std::size_t>(body)];
        throw SingularMassMatrixError("forward dynamics: joint '" + b.joint + "' moves link '" + b.link +
                                        "' and what it carries, which have no inertia along the joint's " +
                                        (b.type == JointType::prismatic ? "axis (no mass)" : "axis (no moment of inertia about it)") +
                                        ": the mass matrix is singular; give the link an inertial or make the joint fixed",
                                      b.joint, b.link);
    }

    template <class T>
    Eigen::Matrix<T, Eigen::Dynamic, 1> solveMassMatrix(const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> &m,
                                                        const Eigen::Matrix<T, Eigen::Dynamic, 1> &rhs, const std::vector<std::string> &joints)
    {
        using std::sqrt;
        const Eigen::Index n = m.rows();
        typename ScalarTraits<T>::Real scale = 0;
        for (Eigen::Index i = 0; i < n; ++i)
        {
            scale = std::max(scale, valueOf(m(i, i)));
        }
        const auto threshold = Tolerance<T>::regularisation() * scale;
        Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> l = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>::Zero(n, n);
        for (Eigen::Index j = 0; j < n; ++j)
        {
            T pivot = m(j, j);
            for (Eigen::Index k = 0; k < j; ++k)
            {
                pivot -= l(j, k) * l(j, k);
            }
            if (!(valueOf(pivot) > threshold))
            {
                const std::string joint = j < static_cast<Eigen::Index>(joints.size()) ? joints[static_cast<std::size_t>(j)] : std::to_string(j);
                throw SingularMassMatrixError("forward dynamics: the mass matrix is singular at joint '" + joint +
                                                "' (its motion, given those before it, moves no inertia); give the links it moves an inertial or make it fixed",
                                              joint, "");
            }
            l(j, j) = sqrt(pivot);
            for (Eigen::Index i = j + 1; i < n; ++i)
            {
                T sum = m(i, j);
                for (Eigen::Index k = 0; k < j; ++k)
                {
                    sum -= l(i, k) * l(j, k);
                }
                l(i, j) = sum / l(j, j);
            }
        }
        Eigen::Matrix<T, Eigen::Dynamic, 1> x = rhs;
        for (Eigen::Index i = 0; i < n; ++i)
        {
            for (Eigen::Index k = 0; k < i; ++k)
            {
                x(i) -= l(i, k) * x(k);
            }
            x(i) /= l(i, i);
        }
        for (Eigen::Index i = n - 1; i >= 0; --i)
        {
            for (Eigen::Index k = i + 1; k < n; ++k)
            {
                x(i) -= l(k, i) * x(k);
            }
            x(i) /= l(i, i);
        }
        return x;
    }

    template <class T, int N>
    void RigidBodyModel<T, N>::prepare()
    {
        typename ScalarTraits<T>::Real scale = 0;
        for (Body<T> &b : bodies)
        {
            b.origin_rotation = b.origin.getRotor().toRotationMatrix();
            b.origin_translation = b.origin.getTranslation();
            b.mass = b.inertia.mass();
            b.first_moment = b.inertia.mass() * b.inertia.centerOfMass();
            // Symmetric to the bit (Inertia accepts an asymmetry within the model-data tolerance): the algorithms that
            // use its upper triangle only (the derivatives' world inertias) and those that use all of it agree.
            const Eigen::Matrix<T, 3, 3> tensor = b.inertia.tensorAboutOrigin();
            b.rotational = T(0.5) * (tensor + tensor.transpose());
            b.axis_index = -1;
            for (int k = 0; k < 3; ++k)
            {
                // Exactly e_k: an axis with tiny other components (whose squared norm still rounds to 1) is not one.
                if (b.type != JointType::prismatic && valueOf(b.axis(k)) == 1 && valueOf(b.axis((k + 1) % 3)) == 0 && valueOf(b.axis((k + 2) % 3)) == 0)
                {
                    b.axis_index = k;
                }
            }
            // origin * Rotor(axis, q) = cos(q/2) origin + sin(q/2) origin * (-B) for the axis bivector B.
            const typename Rotor<T>::Generator generator(ScrewLayout<T>::dual(b.axis));
            const Motor<T> minus_b(Multivector<T, blades::scalar, blades::e12, blades::e13, blades::e23>(
              typename Multivector<T, blades::scalar, blades::e12, blades::e13, blades::e23>::Parameters(T(0), -generator.vector()(0),
                                                                                                           -generator.vector()(1),
                                                                                                           -generator.vector()(2))));
            b.rotation_generator = Motor<T>(b.origin * minus_b);
            scale = std::max(scale, valueOf(b.inertia.mass()));
            scale = std::max(scale, valueOf(b.inertia.tensorAboutOrigin().trace()));
        }
        singular_pivot = T(Tolerance<T>::regularisation() * scale);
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

    /// v x (a d) for a revolute body's joint axis a. A coordinate axis e_k (axis_index k) makes it two
    /// products; the branch takes the same way for a body on every call.
    template <class T>
    GAFRO_ALWAYS_INLINE Eigen::Matrix<T, 3, 1> crossAxis(const Eigen::Matrix<T, 3, 1> &v, const Body<T> &b, const T &d)
    {
        switch (b.axis_index)
        {
            case 0:
                return { T(0), v.z() * d, -v.y() * d };
            case 1:
                return { -v.z() * d, T(0), v.x() * d };
            case 2:
                return { v.y() * d, -v.x() * d, T(0) };
            default:
                return v.cross(Eigen::Matrix<T, 3, 1>(b.axis * d));
        }
    }

    /// v += a d for a revolute body's joint axis a.
    template <class T>
    GAFRO_ALWAYS_INLINE void addAxis(Eigen::Matrix<T, 3, 1> &v, const Body<T> &b, const T &d)
    {
        if (b.axis_index >= 0)
        {
            v(b.axis_index) += d;
        }
        else
        {
            v += b.axis * d;
        }
    }

    template <class T, int N>
    auto RigidBodyModel<T, N>::inverseDynamics(const Vector &q, const Vector &dq, const Vector &ddq, const Eigen::Matrix<T, 3, 1> &gravity,
                                               const BodyArray<Vector6<T>, N> *external) const -> Vector
    {
        using Vector3 = Eigen::Matrix<T, 3, 1>;
        const int n = size();
        struct Workspace
        {
            BodyArray<SpatialTransform<T>, N> x;
            BodyArray<Pair3<T>, N> v, a, f;
        };
        Workspace stack;
        Workspace &w = algorithmWorkspace<N>(stack, n, [](auto &shared, int size) {
            shared.x.resize(size);
            shared.v.resize(size);
            shared.a.resize(size);
            shared.f.resize(size);
        });
        auto &x = w.x;
        auto &v = w.v, &a = w.a, &f = w.f;
        // The joint transforms first: they are independent of each other, and out of the recursion their
        // trigonometric calls overlap instead of stalling its dependency chain.
        for (int i = 0; i < n; ++i)
        {
            x[i] = jointTransform(i, q(i));
        }
        for (int i = 0; i < n; ++i)
        {
            const Body<T> &b = bodies[i];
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
            if (b.type == JointType::prismatic)
            {
                const Vector3 sdq = b.axis * dq(i), sddq = b.axis * ddq(i);
                vi.bottom += sdq;
                ai.bottom += sddq + vi.top.cross(sdq);
            }
            else
            {
                ai.top += crossAxis(vi.top, b, dq(i));
                addAxis(ai.top, b, ddq(i));
                ai.bottom += crossAxis(vi.bottom, b, dq(i));
                addAxis(vi.top, b, dq(i));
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
            tau(i) = b.axis_index >= 0 ? f[i].top(b.axis_index) : b.axis.dot(b.type == JointType::prismatic ? f[i].bottom : f[i].top);
            if (b.parent >= 0)
            {
                addTransposeForce(x[i], f[i], f[b.parent]);
            }
        }
        return tau;
    }

    /// v x m for motions.
    template <class T>
    GAFRO_ALWAYS_INLINE Pair3<T> crossMotion(const Pair3<T> &v, const Pair3<T> &m)
    {
        return { v.top.cross(m.top), v.top.cross(m.bottom) + v.bottom.cross(m.top) };
    }

    template <class T>
    GAFRO_ALWAYS_INLINE T dot(const Pair3<T> &a, const Pair3<T> &b)
    {
        return a.top.dot(b.top) + a.bottom.dot(b.bottom);
    }

    /// A symmetric spatial (articulated-body) inertia [A B; B^T C] by its 3x3 blocks, A and C symmetric.
    template <class T>
    struct BlockInertia
    {
        Eigen::Matrix<T, 3, 3> A, B, C;

        GAFRO_ALWAYS_INLINE Pair3<T> operator*(const Pair3<T> &m) const
        {
            return { A * m.top + B * m.bottom, B.transpose() * m.top + C * m.bottom };
        }
    };

    /// The per-body arrays of the articulated-body algorithm (RigidBodyModel::forwardDynamics), in base coordinates.
    template <class T, int N>
    struct ArticulatedBodyWorkspace
    {
        BodyArray<Eigen::Matrix<T, 3, 3>, N> rotation;
        BodyArray<Eigen::Matrix<T, 3, 1>, N> position;
        BodyArray<Pair3<T>, N> s, v, c, pa, ua, a;
        BodyArray<BlockInertia<T>, N> ia;
        BodyArray<T, N> d, u;
        BodyArray<SpatialTransform<T>, N> transforms;

        /// Every array of `size` bodies (the run-time size's per-thread workspace).
        void resize(int size)
        {
            rotation.resize(size);
            position.resize(size);
            for (auto *x : { &s, &v, &c, &pa, &ua, &a })
            {
                x->resize(size);
            }
            ia.resize(size);
            d.resize(size);
            u.resize(size);
            transforms.resize(size);
        }
    };

    /// ABA, root to leaves: each body's pose, motion subspace s, velocity v, velocity-product acceleration c, rigid
    /// inertia about the base origin (ia) and bias force pa (external wrenches taken off).
    template <class T, int N>
    GAFRO_ALWAYS_INLINE void articulatedVelocities(const RigidBodyModel<T, N> &model, const Eigen::Matrix<T, N, 1> &dq,
                                                   const BodyArray<Vector6<T>, N> *external, ArticulatedBodyWorkspace<T, N> &w)
    {
        using Vector3 = Eigen::Matrix<T, 3, 1>;
        using Matrix3 = Eigen::Matrix<T, 3, 3>;
        const int n = model.size();
        auto &rotation = w.rotation;
        auto &position = w.position;
        auto &s = w.s, &v = w.v, &c = w.c, &pa = w.pa;
        auto &ia = w.ia;
        auto &transforms = w.transforms;
        for (int i = 0; i < n; ++i)
        {
            const Body<T> &b = model.bodies[i];
            const SpatialTransform<T> &x = transforms[i];
            if (b.parent < 0)
            {
                rotation[i] = x.E.transpose();
                position[i] = x.r;
            }
            else
            {
                rotation[i].noalias() = rotation[b.parent] * x.E.transpose();
                position[i] = position[b.parent] + rotation[b.parent] * x.r;
            }
            const Matrix3 &r = rotation[i];
            const Vector3 &p = position[i];
            // Motion subspace in base coordinates: a rotation about the axis through p, or a translation along it.
            const Vector3 axis = r * b.axis;
            s[i] = b.type == JointType::prismatic ? Pair3<T>{ Vector3::Zero(), axis } : Pair3<T>{ axis, p.cross(axis) };
            const Pair3<T> vj = { s[i].top * dq(i), s[i].bottom * dq(i) };
            const Pair3<T> vi = b.parent < 0 ? vj : Pair3<T>{ v[b.parent].top + vj.top, v[b.parent].bottom + vj.bottom };
            v[i] = vi;
            c[i] = crossMotion(vi, vj);
            // The body's rigid inertia about the base origin: I_o = R I R^T - m [p]^2 - [p][R h] - [R h][p], with
            // [a][b] = b a^T - (a.b) 1 turning the skew products into outer products.
            const Vector3 rh = r * b.first_moment;
            const Vector3 mp = b.mass * p;
            BlockInertia<T> inertia;
            inertia.A.noalias() = r * b.rotational * r.transpose();
            inertia.A.noalias() -= (mp + rh) * p.transpose() + p * rh.transpose();
            inertia.A.diagonal().array() += mp.dot(p) + T(2) * p.dot(rh);
            const Vector3 h = rh + mp;
            inertia.B = skew<T>(h);
            inertia.C = b.mass * Matrix3::Identity();
            ia[i] = inertia;
            // I v by the rigid form (m, h, I_o): cheaper than by the blocks.
            const Pair3<T> momentum = { inertia.A * vi.top + h.cross(vi.bottom), b.mass * vi.bottom - h.cross(vi.top) };
            pa[i] = crossForce(vi, momentum);
            if (external)
            {
                // (n; f) about the body origin in body coordinates, moved to the base origin in base coordinates.
                const Vector3 f = r * (*external)[i].template tail<3>();
                pa[i].top -= r * (*external)[i].template head<3>() + p.cross(f);
                pa[i].bottom -= f;
            }
        }
    }

    /// ABA, leaves to root: U = IA s, D = s^T U and u = tau - s^T pA per body, each articulated inertia and bias
    /// force passed on to the parent; throws SingularMassMatrixError at a pivot D that vanishes.
    template <class T, int N>
    GAFRO_ALWAYS_INLINE void articulatedInertias(const RigidBodyModel<T, N> &model, const Eigen::Matrix<T, N, 1> &tau,
                                                 ArticulatedBodyWorkspace<T, N> &w)
    {
        using Vector3 = Eigen::Matrix<T, 3, 1>;
        const int n = model.size();
        auto &s = w.s, &c = w.c, &pa = w.pa, &ua = w.ua;
        auto &ia = w.ia;
        auto &d = w.d, &u = w.u;
        for (int i = n - 1; i >= 0; --i)
        {
            const Body<T> &b = model.bodies[i];
            // U = IA S, D = S^T U, u = tau - S^T pA.
            ua[i] = ia[i] * s[i];
            d[i] = dot(s[i], ua[i]);
            if (!(valueOf(d[i]) > valueOf(model.singular_pivot))) [[unlikely]]
            {
                throwSingularBody(model.bodies, i);
            }
            u[i] = tau(i) - dot(s[i], pa[i]);
            if (b.parent >= 0)
            {
                // The parent sees IA - U U^T / D and pA + (IA - U U^T / D) c + U u / D.
                const T inverse_d = T(1) / d[i];
                const Vector3 top = ua[i].top * inverse_d, bottom = ua[i].bottom * inverse_d;
                BlockInertia<T> &articulated = ia[i];  // not needed afterwards: updated in place
                articulated.A.noalias() -= top * ua[i].top.transpose();
                articulated.B.noalias() -= top * ua[i].bottom.transpose();
                articulated.C.noalias() -= bottom * ua[i].bottom.transpose();
                const Pair3<T> ic = articulated * c[i];
                BlockInertia<T> &parent = ia[b.parent];
                parent.A += articulated.A;
                parent.B += articulated.B;
                parent.C += articulated.C;
                pa[b.parent].top += pa[i].top + ic.top + top * u[i];
                pa[b.parent].bottom += pa[i].bottom + ic.bottom + bottom * u[i];
            }
        }
    }

    /// ABA, root to leaves: the joint accelerations ddq and the body accelerations a, gravity as a fictitious base
    /// acceleration.
    template <class T, int N>
    GAFRO_ALWAYS_INLINE Eigen::Matrix<T, N, 1> articulatedAccelerations(const RigidBodyModel<T, N> &model, const Eigen::Matrix<T, 3, 1> &gravity,
                                                                        ArticulatedBodyWorkspace<T, N> &w)
    {
        using Vector3 = Eigen::Matrix<T, 3, 1>;
        const int n = model.size();
        auto &s = w.s, &c = w.c, &ua = w.ua, &a = w.a;
        auto &d = w.d, &u = w.u;
        Eigen::Matrix<T, N, 1> ddq(n);
        const Pair3<T> base = { Vector3::Zero(), -gravity };  // gravity as a fictitious base acceleration
        for (int i = 0; i < n; ++i)
        {
            const Body<T> &b = model.bodies[i];
            const Pair3<T> &parent = b.parent < 0 ? base : a[b.parent];
            Pair3<T> ai = { parent.top + c[i].top, parent.bottom + c[i].bottom };
            ddq(i) = (u[i] - dot(ua[i], ai)) / d[i];
            ai.top += s[i].top * ddq(i);
            ai.bottom += s[i].bottom * ddq(i);
            a[i] = ai;
        }
        return ddq;
    }

    template <class T, int N>
    auto RigidBodyModel<T, N>::forwardDynamics(const Vector &q, const Vector &dq, const Vector &tau, const Eigen::Matrix<T, 3, 1> &gravity,
                                               const BodyArray<Vector6<T>, N> *external) const -> Vector
    {
        // The articulated-body algorithm in base coordinates, about the base origin (Featherstone, Rigid Body
        // Dynamics Algorithms, 7.3, as Pinocchio runs it): a child's articulated inertia adds to its parent's
        // with no change of coordinates, which saves the 6x6 congruence per body that body coordinates need.
        const int n = size();
        ArticulatedBodyWorkspace<T, N> stack;
        ArticulatedBodyWorkspace<T, N> &w = algorithmWorkspace<N>(stack, n, [](auto &shared, int size) { shared.resize(size); });
        for (int i = 0; i < n; ++i)
        {
            w.transforms[i] = jointTransform(i, q(i));  // all first: see inverseDynamics
        }
        articulatedVelocities<T, N>(*this, dq, external, w);
        articulatedInertias<T, N>(*this, tau, w);
        return articulatedAccelerations<T, N>(*this, gravity, w);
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
        // S^T f for body j's joint.
        const auto subspaceDot = [this](int j, const Pair3<T> &f) {
            const Body<T> &b = bodies[j];
            return b.axis.dot(b.type == JointType::prismatic ? f.bottom : f.top);
        };
        for (int i = 0; i < n; ++i)
        {
            // F = Ic S: (I a, -h x a) for a rotation about a, (h x a, m a) for a translation along it.
            const Body<T> &b = bodies[i];
            Pair3<T> f = b.type == JointType::prismatic ? Pair3<T>{ ic[i].h.cross(b.axis), ic[i].mass * b.axis }
                                                        : Pair3<T>{ ic[i].rotational * b.axis, -ic[i].h.cross(b.axis) };
            h(i, i) = subspaceDot(i, f);
            int j = i;
            while (bodies[j].parent >= 0)
            {
                Pair3<T> moved = { Eigen::Matrix<T, 3, 1>::Zero(), Eigen::Matrix<T, 3, 1>::Zero() };
                addTransposeForce(x[j], f, moved);
                f = moved;
                j = bodies[j].parent;
                h(i, j) = h(j, i) = subspaceDot(j, f);
            }
        }
        return h;
    }

    template <class T, int N>
    BodyArray<Motor<T>, N> RigidBodyModel<T, N>::jointMotors(const Vector &q) const
    {
        // All joint motors before any product: they are independent of each other, and apart from the chain of
        // products their trigonometric calls overlap instead of stalling it. A function of its own: inlined
        // into the products' loop, its code would crowd the products' kernels out of inlining.
        const int n = size();
        BodyArray<Motor<T>, N> m;
        if constexpr (N == Eigen::Dynamic)
        {
            m.resize(n);
        }
        for (int i = 0; i < n; ++i)
        {
            m[i] = jointMotor(i, q(i));
        }
        return m;
    }

    template <class T, int N>
    BodyArray<Motor<T>, N> RigidBodyModel<T, N>::bodyMotors(const Vector &q) const
    {
        const int n = size();
        BodyArray<Motor<T>, N> m = jointMotors(q);
        // The one loop of forward kinematics (Manipulator and System use it). The pose of the previous body is
        // kept in a local: in a chain (parent i - 1) each product then takes it from registers, not from the
        // array it was just stored to.
        Motor<T> previous;
        for (int i = 0; i < n; ++i)
        {
            const int parent = bodies[i].parent;
            if (parent >= 0)
            {
                previous = (parent == i - 1 ? previous : m[parent]) * m[i];
            }
            else
            {
                previous = m[i];
            }
            m[i] = previous;
        }
        return m;
    }

}  // namespace gafro::detail
