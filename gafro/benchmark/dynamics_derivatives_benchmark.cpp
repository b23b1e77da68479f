// The analytic derivatives of the dynamics of the Franka Emika Panda, for the fixed-size Manipulator<double, 7> and
// for the same chain as a System (run-time size): RNEA and ABA, then computeJointTorquesDerivatives,
// computeMinverse and computeJointAccelerationsDerivatives beside the two ways to the same matrices without them,
// automatic differentiation (Eigen::AutoDiffScalar with 7 derivatives: one RNEA pass seeded on q and one on dq; three
// ABA passes, on q, dq and tau) and central finite differences (2 n passes per matrix), and M^-1 by CRBA and Eigen's
// Cholesky factorisation. Prints Google Benchmark's table, then each algorithm's cost in units of RNEA or of ABA.
#include "median_collector.hpp"

#include <benchmark/benchmark.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <array>
#include <gafro/robot.hpp>
#include <iomanip>
#include <iostream>
#include <map>
#include <random>
#include <string>
#include <unsupported/Eigen/AutoDiff>
#include <vector>

namespace
{
    constexpr int count = 64;
    constexpr double step = 1e-6;  // of the central differences
    using Vector7 = Eigen::Matrix<double, 7, 1>;
    using Matrix7 = Eigen::Matrix<double, 7, 7>;
    using AutoDiff = Eigen::AutoDiffScalar<Vector7>;
    using AutoDiffVector = Eigen::Matrix<AutoDiff, Eigen::Dynamic, 1>;

    const gafro::FrankaEmikaRobot<double> &robot()
    {
        static const gafro::FrankaEmikaRobot<double> r;
        return r;
    }

    /// The same chain as a System: the run-time-size functions.
    const gafro::System<double> &chainSystem()
    {
        return robot();
    }

    const gafro::System<AutoDiff> &automaticSystem()
    {
        static const gafro::System<AutoDiff> s = robot().cast<AutoDiff>();
        return s;
    }

    const gafro::Manipulator<AutoDiff, 7> &automaticRobot()
    {
        static const gafro::Manipulator<AutoDiff, 7> r(automaticSystem(), robot().getEEJoint());
        return r;
    }

    struct States
    {
        std::vector<Vector7> q, dq, ddq, tau;
        std::vector<Eigen::VectorXd> xq, xdq, xddq, xtau;  // the same, run-time size
    };

    const States &states()
    {
        static const States s = [] {
            States out;
            std::mt19937 rng(3);
            std::uniform_real_distribution<double> u(-1.0, 1.0);
            for (int k = 0; k < count; ++k)
            {
                out.q.push_back(robot().getRandomConfiguration(rng));
                out.dq.push_back(Vector7::NullaryExpr([&] { return u(rng); }));
                out.ddq.push_back(Vector7::NullaryExpr([&] { return u(rng); }));
                out.tau.push_back(robot().computeJointTorques(out.q.back(), out.dq.back(), out.ddq.back()));
                out.xq.emplace_back(out.q.back());
                out.xdq.emplace_back(out.dq.back());
                out.xddq.emplace_back(out.ddq.back());
                out.xtau.emplace_back(out.tau.back());
            }
            return out;
        }();
        return s;
    }

    /// Calls f on the states in turn.
    template <class F>
    void loop(benchmark::State &state, F f)
    {
        const States &s = states();
        int i = 0;
        for (auto _ : state)
        {
            auto out = f(s, i);
            benchmark::DoNotOptimize(out);
            i = (i + 1) % count;
        }
    }

    /// Central differences of f along each coordinate of x (any vector type), a column each.
    template <class Vector, class F>
    Eigen::MatrixXd centralDifferences(const F &f, const Vector &x)
    {
        Eigen::MatrixXd j(x.size(), x.size());
        for (Eigen::Index c = 0; c < x.size(); ++c)
        {
            Vector plus = x, minus = x;
            plus(c) += step;
            minus(c) -= step;
            j.col(c) = (f(plus) - f(minus)) / (2 * step);
        }
        return j;
    }

    /// x as automatic-differentiation scalars, seeded with unit derivatives when `seeded`.
    AutoDiffVector seeded(const Eigen::VectorXd &x, bool seed)
    {
        AutoDiffVector out(x.size());
        for (Eigen::Index i = 0; i < x.size(); ++i)
        {
            out(i) = seed ? AutoDiff(x(i), 7, static_cast<int>(i)) : AutoDiff(x(i));
        }
        return out;
    }

