"""Motion over time from Python: forward dynamics, the seed's prescribed run,
forward simulation under each torque input, checked against truths that need
no reference data (the seed's figures, analytic motions, free fall, inverse
dynamics, energy conservation)."""

import pathlib
import re

import numpy as np
import pytest

import scara
from conftest import assert_close, assert_releases_the_gil, random_states

EXAMPLES = pathlib.Path(__file__).resolve().parents[2] / "examples"

SEED_Q0 = np.array([0.0, 0.0, 0.5])
SEED_QD0 = np.array([0.5, 0.25, 0.125])
SEED_QDD = np.array([1.0, 1.0, 1.0])
SEED_TAU = np.array([17 / 6, -1.0, 0.5 - 0.5 * 9.81])


def seed_motion():
    return scara.ConstantAcceleration(SEED_Q0, SEED_QD0, SEED_QDD)


def seed_with_drivetrain():
    """The seed's SCARA from its example file, with friction and armature on every joint."""
    text = (EXAMPLES / "scara.toml").read_text(encoding="utf-8")
    text = text.replace("viscous = 0.0", "viscous = 0.3\ncoulomb = 0.2\narmature = 0.05")
    return scara.Robot.from_toml_str(text)


# --- forward dynamics ---------------------------------------------------------


@pytest.mark.parametrize("friction", [True, False])
@pytest.mark.parametrize("make", [scara.Robot.seed_scara, scara.Robot.puma560, seed_with_drivetrain])
def test_forward_dynamics_inverts_inverse_dynamics_at_random_states(make, friction, rng):
    robot = make()
    q, qd, qdd = random_states(rng, robot, 200)
    tau = robot.rnea(q, qd, qdd, friction=friction)
    batch = robot.forward_dynamics(q, qd, tau, friction=friction)
    assert batch.shape == (200, robot.dof) and batch.dtype == np.float64
    assert_close(batch, qdd, rtol=1e-10)
    for k in range(0, 200, 17):
        single = robot.forward_dynamics(q[k], qd[k], tau[k], friction=friction)
        assert single.shape == (robot.dof,)
        assert_close(single, qdd[k], rtol=1e-10)
        np.testing.assert_array_equal(single, batch[k])


def test_forward_dynamics_sees_the_drivetrain():
    robot = seed_with_drivetrain()
    q, qd, tau = SEED_Q0, SEED_QD0, np.zeros(3)
    with_friction = robot.forward_dynamics(q, qd, tau)
    rigid = robot.forward_dynamics(q, qd, tau, friction=False)
    assert not np.allclose(with_friction, rigid)
    # The quill's free fall: gravity alone along its axis (it does not couple to the arms at rest).
    at_rest = scara.Robot.seed_scara().forward_dynamics(q, np.zeros(3), np.zeros(3))
    assert_close(at_rest, [0.0, 0.0, 9.81], rtol=1e-12)


def test_forward_dynamics_checks_shapes(seed):
    with pytest.raises(scara.DimensionError):
        seed.forward_dynamics([0, 0], [0, 0, 0], [0, 0, 0])
    with pytest.raises(scara.DimensionError):
        seed.forward_dynamics(np.zeros((4, 3)), np.zeros((5, 3)), np.zeros(3))


# --- the seed's prescribed run -----------------------------------------------


def test_the_seed_run_has_the_seed_figures_at_t0_and_every_method_agrees(seed):
    run = seed.prescribed(seed_motion(), 0.25, 1e-3, methods="all")
    assert run.t.shape == (251,)
    for name in ("q", "qd", "qdd", "tau", "tau_lagrange", "tau_closed_form"):
        array = getattr(run, name)
        assert array.shape == (251, 3) and array.dtype == np.float64, name
    np.testing.assert_allclose(run.t, np.arange(251) * 1e-3, rtol=0, atol=1e-15)
    for tau in (run.tau[0], run.tau_lagrange[0], run.tau_closed_form[0]):
        np.testing.assert_allclose(tau, SEED_TAU, rtol=0, atol=1e-12)
    np.testing.assert_allclose(run.tau, run.tau_lagrange, rtol=0, atol=1e-10)
    np.testing.assert_allclose(run.tau, run.tau_closed_form, rtol=0, atol=1e-10)
    # The motion is the constant acceleration it was asked for.
    t = run.t[:, None]
    np.testing.assert_allclose(run.q, SEED_Q0 + SEED_QD0 * t + 0.5 * SEED_QDD * t**2, rtol=0, atol=1e-14)
    np.testing.assert_allclose(run.qd, SEED_QD0 + SEED_QDD * t, rtol=0, atol=1e-14)
    np.testing.assert_allclose(run.qdd, np.broadcast_to(SEED_QDD, (251, 3)), rtol=0, atol=0)
    assert run.joint_names == seed.joint_names and run.joint_types == ["revolute", "revolute", "prismatic"]


def test_a_prescribed_run_samples_equal_single_calls(puma):
    motion = quintic_reach(puma)
    run = puma.prescribed(motion, 1.0, 0.01, methods="all")
    assert run.t.shape == (101,)
    assert run.tau_closed_form is None  # the Puma is not SCARA-shaped
    assert_close(run.tau, puma.rnea(run.q, run.qd, run.qdd), rtol=1e-12)
    assert_close(run.tau_lagrange, run.tau, rtol=1e-9)
    q, qd, qdd = motion.sample(run.t)
    assert_close(run.q, q, rtol=1e-15)
    assert_close(run.qdd, qdd, rtol=1e-15)


