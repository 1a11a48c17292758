"""Trust at the boundary of the Python package: numbers that are not finite
(given or computed), inputs that are not real numbers, results too large for
memory, Ctrl-C during long calls, forked processes, and pickling."""

import concurrent.futures
import copy
import multiprocessing
import os
import pathlib
import pickle
import threading

import numpy as np
import pytest

import scara
from conftest import interrupted_after

EXAMPLES = pathlib.Path(__file__).resolve().parents[2] / "examples"
THREE = np.array([0.1, 0.2, 0.3])
SIX = np.linspace(0.1, 0.6, 6)

# Every method of Robot with the state arguments it takes (q, qd, third).
METHODS = {
    "rnea": 3,
    "lagrange": 3,
    "forward_dynamics": 3,
    "closed_form": 3,
    "mass_matrix": 1,
    "lagrange_terms": 2,
    "velocity_terms": 2,
    "gravity_torques": 1,
    "coriolis_matrix": 2,
    "kinetic_energy": 2,
    "potential_energy": 1,
    "forward_kinematics": 1,
    "tool_pose": 1,
    "jacobian": 1,
}


def call(robot, method, args):
    return getattr(robot, method)(*args[: METHODS[method]])


# ---------------------------------------------------------------- numbers


NON_FINITE = [np.nan, np.inf, -np.inf]


@pytest.mark.parametrize("method,argument", [(m, a) for m in sorted(METHODS) for a in range(METHODS[m])])
@pytest.mark.parametrize("bad", NON_FINITE)
def test_non_finite_inputs_raise_numerical_error_naming_the_joint(seed, method, bad, argument):
    args = [THREE.copy(), THREE.copy(), THREE.copy()]
    args[argument][1] = bad
    with pytest.raises(scara.NumericalError) as raised:
        call(seed, method, args)
    assert isinstance(raised.value, ValueError) and isinstance(raised.value, scara.ScaraError)
    assert raised.value.joint == 1 and raised.value.joint_name == "j2"
    assert 'joint "j2"' in str(raised.value) and "not a finite number" in str(raised.value)


def test_a_non_finite_value_in_a_batch_names_its_row_and_column(puma):
    q = np.zeros((100, 6))
    q[37, 4] = np.nan
    with pytest.raises(scara.NumericalError, match=r"q\[37, 4\]") as raised:
        puma.rnea(q, SIX, SIX)
    assert raised.value.quantity == "q" and raised.value.joint_name == "wrist_bend"
    with pytest.raises(scara.NumericalError, match="qd"):
        puma.rnea(SIX, [0, 0, 0, 0, 0, np.inf], SIX)


def test_a_non_finite_value_in_a_batch_split_across_threads_is_named_as_in_a_short_one(puma):
    # Long enough to be split across the cores, where each chunk checks its own rows.
    n = 20_000
    q, qd = np.zeros((n, 6)), np.zeros((n, 6))
    q[19_000, 2] = np.inf
    qd[3, 1] = np.nan
    # The first argument with a non-finite value is named, whichever chunk saw one first.
    with pytest.raises(scara.NumericalError, match=r"q\[19000, 2\] is inf") as raised:
        puma.rnea(q, qd, np.zeros((n, 6)))
    assert raised.value.quantity == "q" and raised.value.joint == 2
    q[19_000, 2] = 0.0
    with pytest.raises(scara.NumericalError, match=r"qd\[3, 1\] is NaN"):
        puma.forward_dynamics(q, qd, np.zeros((n, 6)))
    qd[3, 1] = 0.0
    assert np.isfinite(puma.rnea(q, qd, np.zeros((n, 6)))).all()


@pytest.mark.parametrize("bad", [[1j, 0, 0], np.array([1, 2, 3], dtype=complex), np.zeros((4, 3), np.complex64)])
def test_complex_inputs_raise_type_error_not_a_cast(seed, bad):
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no ComplexWarning either
        with pytest.raises(TypeError, match="complex"):
            seed.rnea(bad, THREE, THREE)
        with pytest.raises(TypeError, match="complex"):
            seed.mass_matrix(bad)


@pytest.mark.parametrize(
    "bad",
    [[1, None, 3], np.array([1.0, 2.0, object()], dtype=object), [0.5, "x", 1], [[0, 0, 0], [0, 0]]],
)
def test_object_and_mixed_inputs_are_refused(seed, bad):
    with pytest.raises((TypeError, ValueError)) as raised:
        seed.rnea(bad, THREE, THREE)
    assert not isinstance(raised.value, scara.NumericalError) or "not a finite" in str(raised.value)