    Eigen::MatrixXd derivativesOf(const AutoDiffVector &y)
    {
        Eigen::MatrixXd j(y.size(), 7);
        for (Eigen::Index r = 0; r < y.size(); ++r)
        {
            j.row(r) = y(r).derivatives().transpose();
        }
        return j;
    }

    const Eigen::Matrix<AutoDiff, 3, 1> &automaticGravity()
    {
        static const Eigen::Matrix<AutoDiff, 3, 1> g(AutoDiff(0.0), AutoDiff(0.0), AutoDiff(-9.81));
        return g;
    }

    /// d tau / dq and d tau / d(dq) by automatic differentiation of RNEA: one pass seeded on q, one on dq.
    template <bool fixed>
    std::pair<Eigen::MatrixXd, Eigen::MatrixXd> automaticTorqueDerivatives(const Eigen::VectorXd &q, const Eigen::VectorXd &dq,
                                                                           const Eigen::VectorXd &ddq)
    {
        const auto torques = [](const AutoDiffVector &a, const AutoDiffVector &b, const AutoDiffVector &c) -> AutoDiffVector {
            if constexpr (fixed)
            {
                using Fixed = Eigen::Matrix<AutoDiff, 7, 1>;
                return automaticRobot().computeJointTorques(Fixed(a), Fixed(b), Fixed(c), automaticGravity());
            }
            else
            {
                return automaticSystem().computeJointTorques(a, b, c, automaticGravity());
            }
        };
        const AutoDiffVector constant_ddq = seeded(ddq, false);
        return { derivativesOf(torques(seeded(q, true), seeded(dq, false), constant_ddq)),
                 derivativesOf(torques(seeded(q, false), seeded(dq, true), constant_ddq)) };
    }

    /// d ddq / dq, d ddq / d(dq) and d ddq / d tau by automatic differentiation of ABA: a pass seeded on each.
    template <bool fixed>
    std::array<Eigen::MatrixXd, 3> automaticAccelerationDerivatives(const Eigen::VectorXd &q, const Eigen::VectorXd &dq, const Eigen::VectorXd &tau)
    {
        const auto accelerations = [](const AutoDiffVector &a, const AutoDiffVector &b, const AutoDiffVector &c) -> AutoDiffVector {
            if constexpr (fixed)
            {
                using Fixed = Eigen::Matrix<AutoDiff, 7, 1>;
                return automaticRobot().computeJointAccelerations(Fixed(a), Fixed(b), Fixed(c), automaticGravity());
            }
            else
            {
                return automaticSystem().computeJointAccelerations(a, b, c, automaticGravity());
            }
        };
        return { derivativesOf(accelerations(seeded(q, true), seeded(dq, false), seeded(tau, false))),
                 derivativesOf(accelerations(seeded(q, false), seeded(dq, true), seeded(tau, false))),
                 derivativesOf(accelerations(seeded(q, false), seeded(dq, false), seeded(tau, true))) };
    }

    // ---------------------------------------------------------------------------------------------
    // Manipulator<double, 7>

    void fixedInverseDynamics(benchmark::State &state)
    {
        loop(state, [](const States &s, int i) { return robot().computeJointTorques(s.q[i], s.dq[i], s.ddq[i]); });
    }

    void fixedForwardDynamics(benchmark::State &state)
    {
        loop(state, [](const States &s, int i) { return robot().computeJointAccelerations(s.q[i], s.dq[i], s.tau[i]); });
    }

    void fixedTorqueDerivatives(benchmark::State &state)
    {
        loop(state, [](const States &s, int i) { return robot().computeJointTorquesDerivatives(s.q[i], s.dq[i], s.ddq[i]); });
    }

    void fixedMinverse(benchmark::State &state)
    {
        loop(state, [](const States &s, int i) { return robot().computeMinverse(s.q[i]); });
    }

    void fixedAccelerationDerivatives(benchmark::State &state)
    {
        loop(state, [](const States &s, int i) { return robot().computeJointAccelerationsDerivatives(s.q[i], s.dq[i], s.tau[i]); });
    }

    void fixedMinverseByCholesky(benchmark::State &state)
    {
        loop(state, [](const States &s, int i) { return Matrix7(Eigen::LLT<Matrix7>(robot().getMassMatrix(s.q[i])).solve(Matrix7::Identity())); });
    }

    void fixedTorqueDerivativesByAutoDiff(benchmark::State &state)
    {
        loop(state, [](const States &s, int i) { return automaticTorqueDerivatives<true>(s.xq[i], s.xdq[i], s.xddq[i]); });
    }

