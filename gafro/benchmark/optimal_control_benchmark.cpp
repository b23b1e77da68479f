// Optimal control of the Franka Emika Panda with box-FDDP (100 nodes of 0.01 s, the default weights and options): the
// time of one solver iteration, in total and per phase per node; full solves from rest at "ready" towards random
// reachable targets of every tool/target pair (how many end within 1e-4 of the target, their iterations and times);
// and the ticks of model predictive control tracking a sphere that moves on a circle at 0.2 m/s. Not a Google
// Benchmark: it reports phases, success rates and distributions. `--targets N` sets the targets per pair (100).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <gafro/optimization.hpp>
#include <iomanip>
#include <iostream>
#include <map>
#include <random>
#include <string>
#include <vector>

namespace
{
    using Robot = gafro::FrankaEmikaRobot<double>;
    using Vector7 = Eigen::Matrix<double, 7, 1>;
    using State = Eigen::Matrix<double, 14, 1>;

    const Robot &robot()
    {
        static const Robot r;
        return r;
    }

    State restAtReady()
    {
        State x;
        x << robot().getNamedConfiguration("ready"), Vector7::Zero();
        return x;
    }

    double millisecondsSince(const std::chrono::steady_clock::time_point &begin)
    {
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count();
    }

    /// The value at the fraction `at` of the sorted values (0.5: the median).
    double quantile(std::vector<double> values, double at)
    {
        if (values.empty())
        {
            return 0.0;
        }
        std::sort(values.begin(), values.end());
        return values[std::min(values.size() - 1, static_cast<std::size_t>(at * static_cast<double>(values.size())))];
    }

    // The tools of the inverse-kinematics tests, in the end-effector frame.
    const gafro::Point<double> tool_point(0.0, 0.0, 0.05);
    const gafro::Line<double> tool_line(gafro::Point<double>(0.0, 0.0, 0.0), gafro::Point<double>(0.0, 0.0, 1.0));
    const gafro::Plane<double> tool_plane = gafro::Plane<double>::fromNormalAndDistance(Eigen::Vector3d::UnitZ(), 0.02);

    void printPhase(const char *phase, double seconds, int iterations, int nodes)
    {
        std::cout << "  " << std::left << std::setw(16) << phase << std::right << std::fixed << std::setprecision(3) << std::setw(10)
                  << 1e3 * seconds / iterations << " ms per iteration" << std::setprecision(2) << std::setw(10)
                  << 1e6 * seconds / (iterations * nodes) << " us per node\n";
    }

    /// One iteration from the rest warm start, repeated: the time of each phase per iteration and per node.
    void iterationTimings()
    {
        using Task = gafro::SingleManipulatorTarget<double, 7, gafro::Point<double>, gafro::Point<double>>;
        const gafro::Point<double> target = robot().getEEMotor(robot().getRandomConfiguration(std::uint64_t(7))).apply(tool_point);
        const gafro::ManipulatorShootingProblem<double, 7, Task> problem(robot(), Task(robot(), tool_point, target), restAtReady());
        gafro::BoxFddpOptions<double> options;
        options.max_iterations = 1;
        gafro::BoxFddp<double, 7, Task> solver(options);
        std::vector<State> xs;
        std::vector<Vector7> us;
        problem.restWarmStart(xs, us);
        const int repetitions = 200;
        gafro::OptimalControlTimings total;
        std::vector<double> milliseconds;
        for (int r = 0; r < repetitions; ++r)
        {
            const auto begin = std::chrono::steady_clock::now();
            const gafro::BoxFddpResult<double, 7> result = solver.solve(problem, xs, us);
            milliseconds.push_back(millisecondsSince(begin));
            total.calc += result.timings.calc;
            total.calc_diff += result.timings.calc_diff;
            total.backward_pass += result.timings.backward_pass;
            total.forward_pass += result.timings.forward_pass;
            total.rollout_count += result.timings.rollout_count;
        }
        const int nodes = problem.nodes();
        std::cout << "\none box-FDDP iteration, " << nodes << " nodes, from rest at ready (point onto point; " << repetitions
                  << " repetitions): median " << std::fixed << std::setprecision(3) << quantile(milliseconds, 0.5) << " ms, p95 "
                  << quantile(milliseconds, 0.95) << " ms\n";
        printPhase("calc", total.calc, repetitions, nodes);
        printPhase("calcDiff", total.calc_diff, repetitions, nodes);
        printPhase("backward pass", total.backward_pass, repetitions, nodes);
        printPhase("forward pass", total.forward_pass, repetitions, nodes);
        std::cout << "  rollouts of the line search per iteration: " << std::setprecision(2) << double(total.rollout_count) / repetitions << "\n";
    }

