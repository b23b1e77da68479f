"""Every error path arrives as a Python exception with C++'s message: ValueError for invalid arguments (wrong shapes
and dtypes naming the argument, degenerate primitives, non-rigid matrices, unknown names: RobotSystemError is a
ValueError), RuntimeError otherwise (RobotFileError for bad robot files); never a crash."""

import os

import numpy as np
import pytest

import gafro


@pytest.fixture(scope="module")
def q0(panda):
    return panda.getRandomConfiguration(1)


def test_exception_classes():
    assert issubclass(gafro.RobotSystemError, ValueError)
    assert issubclass(gafro.RobotFileError, RuntimeError)
    assert "SystemError" not in gafro.__all__  # a star import leaves Python's SystemError alone


# --------------------------------------------------------------------------------------------------------------------
# Shapes and dtypes


@pytest.mark.parametrize(
    "call,message",
    [
        (lambda p, q: p.getEEMotor(np.zeros(6)), r"^q: expected shape \(7,\), got shape \(6,\)$"),
        (lambda p, q: p.getEEMotor(np.zeros((7, 1))), r"^q: expected shape \(7,\), got shape \(7, 1\)$"),
        (lambda p, q: p.getEEMotorBatch(np.zeros((5, 6))), r"^Q: expected shape \(n, 7\), got shape \(5, 6\)$"),
        (lambda p, q: p.getEEMotorBatch(np.zeros(7)), r"^Q: expected shape \(n, 7\), got shape \(7,\)$"),
        (lambda p, q: p.computeJointTorques(q, q, np.zeros(3)), r"^ddq: expected shape \(7,\)"),
        (lambda p, q: p.computeJointTorques(q, q, q, gravity=[0, 0]), r"^gravity: expected shape \(3,\), got shape \(2,\)$"),
        (lambda p, q: p.computeJointTorquesBatch(np.zeros((5, 7)), np.zeros((4, 7)), np.zeros((5, 7))), r"^DQ: expected 5 rows, as Q has, got 4$"),
        (lambda p, q: p.computeJointAccelerationsBatch(np.zeros((5, 7)), np.zeros((5, 7)), np.zeros((5, 6))), r"^TAU: expected shape \(n, 7\)"),
        (lambda p, q: p.getMassMatrixBatch(np.zeros((2, 3, 7))), r"^Q: expected shape \(n, 7\), got shape \(2, 3, 7\)$"),
        (lambda p, q: p.getJacobian(np.zeros(8), gafro.ReferenceFrame.world), r"^q: expected shape \(7,\)"),
        (lambda p, q: p.getSystem().computeJointTorques(q, q, np.zeros(2)), r"^ddq: expected shape \(7,\)"),
        (lambda p, q: p.getSystem().computeLinkMotor("panda_link1", np.zeros(2)), r"^q: expected shape \(7,\)"),
        (lambda p, q: gafro.Point([1, 2]), r"^position: expected shape \(3,\), got shape \(2,\)$"),
        (lambda p, q: gafro.Motor(np.eye(3)), r"^matrix: expected shape \(4, 4\), got shape \(3, 3\)$"),
        (lambda p, q: gafro.Motor.exp(np.zeros(5)), r"^generator: expected shape \(6,\)"),
        (lambda p, q: gafro.Rotor.fromAxisAngle([0, 0, 1, 0], 1.0), r"^axis: expected shape \(3,\)"),
        (lambda p, q: gafro.Multivector(np.zeros(31)), r"^coefficients: expected shape \(32,\)"),
        (lambda p, q: gafro.Point.fromVector(np.zeros(3)), r"^coefficients: expected shape \(5,\)"),
        (lambda p, q: gafro.Inertia(1.0, [0, 0, 0], np.eye(2)), r"^tensor: expected shape \(3, 3\)"),
        (lambda p, q: gafro.solveInverseKinematics(p, gafro.Motor(), np.zeros(6)), r"^q0: expected shape \(7,\)"),
        (lambda p, q: gafro.solveInverseKinematicsBatch(p, np.zeros((3, 4, 4)), np.zeros((2, 7))), r"^q0: expected shape \(3, 7\)"),
        (lambda p, q: gafro.solveInverseKinematicsBatch(p, np.zeros((3, 4)), q), r"^targets: expected shape \(n, 4, 4\)"),
        (lambda p, q: gafro.ScrewLayout.angular(np.zeros((5, 2))), r"^screws: expected shape \(6, n\)"),
    ],
)
def test_wrong_shapes_name_the_argument(panda, q0, call, message):
    with pytest.raises(ValueError, match=message):
        call(panda, q0)


