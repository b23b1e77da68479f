// Analytic derivatives of the rigid-body dynamics of a RigidBodyModel, and the inverse of its mass matrix.
//
// Three algorithms on the model's bodies (RigidBodyModel.hpp), each a recursion of its own, not finite
// differences and not automatic differentiation:
//
// - inverseDynamicsDerivatives: the torques of RNEA, tau(q, dq, ddq), and their partial derivatives
//   dtau/dq and dtau/d(dq), in O(n^2): a forward pass in base coordinates, a backward pass of composite
//   quantities, and each entry of the matrices from a few products of 3-vectors.
// - inverseMassMatrix: M(q)^-1 without forming M, by an articulated-body recursion in O(n^2).
// - forwardDynamicsDerivatives: ddq of ABA, M^-1, and d(ddq)/dq = -M^-1 dtau/dq, d(ddq)/d(dq) = -M^-1 dtau/d(dq)
//   (the derivatives of the identity tau(q, dq, ddq(q, dq, tau)) = tau), d(ddq)/dtau = M^-1; on request also the
//   gravity torques g(q) and dg/dq, which the composite inertias of the same recursion give for a few products.
// - forwardDynamicsAndGravity: ddq of ABA and g(q) from its pass (the subtrees' masses and first moments), for a
//   caller that needs both (the control cost of an optimal-control rollout) without a second recursion.
//
// Units are those of the model: radians or metres per joint, torques in N m or N. Gravity is the gravity vector in
// base coordinates; the external wrenches are those of RigidBodyModel::inverseDynamics (per body, in body
// coordinates about the body origin, fixed to the body), and their derivative through the bodies' poses is
// included. Everything is fixed-size for a fixed N, with the workspace on the caller's stack; for a run-time size
// the workspace is one per thread, as for the other algorithms.
#pragma once

#include <gafro/robot/algorithm/RigidBodyModel.hpp>
#include <type_traits>

namespace gafro::detail
{
    /// tau = RNEA(q, dq, ddq) and its partial derivatives: dtau_dq(k, j) = d tau_k / d q_j and
    /// dtau_dv(k, j) = d tau_k / d dq_j (n x n, entries of joints on different branches 0). `external` may be null.
    template <class T, int N>
    typename RigidBodyModel<T, N>::Vector inverseDynamicsDerivatives(
      const RigidBodyModel<T, N> &model, const typename RigidBodyModel<T, N>::Vector &q, const typename RigidBodyModel<T, N>::Vector &dq,
      const typename RigidBodyModel<T, N>::Vector &ddq, const std::type_identity_t<Eigen::Matrix<T, 3, 1>> &gravity,
      const std::type_identity_t<BodyArray<Vector6<T>, N>> *external, typename RigidBodyModel<T, N>::Matrix &dtau_dq,
      typename RigidBodyModel<T, N>::Matrix &dtau_dv);

    /// The gravity torques g(q) = RNEA(q, 0, 0) without external wrenches, and d g / dq (d g / d dq is 0 at rest).
    template <class T, int N>
    struct GravityTorquesDerivatives
    {
        typename RigidBodyModel<T, N>::Vector tau;
        typename RigidBodyModel<T, N>::Matrix dq;
    };

    /// M(q)^-1, symmetric. Throws SingularMassMatrixError, as forward dynamics does, at a body without inertia along
    /// its joint's axis.
    template <class T, int N>
    typename RigidBodyModel<T, N>::Matrix inverseMassMatrix(const RigidBodyModel<T, N> &model, const typename RigidBodyModel<T, N>::Vector &q);

    /// ddq = ABA(q, dq, tau), minv = M(q)^-1, dddq_dq = d ddq / dq and dddq_dv = d ddq / d dq (d ddq / d tau is
    /// minv). `gravity_torques`, when not null, receives g(q) and d g / dq from the same recursion (equal to
    /// inverseDynamicsDerivatives(q, 0, 0) without external wrenches up to rounding). Throws SingularMassMatrixError as
    /// forward dynamics does.
    template <class T, int N>
    void forwardDynamicsDerivatives(const RigidBodyModel<T, N> &model, const typename RigidBodyModel<T, N>::Vector &q,
                                    const typename RigidBodyModel<T, N>::Vector &dq, const typename RigidBodyModel<T, N>::Vector &tau,
                                    const std::type_identity_t<Eigen::Matrix<T, 3, 1>> &gravity,
                                    const std::type_identity_t<BodyArray<Vector6<T>, N>> *external, typename RigidBodyModel<T, N>::Vector &ddq,
                                    typename RigidBodyModel<T, N>::Matrix &dddq_dq, typename RigidBodyModel<T, N>::Matrix &dddq_dv,
                                    typename RigidBodyModel<T, N>::Matrix &minv,
                                    std::type_identity_t<GravityTorquesDerivatives<T, N>> *gravity_torques = nullptr);

    /// ddq = ABA(q, dq, tau), as RigidBodyModel::forwardDynamics computes it, and into gravity_torques g(q) = RNEA(q, 0, 0)
    /// without external wrenches (equal to inverseDynamics up to rounding), from the poses of the same pass. Throws
    /// SingularMassMatrixError as forward dynamics does.
    template <class T, int N>
    typename RigidBodyModel<T, N>::Vector forwardDynamicsAndGravity(const RigidBodyModel<T, N> &model, const typename RigidBodyModel<T, N>::Vector &q,
                                                                    const typename RigidBodyModel<T, N>::Vector &dq,
                                                                    const typename RigidBodyModel<T, N>::Vector &tau,
                                                                    const std::type_identity_t<Eigen::Matrix<T, 3, 1>> &gravity,
                                                                    const std::type_identity_t<BodyArray<Vector6<T>, N>> *external,
                                                                    typename RigidBodyModel<T, N>::Vector &gravity_torques);

}  // namespace gafro::detail