def test_object_arrays_raise_type_error(seed):
    with pytest.raises(TypeError, match="object"):
        seed.gravity_torques(np.array([0.0, 1.0, None], dtype=object))
    with pytest.raises(TypeError):
        seed.gravity = np.array([0, 0, None], dtype=object)


def test_odd_but_real_inputs_are_read_as_float64(seed, rng):
    q = rng.uniform(-1, 1, (8, 3))
    expected = seed.rnea(q, q, q)
    assert np.array_equal(seed.rnea(np.asfortranarray(q), q, q), expected)
    assert np.array_equal(seed.rnea(q[::-1][::-1], q, q), expected)
    wide = np.zeros((8, 6))
    wide[:, ::2] = q
    assert np.array_equal(seed.rnea(wide[:, ::2], q, q), expected)  # strided
    assert np.array_equal(seed.rnea(q.tolist(), q, q), expected)
    ints = np.array([[1, 0, 0]], dtype=np.int32)
    assert np.array_equal(seed.rnea(ints, ints, ints), seed.rnea([[1.0, 0, 0]], [[1.0, 0, 0]], [[1.0, 0, 0]]))
    bools = np.array([True, False, True])
    assert np.array_equal(seed.rnea(bools, THREE, THREE), seed.rnea([1.0, 0.0, 1.0], THREE, THREE))
    f32 = q.astype(np.float32)
    assert np.array_equal(seed.rnea(f32, q, q), seed.rnea(f32.astype(np.float64), q, q))
    assert seed.rnea(np.zeros((0, 3)), THREE, THREE).shape == (0, 3)
    assert seed.mass_matrix(np.zeros((0, 3))).shape == (0, 3, 3)


@pytest.mark.parametrize("bad", [np.float64(1.0), np.array(1.0), np.zeros(300), np.zeros((2, 300)), np.zeros((2, 2, 3))])
def test_odd_shapes_raise_dimension_error(seed, bad):
    with pytest.raises(scara.DimensionError):
        seed.rnea(bad, THREE, THREE)


def test_a_huge_dof_mismatch_is_refused_before_any_copy(seed):
    # 2·10⁹ columns, broadcast from one value: a copy would take 16 GB.
    wide = np.broadcast_to(0.0, (2, 10**9))
    with pytest.raises(scara.DimensionError):
        seed.rnea(wide, THREE, THREE)
    with pytest.raises(scara.DimensionError):
        seed.simulate(np.broadcast_to(0.0, (10**9,)), THREE, 0.1, 0.01)


@pytest.mark.parametrize("bad", [np.nan, np.inf, 1j])
def test_gains_times_and_torques_are_checked_real_and_finite(seed, bad):
    error = TypeError if isinstance(bad, complex) else ValueError
    motion = seed.motion
    with pytest.raises(error):
        scara.ComputedTorque(motion, [1.0, bad, 1.0], 1.0)
    with pytest.raises(error):
        scara.ComputedTorque(motion, 1.0, np.array([1.0, 1.0, bad]))
    with pytest.raises(error):
        scara.RecordedTorque(np.array([0.0, bad]), np.zeros((2, 3)))
    with pytest.raises(error):
        scara.RecordedTorque([0.0, 1.0], np.array([[0.0, 0, 0], [0, bad, 0]]))
    with pytest.raises(error):
        scara.Samples(np.array([0.0, 0.5, bad]), np.zeros((3, 3)))
    with pytest.raises(error):
        scara.Waypoints([0.0, 1.0], np.array([[0.0, 0, 0], [bad, 0, 0]]))
    with pytest.raises(error):
        scara.ConstantAcceleration([0.0, bad], [0.0, 0.0], [0.0, 0.0])
    with pytest.raises(error):
        seed.simulate(np.array([0.0, bad, 0.0]), THREE, 0.1, 0.01)
    with pytest.raises(error):
        seed.simulate(THREE, THREE, 0.1, 0.01, torque=np.array([0.0, 0.0, bad]))
    with pytest.raises(error):
        motion.sample(np.array([0.0, bad]))
    with pytest.raises(error):
        seed.gravity = np.array([0.0, 0.0, bad])


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="FIFOs")
def test_a_robot_file_that_is_not_a_regular_file_is_refused(tmp_path):
    fifo = tmp_path / "robot.toml"
    os.mkfifo(fifo)
    with pytest.raises(scara.RobotFileError, match="not a regular file"):
        scara.Robot.from_toml(fifo)
    if os.path.exists("/dev/zero"):
        with pytest.raises(scara.RobotFileError, match="not a regular file"):
            scara.Robot.from_urdf("/dev/zero")