@pytest.mark.parametrize(
    "value,description",
    [
        (np.array(["a"] * 7), r"an array of shape \(7,\) and dtype <U1"),
        ("abcdefg", "a str"),
        (None, "a NoneType"),
        (np.zeros(7, complex), r"an array of shape \(7,\) and dtype complex128"),
        ([1, 2, "x", 4, 5, 6, 7], "a list"),
        (gafro.Point(), "a gafro._gafro.Point"),
        ({"q": 1}, "a dict"),
    ],
)
def test_wrong_dtypes_name_the_argument(panda, value, description):
    with pytest.raises(ValueError, match=r"^q: expected an array of numbers, got " + description):
        panda.getEEMotor(value)


def test_numbers_of_any_numeric_dtype_are_accepted(panda, q0):
    expected = panda.getEEMotor(q0).vector()
    for value in [list(q0), tuple(q0), np.asfortranarray(q0), q0[::1]]:
        np.testing.assert_array_equal(panda.getEEMotor(value).vector(), expected)
    np.testing.assert_array_equal(panda.getEEMotor(np.zeros(7, np.int32)).vector(), panda.getEEMotor(np.zeros(7)).vector())
    strided = np.zeros((7, 2))
    strided[:, 0] = q0
    np.testing.assert_array_equal(panda.getEEMotor(strided[:, 0]).vector(), expected)
    assert gafro.Point(np.int64(1), 2, np.float32(3.0)).getEuclideanPoint().tolist() == [1, 2, 3]


def test_scalar_arguments_name_the_argument():
    with pytest.raises(ValueError, match=r"^angle: expected a number, got a str$"):
        gafro.Rotor.fromAxisAngle([0, 0, 1], "x")
    with pytest.raises(ValueError, match=r"^radius: expected a number, got a list$"):
        gafro.Sphere(gafro.Point(), [1.0])
    with pytest.raises(ValueError, match=r"^y: expected a number"):
        gafro.Point(1, None, 3)
    with pytest.raises(ValueError, match=r"^value: expected a number"):
        gafro.Point().set("e1", "one")


def test_wrong_object_types_are_type_errors(panda):
    with pytest.raises(TypeError):
        gafro.Point() * "a"
    with pytest.raises(TypeError):
        gafro.Motor() ^ [1, 2]
    with pytest.raises(TypeError, match=r"^tool: expected a Point, Line or Plane"):
        gafro.SingleManipulatorTarget(panda, gafro.Sphere(), gafro.Point())
    with pytest.raises(TypeError, match=r"^target: expected a Point, Line, PointPair, Circle, Plane or Sphere"):
        gafro.SingleManipulatorTarget(panda, gafro.Point(), gafro.Motor())
    with pytest.raises(TypeError, match=r"^system: expected a System or a Manipulator"):
        gafro.Manipulator("panda", "joint")
    with pytest.raises(TypeError, match=r"^end_effector_wrench: expected a Wrench or None"):
        panda.computeJointTorques(np.zeros(7), np.zeros(7), np.zeros(7), end_effector_wrench=[0] * 6)
    with pytest.raises(TypeError, match=r"^path: expected a path"):
        gafro.loadSystem(3)
    with pytest.raises(TypeError, match=r"^apply: expected a multivector"):
        gafro.Rotor().apply(np.zeros(3))
    with pytest.raises(TypeError, match=r"^a: expected a multivector"):
        gafro.leftContraction(1.0, gafro.Point())


# --------------------------------------------------------------------------------------------------------------------
# The algebra


