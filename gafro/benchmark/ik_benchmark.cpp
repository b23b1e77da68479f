// Inverse kinematics of the Franka Emika Panda: gafro beside Orocos KDL's ChainIkSolverPos_LMA on the same
// targets and starts. Targets are the poses of seeded random configurations within the limits; starts are
// other such configurations. Success: position error <= 1e-6 m and rotation error <= 1e-6 rad (and, for
// gafro, within the joint limits, which KDL's solver does not know). Then the same for primitive targets.
#include "ik_benchmark_peers.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <gafro/optimization.hpp>
#if defined(GAFRO_BENCHMARK_HAS_URDF)
#include "../tests/tree_robots.hpp"
#include <gafro/urdf.hpp>
#endif
#include <iomanip>
#include <iostream>
#include <random>
#include <string>
#include <utility>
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

    /// The pose rows' statistics: gafro's fixed-size and run-time-size solvers and KDL's, on the same targets and starts.
    struct PoseStats
    {
        Stats fixed_size, run_time_size, kdl;
    };

    /// gafro's fixed-size solver from q0 towards target; a success is converged with the pose within 1e-6 of goal.
    void solvePose(Stats &stats, const gafro::FrankaEmikaRobot<double> &robot, const gafro::Motor<double> &target, const Vector7 &q0,
                   const Eigen::Matrix4d &goal, const auto &check)
    {
        const auto start = std::chrono::steady_clock::now();
        const auto result = gafro::solveInverseKinematics(robot, target, q0);
        stats.times.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
        stats.iterations.push_back(result.iterations);
        check(result.q);
        const auto [dp, da] = poseError(robot.getEEMotor(result.q).toTransformationMatrix(), goal);
        if (result.converged() && dp <= 1e-6 && da <= 1e-6)
        {
            ++stats.successes;
        }
    }

    /// The same solve with the run-time-size manipulator of the same chain.
    void solveRunTimeSizePose(Stats &stats, const gafro::Manipulator<double, Eigen::Dynamic> &dynamic, const gafro::Motor<double> &target,
                              const Vector7 &q0, const Eigen::Matrix4d &goal)
    {
        const Eigen::VectorXd q0_dynamic = q0;
        const auto begin = std::chrono::steady_clock::now();
        const auto r = gafro::solveInverseKinematics(dynamic, target, q0_dynamic);
        stats.times.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - begin).count());
        stats.iterations.push_back(r.iterations);
        const auto [ep, ea] = poseError(dynamic.getEEMotor(r.q).toTransformationMatrix(), goal);
        if (r.converged() && ep <= 1e-6 && ea <= 1e-6)
        {
            ++stats.successes;
        }
    }

    /// KDL's ChainIkSolverPos_LMA from q0 towards goal (its own timing), its solution checked with KDL's forward kinematics.
    void solveKdlPose(Stats &stats, const std::string &urdf, const Eigen::Matrix4d &goal, const Vector7 &q0)
    {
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
        stats.times.push_back(kr.microseconds);
        const std::array<double, 16> reached = peers::kdlPose(urdf, kr.q);
        const Eigen::Matrix4d kdl_pose = Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(reached.data());
        const auto [kp, ka] = poseError(kdl_pose, goal);
        if (kr.code >= 0 && kp <= 1e-6 && ka <= 1e-6)
        {
            ++stats.successes;
        }
    }

    /// The pose targets: per sample a target configuration and a start drawn from rng, then the three solvers.
    PoseStats solvePoses(const gafro::FrankaEmikaRobot<double> &robot, const gafro::Manipulator<double, Eigen::Dynamic> &dynamic,
                         const std::string &urdf, int samples, std::mt19937_64 &rng, const auto &check)
    {
        PoseStats stats;
        for (int k = 0; k < samples; ++k)
        {
            const Vector7 qt = robot.getRandomConfiguration(rng), q0 = robot.getRandomConfiguration(rng);
            const gafro::Motor<double> target = robot.getEEMotor(qt);
            const Eigen::Matrix4d goal = target.toTransformationMatrix();
            solvePose(stats.fixed_size, robot, target, q0, goal, check);
            solveRunTimeSizePose(stats.run_time_size, dynamic, target, q0, goal);
            solveKdlPose(stats.kdl, urdf, goal, q0);
        }
        return stats;
    }

    /// The pose rows: the flags, the defaults measured, a header and one row per solver.
    void printPoseRows(PoseStats &stats, int samples, const gafro::InverseKinematicsOptions<double> &options)
    {
        std::cout << "gafro built with " << GAFRO_BENCHMARK_FLAGS << "; KDL is Debian's generic x86-64 build\n";
        std::cout << "Franka Emika Panda, " << samples << " reachable poses from random starts, gafro with default options (" << options.restarts
                  << " restarts at most, " << options.max_iterations << " iterations per start, |r| <= " << options.tolerance << ")\n";
        std::cout << std::left << std::setw(22) << "solver" << std::right << std::setw(11) << "success" << std::setw(11) << "median us"
                  << std::setw(11) << "p95 us" << std::setw(9) << "it med" << std::setw(9) << "it p95\n";
        stats.fixed_size.print("gafro pose (LM)");
        stats.run_time_size.print("gafro, run-time size");
        stats.kdl.times.shrink_to_fit();
        Stats kdl_print = stats.kdl;
        kdl_print.iterations.clear();
        kdl_print.print("KDL ChainIkSolverPos_LMA");
    }

    using PrimitiveRows = std::vector<std::pair<std::string, Stats>>;

    /// One start q0 towards the ten tool/target pairs, the targets placed by m, the end-effector motor of a random
    /// configuration.
    void solvePrimitives(PrimitiveRows &rows, const gafro::FrankaEmikaRobot<double> &robot, const gafro::Motor<double> &m, const Vector7 &q0,
                         const gafro::Point<double> &tip, const gafro::Line<double> &axis, const auto &check)
    {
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
        go("point-line",
           gafro::SingleManipulatorTarget<double, 7, Point<double>, gafro::Line<double>>(robot, tip, gafro::Line<double>(p, at(x + u))));
        go("point-pointpair", gafro::SingleManipulatorTarget<double, 7, Point<double>, gafro::PointPair<double>>(
                                robot, tip, gafro::PointPair<double>(p, at(x + 0.3 * u))));
        go("point-circle", gafro::SingleManipulatorTarget<double, 7, Point<double>, gafro::Circle<double>>(
                             robot, tip, gafro::Circle<double>(p, at(x + 0.2 * u), at(x + 0.1 * w))));
        go("point-plane",
           gafro::SingleManipulatorTarget<double, 7, Point<double>, gafro::Plane<double>>(robot, tip, gafro::Plane<double>(p, at(x + u), at(x + w))));
        go("point-sphere",
           gafro::SingleManipulatorTarget<double, 7, Point<double>, gafro::Sphere<double>>(robot, tip, gafro::Sphere<double>(at(x + 0.2 * u), 0.2)));
        go("line-point", gafro::SingleManipulatorTarget<double, 7, gafro::Line<double>, Point<double>>(robot, axis, at(x + 0.3 * d)));
        go("line-line", gafro::SingleManipulatorTarget<double, 7, gafro::Line<double>, gafro::Line<double>>(robot, axis, l));
        go("plane-plane", gafro::SingleManipulatorTarget<double, 7, gafro::Plane<double>, gafro::Plane<double>>(
                            robot, gafro::Plane<double>::fromNormalAndDistance(Eigen::Vector3d::UnitZ(), 0.05),
                            m.apply(gafro::Plane<double>::fromNormalAndDistance(Eigen::Vector3d::UnitZ(), 0.05))));
        go("line-plane", gafro::SingleManipulatorTarget<double, 7, gafro::Line<double>, gafro::Plane<double>>(
                           robot, axis, gafro::Plane<double>(p, at(x + d), at(x + u))));
    }

    /// The primitive targets: a point 5 cm along the tool axis and the tool axis itself, brought onto primitives
    /// placed by random configurations (drawn from rng after the pose targets'), then their rows.
    void primitiveRows(const gafro::FrankaEmikaRobot<double> &robot, int samples, std::mt19937_64 &rng, const auto &check)
    {
        const gafro::Point<double> tip(0.0, 0.0, 0.05);
        const gafro::Line<double> axis(gafro::Point<double>(0.0, 0.0, 0.0), gafro::Point<double>(0.0, 0.0, 1.0));
        const int primitive_samples = std::max(1, samples / 10);
        PrimitiveRows rows(10);
        for (int k = 0; k < primitive_samples; ++k)
        {
            const Vector7 qt = robot.getRandomConfiguration(rng), q0 = robot.getRandomConfiguration(rng);
            const gafro::Motor<double> m = robot.getEEMotor(qt);
            solvePrimitives(rows, robot, m, q0, tip, axis, check);
        }
        std::cout << "\nprimitive targets, " << primitive_samples << " each (success: converged and residual <= 1e-9)\n";
        for (const auto &[name, stats] : rows)
        {
            stats.print(name);
        }
    }
}  // namespace

