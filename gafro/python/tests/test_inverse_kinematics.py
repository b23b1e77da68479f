"""Inverse kinematics from Python: pose targets and every primitive target pair of SingleManipulatorTarget on the
Panda, each solution checked with the numpy DH chain; the statuses; batches of pose problems."""

import numpy as np
import pytest

import gafro
import reference

Status = gafro.InverseKinematicsStatus


def tool_pose(q, offset=np.zeros(3)):
    """The DH pose of the TCP, and where it puts a point of the end-effector frame."""
    T = reference.panda_dh_pose(q)
    return T, T[:3, :3] @ offset + T[:3, 3]


def test_pose_target(panda):
    target_q = panda.getRandomConfiguration(21)
    target = panda.getEEMotor(target_q)
    result = gafro.solveInverseKinematics(panda, target, panda.getRandomConfiguration(22))
    assert result.converged() and result.status == Status.converged
    assert result.residual <= gafro.InverseKinematicsOptions().tolerance and result.iterations > 0
    assert result.q.shape == (7,)
    assert np.all(result.q >= panda.getJointLimitsMin()) and np.all(result.q <= panda.getJointLimitsMax())
    np.testing.assert_allclose(reference.panda_dh_pose(result.q), target.toTransformationMatrix(), atol=1e-8)
    # The target as a homogeneous matrix, and options by keyword.
    options = gafro.InverseKinematicsOptions(tolerance=1e-12, max_iterations=200)
    assert options.tolerance == 1e-12 and options.max_iterations == 200 and options.restarts == 50
    again = gafro.solveInverseKinematics(panda, reference.panda_dh_pose(target_q), panda.getRandomConfiguration(22), options)
    assert again.converged() and again.residual <= 1e-12
    assert repr(result).startswith("InverseKinematicsResult(status converged, iterations ")
    assert gafro.toString(Status.stalled) == "stalled"


def test_statuses_of_failures(panda):
    outside = panda.getJointLimitsMax() + 0.5
    invalid = gafro.solveInverseKinematics(panda, gafro.Motor(), outside)
    assert invalid.status == Status.invalid_input and invalid.residual == np.inf and not invalid.converged()
    far = gafro.Motor(gafro.Translator([3.0, 0.0, 0.0]))  # out of reach
    unreachable = gafro.solveInverseKinematics(panda, far, panda.getRandomConfiguration(1), gafro.InverseKinematicsOptions(restarts=2))
    assert unreachable.status == Status.stalled
    assert unreachable.residual > 1.0
    # A margin keeps the solution inside the limits by that much.
    margin = gafro.InverseKinematicsOptions(joint_limit_margin=0.2)
    target = panda.getEEMotor(np.clip(panda.getRandomConfiguration(3), panda.getJointLimitsMin() + 0.2, panda.getJointLimitsMax() - 0.2))
    kept = gafro.solveInverseKinematics(panda, target, panda.getJointLimitsMax(), margin)
    assert np.all(kept.q >= panda.getJointLimitsMin() + 0.2 - 1e-12) and np.all(kept.q <= panda.getJointLimitsMax() - 0.2 + 1e-12)
    zero = gafro.Motor.fromVector(np.zeros(8))  # no motion: a zero rotor part
    assert gafro.solveInverseKinematics(panda, zero, panda.getRandomConfiguration(1)).status == Status.invalid_input