def test_blades_and_conversions():
    with pytest.raises(ValueError, match=r"^Point has no blade e12; its blades are e0, e1, e2, e3, ei$"):
        gafro.Point().get("e12")
    with pytest.raises(ValueError, match=r"^blade: 'e7' is no blade name"):
        gafro.Multivector().get("e7")
    with pytest.raises(ValueError, match=r"^blade: blade 40 is not in \[0, 31\]$"):
        gafro.Multivector()[40]
    with pytest.raises(ValueError, match=r"^Point: the multivector has the blades e12, which a Point does not store$"):
        gafro.Point(gafro.Multivector.blade("e12"))
    with pytest.raises(ValueError, match=r"^Motor: the multivector has the blades e0, e1, e2, e3, ei"):
        gafro.Motor(gafro.Point(1, 2, 3))
    with pytest.raises(ValueError, match=r"^grade: g = 7 is not a grade"):
        gafro.Point().grade(7)


def test_degenerate_primitives():
    p = gafro.Point(1, 2, 3)
    on_x = [gafro.Point(0, 0, 0), gafro.Point(1, 0, 0), gafro.Point(2, 0, 0)]
    with pytest.raises(ValueError, match=r"^Line::getDirection: the primitive is degenerate"):
        gafro.Line(p, p).getDirection()
    with pytest.raises(ValueError, match=r"^PointPair::getPoints: the primitive is degenerate"):
        gafro.PointPair(p, p).getPoints()
    with pytest.raises(ValueError, match=r"^Plane::getNormal: the primitive is degenerate"):
        gafro.Plane(*on_x).getNormal()
    with pytest.raises(ValueError, match=r"degenerate"):
        gafro.Circle(*on_x).getCenter()
    with pytest.raises(ValueError, match=r"degenerate"):
        gafro.Sphere(gafro.Point(0, 0, 0), gafro.Point(1, 0, 0), gafro.Point(0, 1, 0), gafro.Point(1, 1, 0)).getCenter()
    with pytest.raises(ValueError, match=r"^Point::getEuclideanPoint: the primitive is degenerate"):
        gafro.Point.fromVector([0, 1, 0, 0, 0]).getEuclideanPoint()
    with pytest.raises(ValueError, match="imaginary"):
        gafro.Sphere.fromCenterAndSquaredRadius([0, 0, 0], -1.0).getRadius()
    with pytest.raises(ValueError, match="imaginary"):
        gafro.Circle.fromCenterNormalAndSquaredRadius([0, 0, 0], [0, 0, 1], -1.0).getRadius()
    with pytest.raises(ValueError, match=r"^Multivector::inverse: X ~X = 0, so 1 e0 \+ 1 e1 \+ 2 e2 \+ 3 e3 \+ 7 ei has no inverse"):
        p.inverse()
    with pytest.raises(ValueError, match=r"^Multivector::normalized: \|<X ~X>_0\| is zero"):
        p.normalized()
    with pytest.raises(ValueError, match=r"^Multivector::inverse: the zero multivector has no inverse$"):
        gafro.Multivector().inverse()
    with pytest.raises(ValueError, match=r"^Line::fromPointAndDirection: the primitive is degenerate"):
        gafro.Line.fromPointAndDirection([0, 0, 0], [0, 0, 0])
    with pytest.raises(ValueError, match=r"^project\(Point, Sphere\): the primitive is degenerate"):
        gafro.project(gafro.Point(), gafro.Sphere(gafro.Point(), 1.0))


def test_versors_that_are_no_motion():
    zero = gafro.Motor.fromVector(np.zeros(8))
    with pytest.raises(ValueError, match=r"^Motor::log: the rotor part"):
        zero.log()
    with pytest.raises(ValueError, match=r"^Motor::projected"):
        zero.projected()
    with pytest.raises(ValueError, match=r"^Dilator: the scale factor must be positive, got -1"):
        gafro.Dilator(-1.0)


@pytest.mark.parametrize(
    "matrix",
    [
        2 * np.eye(4),  # a scaling
        np.diag([1.0, 1.0, -1.0, 1.0]),  # a reflection
        np.vstack([np.eye(4)[:3], [0.0, 0.0, 1.0, 1.0]]),  # a projective last row
        np.eye(4) + 0.1 * np.ones((4, 4)) * np.array([1, 1, 1, 0]),  # not orthonormal
    ],
)
def test_non_rigid_matrices(panda, matrix):
    with pytest.raises(ValueError, match=r"^Motor\(Matrix4\): not a rigid transformation"):
        gafro.Motor(matrix)
    with pytest.raises(ValueError, match=r"^Motor\(Matrix4\): not a rigid transformation"):
        gafro.solveInverseKinematics(panda, matrix, panda.getRandomConfiguration(1))
    with pytest.raises(ValueError, match=r"^targets\[1\]: Motor\(Matrix4\): not a rigid transformation"):
        gafro.solveInverseKinematicsBatch(panda, np.stack([np.eye(4), matrix]), panda.getRandomConfiguration(1))


