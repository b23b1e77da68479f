#!/usr/bin/env python3
"""The cost of calling gafro from Python: motor products, the Franka Emika Panda's forward kinematics (one call, and a
batch of 10^4 configurations) and inverse dynamics (RNEA, a batch of 10^4 states), each beside the same computation in
plain C++ (gafro._gafro_benchmark, compiled with the module's flags and built beside it, not installed) and with numpy
alone (4x4 matrices, vectorised over the batch). Prints a markdown table; the best of several timeit repeats.

    PYTHONPATH=<build>/python python3 gafro/python/benchmark/benchmark_bindings.py
"""

import argparse
import os
import sys
import timeit

import numpy as np

import gafro

try:
    from gafro import _gafro_benchmark
except ImportError as error:  # an installed module: the benchmark's C++ timings stay in the build tree
    raise SystemExit(f"gafro._gafro_benchmark is built beside the module with the benchmarks (GAFRO_BUILD_BENCHMARKS=ON, as scripts/run_benchmarks.sh builds; PYTHONPATH=<build>/python): {error}")

# The numpy implementations are the test suite's references (forward kinematics and RNEA with 4x4 matrices).
sys.dont_write_bytecode = True
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests"))
from reference import NumpyRobot  # noqa: E402


def best(function, number, repeat):
    """Seconds per call: the best of `repeat` runs of `number` calls."""
    return min(timeit.repeat(function, number=number, repeat=repeat)) / number


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--samples", type=int, default=10000, help="configurations per batch (default 10^4)")
    parser.add_argument("--repeat", type=int, default=7, help="timeit repeats; the best is reported")
    arguments = parser.parse_args()
    n, repeat = arguments.samples, arguments.repeat

    panda = gafro.FrankaEmikaRobot()
    rng = np.random.default_rng(3)
    Q = panda.getRandomConfigurations(n, 3)
    DQ, DDQ = rng.uniform(-1, 1, (n, 7)), rng.uniform(-1, 1, (n, 7))
    q = Q[0]
    numpy_robot = NumpyRobot(panda.getSystem(), panda.getEEJoint())

    # The numpy implementations compute what gafro computes.
    fk_difference = np.abs(numpy_robot.forward_kinematics(Q[:100]) - panda.getEEMotorBatch(Q[:100])).max()
    rnea_difference = np.abs(numpy_robot.inverse_dynamics(Q[:100], DQ[:100], DDQ[:100]) - panda.computeJointTorquesBatch(Q[:100], DQ[:100], DDQ[:100])).max()

    rows = []
    ns = 1e9

    m1 = gafro.Motor(gafro.Translator([0.1, 0.2, 0.3]), gafro.Rotor.fromAxisAngle([1, 2, 3], 0.4))
    m2 = gafro.Motor(gafro.Translator([-0.3, 0.1, 0.2]), gafro.Rotor.fromAxisAngle([0, 1, 1], -0.7))
    A, B = m1.toTransformationMatrix(), m2.toTransformationMatrix()
    python_product = best(lambda: m1 * m2, 100000, repeat)
    cpp_product = _gafro_benchmark.motorProduct(100000, repeat) / ns
    numpy_product = best(lambda: A @ B, 100000, repeat)
    rows.append(("motor * motor (one call)", python_product, cpp_product, numpy_product, "<= 1 us"))

    python_fk = best(lambda: panda.getEEMotor(q), 50000, repeat)
    cpp_fk = _gafro_benchmark.frankaForwardKinematics(Q, repeat) / ns
    Q1 = q[None, :]
    numpy_fk = best(lambda: numpy_robot.forward_kinematics(Q1), 2000, repeat)
    rows.append(("Franka FK, getEEMotor(q) (one call)", python_fk, cpp_fk, numpy_fk, "<= 2 us"))

    batches = max(1, 200000 // n)
    python_batch_fk = best(lambda: panda.getEEMotorBatch(Q), batches, repeat) / n
    cpp_batch_fk = _gafro_benchmark.frankaForwardKinematics(Q, repeat, True) / ns
    numpy_batch_fk = best(lambda: numpy_robot.forward_kinematics(Q), 3, repeat) / n
    rows.append((f"Franka FK batch, getEEMotorBatch(Q) (per sample of {n}, 4x4 out)", python_batch_fk, cpp_batch_fk, numpy_batch_fk, ">= 0.8 x C++"))

    python_coefficients = best(lambda: panda.getEEMotorCoefficientsBatch(Q), batches, repeat) / n
    rows.append((f"Franka FK batch, getEEMotorCoefficientsBatch(Q) (per sample, 8 out)", python_coefficients, cpp_fk, numpy_batch_fk, ""))

    python_rnea = best(lambda: panda.computeJointTorquesBatch(Q, DQ, DDQ), max(1, batches // 2), repeat) / n
    cpp_rnea = _gafro_benchmark.frankaInverseDynamics(Q, DQ, DDQ, repeat) / ns
    numpy_rnea = best(lambda: numpy_robot.inverse_dynamics(Q, DQ, DDQ), 2, repeat) / n
    rows.append((f"Franka RNEA batch, computeJointTorquesBatch (per sample of {n})", python_rnea, cpp_rnea, numpy_rnea, ">= 0.8 x C++"))

    print(f"gafro {gafro.__file__}")
    print(f"flags: {_gafro_benchmark.flags}")
    print(f"numpy {np.__version__}; numpy agrees with gafro to {fk_difference:.1e} (FK) and {rnea_difference:.1e} (RNEA)\n")
    print("| call | Python (gafro) | C++ | C++ / Python speed | numpy alone | numpy / Python time | target |")
    print("|---|---|---|---|---|---|---|")

    def time(seconds):
        return f"{seconds * 1e6:.3f} us" if seconds >= 1e-6 else f"{seconds * 1e9:.0f} ns"

    for name, python, cpp, numpy_time, target in rows:
        print(f"| {name} | {time(python)} | {time(cpp)} | {cpp / python:.2f} | {time(numpy_time)} | {numpy_time / python:.1f} | {target} |")


if __name__ == "__main__":
    main()