def primitive_cases(panda):
    """The tool and target pairs, with targets the Panda reaches (placed from a configuration, as the tutorials do),
    and a check of each solution with the DH chain."""
    q_goal = panda.getRandomConfiguration(31)
    T, _ = tool_pose(q_goal)
    offset = np.array([0.0, 0.0, 0.05])
    x = T[:3, :3] @ offset + T[:3, 3]  # where the tool point is at q_goal
    z = T[:3, 2]  # the tool's z axis at q_goal
    u = np.cross(z, [1.0, 0.0, 0.0])
    u /= np.linalg.norm(u)
    tool_point = gafro.Point(offset)
    tool_line = gafro.Line(gafro.Point(0, 0, 0), gafro.Point(0, 0, 0.1))
    tool_plane = gafro.Plane.fromNormalAndDistance([0, 0, 1], 0.0)

    def point_check(f):
        return lambda q: f(tool_pose(q, offset)[1])

    def axis(q):
        Tq = reference.panda_dh_pose(q)
        return Tq[:3, 3], Tq[:3, 2]

    # A circle of radius 0.1 through x, in the plane normal to z (u is normal to z).
    circle_center, circle_normal = x - 0.1 * u, z
    circle = gafro.Circle.fromCenterNormalAndSquaredRadius(circle_center, circle_normal, 0.01)
    return [
        ("point/point", tool_point, gafro.Point(x), point_check(lambda p: np.linalg.norm(p - x))),
        ("point/line", tool_point, gafro.Line.fromPointAndDirection(x + 0.2 * u, u), point_check(lambda p: np.linalg.norm(np.cross(p - x, u)))),
        ("point/plane", tool_point, gafro.Plane.fromNormalAndDistance(u, float(u @ x)), point_check(lambda p: abs(u @ p - u @ x))),
        (
            "point/sphere",
            tool_point,
            gafro.Sphere(gafro.Point(x + 0.1 * u), 0.1),
            point_check(lambda p: abs(np.linalg.norm(p - (x + 0.1 * u)) - 0.1)),
        ),
        (
            "point/circle",
            tool_point,
            circle,
            point_check(
                lambda p: abs(circle_normal @ (p - circle_center))
                + abs(np.linalg.norm((p - circle_center) - circle_normal * (circle_normal @ (p - circle_center))) - 0.1)
            ),
        ),
        (
            "point/point pair",
            tool_point,
            gafro.PointPair(gafro.Point(x), gafro.Point(x + 0.3 * u)),
            point_check(lambda p: min(np.linalg.norm(p - x), np.linalg.norm(p - x - 0.3 * u))),
        ),
        ("line/point", tool_line, gafro.Point(x), lambda q: np.linalg.norm(np.cross(x - axis(q)[0], axis(q)[1]))),
        (
            "line/line",
            tool_line,
            gafro.Line.fromPointAndDirection(T[:3, 3], z),
            lambda q: np.linalg.norm(axis(q)[1] - z) + np.linalg.norm(np.cross(axis(q)[0] - T[:3, 3], z)),
        ),
        (
            "plane/plane",
            tool_plane,
            gafro.Plane.fromNormalAndDistance(z, float(z @ T[:3, 3])),
            lambda q: np.linalg.norm(axis(q)[1] - z) + abs(z @ axis(q)[0] - z @ T[:3, 3]),
        ),
        (
            "line/plane",
            tool_line,
            gafro.Plane.fromNormalAndDistance(u, float(u @ T[:3, 3])),
            lambda q: abs(u @ axis(q)[1]) + abs(u @ axis(q)[0] - u @ T[:3, 3]),
        ),
    ]


def test_every_primitive_pair_reaches_its_target(panda):
    q0 = panda.getRandomConfiguration(32)
    for name, tool, target, check in primitive_cases(panda):
        cost = gafro.SingleManipulatorTarget(panda, tool, target)
        result = gafro.solveInverseKinematics(panda, cost, q0)
        assert result.converged(), (name, result)
        assert check(result.q) < 1e-8, name
        assert np.linalg.norm(cost.getError(result.q)) == pytest.approx(result.residual, abs=1e-12), name
        assert cost.getValue(result.q) == pytest.approx(0.5 * result.residual**2, abs=1e-20)
        assert type(cost.getTool()) is type(tool) and type(cost.getTarget()) is type(target)
        assert cost.getError(q0).shape == (cost.residual_size,)


def test_primitive_jacobians_are_the_derivatives_of_the_residuals(panda):
    q = panda.getRandomConfiguration(33)
    h = 1e-6
    for name, tool, target, _ in primitive_cases(panda):
        cost = gafro.SingleManipulatorTarget(panda, tool, target)
        J = cost.getJacobian(q)
        assert J.shape == (cost.residual_size, 7)
        differences = np.stack([(cost.getError(q + h * e) - cost.getError(q - h * e)) / (2 * h) for e in np.eye(7)], axis=1)
        np.testing.assert_allclose(J, differences, atol=1e-6, err_msg=name)
    assert repr(gafro.SingleManipulatorTarget(panda, gafro.Point(), gafro.Sphere(gafro.Point(), 1.0))) == "SingleManipulatorTarget(Point onto Sphere)"


def test_batches_of_pose_problems_agree_with_single_solves(panda):
    Q = panda.getRandomConfigurations(12, 41)
    targets = panda.getEEMotorBatch(Q)
    starts = panda.getRandomConfigurations(12, 42)
    batch = gafro.solveInverseKinematicsBatch(panda, targets, starts)
    assert len(batch) == 12 and batch.q.shape == (12, 7)
    assert batch.converged().all()
    for k in range(12):
        single = gafro.solveInverseKinematics(panda, targets[k], starts[k])
        np.testing.assert_array_equal(batch.q[k], single.q)
        assert batch.status[k] == int(single.status) and batch.iterations[k] == single.iterations
        assert batch.residual[k] == single.residual and batch.restarts[k] == single.restarts
    np.testing.assert_allclose(panda.getEEMotorBatch(batch.q), targets, atol=1e-8)
    # One start for all, and targets as a list of motors.
    shared = gafro.solveInverseKinematicsBatch(panda, [gafro.Motor(t) for t in targets[:3]], starts[0])
    assert shared.converged().all()
    assert int(Status.converged) == 0
