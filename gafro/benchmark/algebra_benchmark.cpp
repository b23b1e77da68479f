// gafro's algebra beside the Eigen equivalent of each operation, measured in the same process.
// Prints Google Benchmark's table, then one row per operation with the ratio gafro / Eigen.
#include "median_collector.hpp"

#include <Eigen/Dense>
#include <benchmark/benchmark.h>
#include <gafro/gafro.hpp>
#include <iomanip>
#include <iostream>
#include <map>
#include <random>
#include <vector>

namespace
{
    constexpr int count = 256;

    struct Inputs
    {
        std::vector<gafro::Motor<double>> motors;
        std::vector<Eigen::Isometry3d> isometries;
        std::vector<gafro::Point<double>> points;
        std::vector<Eigen::Vector3d> vectors;
        std::vector<Eigen::Vector3d> axes;
        std::vector<double> angles;

        Inputs()
        {
            std::mt19937 rng(1);
            std::uniform_real_distribution<double> u(-1.0, 1.0);
            for (int k = 0; k < count; ++k)
            {
                const Eigen::Vector3d axis = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
                const double angle = 3.0 * u(rng);
                const Eigen::Vector3d t(u(rng), u(rng), u(rng));
                Eigen::Isometry3d iso = Eigen::Isometry3d::Identity();
                iso.linear() = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
                iso.translation() = t;
                isometries.push_back(iso);
                motors.emplace_back(gafro::Translator<double>(t), gafro::Rotor<double>::fromAxisAngle(axis, angle));
                const Eigen::Vector3d p(2 * u(rng), 2 * u(rng), 2 * u(rng));
                vectors.push_back(p);
                points.emplace_back(p);
                axes.push_back(axis);
                angles.push_back(angle);
            }
        }
    };

    const Inputs &inputs()
    {
        static const Inputs i;
        return i;
    }

    void gafroMotorProduct(benchmark::State &state)
    {
        const auto &in = inputs();
        int i = 0;
        for (auto _ : state)
        {
            gafro::Motor<double> m = in.motors[i] * in.motors[(i + 1) & (count - 1)];
            benchmark::DoNotOptimize(m);
            i = (i + 1) & (count - 1);
        }
    }

    void eigenIsometryProduct(benchmark::State &state)
    {
        const auto &in = inputs();
        int i = 0;
        for (auto _ : state)
        {
            Eigen::Isometry3d m = in.isometries[i] * in.isometries[(i + 1) & (count - 1)];
            benchmark::DoNotOptimize(m);
            i = (i + 1) & (count - 1);
        }
    }

    void gafroMotorApplyPoint(benchmark::State &state)
    {
        const auto &in = inputs();
        int i = 0;
        for (auto _ : state)
        {
            gafro::Point<double> p = in.motors[i].apply(in.points[(i + 7) & (count - 1)]);
            benchmark::DoNotOptimize(p);
            i = (i + 1) & (count - 1);
        }
    }

    void eigenIsometryTimesVector(benchmark::State &state)
    {
        const auto &in = inputs();
        int i = 0;
        for (auto _ : state)
        {
            Eigen::Vector3d p = in.isometries[i] * in.vectors[(i + 7) & (count - 1)];
            benchmark::DoNotOptimize(p);
            i = (i + 1) & (count - 1);
        }
    }

    void gafroSphereFromFourPoints(benchmark::State &state)
    {
        const auto &in = inputs();
        int i = 0;
        for (auto _ : state)
        {
            gafro::Sphere<double> s(in.points[i], in.points[(i + 1) & (count - 1)], in.points[(i + 2) & (count - 1)],
                                    in.points[(i + 3) & (count - 1)]);
            benchmark::DoNotOptimize(s);
            i = (i + 1) & (count - 1);
        }
    }

    void eigenCircumsphere(benchmark::State &state)
    {
        // The Euclidean equivalent: centre from the 3x3 linear system 2 (xk - x0) . c = |xk|^2 - |x0|^2, and radius.
        const auto &in = inputs();
        int i = 0;
        for (auto _ : state)
        {
            const Eigen::Vector3d &a = in.vectors[i], &b = in.vectors[(i + 1) & (count - 1)], &c = in.vectors[(i + 2) & (count - 1)],
                                  &d = in.vectors[(i + 3) & (count - 1)];
            Eigen::Matrix3d m;
            m.row(0) = 2 * (b - a);
            m.row(1) = 2 * (c - a);
            m.row(2) = 2 * (d - a);
            const Eigen::Vector3d rhs(b.squaredNorm() - a.squaredNorm(), c.squaredNorm() - a.squaredNorm(), d.squaredNorm() - a.squaredNorm());
            Eigen::Vector4d sphere;
            sphere.head<3>() = m.inverse() * rhs;
            sphere(3) = (sphere.head<3>() - a).norm();
            benchmark::DoNotOptimize(sphere);
            i = (i + 1) & (count - 1);
        }
    }

