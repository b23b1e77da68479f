"""gafro: conformal geometric algebra for robotics.

The C++ library's classes and functions under their C++ names (Point, Motor, System, Manipulator,
FrankaEmikaRobot, solveInverseKinematics, ...), for double, with numpy arrays in and out. C++ exceptions
arrive with their message: ValueError for invalid arguments (RobotSystemError, C++'s gafro::SystemError, is one),
RuntimeError otherwise (RobotFileError is one). No name of the package shadows a Python builtin.
"""

import os as _os

from . import _gafro
from ._gafro import *  # noqa: F401,F403
from ._gafro import RobotFileError  # noqa: F401

__all__ = [name for name in dir(_gafro) if not name.startswith("_")]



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