def test_friction_enters_the_prescribed_torques():
    robot = seed_with_drivetrain()
    run = robot.prescribed(seed_motion(), 0.25, 0.05, methods="all")
    rigid = robot.prescribed(seed_motion(), 0.25, 0.05, friction=False, methods="all")
    # friction=False leaves out friction alone: viscous 0.3·q̇ + Coulomb 0.2·sign(q̇), q̇ > 0 throughout.
    assert_close(run.tau, rigid.tau + 0.3 * run.qd + 0.2, rtol=1e-12)
    assert_close(run.tau_closed_form, run.tau, rtol=1e-10)
    assert_close(rigid.tau_closed_form, rigid.tau, rtol=1e-10)
    # The armature is part of the model either way: 0.05·q̈ above the seed without it.
    bare = scara.Robot.from_toml(EXAMPLES / "scara.toml").prescribed(seed_motion(), 0.25, 0.05, friction=False)
    assert_close(rigid.tau, bare.tau + 0.05 * run.qdd, rtol=1e-12)


# --- motions -------------------------------------------------------------------


def quintic_reach(robot, duration=1.0, reach=0.6):
    """Quintic waypoints: at rest at q = 0, a reach at mid-time, at rest at the end."""
    dof = robot.dof
    q = np.array([np.zeros(dof), np.full(dof, reach), np.full(dof, reach / 2)])
    qd = np.array([np.zeros(dof), np.full(dof, 0.4), np.zeros(dof)])
    qdd = np.array([np.zeros(dof), np.full(dof, -1.0), np.zeros(dof)])
    return scara.Waypoints([0.0, duration / 2, duration], q, qd, qdd)


def test_waypoints_meet_their_boundary_values(puma):
    motion = quintic_reach(puma)
    assert motion.dof == 6
    q, qd, qdd = motion.sample(np.array([0.0, 0.5, 1.0]))
    assert_close(q[1], np.full(6, 0.6), rtol=1e-13)
    assert_close(qd[1], np.full(6, 0.4), rtol=1e-13)
    assert_close(qdd[1], np.full(6, -1.0), rtol=1e-12)
    assert_close(qdd[2], np.zeros(6), rtol=1e-12)
    # Held at the last waypoint after it.
    late = motion.sample(3.0)
    assert late[0].shape == (6,)
    assert_close(late[0], np.full(6, 0.3), rtol=1e-13)
    # A cubic meets positions and velocities; its derivative is its velocity.
    cubic = scara.Waypoints([0, 1, 3], [[0.0], [1.0], [0.5]], [[0.0], [0.2], [0.0]], interpolation="cubic")
    q, qd, _ = cubic.sample(np.array([0.0, 1.0, 3.0]))
    assert_close(q[:, 0], [0.0, 1.0, 0.5], rtol=1e-14)
    assert_close(qd[:, 0], [0.0, 0.2, 0.0], rtol=1e-13)
    h = 1e-6
    (q_plus, _, _), (q_minus, _, _) = cubic.sample(1.7 + h), cubic.sample(1.7 - h)
    assert_close((q_plus - q_minus) / (2 * h), cubic.sample(1.7)[1], rtol=1e-7)


def test_waypoint_velocities_and_accelerations_default_to_zero(puma):
    times, q = [0.0, 0.4, 1.0], np.array([np.zeros(6), np.full(6, 0.5), np.full(6, 0.2)])
    zeros = np.zeros((3, 6))
    t = np.linspace(-0.1, 1.1, 25)
    for interpolation, given in [("quintic", (zeros, zeros)), ("cubic", (zeros,))]:
        bare = scara.Waypoints(times, q, interpolation=interpolation)
        full = scara.Waypoints(times, q, *given, interpolation=interpolation)
        for a, b in zip(bare.sample(t), full.sample(t)):
            np.testing.assert_array_equal(a, b)
        assert_close(bare.sample(0.4)[1], np.zeros(6), rtol=1e-14)


@pytest.mark.parametrize(
    "make",
    [
        lambda t, q, qd: scara.Waypoints(t, q, qd),
        lambda t, q, qd: scara.Waypoints(t, q, qd, interpolation="cubic"),
        lambda t, q, qd: scara.Samples(t, q, qd),
        lambda t, q, qd: scara.Samples(t, q),
    ],
    ids=["quintic waypoints", "cubic waypoints", "samples with qd", "samples"],
)
def test_waypoints_and_samples_rest_at_the_nearer_end_outside_their_span(make):
    # The ends move (q̇ ≠ 0), yet outside [1, 3] s the robot rests there, exactly (q̇ = q̈ = 0).
    t = np.array([1.0, 2.0, 3.0])
    q = np.array([[0.1, -0.2], [0.5, 0.3], [0.9, 0.4]])
    qd = np.array([[1.0, -0.5], [0.2, 0.2], [0.7, 0.3]])
    motion = make(t, q, qd)
    before, after = np.array([-5.0, 0.0, 0.999]), np.array([3.001, 4.0, 100.0])
    for times, end in ((before, q[0]), (after, q[-1])):
        sq, sqd, sqdd = motion.sample(times)
        np.testing.assert_allclose(sq, np.tile(end, (3, 1)), rtol=0, atol=1e-12)
        np.testing.assert_array_equal(sqd, np.zeros((3, 2)))
        np.testing.assert_array_equal(sqdd, np.zeros((3, 2)))
    # At the ends themselves the motion meets its samples.
    np.testing.assert_allclose(motion.sample(1.0)[0], q[0], rtol=0, atol=1e-12)
    np.testing.assert_allclose(motion.sample(3.0)[0], q[-1], rtol=0, atol=1e-12)


