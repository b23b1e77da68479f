"""What the package exports: no name that shadows a Python builtin, and no benchmark code in the shipped module (the
benchmark's C++ timings are the extension gafro._gafro_benchmark, built beside it and not installed)."""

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
    # Built beside the module in the build tree (which CTest names); an installed module has none.
    if os.environ.get("GAFRO_PYTHON_MODULE_DIRECTORY"):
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
