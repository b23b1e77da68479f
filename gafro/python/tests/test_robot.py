"""Robots from Python: the Panda's kinematics against its Denavit-Hartenberg chain in numpy (the chain the C++ tests
check against Orocos KDL), Jacobians against finite differences, the dynamics against their identities and a
pendulum in closed form, batches against single calls, and systems built in code and from files."""

import os

import numpy as np
import pytest

import gafro
import reference

RF = gafro.ReferenceFrame


def test_panda_forward_kinematics_matches_the_dh_chain(panda):
    for seed in range(10):
        q = panda.getRandomConfiguration(seed)
        np.testing.assert_allclose(panda.getEEMotor(q).toTransformationMatrix(), reference.panda_dh_pose(q), atol=1e-9)
        for i, frame in enumerate(reference.panda_dh_frames(q)):
            np.testing.assert_allclose(panda.getJointMotor(i, q).toTransformationMatrix(), frame, atol=1e-9)
    assert panda.getDoF() == 7 and panda.getEEJoint() == "panda_hand_tcp_joint"
    assert panda.getJointNames() == [f"panda_joint{i}" for i in range(1, 8)]


def test_panda_jacobians_against_finite_differences_of_the_dh_chain(panda):
    q = panda.getRandomConfiguration(3)
    reference_jacobian = reference.world_aligned_jacobian(reference.panda_dh_pose, q)
    aligned = panda.getJacobian(q, RF.local_world_aligned)
    assert aligned.shape == (6, 7)
    np.testing.assert_allclose(gafro.ScrewLayout.toLinearAngular(aligned), reference_jacobian, atol=1e-7)
    # The three frames: world screws (w, v at the root origin), local (end-effector axes), world aligned.
    T = reference.panda_dh_pose(q)
    R, p = T[:3, :3], T[:3, 3]
    world, local = panda.getJacobian(q, RF.world), panda.getJacobian(q, RF.local)
    w, v0 = gafro.ScrewLayout.angular(world), gafro.ScrewLayout.linear(world)
    np.testing.assert_allclose(gafro.ScrewLayout.angular(aligned), w, atol=1e-12)
    np.testing.assert_allclose(gafro.ScrewLayout.linear(aligned), v0 + np.cross(w.T, p).T, atol=1e-12)
    np.testing.assert_allclose(gafro.ScrewLayout.angular(local), R.T @ w, atol=1e-12)
    np.testing.assert_allclose(gafro.ScrewLayout.linear(local), R.T @ (v0 + np.cross(w.T, p).T), atol=1e-12)
    np.testing.assert_array_equal(panda.getEEGeometricJacobian(q), world)
    np.testing.assert_array_equal(panda.getEEFrameJacobian(q), local)
    # The analytic Jacobian: derivatives of the eight motor coefficients.
    h = 1e-6
    differences = np.stack(
        [(panda.getEEMotor(q + h * e).vector() - panda.getEEMotor(q - h * e).vector()) / (2 * h) for e in np.eye(7)], axis=1
    )
    np.testing.assert_allclose(panda.getEEAnalyticJacobian(q), differences, atol=1e-7)


def test_panda_dynamics_identities(panda, rng):
    q = panda.getRandomConfiguration(5)
    dq, ddq = rng.uniform(-1, 1, 7), rng.uniform(-1, 1, 7)
    M = panda.getMassMatrix(q)
    np.testing.assert_allclose(M, M.T, atol=1e-12)
    assert np.all(np.linalg.eigvalsh(M) > 0)
    zero = np.zeros(7)
    gravity = panda.computeJointTorques(q, zero, zero)
    np.testing.assert_allclose(panda.computeJointTorques(q, zero, ddq) - gravity, M @ ddq, atol=1e-10)
    tau = panda.computeJointTorques(q, dq, ddq)
    np.testing.assert_allclose(panda.computeJointAccelerations(q, dq, tau), ddq, atol=1e-9)
    # Without gravity and at rest nothing is needed; gravity along -z by default.
    np.testing.assert_allclose(panda.computeJointTorques(q, zero, zero, gravity=[0, 0, 0]), zero, atol=1e-12)
    np.testing.assert_allclose(panda.computeJointTorques(q, zero, zero, gravity=[0, 0, -9.81]), gravity)
    # Gravity torques are the gradient of the potential energy of the links' centres of mass.
    system = panda.getSystem()
    links = system.getLinks()

    def potential(x):
        energy = 0.0
        for link, motor in zip(links, system.computeLinkMotors(x)):
            inertia = link.getInertia()
            if inertia.mass() > 0:
                c = motor.apply(gafro.Point(inertia.centerOfMass())).getEuclideanPoint()
                energy += inertia.mass() * 9.81 * c[2]
        return energy

    h = 1e-6
    gradient = np.array([(potential(q + h * e) - potential(q - h * e)) / (2 * h) for e in np.eye(7)])
    np.testing.assert_allclose(gravity, gradient, atol=1e-6)