def test_a_prescribed_run_past_a_motions_end_holds_the_robot_at_rest(seed):
    # 0.5 s of waypoints in a 1 s run: from 0.5 s on, q̇ = q̈ = 0 and τ is gravity's alone.
    t = [0.0, 0.5]
    q = np.array([[0.0, 0.0, 0.0], [0.4, -0.3, 0.2]])
    motion = scara.Waypoints(t, q, np.zeros((2, 3)))
    run = seed.prescribed(motion, 1.0, 0.1)
    late = run.t > 0.5 + 1e-9
    np.testing.assert_allclose(run.q[late], np.tile(q[-1], (late.sum(), 1)), rtol=0, atol=1e-12)
    np.testing.assert_array_equal(run.qd[late], 0.0)
    np.testing.assert_array_equal(run.qdd[late], 0.0)
    assert_close(run.tau[late], np.tile(seed.gravity_torques(q[-1]), (late.sum(), 1)))


def test_samples_fit_derivatives_of_a_smooth_motion():
    t = np.linspace(0, 2, 201)
    q = np.stack([np.sin(t), np.cos(2 * t)], axis=1)
    qd = np.stack([np.cos(t), -2 * np.sin(2 * t)], axis=1)
    motion = scara.Samples(t, q)
    fitted_q, fitted_qd, fitted_qdd = motion.sample(t)
    np.testing.assert_allclose(fitted_q, q, rtol=0, atol=1e-11)
    inner = slice(20, -20)  # the natural spline's ends assume q̈ = 0
    np.testing.assert_allclose(fitted_qd[inner], qd[inner], rtol=0, atol=1e-5)
    qdd = np.stack([-np.sin(t), -4 * np.cos(2 * t)], axis=1)
    np.testing.assert_allclose(fitted_qdd[inner], qdd[inner], rtol=0, atol=1e-3)
    exact = scara.Samples(t, q, qd, qdd)
    np.testing.assert_allclose(exact.sample(t)[2], qdd, rtol=0, atol=1e-11)


def test_sampling_a_motion_far_out_in_time_is_an_error_not_infinity(seed):
    motion = scara.ConstantAcceleration([0, 0, 0], [1, 1, 1], [1, 1, 1])
    with pytest.raises(scara.MotionError, match="joint 0: q is not a finite number"):
        motion.sample(1e308)
    excitation = scara.excitation(seed, evaluations=5)
    # A float or an array of times, as every motion takes them.
    q, _, _ = excitation.sample(0.5)
    assert q.shape == (3,) and np.array_equal(q, excitation.sample([0.5])[0][0])
    for t in [np.nan, np.inf, 1e308]:
        with pytest.raises(scara.MotionError, match="not a finite number"):
            excitation.sample([0.0, t])
    # Too many times for this machine's memory: refused before anything is made.
    times = np.broadcast_to(0.0, (1 << 40,))
    with pytest.raises(MemoryError, match="the samples of"):
        excitation.sample(times)


def test_motions_reject_bad_input_with_value_errors(seed):
    with pytest.raises(scara.DimensionError) as e:
        scara.ConstantAcceleration([0, 0, 0], [0, 0], [0, 0, 0])
    assert e.value.quantity == "qd0"
    with pytest.raises(scara.MotionError, match="not a finite number"):
        scara.ConstantAcceleration([0, np.nan], [0, 0], [0, 0])
    with pytest.raises(scara.MotionError, match="increase strictly") as e:
        scara.Waypoints([0, 1, 1], np.zeros((3, 2)), np.zeros((3, 2)))
    assert e.value.quantity == "t"
    with pytest.raises(scara.DimensionError, match=r"\(3, 2\)"):
        scara.Waypoints([0, 1, 2], np.zeros((3, 2)), np.zeros((2, 2)))
    with pytest.raises(scara.MotionError, match="cubic"):
        scara.Waypoints([0, 1], np.zeros((2, 2)), np.zeros((2, 2)), np.zeros((2, 2)), interpolation="cubic")
    with pytest.raises(scara.MotionError, match="interpolation"):
        scara.Waypoints([0, 1], np.zeros((2, 2)), np.zeros((2, 2)), interpolation="linear")
    with pytest.raises(scara.DimensionError, match="K ≥ 2"):
        scara.Samples([0.0], np.zeros((1, 2)))
    with pytest.raises(scara.DimensionError, match="drives 2 joints, but the robot has 3"):
        seed.prescribed(scara.ConstantAcceleration([0, 0], [0, 0], [0, 0]), 1.0, 0.1)
    with pytest.raises(scara.MotionError, match="dt"):
        seed.prescribed(seed_motion(), 1.0, 0.0)
    with pytest.raises(scara.MotionError, match="duration"):
        seed.prescribed(seed_motion(), -1.0, 0.1)
    with pytest.raises(scara.MotionError, match="samples"):
        seed.prescribed(seed_motion(), 1e9, 1e-9)
    with pytest.raises(TypeError, match="ConstantAcceleration"):
        seed.prescribed([0, 0, 0], 1.0, 0.1)
    for error in (scara.MotionError, scara.DimensionError):
        assert issubclass(error, ValueError) and issubclass(error, scara.ScaraError)
    assert issubclass(scara.IntegrationError, RuntimeError)


