// The C++ timings of the bindings' benchmark: the Panda's forward kinematics and inverse dynamics and the motor
// product in plain C++, compiled with the computations' flags (as manipulator_ur5_panda.cpp compiles the Panda of
// gafro.FrankaEmikaRobot), so that the benchmark compares the Python calls with the same code called from C++.
#include "benchmark_timings.hpp"

#include <gafro/robot.hpp>

#include <algorithm>
#include <chrono>
#include <limits>
#include <vector>

namespace gafro_python
{
    namespace
    {
        /// Keeps the compiler from dropping a computation whose result is not used.
        template <class X>
        GAFRO_ALWAYS_INLINE void doNotOptimize(X &value)
        {
            asm volatile("" : "+m"(value) : : "memory");
        }

        template <class F>
        double bestNanoseconds(int repeats, Eigen::Index samples, F run)
        {
            double best = std::numeric_limits<double>::infinity();
            for (int r = 0; r < std::max(repeats, 1); ++r)
            {
                const auto start = std::chrono::steady_clock::now();
                run();
                const auto stop = std::chrono::steady_clock::now();
                best = std::min(best, std::chrono::duration<double, std::nano>(stop - start).count() / double(std::max<Eigen::Index>(samples, 1)));
            }
            return best;
        }

        const gafro::FrankaEmikaRobot<double> &panda()
        {
            static const gafro::FrankaEmikaRobot<double> robot;
            return robot;
        }

        using Vector7 = Eigen::Matrix<double, 7, 1>;

        std::vector<Vector7> rows(const double *q, Eigen::Index n)
        {
            std::vector<Vector7> out(static_cast<std::size_t>(n));
            for (Eigen::Index k = 0; k < n; ++k)
            {
                out[k] = Eigen::Map<const Vector7>(q + 7 * k);
            }
            return out;
        }
    }  // namespace

    double benchmarkMotorProduct(int count, int repeats)
    {
        const gafro::Motor<double> step(gafro::Translator<double>(Eigen::Vector3d(0.01, 0.02, 0.03)),
                                        gafro::Rotor<double>::fromAxisAngle(Eigen::Vector3d(1, 2, 3), 0.01));
        return bestNanoseconds(repeats, count, [&] {
            gafro::Motor<double> chain;
            for (int k = 0; k < count; ++k)
            {
                chain = chain * step;
                doNotOptimize(chain);
            }
        });
    }

    double benchmarkFrankaForwardKinematics(const double *q, Eigen::Index n, int repeats, bool matrices)
    {
        const auto Q = rows(q, n);
        const auto &robot = panda();
        Eigen::Matrix4d matrix;
        return bestNanoseconds(repeats, n, [&] {
            for (const Vector7 &x : Q)
            {
                gafro::Motor<double> motor = robot.getEEMotor(x);
                if (matrices)
                {
                    matrix = motor.toTransformationMatrix();
                    doNotOptimize(matrix);
                }
                else
                {
                    doNotOptimize(motor);
                }
            }
        });
    }

    double benchmarkFrankaInverseDynamics(const double *q, const double *dq, const double *ddq, Eigen::Index n, int repeats)
    {
        const auto Q = rows(q, n), DQ = rows(dq, n), DDQ = rows(ddq, n);
        const auto &robot = panda();
        return bestNanoseconds(repeats, n, [&] {
            for (std::size_t k = 0; k < Q.size(); ++k)
            {
                Vector7 tau = robot.computeJointTorques(Q[k], DQ[k], DDQ[k]);
                doNotOptimize(tau);
            }
        });
    }

}  // namespace gafro_python
