#pragma once

#include <Eigen/Geometry>
#include <gafro/robot/algorithm/RigidBodyDerivatives.hpp>
#include <gafro/robot/algorithm/RigidBodyModel.hxx>

// The derivatives of RNEA, in base coordinates (Featherstone's spatial vectors, angular part first; x the motion
// cross product, x* its dual on forces, <m, f> the pairing, invariant: <S x m, f> + <m, S x* f> = 0).
//
// Body i has the motion axis S_i, velocity v_i, acceleration a_i (gravity as the base acceleration (0, -g)),
// inertia I_i about the base origin, and with dS_i = v_p x S_i (p its parent):
//     v_i = v_p + S_i dq_i,   a_i = a_p + S_i ddq_i + dS_i dq_i,
//     f_i = I_i a_i + v_i x* I_i v_i - fext_i,   F_i = sum of f over the subtree of i,   tau_i = <S_i, F_i>.
// A change of q_j turns the subtree of j rigidly about S_j: its axes, inertias and external wrenches (fixed to
// their bodies) change as S_j x S_k, S_j x* I - I S_j x and S_j x* fext; the motion of the parent of j does not
// change. For i in the subtree of j that gives
//     d v_i / d q_j = S_j x v_i + dS_j,   d a_i / d q_j = S_j x a_i + dS_j x v_i + alpha_j,
//     alpha_j = a_p x S_j + v_p x dS_j   (p the parent of j),
//     d f_i / d q_j = S_j x* f_i + I_i alpha_j + C_i dS_j,
// with C_i x = I_i (x x v_i) + x x* (I_i v_i) + v_i x* (I_i x); and for the velocities
//     d v_i / d dq_j = S_j,   d a_i / d dq_j = 2 dS_j + S_j x v_i,   d f_i / d dq_j = C_i S_j + 2 I_i dS_j.
// Summed over a subtree, with the composite inertia IC_k and the composite BC_k = sum of C_i:
// for k an ancestor of j (or j):  d tau_k / d q_j = <S_k, S_j x* F_j + IC_j alpha_j + BC_j dS_j>,
//                                  d tau_k / d dq_j = <S_k, BC_j S_j + 2 IC_j dS_j>;
// for k a descendant of j (the turned S_k and the S_j x* F_k cancel in the pairing):
//                                  d tau_k / d q_j = <IC_k S_k, alpha_j> + <BC_k^T S_k, dS_j>,
//                                  d tau_k / d dq_j = <BC_k^T S_k, S_j> + 2 <IC_k S_k, dS_j>;
// other pairs (different branches) are 0. Written in 3x3 blocks, for an inertia (m, h, A about the origin), a
// velocity (w, u) and its momentum (n, k) = I v, C is [P 0; -2 [k] 0] with
//     P = Y + Y^T + 2 (u . h) 1 - [n],   Y = [w] A - h u^T,
// so that the composite BC needs only the sums of Y, of u . h and of the momenta.
//
// The gravity torques g(q) = RNEA(q, 0, 0) are the case dq = ddq = 0 without external wrenches: every body then
// accelerates by the base's b = (0, -gravity), v = dS = 0 and C = 0, so that F_j = IC_j b, alpha_j = b x S_j and
//     d g_k / d q_j = <S_k, S_j x* F_j + IC_j alpha_j> (k an ancestor of j, or j),   d g_k / d q_j = <IC_k S_k, alpha_j>
// (k a descendant of j): the composite inertias IC_j of any (q, dq, ddq) give them beside the full derivatives.

namespace gafro::detail
{
    /// Body i's pose in base coordinates (rotation from body to base, origin) from its parent's and its joint's.
    template <class T, int N>
    GAFRO_ALWAYS_INLINE void worldPlacement(const RigidBodyModel<T, N> &model, int i, const SpatialTransform<T> &x,
                                            BodyArray<Eigen::Matrix<T, 3, 3>, N> &rotation, BodyArray<Eigen::Matrix<T, 3, 1>, N> &position)
    {
        const int parent = model.bodies[i].parent;
        if (parent < 0)
        {
            rotation[i] = x.E.transpose();
            position[i] = x.r;
        }
        else
        {
            rotation[i].noalias() = rotation[parent] * x.E.transpose();
            position[i] = position[parent] + rotation[parent] * x.r;
        }
    }