@pytest.mark.parametrize(
    "duration, dt, quantity, message",
    [
        (1.0, 0.0, "dt", "dt is 0 s, but must be positive"),
        (1.0, -0.1, "dt", "must be positive"),
        (1.0, np.nan, "dt", "must be positive"),
        (1.0, np.inf, "dt", "must be positive"),
        (-1.0, 0.1, "duration", "duration is -1 s, but must be zero or positive"),
        (np.inf, 0.1, "duration", "zero or positive"),
        (np.nan, 0.1, "duration", "zero or positive"),
        # Past scara-core's TimeGrid.MAX_SAMPLES = 10⁸ samples.
        (1e9, 1e-9, "dt", "more than the 100000000 a run may make"),
        (1.0, 1e-8 * 0.999, "dt", "samples, more than the 100000000"),
    ],
)
def test_time_grids_are_checked_by_scara_core_and_named_after_the_argument(seed, duration, dt, quantity, message):
    for run in (
        lambda: seed.prescribed(seed_motion(), duration, dt),
        lambda: seed.simulate(SEED_Q0, SEED_QD0, duration, dt),
    ):
        with pytest.raises(scara.MotionError, match=re.escape(message)) as e:
            run()
        assert e.value.quantity == quantity


def test_a_run_of_many_joints_is_bounded_by_its_joint_values_too(puma):
    # 2·10⁷ + 1 samples pass TimeGrid, but not 6 joints' worth of them in one array.
    with pytest.raises(scara.MotionError, match="samples of 6 joints") as e:
        puma.simulate(np.zeros(6), np.zeros(6), 20.0, 1e-6)
    assert e.value.quantity == "dt"
    # A zero duration is one sample, at t = 0.
    run = puma.simulate(np.zeros(6), np.zeros(6), 0.0, 1e-3)
    assert run.t.tolist() == [0.0] and run.q.shape == (1, 6)
    assert run.joint_types == puma.joint_types == ["revolute"] * 6


# --- forward simulation --------------------------------------------------------


def test_an_unforced_seed_quill_falls_freely(seed):
    # From rest the arms feel no gravity (vertical axes) and the quill falls
    # along its axis, which points down: q₃ = 0.5 + ½·9.81·t².
    rk4 = seed.simulate(SEED_Q0, np.zeros(3), 0.5, 0.01)
    assert rk4.t.shape == (51,) and rk4.q.shape == (51, 3)
    expected = SEED_Q0 + np.outer(0.5 * 9.81 * rk4.t**2, [0, 0, 1])
    np.testing.assert_allclose(rk4.q, expected, rtol=0, atol=1e-12)
    np.testing.assert_allclose(rk4.tau, 0.0, rtol=0, atol=0)
    assert rk4.steps == 50 and rk4.evaluations > 4 * 50
    # Semi-implicit Euler: v_k = a·h·k, q_k = q₀ + a·h²·k(k+1)/2, exactly.
    euler = seed.simulate(SEED_Q0, np.zeros(3), 0.5, 0.01, integrator="euler")
    k = np.arange(51)
    np.testing.assert_allclose(euler.q[:, 2], 0.5 + 9.81 * 0.01**2 * k * (k + 1) / 2, rtol=0, atol=1e-12)
    np.testing.assert_allclose(euler.qd[:, 2], 9.81 * 0.01 * k, rtol=0, atol=1e-12)


def test_a_constant_torque_that_cancels_gravity_holds_the_robot_still(seed):
    hold = seed.gravity_torques(SEED_Q0)
    run = seed.simulate(SEED_Q0, np.zeros(3), 1.0, 0.01, torque=hold, integrator="dopri")
    np.testing.assert_allclose(run.q, np.broadcast_to(SEED_Q0, run.q.shape), rtol=0, atol=1e-12)
    np.testing.assert_allclose(run.tau, np.broadcast_to(hold, run.tau.shape), rtol=0, atol=0)


def test_the_recorded_prescribed_torques_reproduce_the_motion(seed):
    run = seed.prescribed(seed_motion(), 0.25, 1e-3)
    sim = seed.simulate(SEED_Q0, SEED_QD0, 0.25, 1e-3, torque=scara.RecordedTorque(run.t, run.tau))
    np.testing.assert_allclose(sim.t, run.t, rtol=0, atol=1e-15)
    position_error = np.max(np.abs(sim.q - run.q))
    assert position_error <= 1e-8, position_error
    assert np.max(np.abs(sim.qd - run.qd)) <= 1e-7
    np.testing.assert_allclose(sim.tau, run.tau, rtol=0, atol=1e-12)  # the series at its own times