    /// The solves of one tool/target pair.
    struct Stats
    {
        int reached = 0;
        int solves = 0;
        std::vector<double> milliseconds, iterations;
        gafro::OptimalControlTimings timings;  // summed over the solves
        int total_iterations = 0;
        int converged = 0;  // solves whose last iteration converged: it ran no line search
        int nodes = 0;
    };

    template <class Tool, class Target>
    void solveOne(const Tool &tool, const Target &target, Stats &stats)
    {
        using Task = gafro::SingleManipulatorTarget<double, 7, Tool, Target>;
        const gafro::ManipulatorShootingProblem<double, 7, Task> problem(robot(), Task(robot(), tool, target), restAtReady());
        const auto begin = std::chrono::steady_clock::now();
        const gafro::BoxFddpResult<double, 7> result = gafro::solveBoxFddp(problem);
        stats.milliseconds.push_back(millisecondsSince(begin));
        stats.iterations.push_back(double(result.iterations));
        stats.timings.calc += result.timings.calc;
        stats.timings.calc_diff += result.timings.calc_diff;
        stats.timings.backward_pass += result.timings.backward_pass;
        stats.timings.forward_pass += result.timings.forward_pass;
        stats.timings.rollout_count += result.timings.rollout_count;
        stats.total_iterations += result.iterations;
        stats.converged += result.status == gafro::OptimalControlStatus::converged ? 1 : 0;
        stats.nodes = problem.nodes();
        ++stats.solves;
        stats.reached += problem.taskResidual(result.xs.back()) <= 1e-4 ? 1 : 0;
    }

    /// Every pair towards targets placed by the tool at the configuration qt, as the tests place them.
    void solveEveryPair(const Vector7 &qt, std::map<std::string, Stats> &stats)
    {
        const gafro::Motor<double> m = robot().getEEMotor(qt);
        const gafro::Point<double> p = m.apply(tool_point);
        const gafro::Line<double> l = m.apply(tool_line);
        const gafro::Plane<double> e = m.apply(tool_plane);
        const Eigen::Vector3d x = p.getEuclideanPoint(), d = l.getDirection();
        const Eigen::Vector3d u = d.unitOrthogonal(), w = d.cross(u);
        const auto at = [](const Eigen::Vector3d &v) { return gafro::Point<double>(Eigen::Vector3d(v)); };
        solveOne(tool_point, p, stats["point-point"]);
        solveOne(tool_point, gafro::Line<double>(p, at(x + u)), stats["point-line"]);
        solveOne(tool_point, gafro::PointPair<double>(p, at(x + 0.3 * u)), stats["point-pointpair"]);
        solveOne(tool_point, gafro::Circle<double>(p, at(x + 0.2 * u), at(x + 0.1 * w)), stats["point-circle"]);
        solveOne(tool_point, gafro::Plane<double>(p, at(x + u), at(x + w)), stats["point-plane"]);
        solveOne(tool_point, gafro::Sphere<double>(at(x + 0.2 * u), 0.2), stats["point-sphere"]);
        solveOne(tool_line, at(l.getClosestPointToOrigin() + 0.7 * d), stats["line-point"]);
        solveOne(tool_line, l, stats["line-line"]);
        solveOne(tool_plane, e, stats["plane-plane"]);
        solveOne(tool_line, gafro::Plane<double>(at(x), at(x + d), at(x + u)), stats["line-plane"]);
    }