    /// The motion axis of a body's joint in base coordinates: a rotation about the axis through the body origin p,
    /// or a translation along it.
    template <class T>
    GAFRO_ALWAYS_INLINE Pair3<T> worldAxis(const Body<T> &b, const Eigen::Matrix<T, 3, 3> &r, const Eigen::Matrix<T, 3, 1> &p)
    {
        using Vector3 = Eigen::Matrix<T, 3, 1>;
        const Vector3 axis = b.axis_index >= 0 ? Vector3(r.col(b.axis_index)) : Vector3(r * b.axis);
        if (b.type == JointType::prismatic)
        {
            return { Vector3::Zero(), axis };
        }
        return { axis, p.cross(axis) };
    }

    /// A body's rigid inertia about the base origin, in base coordinates, for its pose (r, p): R I R^T - m [p]^2 -
    /// [p][R h] - [R h][p], the skew products as outer products ([a][b] = b a^T - (a.b) 1).
    template <class T>
    GAFRO_ALWAYS_INLINE RigidInertia<T> worldInertia(const Body<T> &b, const Eigen::Matrix<T, 3, 3> &r, const Eigen::Matrix<T, 3, 1> &p)
    {
        const Eigen::Matrix<T, 3, 1> rh = r * b.first_moment;
        const Eigen::Matrix<T, 3, 1> mp = b.mass * p;
        RigidInertia<T> out;
        out.mass = b.mass;
        out.h = rh + mp;
        // Symmetric: the upper triangle, mirrored.
        const Eigen::Matrix<T, 3, 3> ra = r * b.rotational;
        const Eigen::Matrix<T, 3, 1> &h = out.h;
        const T diagonal = mp.dot(p) + T(2) * p.dot(rh);
        for (int i = 0; i < 3; ++i)
        {
            for (int j = i; j < 3; ++j)
            {
                out.rotational(i, j) = ra.row(i).dot(r.row(j)) - h(i) * p(j) - p(i) * rh(j);
                out.rotational(j, i) = out.rotational(i, j);
            }
            out.rotational(i, i) += diagonal;
        }
        return out;
    }

    /// I m for a rigid inertia (m, h, I about the origin) and a motion (w, v).
    template <class T>
    GAFRO_ALWAYS_INLINE Pair3<T> rigidInertiaTimes(const RigidInertia<T> &i, const Pair3<T> &m)
    {
        return { i.rotational * m.top + i.h.cross(m.bottom), i.mass * m.bottom - i.h.cross(m.top) };
    }

    /// The per-body arrays of inverseDynamicsDerivatives, in base coordinates. After the forward pass the last five
    /// hold each body's own terms; the backward pass adds every subtree into its root before reading it.
    template <class T, int N>
    struct DerivativeWorkspace
    {
        BodyArray<SpatialTransform<T>, N> x;
        BodyArray<Eigen::Matrix<T, 3, 3>, N> rotation;
        BodyArray<Eigen::Matrix<T, 3, 1>, N> position;
        BodyArray<Pair3<T>, N> s, ds, alpha, v, a;
        BodyArray<Pair3<T>, N> force, momentum;  // f (then F) and I v (then its sum (n, k))
        BodyArray<RigidInertia<T>, N> inertia;   // I (then IC)
        BodyArray<Eigen::Matrix<T, 3, 3>, N> y;  // Y (then its sum)
        BodyArray<T, N> uh;                      // u . h (then its sum)
    };

    /// Every array of `size` bodies (the run-time size's per-thread workspace).
    template <class T, int N>
    void growDerivativeWorkspace(DerivativeWorkspace<T, N> &shared, int size)
    {
        shared.x.resize(size);
        shared.rotation.resize(size);
        shared.position.resize(size);
        for (auto *p : { &shared.s, &shared.ds, &shared.alpha, &shared.v, &shared.a, &shared.force, &shared.momentum })
        {
            p->resize(size);
        }
        shared.inertia.resize(size);
        shared.y.resize(size);
        shared.uh.resize(size);
    }