def test_end_effector_wrench_enters_through_the_body_jacobian(panda):
    q = panda.getRandomConfiguration(8)
    zero = np.zeros(7)
    wrench = gafro.Wrench([0.1, -0.2, 0.3], [1.0, 2.0, -3.0])
    loaded = panda.computeJointTorques(q, zero, zero, end_effector_wrench=wrench)
    free = panda.computeJointTorques(q, zero, zero)
    np.testing.assert_allclose(loaded - free, -panda.getJacobian(q, RF.local).T @ wrench.vector(), atol=1e-10)
    named = panda.computeJointTorques(q, zero, zero, wrenches={"panda_hand_tcp": wrench})
    np.testing.assert_allclose(named, loaded, atol=1e-10)
    tau = panda.computeJointTorques(q, zero, np.ones(7), end_effector_wrench=wrench)
    np.testing.assert_allclose(panda.computeJointAccelerations(q, zero, tau, end_effector_wrench=wrench), np.ones(7), atol=1e-9)


def test_batches_agree_with_single_calls(panda, rng):
    Q = panda.getRandomConfigurations(20, 11)
    DQ, DDQ = rng.uniform(-1, 1, (20, 7)), rng.uniform(-1, 1, (20, 7))
    assert Q.shape == (20, 7)
    lower, upper = panda.getJointLimitsMin(), panda.getJointLimitsMax()
    assert np.all(Q >= lower) and np.all(Q <= upper)
    motors = panda.getEEMotorBatch(Q)
    coefficients = panda.getEEMotorCoefficientsBatch(Q)
    jacobians = {frame: panda.getJacobianBatch(Q, frame) for frame in (RF.world, RF.local, RF.local_world_aligned)}
    analytic = panda.getEEAnalyticJacobianBatch(Q)
    torques = panda.computeJointTorquesBatch(Q, DQ, DDQ)
    accelerations = panda.computeJointAccelerationsBatch(Q, DQ, torques)
    masses = panda.getMassMatrixBatch(Q)
    assert motors.shape == (20, 4, 4) and jacobians[RF.world].shape == (20, 6, 7) and masses.shape == (20, 7, 7)
    for k in range(20):
        q = Q[k]
        np.testing.assert_array_equal(motors[k], panda.getEEMotor(q).toTransformationMatrix())
        np.testing.assert_array_equal(coefficients[k], panda.getEEMotor(q).vector())
        for frame, batch in jacobians.items():
            np.testing.assert_array_equal(batch[k], panda.getJacobian(q, frame))
        np.testing.assert_array_equal(analytic[k], panda.getEEAnalyticJacobian(q))
        np.testing.assert_array_equal(torques[k], panda.computeJointTorques(q, DQ[k], DDQ[k]))
        np.testing.assert_array_equal(masses[k], panda.getMassMatrix(q))
    np.testing.assert_allclose(accelerations, DDQ, atol=1e-9)
    np.testing.assert_array_equal(panda.getEEGeometricJacobianBatch(Q), jacobians[RF.world])
    np.testing.assert_array_equal(panda.getEEFrameJacobianBatch(Q), jacobians[RF.local])
    # Any numeric dtype, and no rows at all.
    np.testing.assert_array_equal(panda.getEEMotorBatch(Q.astype(np.float32)), panda.getEEMotorBatch(Q.astype(np.float32).astype(float)))
    assert panda.getEEMotorBatch(np.zeros((0, 7))).shape == (0, 4, 4)
    np.testing.assert_array_equal(panda.getEEMotorBatch(np.asfortranarray(Q)), motors)
    # The System's dynamic-size batches give the same numbers.
    system = panda.getSystem()
    np.testing.assert_allclose(system.computeJointTorquesBatch(Q, DQ, DDQ), torques, atol=1e-10)
    np.testing.assert_allclose(system.computeJointAccelerationsBatch(Q, DQ, torques), DDQ, atol=1e-9)
    np.testing.assert_allclose(system.getMassMatrixBatch(Q), masses, atol=1e-12)