#if defined(GAFRO_BENCHMARK_HAS_URDF)
namespace
{
    /// The run-time-size manipulator on vendors' URDF files and a 9-joint chain inside a tree, with the call
    /// without options: TRAC-IK's published protocol (random reachable configurations, the seed at the middle of
    /// the limits, a pose within 1e-5 counted as reached) and ours (random seeds).
    void robotRows(int samples)
    {
        using Dynamic = gafro::Manipulator<double, Eigen::Dynamic>;
        const std::string real = std::string(GAFRO_TEST_DIRECTORY) + "/robots/real/";
        const gafro::System<double> panda = gafro::loadSystemFromUrdf<double>(real + "franka_panda.urdf");
        const std::vector<std::pair<std::string, Dynamic>> robots = {
            { "Panda (7)", Dynamic(gafro::holdingJointsOffChain(panda, "panda_hand_tcp_joint"), "panda_hand_tcp_joint") },
            { "UR10 (6)", Dynamic(gafro::holdingJointsOffChain(gafro::loadSystemFromUrdf<double>(real + "ur10.urdf"), "ee_fixed_joint"), "ee_fixed_joint") },
            { "KUKA iiwa 7 (7)",
              Dynamic(gafro::holdingJointsOffChain(gafro::loadSystemFromUrdf<double>(real + "kuka_iiwa7.urdf"), "iiwa_joint_ee"), "iiwa_joint_ee") },
            { "NAO arm from torso (5)", Dynamic(gafro::holdingJointsOffChain(gafro::loadSystemFromUrdf<double>(real + "nao.urdf"), "LWristYaw"), "LWristYaw") },
            { "lift+torso+Panda (9)", Dynamic(gafro::holdingJointsOffChain(gafro_test::liftTorsoPanda(panda), "panda_hand_tcp_joint"), "panda_hand_tcp_joint") },
        };
        std::cout << "\nrun-time-size manipulator, " << samples << " random reachable poses per robot, default options; success: converged and "
                     "the pose within 1e-5\n";
        std::cout << std::left << std::setw(26) << "robot, seed" << std::right << std::setw(11) << "success" << std::setw(11) << "median us" << std::setw(11)
                  << "p95 us" << std::setw(9) << "it med" << std::setw(9) << "it p95\n";
        for (const auto &[name, robot] : robots)
        {
            std::mt19937_64 rng(7);
            const Eigen::VectorXd middle = 0.5 * (robot.getJointLimitsMin() + robot.getJointLimitsMax());
            Stats trac_ik, random;
            for (int k = 0; k < samples; ++k)
            {
                const gafro::Motor<double> target = robot.getEEMotor(robot.getRandomConfiguration(rng));
                const Eigen::VectorXd start = robot.getRandomConfiguration(rng);
                for (auto [stats, seed] : { std::pair<Stats *, const Eigen::VectorXd *>{ &trac_ik, &middle }, { &random, &start } })
                {
                    const auto begin = std::chrono::steady_clock::now();
                    const auto r = gafro::solveInverseKinematics(robot, target, *seed);
                    stats->times.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - begin).count());
                    stats->iterations.push_back(r.iterations);
                    const Eigen::Matrix4d e = robot.getEEMotor(r.q).toTransformationMatrix() - target.toTransformationMatrix();
                    stats->successes += r.converged() && e.cwiseAbs().maxCoeff() <= 1e-5;
                }
            }
            trac_ik.print(name + ", middle");
            random.print(name + ", random");
        }
    }
}  // namespace
#endif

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

    // The same chain at run-time size (as the ROS node and any robot_description get it).
    const gafro::Manipulator<double, Eigen::Dynamic> dynamic(gafro::holdingJointsOffChain(gafro::loadSystem<double>(gafro::robotDirectory() + "/panda.yaml"),
                                                                                         "panda_hand_tcp_joint"),
                                                              "panda_hand_tcp_joint");
    std::mt19937_64 rng(2024);
    PoseStats poses = solvePoses(robot, dynamic, urdf, samples, rng, check);
    printPoseRows(poses, samples, options);
    primitiveRows(robot, samples, rng, check);
    std::cout << "\nsolutions with a NaN: " << non_finite << ", outside the joint limits: " << outside << "\n";
#if defined(GAFRO_BENCHMARK_HAS_URDF)
    robotRows(samples);
#endif
    return non_finite == 0 && outside == 0 ? 0 : 1;
}