    /// A configuration within reach of a one-second motion from "ready" (as test_optimal_control draws them): each joint
    /// uniform within 0.5 rad of it and 0.1 rad inside its limits.
    Eigen::Matrix<double, 7, 1> nearReady(std::mt19937 &rng)
    {
        using Vector7 = Eigen::Matrix<double, 7, 1>;
        std::uniform_real_distribution<double> offset(-0.5, 0.5);
        const Vector7 lower = robot().getJointLimitsMin().array() + 0.1, upper = robot().getJointLimitsMax().array() - 0.1;
        const Vector7 ready = robot().getNamedConfiguration("ready");
        return (ready + Vector7::NullaryExpr([&] { return offset(rng); })).cwiseMax(lower).cwiseMin(upper);
    }

    /// The iterations of all the solves: their phases (the warm start's task IK and quintic excluded, its calc included)
    /// summed over every pair and divided by the iterations, as Crocoddyl reports a solve's iterations.
    void printIterationsOfSolves(const std::map<std::string, Stats> &stats)
    {
        gafro::OptimalControlTimings total;
        int iterations = 0, nodes = 1, converged = 0;
        for (const auto &[name, s] : stats)
        {
            nodes = s.nodes;
            converged += s.converged;
            total.calc += s.timings.calc;
            total.calc_diff += s.timings.calc_diff;
            total.backward_pass += s.timings.backward_pass;
            total.forward_pass += s.timings.forward_pass;
            total.rollout_count += s.timings.rollout_count;
            iterations += s.total_iterations;
        }
        const double seconds = total.calc + total.calc_diff + total.backward_pass + total.forward_pass;
        std::cout << "an iteration of these solves (" << iterations << " iterations): " << std::fixed << std::setprecision(3)
                  << 1e3 * seconds / std::max(1, iterations) << " ms\n";
        printPhase("calc", total.calc, std::max(1, iterations), nodes);
        printPhase("calcDiff", total.calc_diff, std::max(1, iterations), nodes);
        printPhase("backward pass", total.backward_pass, std::max(1, iterations), nodes);
        printPhase("forward pass", total.forward_pass, std::max(1, iterations), nodes);
        std::cout << "  rollouts of the line search per iteration: " << std::setprecision(2) << double(total.rollout_count) / std::max(1, iterations)
                  << "\n";
        // A converging iteration stops before its line search: the others, with the forward passes on them alone.
        const int searched = std::max(1, iterations - converged);
        std::cout << "  an iteration with a line search (" << searched << " of them): " << std::setprecision(3)
                  << 1e3 * ((total.calc + total.calc_diff + total.backward_pass) / std::max(1, iterations) + total.forward_pass / searched) << " ms, "
                  << std::setprecision(2) << double(total.rollout_count) / searched << " rollouts\n";
    }

    /// near: targets within a second's reach of ready (nearReady); else anywhere within the limits.
    void reachingRates(int targets, bool near)
    {
        std::map<std::string, Stats> stats;
        std::mt19937 rng(4);
        for (int k = 0; k < targets; ++k)
        {
            solveEveryPair(near ? nearReady(rng) : Eigen::Matrix<double, 7, 1>(robot().getRandomConfiguration(rng)), stats);
        }
        std::cout << "\nreaching from rest at ready, " << targets << " random reachable targets per pair, "
                  << (near ? "each joint within 0.5 rad of ready" : "anywhere within the limits (often beyond a second's reach)")
                  << " (reached: the task residual at the terminal node <= 1e-4)\n";
        std::cout << std::left << std::setw(18) << "pair" << std::right << std::setw(10) << "reached" << std::setw(12) << "iterations" << std::setw(8)
                  << "p95" << std::setw(12) << "median ms" << std::setw(10) << "p95 ms"
                  << "\n";
        for (const auto &[name, s] : stats)
        {
            std::cout << std::left << std::setw(18) << name << std::right << std::fixed << std::setprecision(1) << std::setw(8)
                      << 100.0 * s.reached / std::max(1, s.solves) << " %" << std::setprecision(0) << std::setw(12) << quantile(s.iterations, 0.5)
                      << std::setw(8) << quantile(s.iterations, 0.95) << std::setprecision(1) << std::setw(12) << quantile(s.milliseconds, 0.5)
                      << std::setw(10) << quantile(s.milliseconds, 0.95) << "\n";
        }
        printIterationsOfSolves(stats);
    }

