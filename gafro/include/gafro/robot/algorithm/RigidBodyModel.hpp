// The rigid-body model the kinematics and dynamics algorithms run on, and its per-call workspace.
//
// A model is a tree of bodies, one per moving joint: body i is the child link of moving joint i together
// with every link rigidly attached to it by fixed joints. Bodies are ordered so that a parent comes before
// its children; parent -1 is the fixed base. N is the number of bodies at compile time, or Eigen::Dynamic.
//
// The algorithms use Featherstone's spatial vectors, angular part first: a motion (w; v) and a force
// (n; f), each held as two 3-vectors. RNEA and CRBA run in body coordinates, ABA in base coordinates about
// the base origin (articulated inertias then add without a change of coordinates). A body's transform
// from its parent is stored as (E, r): E rotates parent coordinates into body coordinates and r is the
// body origin in parent coordinates. Everything is fixed-size for fixed N; the workspace lives on the
// caller's stack.
#pragma once

#include <Eigen/Core>
#include <array>
#include <gafro/algebra/cga/Motor.hpp>
#include <gafro/physics/Inertia.hpp>
#include <gafro/physics/Twist.hpp>
#include <gafro/robot/Joint.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace gafro
{
    /// Thrown by forward dynamics when the mass matrix is singular: a joint moves a body that has no inertia
    /// along the joint's axis (a URDF link without <inertial>, a frame link with zero mass). The message names
    /// the joint and its link; joint() and link() say which.
    class SingularMassMatrixError : public std::domain_error
    {
      public:
        SingularMassMatrixError(const std::string &message, std::string joint, std::string link)
          : std::domain_error(message), joint_(std::move(joint)), link_(std::move(link))
        {}
        [[nodiscard]] const std::string &joint() const
        {
            return joint_;
        }
        [[nodiscard]] const std::string &link() const
        {
            return link_;
        }

      private:
        std::string joint_, link_;
    };
}  // namespace gafro

namespace gafro::detail
{
    template <class X, int N>
    using BodyArray = std::conditional_t<N == Eigen::Dynamic, std::vector<X>, std::array<X, static_cast<std::size_t>(N == Eigen::Dynamic ? 0 : N)>>;

    template <class T>
    using Vector6 = Eigen::Matrix<T, 6, 1>;

    template <class T>
    using Matrix6 = Eigen::Matrix<T, 6, 6>;

    template <class T>
    struct SpatialTransform
    {
        Eigen::Matrix<T, 3, 3> E;
        Eigen::Matrix<T, 3, 1> r;
    };

    template <class T>
    struct Body
    {
        int parent = -1;
        JointType type = JointType::revolute;
        Eigen::Matrix<T, 3, 1> axis = Eigen::Matrix<T, 3, 1>::UnitZ();  // in the joint frame
        Motor<T> origin;                                                   // joint frame in the parent body frame at q = 0
        Eigen::Matrix<T, 3, 3> origin_rotation = Eigen::Matrix<T, 3, 3>::Identity();
        Eigen::Matrix<T, 3, 1> origin_translation = Eigen::Matrix<T, 3, 1>::Zero();
        Motor<T> rotation_generator;  // -(B / 2)-free form: joint motor = cos(q/2) origin + sin(q/2) rotation_generator
        Inertia<T> inertia;           // of the body and its rigid attachments, in the joint frame
        // The same inertia as (m, h = m c, I about the origin): products with it cost 30 flops, not 36 * 2.
        T mass = T(0);
        Eigen::Matrix<T, 3, 1> first_moment = Eigen::Matrix<T, 3, 1>::Zero();
        Eigen::Matrix<T, 3, 3> rotational = Eigen::Matrix<T, 3, 3>::Zero();
        // 0, 1, 2 when the axis is +x, +y, +z (closed-form joint rotations), -1 otherwise.
        int axis_index = -1;
        std::string joint, link;  // the moving joint and its child link, for messages
    };

    /// Throws SingularMassMatrixError for body `body` of `bodies` (cold path of forward dynamics).
    template <class Bodies>
    [[noreturn, gnu::noinline, gnu::cold]] void throwSingularBody(const Bodies &bodies, int body);

    /// ddq = M^-1 rhs for a symmetric mass matrix, by Cholesky; throws SingularMassMatrixError naming the
    /// first joint (of `joints`, in the matrix's order) whose pivot vanishes.
    template <class T>
    Eigen::Matrix<T, Eigen::Dynamic, 1> solveMassMatrix(const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> &m,
                                                        const Eigen::Matrix<T, Eigen::Dynamic, 1> &rhs, const std::vector<std::string> &joints);

    /// A rigid-body inertia (m, h, I about the origin) and its spatial products.
    template <class T>
    struct RigidInertia
    {
        T mass = T(0);
        Eigen::Matrix<T, 3, 1> h = Eigen::Matrix<T, 3, 1>::Zero();
        Eigen::Matrix<T, 3, 3> rotational = Eigen::Matrix<T, 3, 3>::Zero();

        /// This inertia, given in child coordinates, in the parent coordinates of the transform x (X^T I X).
        GAFRO_ALWAYS_INLINE RigidInertia toParent(const SpatialTransform<T> &x) const;
        RigidInertia &operator+=(const RigidInertia &other);
    };

    template <class T, int N>
    struct RigidBodyModel
    {
        using Vector = Eigen::Matrix<T, N, 1>;
        using Matrix = Eigen::Matrix<T, N, N>;

        BodyArray<Body<T>, N> bodies;
        /// Articulated inertias along a joint axis at or below this are singular (set by prepare(): a
        /// regularisation-size fraction of the largest body inertia).
        T singular_pivot = T(0);

        int size() const
        {
            return static_cast<int>(bodies.size());
        }

        /// Fills the derived fields of every body (rotation matrices, spatial inertias, joint generators).
        void prepare();

        GAFRO_ALWAYS_INLINE SpatialTransform<T> jointTransform(int i, const T &q) const;

        /// Pose of the body-i joint frame relative to its parent body frame.
        GAFRO_ALWAYS_INLINE Motor<T> jointMotor(int i, const T &q) const;

        /// Recursive Newton-Euler: tau = M(q) ddq + C(q, dq) dq + g(q) - sum_i J_i^T f_ext_i. `gravity` is the
        /// gravity vector in base coordinates; `external` (optional) holds, per body, the wrench (n; f) the
        /// environment applies to it, in body coordinates about the body origin.
        Vector inverseDynamics(const Vector &q, const Vector &dq, const Vector &ddq, const Eigen::Matrix<T, 3, 1> &gravity,
                               const BodyArray<Vector6<T>, N> *external) const;

        /// Articulated-body algorithm, O(n): ddq for the torques tau.
        Vector forwardDynamics(const Vector &q, const Vector &dq, const Vector &tau, const Eigen::Matrix<T, 3, 1> &gravity,
                               const BodyArray<Vector6<T>, N> *external) const;

        /// Composite-rigid-body algorithm: the joint-space inertia matrix.
        Matrix massMatrix(const Vector &q) const;

        /// The motor of each body's joint at its coordinate, in its parent's frame.
        [[gnu::noinline]] BodyArray<Motor<T>, N> jointMotors(const Vector &q) const;

        /// Poses of the body frames in the base frame.
        [[gnu::flatten]] BodyArray<Motor<T>, N> bodyMotors(const Vector &q) const;

        BodyArray<Vector6<T>, N> makeForces() const;
    };

}  // namespace gafro::detail
