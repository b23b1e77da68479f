// The Franka Emika Panda from its published modified Denavit-Hartenberg parameters, with Eigen only: the
// reference the Panda tests compare gafro's robot file with.
#pragma once

#include <Eigen/Geometry>
#include <numbers>

namespace gafro_test
{
    /// The pose of the Panda's tool centre point: the DH chain (Craig's convention, T_i = Rx(alpha_i) Tx(a_i)
    /// Rz(q_i) Tz(d_i)), then the flange (0.107 m), the hand turned by -45 degrees about z
    /// (franka_description's panda_hand_joint) and the TCP (0.1034 m) along z.
    inline Eigen::Isometry3d pandaDhPose(const Eigen::Matrix<double, 7, 1> &q)
    {
        constexpr double h = 0.5 * std::numbers::pi;
        const double a[7] = { 0.0, 0.0, 0.0, 0.0825, -0.0825, 0.0, 0.088 };
        const double d[7] = { 0.333, 0.0, 0.316, 0.0, 0.384, 0.0, 0.0 };
        const double alpha[7] = { 0.0, -h, h, h, -h, h, h };
        Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
        for (int i = 0; i < 7; ++i)
        {
            t.rotate(Eigen::AngleAxisd(alpha[i], Eigen::Vector3d::UnitX()));
            t.translate(Eigen::Vector3d(a[i], 0.0, 0.0));
            t.rotate(Eigen::AngleAxisd(q(i), Eigen::Vector3d::UnitZ()));
            t.translate(Eigen::Vector3d(0.0, 0.0, d[i]));
        }
        t.translate(Eigen::Vector3d(0.0, 0.0, 0.107));
        t.rotate(Eigen::AngleAxisd(-0.25 * std::numbers::pi, Eigen::Vector3d::UnitZ()));  // franka_description's hand mount
        t.translate(Eigen::Vector3d(0.0, 0.0, 0.1034));
        return t;
    }
}  // namespace gafro_test
