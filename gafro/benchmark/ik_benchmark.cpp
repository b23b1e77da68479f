// Inverse kinematics of the Franka Emika Panda: gafro beside Orocos KDL's ChainIkSolverPos_LMA on the same
// targets and starts. Targets are the poses of seeded random configurations within the limits; starts are
// other such configurations. Success: position error <= 1e-6 m and rotation error <= 1e-6 rad (and, for
// gafro, within the joint limits, which KDL's solver does not know). Then the same for primitive targets.
#include "ik_benchmark_peers.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <gafro/optimization.hpp>
#include <iomanip>
#include <iostream>
#include <vector>

namespace
{
    using Vector7 = Eigen::Matrix<double, 7, 1>;

    struct Stats
    {
        std::vector<double> times;
        std::vector<int> iterations;
        int successes = 0;

        void print(const std::string &label) const
        {
            std::vector<double> t = times;
            std::vector<int> it = iterations;
            std::sort(t.begin(), t.end());
            std::sort(it.begin(), it.end());
            const std::size_t n = t.size();
            std::cout << std::left << std::setw(22) << label << std::right << std::fixed << std::setprecision(2) << std::setw(9)
                      << 100.0 * successes / n << " %" << std::setprecision(1) << std::setw(11) << t[n / 2] << std::setw(11) << t[n * 95 / 100];
            if (!it.empty())
            {
                std::cout << std::setw(9) << it[n / 2] << std::setw(9) << it[n * 95 / 100];
            }
            std::cout << "\n";
        }
    };

    /// Position and rotation errors of two poses.
    std::pair<double, double> poseError(const Eigen::Matrix4d &a, const Eigen::Matrix4d &b)
    {
        const Eigen::Matrix3d r = a.topLeftCorner<3, 3>().transpose() * b.topLeftCorner<3, 3>();
        const double angle = Eigen::AngleAxisd(r).angle();
        return { (a.topRightCorner<3, 1>() - b.topRightCorner<3, 1>()).norm(), std::abs(angle) };
    }

    template <class Cost>
    void run(Stats &stats, const gafro::FrankaEmikaRobot<double> &robot, const Cost &cost, const Vector7 &q0, double tolerance, const auto &check)
    {
        const auto start = std::chrono::steady_clock::now();
        const auto result = gafro::solveInverseKinematics(robot, cost, q0);
        stats.times.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
        stats.iterations.push_back(result.iterations);
        check(result.q);
        if (result.converged() && cost.getError(result.q).norm() <= tolerance)
        {
            ++stats.successes;
        }
    }
}  // namespace