def relative_energy_drift(robot, run):
    energy = robot.kinetic_energy(run.q, run.qd) + robot.potential_energy(run.q)
    # Relative to the kinetic energy exchanged, which a potential's arbitrary zero does not shift.
    scale = np.max(robot.kinetic_energy(run.q, run.qd))
    return np.max(np.abs(energy - energy[0])) / scale


@pytest.mark.parametrize(
    "integrator, options, bound",
    [("rk4", {}, 1e-8), ("dopri", {"rtol": 1e-10, "atol": 1e-12}, 1e-10)],
)
def test_an_unforced_frictionless_puma_conserves_energy(puma, integrator, options, bound):
    q0 = np.array([0.3, -0.8, 0.6, 0.2, -0.4, 0.1])
    qd0 = np.array([0.5, -0.3, 0.4, 1.0, -0.8, 0.6])
    run = puma.simulate(q0, qd0, 2.0, 1e-3, integrator=integrator, friction=False, **options)
    assert run.t.shape == (2001,)
    assert np.ptp(run.q, axis=0).max() > 0.5  # it really swings
    drift = relative_energy_drift(puma, run)
    assert drift < bound, drift
    if integrator == "dopri":
        assert run.steps > 0 and run.evaluations >= 6 * run.steps


def test_dopri_tolerances_default_to_scaras(puma):
    # The defaults are scara's one pair (the CLI's too): rtol 1e-8, atol 1e-10.
    q0, qd0 = np.full(6, 0.2), np.full(6, 0.5)
    default = puma.simulate(q0, qd0, 0.5, 0.01, integrator="dopri")
    explicit = puma.simulate(q0, qd0, 0.5, 0.01, integrator="dopri", rtol=1e-8, atol=1e-10)
    np.testing.assert_array_equal(default.q, explicit.q)
    assert (default.steps, default.evaluations) == (explicit.steps, explicit.evaluations)
    looser = puma.simulate(q0, qd0, 0.5, 0.01, integrator="dopri", rtol=1e-6, atol=1e-9)
    assert looser.steps < default.steps


def test_dopri_that_cannot_meet_its_tolerances_raises(puma):
    with pytest.raises(scara.IntegrationError):
        puma.simulate(np.zeros(6), np.full(6, 5.0), 1.0, 0.5, integrator="dopri", rtol=1e-300, atol=1e-300)


def mismatched_puma(factor):
    """The Puma 560 of the example file with every link mass scaled by `factor`."""
    text = (EXAMPLES / "puma560.toml").read_text(encoding="utf-8")
    scaled = re.sub(r"^mass = ([0-9.]+)", lambda m: f"mass = {float(m.group(1)) * factor!r}", text, flags=re.M)
    assert scaled != text
    return scara.Robot.from_toml_str(scaled)


def test_computed_torque_tracks_a_quintic_with_a_mismatched_model(puma):
    plant = scara.Robot.from_toml(EXAMPLES / "puma560.toml")
    model = mismatched_puma(1.1)
    motion = quintic_reach(plant, duration=1.0)
    omega = 20.0
    q_start = np.full(6, 0.1)  # 0.1 rad off the motion's start
    errors = {}
    for name, controller in (("exact", None), ("mismatched", model)):
        torque = scara.ComputedTorque(motion, kp=omega**2, kd=2 * omega, model=controller)
        run = plant.simulate(q_start, np.zeros(6), 2.0, 1e-3, torque=torque)
        q_desired, _, _ = motion.sample(run.t)
        errors[name] = np.max(np.abs(run.q - q_desired), axis=1)
    for name, error in errors.items():
        assert error[0] == pytest.approx(0.1)
        # The error decays: a tenth of the start by 0.5 s, and stays down.
        assert np.max(error[500:]) < 0.01, name
        assert error[-1] < error[250] < error[100] < error[0], name
    # The exact model leaves (ω t + 1) e^(−ω t) of the start: 1e-7 by 1 s.
    assert errors["exact"][1000] < 1e-6
    # The 10 % mass error leaves a small error that the exact model does not.
    assert errors["mismatched"][1000] > 10 * errors["exact"][1000]


def test_simulate_rejects_bad_input(seed, puma):
    with pytest.raises(scara.DimensionError):
        seed.simulate([0, 0], [0, 0, 0], 1.0, 0.1)
    with pytest.raises(scara.DimensionError):
        seed.simulate(SEED_Q0, SEED_QD0, 1.0, 0.1, torque=[1.0, 2.0])
    with pytest.raises(scara.MotionError, match="integrator"):
        seed.simulate(SEED_Q0, SEED_QD0, 1.0, 0.1, integrator="leapfrog")
    with pytest.raises(scara.MotionError, match="rtol"):
        seed.simulate(SEED_Q0, SEED_QD0, 1.0, 0.1, integrator="dopri", rtol=0.0)
    with pytest.raises(scara.DimensionError):
        seed.simulate(SEED_Q0, SEED_QD0, 1.0, 0.1, torque=scara.RecordedTorque([0, 1], np.zeros((2, 6))))
    with pytest.raises(scara.DimensionError):
        seed.simulate(SEED_Q0, SEED_QD0, 1.0, 0.1, torque=scara.ComputedTorque(seed_motion(), 1.0, 1.0, model=puma))
    with pytest.raises(scara.DimensionError):
        seed.simulate(SEED_Q0, SEED_QD0, 1.0, 0.1, torque=scara.ComputedTorque(seed_motion(), [1.0, 2.0], 1.0))
    with pytest.raises(scara.MotionError, match="kp"):
        scara.ComputedTorque(seed_motion(), -1.0, 1.0)
    with pytest.raises(TypeError, match="model"):
        scara.ComputedTorque(seed_motion(), 1.0, 1.0, model="puma")
    with pytest.raises(scara.MotionError):
        scara.RecordedTorque([0, 1], [[0, 0, np.inf], [0, 0, 0]])