    void fixedAccelerationDerivativesByAutoDiff(benchmark::State &state)
    {
        loop(state, [](const States &s, int i) { return automaticAccelerationDerivatives<true>(s.xq[i], s.xdq[i], s.xtau[i]); });
    }

    void fixedTorqueDerivativesByFiniteDifferences(benchmark::State &state)
    {
        loop(state, [](const States &s, int i) {
            const Vector7 &q = s.q[i], &dq = s.dq[i], &ddq = s.ddq[i];
            return std::make_pair(centralDifferences([&](const Vector7 &x) { return robot().computeJointTorques(x, dq, ddq); }, q),
                                  centralDifferences([&](const Vector7 &x) { return robot().computeJointTorques(q, x, ddq); }, dq));
        });
    }

    void fixedAccelerationDerivativesByFiniteDifferences(benchmark::State &state)
    {
        loop(state, [](const States &s, int i) {
            const Vector7 &q = s.q[i], &dq = s.dq[i], &tau = s.tau[i];
            return std::array<Eigen::MatrixXd, 3>{
                centralDifferences([&](const Vector7 &x) { return robot().computeJointAccelerations(x, dq, tau); }, q),
                centralDifferences([&](const Vector7 &x) { return robot().computeJointAccelerations(q, x, tau); }, dq),
                centralDifferences([&](const Vector7 &x) { return robot().computeJointAccelerations(q, dq, x); }, tau)
            };
        });
    }

    // ---------------------------------------------------------------------------------------------
    // System<double> (run-time size)

    void systemInverseDynamics(benchmark::State &state)
    {
        loop(state, [](const States &s, int i) { return chainSystem().computeJointTorques(s.xq[i], s.xdq[i], s.xddq[i]); });
    }

    void systemForwardDynamics(benchmark::State &state)
    {
        loop(state, [](const States &s, int i) { return chainSystem().computeJointAccelerations(s.xq[i], s.xdq[i], s.xtau[i]); });
    }

    void systemTorqueDerivatives(benchmark::State &state)
    {
        loop(state, [](const States &s, int i) { return chainSystem().computeJointTorquesDerivatives(s.xq[i], s.xdq[i], s.xddq[i]); });
    }

    void systemMinverse(benchmark::State &state)
    {
        loop(state, [](const States &s, int i) { return chainSystem().computeMinverse(s.xq[i]); });
    }

    void systemAccelerationDerivatives(benchmark::State &state)
    {
        loop(state, [](const States &s, int i) { return chainSystem().computeJointAccelerationsDerivatives(s.xq[i], s.xdq[i], s.xtau[i]); });
    }

    void systemMinverseByCholesky(benchmark::State &state)
    {
        loop(state, [](const States &s, int i) {
            return Eigen::MatrixXd(Eigen::LLT<Eigen::MatrixXd>(chainSystem().getMassMatrix(s.xq[i])).solve(Eigen::MatrixXd::Identity(7, 7)));
        });
    }

    void systemTorqueDerivativesByAutoDiff(benchmark::State &state)
    {
        loop(state, [](const States &s, int i) { return automaticTorqueDerivatives<false>(s.xq[i], s.xdq[i], s.xddq[i]); });
    }

    void systemAccelerationDerivativesByAutoDiff(benchmark::State &state)
    {
        loop(state, [](const States &s, int i) { return automaticAccelerationDerivatives<false>(s.xq[i], s.xdq[i], s.xtau[i]); });
    }

    void systemTorqueDerivativesByFiniteDifferences(benchmark::State &state)
    {
        loop(state, [](const States &s, int i) {
            const Eigen::VectorXd &q = s.xq[i], &dq = s.xdq[i], &ddq = s.xddq[i];
            return std::make_pair(centralDifferences([&](const Eigen::VectorXd &x) { return chainSystem().computeJointTorques(x, dq, ddq); }, q),
                                  centralDifferences([&](const Eigen::VectorXd &x) { return chainSystem().computeJointTorques(q, x, ddq); }, dq));
        });
    }

    void systemAccelerationDerivativesByFiniteDifferences(benchmark::State &state)
    {
        loop(state, [](const States &s, int i) {
            const Eigen::VectorXd &q = s.xq[i], &dq = s.xdq[i], &tau = s.xtau[i];
            return std::array<Eigen::MatrixXd, 3>{
                centralDifferences([&](const Eigen::VectorXd &x) { return chainSystem().computeJointAccelerations(x, dq, tau); }, q),
                centralDifferences([&](const Eigen::VectorXd &x) { return chainSystem().computeJointAccelerations(q, x, tau); }, dq),
                centralDifferences([&](const Eigen::VectorXd &x) { return chainSystem().computeJointAccelerations(q, dq, x); }, tau)
            };
        });
    }