# Method, the argument that overflows, and the quantity the error names.
OVERFLOWS = [
    ("rnea", "tau"),
    ("lagrange", "tau"),
    ("velocity_terms", "velocity terms"),
    ("lagrange_terms", None),
    ("forward_dynamics", "qdd"),
    ("kinetic_energy", "kinetic energy"),
]


@pytest.mark.parametrize("method,quantity", OVERFLOWS)
def test_overflowing_states_raise_numerical_error_not_inf(puma, method, quantity):
    huge = np.full(6, 1e155)
    with pytest.raises(scara.NumericalError, match="not a finite number") as raised:
        call(puma, method, [SIX, huge, SIX])
    if quantity is not None:
        assert raised.value.quantity == quantity
    if method != "forward_dynamics":
        # Forward dynamics finds the overflow in its own solve; the other
        # results are checked where they leave the core.
        assert "overflowed" in str(raised.value)
    # A batch names the state.
    q = np.zeros((5, 6))
    qd = np.zeros((5, 6))
    qd[3] = 1e155
    with pytest.raises(scara.NumericalError, match="state 3 of the batch"):
        call(puma, method, [q, qd, q])


def huge_robot(mass="1e300", inertia="1e308"):
    return scara.Robot.from_toml_str(
        f"""
name = "huge"
convention = "urdf"
[[joints]]
name = "a"
type = "revolute"
xyz = [0, 0, 0]
rpy = [0, 0, 0]
axis = [0, 0, 1]
mass = {mass}
com = [1e10, 0, 0]
inertia = [{inertia}, {inertia}, {inertia}, 0, 0, 0]
[[joints]]
name = "b"
type = "revolute"
xyz = [1, 0, 0]
rpy = [0, 0, 0]
axis = [0, 1, 0]
mass = {mass}
com = [1e10, 0, 0]
inertia = [{inertia}, {inertia}, {inertia}, 0, 0, 0]
"""
    )


@pytest.mark.parametrize("method", ["mass_matrix", "rnea", "lagrange", "gravity_torques", "lagrange_terms"])
def test_robots_with_overflowing_parameters_raise_numerical_error(method):
    robot = huge_robot()
    two = np.array([0.3, 0.4])
    with pytest.raises(scara.NumericalError) as raised:
        call(robot, method, [two, two, two])
    assert raised.value.joint in (0, 1) and raised.value.joint_name in ("a", "b")
    assert f'joint "{raised.value.joint_name}"' in str(raised.value)


def test_the_sentence_of_a_result_is_the_cli_s_core_sentence(puma):
    with pytest.raises(scara.NumericalError) as raised:
        puma.rnea(SIX, np.full(6, 1e155), SIX)
    joint = raised.value.joint_name
    assert str(raised.value).startswith(f'joint "{joint}": tau is not a finite number')


def test_a_diverging_simulation_raises_with_time_and_step(puma):
    with pytest.raises(scara.NumericalError, match=r"diverged at t = .* s with a step of 0.01 s"):
        puma.simulate(np.zeros(6), np.full(6, 1e150), 1.0, 0.01)
    # A torque this large overflows q̈ at the start already.
    with pytest.raises(scara.NumericalError, match="qdd is not a finite number"):
        puma.simulate(np.zeros(6), np.zeros(6), 1.0, 0.01, torque=np.full(6, 1e306), integrator="euler")


def test_a_prescribed_run_that_overflows_raises(puma):
    motion = scara.ConstantAcceleration(np.zeros(6), np.full(6, 1e160), np.zeros(6))
    with pytest.raises(scara.NumericalError, match=r"at t = .* s: joint .* is not a finite number") as raised:
        puma.prescribed(motion, 1.0, 0.1)
    assert raised.value.joint_name in puma.joint_names


