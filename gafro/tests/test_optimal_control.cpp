// Optimal control of the Franka Emika Panda: the integrator's Jacobians and every cost term's gradient against central
// differences; box-FDDP from rest at "ready" towards random reachable targets of every tool/target pair of the inverse
// kinematics, within the effort and position limits; an infeasible warm start whose gaps close; model predictive
// control tracking a sphere that moves on a circle.
#include <gafro/optimization.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

using namespace gafro;

namespace
{
    using Robot = FrankaEmikaRobot<double>;
    using Vector7 = Robot::Vector;
    using State = Eigen::Matrix<double, 14, 1>;
    using PointTask = SingleManipulatorTarget<double, 7, Point<double>, Point<double>>;
    using Derivatives = ShootingNodeDerivatives<double, 7>;

    const Robot &robot()
    {
        static const Robot r;
        return r;
    }

    Vector7 ready()
    {
        return robot().getNamedConfiguration("ready");
    }

    State restAt(const Vector7 &q)
    {
        State x;
        x << q, Vector7::Zero();
        return x;
    }

    // The tools of the inverse-kinematics tests, in the end-effector frame.
    const Point<double> tool_point(0.0, 0.0, 0.05);
    const Line<double> tool_line(Point<double>(0.0, 0.0, 0.0), Point<double>(0.0, 0.0, 1.0));
    const Plane<double> tool_plane = Plane<double>::fromNormalAndDistance(Eigen::Vector3d::UnitZ(), 0.02);

    /// Targets per tool/target pair of the reaching test (10 pairs); the benchmark runs 100 per pair.
    constexpr int targets_per_pair = 10;

    /// Central differences of a cost term's value against the gradient it adds, in the state and the control.
    template <class Term>
    void expectGradientMatchesCentralDifferences(const char *name, const Term &term, const State &x, const Vector7 &u)
    {
        Derivatives d;
        d.setZero();
        const double value = term(x, u, &d);
        EXPECT_NEAR(value, term(x, u, nullptr), 1e-12 * std::max(1.0, std::abs(value))) << name;
        const double scale = std::max({ 1.0, d.lx.cwiseAbs().maxCoeff(), d.lu.cwiseAbs().maxCoeff() });
        const double h = 1e-6;
        for (int i = 0; i < 14; ++i)
        {
            const State e = h * State::Unit(i);
            const double fd = (term(State(x + e), u, nullptr) - term(State(x - e), u, nullptr)) / (2 * h);
            EXPECT_LT(std::abs(d.lx(i) - fd), 1e-6 * scale) << name << ": d/dx " << i << " " << d.lx(i) << " against " << fd;
        }
        for (int i = 0; i < 7; ++i)
        {
            const Vector7 e = h * Vector7::Unit(i);
            const double fd = (term(x, Vector7(u + e), nullptr) - term(x, Vector7(u - e), nullptr)) / (2 * h);
            EXPECT_LT(std::abs(d.lu(i) - fd), 1e-6 * scale) << name << ": d/du " << i << " " << d.lu(i) << " against " << fd;
        }
    }

    /// How many solves reached their target, of how many.
    struct Tally
    {
        int reached = 0;
        int solves = 0;
    };

    /// Solves from rest at ready towards the target with the default options, checks the limits along the solution and
    /// counts whether the terminal residual is within 1e-4.
    template <class Tool, class Target>
    void reach(const Tool &tool, const Target &target, const std::string &name, Tally &tally)
    {
        using Task = SingleManipulatorTarget<double, 7, Tool, Target>;
        const ManipulatorShootingProblem<double, 7, Task> problem(robot(), Task(robot(), tool, target), restAt(ready()));
        const BoxFddpResult<double, 7> result = solveBoxFddp(problem);
        ++tally.solves;
        ASSERT_NE(result.status, OptimalControlStatus::invalid_input) << name;
        ASSERT_EQ(result.xs.size(), 101u);
        ASSERT_EQ(result.us.size(), 100u);
        EXPECT_LE(result.iterations, 50);
        for (const Vector7 &u : result.us)
        {
            EXPECT_TRUE((u.array() >= problem.getControlLowerBound().array()).all() && (u.array() <= problem.getControlUpperBound().array()).all())
              << name << ": torques " << u.transpose();
        }
        for (const State &x : result.xs)
        {
            const Vector7 q = x.head<7>();
            EXPECT_TRUE((q.array() >= robot().getJointLimitsMin().array()).all() && (q.array() <= robot().getJointLimitsMax().array()).all())
              << name << ": joints " << q.transpose();
        }
        const double residual = problem.taskResidual(result.xs.back());
        if (residual <= 1e-4)
        {
            ++tally.reached;
        }
        else
        {
            std::printf("[ MISSED   ] %s: residual %.3e after %d iterations, %s\n", name.c_str(), residual, result.iterations,
                        toString(result.status));
        }
    }

