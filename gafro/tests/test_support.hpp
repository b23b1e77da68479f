// Shared helpers of the gafro tests: the scalar types every typed test runs with, their tolerances, and
// seeded random geometry.
#pragma once

#include <Eigen/Geometry>
#include <gafro/gafro.hpp>
#include <gtest/gtest.h>
#include <random>
#include <unsupported/Eigen/AutoDiff>

namespace gafro::test
{
    using AutoDiff = Eigen::AutoDiffScalar<Eigen::Matrix<double, 6, 1>>;
    using ScalarTypes = ::testing::Types<float, double, AutoDiff>;

    /// Test tolerance per scalar type: float results are checked to float precision.
    template <class T>
    double tolerance()
    {
        return std::is_same_v<T, float> ? 2e-4 : 1e-9;
    }

    template <class T>
    double value(const T &x)
    {
        return static_cast<double>(valueOf(x));
    }

    template <class T, int r, int c>
    Eigen::Matrix<double, r, c> values(const Eigen::Matrix<T, r, c> &m)
    {
        Eigen::Matrix<double, r, c> out;
        for (int i = 0; i < r; ++i)
        {
            for (int j = 0; j < c; ++j)
            {
                out(i, j) = value(m(i, j));
            }
        }
        return out;
    }

    template <class T>
    Eigen::Matrix<T, 3, 1> cast(const Eigen::Vector3d &v)
    {
        return Eigen::Matrix<T, 3, 1>(T(v.x()), T(v.y()), T(v.z()));
    }

    /// Number of samples of each property test.
    inline constexpr int samples = 10000;

    class Random
    {
      public:
        explicit Random(unsigned seed) : rng_(seed)
        {}

        double uniform(double a, double b)
        {
            return std::uniform_real_distribution<double>(a, b)(rng_);
        }

        Eigen::Vector3d vector(double range = 2.0)
        {
            return Eigen::Vector3d(uniform(-range, range), uniform(-range, range), uniform(-range, range));
        }

        Eigen::Vector3d unit()
        {
            Eigen::Vector3d v;
            do
            {
                v = vector(1.0);
            } while (v.norm() < 0.1 || v.norm() > 1.0);
            return v.normalized();
        }

        /// A random rigid transformation with rotation angle in [0, pi].
        Eigen::Isometry3d isometry()
        {
            Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
            t.linear() = Eigen::AngleAxisd(uniform(0.0, M_PI), unit()).toRotationMatrix();
            t.translation() = vector();
            return t;
        }

        std::mt19937 &engine()
        {
            return rng_;
        }

      private:
        std::mt19937 rng_;
    };

}  // namespace gafro::test
