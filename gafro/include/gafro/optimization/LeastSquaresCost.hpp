// The common part of the inverse-kinematics costs: value, gradient and Gauss-Newton Hessian of
// 0.5 |r(q)|^2 from a cost's residual and Jacobian.
#pragma once

#include <Eigen/Core>

namespace gafro
{
    /// CRTP base: Derived provides getError(q) and getErrorAndJacobian(q, r, J).
    template <class Derived, class T, int N, int M>
    class LeastSquaresCost
    {
      public:
        static constexpr int residual_size = M;
        using Vector = Eigen::Matrix<T, N, 1>;
        using Residual = Eigen::Matrix<T, M, 1>;
        using Jacobian = Eigen::Matrix<T, M, N>;

        Jacobian getJacobian(const Vector &q) const
        {
            Residual r;
            Jacobian j;
            derived().getErrorAndJacobian(q, r, j);
            return j;
        }

        /// 0.5 |r|^2.
        T getValue(const Vector &q) const
        {
            return T(0.5) * derived().getError(q).squaredNorm();
        }

        /// J^T r.
        Vector getGradient(const Vector &q) const
        {
            Residual r;
            Jacobian j;
            derived().getErrorAndJacobian(q, r, j);
            return j.transpose() * r;
        }

        /// The Gauss-Newton Hessian J^T J.
        Eigen::Matrix<T, N, N> getHessian(const Vector &q) const
        {
            const Jacobian j = getJacobian(q);
            return j.transpose() * j;
        }

      private:
        const Derived &derived() const
        {
            return static_cast<const Derived &>(*this);
        }
    };

}  // namespace gafro
