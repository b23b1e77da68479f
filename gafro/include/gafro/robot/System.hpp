// Systems of links and joints: trees of rigid bodies, their kinematics and dynamics.
#pragma once

#include <Eigen/Core>
#include <gafro/physics/Inertia.hpp>
#include <gafro/physics/Twist.hpp>
#include <gafro/robot/CompiledRobots.hpp>
#include <gafro/robot/Joint.hpp>
#include <gafro/robot/KinematicChain.hpp>
#include <gafro/robot/Link.hpp>
#include <gafro/robot/algorithm/RigidBodyDerivatives.hpp>
#include <gafro/robot/algorithm/RigidBodyModel.hpp>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace gafro
{
    /// Thrown by System::finalize for an invalid system, and by System for a name it does not have; the
    /// message names the element and the problem. element() and elementName() say which link or joint the
    /// error is about (the loaders turn that into the line of the file that defines it).
    class SystemError : public std::invalid_argument
    {
      public:
        enum class Element
        {
            system,  // the system as a whole (several roots, no links), or a call
            link,
            joint
        };

        using std::invalid_argument::invalid_argument;
        SystemError(const std::string &message, Element element, std::string name);

        [[nodiscard]] Element element() const;
        /// The link's or joint's name; empty for Element::system.
        [[nodiscard]] const std::string &elementName() const;

      private:
        Element element_ = Element::system;
        std::string element_name_;
    };

    /// The frame a Jacobian's twists are expressed in (the names of Pinocchio's ReferenceFrame).
    enum class ReferenceFrame
    {
        /// The root frame: the angular velocity in root axes, and the velocity of the point of the end effector
        /// that is passing through the root's origin (the spatial Jacobian).
        world,
        /// The end-effector frame: angular velocity and velocity of the end-effector origin, in end-effector axes
        /// (the body Jacobian).
        local,
        /// The end-effector origin with the root's axes: the velocity of the end-effector origin and the angular
        /// velocity in root axes (KDL's ChainJntToJacSolver, with its rows (v, w) reordered to the Twist layout).
        local_world_aligned,
    };

    /// The torques of inverse dynamics with their partial derivatives, in the order of the joint vectors:
    /// dq(k, j) = d tau_k / d q_j (N m / rad, or N / m and the like for prismatic joints) and dv(k, j) = d tau_k / d dq_j
    /// (N m s / rad, ...). d tau / d ddq is the mass matrix (getMassMatrix). N is the number of joints, or Eigen::Dynamic.
    template <class T, int N = Eigen::Dynamic>
    struct JointTorquesDerivatives
    {
        Eigen::Matrix<T, N, 1> tau;
        Eigen::Matrix<T, N, N> dq;
        Eigen::Matrix<T, N, N> dv;
    };

    /// The accelerations of forward dynamics with their partial derivatives, in the order of the joint vectors:
    /// dq(k, j) = d ddq_k / d q_j, dv(k, j) = d ddq_k / d dq_j and dtau(k, j) = d ddq_k / d tau_j, which is M^-1.
    template <class T, int N = Eigen::Dynamic>
    struct JointAccelerationsDerivatives
    {
        Eigen::Matrix<T, N, 1> ddq;
        Eigen::Matrix<T, N, N> dq;
        Eigen::Matrix<T, N, N> dv;
        Eigen::Matrix<T, N, N> dtau;
    };

    /// A tree of links connected by joints. Links and joints are added by value; each joint names its
    /// parent and child link. finalize() validates the tree and prepares the algorithms, which then take
    /// joint vectors ordered as getJointNames() (moving joints, parents before children).
    template <class T>
    class System
    {
      public:
        using Vector = Eigen::Matrix<T, Eigen::Dynamic, 1>;
        using Matrix = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
        using Vector3 = Eigen::Matrix<T, 3, 1>;

        explicit System(std::string name = "");

        [[nodiscard]] const std::string &getName() const;

        void addLink(const Link<T> &link);
        void addJoint(const Joint<T> &joint);

        /// Connect a joint to its parent and child links by name.
        void setJointParent(const std::string &joint, const std::string &link);
        void setJointChild(const std::string &joint, const std::string &link);

        /// Register the chain from the root to `tip_joint` under `name` (after finalize()).
        void addKinematicChain(const std::string &name, const std::string &tip_joint);
        [[nodiscard]] const KinematicChain<T> &getKinematicChain(const std::string &name) const;

        /// Validates the system: unique names; every joint has an existing parent and child link; every link
        /// has at most one parent joint; one root link; no cycle; masses >= 0; inertia tensors positive
        /// semi-definite and meeting the triangle inequality; non-zero finite axes (Joint::setAxis normalises
        /// them); lower <= upper limits; velocity and effort limits >= 0. Throws SystemError naming the
        /// element. Never loops: the checks are linear in the number of elements.
        void finalize();
        [[nodiscard]] bool isFinalized() const;

        /// How finalize() treats an inertia tensor that breaks positive semi-definiteness or the triangle
        /// inequality slightly: strict (the default for a system built in code) refuses it, any other policy
        /// accepts it (the loaders set their option here, having warned or balanced at the file's line).
        void setInertiaPolicy(InertiaPolicy policy);
        [[nodiscard]] InertiaPolicy getInertiaPolicy() const;

        [[nodiscard]] const std::vector<Link<T>> &getLinks() const;
        [[nodiscard]] const std::vector<Joint<T>> &getJoints() const;
        [[nodiscard]] const Link<T> &getLink(const std::string &name) const;
        [[nodiscard]] const Joint<T> &getJoint(const std::string &name) const;
        [[nodiscard]] bool hasLink(const std::string &name) const;
        [[nodiscard]] bool hasJoint(const std::string &name) const;
        [[nodiscard]] const std::string &getRootLink() const;

        /// Number of independent moving joints (followers, URDF's mimic joints, are not counted: they move
        /// with their master).
        [[nodiscard]] int getDoF() const;
        /// The independent moving joints in the order of the joint vectors.
        [[nodiscard]] const std::vector<std::string> &getJointNames() const;

        /// Every moving joint, followers included (for a sensor_msgs/JointState): the order of
        /// getMovingJointPositions.
        [[nodiscard]] const std::vector<std::string> &getMovingJointNames() const;
        /// The positions of every moving joint for the independent positions q: a follower's is
        /// multiplier * q_master + offset (its master resolved through chains of followers; a follower of a
        /// fixed joint stays at its offset).
        [[nodiscard]] Vector getMovingJointPositions(const Vector &q) const;
        /// G, the map from independent to all moving joint velocities (getMovingJointNames() x getJointNames()):
        /// dq_all = G dq. The dynamics are in the independent coordinates: tau = G^T tau_all, M = G^T M_all G.
        [[nodiscard]] Matrix getCouplingMatrix() const;
        /// Whether some moving joint follows another.
        [[nodiscard]] bool hasFollowers() const;

        /// What a loader accepted with a warning (an inertia that breaks the triangle inequality slightly),
        /// each message naming the file, line and element; empty for a system built in code.
        [[nodiscard]] const std::vector<std::string> &getWarnings() const;
        void addWarning(std::string warning);

        /// Named configurations (SRDF's group states; a robot file's `configurations`): positions of independent
        /// moving joints, by joint name, under a name such as "ready". After finalize(): each joint must exist, move
        /// and not follow another (give its master's position), each position lie within the joint's limits;
        /// otherwise SystemError naming the joint. Setting a name again replaces it.
        void setNamedConfiguration(const std::string &name, const std::map<std::string, T> &positions);
        [[nodiscard]] bool hasNamedConfiguration(const std::string &name) const;
        /// The names, sorted.
        [[nodiscard]] std::vector<std::string> getNamedConfigurationNames() const;
        /// The joint vector (getJointNames() order) of a named configuration: the joints it gives at their
        /// positions, the others at 0 clamped into their limits (as holdingJointsOffChain holds off-chain joints).
        /// Joints it gives that this system does not move (fixed by withJointsFixed) are left out, so a manipulator
        /// made of a larger system keeps its configurations. Throws SystemError for an unknown name, naming the nearest.
        [[nodiscard]] Vector getNamedConfiguration(const std::string &name) const;
        /// Every named configuration as given ({name: {joint: position}}).
        [[nodiscard]] const std::map<std::string, std::map<std::string, T>> &getNamedConfigurations() const;

        /// A finalized copy in which the named moving joints are fixed joints at their positions for the
        /// independent positions q (a follower at multiplier * q_master + offset); followers of a joint that is
        /// fixed are fixed with it. Throws SystemError naming a joint that does not exist or does not move.
        [[nodiscard]] System withJointsFixed(const std::vector<std::string> &joints, const Vector &q) const;

        /// The finalized system of `link` and everything below it, `link` its root (a chain that starts inside
        /// a tree: a humanoid's torso, a mobile base's arm mount). Throws SystemError for an unknown link.
        [[nodiscard]] System subtree(const std::string &link) const;

        /// The same system in the scalar type U, as Eigen's cast: links (inertias, visuals), joints (frames, axes,
        /// limits, mimics), warnings and the inertia policy converted value by value (from an automatic-differentiation
        /// scalar, its value); finalized when this one is. Kinematic chains are not copied (register them again).
        template <class U>
        [[nodiscard]] System<U> cast() const;

        /// Pose of a link frame in the root link frame.
        [[nodiscard]] Motor<T> computeLinkMotor(const std::string &link, const Vector &q) const;
        /// Poses of all links, in the order of getLinks().
        [[nodiscard]] std::vector<Motor<T>> computeLinkMotors(const Vector &q) const;

        /// The geometric Jacobian of a link frame (6 x getDoF(), rows in the Twist layout of ScrewLayout, as
        /// Manipulator::getJacobian), in the independent coordinates (followers' columns added through G),
        /// expressed in `frame`. Columns of joints that do not move the link are zero.
        [[nodiscard]] Matrix computeLinkJacobian(const std::string &link, const Vector &q, ReferenceFrame frame = ReferenceFrame::local_world_aligned) const;

        /// Inverse dynamics (RNEA). `wrenches` are applied by the environment to the named links, each in
        /// its link frame about the link origin.
        [[nodiscard]] Vector computeJointTorques(const Vector &q, const Vector &dq, const Vector &ddq, const Vector3 &gravity = Vector3(0, 0, -9.81),
                                   const std::map<std::string, Wrench<T>> &wrenches = {}) const;

        /// The torques of computeJointTorques, with the same arguments, and their partial derivatives d tau / dq and
        /// d tau / d(dq) (JointTorquesDerivatives), analytic: one recursion in O(n^2) beside RNEA's, no finite
        /// differences. Gravity is in the root frame; each wrench stays fixed in its link frame as q changes (it turns
        /// with the link), and its share -J^T f of the torques is differentiated with it. With followers, the
        /// derivatives are in the independent coordinates: G^T (d tau_all / d q_all) G and G^T (d tau_all / d dq_all) G.
        [[nodiscard]] JointTorquesDerivatives<T> computeJointTorquesDerivatives(const Vector &q, const Vector &dq, const Vector &ddq,
                                                                                const Vector3 &gravity = Vector3(0, 0, -9.81),
                                                                                const std::map<std::string, Wrench<T>> &wrenches = {}) const;

        /// Forward dynamics (articulated-body algorithm, O(n); with followers, the independent coordinates'
        /// mass matrix G^T M G is factorised). Throws SingularMassMatrixError, naming the joint and its link,
        /// when a joint moves a body without inertia along its axis (the mass matrix is singular).
        [[nodiscard]] Vector computeJointAccelerations(const Vector &q, const Vector &dq, const Vector &tau, const Vector3 &gravity = Vector3(0, 0, -9.81),
                                         const std::map<std::string, Wrench<T>> &wrenches = {}) const;

        /// The accelerations of computeJointAccelerations, with the same arguments, and their partial derivatives
        /// (JointAccelerationsDerivatives): from tau(q, dq, ddq(q, dq, tau)) = tau, d ddq / dq = -M^-1 d tau / dq,
        /// d ddq / d(dq) = -M^-1 d tau / d(dq) and d ddq / d tau = M^-1, with the torque derivatives of
        /// computeJointTorquesDerivatives at ddq and M^-1 of computeMinverse. With followers, ddq is that of
        /// computeJointAccelerations and M^-1 is (G^T M G)^-1 by Eigen's Cholesky factorisation (LLT). Throws
        /// SingularMassMatrixError as computeJointAccelerations does.
        [[nodiscard]] JointAccelerationsDerivatives<T> computeJointAccelerationsDerivatives(
          const Vector &q, const Vector &dq, const Vector &tau, const Vector3 &gravity = Vector3(0, 0, -9.81),
          const std::map<std::string, Wrench<T>> &wrenches = {}) const;

        /// Joint-space inertia matrix (CRBA).
        [[nodiscard]] Matrix getMassMatrix(const Vector &q) const;

        /// The inverse of the joint-space inertia matrix, M(q)^-1 (symmetric), without forming M: an articulated-body
        /// recursion in O(n^2). With followers, (G^T M G)^-1 by Eigen's Cholesky factorisation (LLT) of getMassMatrix.
        /// Throws SingularMassMatrixError as computeJointAccelerations does.
        [[nodiscard]] Matrix computeMinverse(const Vector &q) const;

        /// For a link: the body it belongs to (-1: the fixed base) and its pose in that body's frame.
        [[nodiscard]] std::pair<int, Motor<T>> getLinkPlacement(const std::string &link) const;

      protected:
        /// The prepared rigid-body model (after finalize()), an implementation type: the public interface is
        /// this class's (and Manipulator's) functions.
        [[nodiscard]] const detail::RigidBodyModel<T, Eigen::Dynamic> &getModel() const;

      private:
        /// How body b's coordinate follows the independent ones: multiplier * q(index) + offset (index -1: constant).
        struct Coupling
        {
            int index = -1;
            T multiplier = T(1);
            T offset = T(0);
        };

        /// Checks every joint (connection, motion, mimic) and records each child link's parent joint in parent_joint.
        void validateJoints(std::map<std::string, std::string> &parent_joint) const;
        /// Throws the SystemError "joint 'name': problem" for the joint.
        [[noreturn]] static void failJoint(const Joint<T> &joint, const std::string &problem);
        /// Checks a joint's parent and child links: both set, existing, distinct, and the child without another parent joint.
        void validateConnection(const Joint<T> &joint, const std::map<std::string, std::string> &parent_joint) const;
        /// Checks a moving joint's axis (non-zero, finite) and limits (lower <= upper, velocity and effort >= 0).
        void validateMotion(const Joint<T> &joint) const;
        /// Checks a follower's mimic: a finite multiplier and offset, a master joint that exists.
        void validateMimic(const Joint<T> &joint) const;
        /// Checks each link's inertia, slight violations accepted unless the inertia policy is strict.
        void validateInertias() const;
        void findRoot(const std::map<std::string, std::string> &parent_joint);
        void buildBodies();
        void resolveFollowers();
        [[nodiscard]] Coupling resolveFollower(const Joint<T> &joint, const std::map<std::string, int> &independent) const;
        [[nodiscard]] Vector expandRates(const Vector &dq) const;
        [[nodiscard]] Vector reduceForces(const Vector &tau_all) const;
        void requireFinalized(const char *what) const;
        /// The joint named `joint`, to be changed by `call` (the system is no longer finalized); SystemError naming the
        /// nearest joints when there is none.
        Joint<T> &jointToEdit(const std::string &joint, const char *call);
        void checkSize(const Vector &v, const char *what, const char *argument) const;
        [[nodiscard]] detail::BodyArray<detail::Vector6<T>, Eigen::Dynamic> externalForces(const std::map<std::string, Wrench<T>> &wrenches) const;

        std::string name_;
        std::vector<Link<T>> links_;
        std::vector<Joint<T>> joints_;
        std::map<std::string, int> link_index_;
        std::map<std::string, int> joint_index_;
        std::map<std::string, KinematicChain<T>> chains_;

        bool finalized_ = false;
        std::string root_;
        std::vector<std::string> joint_names_;
        std::vector<std::string> moving_joint_names_;
        std::vector<Coupling> coupling_;  // per body
        bool has_followers_ = false;
        std::vector<std::string> warnings_;
        std::map<std::string, std::map<std::string, T>> configurations_;
        InertiaPolicy inertia_policy_ = InertiaPolicy::strict;
        detail::RigidBodyModel<T, Eigen::Dynamic> model_;
        std::vector<int> link_body_;
        std::vector<Motor<T>> link_offset_;
    };

#if GAFRO_EXTERN_ROBOTS
    // Compiled in gafro::io (src/robot/System.cpp); see CompiledRobots.hpp.
    extern template class Joint<double>;
    extern template class Link<double>;
    extern template class System<double>;
#endif

}  // namespace gafro