def test_numerical_error_is_exported_and_documented():
    assert scara.NumericalError.__module__ == "scara"
    assert issubclass(scara.NumericalError, ValueError)
    assert issubclass(scara.NumericalError, scara.ScaraError)
    assert "NumericalError" in scara.__all__
    stub = pathlib.Path(scara.__file__).with_name("_core.pyi").read_text(encoding="utf-8")
    assert "class NumericalError" in stub
    readme = pathlib.Path(__file__).resolve().parents[2] / "crates" / "scara-py" / "README.md"
    assert "NumericalError" in readme.read_text(encoding="utf-8")


# ---------------------------------------------------- resources and signals


def test_a_result_too_large_for_memory_raises_memory_error(puma):
    huge = np.broadcast_to(np.zeros(6), (10**10, 6))
    for method in ["mass_matrix", "rnea", "lagrange_terms", "forward_kinematics", "jacobian"]:
        with pytest.raises(MemoryError, match=r"\(10000000000, ") as raised:
            call(puma, method, [huge, SIX, SIX])
        assert "GB" in str(raised.value)


def test_a_copy_too_large_for_memory_raises_memory_error(puma):
    # A broadcast view of one row that would need a copy of 10^11 rows.
    huge = np.broadcast_to(np.zeros(6), (10**11, 6))
    with pytest.raises(MemoryError):
        puma.gravity_torques(huge)
    with pytest.raises(MemoryError):
        scara.ConstantAcceleration([0.0] * 6, [0.0] * 6, [1.0] * 6).sample(np.broadcast_to(0.0, (10**12,)))


def test_sampling_a_motion_at_too_many_times_raises_memory_error():
    motion = scara.ConstantAcceleration([0.0] * 6, [0.0] * 6, [1.0] * 6)
    times = np.broadcast_to(0.5, (10**9 * 50,))
    with pytest.raises(MemoryError, match="samples of"):
        motion.sample(times)


def test_no_panic_exception_escapes(puma):
    # Every huge or odd call above raises an Exception, never pyo3's
    # PanicException (a BaseException that `except Exception` misses).
    for args in ([np.broadcast_to(np.zeros(6), (10**10, 6))], [np.zeros((3, 0))], [np.zeros((0, 6))]):
        try:
            puma.mass_matrix(*args)
        except Exception:
            pass


@pytest.mark.skipif(os.name != "posix", reason="SIGINT to oneself")
def test_ctrl_c_interrupts_a_long_batch_within_a_second(puma):
    q = np.zeros((20_000_000, 6))
    assert interrupted_after(0.3, lambda: puma.lagrange(q, q, q)) < 1.0
    assert interrupted_after(0.3, lambda: puma.rnea(q, q, q)) < 1.0


@pytest.mark.skipif(os.name != "posix", reason="SIGINT to oneself")
def test_ctrl_c_interrupts_a_long_simulation_within_a_second(seed):
    # 2·10⁷ samples: tens of seconds of work.
    assert interrupted_after(0.3, lambda: seed.simulate(np.zeros(3), np.zeros(3), 2000.0, 1e-4)) < 1.0
    assert interrupted_after(0.3, lambda: seed.prescribed(seed.motion, 2000.0, 1e-4)) < 1.0


def test_threads_calling_concurrently_agree(puma, rng):
    q = rng.uniform(-1, 1, (5000, 6))
    expected = puma.rnea(q, q, q)
    results = [None] * 8

    def work(i):
        results[i] = puma.rnea(q, q, q)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(8)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(timeout=60)
    assert all(np.array_equal(r, expected) for r in results)


# ------------------------------------------------------------- processes


def rnea_chunk(payload):
    robot, q = payload
    return robot.rnea(q, q, q)


@pytest.mark.parametrize("method", ["fork", "spawn"])
def test_a_process_pool_computes_batches_as_one_call_does(puma, rng, method):
    if method not in multiprocessing.get_all_start_methods():
        pytest.skip(f"no {method} on this platform")
    q = rng.uniform(-1, 1, (40_000, 6))
    whole = puma.rnea(q, q, q)  # the parent's thread pool is used first
    chunks = np.array_split(q, 4)
    context = multiprocessing.get_context(method)
    pool = concurrent.futures.ProcessPoolExecutor(max_workers=2, mp_context=context)
    try:
        parts = list(pool.map(rnea_chunk, [(puma, c) for c in chunks], timeout=60))
    except BaseException:
        # A deadlocked child fails the test rather than hang it at shutdown.
        for process in list(getattr(pool, "_processes", {}).values()):
            process.kill()
        pool.shutdown(wait=False, cancel_futures=True)
        raise
    pool.shutdown()
    assert np.array_equal(np.concatenate(parts), whole)