# --------------------------------------------------------------------------------------------------------------------
# Robots


def test_unknown_names(panda, q0):
    with pytest.raises(gafro.RobotSystemError, match=r"no joint 'panda_hand_tcp_joit'; nearest: panda_hand_tcp_joint"):
        gafro.FrankaEmikaRobot("panda_hand_tcp_joit")
    with pytest.raises(gafro.RobotSystemError, match=r"^System::getLink: no link 'nolink'"):
        panda.computeLinkMotor("nolink", q0)
    with pytest.raises(gafro.RobotSystemError, match=r"^System::getJoint: no joint 'x'"):
        panda.getJoint("x")
    with pytest.raises(gafro.RobotSystemError, match=r"no chain 'arm'"):
        panda.getKinematicChain("arm")
    with pytest.raises(gafro.RobotSystemError, match=r"no joint 'tool'"):
        gafro.Manipulator(panda, "tool")
    with pytest.raises(ValueError, match=r"^Manipulator::getJointMotor: joint index 7 is not in \[0, 7\)$"):
        panda.getJointMotor(7, q0)
    with pytest.raises(ValueError, match=r"^n: expected a count >= 0"):
        panda.getRandomConfigurations(-1, 0)


def chain(dof, extra_branch=False):
    system = gafro.System("chain")
    system.addLink(gafro.Link("l0"))
    for i in range(dof):
        system.addLink(gafro.Link(f"l{i + 1}"))
        joint = gafro.RevoluteJoint(f"j{i + 1}")
        joint.setParentLink(f"l{i}")
        joint.setChildLink(f"l{i + 1}")
        joint.setAxis([0, 0, 1])
        system.addJoint(joint)
    if extra_branch:
        system.addLink(gafro.Link("side"))
        side = gafro.PrismaticJoint("side_joint")
        side.setParentLink("l0")
        side.setChildLink("side")
        side.setAxis([1, 0, 0])
        system.addJoint(side)
    return system


def test_manipulators_of_any_size_and_what_is_no_chain():
    # A chain of any length: its size is decided at run time.
    long_chain = gafro.Manipulator(chain(9), "j9")
    assert long_chain.getDoF() == 9 and long_chain.getJacobian(np.zeros(9), gafro.ReferenceFrame.world).shape == (6, 9)
    fixed = chain(1)
    fixed.addLink(gafro.Link("tool"))
    tool = gafro.FixedJoint("tool_joint")
    tool.setParentLink("l0")
    tool.setChildLink("tool")
    fixed.addJoint(tool)
    with pytest.raises(ValueError, match=r"has 0 moving joints"):
        gafro.Manipulator(fixed, "tool_joint")
    with pytest.raises(ValueError, match=r"^Manipulator: joint 'side_joint' moves but is not on the chain to 'j2'$"):
        gafro.Manipulator(chain(2, extra_branch=True), "j2")
    # System handles any tree.
    tree = chain(2, extra_branch=True)
    tree.finalize()
    assert tree.getDoF() == 3


def test_invalid_systems():
    system = gafro.System("s")
    system.addLink(gafro.Link("a"))
    system.addLink(gafro.Link("b"))
    with pytest.raises(gafro.RobotSystemError, match=r"several root links \('a', 'b'\); a system is one tree"):
        system.finalize()
    with pytest.raises(gafro.RobotSystemError, match=r"call finalize\(\) on system 's' first"):
        system.getDoF()
    with pytest.raises(gafro.RobotSystemError, match=r"a link named 'a' exists already"):
        system.addLink(gafro.Link("a"))
    bad = gafro.Link("heavy")
    bad.setInertia(gafro.Inertia(-1.0, [0, 0, 0], np.eye(3)))
    broken = gafro.System("broken")
    broken.addLink(bad)
    with pytest.raises(gafro.RobotSystemError, match="heavy"):
        broken.finalize()
    with pytest.raises(ValueError, match=r"^body: mass must be a finite number >= 0, got -1"):
        gafro.Inertia(-1.0, [0, 0, 0], np.eye(3)).validate("body")


