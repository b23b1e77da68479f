// Serial manipulators with N degrees of freedom: fixed-size kinematics and dynamics.
#pragma once

#include <array>

#include <gafro/robot/System.hpp>
#include <random>

namespace gafro
{
    /// `system` with every moving joint off the chain from the root to `end_effector_joint` (a gripper's
    /// fingers, another arm) fixed at 0 clamped into its limits (a follower at its coupled value), so that a
    /// Manipulator can be made of the chain. `held`, when given, receives each joint made fixed with its
    /// position. Throws std::invalid_argument for a joint off the chain that follows a joint on it.
    template <class T>
    [[nodiscard]] System<T> holdingJointsOffChain(const System<T> &system, const std::string &end_effector_joint,
                                                  std::vector<std::pair<std::string, T>> *held = nullptr);

    /// A System whose moving joints form one chain from the root to an end-effector joint. With a compile-time
    /// N, joint vectors, Jacobians and matrices are fixed-size; no call allocates, and the workspace of every
    /// algorithm lives on the caller's stack (calls on one manipulator from several threads are safe). With
    /// N = Eigen::Dynamic the number of joints is the chain's, decided at run time (a robot_description): the
    /// same kinematics, Jacobians and inverse kinematics on dynamic-size vectors (which allocate), and the
    /// dynamics of System (an end-effector wrench is given as a named link wrench there).
    template <class T, int N>
    class Manipulator : public System<T>
    {
        static_assert(N >= 1 || N == Eigen::Dynamic, "Manipulator<T, N>: N is the number of moving joints, a positive compile-time constant "
                                                     "or Eigen::Dynamic (the chain's number, decided at run time)");

      public:
        using Vector = Eigen::Matrix<T, N, 1>;
        using Matrix = Eigen::Matrix<T, N, N>;
        using Vector3 = Eigen::Matrix<T, 3, 1>;
        /// Rows [e12, e13, e23, e1i, e2i, e3i] (ScrewLayout, as Motor::Generator and Twist), one column per joint.
        using GeometricJacobian = Eigen::Matrix<T, 6, N>;
        /// Rows: the eight motor coefficients.
        using AnalyticJacobian = Eigen::Matrix<T, 8, N>;

        /// Takes a finalized system; throws std::invalid_argument when the chain to `end_effector_joint` has
        /// not N moving joints or the system has moving joints off that chain.
        Manipulator(System<T> system, const std::string &end_effector_joint);

        [[nodiscard]] const std::string &getEEJoint() const;

        /// The number of joints of the chain: N, or the chain's for N = Eigen::Dynamic.
        [[nodiscard]] int dof() const
        {
            if constexpr (N == Eigen::Dynamic)
            {
                return static_cast<int>(chain_.bodies.size());
            }
            else
            {
                return N;
            }
        }

        /// Pose of the end-effector frame (the child link of the end-effector joint) in the root frame.
        [[nodiscard]] Motor<T> getEEMotor(const Vector &q) const;

        /// Pose of the frame of moving joint i (its child link frame) at q.
        [[nodiscard]] Motor<T> getJointMotor(int i, const Vector &q) const;

        /// The geometric Jacobian of the end effector: J dq is its twist, in the Twist layout (ScrewLayout:
        /// rows e12, e13, e23 hold the angular velocity, rows e1i, e2i, e3i a linear velocity), expressed in
        /// `frame` (see ReferenceFrame). `end_effector`, when given, receives the end-effector motor of the
        /// same pass of kinematics. ScrewLayout<T>::toLinearAngular gives the rows in KDL's (v, w) order.
        [[nodiscard]] GeometricJacobian getJacobian(const Vector &q, ReferenceFrame frame, Motor<T> *end_effector = nullptr) const;

        /// d(EE motor coefficients)/dq: column i is (-1/2 L_i) M_ee for the joint's screw L_i in the world frame.
        [[nodiscard]] AnalyticJacobian getEEAnalyticJacobian(const Vector &q) const;

        /// The paper's name for getJacobian(q, ReferenceFrame::world): column i is the unit screw
        /// L_i = M_i B_i ~M_i of joint i.
        [[nodiscard]] GeometricJacobian getEEGeometricJacobian(const Vector &q) const;

        /// The paper's name for getJacobian(q, ReferenceFrame::local): columns ~M_ee L_i M_ee.
        [[nodiscard]] GeometricJacobian getEEFrameJacobian(const Vector &q) const;

        [[nodiscard]] const Vector &getJointLimitsMin() const;
        [[nodiscard]] const Vector &getJointLimitsMax() const;

        /// A configuration drawn uniformly within the limits (joints without finite limits in [-pi, pi]).
        template <class Generator>
            requires std::uniform_random_bit_generator<std::remove_cvref_t<Generator>>
        [[nodiscard]] Vector getRandomConfiguration(Generator &generator) const;
        [[nodiscard]] Vector getRandomConfiguration(std::uint64_t seed) const;

