"""The dynamics' derivatives and the optimal control from Python, on the Panda: the analytic derivatives of inverse
and forward dynamics against numpy central differences of computeJointTorques and computeJointAccelerations,
computeMinverse against the mass matrix, box-FDDP reaching point targets near "ready" within the limits (checked with
the numpy DH chain), model predictive control, and the errors of wrong arguments."""

import numpy as np
import pytest

import gafro
import reference

TOOL_OFFSET = np.array([0.0, 0.0, 0.05])


def central_differences(f, x, h=1e-6):
    """d f / dx at x, one column per entry of x."""
    return np.stack([(f(x + h * e) - f(x - h * e)) / (2.0 * h) for e in np.eye(len(x))], axis=1)


def assert_matches_differences(analytic, numeric):
    """Agreement to 1e-6 relative to the entries and to the largest entry (the differences' rounding)."""
    np.testing.assert_allclose(analytic, numeric, rtol=1e-6, atol=1e-6 * max(1.0, np.abs(numeric).max()))


def random_state(panda, rng, seed):
    q = panda.getRandomConfiguration(seed)
    return q, rng.uniform(-1.0, 1.0, 7), rng.uniform(-1.0, 1.0, 7)


def rest_at_ready(panda):
    return np.concatenate([panda.getNamedConfiguration("ready"), np.zeros(7)])


def effort_limits(panda):
    return np.array([panda.getJoint(name).getLimits().effort for name in panda.getJointNames()])


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_torque_derivatives_match_central_differences(panda, rng, seed):
    q, dq, ddq = random_state(panda, rng, seed)
    tau, dtau_dq, dtau_dv = panda.computeJointTorquesDerivatives(q, dq, ddq)
    assert tau.shape == (7,) and dtau_dq.shape == dtau_dv.shape == (7, 7)
    np.testing.assert_allclose(tau, panda.computeJointTorques(q, dq, ddq), atol=1e-10)
    assert_matches_differences(dtau_dq, central_differences(lambda x: panda.computeJointTorques(x, dq, ddq), q))
    assert_matches_differences(dtau_dv, central_differences(lambda v: panda.computeJointTorques(q, v, ddq), dq))
    # The System's (run-time size) are the same.
    for mine, theirs in zip((tau, dtau_dq, dtau_dv), panda.getSystem().computeJointTorquesDerivatives(q, dq, ddq)):
        np.testing.assert_allclose(mine, theirs, atol=1e-9)


@pytest.mark.parametrize("seed", [4, 5, 6])
def test_acceleration_derivatives_match_central_differences(panda, rng, seed):
    q, dq, ddq = random_state(panda, rng, seed)
    tau = panda.computeJointTorques(q, dq, ddq)
    a, da_dq, da_dv, da_dtau = panda.computeJointAccelerationsDerivatives(q, dq, tau)
    assert a.shape == (7,) and da_dq.shape == da_dv.shape == da_dtau.shape == (7, 7)
    np.testing.assert_allclose(a, panda.computeJointAccelerations(q, dq, tau), atol=1e-10)
    assert_matches_differences(da_dq, central_differences(lambda x: panda.computeJointAccelerations(x, dq, tau), q))
    assert_matches_differences(da_dv, central_differences(lambda v: panda.computeJointAccelerations(q, v, tau), dq))
    assert_matches_differences(da_dtau, central_differences(lambda t: panda.computeJointAccelerations(q, dq, t), tau))
    np.testing.assert_allclose(da_dtau, panda.computeMinverse(q), atol=1e-9 * np.abs(da_dtau).max())
    for mine, theirs in zip((a, da_dq, da_dv, da_dtau), panda.getSystem().computeJointAccelerationsDerivatives(q, dq, tau)):
        np.testing.assert_allclose(mine, theirs, atol=1e-8 * max(1.0, np.abs(mine).max()))


def test_minverse_inverts_the_mass_matrix(panda):
    for seed in range(7, 12):
        q = panda.getRandomConfiguration(seed)
        M = panda.getMassMatrix(q)
        Minv = panda.computeMinverse(q)
        np.testing.assert_allclose(Minv @ M, np.eye(7), atol=1e-10)
        np.testing.assert_allclose(panda.getSystem().computeMinverse(q) @ M, np.eye(7), atol=1e-10)