def test_system_and_manipulator_from_the_shipped_file(panda):
    system = gafro.loadSystem(os.path.join(gafro.robotDirectory(), "panda.yaml"))
    # franka_description's Panda: 7 arm joints and the first finger (the second follows it).
    assert system.isFinalized() and system.getDoF() == 8 and system.getRootLink() == "panda_link0"
    assert system.getMovingJointNames()[-1] == "panda_finger_joint2" and system.getJoint("panda_finger_joint2").isFollower()
    with pytest.raises(ValueError, match=r"joint 'panda_finger_joint1' moves but is not on the chain"):
        gafro.Manipulator(system, "panda_hand_tcp_joint")
    arm_system, held = gafro.holdingJointsOffChain(system, "panda_hand_tcp_joint")
    assert held == [("panda_finger_joint1", 0.0), ("panda_finger_joint2", 0.0)] and arm_system.getDoF() == 7
    arm = gafro.Manipulator(arm_system, "panda_hand_tcp_joint")
    assert type(arm) is gafro.Manipulator and isinstance(panda, gafro.Manipulator)
    q = panda.getRandomConfiguration(2)
    closed = np.append(q, 0.0)  # the fingers closed, as FrankaEmikaRobot holds them
    np.testing.assert_array_equal(arm.getEEMotor(q).vector(), panda.getEEMotor(q).vector())
    np.testing.assert_allclose(system.computeLinkMotor("panda_hand_tcp", closed).vector(), panda.getEEMotor(q).vector(), atol=1e-12)
    np.testing.assert_allclose(system.computeJointTorques(closed, np.append(q, 0.0), np.append(q, 0.0))[:7], panda.computeJointTorques(q, q, q), atol=1e-10)
    np.testing.assert_allclose(system.getMassMatrix(closed)[:7, :7], panda.getMassMatrix(q), atol=1e-12)
    # A shorter chain: the Manipulator takes the size of its chain (here the flange, still 7 joints).
    assert gafro.Manipulator(arm_system, "panda_joint8").getDoF() == 7
    # The robot file round trip.
    again = gafro.loadSystemFromString(gafro.toRobotFile(panda), "panda (written)")
    np.testing.assert_allclose(gafro.Manipulator(again, "panda_hand_tcp_joint").getEEMotor(q).vector(), panda.getEEMotor(q).vector(), atol=1e-12)


@pytest.mark.skipif(not gafro.has_urdf, reason="gafro::urdf is not built (liburdfdom-dev)")
def test_urdf_loader_gives_the_same_robot(panda):
    system = gafro.loadSystemFromUrdf(os.path.join(gafro.robotDirectory(), "panda.urdf"))
    arm = gafro.Manipulator(gafro.holdingJointsOffChain(system, "panda_hand_tcp_joint")[0], "panda_hand_tcp_joint")
    q = panda.getRandomConfiguration(4)
    np.testing.assert_allclose(arm.getEEMotor(q).toTransformationMatrix(), reference.panda_dh_pose(q), atol=1e-9)
    np.testing.assert_allclose(arm.computeJointTorques(q, q, q), panda.computeJointTorques(q, q, q), atol=1e-8)
    # The safety controllers' soft ranges on request (franka_description's panda_joint6: soft [-0.0175, 3.7525]).
    soft = gafro.loadSystemFromUrdf(os.path.join(gafro.robotDirectory(), "panda.urdf"), soft_limits=True)
    assert soft.getJoint("panda_joint6").getLimits().lower == -0.0175 and soft.getJoint("panda_joint6").getLimits().upper == 3.7525
    assert system.getJoint("panda_joint6").getLimits().lower == -0.0873


def test_ur5(ur5):
    assert ur5.getDoF() == 6 and ur5.getEEJoint() == "wrist_3_joint"
    Q = ur5.getRandomConfigurations(5, 1)
    np.testing.assert_array_equal(ur5.getEEMotorBatch(Q)[3], ur5.getEEMotor(Q[3]).toTransformationMatrix())
    q = Q[0]
    pose = lambda x: ur5.getEEMotor(x).toTransformationMatrix()  # noqa: E731
    np.testing.assert_allclose(
        gafro.ScrewLayout.toLinearAngular(ur5.getJacobian(q, RF.local_world_aligned)), reference.world_aligned_jacobian(pose, q), atol=1e-7
    )
    assert ur5.getMassMatrix(q).shape == (6, 6)
    assert repr(ur5) == "UR5(6 joints, end effector 'wrist_3_joint')"