        /// RNEA with gravity (base frame) and an optional wrench the environment applies to the end
        /// effector, in the end-effector frame about its origin. The same torques as System::computeJointTorques
        /// (which stays callable here with dynamic-size vectors and named link wrenches), on fixed-size vectors
        /// without allocation.
        [[nodiscard]] Vector computeJointTorques(const Vector &q, const Vector &dq, const Vector &ddq,
                                                 const Vector3 &gravity = Vector3(0, 0, -9.81),
                                                 const Wrench<T> *end_effector_wrench = nullptr) const
            requires(N != Eigen::Dynamic);
        using System<T>::computeJointTorques;

        /// The torques of computeJointTorques, with the same arguments, and their analytic partial derivatives d tau / dq
        /// and d tau / d(dq) (see System::computeJointTorquesDerivatives), on fixed-size matrices without allocation. The
        /// end-effector wrench stays fixed in the end-effector frame as q changes, and its share -J^T f is differentiated.
        [[nodiscard]] JointTorquesDerivatives<T, N> computeJointTorquesDerivatives(const Vector &q, const Vector &dq, const Vector &ddq,
                                                                                   const Vector3 &gravity = Vector3(0, 0, -9.81),
                                                                                   const Wrench<T> *end_effector_wrench = nullptr) const
          requires(N != Eigen::Dynamic);
        using System<T>::computeJointTorquesDerivatives;

        /// ABA, same options; the accelerations of System::computeJointAccelerations.
        [[nodiscard]] Vector computeJointAccelerations(const Vector &q, const Vector &dq, const Vector &tau,
                                                       const Vector3 &gravity = Vector3(0, 0, -9.81),
                                                       const Wrench<T> *end_effector_wrench = nullptr) const
            requires(N != Eigen::Dynamic);
        using System<T>::computeJointAccelerations;

        /// The accelerations of computeJointAccelerations, with the same arguments, and their partial derivatives
        /// d ddq / dq = -M^-1 d tau / dq, d ddq / d(dq) = -M^-1 d tau / d(dq) and d ddq / d tau = M^-1 (see
        /// System::computeJointAccelerationsDerivatives), on fixed-size matrices without allocation.
        [[nodiscard]] JointAccelerationsDerivatives<T, N> computeJointAccelerationsDerivatives(const Vector &q, const Vector &dq, const Vector &tau,
                                                                                               const Vector3 &gravity = Vector3(0, 0, -9.81),
                                                                                               const Wrench<T> *end_effector_wrench = nullptr) const
          requires(N != Eigen::Dynamic);
        using System<T>::computeJointAccelerationsDerivatives;

        /// computeJointAccelerations(q, dq, tau, gravity), and into gravity_torques the gravity torques g(q) =
        /// computeJointTorques(q, 0, 0, gravity) (equal up to rounding) from the same articulated-body pass: the
        /// subtrees' masses and first moments, a few products per joint instead of a second recursion and its own
        /// trigonometry. For a caller that needs both at one state (the control cost of an optimal-control rollout).
        [[nodiscard]] Vector computeJointAccelerationsAndGravity(const Vector &q, const Vector &dq, const Vector &tau, const Vector3 &gravity,
                                                                 Vector &gravity_torques) const requires(N != Eigen::Dynamic);

        /// computeJointAccelerationsDerivatives(q, dq, tau, gravity), and into gravity_torques g(q) with d g / dq
        /// (computeJointTorquesDerivatives(q, 0, 0, gravity) equal up to rounding; .dv is zero) from the composite
        /// inertias of the same recursion, instead of a second one.
        [[nodiscard]] JointAccelerationsDerivatives<T, N> computeJointAccelerationsDerivativesAndGravity(
          const Vector &q, const Vector &dq, const Vector &tau, const Vector3 &gravity, JointTorquesDerivatives<T, N> &gravity_torques) const
          requires(N != Eigen::Dynamic);

        /// CRBA; the matrix of System::getMassMatrix.
        [[nodiscard]] Matrix getMassMatrix(const Vector &q) const
            requires(N != Eigen::Dynamic);
        using System<T>::getMassMatrix;

        /// M(q)^-1 by the articulated-body recursion of System::computeMinverse, fixed-size, without allocation.
        [[nodiscard]] Matrix computeMinverse(const Vector &q) const requires(N != Eigen::Dynamic);
        using System<T>::computeMinverse;

      private:
        /// For the run-time size: std::invalid_argument when q has not dof() entries (a fixed size checks at compile time).
        void checkChainSize(const Vector &q, const char *what) const;
        [[nodiscard]] detail::BodyArray<detail::Vector6<T>, N> endEffectorForces(const Wrench<T> &wrench) const;
        /// getJacobian(q, ReferenceFrame::local), in one pass from the end effector to the base.
        [[nodiscard]] GeometricJacobian bodyJacobian(const Vector &q, Motor<T> *end_effector) const;

        std::string ee_joint_;
        detail::RigidBodyModel<T, N> chain_;
        Motor<T> ee_offset_;  // EE frame in the last body frame
        Vector lower_, upper_;
    };

#if GAFRO_EXTERN_ROBOTS
    // Compiled in gafro::io (src/robot/Manipulator*.cpp); see CompiledRobots.hpp.
    extern template System<double> holdingJointsOffChain(const System<double> &, const std::string &, std::vector<std::pair<std::string, double>> *);
    extern template class Manipulator<double, 6>;
    extern template class Manipulator<double, 7>;
    extern template class Manipulator<double, Eigen::Dynamic>;
#endif

}  // namespace gafro