    /// The largest difference between the analytic derivatives and automatic differentiation on one state: the rows
    /// below compare the costs of the same matrices.
    void printAgreement()
    {
        const States &s = states();
        const auto torques = robot().computeJointTorquesDerivatives(s.q[1], s.dq[1], s.ddq[1]);
        const auto [by_q, by_dq] = automaticTorqueDerivatives<true>(s.xq[1], s.xdq[1], s.xddq[1]);
        const auto accelerations = robot().computeJointAccelerationsDerivatives(s.q[1], s.dq[1], s.tau[1]);
        const auto by_automatic = automaticAccelerationDerivatives<true>(s.xq[1], s.xdq[1], s.xtau[1]);
        std::cout << "\nagreement with automatic differentiation on one state: |d tau / dq| "
                  << (Eigen::MatrixXd(torques.dq) - by_q).cwiseAbs().maxCoeff() << ", |d tau / d dq| "
                  << (Eigen::MatrixXd(torques.dv) - by_dq).cwiseAbs().maxCoeff() << ", |d ddq / dq| "
                  << (Eigen::MatrixXd(accelerations.dq) - by_automatic[0]).cwiseAbs().maxCoeff() << ", |d ddq / d dq| "
                  << (Eigen::MatrixXd(accelerations.dv) - by_automatic[1]).cwiseAbs().maxCoeff() << ", |M^-1| "
                  << (Eigen::MatrixXd(accelerations.dtau) - by_automatic[2]).cwiseAbs().maxCoeff() << "\n";
    }

    using Collector = gafro_benchmark::MedianCollector;

    struct Row
    {
        const char *label;
        const char *key;
        const char *unit;  // the key of the algorithm the row is measured in: inverse_dynamics or forward_dynamics
    };

    void printRatios(Collector &collector)
    {
        const Row rows[] = {
            { "RNEA", "inverse_dynamics", "inverse_dynamics" },
            { "ABA", "forward_dynamics", "forward_dynamics" },
            { "torque derivatives", "torque_derivatives", "inverse_dynamics" },
            { "  by AutoDiff", "torque_derivatives_autodiff", "inverse_dynamics" },
            { "  by central differences", "torque_derivatives_finite_differences", "inverse_dynamics" },
            { "M^-1", "minverse", "forward_dynamics" },
            { "  by CRBA and Cholesky", "minverse_cholesky", "forward_dynamics" },
            { "acceleration derivatives", "acceleration_derivatives", "forward_dynamics" },
            { "  by AutoDiff", "acceleration_derivatives_autodiff", "forward_dynamics" },
            { "  by central differences", "acceleration_derivatives_finite_differences", "forward_dynamics" },
        };
        std::cout << "\ngafro built with " << GAFRO_BENCHMARK_FLAGS
                  << "; Franka Emika Panda, ns per call (the fastest repetition where there are several) and "
                  << "the ratio to RNEA (torques) or ABA (M^-1, accelerations)\n";
        std::cout << std::left << std::setw(28) << "algorithm" << std::right << std::setw(12) << "fixed" << std::setw(10) << "ratio" << std::setw(12)
                  << "System" << std::setw(10) << "ratio"
                  << "\n";
        for (const Row &row : rows)
        {
            std::cout << std::left << std::setw(28) << row.label << std::right << std::fixed;
            for (const char *prefix : { "fixed/", "system/" })
            {
                const std::string at = prefix;
                const double t = collector.nanoseconds[at + row.key], unit = collector.nanoseconds[at + row.unit];
                std::cout << std::setprecision(1) << std::setw(12) << t << std::setprecision(2) << std::setw(10) << (unit > 0 ? t / unit : 0.0);
            }
            std::cout << "\n";
        }
        std::cout << "targets: torque derivatives <= 3 RNEA, M^-1 <= 1.5 ABA, acceleration derivatives <= 4 ABA" << std::endl;
    }
}  // namespace