int main(int argc, char **argv)
{
    const int samples = argc > 1 ? std::atoi(argv[1]) : 10000;
    const std::string urdf = gafro::robotDirectory() + "/panda.urdf";
    const gafro::FrankaEmikaRobot<double> robot;
    // The defaults are what is measured: every call below passes no options.
    const gafro::InverseKinematicsOptions<double> options;
    int non_finite = 0, outside = 0;
    const auto check = [&](const Vector7 &q) {
        non_finite += q.allFinite() ? 0 : 1;
        outside += ((q - robot.getJointLimitsMin()).minCoeff() < 0 || (robot.getJointLimitsMax() - q).minCoeff() < 0) ? 1 : 0;
    };

    std::mt19937_64 rng(2024);
    Stats gafro_stats, kdl_stats;
    for (int k = 0; k < samples; ++k)
    {
        const Vector7 qt = robot.getRandomConfiguration(rng), q0 = robot.getRandomConfiguration(rng);
        const gafro::Motor<double> target = robot.getEEMotor(qt);
        const Eigen::Matrix4d goal = target.toTransformationMatrix();

        const auto start = std::chrono::steady_clock::now();
        const auto result = gafro::solveInverseKinematics(robot, target, q0);
        gafro_stats.times.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
        gafro_stats.iterations.push_back(result.iterations);
        check(result.q);
        const auto [dp, da] = poseError(robot.getEEMotor(result.q).toTransformationMatrix(), goal);
        if (result.converged() && dp <= 1e-6 && da <= 1e-6)
        {
            ++gafro_stats.successes;
        }

        std::array<double, 16> g;
        std::array<double, 7> init;
        for (int r = 0; r < 4; ++r)
        {
            for (int c = 0; c < 4; ++c)
            {
                g[4 * r + c] = goal(r, c);
            }
        }
        for (int i = 0; i < 7; ++i)
        {
            init[i] = q0(i);
        }
        const peers::KdlIkResult kr = peers::solveKdl(urdf, g, init);
        kdl_stats.times.push_back(kr.microseconds);
        const std::array<double, 16> reached = peers::kdlPose(urdf, kr.q);
        const Eigen::Matrix4d kdl_pose = Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(reached.data());
        const auto [kp, ka] = poseError(kdl_pose, goal);
        if (kr.code >= 0 && kp <= 1e-6 && ka <= 1e-6)
        {
            ++kdl_stats.successes;
        }
    }
    std::cout << "gafro built with " << GAFRO_BENCHMARK_FLAGS << "; KDL is Debian's generic x86-64 build\n";
    std::cout << "Franka Emika Panda, " << samples << " reachable poses from random starts, gafro with default options (" << options.restarts
              << " restarts at most, " << options.max_iterations << " iterations per start, |r| <= " << options.tolerance << ")\n";
    std::cout << std::left << std::setw(22) << "solver" << std::right << std::setw(11) << "success" << std::setw(11) << "median us" << std::setw(11)
              << "p95 us" << std::setw(9) << "it med" << std::setw(9) << "it p95\n";
    gafro_stats.print("gafro pose (LM)");
    kdl_stats.times.shrink_to_fit();
    Stats kdl_print = kdl_stats;
    kdl_print.iterations.clear();
    kdl_print.print("KDL ChainIkSolverPos_LMA");

    // Primitive targets: a point 5 cm along the tool axis and the tool axis itself.
    const gafro::Point<double> tip(0.0, 0.0, 0.05);
    const gafro::Line<double> axis(gafro::Point<double>(0.0, 0.0, 0.0), gafro::Point<double>(0.0, 0.0, 1.0));
    const int primitive_samples = std::max(1, samples / 10);
    std::vector<std::pair<std::string, Stats>> rows(10);
    for (int k = 0; k < primitive_samples; ++k)
    {
        const Vector7 qt = robot.getRandomConfiguration(rng), q0 = robot.getRandomConfiguration(rng);
        const gafro::Motor<double> m = robot.getEEMotor(qt);
        const gafro::Point<double> p = m.apply(tip);
        const gafro::Line<double> l = m.apply(axis);
        const Eigen::Vector3d x = p.getEuclideanPoint(), d = l.getDirection(), u = d.unitOrthogonal(), w = d.cross(u);
        using gafro::Point;
        const auto at = [&](const Eigen::Vector3d &v) { return Point<double>(Eigen::Vector3d(v)); };
        int row = 0;
        const auto go = [&](const char *name, const auto &cost) {
            rows[row].first = name;
            run(rows[row].second, robot, cost, q0, 1e-9, check);
            ++row;
        };
        go("point-point", gafro::SingleManipulatorTarget<double, 7, Point<double>, Point<double>>(robot, tip, p));
        go("point-line", gafro::SingleManipulatorTarget<double, 7, Point<double>, gafro::Line<double>>(robot, tip, gafro::Line<double>(p, at(x + u))));
        go("point-pointpair", gafro::SingleManipulatorTarget<double, 7, Point<double>, gafro::PointPair<double>>(robot, tip, gafro::PointPair<double>(p, at(x + 0.3 * u))));
        go("point-circle",
           gafro::SingleManipulatorTarget<double, 7, Point<double>, gafro::Circle<double>>(robot, tip, gafro::Circle<double>(p, at(x + 0.2 * u), at(x + 0.1 * w))));
        go("point-plane", gafro::SingleManipulatorTarget<double, 7, Point<double>, gafro::Plane<double>>(robot, tip, gafro::Plane<double>(p, at(x + u), at(x + w))));
        go("point-sphere", gafro::SingleManipulatorTarget<double, 7, Point<double>, gafro::Sphere<double>>(robot, tip, gafro::Sphere<double>(at(x + 0.2 * u), 0.2)));
        go("line-point", gafro::SingleManipulatorTarget<double, 7, gafro::Line<double>, Point<double>>(robot, axis, at(x + 0.3 * d)));
        go("line-line", gafro::SingleManipulatorTarget<double, 7, gafro::Line<double>, gafro::Line<double>>(robot, axis, l));
        go("plane-plane", gafro::SingleManipulatorTarget<double, 7, gafro::Plane<double>, gafro::Plane<double>>(
                            robot, gafro::Plane<double>::fromNormalAndDistance(Eigen::Vector3d::UnitZ(), 0.05), m.apply(gafro::Plane<double>::fromNormalAndDistance(Eigen::Vector3d::UnitZ(), 0.05))));
        go("line-plane", gafro::SingleManipulatorTarget<double, 7, gafro::Line<double>, gafro::Plane<double>>(robot, axis, gafro::Plane<double>(p, at(x + d), at(x + u))));
    }
    std::cout << "\nprimitive targets, " << primitive_samples << " each (success: converged and residual <= 1e-9)\n";
    for (const auto &[name, stats] : rows)
    {
        stats.print(name);
    }
    std::cout << "\nsolutions with a NaN: " << non_finite << ", outside the joint limits: " << outside << "\n";
    return non_finite == 0 && outside == 0 ? 0 : 1;
}
