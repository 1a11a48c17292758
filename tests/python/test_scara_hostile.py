"""Hostile inputs to the Python surface: fake toolbox robots whose attributes
raise, endless iterables of rows, `out=` arrays that share memory with an
input through another base object, requests too large for a process memory
limit, absurd thread counts, long runs interrupted by Ctrl-C, and messages
that must name what is wrong. Each test is a reproducer of a failure: it
fails on a tree without the fix."""

import itertools
import os
import subprocess
import sys
import textwrap
import time
import warnings

import numpy as np
import pytest

import scara
from conftest import interrupted_after, random_states

posix = pytest.mark.skipif(os.name != "posix", reason="signals and resource limits")


def quiet_puma():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", scara.PhysicalConsistencyWarning)
        return scara.Robot.puma560()


def run_python(code, *, memory=None, env=None, timeout=120):
    """Runs `code` in a fresh interpreter, its address space limited to
    `memory` bytes if given: (return code, stdout, stderr)."""
    prelude = ""
    if memory is not None:
        prelude = f"import resource\nresource.setrlimit(resource.RLIMIT_AS, ({memory}, {memory}))\n"
    child_env = dict(os.environ, **(env or {}))
    tests = os.path.dirname(__file__)
    child_env["PYTHONPATH"] = os.pathsep.join(p for p in [tests, child_env.get("PYTHONPATH", "")] if p)
    done = subprocess.run(
        [sys.executable, "-c", prelude + textwrap.dedent(code)],
        capture_output=True,
        text=True,
        env=child_env,
        timeout=timeout,
    )
    return done.returncode, done.stdout, done.stderr


# --- Robot.from_rtb and pose arguments: only a missing attribute is missing ---


class Trouble(Exception):
    """An exception a fake object's property raises."""


class FakeLink:
    """The attributes of a toolbox RevoluteDH that Robot.from_rtb reads."""

    isrevolute = True
    isprismatic = False
    flip = False
    d, a, alpha, theta, offset = 0.1, 0.3, 0.2, 0.0, 0.0
    qlim = None
    m = 2.0
    r = [0.1, 0.0, 0.0]
    I = [0.02, 0.03, 0.04]  # noqa: E741 (the toolbox's name)
    G, Jm, B, Tc = 1.0, 0.0, 0.0, [0.0, 0.0]
    name = "shoulder"


class FakeRobot:
    """The attributes of a toolbox DHRobot that Robot.from_rtb reads."""

    mdh = False
    gravity = [0.0, 0.0, -9.81]
    base = None
    tool = None
    name = "fake"

    def __init__(self, links=None):
        self.links = [FakeLink()] if links is None else links


def raising(cls, attribute, exception):
    """A subclass of `cls` whose `attribute` raises `exception`."""

    def get(self):
        raise exception

    return type(cls.__name__, (cls,), {attribute: property(get)})


def test_a_fake_toolbox_robot_reads_as_given():
    robot = scara.Robot.from_rtb(FakeRobot())
    assert robot.name == "fake" and robot.joint_names == ["shoulder"]
    assert robot.joints[0].link.mass == 2.0


LINK_ATTRIBUTES = ["isprismatic", "d", "a", "alpha", "theta", "offset", "qlim", "m", "r", "I", "G", "Jm", "B", "Tc", "name"]


@pytest.mark.parametrize("attribute", LINK_ATTRIBUTES)
@pytest.mark.parametrize("exception", [Trouble("the link's own bug"), MemoryError(), KeyboardInterrupt()],
                         ids=["error", "MemoryError", "KeyboardInterrupt"])
def test_a_link_attribute_that_raises_is_raised_not_taken_as_missing(attribute, exception):
    link = raising(FakeLink, attribute, exception)()
    with pytest.raises(type(exception)):
        scara.Robot.from_rtb(FakeRobot([link]))


@pytest.mark.parametrize("attribute", ["links", "mdh", "gravity", "base", "tool", "name"])
@pytest.mark.parametrize("exception", [Trouble("the robot's own bug"), MemoryError(), KeyboardInterrupt()],
                         ids=["error", "MemoryError", "KeyboardInterrupt"])