# --------------------------------------------------------------- pickling


def robots():
    yield scara.Robot.seed_scara()
    yield scara.Robot.puma560()
    for path in sorted(EXAMPLES.glob("*.toml")):
        yield scara.Robot.from_toml(path)
    for path in sorted(EXAMPLES.glob("*.urdf")):
        yield scara.Robot.from_urdf(path)
    moon = scara.Robot.puma560()
    moon.gravity = (0.1, 0.2, -1.62)
    yield moon


@pytest.mark.parametrize("robot", list(robots()), ids=lambda r: r.name)
def test_a_robot_round_trips_through_pickle_bit_for_bit(robot, rng):
    again = pickle.loads(pickle.dumps(robot))
    assert again == robot and again is not robot
    assert (again.name, again.joint_names, again.joint_types) == (robot.name, robot.joint_names, robot.joint_types)
    assert np.array_equal(again.gravity, robot.gravity)
    q, qd, qdd = (rng.uniform(-1, 1, (50, robot.dof)) for _ in range(3))
    assert np.array_equal(again.rnea(q, qd, qdd), robot.rnea(q, qd, qdd))
    assert np.array_equal(again.rnea(q, qd, qdd, friction=False), robot.rnea(q, qd, qdd, friction=False))
    assert np.array_equal(again.mass_matrix(q), robot.mass_matrix(q))
    assert np.array_equal(again.forward_kinematics(q), robot.forward_kinematics(q))
    assert np.array_equal(again.tool_pose(q), robot.tool_pose(q))
    if robot.state is None:
        assert again.state is None
    else:
        assert all(np.array_equal(a, b) for a, b in zip(again.state, robot.state))
    assert (again.motion is None) == (robot.motion is None)
    if robot.motion is not None:
        t = np.linspace(0, 1, 7)
        assert all(np.array_equal(a, b) for a, b in zip(again.motion.sample(t), robot.motion.sample(t)))
    for copied in (copy.copy(robot), copy.deepcopy(robot)):
        assert copied == robot
        assert np.array_equal(copied.rnea(q, qd, qdd), robot.rnea(q, qd, qdd))


def test_robots_that_differ_compare_unequal():
    a, b = scara.Robot.puma560(), scara.Robot.puma560()
    assert a == b
    b.gravity = (0, 0, -9.8)
    assert a != b
    assert a != scara.Robot.seed_scara()
    assert a != "puma560"


def motions():
    yield scara.ConstantAcceleration([0.0, 0.1], [0.5, 0.25], [1.0, -1.0])
    times = [0.0, 0.4, 1.0]
    q = [[0.0, 0.0], [0.5, -0.2], [1.0, 0.3]]
    yield scara.Waypoints(times, q)
    yield scara.Waypoints(times, q, qd=[[0, 0], [1, 1], [0, 0]], interpolation="cubic")
    yield scara.Waypoints(times, q, qd=[[0, 0], [1, 1], [0, 0]], qdd=[[0, 0], [2, 1], [0, 0]])
    yield scara.Samples(np.linspace(0, 1, 11), np.sin(np.linspace(0, 1, 22)).reshape(11, 2))
    yield scara.Samples(times, q, qd=[[0, 0], [1, 1], [0, 0]])


@pytest.mark.parametrize("motion", list(motions()), ids=repr)
def test_motions_round_trip_through_pickle_and_copy(motion):
    t = np.linspace(-0.5, 1.5, 41)
    for again in (pickle.loads(pickle.dumps(motion)), copy.copy(motion), copy.deepcopy(motion)):
        assert type(again) is type(motion) and repr(again) == repr(motion)
        assert all(np.array_equal(a, b) for a, b in zip(again.sample(t), motion.sample(t)))


def test_torque_inputs_round_trip_through_pickle(seed):
    run = seed.prescribed(seed.motion, 0.25, 0.01)
    recorded = scara.RecordedTorque(run.t, run.tau)
    model = scara.Robot.seed_scara()
    model.gravity = (0, 0, -9.0)
    computed = scara.ComputedTorque(seed.motion, [100.0, 100.0, 100.0], 20.0, model=model)
    plain = scara.ComputedTorque(seed.motion, 4.0, 4.0)
    q0, qd0 = seed.state[0], seed.state[1]
    for torque in (recorded, computed, plain):
        expected = seed.simulate(q0, qd0, 0.25, 0.01, torque=torque)
        for again in (pickle.loads(pickle.dumps(torque)), copy.copy(torque), copy.deepcopy(torque)):
            assert type(again) is type(torque) and repr(again) == repr(torque)
            got = seed.simulate(q0, qd0, 0.25, 0.01, torque=again)
            assert np.array_equal(got.q, expected.q) and np.array_equal(got.tau, expected.tau)