    /// Root to leaves, from the joint transforms x of q: each body's pose, S, dS, v, a, alpha, inertia, momentum, force
    /// and the terms of C.
    template <class T, int N>
    GAFRO_ALWAYS_INLINE void derivativeForwardPass(const RigidBodyModel<T, N> &model, const BodyArray<SpatialTransform<T>, N> &x,
                                                   const Eigen::Matrix<T, N, 1> &dq, const Eigen::Matrix<T, N, 1> &ddq,
                                                   const Eigen::Matrix<T, 3, 1> &gravity, const BodyArray<Vector6<T>, N> *external,
                                                   DerivativeWorkspace<T, N> &w)
    {
        using Vector3 = Eigen::Matrix<T, 3, 1>;
        const int n = model.size();
        const Pair3<T> rest = { Vector3::Zero(), Vector3::Zero() };
        const Pair3<T> base = { Vector3::Zero(), -gravity };  // gravity as a fictitious base acceleration
        for (int i = 0; i < n; ++i)
        {
            const Body<T> &b = model.bodies[i];
            worldPlacement<T, N>(model, i, x[i], w.rotation, w.position);
            const Eigen::Matrix<T, 3, 3> &r = w.rotation[i];
            const Vector3 &p = w.position[i];
            const Pair3<T> s = worldAxis(b, r, p);
            const Pair3<T> &vp = b.parent < 0 ? rest : w.v[b.parent];
            const Pair3<T> &ap = b.parent < 0 ? base : w.a[b.parent];
            const Pair3<T> ds = crossMotion(vp, s);
            const Pair3<T> v = { vp.top + s.top * dq(i), vp.bottom + s.bottom * dq(i) };
            const Pair3<T> a = { ap.top + s.top * ddq(i) + ds.top * dq(i), ap.bottom + s.bottom * ddq(i) + ds.bottom * dq(i) };
            const Pair3<T> as = crossMotion(ap, s), vds = crossMotion(vp, ds);
            const RigidInertia<T> inertia = worldInertia(b, r, p);
            const Pair3<T> momentum = rigidInertiaTimes(inertia, v);
            const Pair3<T> ia = rigidInertiaTimes(inertia, a);
            const Pair3<T> bias = crossForce(v, momentum);
            Pair3<T> f = { ia.top + bias.top, ia.bottom + bias.bottom };
            if (external)
            {
                // (n; f) about the body origin in body coordinates, moved to the base origin in base coordinates.
                const Vector3 fe = r * (*external)[i].template tail<3>();
                f.top -= r * (*external)[i].template head<3>() + p.cross(fe);
                f.bottom -= fe;
            }
            // Y = [w] A - h u^T, column by column ([w] A's columns are w x A's).
            Eigen::Matrix<T, 3, 3> y;
            for (int c = 0; c < 3; ++c)
            {
                y.col(c) = v.top.cross(Vector3(inertia.rotational.col(c)));
            }
            y.noalias() -= inertia.h * v.bottom.transpose();
            w.s[i] = s;
            w.ds[i] = ds;
            w.alpha[i] = { as.top + vds.top, as.bottom + vds.bottom };
            w.v[i] = v;
            w.a[i] = a;
            w.uh[i] = v.bottom.dot(inertia.h);
            w.inertia[i] = inertia;
            w.momentum[i] = momentum;
            w.force[i] = f;
            w.y[i] = y;
        }
    }

    /// The vectors of body j's columns and rows, from its subtree's sums (see the derivation above).
    template <class T>
    struct DerivativeTerms
    {
        Pair3<T> g;                 // d F_j / d q_j = S_j x* F_j + IC_j alpha_j + BC_j dS_j
        Pair3<T> h;                 // d F_j / d dq_j = BC_j S_j + 2 IC_j dS_j
        Pair3<T> is;                // IC_j S_j
        Eigen::Matrix<T, 3, 1> bs;  // the angular part of BC_j^T S_j (its linear part is 0)
    };