def test_a_robot_attribute_that_raises_is_raised_not_taken_as_missing(attribute, exception):
    fake = raising(FakeRobot, attribute, exception)
    robot = fake.__new__(fake)
    if attribute != "links":
        robot.__dict__["links"] = [FakeLink()]
    with pytest.raises(type(exception)):
        scara.Robot.from_rtb(robot)


def test_a_missing_attribute_still_takes_its_default():
    class Bare:
        isrevolute = True

    class BareRobot:
        links = [Bare()]

    robot = scara.Robot.from_rtb(BareRobot())
    assert robot.name == "robot" and robot.joints[0].link.mass == 0.0
    np.testing.assert_array_equal(robot.gravity, [0.0, 0.0, -9.81])


@pytest.mark.parametrize("argument", ["base", "tool"])
def test_a_pose_whose_A_raises_is_raised(argument):
    class Pose:
        @property
        def A(self):
            raise Trouble("SE3 failed")

    with pytest.raises(Trouble, match="SE3 failed"):
        scara.Robot.dh([scara.Revolute(a=1.0)], **{argument: Pose()})
    # An object with no `.A` at all is read as an array, as before.
    with pytest.raises(scara.DimensionError):
        scara.Robot.dh([scara.Revolute(a=1.0)], **{argument: [1.0, 2.0]})


# --- endless iterables stop at the joint capacity ---


@posix
@pytest.mark.parametrize("maker", ["dh", "mdh", "from_rtb"])
def test_an_endless_iterable_of_rows_stops_at_the_capacity(maker):
    # In a child limited to 2 GB: a loop that never stops must not take the machine.
    code = f"""
        import itertools, scara
        from test_scara_hostile import FakeRobot, FakeLink
        try:
            if {maker!r} == "from_rtb":
                scara.Robot.from_rtb(FakeRobot(itertools.repeat(FakeLink())))
            else:
                scara.Robot.{maker}(itertools.repeat(scara.Revolute(a=0.1)))
        except ValueError as e:
            print("ValueError:", e)
        """
    code_rc, out, err = run_python(code, memory=2 << 30, timeout=60)
    assert code_rc == 0, err
    assert f"more than {scara.CAPACITY} joints" in out and "scara.CAPACITY" in out


def test_a_table_of_exactly_the_capacity_is_a_robot():
    rows = itertools.repeat(scara.Revolute(a=0.01, mass=0.1, inertia=[1e-3] * 3), scara.CAPACITY)
    assert scara.Robot.dh(rows).dof == scara.CAPACITY


# --- out= sharing memory with an input through another base object ---


def shifted_views(n, width, per_state):
    """q (n, 6) and out (n, *per_state) on one buffer through two separate
    `numpy.frombuffer` objects, out one state behind q: writing state k of
    out overwrites state k + 1 of q before it is read."""
    size = n * int(np.prod(per_state))
    buffer = bytearray(8 * (size + width))
    q = np.frombuffer(buffer, dtype=np.float64, count=n * 6).reshape(n, 6)
    out = np.frombuffer(buffer, dtype=np.float64, count=size, offset=8 * width).reshape(n, *per_state)
    assert q.base is not out.base and np.shares_memory(q, out)
    return q, out


@pytest.mark.parametrize("n", [1000, 5000])
def test_an_out_sharing_memory_with_the_states_through_another_base_gives_the_same_numbers(rng, n):
    puma = quiet_puma()
    states = rng.uniform(-1, 1, (n, 6))
    expected = puma.rnea(states, states, states)
    q, out = shifted_views(n, 6, (6,))
    q[...] = states
    assert puma.rnea(q, q, q, out=out) is out
    np.testing.assert_array_equal(out, expected)

    expected = puma.mass_matrix(states)
    q, out = shifted_views(n, 6, (6, 6))
    q[...] = states
    puma.mass_matrix(q, out=out)
    np.testing.assert_array_equal(out, expected)