    /// Model predictive control tracking a sphere of 3 cm radius moving at 0.2 m/s on a circle of 10 cm radius, with the
    /// tracking weights of the test (gafro/tests/test_optimal_control.cpp); the ticks after the first second.
    void mpcTicks()
    {
        using Task = gafro::SingleManipulatorTarget<double, 7, gafro::Point<double>, gafro::Sphere<double>>;
        const double radius = 0.03, circle = 0.1, rate = 0.2 / circle;
        const Eigen::Vector3d start = robot().getEEMotor(Vector7(restAtReady().head<7>())).apply(tool_point).getEuclideanPoint();
        const Eigen::Vector3d circle_centre = start + radius * Eigen::Vector3d::UnitY() - circle * Eigen::Vector3d::UnitX();
        const auto sphereAt = [&](double t) {
            const Eigen::Vector3d c = circle_centre + circle * Eigen::Vector3d(std::cos(rate * t), std::sin(rate * t), 0.0);
            return gafro::Sphere<double>(gafro::Point<double>(c), radius);
        };
        gafro::ShootingProblemOptions<double> options;
        options.weights.control = 1e-5;
        options.weights.running_task = 1e4;
        options.weights.terminal_task = 1e4;
        gafro::ModelPredictiveControl<double, 7, Task> mpc(robot(), Task(robot(), tool_point, sphereAt(0.0)), restAtReady(), options);
        gafro::ClosedLoopOptions<double> loop;
        loop.tool_point = tool_point.getEuclideanPoint();
        const auto trajectory = gafro::simulateClosedLoop(
          mpc, restAtReady(), 400, [&](double t) { return Task(robot(), tool_point, sphereAt(t)); }, loop);
        std::vector<double> milliseconds;
        double worst = 0.0;
        for (const gafro::ClosedLoopTick<double, 7> &tick : trajectory)
        {
            if (tick.time >= 1.0 - 1e-9)
            {
                milliseconds.push_back(1e3 * tick.seconds);
                worst = std::max(worst, std::abs((tick.tool - sphereAt(tick.time).getCenter()).norm() - radius));
            }
        }
        const int nodes = mpc.getProblem().nodes();
        std::cout << "\nmodel predictive control, " << nodes << " nodes, " << mpc.getOptions().iterations_per_tick << " iteration per tick, "
                  << milliseconds.size() << " ticks after the first second: median " << std::fixed << std::setprecision(3)
                  << quantile(milliseconds, 0.5) << " ms (" << std::setprecision(2) << 1e3 * quantile(milliseconds, 0.5) / nodes
                  << " us per node), p95 " << std::setprecision(3) << quantile(milliseconds, 0.95) << " ms, p99 " << quantile(milliseconds, 0.99)
                  << " ms, largest " << quantile(milliseconds, 1.0) << " ms; largest distance of the tool from the sphere " << std::setprecision(2)
                  << 1e3 * worst << " mm\n";
    }
}  // namespace

int main(int argc, char **argv)
{
    int targets = 100;
    for (int i = 1; i + 1 < argc; ++i)
    {
        if (std::string(argv[i]) == "--targets")
        {
            targets = std::max(1, std::atoi(argv[i + 1]));
        }
    }
    std::cout << "gafro built with " << GAFRO_BENCHMARK_FLAGS << "; Franka Emika Panda, box-FDDP with the default options\n";
    iterationTimings();
    mpcTicks();
    reachingRates(targets, true);
    reachingRates(targets, false);
    return 0;
}