    template <class T, int N>
    GAFRO_ALWAYS_INLINE DerivativeTerms<T> derivativeTerms(const DerivativeWorkspace<T, N> &w, int j)
    {
        using Vector3 = Eigen::Matrix<T, 3, 1>;
        const Pair3<T> &s = w.s[j], &ds = w.ds[j];
        const RigidInertia<T> &ic = w.inertia[j];
        const Eigen::Matrix<T, 3, 3> &y = w.y[j];
        const Vector3 &nc = w.momentum[j].top, &kc = w.momentum[j].bottom;
        const T uh2 = T(2) * w.uh[j];
        // P x = (Y + Y^T + 2 u.h) x - n x x, P^T x = (Y + Y^T + 2 u.h) x + n x x; BC x = (P x_w, -2 k x x_w) and
        // BC^T x = (P^T x_w + 2 k x x_v, 0) for x = (x_w, x_v).
        Eigen::Matrix<T, 3, 3> y_sum = y + y.transpose();  // Y + Y^T + 2 u.h
        y_sum.diagonal().array() += uh2;
        const Vector3 ys = y_sum * s.top;
        const Vector3 yds = y_sum * ds.top;
        const Vector3 ns = nc.cross(s.top);
        const Pair3<T> ids = rigidInertiaTimes(ic, ds);
        const Pair3<T> ialpha = rigidInertiaTimes(ic, w.alpha[j]);
        const Pair3<T> sf = crossForce(s, w.force[j]);
        DerivativeTerms<T> t;
        t.g = { sf.top + ialpha.top + yds - nc.cross(ds.top), sf.bottom + ialpha.bottom - T(2) * kc.cross(ds.top) };
        t.h = { ys - ns + T(2) * ids.top, T(2) * (ids.bottom - kc.cross(s.top)) };
        t.is = rigidInertiaTimes(ic, s);
        t.bs = ys + ns + T(2) * kc.cross(s.bottom);
        return t;
    }

    /// Body j's entries of g and d g / dq (see the derivation above) from its subtree's composite inertia (w.inertia[j]
    /// once its children were added), IC_j S_j (`is`) and the base acceleration's linear part base = -gravity.
    template <class T, int N>
    GAFRO_ALWAYS_INLINE void gravityDerivativeTerms(const RigidBodyModel<T, N> &model, const DerivativeWorkspace<T, N> &w, const Pair3<T> &is,
                                                    const Eigen::Matrix<T, 3, 1> &base, int j, GravityTorquesDerivatives<T, N> &g)
    {
        const Pair3<T> &s = w.s[j];
        const RigidInertia<T> &ic = w.inertia[j];
        const Pair3<T> force = { ic.h.cross(base), ic.mass * base };  // F_j = IC_j (0, b)
        const Eigen::Matrix<T, 3, 1> alpha = base.cross(s.top);       // alpha_j = (0, b) x S_j = (0, b x w_j)
        const Pair3<T> sf = crossForce(s, force);
        // S_j x* F_j + IC_j alpha_j, with IC (0, a) = (h x a, m a).
        const Pair3<T> column = { sf.top + ic.h.cross(alpha), sf.bottom + ic.mass * alpha };
        g.tau(j) = dot(s, force);
        g.dq(j, j) = dot(s, column);
        for (int k = model.bodies[j].parent; k >= 0; k = model.bodies[k].parent)
        {
            g.dq(k, j) = dot(w.s[k], column);
            g.dq(j, k) = is.bottom.dot(base.cross(w.s[k].top));  // <IC_j S_j, alpha_k>
        }
    }

    /// Leaves to root: each subtree's sums, tau, and the entries of body j's column (its ancestors' rows) and row
    /// (its ancestors' columns); with `gravity_torques` also those of g and d g / dq.
    template <class T, int N>
    GAFRO_ALWAYS_INLINE Eigen::Matrix<T, N, 1> derivativeBackwardPass(const RigidBodyModel<T, N> &model, DerivativeWorkspace<T, N> &w,
                                                                      const Eigen::Matrix<T, 3, 1> &gravity,
                                                                      GravityTorquesDerivatives<T, N> *gravity_torques,
                                                                      Eigen::Matrix<T, N, N> &dtau_dq, Eigen::Matrix<T, N, N> &dtau_dv)
    {
        const int n = model.size();
        const Eigen::Matrix<T, 3, 1> base = -gravity;  // at rest every body accelerates by (0, -gravity)
        Eigen::Matrix<T, N, 1> tau(n);
        for (int j = n - 1; j >= 0; --j)
        {
            const DerivativeTerms<T> t = derivativeTerms<T, N>(w, j);
            if (gravity_torques != nullptr)
            {
                gravityDerivativeTerms<T, N>(model, w, t.is, base, j, *gravity_torques);
            }
            const Pair3<T> &s = w.s[j];
            tau(j) = dot(s, w.force[j]);
            dtau_dq(j, j) = dot(s, t.g);
            dtau_dv(j, j) = dot(s, t.h);
            const Pair3<T> is2 = { T(2) * t.is.top, T(2) * t.is.bottom };
            for (int k = model.bodies[j].parent; k >= 0; k = model.bodies[k].parent)
            {
                dtau_dq(k, j) = dot(w.s[k], t.g);
                dtau_dv(k, j) = dot(w.s[k], t.h);
                dtau_dq(j, k) = dot(t.is, w.alpha[k]) + t.bs.dot(w.ds[k].top);
                dtau_dv(j, k) = t.bs.dot(w.s[k].top) + dot(is2, w.ds[k]);
            }
            const int parent = model.bodies[j].parent;
            if (parent >= 0)
            {
                w.inertia[parent] += w.inertia[j];
                w.force[parent].top += w.force[j].top;
                w.force[parent].bottom += w.force[j].bottom;
                w.momentum[parent].top += w.momentum[j].top;
                w.momentum[parent].bottom += w.momentum[j].bottom;
                w.y[parent] += w.y[j];
                w.uh[parent] += w.uh[j];
            }
        }
        return tau;
    }