def test_an_out_sharing_memory_with_a_wrench_through_another_base_gives_the_same_numbers(rng):
    puma = quiet_puma()
    n = 500
    q, qd, qdd = random_states(rng, puma, n)
    wrenches = rng.uniform(-5, 5, (n, 6))
    expected = puma.rnea(q, qd, qdd, tool_wrench=wrenches)
    buffer = bytearray(8 * n * 6 + 48)
    w = np.frombuffer(buffer, dtype=np.float64, count=n * 6).reshape(n, 6)
    out = np.frombuffer(buffer, dtype=np.float64, count=n * 6, offset=48).reshape(n, 6)
    w[...] = wrenches
    puma.rnea(q, qd, qdd, tool_wrench=w, out=out)
    np.testing.assert_array_equal(out, expected)


def test_an_out_apart_from_the_states_on_one_buffer_is_written_in_place(rng):
    # Two halves of one buffer: no overlap, so no copy is needed, and the numbers are the same.
    puma = quiet_puma()
    states = rng.uniform(-1, 1, (100, 6))
    buffer = bytearray(8 * 1200)
    q = np.frombuffer(buffer, dtype=np.float64, count=600).reshape(100, 6)
    out = np.frombuffer(buffer, dtype=np.float64, count=600, offset=4800).reshape(100, 6)
    q[...] = states
    puma.rnea(q, q, q, out=out)
    np.testing.assert_array_equal(out, puma.rnea(states, states, states))
    np.testing.assert_array_equal(q, states)


# --- memory limits ---


@posix
@pytest.mark.parametrize("sampler", ["motion", "excitation"])
def test_sampling_past_a_process_memory_limit_raises_memory_error(sampler):
    # 5·10⁷ times of 6 joints: three arrays of 2.4 GB, in a process limited to 3 GB.
    code = f"""
        import numpy as np, scara
        if {sampler!r} == "motion":
            m = scara.ConstantAcceleration(np.zeros(6), np.ones(6), np.ones(6))
        else:
            m = scara.excitation(scara.Robot.seed_scara(), period=2.0, harmonics=2, seed=1, evaluations=50)
        t = np.broadcast_to(0.5, (50_000_000,))
        try:
            m.sample(t)
        except MemoryError as e:
            print("MemoryError:", e)
        print(m.sample(np.array([0.0, 0.5]))[0].shape)
        """
    code_rc, out, err = run_python(code, memory=3 << 30)
    assert code_rc == 0, err
    assert "MemoryError: " in out and "50000000 times" in out
    assert out.strip().endswith(")")


# --- threads ---


@posix
@pytest.mark.parametrize("asked", ["100000", "30000"])
def test_rayon_num_threads_past_reason_is_capped_and_said(asked):
    code = """
        import time, warnings, numpy as np, scara
        warnings.simplefilter("ignore", scara.PhysicalConsistencyWarning)
        robot = scara.Robot.puma560()
        q = np.random.default_rng(1).uniform(-1, 1, (100_000, 6))
        started = time.monotonic()
        with warnings.catch_warnings(record=True) as seen:
            warnings.simplefilter("always")
            tau = robot.rnea(q, q, q)
            robot.rnea(q, q, q)
        print("took", time.monotonic() - started)
        print("warned", [str(w.message) for w in seen if w.category is RuntimeWarning])
        threads = [l for l in open("/proc/self/status") if l.startswith("Threads:")][0].split()[1]
        print("threads", threads)
        np.testing.assert_array_equal(tau[:10], robot.rnea(q[:10], q[:10], q[:10]))
        """
    code_rc, out, err = run_python(code, env={"RAYON_NUM_THREADS": asked}, memory=8 << 30, timeout=60)
    assert code_rc == 0, err
    lines = dict(line.split(" ", 1) for line in out.splitlines())
    assert float(lines["took"]) < 20
    warned = eval(lines["warned"])
    assert len(warned) == 1 and f"RAYON_NUM_THREADS is {asked}" in warned[0]
    assert int(lines["threads"]) <= 4 * os.cpu_count() + 8


# --- Ctrl-C ---


@posix
def test_ctrl_c_interrupts_an_adaptive_simulation_between_samples():
    # 1,001 samples, each far apart: tens of thousands of Dormand-Prince steps
    # between two samples, seconds of work in all.
    puma = quiet_puma()

    def run():
        puma.simulate(np.zeros(6), np.full(6, 3.0), 100.0, 0.1, integrator="dopri", rtol=1e-12, atol=1e-12)

    assert interrupted_after(0.3, run) < 1.0