def test_results_round_trip_through_pickle(seed, puma):
    prescribed = seed.prescribed(seed.motion, 0.25, 0.01)
    other = puma.prescribed(scara.ConstantAcceleration(np.zeros(6), np.zeros(6), np.ones(6)), 0.1, 0.01)
    simulated = seed.simulate(seed.state[0], seed.state[1], 0.2, 0.01, integrator="dopri")
    for result in (prescribed, other, simulated):
        for again in (pickle.loads(pickle.dumps(result)), copy.copy(result), copy.deepcopy(result)):
            assert type(again) is type(result) and repr(again) == repr(result)
            for name in ("t", "q", "qd", "qdd", "tau"):
                assert np.array_equal(getattr(again, name), getattr(result, name))
            assert again.joint_names == result.joint_names and again.joint_types == result.joint_types
    again = pickle.loads(pickle.dumps(prescribed))
    assert np.array_equal(again.tau_lagrange, prescribed.tau_lagrange)
    assert np.array_equal(again.tau_closed_form, prescribed.tau_closed_form)
    assert pickle.loads(pickle.dumps(other)).tau_closed_form is None
    again = pickle.loads(pickle.dumps(simulated))
    assert (again.steps, again.rejected, again.evaluations) == (
        simulated.steps,
        simulated.rejected,
        simulated.evaluations,
    )


def random_pose(rng):
    """A 4×4 pose of a random rotation matrix: no roll-pitch-yaw angles of
    floats rebuild some of them exactly, so a robot file states them by quaternion."""
    q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    pose = np.eye(4)
    pose[:3, :3] = q * np.sign(np.linalg.det(q))
    pose[:3, 3] = rng.uniform(-1, 1, 3)
    return pose


def random_robots(rng, count):
    """Random robots built in Python: DH rows of both conventions, drives,
    friction, limits, links, bases and tools turned by rotation matrices,
    payloads and gravity."""
    for k in range(count):
        rows = []
        for i in range(int(rng.integers(1, 6))):
            theta, d, a, alpha, offset = rng.uniform(-3, 3, 5)
            if rng.random() < 0.7:
                kind, placement = scara.Revolute, dict(d=d, a=a, alpha=alpha, offset=offset)
            else:
                kind, placement = scara.Prismatic, dict(theta=theta, a=a, alpha=alpha, offset=offset)
            rows.append(kind(
                **placement, name=f"joint {i} of {k}", mass=rng.uniform(0, 3),
                com=rng.uniform(-0.5, 0.5, 3), inertia=tuple(rng.uniform(0.1, 0.2, 3)) + (0.0, 0.0, 0.0),
                viscous=rng.uniform(0, 1), coulomb=(rng.uniform(0, 1), -rng.uniform(0, 1)),
                armature=rng.uniform(0, 0.1), gear_ratio=rng.uniform(-100, 100), motor_inertia=rng.uniform(0, 1e-3),
                qlim=(-rng.uniform(0, 3), rng.uniform(0, 3)), velocity_limit=rng.uniform(0, 5),
            ))
        build = scara.Robot.dh if k % 2 == 0 else scara.Robot.mdh
        robot = build(rows, name=f"random {k}", gravity=rng.uniform(-10, 10, 3), base=random_pose(rng),
                      tool=random_pose(rng))
        if k % 3 == 0:
            robot = robot.with_payload(rng.uniform(0, 2), tuple(rng.uniform(-0.1, 0.1, 3)), (0.01, 0.01, 0.01, 0, 0, 0))
        yield robot


def test_random_robots_round_trip_through_pickle_and_their_robot_file_bit_for_bit(rng):
    for robot in random_robots(rng, 60):
        for again in (pickle.loads(pickle.dumps(robot)), scara.Robot.from_toml_str(robot.to_toml())):
            assert again == robot, robot.to_toml()
            assert np.array_equal(again.base, robot.base) and np.array_equal(again.tool, robot.tool)
            assert again.convention == robot.convention
            assert [j.dh for j in again.joints] == [j.dh for j in robot.joints]


