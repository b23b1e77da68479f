"""What the package exports: no name that shadows a Python builtin; one rule for the names of batch functions, the
names before it still working and warning; no benchmark code in the shipped module (the benchmark's C++ timings are
the extension gafro._gafro_benchmark, built beside it and not installed)."""

import builtins
import importlib
import os

import numpy as np
import pytest

import gafro


def test_no_exported_name_shadows_a_builtin():
    # The module's own dunders (__doc__, __name__, ...) are every module's; any other common name would shadow a
    # builtin under `from gafro import *` (gafro::SystemError of C++ is gafro.RobotSystemError for that reason).
    builtin_names = {name for name in dir(builtins) if not (name.startswith("__") and name.endswith("__"))}
    assert not set(dir(gafro)) & builtin_names
    assert not set(gafro.__all__) & builtin_names
    assert issubclass(gafro.RobotSystemError, ValueError) and not hasattr(gafro, "SystemError")


def test_the_benchmark_is_no_part_of_the_shipped_module():
    assert not hasattr(gafro._gafro, "_benchmark") and not hasattr(gafro, "_benchmark")


def test_the_benchmark_module_times_the_computations():
    # Built beside the module in a build with the benchmarks (CTest says so); an installed module has none.
    if os.environ.get("GAFRO_PYTHON_BENCHMARK_BUILT") == "1":
        benchmark = importlib.import_module("gafro._gafro_benchmark")
    else:
        benchmark = pytest.importorskip("gafro._gafro_benchmark")
    assert "computations: " in benchmark.flags and "bindings: " in benchmark.flags
    assert benchmark.motorProduct(100, 1) > 0
    Q = np.zeros((3, 7))
    assert benchmark.frankaForwardKinematics(Q, 1) > 0 and benchmark.frankaForwardKinematics(Q, 1, True) > 0
    assert benchmark.frankaInverseDynamics(Q, Q, Q, 1) > 0
    with pytest.raises(ValueError, match=r"^frankaInverseDynamics: Q, DQ and DDQ must have the same number of rows$"):
        benchmark.frankaInverseDynamics(Q, Q[:2], Q, 1)


# The names before the batch naming rule, the names that replace them, and the arguments of a call (on the Panda).
OLD_BATCH_NAMES = [
    ("getEEMotors", "getEEMotorBatch", lambda Q: (Q,)),
    ("getEEMotorCoefficients", "getEEMotorCoefficientsBatch", lambda Q: (Q,)),
    ("getJacobians", "getJacobianBatch", lambda Q: (Q, gafro.ReferenceFrame.local)),
    ("getEEGeometricJacobians", "getEEGeometricJacobianBatch", lambda Q: (Q,)),
    ("getEEFrameJacobians", "getEEFrameJacobianBatch", lambda Q: (Q,)),
    ("getEEAnalyticJacobians", "getEEAnalyticJacobianBatch", lambda Q: (Q,)),
    ("getMassMatrices", "getMassMatrixBatch", lambda Q: (Q,)),
]


def test_batch_functions_are_named_after_their_single_sample_function():
    singles = {
        gafro.Manipulator: ["getEEMotor", "getJacobian", "getEEGeometricJacobian", "getEEFrameJacobian", "getEEAnalyticJacobian",
                            "getMassMatrix", "computeJointTorques", "computeJointAccelerations"],
        gafro.System: ["getMassMatrix", "computeJointTorques", "computeJointAccelerations"],
    }
    for cls, names in singles.items():
        for single in names:
            assert type(vars(cls)[single + "Batch"]).__name__ == "instancemethod", (cls, single)
    assert callable(gafro.solveInverseKinematicsBatch)
    # The names before the rule are the package's deprecated aliases, no longer bound by the module.
    for old, _, _ in OLD_BATCH_NAMES:
        assert type(vars(gafro.Manipulator)[old]).__name__ == "function", old
    assert type(vars(gafro.System)["getMassMatrices"]).__name__ == "function"


@pytest.mark.parametrize("old,new,arguments", OLD_BATCH_NAMES)
def test_old_batch_names_still_work_and_warn(panda, old, new, arguments):
    Q = panda.getRandomConfigurations(3, 5)
    with pytest.warns(DeprecationWarning, match=rf"^Manipulator\.{old} is deprecated .*: use {new} "):
        result = getattr(panda, old)(*arguments(Q))
    np.testing.assert_array_equal(result, getattr(panda, new)(*arguments(Q)))
    assert new in getattr(gafro.Manipulator, old).__doc__


def test_the_old_batch_name_of_system_still_works_and_warns(panda):
    system, Q = panda.getSystem(), panda.getRandomConfigurations(3, 6)
    with pytest.warns(DeprecationWarning, match=r"^System\.getMassMatrices is deprecated .*: use getMassMatrixBatch "):
        masses = system.getMassMatrices(Q)
    np.testing.assert_array_equal(masses, system.getMassMatrixBatch(Q))
