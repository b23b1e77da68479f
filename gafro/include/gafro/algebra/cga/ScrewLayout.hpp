// The coefficient layout of screws: generators, twists, wrenches and Jacobian columns.
#pragma once

#include <Eigen/Core>

namespace gafro
{
    /// The one place where the layout of screw-like bivectors is written out. Motor::Generator, Twist, Wrench
    /// and every column of a Manipulator Jacobian store the blades (e12, e13, e23, e1i, e2i, e3i). A 3-vector
    /// w (a rotation axis times its angle, an angular velocity, a torque) is the bivector with (e12, e13, e23)
    /// = (wz, -wy, wx), its dual in the Euclidean subspace; the linear part v (a translation, a velocity, a
    /// force) is (e1i, e2i, e3i) as it is. The map between w and its bivector coefficients is its own inverse.
    template <class T>
    struct ScrewLayout
    {
        using Vector3 = Eigen::Matrix<T, 3, 1>;
        using Vector6 = Eigen::Matrix<T, 6, 1>;

        /// (e12, e13, e23) of a 3-vector, or the 3-vector of (e12, e13, e23): (v2, -v1, v0).
        template <class D>
        [[nodiscard]] static Vector3 dual(const Eigen::MatrixBase<D> &v)
        {
            return Vector3(v(2), -v(1), v(0));
        }

        /// The six coefficients of the screw with angular part w and linear part v.
        template <class A, class L>
        [[nodiscard]] static Vector6 coefficients(const Eigen::MatrixBase<A> &angular, const Eigen::MatrixBase<L> &linear)
        {
            Vector6 g;
            g << angular(2), -angular(1), angular(0), linear(0), linear(1), linear(2);
            return g;
        }

        /// The angular part w of six coefficients (or of a Jacobian column).
        template <class D>
        [[nodiscard]] static Vector3 angular(const Eigen::MatrixBase<D> &g)
        {
            return Vector3(g(2), -g(1), g(0));
        }

        /// The linear part v of six coefficients.
        template <class D>
        [[nodiscard]] static Vector3 linear(const Eigen::MatrixBase<D> &g)
        {
            return Vector3(g(3), g(4), g(5));
        }

        /// A 6 x n matrix whose columns are screws, rewritten with rows (v, w): the order of KDL::Jacobian,
        /// KDL::Twist and geometry_msgs/Twist.
        template <class D>
        [[nodiscard]] static Eigen::Matrix<T, 6, D::ColsAtCompileTime> toLinearAngular(const Eigen::MatrixBase<D> &screws)
        {
            Eigen::Matrix<T, 6, D::ColsAtCompileTime> out(6, screws.cols());
            for (Eigen::Index i = 0; i < screws.cols(); ++i)
            {
                out.col(i) << linear(screws.col(i)), angular(screws.col(i));
            }
            return out;
        }
    };

}  // namespace gafro