@posix
def test_ctrl_c_interrupts_the_copy_of_a_broadcast_argument():
    # A broadcast view of 6·10⁷ values is copied before the batch: seconds.
    puma = quiet_puma()
    q = np.broadcast_to(np.zeros(6), (10_000_000, 6))
    assert interrupted_after(0.3, lambda: puma.rnea(q, q, q)) < 1.0


@posix
def test_ctrl_c_interrupts_an_expensive_batch_within_its_first_block():
    # 64 joints: one Euler-Lagrange state is milliseconds, so a first block
    # sized by count (16 states a thread) is seconds; by time, it is short.
    rows = [scara.Revolute(a=0.05, alpha=0.3, mass=0.5, inertia=[1e-3, 1e-3, 1e-3]) for _ in range(64)]
    robot = scara.Robot.dh(rows)
    q = np.zeros((400, 64))
    started = time.monotonic()
    robot.lagrange(q[:1], q[:1], q[:1])
    one = time.monotonic() - started
    assert interrupted_after(0.05, lambda: robot.lagrange(q, q, q)) < max(1.0, 3 * one)


# --- the time grid ---


@pytest.mark.parametrize("duration, dt, last", [(1.0, 0.6, 0.6), (1.0, 0.3, 0.9), (1.0, 0.1, 1.0), (0.3, 0.1, 0.3),
                                                (0.7, 0.1, 0.7), (1.0, 1.5, 0.0), (1.0, 1.0, 1.0)])
def test_a_run_never_samples_past_its_duration(duration, dt, last):
    seed = scara.Robot.seed_scara()
    for run in [seed.simulate(np.zeros(3), np.zeros(3), duration, dt), seed.prescribed(seed.motion, duration, dt)]:
        assert run.t[-1] <= duration * (1 + 1e-12)
        assert run.t[-1] == pytest.approx(last, abs=1e-12)
        assert len(run.t) == round(last / dt) + 1


# --- odd arrays ---


class SelfCopy(np.ndarray):
    """An ndarray subclass whose copy() returns itself."""

    def copy(self, *args, **kwargs):
        return self


def test_an_unaligned_subclass_whose_copy_returns_itself_is_read(rng):
    seed = scara.Robot.seed_scara()
    q = rng.uniform(-1, 1, (5, 3))
    buffer = bytearray(q.nbytes + 1)
    odd = np.frombuffer(buffer, dtype=np.float64, offset=1, count=q.size).reshape(q.shape).view(SelfCopy)
    odd[...] = q
    assert not odd.flags.aligned and odd.copy() is odd
    np.testing.assert_array_equal(seed.rnea(odd, q, q), seed.rnea(q, q, q))


# --- messages that name the right thing ---


@pytest.mark.parametrize("make", [lambda v: scara.Revolute(mass=v), lambda v: scara.Robot.seed_scara().replace_link(0, mass=v)],
                         ids=["row", "replace_link"])
def test_an_int_too_large_for_a_float_is_called_so(make):
    with pytest.raises(ValueError, match="mass is an int too large for a float"):
        make(10**400)
    with pytest.raises(TypeError, match="mass is a str, expected a number"):
        make("1")


def test_a_row_of_the_wrong_type_is_named_with_its_article():
    with pytest.raises(TypeError, match="row 2 is an int, expected a scara.Revolute"):
        scara.Robot.dh([scara.Revolute(), 3])


def test_samples_of_the_wrong_length_are_measured_against_t():
    seed = scara.Robot.seed_scara()
    t = np.linspace(0, 1, 50)
    q = np.zeros((50, 3))
    with pytest.raises(scara.DimensionError, match=r"expected \(50, 3\): one row per sample, like t"):
        scara.identify_from_samples(seed, t, np.zeros((49, 3)), q, 5.0)


def test_a_wrench_of_the_wrong_shape_names_a_tuple_shape(puma):
    q = np.zeros((4, 6))
    with pytest.raises(scara.DimensionError, match=r"expected \(6,\) or \(4, 6\) like the states"):
        puma.rnea(q, q, q, tool_wrench=np.zeros((3, 6)))
    with pytest.raises(scara.DimensionError, match=r"expected \(6,\) for one state"):
        puma.rnea(q[0], q[0], q[0], tool_wrench=np.zeros((3, 6)))