BENCHMARK(fixedInverseDynamics)->Name("fixed/inverse_dynamics")->Apply(gafro_benchmark::addMinimum);
BENCHMARK(fixedForwardDynamics)->Name("fixed/forward_dynamics")->Apply(gafro_benchmark::addMinimum);
BENCHMARK(fixedTorqueDerivatives)->Name("fixed/torque_derivatives")->Apply(gafro_benchmark::addMinimum);
BENCHMARK(fixedTorqueDerivativesByAutoDiff)->Name("fixed/torque_derivatives_autodiff")->Apply(gafro_benchmark::addMinimum);
BENCHMARK(fixedTorqueDerivativesByFiniteDifferences)->Name("fixed/torque_derivatives_finite_differences")->Apply(gafro_benchmark::addMinimum);
BENCHMARK(fixedMinverse)->Name("fixed/minverse")->Apply(gafro_benchmark::addMinimum);
BENCHMARK(fixedMinverseByCholesky)->Name("fixed/minverse_cholesky")->Apply(gafro_benchmark::addMinimum);
BENCHMARK(fixedAccelerationDerivatives)->Name("fixed/acceleration_derivatives")->Apply(gafro_benchmark::addMinimum);
BENCHMARK(fixedAccelerationDerivativesByAutoDiff)->Name("fixed/acceleration_derivatives_autodiff")->Apply(gafro_benchmark::addMinimum);
BENCHMARK(fixedAccelerationDerivativesByFiniteDifferences)
  ->Name("fixed/acceleration_derivatives_finite_differences")
  ->Apply(gafro_benchmark::addMinimum);
BENCHMARK(systemInverseDynamics)->Name("system/inverse_dynamics")->Apply(gafro_benchmark::addMinimum);
BENCHMARK(systemForwardDynamics)->Name("system/forward_dynamics")->Apply(gafro_benchmark::addMinimum);
BENCHMARK(systemTorqueDerivatives)->Name("system/torque_derivatives")->Apply(gafro_benchmark::addMinimum);
BENCHMARK(systemTorqueDerivativesByAutoDiff)->Name("system/torque_derivatives_autodiff")->Apply(gafro_benchmark::addMinimum);
BENCHMARK(systemTorqueDerivativesByFiniteDifferences)->Name("system/torque_derivatives_finite_differences")->Apply(gafro_benchmark::addMinimum);
BENCHMARK(systemMinverse)->Name("system/minverse")->Apply(gafro_benchmark::addMinimum);
BENCHMARK(systemMinverseByCholesky)->Name("system/minverse_cholesky")->Apply(gafro_benchmark::addMinimum);
BENCHMARK(systemAccelerationDerivatives)->Name("system/acceleration_derivatives")->Apply(gafro_benchmark::addMinimum);
BENCHMARK(systemAccelerationDerivativesByAutoDiff)->Name("system/acceleration_derivatives_autodiff")->Apply(gafro_benchmark::addMinimum);
BENCHMARK(systemAccelerationDerivativesByFiniteDifferences)
  ->Name("system/acceleration_derivatives_finite_differences")
  ->Apply(gafro_benchmark::addMinimum);

int main(int argc, char **argv)
{
    // By default each benchmark runs 10 times, in random order among the others, for 0.1 s at least, and the tables take
    // the fastest run of each: the ratios then compare each algorithm's own time, not the interference (other
    // processes, a busy sibling core) that each happened to meet. Each default gives way to the same flag given on the
    // command line (--benchmark_repetitions=1: a single run of each).
    const std::vector<std::string> defaults = { "--benchmark_repetitions=10", "--benchmark_enable_random_interleaving=true",
                                                "--benchmark_report_aggregates_only=true", "--benchmark_min_time=0.1" };
    std::vector<std::string> chosen;
    for (const std::string &flag : defaults)
    {
        const std::string name = flag.substr(0, flag.find('=') + 1);
        if (std::none_of(argv, argv + argc, [&](const char *a) { return std::string(a).starts_with(name); }))
        {
            chosen.push_back(flag);
        }
    }
    std::vector<char *> arguments(argv, argv + argc);
    for (std::size_t k = 0; k < chosen.size(); ++k)
    {
        arguments.insert(arguments.begin() + std::min<std::ptrdiff_t>(1 + static_cast<std::ptrdiff_t>(k), std::ssize(arguments)), chosen[k].data());
    }
    argc = static_cast<int>(arguments.size());
    arguments.push_back(nullptr);
    argv = arguments.data();
    benchmark::Initialize(&argc, argv);
    benchmark::AddCustomContext("gafro flags", GAFRO_BENCHMARK_FLAGS);
    printAgreement();
    Collector collector;
    benchmark::RunSpecifiedBenchmarks(&collector);
    printRatios(collector);
    benchmark::Shutdown();
    return 0;
}