    /// inverseDynamicsDerivatives from the joint transforms x of q (model.jointTransform of each coordinate, which a
    /// caller that ran ABA at the same q already has), in the workspace w; with `gravity_torques` also g and d g / dq.
    template <class T, int N>
    Eigen::Matrix<T, N, 1> transformedDynamicsDerivatives(const RigidBodyModel<T, N> &model, const BodyArray<SpatialTransform<T>, N> &x,
                                                          const Eigen::Matrix<T, N, 1> &dq, const Eigen::Matrix<T, N, 1> &ddq,
                                                          const Eigen::Matrix<T, 3, 1> &gravity, const BodyArray<Vector6<T>, N> *external,
                                                          DerivativeWorkspace<T, N> &w, Eigen::Matrix<T, N, N> &dtau_dq,
                                                          Eigen::Matrix<T, N, N> &dtau_dv, GravityTorquesDerivatives<T, N> *gravity_torques)
    {
        const int n = model.size();
        derivativeForwardPass<T, N>(model, x, dq, ddq, gravity, external, w);
        dtau_dq.resize(n, n);
        dtau_dv.resize(n, n);
        // In a serial chain every pair of joints is an ancestor and a descendant, whose entries the backward pass writes;
        // a tree leaves those of joints on different branches, which are zero.
        bool serial = true;
        for (int i = 0; i < n; ++i)
        {
            serial = serial && model.bodies[i].parent == i - 1;
        }
        if (!serial)
        {
            dtau_dq.setZero();
            dtau_dv.setZero();
        }
        if (gravity_torques != nullptr)
        {
            gravity_torques->tau.resize(n);
            gravity_torques->dq.resize(n, n);
            if (!serial)
            {
                gravity_torques->dq.setZero();
            }
        }
        return derivativeBackwardPass<T, N>(model, w, gravity, gravity_torques, dtau_dq, dtau_dv);
    }

    template <class T, int N>
    typename RigidBodyModel<T, N>::Vector inverseDynamicsDerivatives(
      const RigidBodyModel<T, N> &model, const typename RigidBodyModel<T, N>::Vector &q, const typename RigidBodyModel<T, N>::Vector &dq,
      const typename RigidBodyModel<T, N>::Vector &ddq, const std::type_identity_t<Eigen::Matrix<T, 3, 1>> &gravity,
      const std::type_identity_t<BodyArray<Vector6<T>, N>> *external, typename RigidBodyModel<T, N>::Matrix &dtau_dq,
      typename RigidBodyModel<T, N>::Matrix &dtau_dv)
    {
        const int n = model.size();
        DerivativeWorkspace<T, N> stack;
        DerivativeWorkspace<T, N> &w = algorithmWorkspace<N>(stack, n, [](auto &shared, int size) { growDerivativeWorkspace<T, N>(shared, size); });
        for (int i = 0; i < n; ++i)
        {
            w.x[i] = model.jointTransform(i, q(i));  // all first: see RigidBodyModel::inverseDynamics
        }
        return transformedDynamicsDerivatives<T, N>(model, w.x, dq, ddq, gravity, external, w, dtau_dq, dtau_dv, nullptr);
    }