def test_derivatives_with_an_end_effector_wrench(panda, rng):
    q, dq, ddq = random_state(panda, rng, 13)
    wrench = gafro.Wrench([0.5, -1.0, 2.0], [3.0, -2.0, 1.0])
    tau, dtau_dq, _ = panda.computeJointTorquesDerivatives(q, dq, ddq, end_effector_wrench=wrench)
    np.testing.assert_allclose(tau, panda.computeJointTorques(q, dq, ddq, end_effector_wrench=wrench), atol=1e-10)
    differences = central_differences(lambda x: panda.computeJointTorques(x, dq, ddq, end_effector_wrench=wrench), q)
    assert_matches_differences(dtau_dq, differences)
    named = panda.computeJointTorquesDerivatives(q, dq, ddq, wrenches={"panda_hand_tcp": wrench})
    np.testing.assert_allclose(named[1], dtau_dq, atol=1e-9)


def tool_point_at(q):
    T = reference.panda_dh_pose(q)
    return T[:3, :3] @ TOOL_OFFSET + T[:3, 3]


@pytest.mark.parametrize("seed", [21, 22, 23])
def test_box_fddp_reaches_a_point_near_ready(panda, seed):
    rng = np.random.default_rng(seed)
    lower, upper = panda.getJointLimitsMin(), panda.getJointLimitsMax()
    ready = panda.getNamedConfiguration("ready")
    goal = tool_point_at(np.clip(ready + rng.uniform(-0.3, 0.3, 7), lower + 0.1, upper - 0.1))
    task = gafro.SingleManipulatorTarget(panda, gafro.Point(TOOL_OFFSET), gafro.Point(goal))
    x0 = rest_at_ready(panda)
    result = gafro.solveOptimalControl(panda, task, x0)
    assert result.status != "invalid input" and result.iterations <= 50
    assert result.xs.shape == (101, 14) and result.us.shape == (100, 7)
    assert len(result.costs) == result.iterations + 1 and np.isfinite(result.cost)
    np.testing.assert_allclose(result.xs[0], x0, atol=1e-15)
    assert result.residual <= 1e-4
    assert np.linalg.norm(tool_point_at(result.xs[-1, :7]) - goal) <= 1e-4 + 1e-9
    assert np.all(np.abs(result.us) <= effort_limits(panda))
    assert np.all(result.xs[:, :7] >= lower) and np.all(result.xs[:, :7] <= upper)
    assert set(result.timings) == {"calc", "calc_diff", "backward_pass", "forward_pass"}
    assert all(seconds >= 0.0 for seconds in result.timings.values())
    assert repr(result).startswith("OptimalControlResult(status ")
    # x0 = None is rest at "ready".
    np.testing.assert_array_equal(gafro.solveOptimalControl(panda, task).xs, result.xs)


def test_the_weights_and_the_options(panda):
    weights = gafro.ShootingCostWeights(terminal_task=1e5)
    assert weights.terminal_task == 1e5 and weights.control == 1e-4 and weights.joint_limit_margin == 0.05
    assert repr(weights).startswith("ShootingCostWeights(control=0.0001, ")
    task = gafro.SingleManipulatorTarget(panda, gafro.Point(TOOL_OFFSET), gafro.Sphere(gafro.Point(0.4, 0.2, 0.5), 0.05))
    short = gafro.solveOptimalControl(panda, task, nodes=20, dt=0.02, weights=weights, max_iterations=3)
    assert short.xs.shape == (21, 14) and short.us.shape == (20, 7) and short.iterations <= 3


def test_model_predictive_control_steps(panda):
    tool = gafro.Point(TOOL_OFFSET)
    task = gafro.SingleManipulatorTarget(panda, tool, gafro.Sphere(gafro.Point(0.4, 0.2, 0.5), 0.05))
    x0 = rest_at_ready(panda)
    mpc = gafro.ModelPredictiveControl(panda, task, x0, nodes=30)
    tau = mpc.step(x0, task)
    assert tau.shape == (7,) and np.all(np.isfinite(tau)) and np.all(np.abs(tau) <= effort_limits(panda))
    assert mpc.ticks() == 1 and mpc.getLastResult().status != "invalid input"
    assert mpc.getLastResult().xs.shape == (31, 14)
    moved = gafro.SingleManipulatorTarget(panda, tool, gafro.Sphere(gafro.Point(0.4, 0.25, 0.5), 0.05))
    assert np.all(np.isfinite(mpc.step(x0, moved))) and mpc.ticks() == 2
    assert repr(mpc) == "ModelPredictiveControl(Point onto Sphere, 2 ticks)"
    mpc.reset()
    assert mpc.ticks() == 0