    void gafroMotorLog(benchmark::State &state)
    {
        const auto &in = inputs();
        int i = 0;
        for (auto _ : state)
        {
            gafro::Motor<double>::Generator g = in.motors[i].log();
            benchmark::DoNotOptimize(g);
            i = (i + 1) & (count - 1);
        }
    }

    void eigenIsometryToAngleAxis(benchmark::State &state)
    {
        // The nearest Eigen equivalent of a motor logarithm: rotation matrix to angle-axis, plus the translation.
        const auto &in = inputs();
        int i = 0;
        for (auto _ : state)
        {
            const Eigen::AngleAxisd aa(in.isometries[i].linear());
            Eigen::Matrix<double, 6, 1> g;
            g << aa.angle() * aa.axis(), in.isometries[i].translation();
            benchmark::DoNotOptimize(g);
            i = (i + 1) & (count - 1);
        }
    }

    void gafroMotorFromAxisAngleTranslation(benchmark::State &state)
    {
        const auto &in = inputs();
        int i = 0;
        for (auto _ : state)
        {
            gafro::Motor<double> m(gafro::Translator<double>(in.vectors[i]), gafro::Rotor<double>::fromAxisAngle(in.axes[i], in.angles[i]));
            benchmark::DoNotOptimize(m);
            i = (i + 1) & (count - 1);
        }
    }

    void eigenIsometryFromAngleAxis(benchmark::State &state)
    {
        const auto &in = inputs();
        int i = 0;
        for (auto _ : state)
        {
            Eigen::Isometry3d m = Eigen::Translation3d(in.vectors[i]) * Eigen::AngleAxisd(in.angles[i], in.axes[i]);
            benchmark::DoNotOptimize(m);
            i = (i + 1) & (count - 1);
        }
    }

    struct Row
    {
        const char *operation;
        const char *gafro;
        const char *eigen;
        const char *target;
    };

    const std::vector<Row> rows = {
        { "motor * motor", "gafro/motor_product", "eigen/isometry_product", "<= 0.8 x Eigen" },
        { "motor.apply(point)", "gafro/motor_apply_point", "eigen/isometry_times_vector", "<= 3 x Eigen" },
        { "sphere from 4 points", "gafro/sphere_from_four_points", "eigen/circumsphere", "<= 6 ns" },
        { "motor log", "gafro/motor_log", "eigen/isometry_to_angle_axis", "<= 25 ns" },
        { "motor from axis, angle, t", "gafro/motor_from_axis_angle_translation", "eigen/isometry_from_angle_axis", "" },
    };

    using Collector = gafro_benchmark::MedianCollector;
}  // namespace

BENCHMARK(gafroMotorProduct)->Name("gafro/motor_product");
BENCHMARK(eigenIsometryProduct)->Name("eigen/isometry_product");
BENCHMARK(gafroMotorApplyPoint)->Name("gafro/motor_apply_point");
BENCHMARK(eigenIsometryTimesVector)->Name("eigen/isometry_times_vector");
BENCHMARK(gafroSphereFromFourPoints)->Name("gafro/sphere_from_four_points");
BENCHMARK(eigenCircumsphere)->Name("eigen/circumsphere");
BENCHMARK(gafroMotorLog)->Name("gafro/motor_log");
BENCHMARK(eigenIsometryToAngleAxis)->Name("eigen/isometry_to_angle_axis");
BENCHMARK(gafroMotorFromAxisAngleTranslation)->Name("gafro/motor_from_axis_angle_translation");
BENCHMARK(eigenIsometryFromAngleAxis)->Name("eigen/isometry_from_angle_axis");

int main(int argc, char **argv)
{
    benchmark::Initialize(&argc, argv);
    benchmark::AddCustomContext("flags (gafro and Eigen, one translation unit)", GAFRO_BENCHMARK_FLAGS);
    Collector collector;
    benchmark::RunSpecifiedBenchmarks(&collector);
    std::cout << "\n" << std::left << std::setw(28) << "operation" << std::right << std::setw(12) << "gafro ns" << std::setw(12) << "Eigen ns"
              << std::setw(10) << "ratio" << "  target\n";
    for (const Row &row : rows)
    {
        const auto g = collector.nanoseconds.find(row.gafro);
        const auto e = collector.nanoseconds.find(row.eigen);
        if (g == collector.nanoseconds.end() || e == collector.nanoseconds.end())
        {
            continue;
        }
        std::cout << std::left << std::setw(28) << row.operation << std::right << std::fixed << std::setprecision(2) << std::setw(12)
                  << g->second << std::setw(12) << e->second << std::setw(10) << g->second / e->second << "  " << row.target << "\n";
    }
    benchmark::Shutdown();
    return 0;
}