def pendulum(length=0.8, mass=2.0, inertia=0.05):
    """A rod turning about z at the origin, its centre of mass at `length` along x."""
    system = gafro.System("pendulum")
    system.addLink(gafro.Link("base"))
    rod = gafro.Link("rod")
    rod.setInertia(gafro.Inertia(mass, [length, 0, 0], np.diag([inertia, inertia, inertia])))
    system.addLink(rod)
    joint = gafro.RevoluteJoint("hinge")
    joint.setParentLink("base")
    joint.setChildLink("rod")
    joint.setAxis([0, 0, 2])  # stored normalised
    joint.setLimits(gafro.JointLimits(lower=-3, upper=3, velocity=1, effort=10))
    system.addJoint(joint)
    tip = gafro.FixedJoint("tip_joint")
    tip.setFrame(gafro.Motor(gafro.Translator([2 * length, 0, 0])))
    system.addLink(gafro.Link("tip"))
    system.addJoint(tip)
    system.setJointParent("tip_joint", "rod")
    system.setJointChild("tip_joint", "tip")
    system.finalize()
    return system


def test_a_pendulum_built_in_code_against_its_closed_form():
    length, mass, inertia = 0.8, 2.0, 0.05
    system = pendulum(length, mass, inertia)
    assert system.getDoF() == 1 and system.getJointNames() == ["hinge"]
    assert system.getJoint("hinge").getType() == gafro.JointType.revolute
    np.testing.assert_allclose(system.getJoint("hinge").getAxis(), [0, 0, 1])
    arm = gafro.Manipulator(system, "tip_joint")
    assert arm.getDoF() == 1
    q, dq, ddq = np.array([0.3]), np.array([0.7]), np.array([-1.1])
    g = np.array([0, -9.81, 0])  # in the plane of motion
    tau = inertia * ddq + mass * length**2 * ddq + mass * 9.81 * length * np.cos(q)
    np.testing.assert_allclose(arm.computeJointTorques(q, dq, ddq, gravity=g), tau, atol=1e-12)
    np.testing.assert_allclose(arm.getMassMatrix(q), [[inertia + mass * length**2]], atol=1e-12)
    np.testing.assert_allclose(arm.getEEMotor(q).getTranslation(), [2 * length * np.cos(0.3), 2 * length * np.sin(0.3), 0], atol=1e-12)
    np.testing.assert_allclose(arm.getJointLimitsMin(), [-3])
    np.testing.assert_allclose(arm.getJointLimitsMax(), [3])
    np.testing.assert_allclose(system.getJoint("hinge").getMotor(0.3).getRotor().toRotationMatrix(), reference.rotation([0, 0, 1], 0.3), atol=1e-12)
    assert system.getLinkPlacement("tip")[0] == 0


@pytest.mark.parametrize("dof", [1, 2, 3, 4, 5, 6, 7, 8, 9])
def test_manipulators_of_every_size(dof):
    """A chain of `dof` revolute joints about z, each 0.1 m along x from the previous one: the end effector turns by the
    sum of the angles, whatever the number of joints (decided at run time)."""
    system = gafro.System(f"chain{dof}")
    system.addLink(gafro.Link("link0"))
    for i in range(dof):
        link = gafro.Link(f"link{i + 1}")
        link.setInertia(gafro.Inertia(1.0, [0.05, 0, 0], np.eye(3) * 0.01))
        system.addLink(link)
        joint = gafro.RevoluteJoint(f"joint{i + 1}")
        joint.setParentLink(f"link{i}")
        joint.setChildLink(f"link{i + 1}")
        joint.setAxis([0, 0, 1])
        joint.setFrame(gafro.Motor(gafro.Translator([0.1 if i else 0.0, 0, 0])))
        joint.setLimits(gafro.JointLimits(lower=-2, upper=2))
        system.addJoint(joint)
    arm = gafro.Manipulator(system, f"joint{dof}")
    assert arm.getDoF() == dof and repr(arm) == f"Manipulator({dof} joints, end effector 'joint{dof}')"
    q = np.linspace(0.1, 0.5, dof)
    angles = np.cumsum(q)
    expected = np.array([np.sum(0.1 * np.cos(angles[:-1])), np.sum(0.1 * np.sin(angles[:-1])), 0])
    np.testing.assert_allclose(arm.getEEMotor(q).getTranslation(), expected, atol=1e-12)
    assert arm.getEEMotor(q).getRotor().angle() == pytest.approx(angles[-1])
    Q = np.tile(q, (3, 1))
    np.testing.assert_allclose(arm.computeJointTorquesBatch(Q, Q, Q)[2], arm.computeJointTorques(q, q, q), atol=1e-12)
    assert arm.getJacobianBatch(Q, RF.world).shape == (3, 6, dof)
    result = gafro.solveInverseKinematics(arm, arm.getEEMotor(q), np.zeros(dof))
    assert result.converged(), result
    np.testing.assert_allclose(arm.getEEMotor(result.q).toTransformationMatrix(), arm.getEEMotor(q).toTransformationMatrix(), atol=1e-8)


