// The pose cost of inverse kinematics: the logarithm of the relative motor.
#pragma once

#include <gafro/robot/Manipulator.hxx>

namespace gafro
{
    /// Residual r(q) = log(~T M(q)) in Motor::Generator coordinates (e12, e13, e23, e1i, e2i, e3i) for the
    /// end-effector motor M(q) and the target T: the screw taking the target frame to the end-effector
    /// frame, in the target frame (its rotational part has the norm of the rotation angle, in radians; its
    /// translational part is in metres). Zero exactly when the end effector is at the target.
    ///
    /// The Jacobian is exact everywhere: with the body Jacobian Jb, dr/dq = Jlog(r) Jb, where Jlog is the
    /// right Jacobian of log (the identity at the solution, so the Gauss-Newton Hessian keeps full rank there).
    template <class T, int N>
    class SingleManipulatorMotorCost
    {
      public:
        static constexpr int residual_size = 6;
        using Vector = Eigen::Matrix<T, N, 1>;
        using Residual = Eigen::Matrix<T, 6, 1>;
        using Jacobian = Eigen::Matrix<T, 6, N>;

        SingleManipulatorMotorCost(const Manipulator<T, N> &manipulator, const Motor<T> &target);

        const Manipulator<T, N> &getManipulator() const;

        Residual getError(const Vector &q) const;
        Jacobian getJacobian(const Vector &q) const;
        /// Residual and Jacobian at once (one forward kinematics).
        void getErrorAndJacobian(const Vector &q, Residual &error, Jacobian &jacobian) const;

        /// 0.5 |r|^2, its gradient J^T r and the Gauss-Newton Hessian J^T J.
        T getValue(const Vector &q) const;
        Vector getGradient(const Vector &q) const;
        Eigen::Matrix<T, N, N> getHessian(const Vector &q) const;

      private:
        const Manipulator<T, N> *manipulator_;
        Motor<T> target_inverse_;
    };

    template <class T, int N>
    SingleManipulatorMotorCost<T, N>::SingleManipulatorMotorCost(const Manipulator<T, N> &manipulator, const Motor<T> &target)
      : manipulator_(&manipulator), target_inverse_(target.inverse())
    {}

    template <class T, int N>
    const Manipulator<T, N> &SingleManipulatorMotorCost<T, N>::getManipulator() const
    {
        return *manipulator_;
    }

    template <class T, int N>
    auto SingleManipulatorMotorCost<T, N>::getError(const Vector &q) const -> Residual
    {
        return Motor<T>(target_inverse_ * manipulator_->getEEMotor(q)).log().vector();
    }

    template <class T, int N>
    void SingleManipulatorMotorCost<T, N>::getErrorAndJacobian(const Vector &q, Residual &error, Jacobian &jacobian) const
    {
        Motor<T> ee;
        const auto frame_jacobian = manipulator_->getEEFrameJacobian(q, ee);
        const Motor<T> relative(target_inverse_ * ee);
        error = relative.log().vector();
        jacobian = relative.logJacobian() * frame_jacobian;
    }

    template <class T, int N>
    auto SingleManipulatorMotorCost<T, N>::getJacobian(const Vector &q) const -> Jacobian
    {
        Residual e;
        Jacobian j;
        getErrorAndJacobian(q, e, j);
        return j;
    }

    template <class T, int N>
    T SingleManipulatorMotorCost<T, N>::getValue(const Vector &q) const
    {
        return T(0.5) * getError(q).squaredNorm();
    }

    template <class T, int N>
    auto SingleManipulatorMotorCost<T, N>::getGradient(const Vector &q) const -> Vector
    {
        Residual e;
        Jacobian j;
        getErrorAndJacobian(q, e, j);
        return j.transpose() * e;
    }

    template <class T, int N>
    Eigen::Matrix<T, N, N> SingleManipulatorMotorCost<T, N>::getHessian(const Vector &q) const
    {
        const Jacobian j = getJacobian(q);
        return j.transpose() * j;
    }

}  // namespace gafro