    // The inverse of the mass matrix. ABA with no velocity and no gravity is ddq = M^-1 tau, linear in tau: its bias
    // forces are pA_i = F_i tau and its accelerations a_i = P_i tau for 6 x n matrices F_i and P_i. Backward, with
    // U_i = IA_i S_i and D_i = S_i^T U_i, u_i = r_i tau for the row r_i = e_i^T - S_i^T F_i, and the parent gets
    // F_p += F_i + U_i r_i / D_i. Forward, row i of M^-1 is (r_i - U_i^T P_p) / D_i and P_i = P_p + S_i (row i).
    // F_i is non-zero only in the columns of the bodies below i, which come after i: row i is computed in the
    // columns i..n-1 (the rows before it need P_p only there), and the lower triangle is its mirror.

    /// The per-body arrays of the inverse mass matrix: the articulated-body arrays (transforms, poses, S, IA, U, D)
    /// and the columns of F_i and P_i.
    template <class T, int N>
    struct InverseMassWorkspace
    {
        ArticulatedBodyWorkspace<T, N> bodies;
        BodyArray<Eigen::Matrix<T, 6, N>, N> force, motion;
        Eigen::Matrix<T, N, N> dtau_dq, dtau_dv;  // forwardDynamicsDerivatives' inverse-dynamics derivatives
    };

    template <class T, int N>
    void growInverseMassWorkspace(InverseMassWorkspace<T, N> &shared, int size)
    {
        shared.bodies.resize(size);
        shared.force.resize(size);
        shared.motion.resize(size);
        for (int i = 0; i < size; ++i)
        {
            shared.force[i].resize(6, size);
            shared.motion[i].resize(6, size);
        }
    }

    /// The articulated inertias of a body at rest: poses, S, IA, U = IA S and D = S^T U per body, in base coordinates;
    /// throws SingularMassMatrixError at a pivot D that vanishes, as forward dynamics does.
    template <class T, int N>
    GAFRO_ALWAYS_INLINE void restingArticulatedInertias(const RigidBodyModel<T, N> &model, ArticulatedBodyWorkspace<T, N> &w)
    {
        using Vector3 = Eigen::Matrix<T, 3, 1>;
        const int n = model.size();
        for (int i = 0; i < n; ++i)
        {
            const Body<T> &b = model.bodies[i];
            worldPlacement<T, N>(model, i, w.transforms[i], w.rotation, w.position);
            w.s[i] = worldAxis(b, w.rotation[i], w.position[i]);
            const RigidInertia<T> inertia = worldInertia(b, w.rotation[i], w.position[i]);
            w.ia[i].A = inertia.rotational;
            w.ia[i].B = skew<T>(inertia.h);
            w.ia[i].C = inertia.mass * Eigen::Matrix<T, 3, 3>::Identity();
        }
        for (int i = n - 1; i >= 0; --i)
        {
            const Body<T> &b = model.bodies[i];
            w.ua[i] = w.ia[i] * w.s[i];
            w.d[i] = dot(w.s[i], w.ua[i]);
            if (!(valueOf(w.d[i]) > valueOf(model.singular_pivot))) [[unlikely]]
            {
                throwSingularBody(model.bodies, i);
            }
            if (b.parent >= 0)
            {
                // The parent sees IA - U U^T / D.
                const T inverse_d = T(1) / w.d[i];
                const Vector3 top = w.ua[i].top * inverse_d, bottom = w.ua[i].bottom * inverse_d;
                BlockInertia<T> &parent = w.ia[b.parent];
                parent.A += w.ia[i].A;
                parent.B += w.ia[i].B;
                parent.C += w.ia[i].C;
                parent.A.noalias() -= top * w.ua[i].top.transpose();
                parent.B.noalias() -= top * w.ua[i].bottom.transpose();
                parent.C.noalias() -= bottom * w.ua[i].bottom.transpose();
            }
        }
    }