def test_system_objects_and_representations():
    system = pendulum()
    assert repr(system) == "System('pendulum', 3 links, 2 joints, 1 moving)"
    assert [l.getName() for l in system.getLinks()] == ["base", "rod", "tip"]
    assert [j.getName() for j in system.getJoints()] == ["hinge", "tip_joint"]
    assert system.hasLink("rod") and not system.hasJoint("rod")
    assert gafro.toString(gafro.JointType.prismatic) == "prismatic"
    assert repr(system.getJoint("hinge")) == "Joint('hinge', revolute, base -> rod)"
    system.addKinematicChain("arm", "tip_joint")
    chain = system.getKinematicChain("arm")
    assert chain.getTip() == "tip_joint" and chain.getMovingJoints() == ["hinge"] and chain.getJoints() == ["hinge", "tip_joint"]
    inertia = system.getLink("rod").getInertia()
    assert inertia.mass() == 2.0 and (inertia + inertia).mass() == 4.0
    assert inertia.spatialMatrix().shape == (6, 6)
    limits = system.getJoint("hinge").getLimits()
    assert (limits.lower, limits.upper, limits.velocity, limits.effort) == (-3, 3, 1, 10)


def test_batches_against_numpy_forward_kinematics_and_rnea(panda, rng):
    """Forward kinematics and inverse dynamics with numpy alone, from the joints and links the System reports (the
    Panda's fingers hang off the chain: RNEA over the whole tree)."""
    robot = reference.NumpyRobot(panda.getSystem(), panda.getEEJoint())
    Q = panda.getRandomConfigurations(50, 51)
    DQ, DDQ = rng.uniform(-1, 1, (50, 7)), rng.uniform(-1, 1, (50, 7))
    np.testing.assert_allclose(panda.getEEMotorBatch(Q), robot.forward_kinematics(Q), atol=1e-12)
    np.testing.assert_allclose(panda.computeJointTorquesBatch(Q, DQ, DDQ), robot.inverse_dynamics(Q, DQ, DDQ), atol=1e-10)
    np.testing.assert_allclose(
        panda.computeJointTorquesBatch(Q, DQ, DDQ, gravity=[0.0, 9.81, 0.0]), robot.inverse_dynamics(Q, DQ, DDQ, gravity=(0.0, 9.81, 0.0)), atol=1e-10
    )


def test_named_configurations_come_from_the_robot_file():
    # franka_ros's ready state (panda_moveit_config): -pi/4, -3 pi/4, pi/2, pi/4 on joints 2, 4, 6 and 7.
    panda = gafro.FrankaEmikaRobot()
    assert panda.getNamedConfigurationNames() == ["ready"]
    ready = np.array([0, -0.25, 0, -0.75, 0, 0.5, 0.25]) * np.pi
    assert np.abs(panda.getNamedConfiguration("ready") - ready).max() < 1e-15
    with pytest.raises(gafro.RobotSystemError, match="no configuration 'redy'; nearest: ready"):
        panda.getNamedConfiguration("redy")
    system = gafro.loadSystem(os.path.join(gafro.robotDirectory(), "panda.yaml"))
    system.setNamedConfiguration("bent", {"panda_joint4": -1.0})
    assert system.getNamedConfiguration("bent")[3] == -1.0
    with pytest.raises(gafro.RobotSystemError, match="outside its limits"):
        system.setNamedConfiguration("bad", {"panda_joint4": 0.5})
