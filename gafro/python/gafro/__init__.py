"""gafro: conformal geometric algebra for robotics.

The C++ library's classes and functions under their C++ names (Point, Motor, System, Manipulator,
FrankaEmikaRobot, solveInverseKinematics, ...), for double, with numpy arrays in and out. C++ exceptions
arrive with their message: ValueError for invalid arguments (RobotSystemError, C++'s gafro::SystemError, is one),
RuntimeError otherwise (RobotFileError is one). No name of the package shadows a Python builtin.

Batches: a function that maps a batch of inputs, one per row of (n, ...) arrays, to a batch of results is named
after the single-sample function it repeats, with the suffix Batch: getEEMotorBatch(Q)[k] is
getEEMotor(Q[k]).toTransformationMatrix(), computeJointTorquesBatch(Q, DQ, DDQ)[k] is
computeJointTorques(Q[k], DQ[k], DDQ[k]), getMassMatrixBatch, getJacobianBatch, solveInverseKinematicsBatch, ...
Where a batch returns another form of the single result, the name says the form: getEEMotorCoefficientsBatch gives
the coefficients of the motors (getEEMotor(q).vector()). getRandomConfigurations(n, seed) is no batch: it draws n
configurations from one generator. The names before this rule (getEEMotors, getMassMatrices, ...) still work for
one release and warn (DeprecationWarning).
"""

import os as _os
import warnings as _warnings

from . import _gafro
from ._gafro import *  # noqa: F401,F403
from ._gafro import Manipulator, RobotFileError, System  # noqa: F401

__all__ = [name for name in dir(_gafro) if not name.startswith("_")]

# The batch functions' names before the naming rule, and the names that replace them: (class, old name, new name).
_DEPRECATED_BATCH_NAMES = (
    (Manipulator, "getEEMotors", "getEEMotorBatch"),
    (Manipulator, "getEEMotorCoefficients", "getEEMotorCoefficientsBatch"),
    (Manipulator, "getJacobians", "getJacobianBatch"),
    (Manipulator, "getEEGeometricJacobians", "getEEGeometricJacobianBatch"),
    (Manipulator, "getEEFrameJacobians", "getEEFrameJacobianBatch"),
    (Manipulator, "getEEAnalyticJacobians", "getEEAnalyticJacobianBatch"),
    (Manipulator, "getMassMatrices", "getMassMatrixBatch"),
    (System, "getMassMatrices", "getMassMatrixBatch"),
)


def _deprecated_alias(cls, old, new):
    """A method `old` of `cls` that warns (DeprecationWarning, at the caller's line) and calls `new`."""

    def alias(self, *args, **kwargs):
        _warnings.warn(
            f"{cls.__name__}.{old} is deprecated and will be removed in the next release: use {new} (a batch function is "
            "named after its single-sample function with the suffix Batch)",
            DeprecationWarning,
            stacklevel=2,
        )
        return getattr(self, new)(*args, **kwargs)

    alias.__name__ = old
    alias.__qualname__ = f"{cls.__name__}.{old}"
    alias.__doc__ = f"Deprecated: {new}, under the name it had before the batch naming rule; it warns and will be removed."
    return alias


for _cls, _old, _new in _DEPRECATED_BATCH_NAMES:
    setattr(_cls, _old, _deprecated_alias(_cls, _old, _new))
del _cls, _old, _new


def _reconstruct(cls, coefficients):
    """Unpickling and copying of the algebra types: the object of a class from its coefficients."""
    return cls.fromVector(coefficients)


try:
    from . import _installation
except ImportError:  # the build tree: the robot files are where the build found them
    _installation = None

if _installation is not None and not _os.environ.get("GAFRO_ROBOT_DIRECTORY"):
    # An installed module finds the robot files installed beside it, also after the source tree is gone.
    try:
        robotDirectory()  # noqa: F405
    except RobotFileError:
        _directory = _os.path.normpath(_os.path.join(_os.path.dirname(__file__), _installation.robot_directory))
        if _os.path.isfile(_os.path.join(_directory, "panda.yaml")):
            _os.environ["GAFRO_ROBOT_DIRECTORY"] = _directory
