// Serial manipulators with N degrees of freedom: fixed-size kinematics and dynamics.
#pragma once

#include <array>

#include <gafro/robot/System.hpp>
#include <random>

namespace gafro
{
    /// A System whose moving joints form one chain from the root to an end-effector joint. Joint vectors,
    /// Jacobians and matrices are fixed-size; no call allocates, and the workspace of every algorithm lives
    /// on the caller's stack (calls on one manipulator from several threads are safe).
    template <class T, int N>
    class Manipulator : public System<T>
    {
      public:
        using Vector = Eigen::Matrix<T, N, 1>;
        using Matrix = Eigen::Matrix<T, N, N>;
        using Vector3 = Eigen::Matrix<T, 3, 1>;
        /// Rows [e12, e13, e23, e1i, e2i, e3i] (Motor::Generator / Twist layout), one column per joint.
        using GeometricJacobian = Eigen::Matrix<T, 6, N>;
        /// Rows: the eight motor coefficients.
        using AnalyticJacobian = Eigen::Matrix<T, 8, N>;

        /// Takes a finalized system; throws std::invalid_argument when the chain to `end_effector_joint` has
        /// not N moving joints or the system has moving joints off that chain.
        Manipulator(System<T> system, const std::string &end_effector_joint);

        const std::string &getEEJoint() const;

        /// Pose of the end-effector frame (the child link of the end-effector joint) in the root frame.
        Motor<T> getEEMotor(const Vector &q) const;

        /// Pose of the frame of moving joint i (its child link frame) at q.
        Motor<T> getJointMotor(int i, const Vector &q) const;

        /// d(EE motor coefficients)/dq: column i is (-1/2 L_i) M_ee for the joint's screw L_i.
        AnalyticJacobian getEEAnalyticJacobian(const Vector &q) const;

        /// Spatial Jacobian at the base origin: column i is the unit screw L_i = M_i B_i ~M_i of joint i, so
        /// that the EE twist (angular velocity; velocity of the point at the base origin) is J dq.
        GeometricJacobian getEEGeometricJacobian(const Vector &q) const;

        /// The geometric Jacobian in the end-effector frame (body Jacobian): columns ~M_ee L_i M_ee.
        GeometricJacobian getEEFrameJacobian(const Vector &q) const;

        /// The EE motor and the frame Jacobian from one pass of forward kinematics.
        GeometricJacobian getEEFrameJacobian(const Vector &q, Motor<T> &end_effector) const;

        /// The geometric Jacobian, and the EE motor from the same pass.
        GeometricJacobian getEEGeometricJacobian(const Vector &q, Motor<T> &end_effector) const;

        /// The 6xN Jacobian [v of the EE origin; w] in base axes (KDL's ChainJntToJacSolver and Pinocchio's
        /// LOCAL_WORLD_ALIGNED convention).
        Eigen::Matrix<T, 6, N> getEEWorldAlignedJacobian(const Vector &q) const;

        const Vector &getJointLimitsMin() const;
        const Vector &getJointLimitsMax() const;

        /// A configuration drawn uniformly within the limits (joints without finite limits in [-pi, pi]).
        template <class Generator>
            requires std::uniform_random_bit_generator<std::remove_cvref_t<Generator>>
        Vector getRandomConfiguration(Generator &generator) const;
        Vector getRandomConfiguration(std::uint64_t seed) const;

        /// RNEA with gravity (base frame) and an optional wrench the environment applies to the end
        /// effector, in the end-effector frame about its origin.
        Vector computeJointTorques(const Vector &q, const Vector &dq, const Vector &ddq, const Vector3 &gravity = Vector3(0, 0, -9.81),
                                   const Wrench<T> *end_effector_wrench = nullptr) const;

        /// ABA, same options.
        Vector computeJointAccelerations(const Vector &q, const Vector &dq, const Vector &tau, const Vector3 &gravity = Vector3(0, 0, -9.81),
                                         const Wrench<T> *end_effector_wrench = nullptr) const;

        /// CRBA.
        Matrix getMassMatrix(const Vector &q) const;

        const detail::RigidBodyModel<T, N> &getChainModel() const;

      private:
        detail::BodyArray<detail::Vector6<T>, N> endEffectorForces(const Wrench<T> &wrench) const;
        /// The motor of each joint at its angle, in its parent's frame.
        std::array<Motor<T>, N> jointMotors(const Vector &q) const;

        std::string ee_joint_;
        detail::RigidBodyModel<T, N> chain_;
        Motor<T> ee_offset_;  // EE frame in the last body frame
        Vector lower_, upper_;
    };

}  // namespace gafro