def test_bad_robot_files(tmp_path):
    with pytest.raises(gafro.RobotFileError, match=r"^/nonexistent/robot.yaml: cannot open the robot file"):
        gafro.loadSystem("/nonexistent/robot.yaml")
    with pytest.raises(gafro.RobotFileError, match=r"^<string>:1: not valid YAML"):
        gafro.loadSystemFromString("links: [")
    with pytest.raises(gafro.RobotFileError, match=r"^robot.yaml:4: unknown key 'mas' in link 'a' \(valid keys: name, inertial, visual\)"):
        gafro.loadSystemFromString("name: x\nlinks:\n  - name: a\n    mas: 1\n", "robot.yaml")
    path = tmp_path / "bad.yaml"
    path.write_text("name: x\nlinks: []\njoints: []\n")
    with pytest.raises(RuntimeError, match=str(path)):
        gafro.loadSystem(path)  # an os.PathLike
    if gafro.has_urdf:
        floating = '<robot name="r"><link name="a"/><joint name="j" type="floating"><parent link="a"/><child link="b"/></joint><link name="b"/></robot>'
        with pytest.raises(gafro.RobotFileError, match=r"^robot_description:1: joint 'j': floating joints are not supported"):
            gafro.loadSystemFromUrdfString(floating, "robot_description")
        with pytest.raises(gafro.RobotFileError, match=r"nonexistent.urdf"):
            gafro.loadSystemFromUrdf("/nonexistent.urdf")
    with pytest.raises(gafro.RobotFileError):
        gafro.saveSystem(gafro.FrankaEmikaRobot(), "/nonexistent/directory/robot.yaml")


def test_robot_directory_errors_name_the_variable(monkeypatch):
    monkeypatch.setenv("GAFRO_ROBOT_DIRECTORY", "/nonexistent")
    with pytest.raises(gafro.RobotFileError, match=r"^GAFRO_ROBOT_DIRECTORY is '/nonexistent'"):
        gafro.FrankaEmikaRobot()
    monkeypatch.delenv("GAFRO_ROBOT_DIRECTORY")
    assert os.path.isfile(os.path.join(gafro.robotDirectory(), "panda.yaml"))


# --------------------------------------------------------------------------------------------------------------------
# Inverse kinematics


def test_inverse_kinematics_arguments(panda, ur5, q0):
    with pytest.raises(ValueError, match=r"^SingleManipulatorTarget: a Plane tool has no cost towards a Point target; the pairs are Point/Point, "):
        gafro.SingleManipulatorTarget(panda, gafro.Plane(), gafro.Point())
    with pytest.raises(ValueError, match=r"^InverseKinematicsOptions: no option 'tolerence'; the options are max_iterations, tolerance"):
        gafro.InverseKinematicsOptions(tolerence=1e-12)
    with pytest.raises(TypeError):
        gafro.InverseKinematicsOptions(max_iterations="many")
    with pytest.raises(TypeError, match=r"^options: expected InverseKinematicsOptions or None"):
        gafro.solveInverseKinematics(panda, gafro.Motor(), q0, {"tolerance": 1})
    other = gafro.FrankaEmikaRobot()
    target = gafro.SingleManipulatorTarget(other, gafro.Point(), gafro.Point(0.5, 0, 0.5))
    with pytest.raises(ValueError, match=r"was made for another manipulator"):
        gafro.solveInverseKinematics(panda, target, q0)
    with pytest.raises(ValueError, match=r"^q: expected shape \(7,\)"):
        target.getError(np.zeros(6))
    with pytest.raises(ValueError, match=r"^target: expected shape \(4, 4\)"):
        gafro.solveInverseKinematics(panda, np.zeros(3), q0)
    with pytest.raises(ValueError, match=r"^q0: expected shape \(6,\)"):
        gafro.solveInverseKinematics(ur5, gafro.Motor(), q0)
