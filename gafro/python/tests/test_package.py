"""What the package exports: the shipped module holds no benchmark code (the benchmark's C++ timings are the extension
gafro._gafro_benchmark, built beside it and not installed)."""

import importlib
import os

import numpy as np
import pytest

import gafro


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