def test_a_robot_pickles_as_its_robot_file():
    robot = scara.Robot.from_urdf(EXAMPLES / "gripper.urdf")
    make, (state,) = robot.__reduce__()
    text, form, warnings_, physical = state
    assert form == "urdf" and text == robot.to_toml().replace("scara Python to_toml", "scara pickle")
    assert isinstance(warnings_, list) and isinstance(physical, list)
    again = make(state)
    assert again == robot and again.frames == robot.frames
    # The format it came from is the pickle's: a robot of another format is another robot.
    assert make((text, "toml", warnings_, physical)) != robot


def test_a_robot_pickled_by_scara_0_1_is_refused():
    old = (3, "seed", ["j1"], "toml", [], ([0.0, 0.0, -9.81],), None, None, None, [], [])
    with pytest.raises(ValueError, match="not a pickled scara.Robot: expected .*scara 0.1 does not load"):
        scara.Robot._from_pickle(old)
    with pytest.raises(ValueError, match="not a pickled scara.Robot"):
        scara.Robot._from_pickle("name = 'x'")


def tampered(state, index, value):
    """The pickled form `state` with field `index` replaced."""
    return tuple(value if k == index else v for k, v in enumerate(state))


def tampered_text(state, old, new):
    """The pickled form `state` with `old` replaced by `new` in its robot file."""
    assert old in state[0], state[0]
    return (state[0].replace(old, new, 1),) + tuple(state[1:])


@pytest.mark.parametrize(
    "change, words",
    [
        (lambda s: tampered_text(s, 'name = "j2"', 'name = "j1"'), r'joint 2 is named "j1" .* as joint 1'),
        (lambda s: tampered_text(s, 'name = "j2"', 'name = ""'), "is empty"),
        (lambda s: tampered_text(s, 'name = "seed-scara"', 'name = "a\\u202eb"'), "the robot's name"),
        (lambda s: tampered_text(s, "mass = 1.0\n", "mass = 1.0\nmotor_inertia = -1.0\n"), "motor_inertia is -1"),
        (lambda s: tampered_text(s, "mass = 1.0\n", "mass = 1.0\nbogus = 1\n"), "unknown key `bogus`"),
        (lambda s: tampered_text(s, "mass = ", "mass = -"), "mass is -"),
        (lambda s: tampered_text(s, "gravity = [", "gravity = [nan, "), "gravity has 4 numbers"),
        (lambda s: tampered_text(s, "[[joints]]", "tool = { quat = [2.0, 0.0, 0.0, 0.0] }\n[[joints]]"), "unit quaternion"),
        (lambda s: tampered_text(s, "[state]\nq = [", "[state]\nq = [0.0, "), "state q has 4 numbers, expected 3"),
        (lambda s: tampered_text(s, "[[joints]]", "[[frames]]\nname = \"f\"\nlink = \"j7\"\n\n[[joints]]"),
         'link "j7" is not a joint'),
        (lambda s: tampered_text(s, "[[joints]]", "[[joints"), "line"),
        (lambda s: (s[0], "sdf") + tuple(s[2:]), 'format "sdf"'),
        (lambda s: (s[0], "toml", "not a list", s[3]), "expected"),
    ],
)
def test_a_tampered_robot_pickle_is_refused_not_loaded(change, words):
    state = scara.Robot.seed_scara().__reduce__()[1][0]
    assert scara.Robot._from_pickle(state) == scara.Robot.seed_scara()
    with pytest.raises(ValueError, match=f"not a pickled scara.Robot: .*{words}"):
        scara.Robot._from_pickle(change(state))


def test_a_robot_pickle_whose_motion_drives_other_joints_is_refused():
    robot = scara.Robot.seed_scara()
    assert robot.motion is not None and robot.motion.dof == 3
    state = robot.__reduce__()[1][0]
    text = state[0]
    motion = text[text.index("[motion]"):]
    for wrong in (
        'type = "constant-acceleration"\nq0 = [0.0, 0.0]\n',
        'type = "samples"\ntimes = [0.0, 1.0]\nq = [[], []]\n',
        'type = "cubic"\ntimes = [0.0, 1.0]\nq = [[0.0, 0.0, 0.0, 0.0], [1.0, 1.0, 1.0, 1.0]]\n',
    ):
        bad = (text.replace(motion, "[motion]\n" + wrong),) + tuple(state[1:])
        with pytest.raises(ValueError, match=r"not a pickled scara.Robot: .*motion q0? ?(row 1 )?has \d numbers?, expected 3"):
            scara.Robot._from_pickle(bad)


