// gafro's small linear solves beside Eigen's on the same systems, so that a hand-written one keeps its place only
// while it is measured faster: the inverse kinematics' root-free Cholesky (7 x 7 damped Gauss-Newton systems of the
// Panda) against Eigen's LLT and LDLT; the multivector inverse's elimination with a relative pivot test (32 x 32
// left-multiplication matrices) against PartialPivLU (which reports no singular pivot; faster, kept out of the
// headers for its compile time, see Multivector.hxx) and FullPivLU (which does).
#include <benchmark/benchmark.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <gafro/optimization.hpp>

#include <iostream>
#include <random>

namespace
{
    using Matrix7 = Eigen::Matrix<double, 7, 7>;
    using Vector7 = Eigen::Matrix<double, 7, 1>;
    using Matrix32 = Eigen::Matrix<double, 32, 32>;
    using Vector32 = Eigen::Matrix<double, 32, 1>;

    /// J^T J + lambda I of the Panda's pose residual at a random configuration (what the solver factorises).
    Matrix7 dampedSystem()
    {
        const gafro::FrankaEmikaRobot<double> panda;
        const Vector7 q = panda.getRandomConfiguration(std::uint64_t(3));
        const Eigen::Matrix<double, 6, 7> j = panda.getJacobian(q, gafro::ReferenceFrame::local);
        return j.transpose() * j + 1e-2 * Matrix7::Identity();
    }

    /// The matrix of left multiplication by a random motor (what Multivector::inverse solves with).
    Matrix32 leftMultiplication()
    {
        std::mt19937 rng(5);
        std::normal_distribution<double> normal;
        const gafro::Motor<double> m = gafro::Motor<double>::exp(
          gafro::Motor<double>::Generator(normal(rng), normal(rng), normal(rng), normal(rng), normal(rng), normal(rng)));
        Matrix32 a;
        for (int j = 0; j < 32; ++j)
        {
            gafro::MultivectorFromMask<double, 0xFFFFFFFFu> e;
            e.vector().setZero();
            e.vector()(j) = 1;
            a.col(j) = gafro::MultivectorFromMask<double, 0xFFFFFFFFu>(m * e).vector();
        }
        return a;
    }

    const Matrix7 &system7()
    {
        static const Matrix7 a = dampedSystem();
        return a;
    }

    const Matrix32 &system32()
    {
        static const Matrix32 a = leftMultiplication();
        return a;
    }

    void cholesky_gafro(benchmark::State &state)
    {
        gafro::detail::CholeskyWorkspace<double, 7> workspace(7);
        for (auto _ : state)
        {
            Matrix7 a = system7();
            Vector7 b = Vector7::Ones();
            benchmark::DoNotOptimize(gafro::detail::choleskySolveInPlace<double, 7>(a, b, workspace));
            benchmark::DoNotOptimize(b);
        }
    }

    void cholesky_eigen_llt(benchmark::State &state)
    {
        for (auto _ : state)
        {
            const Eigen::LLT<Matrix7> llt(system7());
            Vector7 x = llt.solve(Vector7::Ones());
            benchmark::DoNotOptimize(x);
        }
    }

    void cholesky_eigen_ldlt(benchmark::State &state)
    {
        for (auto _ : state)
        {
            const Eigen::LDLT<Matrix7> ldlt(system7());
            Vector7 x = ldlt.solve(Vector7::Ones());
            benchmark::DoNotOptimize(x);
        }
    }

    void elimination_gafro(benchmark::State &state)
    {
        for (auto _ : state)
        {
            Vector32 x = Vector32::Unit(0);
            benchmark::DoNotOptimize(gafro::detail::solveLinear<double, 32>(system32(), x, gafro::Tolerance<double>::roundoff()));
            benchmark::DoNotOptimize(x);
        }
    }

    void elimination_eigen_partial_pivot(benchmark::State &state)
    {
        for (auto _ : state)
        {
            const Eigen::PartialPivLU<Matrix32> lu(system32());
            Vector32 x = lu.solve(Vector32::Unit(0));
            benchmark::DoNotOptimize(x);
        }
    }

    void elimination_eigen_full_pivot(benchmark::State &state)
    {
        for (auto _ : state)
        {
            const Eigen::FullPivLU<Matrix32> lu(system32());
            Vector32 x = lu.solve(Vector32::Unit(0));
            benchmark::DoNotOptimize(lu.isInvertible());
            benchmark::DoNotOptimize(x);
        }
    }
}  // namespace

BENCHMARK(cholesky_gafro);
BENCHMARK(cholesky_eigen_llt);
BENCHMARK(cholesky_eigen_ldlt);
BENCHMARK(elimination_gafro);
BENCHMARK(elimination_eigen_partial_pivot);
BENCHMARK(elimination_eigen_full_pivot);

int main(int argc, char **argv)
{
    std::cout << "gafro and Eigen built with " GAFRO_BENCHMARK_FLAGS "; the same systems on both sides\n";
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
