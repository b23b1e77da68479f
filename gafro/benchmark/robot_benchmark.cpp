// Kinematics and dynamics of the Franka Emika Panda: gafro beside Orocos KDL and MuJoCo, in one process,
// on the same URDF. Prints Google Benchmark's table, the agreement of the three models, and one row per
// algorithm with the ratios gafro / KDL and gafro / MuJoCo.
#include "median_collector.hpp"

#include "robot_benchmark_peers.hpp"

#include <benchmark/benchmark.h>
#include <gafro/robot.hpp>
#include <iomanip>
#include <iostream>
#include <map>
#include <random>
#include <sstream>

namespace
{
    constexpr int count = 64;
    using Vector7 = Eigen::Matrix<double, 7, 1>;

    struct States
    {
        std::vector<Vector7> q, dq, ddq, tau;
    };

    const gafro::FrankaEmikaRobot<double> &robot()
    {
        static const gafro::FrankaEmikaRobot<double> r;
        return r;
    }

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
            }
            return out;
        }();
        return s;
    }

    // ---------------------------------------------------------------------------------------------
    void gafroForwardKinematics(benchmark::State &state)
    {
        const auto &s = states();
        int i = 0;
        for (auto _ : state)
        {
            gafro::Motor<double> m = robot().getEEMotor(s.q[i]);
            benchmark::DoNotOptimize(m);
            i = (i + 1) % count;
        }
    }

    void gafroJacobian(benchmark::State &state)
    {
        const auto &s = states();
        int i = 0;
        for (auto _ : state)
        {
            Eigen::Matrix<double, 6, 7> j = robot().getEEGeometricJacobian(s.q[i]);
            benchmark::DoNotOptimize(j);
            i = (i + 1) % count;
        }
    }

    void gafroInverseDynamics(benchmark::State &state)
    {
        const auto &s = states();
        int i = 0;
        for (auto _ : state)
        {
            Vector7 tau = robot().computeJointTorques(s.q[i], s.dq[i], s.ddq[i]);
            benchmark::DoNotOptimize(tau);
            i = (i + 1) % count;
        }
    }

    void gafroForwardDynamics(benchmark::State &state)
    {
        const auto &s = states();
        int i = 0;
        for (auto _ : state)
        {
            Vector7 ddq = robot().computeJointAccelerations(s.q[i], s.dq[i], s.tau[i]);
            benchmark::DoNotOptimize(ddq);
            i = (i + 1) % count;
        }
    }

    void gafroMassMatrix(benchmark::State &state)
    {
        const auto &s = states();
        int i = 0;
        for (auto _ : state)
        {
            Eigen::Matrix<double, 7, 7> m = robot().getMassMatrix(s.q[i]);
            benchmark::DoNotOptimize(m);
            i = (i + 1) % count;
        }
    }

    // The same chain at run-time size (Manipulator<double, Eigen::Dynamic>: what a robot_description gets).
    const gafro::Manipulator<double, Eigen::Dynamic> &dynamicRobot()
    {
        static const gafro::Manipulator<double, Eigen::Dynamic> r(
          gafro::holdingJointsOffChain(gafro::loadSystem<double>(gafro::robotDirectory() + "/panda.yaml"), "panda_hand_tcp_joint"), "panda_hand_tcp_joint");
        return r;
    }

    struct DynamicStates
    {
        std::vector<Eigen::VectorXd> q, dq, ddq, tau;
    };

    const DynamicStates &dynamicStates()
    {
        static const DynamicStates s = [] {
            DynamicStates out;
            for (int k = 0; k < count; ++k)
            {
                out.q.emplace_back(states().q[k]);
                out.dq.emplace_back(states().dq[k]);
                out.ddq.emplace_back(states().ddq[k]);
                out.tau.emplace_back(states().tau[k]);
            }
            return out;
        }();
        return s;
    }

    template <class F>
    void dynamicLoop(benchmark::State &state, F f)
    {
        const auto &s = dynamicStates();
        int i = 0;
        for (auto _ : state)
        {
            auto out = f(s, i);
            benchmark::DoNotOptimize(out);
            i = (i + 1) % count;
        }
    }

    void dynamicForwardKinematics(benchmark::State &state)
    {
        dynamicLoop(state, [](const DynamicStates &s, int i) { return dynamicRobot().getEEMotor(s.q[i]); });
    }

    void dynamicJacobian(benchmark::State &state)
    {
        dynamicLoop(state, [](const DynamicStates &s, int i) { return Eigen::MatrixXd(dynamicRobot().getEEGeometricJacobian(s.q[i])); });
    }

    void dynamicInverseDynamics(benchmark::State &state)
    {
        dynamicLoop(state, [](const DynamicStates &s, int i) { return Eigen::VectorXd(dynamicRobot().computeJointTorques(s.q[i], s.dq[i], s.ddq[i])); });
    }

    void dynamicForwardDynamics(benchmark::State &state)
    {
        dynamicLoop(state, [](const DynamicStates &s, int i) { return Eigen::VectorXd(dynamicRobot().computeJointAccelerations(s.q[i], s.dq[i], s.tau[i])); });
    }

    void dynamicMassMatrix(benchmark::State &state)
    {
        dynamicLoop(state, [](const DynamicStates &s, int i) { return Eigen::MatrixXd(dynamicRobot().getMassMatrix(s.q[i])); });
    }

    peers::Joints toArray(const Vector7 &v)
    {
        peers::Joints a;
        for (int i = 0; i < 7; ++i)
        {
            a[i] = v(i);
        }
        return a;
    }

    Vector7 fromArray(const peers::Joints &a)
    {
        return Eigen::Map<const Vector7>(a.data());
    }

    /// Largest disagreement of the three models on one state: they must describe the same robot.
    void printAgreement()
    {
        const auto &s = states();
        const Vector7 &q = s.q[1], &dq = s.dq[1], &ddq = s.ddq[1];
        const peers::Reference r = peers::reference(toArray(q), toArray(dq), toArray(ddq), gafro::robotDirectory() + "/panda.urdf");
        const Vector7 gafro_tau = robot().computeJointTorques(q, dq, ddq);
        const Eigen::Matrix<double, 7, 7> gafro_mass = robot().getMassMatrix(q);
        const Eigen::Matrix<double, 7, 7> kdl_mass = Eigen::Map<const Eigen::Matrix<double, 7, 7, Eigen::RowMajor>>(r.kdl_mass.data());
        const Eigen::Matrix<double, 7, 7> mujoco_mass = Eigen::Map<const Eigen::Matrix<double, 7, 7, Eigen::RowMajor>>(r.mujoco_mass.data());
        std::cout << "\nagreement on one state: |tau gafro - KDL| = " << (gafro_tau - fromArray(r.kdl_tau)).cwiseAbs().maxCoeff()
                  << ", |tau gafro - MuJoCo| = " << (gafro_tau - fromArray(r.mujoco_tau)).cwiseAbs().maxCoeff() << " N m; |M gafro - KDL| = "
                  << (gafro_mass - kdl_mass).cwiseAbs().maxCoeff() << ", |M gafro - MuJoCo| = " << (gafro_mass - mujoco_mass).cwiseAbs().maxCoeff()
                  << "\n";
    }

    using Collector = gafro_benchmark::MedianCollector;
}  // namespace