    /// A configuration within reach of a one-second motion from "ready": each joint uniform within 0.5 rad of it and
    /// 0.1 rad inside its limits.
    Vector7 nearReady(std::mt19937 &rng)
    {
        std::uniform_real_distribution<double> offset(-0.5, 0.5);
        const Vector7 lower = robot().getJointLimitsMin().array() + 0.1, upper = robot().getJointLimitsMax().array() - 0.1;
        return (ready() + Vector7::NullaryExpr([&] { return offset(rng); })).cwiseMax(lower).cwiseMin(upper);
    }

    /// Every pair of the inverse-kinematics tests towards targets placed by the tool at the configuration qt.
    void reachEveryPair(const Vector7 &qt, Tally &tally)
    {
        const Motor<double> m = robot().getEEMotor(qt);
        const Point<double> p = m.apply(tool_point);
        const Line<double> l = m.apply(tool_line);
        const Plane<double> e = m.apply(tool_plane);
        const Eigen::Vector3d x = p.getEuclideanPoint(), d = l.getDirection();
        const Eigen::Vector3d u = d.unitOrthogonal(), w = d.cross(u);
        const auto at = [](const Eigen::Vector3d &v) { return Point<double>(Eigen::Vector3d(v)); };
        reach(tool_point, p, "point-point", tally);
        reach(tool_point, Line<double>(p, at(x + u)), "point-line", tally);
        reach(tool_point, PointPair<double>(p, at(x + 0.3 * u)), "point-pointpair", tally);
        reach(tool_point, Circle<double>(p, at(x + 0.2 * u), at(x + 0.1 * w)), "point-circle", tally);
        reach(tool_point, Plane<double>(p, at(x + u), at(x + w)), "point-plane", tally);
        reach(tool_point, Sphere<double>(at(x + 0.2 * u), 0.2), "point-sphere", tally);
        reach(tool_line, at(l.getClosestPointToOrigin() + 0.7 * d), "line-point", tally);
        reach(tool_line, l, "line-line", tally);
        reach(tool_plane, e, "plane-plane", tally);
        reach(tool_line, Plane<double>(at(x), at(x + d), at(x + u)), "line-plane", tally);
    }
}  // namespace

TEST(OptimalControlModel, IntegratorJacobiansAgainstCentralDifferences)
{
    const ManipulatorShootingProblem<double, 7, PointTask> problem(robot(), PointTask(robot(), tool_point, Point<double>(0.4, 0.1, 0.5)),
                                                                   restAt(ready()));
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (int sample = 0; sample < 5; ++sample)
    {
        State x;
        x << robot().getRandomConfiguration(rng), Vector7::NullaryExpr([&] { return unit(rng); });
        const Vector7 q = x.head<7>();
        const Vector7 u = problem.gravityTorques(q) + 5.0 * Vector7::NullaryExpr([&] { return unit(rng); });
        Eigen::Matrix<double, 14, 14> fx;
        Eigen::Matrix<double, 14, 7> fu;
        const State next = problem.integrate(x, u, fx, fu);
        EXPECT_LT((next - problem.integrate(x, u)).cwiseAbs().maxCoeff(), 1e-12);
        // Semi-implicit Euler: the velocity first, the position with the new velocity.
        const Vector7 a = robot().computeJointAccelerations(q, Vector7(x.tail<7>()), u);
        EXPECT_LT((next.tail<7>() - (x.tail<7>() + 0.01 * a)).cwiseAbs().maxCoeff(), 1e-12);
        EXPECT_LT((next.head<7>() - (q + 0.01 * next.tail<7>())).cwiseAbs().maxCoeff(), 1e-12);
        const double h = 1e-6;
        for (int i = 0; i < 14; ++i)
        {
            const State e = h * State::Unit(i);
            const State fd = (problem.integrate(State(x + e), u) - problem.integrate(State(x - e), u)) / (2 * h);
            EXPECT_LT((fx.col(i) - fd).cwiseAbs().maxCoeff(), 1e-6 * std::max(1.0, fd.cwiseAbs().maxCoeff())) << "column " << i << " of fx";
        }
        for (int i = 0; i < 7; ++i)
        {
            const Vector7 e = h * Vector7::Unit(i);
            const State fd = (problem.integrate(x, Vector7(u + e)) - problem.integrate(x, Vector7(u - e))) / (2 * h);
            EXPECT_LT((fu.col(i) - fd).cwiseAbs().maxCoeff(), 1e-7) << "column " << i << " of fu";
        }
    }
}

