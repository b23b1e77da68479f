"""The suite runs the module of the build that registered it (GAFRO_PYTHON_MODULE_DIRECTORY, set by CTest), and fails
at once, naming the directory, when that module cannot be imported."""

import os

import numpy as np
import pytest

expected = os.environ.get("GAFRO_PYTHON_MODULE_DIRECTORY")
try:
    import gafro
except ImportError as error:  # pragma: no cover - the failure this guards against
    raise ImportError(f"the gafro module cannot be imported (expected in {expected or 'PYTHONPATH'}): {error}") from error

if expected and os.path.realpath(os.path.dirname(gafro.__file__)) != os.path.realpath(expected):
    raise ImportError(f"imported gafro from {os.path.dirname(gafro.__file__)}, expected the build's module in {expected}")


@pytest.fixture(scope="session")
def panda():
    return gafro.FrankaEmikaRobot()


@pytest.fixture(scope="session")
def ur5():
    return gafro.UR5()


@pytest.fixture
def rng():
    return np.random.default_rng(7)