    /// M^-1 from the articulated-body arrays S, U and D (see above).
    template <class T, int N>
    GAFRO_ALWAYS_INLINE void inverseMassFromArticulated(const RigidBodyModel<T, N> &model, const ArticulatedBodyWorkspace<T, N> &w,
                                                        BodyArray<Eigen::Matrix<T, 6, N>, N> &force, BodyArray<Eigen::Matrix<T, 6, N>, N> &motion,
                                                        Eigen::Matrix<T, N, N> &minv)
    {
        const int n = model.size();
        minv.resize(n, n);
        for (int i = 0; i < n; ++i)
        {
            force[i].middleCols(i, n - i).setZero();
        }
        for (int i = n - 1; i >= 0; --i)
        {
            const int m = n - i;  // the columns i..n-1
            const Vector6<T> s = toVector6(w.s[i]);
            minv(i, i) = T(1);
            minv.row(i).segment(i + 1, m - 1) = -(s.transpose() * force[i].middleCols(i + 1, m - 1));
            const int parent = model.bodies[i].parent;
            if (parent >= 0)
            {
                const Vector6<T> u = toVector6(w.ua[i]) / w.d[i];
                force[parent].middleCols(i + 1, m - 1) += force[i].middleCols(i + 1, m - 1);
                force[parent].middleCols(i, m).noalias() += u * minv.row(i).segment(i, m);
            }
        }
        for (int i = 0; i < n; ++i)
        {
            const int m = n - i;
            const int parent = model.bodies[i].parent;
            if (parent >= 0)
            {
                minv.row(i).segment(i, m).noalias() -= toVector6(w.ua[i]).transpose() * motion[parent].middleCols(i, m);
            }
            minv.row(i).segment(i, m) /= w.d[i];
            motion[i].middleCols(i, m).noalias() = toVector6(w.s[i]) * minv.row(i).segment(i, m);
            if (parent >= 0)
            {
                motion[i].middleCols(i, m) += motion[parent].middleCols(i, m);
            }
        }
        for (int i = 0; i < n; ++i)
        {
            for (int j = i + 1; j < n; ++j)
            {
                minv(j, i) = minv(i, j);
            }
        }
    }

    template <class T, int N>
    typename RigidBodyModel<T, N>::Matrix inverseMassMatrix(const RigidBodyModel<T, N> &model, const typename RigidBodyModel<T, N>::Vector &q)
    {
        const int n = model.size();
        InverseMassWorkspace<T, N> stack;
        InverseMassWorkspace<T, N> &w = algorithmWorkspace<N>(stack, n, [](auto &shared, int size) { growInverseMassWorkspace<T, N>(shared, size); });
        for (int i = 0; i < n; ++i)
        {
            w.bodies.transforms[i] = model.jointTransform(i, q(i));  // all first: see RigidBodyModel::inverseDynamics
        }
        restingArticulatedInertias<T, N>(model, w.bodies);
        typename RigidBodyModel<T, N>::Matrix minv;
        inverseMassFromArticulated<T, N>(model, w.bodies, w.force, w.motion, minv);
        return minv;
    }

    template <class T, int N>
    void forwardDynamicsDerivatives(const RigidBodyModel<T, N> &model, const typename RigidBodyModel<T, N>::Vector &q,
                                    const typename RigidBodyModel<T, N>::Vector &dq, const typename RigidBodyModel<T, N>::Vector &tau,
                                    const std::type_identity_t<Eigen::Matrix<T, 3, 1>> &gravity,
                                    const std::type_identity_t<BodyArray<Vector6<T>, N>> *external, typename RigidBodyModel<T, N>::Vector &ddq,
                                    typename RigidBodyModel<T, N>::Matrix &dddq_dq, typename RigidBodyModel<T, N>::Matrix &dddq_dv,
                                    typename RigidBodyModel<T, N>::Matrix &minv,
                                    std::type_identity_t<GravityTorquesDerivatives<T, N>> *gravity_torques)
    {
        // ABA, and M^-1 from its articulated inertias (the same S, U and D: ABA's bias forces do not enter them).
        const int n = model.size();
        InverseMassWorkspace<T, N> stack;
        InverseMassWorkspace<T, N> &w = algorithmWorkspace<N>(stack, n, [](auto &shared, int size) { growInverseMassWorkspace<T, N>(shared, size); });
        for (int i = 0; i < n; ++i)
        {
            w.bodies.transforms[i] = model.jointTransform(i, q(i));  // all first: see RigidBodyModel::inverseDynamics
        }
        articulatedVelocities<T, N>(model, dq, external, w.bodies);
        articulatedInertias<T, N>(model, tau, w.bodies);
        ddq = articulatedAccelerations<T, N>(model, gravity, w.bodies);
        inverseMassFromArticulated<T, N>(model, w.bodies, w.force, w.motion, minv);
        // tau(q, dq, ddq(q, dq, tau)) = tau: M d ddq = -dtau/dq dq - dtau/d(dq) d(dq) + d tau. RNEA's derivatives take
        // ABA's joint transforms: the same q, so the same transforms, without their trigonometric calls again.
        DerivativeWorkspace<T, N> derivative_stack;
        DerivativeWorkspace<T, N> &derivative_workspace = algorithmWorkspace<N>(
          derivative_stack, n, [](auto &shared, int size) { growDerivativeWorkspace<T, N>(shared, size); });
        (void)transformedDynamicsDerivatives<T, N>(model, w.bodies.transforms, dq, ddq, gravity, external, derivative_workspace, w.dtau_dq, w.dtau_dv,
                                                   gravity_torques);
        dddq_dq.noalias() = -minv * w.dtau_dq;
        dddq_dv.noalias() = -minv * w.dtau_dv;
    }