TEST(OptimalControlModel, EveryCostGradientAgainstCentralDifferences)
{
    using Problem = ManipulatorShootingProblem<double, 7, PointTask>;
    const Problem problem(robot(), PointTask(robot(), tool_point, Point<double>(0.4, 0.1, 0.5)), restAt(ready()));
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (int sample = 0; sample < 5; ++sample)
    {
        State x;
        x << robot().getRandomConfiguration(rng), Vector7::NullaryExpr([&] { return unit(rng); });
        // Two joints within 0.05 rad of a limit, beyond the band of the joint-limit term, so that the term is not zero.
        x(1) = robot().getJointLimitsMax()(1) - 0.02;
        x(3) = robot().getJointLimitsMin()(3) + 0.01;
        const Vector7 q = x.head<7>();
        const Vector7 u = problem.gravityTorques(q) + 5.0 * Vector7::NullaryExpr([&] { return unit(rng); });
        ASSERT_GT(problem.jointLimitCost(x), 0.0);
        const double running = problem.getOptions().weights.running_task, terminal = problem.getOptions().weights.terminal_task;
        expectGradientMatchesCentralDifferences(
          "control", [&](const State &a, const Vector7 &b, Derivatives *d) { return problem.controlCost(a, b, d); }, x, u);
        expectGradientMatchesCentralDifferences(
          "state", [&](const State &a, const Vector7 &, Derivatives *d) { return problem.stateCost(a, d); }, x, u);
        expectGradientMatchesCentralDifferences(
          "joint limits", [&](const State &a, const Vector7 &, Derivatives *d) { return problem.jointLimitCost(a, d); }, x, u);
        expectGradientMatchesCentralDifferences(
          "running task", [&](const State &a, const Vector7 &, Derivatives *d) { return problem.taskCost(a, running, d); }, x, u);
        expectGradientMatchesCentralDifferences(
          "terminal task", [&](const State &a, const Vector7 &, Derivatives *d) { return problem.taskCost(a, terminal, d); }, x, u);
        expectGradientMatchesCentralDifferences(
          "terminal velocity", [&](const State &a, const Vector7 &, Derivatives *d) { return problem.terminalVelocityCost(a, d); }, x, u);
        // The nodes assemble their terms: the running node's model holds the integrator's Jacobians and the sum of gradients.
        Derivatives node, sum;
        problem.runningDerivatives(x, u, node);
        sum.setZero();
        const double total = problem.controlCost(x, u, &sum) + problem.stateCost(x, &sum) + problem.jointLimitCost(x, &sum) +
                             problem.taskCost(x, running, &sum);
        EXPECT_NEAR(problem.runningCost(x, u), total, 1e-9 * total);
        EXPECT_LT((node.lx - sum.lx).cwiseAbs().maxCoeff(), 1e-9 * std::max(1.0, sum.lx.cwiseAbs().maxCoeff()));
        EXPECT_LT((node.lu - sum.lu).cwiseAbs().maxCoeff(), 1e-12 * std::max(1.0, sum.lu.cwiseAbs().maxCoeff()));
        EXPECT_LT((node.lxx - sum.lxx).cwiseAbs().maxCoeff(), 1e-9 * std::max(1.0, sum.lxx.cwiseAbs().maxCoeff()));
        EXPECT_GT(node.fx.cwiseAbs().maxCoeff(), 0.5);
    }
}

TEST(OptimalControlSolver, EveryPrimitivePairIsReachedFromReadyWithinTheLimits)
{
    // Targets placed by the tool at random configurations within reach of one second from "ready" (each joint up to
    // 0.5 rad from it, 0.1 rad inside its limits: motions of up to about 40 cm of the tool); 100 nodes of 0.01 s from
    // rest at "ready", the default weights and options (at most 50 iterations).
    std::mt19937 rng(4);
    Tally tally;
    for (int k = 0; k < targets_per_pair; ++k)
    {
        reachEveryPair(nearReady(rng), tally);
    }
    std::printf("[ MEASURED ] %d of %d targets reached within 1e-4\n", tally.reached, tally.solves);
    EXPECT_EQ(tally.solves, 10 * targets_per_pair);
    EXPECT_GE(100 * tally.reached, 99 * tally.solves);
}