def test_a_robot_with_a_sampled_motion_pickles_with_its_samples(tmp_path):
    samples = tmp_path / "samples.csv"
    samples.write_text("t,q_a\n0,0\n0.5,0.25\n1,1\n")
    robot_file = tmp_path / "arm.toml"
    robot_file.write_text('[[joints]]\nname = "a"\na = 1.0\nmass = 1.0\n[motion]\ntype = "samples"\nfile = "samples.csv"\n')
    robot = scara.Robot.from_toml(robot_file)
    samples.unlink()
    again = pickle.loads(pickle.dumps(robot))
    assert again == robot
    t = np.linspace(0, 1, 9)
    assert all(np.array_equal(a, b) for a, b in zip(again.motion.sample(t), robot.motion.sample(t)))


def test_to_toml_keeps_the_robots_motion():
    for robot in (scara.Robot.seed_scara(), scara.Robot.from_toml(EXAMPLES / "puma560.toml")):
        assert robot.motion is not None
        again = scara.Robot.from_toml_str(robot.to_toml())
        assert again.motion is not None and again.motion.dof == robot.dof
        t = np.linspace(0, 1, 9)
        assert all(np.array_equal(a, b) for a, b in zip(again.motion.sample(t), robot.motion.sample(t)))


@pytest.mark.parametrize(
    "motion",
    [
        scara.ConstantAcceleration([], [], []),
        scara.Samples(np.linspace(0, 1, 5), np.zeros((5, 0))),
        scara.Waypoints([0.0, 0.5, 1.0], np.zeros((3, 0))),
        scara.Waypoints([0.0, 0.5, 1.0], np.zeros((3, 0)), qd=np.zeros((3, 0)), qdd=np.zeros((3, 0))),
    ],
    ids=repr,
)
def test_motions_of_no_joints_round_trip_through_pickle(motion):
    again = pickle.loads(pickle.dumps(motion))
    assert type(again) is type(motion) and again.dof == 0 and repr(again) == repr(motion)
    t = np.linspace(0, 1, 4)
    assert all(np.array_equal(a, b) for a, b in zip(again.sample(t), motion.sample(t)))


def test_a_tampered_run_pickle_is_refused_not_loaded(seed):
    simulated = seed.simulate(seed.state[0], seed.state[1], 0.2, 0.01)
    make, (state, *counts) = simulated.__reduce__()
    for index, value, words in [
        (1, np.zeros((3, 3)), r"q has shape \(3, 3\), not \(21, 3\)"),
        (0, np.full(21, np.nan), "t holds a number that is not finite"),
        (4, np.zeros(21), "tau is not 2-D"),
        (6, ["revolute"], "3 joint names, 1 types"),
    ]:
        with pytest.raises(ValueError, match=words):
            make(tampered(state, index, value), *counts)
    prescribed = seed.prescribed(seed.motion, 0.25, 0.01, methods="all")
    make, (state, lagrange, closed_form) = prescribed.__reduce__()
    with pytest.raises(ValueError, match="tau_lagrange has shape"):
        make(state, lagrange[:3], closed_form)


def far_robot():
    """Two joints 1.7e308 m apart each: the second link's frame is past float64."""
    joint = """
[[joints]]
name = "{name}"
type = "revolute"
xyz = [1.7e308, 0, 0]
rpy = [0, 0, 0]
axis = [0, 0, 1]
mass = 1.0
com = [0, 0, 0]
inertia = [0.1, 0.1, 0.1, 0, 0, 0]
"""
    text = 'name = "far"\nconvention = "urdf"\n' + joint.format(name="a") + joint.format(name="b")
    return scara.Robot.from_toml_str(text)


@pytest.mark.parametrize(
    "method,quantity,joint_name", [("forward_kinematics", "pose", "b"), ("tool_pose", "pose", None), ("jacobian", "Jacobian", None)]
)
def test_kinematics_past_float64_raise_numerical_error(method, quantity, joint_name):
    robot = far_robot()
    with pytest.raises(scara.NumericalError, match="not a finite number") as raised:
        getattr(robot, method)([0.0, 0.0])
    assert raised.value.quantity == quantity
    if joint_name is not None:
        assert raised.value.joint_name == joint_name