    /// g(q) = RNEA(q, 0, 0) without external wrenches from the poses and motion axes of an articulated-body pass (w):
    /// at rest every body accelerates by the base's (0, b), b = -gravity, and its force about the base origin is
    /// I_i (0, b) = (h_i x b, m_i b) for its first moment h_i = m_i (R_i c_i + p_i); tau_j is <S_j, the sum over j's
    /// subtree> = S_j.top . (H_j x b) + M_j S_j.bottom . b for the subtree's mass M_j and first moment H_j.
    template <class T, int N>
    GAFRO_ALWAYS_INLINE void restingGravityTorques(const RigidBodyModel<T, N> &model, const ArticulatedBodyWorkspace<T, N> &w,
                                                   const Eigen::Matrix<T, 3, 1> &gravity, Eigen::Matrix<T, N, 1> &torques)
    {
        using Vector3 = Eigen::Matrix<T, 3, 1>;
        struct Subtrees
        {
            BodyArray<T, N> mass;
            BodyArray<Vector3, N> moment;
        };
        const int n = model.size();
        Subtrees stack;
        Subtrees &sums = algorithmWorkspace<N>(stack, n, [](auto &shared, int size) {
            shared.mass.resize(size);
            shared.moment.resize(size);
        });
        for (int i = 0; i < n; ++i)
        {
            const Body<T> &b = model.bodies[i];
            sums.mass[i] = b.mass;
            sums.moment[i] = w.rotation[i] * b.first_moment + b.mass * w.position[i];
        }
        const Vector3 base = -gravity;
        torques.resize(n);
        for (int j = n - 1; j >= 0; --j)
        {
            torques(j) = w.s[j].top.dot(sums.moment[j].cross(base)) + sums.mass[j] * w.s[j].bottom.dot(base);
            const int parent = model.bodies[j].parent;
            if (parent >= 0)
            {
                sums.mass[parent] += sums.mass[j];
                sums.moment[parent] += sums.moment[j];
            }
        }
    }

    template <class T, int N>
    typename RigidBodyModel<T, N>::Vector forwardDynamicsAndGravity(const RigidBodyModel<T, N> &model, const typename RigidBodyModel<T, N>::Vector &q,
                                                                    const typename RigidBodyModel<T, N>::Vector &dq,
                                                                    const typename RigidBodyModel<T, N>::Vector &tau,
                                                                    const std::type_identity_t<Eigen::Matrix<T, 3, 1>> &gravity,
                                                                    const std::type_identity_t<BodyArray<Vector6<T>, N>> *external,
                                                                    typename RigidBodyModel<T, N>::Vector &gravity_torques)
    {
        // RigidBodyModel::forwardDynamics' steps, in its order, then the gravity torques from the poses they left.
        const int n = model.size();
        ArticulatedBodyWorkspace<T, N> stack;
        ArticulatedBodyWorkspace<T, N> &w = algorithmWorkspace<N>(stack, n, [](auto &shared, int size) { shared.resize(size); });
        for (int i = 0; i < n; ++i)
        {
            w.transforms[i] = model.jointTransform(i, q(i));  // all first: see RigidBodyModel::inverseDynamics
        }
        articulatedVelocities<T, N>(model, dq, external, w);
        articulatedInertias<T, N>(model, tau, w);
        const typename RigidBodyModel<T, N>::Vector ddq = articulatedAccelerations<T, N>(model, gravity, w);
        restingGravityTorques<T, N>(model, w, gravity, gravity_torques);
        return ddq;
    }

}  // namespace gafro::detail