@pytest.mark.parametrize("call, text", [
    (lambda r: r.simulate([0] * 3, [0] * 3, 1.0, -1e300), "dt is -1e300 s"),
    (lambda r: r.simulate([0] * 3, [0] * 3, 1e300, 1.0), "duration / dt = 1e300 / 1 asks for 1e300 samples"),
    (lambda r: r.simulate([0] * 3, [0] * 3, -1e300, 1.0), "duration is -1e300 s"),
    (lambda r: r.simulate([0] * 3, [0] * 3, 1.0, 0.1, integrator="dopri", rtol=-1e300), "rtol is -1e300"),
    (lambda r: scara.rod(1.0, -1e300), "length is -1e300"),
])
def test_huge_numbers_in_messages_are_short(seed, call, text):
    with pytest.raises(Exception) as raised:
        call(seed)
    message = str(raised.value)
    assert text in message and len(message) < 300


@pytest.mark.parametrize("make", [lambda v: scara.Revolute(coulomb=v), lambda v: scara.Revolute(qlim=v),
                                  lambda v: scara.Revolute(inertia=v), lambda v: scara.Robot.seed_scara().rnea(v, v, v)],
                         ids=["coulomb", "qlim", "inertia", "q"])
def test_a_list_with_an_int_too_large_for_a_float_is_called_so(make):
    with pytest.raises(ValueError, match="holds an int too large for a float"):
        make([0.0, 10**400, 0.0])


def test_a_joint_index_past_any_int_is_out_of_range_not_of_the_wrong_type(seed):
    with pytest.raises(IndexError, match="joint 1000000000000000000000000000000 is out of range"):
        seed.replace_link(10**30, mass=1.0)
    with pytest.raises(IndexError, match="joint -4 is out of range"):
        seed.replace_link(-4, mass=1.0)
    assert seed.replace_link(np.int64(1), mass=2.0).joints[1].link.mass == 2.0
    with pytest.raises(TypeError, match="a joint is an int index or a joint name"):
        seed.replace_link(1.5, mass=1.0)


def test_a_controller_model_of_other_joints_is_named_as_the_model(seed, puma):
    with pytest.raises(scara.DimensionError, match=r"model has 6 joints, but the robot it drives \(and the motion it tracks\) has 3") as raised:
        scara.ComputedTorque(seed.motion, kp=1.0, kd=1.0, model=puma)
    assert raised.value.quantity == "model" and raised.value.found == (6,)


@pytest.mark.parametrize("call", [
    lambda r: r.simulate([0] * 3, [0] * 3, 1.0, 0.1, integrator="x" * 10_000),
    lambda r: r.prescribed(r.motion, 1.0, 0.1, methods="x" * 10_000),
    lambda r: scara.Waypoints([0, 1], np.zeros((2, 3)), interpolation="x" * 10_000),
    lambda r: scara.rod(1.0, 1.0, axis="x" * 10_000),
], ids=["integrator", "methods", "interpolation", "axis"])
def test_a_long_wrong_word_is_quoted_short(seed, call):
    with pytest.raises(ValueError) as raised:
        call(seed)
    assert len(str(raised.value)) < 400 and "xxx…" in str(raised.value)


def test_a_motion_of_no_joints_still_refuses_a_time_that_is_not_finite():
    motion = scara.ConstantAcceleration([], [], [])
    assert motion.sample([0.0, 1.0])[0].shape == (2, 0)
    with pytest.raises(scara.MotionError, match="t is not a finite number"):
        motion.sample([0.0, float("nan")])


@posix
def test_ctrl_c_interrupts_the_samples_of_a_long_series():
    # An excitation's Fourier series at 10⁶ times: seconds of sampling.
    excitation = scara.excitation(scara.Robot.seed_scara(), period=2.0, harmonics=10, seed=1, evaluations=50)
    t = np.linspace(0.0, 10.0, 1_000_000)
    assert interrupted_after(0.3, lambda: excitation.sample(t)) < 1.0
