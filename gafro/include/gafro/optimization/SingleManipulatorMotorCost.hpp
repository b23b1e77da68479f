// The pose cost of inverse kinematics: the logarithm of the relative motor.
#pragma once

#include <gafro/optimization/LeastSquaresCost.hpp>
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
    class SingleManipulatorMotorCost : public LeastSquaresCost<SingleManipulatorMotorCost<T, N>, T, N, 6>
    {
      public:
        using Base = LeastSquaresCost<SingleManipulatorMotorCost<T, N>, T, N, 6>;
        using typename Base::Jacobian;
        using typename Base::Residual;
        using typename Base::Vector;

        SingleManipulatorMotorCost(const Manipulator<T, N> &manipulator, const Motor<T> &target);

        [[nodiscard]] const Manipulator<T, N> &getManipulator() const;

        [[nodiscard]] Residual getError(const Vector &q) const;
        /// Residual and Jacobian at once (one forward kinematics). getJacobian, getValue (0.5 |r|^2),
        /// getGradient (J^T r) and getHessian (J^T J) come from LeastSquaresCost.
        void getErrorAndJacobian(const Vector &q, Residual &error, Jacobian &jacobian) const;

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
        const auto frame_jacobian = manipulator_->getJacobian(q, ReferenceFrame::local, &ee);
        const Motor<T> relative(target_inverse_ * ee);
        const typename Motor<T>::Generator log = relative.log();
        error = log.vector();
        jacobian.noalias() = Motor<T>::logJacobian(log) * frame_jacobian;
    }

}  // namespace gafro