def puma_with_branches(extra):
    """The Puma 560 of the example file and `extra` one-joint branches off its base."""
    text = (EXAMPLES / "puma560.toml").read_text(encoding="utf-8").split("# The \"ready\" pose")[0]
    for k in range(extra):
        text += f"""
[[joints]]
name = "branch{k}"
type = "revolute"
parent = "base"
theta = {10 * k}
d = 0.1
a = 0.3
alpha = 90
mass = 1.0
com = [-0.15, 0.0, 0.0]
inertia = [0.01, 0.02, 0.02, 0.0, 0.0, 0.0]
"""
    return scara.Robot.from_toml_str(text)


@pytest.mark.parametrize("torque", ["zero", "constant", "computed"])
def test_branches_off_the_base_leave_the_pumas_motion_as_it_was(torque):
    # A tree of 9 joints: three one-joint branches off the fixed base are not
    # coupled to the Puma's six, under any torque input.
    puma, branched = puma_with_branches(0), puma_with_branches(3)
    assert (puma.dof, branched.dof) == (6, 9)
    for robot in (puma, branched):
        robot.gravity = (1.5, -0.5, -9.81)
    q0 = np.array([0.1, -0.4, 0.7, 0.2, 0.5, -0.3, 0.4, -0.2, 0.9])
    qd0 = np.array([0.3, 0.1, -0.2, 0.5, -0.4, 0.2, 0.1, 0.0, -0.3])
    qdd = np.linspace(-1.0, 1.0, 9)
    tau = np.linspace(-2.0, 3.0, 9)

    runs = []
    for robot in (puma, branched):
        n = robot.dof
        given = {"zero": None, "constant": tau[:n]}.get(torque)
        if torque == "computed":
            motion = scara.ConstantAcceleration(q0[:n], qd0[:n], qdd[:n])
            model = puma_with_branches(n - 6)  # the controller's own model, standard gravity
            given = scara.ComputedTorque(motion, kp=100.0, kd=20.0, model=model)
        # One algorithm for both, so that only the model differs, not the rounding.
        runs.append(robot.simulate(q0[:n], qd0[:n], 0.3, 1e-3, torque=given, method="crba"))
    small, large = runs
    for name in ("q", "qd", "qdd", "tau"):
        np.testing.assert_allclose(getattr(large, name)[:, :6], getattr(small, name), rtol=0, atol=1e-10)
    assert np.ptp(small.q, axis=0).min() > 1e-3, "every joint moves"


def test_a_simulation_releases_the_gil(puma):
    assert_releases_the_gil(lambda: puma.simulate(np.zeros(6), np.ones(6), 20.0, 1e-3), shortest=0.02)


def test_results_print_what_they_hold(seed):
    run = seed.prescribed(seed_motion(), 0.25, 1e-3)
    assert repr(run) == "<scara.PrescribedResult: seed-scara, prescribed constant-acceleration motion: 251 samples of 3 joints>"
    sim = seed.simulate(SEED_Q0, SEED_QD0, 0.1, 0.01)
    assert "11 samples of 3 joints" in repr(sim)
    assert "ConstantAcceleration" in repr(seed_motion())


# --- methods, and the summary for sizing motors ------------------------------


def test_a_prescribed_run_is_rnea_alone_unless_asked(seed, puma):
    alone = seed.prescribed(seed_motion(), 0.25, 1e-2)
    every = seed.prescribed(seed_motion(), 0.25, 1e-2, methods="all")
    assert alone.tau_lagrange is None and alone.tau_closed_form is None
    np.testing.assert_array_equal(alone.tau, every.tau)
    assert every.tau_lagrange.shape == every.tau_closed_form.shape == (26, 3)
    with pytest.raises(ValueError, match="methods"):
        seed.prescribed(seed_motion(), 0.25, 1e-2, methods="lagrange")
    assert puma.prescribed(quintic_reach(puma), 0.1, 0.01, methods="all").tau_closed_form is None


LIMITED = """
name = "limited"
[[joints]]
name = "shoulder"
a = 1.0
mass = 1.0
com = [-0.5, 0, 0]
effort_limit = 2.0
velocity_limit = 10.0
[[joints]]
name = "slide"
type = "prismatic"
mass = 1.0
velocity_limit = 0.5
"""


