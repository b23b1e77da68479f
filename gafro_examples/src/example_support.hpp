// What the tutorial programs share: a log of the independent checks they perform.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <iostream>
#include <string>

namespace examples
{
    /// Collects the numerical discrepancies of the independent checks and prints each one.
    struct ErrorLog
    {
        double max_error = 0.0;

        void add(const std::string &label, double error)
        {
            std::cout << "  verify " << label << ": " << error << "\n";
            if (std::isnan(max_error))
            {
                return;
            }
            if (std::isnan(error) || error > max_error)
            {
                max_error = error;
            }
        }
    };

    template <class A, class B>
    double maxAbsDiff(const A &a, const B &b)
    {
        return (a - b).cwiseAbs().maxCoeff();
    }

    /// The Panda's tool centre point from its published modified DH parameters (Craig's convention,
    /// T_i = Rx(alpha_i) Tx(a_i) Rz(q_i) Tz(d_i)), followed by the flange (0.107 m) and the TCP (0.1034 m)
    /// along z: an Eigen-only reference for the Franka tutorials.
    inline Eigen::Isometry3d dhPose(const Eigen::Matrix<double, 7, 1> &q)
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
        t.translate(Eigen::Vector3d(0.0, 0.0, 0.107 + 0.1034));
        return t;
    }
}  // namespace examples