BENCHMARK(gafroForwardKinematics)->Name("gafro/forward_kinematics");
BENCHMARK(gafroJacobian)->Name("gafro/jacobian");
BENCHMARK(gafroInverseDynamics)->Name("gafro/inverse_dynamics");
BENCHMARK(gafroForwardDynamics)->Name("gafro/forward_dynamics");
BENCHMARK(gafroMassMatrix)->Name("gafro/mass_matrix");
BENCHMARK(dynamicForwardKinematics)->Name("gafro_dynamic/forward_kinematics");
BENCHMARK(dynamicJacobian)->Name("gafro_dynamic/jacobian");
BENCHMARK(dynamicInverseDynamics)->Name("gafro_dynamic/inverse_dynamics");
BENCHMARK(dynamicForwardDynamics)->Name("gafro_dynamic/forward_dynamics");
BENCHMARK(dynamicMassMatrix)->Name("gafro_dynamic/mass_matrix");

int main(int argc, char **argv)
{
    benchmark::Initialize(&argc, argv);
    benchmark::AddCustomContext("gafro flags", GAFRO_BENCHMARK_FLAGS);
    benchmark::AddCustomContext("KDL, MuJoCo", "Debian's prebuilt libraries (generic x86-64), called from a -O3 translation unit");
    peers::Samples samples;
    for (int k = 0; k < count; ++k)
    {
        samples.q.push_back(toArray(states().q[k]));
        samples.dq.push_back(toArray(states().dq[k]));
        samples.ddq.push_back(toArray(states().ddq[k]));
        samples.tau.push_back(toArray(states().tau[k]));
    }
    peers::registerBenchmarks(samples, gafro::robotDirectory() + "/panda.urdf");
    printAgreement();
    Collector collector;
    benchmark::RunSpecifiedBenchmarks(&collector);
    const std::vector<std::pair<std::string, std::string>> rows = {
        { "forward kinematics (EE)", "forward_kinematics" }, { "Jacobian 6x7", "jacobian" },     { "inverse dynamics (RNEA)", "inverse_dynamics" },
        { "forward dynamics", "forward_dynamics" },         { "mass matrix", "mass_matrix" },
    };
    std::cout << "\ngafro built with " << GAFRO_BENCHMARK_FLAGS << "; KDL and MuJoCo are Debian's generic x86-64 builds";
    std::cout << "\nFranka Emika Panda, ns per call (KDL: recursive solvers, ChainFdSolver_RNE for forward dynamics; MuJoCo: "
                 "mj_kinematics, +mj_comPos+mj_jacBody, mj_inverse, mj_forward, +mj_crb)\n";
    std::cout << std::left << std::setw(26) << "algorithm" << std::right << std::setw(10) << "gafro" << std::setw(10) << "KDL" << std::setw(10)
              << "MuJoCo" << std::setw(12) << "gafro/KDL" << std::setw(14) << "gafro/MuJoCo\n";
    for (const auto &[label, key] : rows)
    {
        const double g = collector.nanoseconds["gafro/" + key], k = collector.nanoseconds["kdl/" + key], m = collector.nanoseconds["mujoco/" + key];
        if (g == 0 || k == 0 || m == 0)
        {
            continue;
        }
        std::cout << std::left << std::setw(26) << label << std::right << std::fixed << std::setprecision(1) << std::setw(10) << g << std::setw(10)
                  << k << std::setw(10) << m << std::setprecision(2) << std::setw(12) << g / k << std::setw(13) << g / m << "\n";
    }
    std::cout << "\nthe same chain at run-time size (Manipulator<double, Eigen::Dynamic>), ns per call\n";
    std::cout << std::left << std::setw(26) << "algorithm" << std::right << std::setw(10) << "fixed" << std::setw(12) << "run-time" << std::setw(12)
              << "ratio\n";
    for (const auto &[label, key] : rows)
    {
        const double f = collector.nanoseconds["gafro/" + key], d = collector.nanoseconds["gafro_dynamic/" + key];
        if (f > 0 && d > 0)
        {
            std::cout << std::left << std::setw(26) << label << std::right << std::fixed << std::setprecision(1) << std::setw(10) << f << std::setw(12) << d
                      << std::setprecision(2) << std::setw(11) << d / f << "\n";
        }
    }
    std::cout << std::flush;
    benchmark::Shutdown();
    return 0;
}