@pytest.mark.parametrize("kind", ["prescribed", "simulate"])
def test_the_summary_equals_numpy_on_the_run_arrays(kind):
    robot = scara.Robot.from_toml_str(LIMITED)
    if kind == "prescribed":
        run = robot.prescribed(scara.ConstantAcceleration([0, 0], [1, -2], [3, 1]), 0.5, 1e-3)
    else:
        run = robot.simulate([0.3, 0], [1, 0.2], 0.5, 1e-3, torque=[1.0, 20.0])
    s = run.summary()
    assert s.joint_names == ["shoulder", "slide"] and s.joint_types == ["revolute", "prismatic"]
    np.testing.assert_array_equal(s.peak_effort, np.abs(run.tau).max(axis=0))
    np.testing.assert_allclose(s.rms_effort, np.sqrt(np.mean(run.tau**2, axis=0)), rtol=1e-14)
    np.testing.assert_array_equal(s.peak_velocity, np.abs(run.qd).max(axis=0))
    np.testing.assert_array_equal(s.peak_power, np.abs(run.tau * run.qd).max(axis=0))
    np.testing.assert_array_equal(s.effort_limit[0], 2.0)
    assert np.isnan(s.effort_limit[1]) and np.isnan(s.effort_share[1])
    np.testing.assert_array_equal(s.velocity_limit, [10.0, 0.5])
    np.testing.assert_allclose(s.effort_share[0], s.peak_effort[0] / 2.0, rtol=1e-15)
    np.testing.assert_allclose(s.velocity_share, s.peak_velocity / [10.0, 0.5], rtol=1e-15)
    np.testing.assert_array_equal(s.effort_exceeded, [s.peak_effort[0] > 2.0, False])
    np.testing.assert_array_equal(s.velocity_exceeded, s.peak_velocity > [10.0, 0.5])
    assert s.effort_exceeded.dtype == np.bool_
    text = repr(s)
    assert text.startswith("<scara.Summary") and "shoulder" in text and "slide" in text
    assert ("!" in text) == bool(s.effort_exceeded.any() or s.velocity_exceeded.any())
    # Power and energy: the trapezoid rule over the run's times.
    p = run.tau * run.qd
    duration = run.t[-1] - run.t[0]
    trapezoid = getattr(np, "trapezoid", None) or np.trapz
    np.testing.assert_allclose(s.mean_power, trapezoid(p, run.t, axis=0) / duration, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(s.rms_power, np.sqrt(trapezoid(p**2, run.t, axis=0) / duration), rtol=1e-12)
    np.testing.assert_allclose(s.energy - s.regenerated_energy, trapezoid(p, run.t, axis=0), rtol=1e-12, atol=1e-12)
    assert (s.energy >= 0).all() and (s.regenerated_energy >= 0).all()
    np.testing.assert_allclose(s.rms_velocity, np.sqrt(np.mean(run.qd**2, axis=0)), rtol=1e-14)
    net = p.sum(axis=1)
    assert s.total_peak_power == np.abs(net).max()
    np.testing.assert_allclose(s.total_energy, s.energy.sum(), rtol=1e-15)
    np.testing.assert_allclose(s.total_mean_power, trapezoid(net, run.t) / duration, rtol=1e-12, atol=1e-12)
    # No drives: no motor side.
    assert np.isnan(s.gear_ratio).all() and np.isnan(s.peak_motor_torque).all()
    assert not s.rated_torque_exceeded.any()


def test_a_braked_flywheel_returns_its_kinetic_energy_through_its_motor():
    # A point mass of 2 kg at 0.5 m behind a 10:1 gearbox and a rotor of 1e-3 kg·m², no gravity:
    # from 2 rad/s to rest in 0.5 s, I = m r² + G² Jm = 0.5 + 0.1 kg·m².
    robot = scara.Robot.from_toml(EXAMPLES / "flywheel.toml")
    robot = robot.replace_joint("hub", gear_ratio=-10.0)
    run = robot.prescribed(scara.ConstantAcceleration([0], [2], [-4]), 0.5, 1e-3)
    s = run.summary()
    inertia = 2.0 * 0.25 + 100 * 1e-3
    np.testing.assert_allclose(s.regenerated_energy, [0.5 * inertia * 4.0], rtol=1e-12)
    np.testing.assert_array_equal(s.energy, [0.0])
    np.testing.assert_allclose(s.total_regenerated_energy, 0.5 * inertia * 4.0, rtol=1e-12)
    # The motor side: |τ|/|G| = 2.4/10 N·m, |G|·q̇ up to 20 rad/s.
    assert s.gear_ratio[0] == -10
    np.testing.assert_allclose([s.peak_motor_torque[0], s.rms_motor_torque[0]], [0.24, 0.24], rtol=1e-12)
    np.testing.assert_allclose(s.peak_motor_speed, [20.0], rtol=1e-15)
    np.testing.assert_array_equal(s.motor_rated_torque, [0.05])
    np.testing.assert_allclose(s.rated_torque_share, [4.8], rtol=1e-12)
    assert s.rated_torque_exceeded.tolist() == [True] and s.peak_torque_exceeded.tolist() == [False]
    assert s.max_speed_exceeded.tolist() == [True]
    assert "480%!" in repr(s) and "regenerated 1.2" in repr(s)
    # Keywords replace the file's envelope: a larger motor is within it.
    larger = run.summary(motor_rated_torque=[0.3], motor_peak_torque=[1.0], motor_max_speed=[30.0])
    assert not (larger.rated_torque_exceeded.any() or larger.peak_torque_exceeded.any() or larger.max_speed_exceeded.any())
    none = run.summary(motor_rated_torque=[np.nan], motor_peak_torque=[np.nan], motor_max_speed=[np.nan])
    assert np.isnan(none.rated_torque_share).all() and none.gear_ratio[0] == -10, "the drive stays"
    for bad, match in [
        ({"motor_rated_torque": [0.1, 0.2]}, "motor_rated_torque has 2 numbers, expected 1"),
        ({"motor_rated_torque": [-0.1]}, "must be positive"),
        ({"motor_max_speed": [np.inf]}, "not a finite number"),
        ({"motor_peak_torque": [0.01]}, "below motor_rated_torque"),
    ]:
        with pytest.raises(ValueError, match=match):
            run.summary(**bad)
    with pytest.raises(TypeError):
        run.summary([0.1])
    import pickle

    again = pickle.loads(pickle.dumps(run)).summary()
    np.testing.assert_array_equal(again.rated_torque_share, s.rated_torque_share)
    np.testing.assert_array_equal(again.gear_ratio, s.gear_ratio)


def test_a_motor_envelope_keeps_a_gear_ratio_that_turns_it():
    import pickle

    # The flywheel without its rotor: its envelope is all that makes it a motor.
    text = (EXAMPLES / "flywheel.toml").read_text().replace("motor_inertia = 1e-3\n", "")
    robot = scara.Robot.from_toml_str(text)
    with pytest.raises(scara.RobotError, match="never turns") as e:
        robot.replace_joint("hub", gear_ratio=0.0)
    assert (e.value.joint, e.value.joint_name, e.value.quantity) == (0, "hub", "motor_rated_torque")
    # Any other gear ratio keeps the envelope, which pickles with the robot.
    geared = pickle.loads(pickle.dumps(robot.replace_joint("hub", gear_ratio=5.0)))
    run = geared.prescribed(scara.ConstantAcceleration([0], [2], [-4]), 0.5, 1e-2)
    assert run.summary().gear_ratio[0] == 5.0 and run.summary().motor_rated_torque[0] == 0.05


def test_a_motor_given_to_a_joint_without_a_drive_is_a_direct_drive():
    run = scara.Robot.from_toml_str(LIMITED).prescribed(scara.ConstantAcceleration([0, 0], [1, -2], [3, 1]), 0.5, 1e-3)
    s = run.summary(motor_peak_torque=[1.0, np.nan])
    assert s.gear_ratio[0] == 1.0 and np.isnan(s.gear_ratio[1])
    assert s.peak_motor_torque[0] == s.peak_effort[0] and s.peak_motor_speed[0] == s.peak_velocity[0]
    assert s.peak_torque_exceeded[0] == (s.peak_effort[0] > 1.0)


def test_a_pickled_run_keeps_its_summary_and_title(seed):
    import pickle

    run = scara.Robot.from_toml_str(LIMITED).prescribed(scara.ConstantAcceleration([0, 0], [1, -2], [3, 1]), 0.5, 1e-2)
    again = pickle.loads(pickle.dumps(run))
    assert (again.robot_name, again.motion) == ("limited", "prescribed constant-acceleration motion")
    np.testing.assert_array_equal(again.summary().velocity_share, run.summary().velocity_share)


def test_a_forward_run_by_crba_and_by_aba_is_the_same_motion_and_auto_picks_by_size(puma):
    # A 9-joint chain of random links: ABA is the faster there, CRBA on the Puma's six.
    rng = np.random.default_rng(5)
    rows = [scara.Revolute(a=0.3, alpha=float(a), d=0.1, mass=2.0, com=(-0.1, 0.0, 0.0), inertia=(0.02, 0.03, 0.04))
            for a in rng.uniform(-1.5, 1.5, 9)]
    long_arm = scara.Robot.dh(rows, name="nine")
    for robot in (puma, long_arm):
        q0, qd0 = rng.uniform(-1, 1, robot.dof), rng.uniform(-1, 1, robot.dof)
        runs = {m: robot.simulate(q0, qd0, 0.1, 0.002, method=m).q for m in ("crba", "aba", "auto")}
        assert_close(runs["aba"], runs["crba"], 1e-9)
        assert not np.array_equal(runs["aba"], runs["crba"])
        np.testing.assert_array_equal(runs["auto"], runs["crba" if robot.dof <= 6 else "aba"])
        tau = rng.uniform(-1, 1, robot.dof)
        auto = robot.forward_dynamics(q0, qd0, tau, method="auto")
        np.testing.assert_array_equal(auto, robot.forward_dynamics(q0, qd0, tau, method="crba" if robot.dof <= 6 else "aba"))
    with pytest.raises(ValueError, match='method must be "crba", "aba" or "auto", not "fast"'):
        puma.simulate(np.zeros(6), np.zeros(6), 0.1, 0.01, method="fast")


def test_the_integrator_rule_is_the_one_the_cli_keeps(seed):
    # Tolerances belong to "dopri": given to a fixed-step integrator, they are a slip, as on the command line.
    with pytest.raises(scara.MotionError, match='they do not apply to "rk4"') as info:
        seed.simulate(SEED_Q0, SEED_QD0, 0.1, 0.05, integrator="rk4", rtol=1e-6)
    assert info.value.quantity == "integrator"
    with pytest.raises(scara.MotionError, match="atol is -1, but a tolerance must be a positive number") as info:
        seed.simulate(SEED_Q0, SEED_QD0, 0.1, 0.05, integrator="dopri", atol=-1.0)
    assert info.value.quantity == "atol"