TEST(OptimalControlSolver, AnInfeasibleWarmStartConvergesAndItsGapsClose)
{
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    const Vector7 qt = nearReady(rng);
    const ManipulatorShootingProblem<double, 7, PointTask> problem(robot(), PointTask(robot(), tool_point, robot().getEEMotor(qt).apply(tool_point)),
                                                                   restAt(ready()));
    // Random torques about gravity compensation (5 % of each effort limit) beside states that all rest at ready.
    const std::vector<State> xs(static_cast<std::size_t>(problem.nodes() + 1), restAt(ready()));
    std::vector<Vector7> us;
    const Vector7 hold = problem.gravityTorques(ready());
    for (int k = 0; k < problem.nodes(); ++k)
    {
        us.push_back(hold + 0.05 * problem.getControlUpperBound().cwiseProduct(Vector7::NullaryExpr([&] { return unit(rng); })));
    }
    double initial_gap = 0.0;
    for (int k = 0; k < problem.nodes(); ++k)
    {
        initial_gap = std::max(initial_gap, (problem.integrate(xs[k], us[k]) - xs[k + 1]).cwiseAbs().maxCoeff());
    }
    ASSERT_GT(initial_gap, 1e-3);

    const BoxFddpResult<double, 7> result = solveBoxFddp(problem, xs, us);
    EXPECT_EQ(result.status, OptimalControlStatus::converged) << toString(result.status) << " after " << result.iterations << " iterations";
    EXPECT_TRUE(result.feasible);
    EXPECT_LE(result.gap, 1e-9);
    EXPECT_EQ(result.costs.size(), static_cast<std::size_t>(result.iterations + 1));
    double gap = 0.0;
    for (int k = 0; k < problem.nodes(); ++k)
    {
        gap = std::max(gap, (problem.integrate(result.xs[k], result.us[k]) - result.xs[k + 1]).cwiseAbs().maxCoeff());
    }
    EXPECT_LE(gap, 1e-9) << "the solution's states are its controls' rollout";
    EXPECT_LT((result.xs.front() - restAt(ready())).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_LE(problem.taskResidual(result.xs.back()), 1e-4);
    EXPECT_NEAR(problem.totalCost(result.xs, result.us), result.cost, 1e-9 * std::max(1.0, result.cost));
}

TEST(ModelPredictiveControl, TheToolTracksASphereMovingOnACircle)
{
    using Task = SingleManipulatorTarget<double, 7, Point<double>, Sphere<double>>;
    // A sphere of 3 cm radius whose centre moves at 0.2 m/s on a horizontal circle of 10 cm radius; at t = 0 the tool
    // point touches it from behind (the sphere moves away from it).
    const double radius = 0.03, circle = 0.1, speed = 0.2, rate = speed / circle;
    const Eigen::Vector3d start = robot().getEEMotor(ready()).apply(tool_point).getEuclideanPoint();
    const Eigen::Vector3d centre_at_start = start + radius * Eigen::Vector3d::UnitY();
    const Eigen::Vector3d circle_centre = centre_at_start - circle * Eigen::Vector3d::UnitX();
    const auto sphereAt = [&](double t) {
        return Sphere<double>(Point<double>(Eigen::Vector3d(circle_centre + circle * Eigen::Vector3d(std::cos(rate * t), std::sin(rate * t), 0.0))),
                              radius);
    };
    // Tracking weights: the task at every node, cheap torques (a stiff controller), the rest as by default.
    ShootingProblemOptions<double> options;
    options.weights.control = 1e-5;
    options.weights.running_task = 1e4;
    options.weights.terminal_task = 1e4;
    ModelPredictiveControl<double, 7, Task> mpc(robot(), Task(robot(), tool_point, sphereAt(0.0)), restAt(ready()), options);
    ClosedLoopOptions<double> loop;
    loop.tool_point = tool_point.getEuclideanPoint();
    const int ticks = 300;
    const auto trajectory = simulateClosedLoop(
      mpc, restAt(ready()), ticks, [&](double t) { return Task(robot(), tool_point, sphereAt(t)); }, loop);
    ASSERT_EQ(trajectory.size(), static_cast<std::size_t>(ticks));
    int counted = 0, within = 0;
    double worst = 0.0;
    std::vector<double> milliseconds;
    for (const ClosedLoopTick<double, 7> &tick : trajectory)
    {
        EXPECT_TRUE((tick.u.array() >= mpc.getProblem().getControlLowerBound().array()).all() &&
                    (tick.u.array() <= mpc.getProblem().getControlUpperBound().array()).all());
        const Vector7 q = tick.x.head<7>();
        EXPECT_TRUE((q.array() >= robot().getJointLimitsMin().array()).all() && (q.array() <= robot().getJointLimitsMax().array()).all());
        if (tick.time < 1.0 - 1e-9)
        {
            continue;  // catching up
        }
        milliseconds.push_back(1e3 * tick.seconds);
        const Sphere<double> sphere = sphereAt(tick.time);
        const double error = std::abs((tick.tool - sphere.getCenter()).norm() - radius);
        worst = std::max(worst, error);
        ++counted;
        within += error <= 0.01 ? 1 : 0;
    }
    std::sort(milliseconds.begin(), milliseconds.end());
    std::printf("[ MEASURED ] tracking: largest distance from the sphere %.2f mm; tick median %.2f ms, largest %.2f ms (this build)\n", 1e3 * worst,
                milliseconds[milliseconds.size() / 2], milliseconds.back());
    EXPECT_EQ(counted, ticks - 100);
    EXPECT_EQ(within, counted) << "largest distance from the sphere " << worst << " m";
}