@pytest.mark.parametrize(
    "call,message",
    [
        (lambda p, q: p.computeJointTorquesDerivatives(q, q, np.zeros(6)), r"^ddq: expected shape \(7,\), got shape \(6,\)$"),
        (lambda p, q: p.computeJointAccelerationsDerivatives(q, np.zeros(8), q), r"^dq: expected shape \(7,\)"),
        (lambda p, q: p.computeJointAccelerationsDerivatives(q, q, np.zeros((7, 1))), r"^tau: expected shape \(7,\)"),
        (lambda p, q: p.computeMinverse(np.zeros(2)), r"^q: expected shape \(7,\)"),
        (lambda p, q: p.getSystem().computeJointTorquesDerivatives(np.zeros(3), q, q), r"^q: expected shape \(7,\)"),
        (lambda p, q: p.getSystem().computeJointAccelerationsDerivatives(q, q, np.zeros(5)), r"^tau: expected shape \(7,\)"),
        (lambda p, q: p.getSystem().computeMinverse(np.zeros(8)), r"^q: expected shape \(7,\)"),
        (lambda p, q: gafro.solveOptimalControl(p, point_task(p), np.zeros(7)), r"^x0: expected shape \(14,\), got shape \(7,\)$"),
        (lambda p, q: gafro.ModelPredictiveControl(p, point_task(p), np.zeros(15)), r"^x0: expected shape \(14,\)"),
        (lambda p, q: gafro.ModelPredictiveControl(p, point_task(p)).step(q, point_task(p)), r"^x: expected shape \(14,\)"),
    ],
)
def test_wrong_shapes_name_the_argument(panda, call, message):
    with pytest.raises(ValueError, match=message):
        call(panda, panda.getRandomConfiguration(1))


def point_task(panda):
    return gafro.SingleManipulatorTarget(panda, gafro.Point(TOOL_OFFSET), gafro.Point(0.4, 0.2, 0.5))


def test_wrong_arguments_raise(panda, ur5):
    task = point_task(panda)
    with pytest.raises(ValueError, match="FrankaEmikaRobot"):
        gafro.solveOptimalControl(ur5, gafro.SingleManipulatorTarget(ur5, gafro.Point(), gafro.Point(0.3, 0.2, 0.4)))
    with pytest.raises(ValueError, match="FrankaEmikaRobot"):
        gafro.ModelPredictiveControl(gafro.Manipulator(panda.getSystem(), panda.getEEJoint()), task)
    with pytest.raises(ValueError, match="made for another manipulator"):
        gafro.solveOptimalControl(gafro.FrankaEmikaRobot(), task)
    with pytest.raises(ValueError, match="nodes must be at least 1"):
        gafro.solveOptimalControl(panda, task, nodes=0)
    with pytest.raises(ValueError, match=r"^max_iterations: expected a count >= 0"):
        gafro.solveOptimalControl(panda, task, max_iterations=-1)
    with pytest.raises(ValueError, match=r"^ShootingCostWeights: no weight 'reach'"):
        gafro.ShootingCostWeights(reach=1.0)
    with pytest.raises(TypeError, match=r"^target: expected a SingleManipulatorTarget"):
        gafro.solveOptimalControl(panda, gafro.Point(0.4, 0.2, 0.5))
    with pytest.raises(TypeError, match=r"^weights: expected ShootingCostWeights or None"):
        gafro.solveOptimalControl(panda, task, weights={"control": 1.0})
    mpc = gafro.ModelPredictiveControl(panda, task, nodes=10)
    sphere = gafro.SingleManipulatorTarget(panda, gafro.Point(TOOL_OFFSET), gafro.Sphere(gafro.Point(0.4, 0.2, 0.5), 0.05))
    with pytest.raises(ValueError, match=r"made for a task of a Point onto Point, got Point onto Sphere"):
        mpc.step(rest_at_ready(panda), sphere)
    with pytest.raises(ValueError, match="end_effector_wrench or wrenches, not both"):
        q = panda.getRandomConfiguration(1)
        panda.computeJointTorquesDerivatives(q, q, q, end_effector_wrench=gafro.Wrench([0, 0, 0], [0, 0, 1.0]), wrenches={})
