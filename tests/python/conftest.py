"""Shared fixtures of the Python tests of scara.

A peer (Pinocchio, the Robotics Toolbox, example-robot-data) is asked for by
the test that needs it, through a fixture or ``example_robot_data_urdf``:
without it that test alone is skipped (failed under CI), never the tests
beside it that need nothing."""

import importlib.metadata
import os
import subprocess
import time

import numpy as np
import pytest

import scara


@pytest.fixture
def rng():
    return np.random.default_rng(20240611)


@pytest.fixture
def seed():
    return scara.Robot.seed_scara()


@pytest.fixture
def puma():
    return scara.Robot.puma560()


@pytest.fixture
def pin():
    """Pinocchio, the independent peer of the dynamics."""
    return pytest.importorskip("pinocchio")


@pytest.fixture
def rtb():
    """The Robotics Toolbox for Python, the peer of the DH robots."""
    return pytest.importorskip("roboticstoolbox")


def example_robot_data_urdf(suffix):
    """The path of example-robot-data's URDF whose path ends with suffix."""
    try:
        files = importlib.metadata.files("example-robot-data") or []
    except importlib.metadata.PackageNotFoundError:
        pytest.skip("example-robot-data is not installed")
    for f in files:
        if str(f).endswith(suffix):
            return str(f.locate())
    pytest.skip(f"example-robot-data has no {suffix}")


UR5_URDF = "ur_description/urdf/ur5_robot.urdf"


def random_states(rng, robot, n):
    """n random states (q, qd, qdd) of robot, each of shape (n, dof)."""
    dof = robot.dof
    q = rng.uniform(-np.pi, np.pi, (n, dof))
    for i, kind in enumerate(robot.joint_types):
        if kind == "prismatic":
            q[:, i] = rng.uniform(-0.5, 0.5, n)
    return q, rng.uniform(-2, 2, (n, dof)), rng.uniform(-3, 3, (n, dof))


# Tests that time work need the machine to themselves: scripts/test runs the
# others on both cores first, then these one at a time (`-m alone`). A test
# is marked by what it calls, or by hand (`@pytest.mark.alone`) where it
# times work itself; the timing helpers refuse to run in a test that is not
# marked, so a helper added here is added to TIMED as well.
TIMED = {"assert_releases_the_gil", "interrupted_after"}
_running = None


def pytest_configure(config):
    config.addinivalue_line("markers", "alone: times work, so runs with no other test beside it")


@pytest.hookimpl(tryfirst=True)
def pytest_collection_modifyitems(items):
    for item in items:
        code = getattr(getattr(item, "function", None), "__code__", None)
        if code is not None and TIMED & set(code.co_names):
            item.add_marker(pytest.mark.alone)


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_call(item):
    global _running
    _running = item
    try:
        yield
    finally:
        _running = None


def _timed(helper):
    assert _running is None or _running.get_closest_marker("alone"), (
        f"{_running.nodeid} calls {helper}, which times work, through another function: "
        "mark it @pytest.mark.alone"
    )


def assert_releases_the_gil(work, shortest):
    """While work() runs in another thread, this thread keeps running Python:
    the longest pause it sees is far shorter than the work, which takes at
    least `shortest` seconds (else it is too short to tell)."""
    _timed("assert_releases_the_gil")
    import threading
    import time

    duration = []

    def timed():
        start = time.perf_counter()
        work()
        duration.append(time.perf_counter() - start)

    worker = threading.Thread(target=timed)
    worker.start()
    stamps = [time.perf_counter()]
    while worker.is_alive():
        stamps.append(time.perf_counter())
    worker.join()
    longest_pause = max(np.diff(stamps)) if len(stamps) > 1 else float("inf")
    assert duration[0] > shortest, "the work is too short to tell"
    assert longest_pause < 0.5 * duration[0]


def assert_close(actual, expected, rtol=1e-9):
    """Equal to rtol relative to the size of the expected array (entries near zero included)."""
    actual = np.asarray(actual)
    expected = np.asarray(expected)
    assert actual.shape == expected.shape
    scale = max(1.0, float(np.max(np.abs(expected)))) if expected.size else 1.0
    np.testing.assert_allclose(actual, expected, rtol=rtol, atol=rtol * scale)


# Under CI (scripts/test sets SCARA_CI=yes when CI=true) nothing may be
# skipped: a peer that is missing or does not import, or a fixture the loader
# refuses, fails the run instead of passing it unchecked.
UNDER_CI = os.environ.get("SCARA_CI") == "yes"


def _fail_a_skip(report):
    if UNDER_CI and report.skipped and not hasattr(report, "wasxfail"):
        report.outcome = "failed"
        report.longrepr = f"skipped under CI, where every test must run: {report.longrepr}"


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    outcome = yield
    _fail_a_skip(outcome.get_result())


@pytest.hookimpl(hookwrapper=True)
def pytest_make_collect_report(collector):
    outcome = yield
    _fail_a_skip(outcome.get_result())


def interrupted_after(seconds, work):
    """Runs work() with SIGINT sent to this process after `seconds` by another
    process (as a terminal's Ctrl-C comes: a thread of this one would wait for
    the GIL that the work may hold): the time from the signal to
    KeyboardInterrupt."""
    _timed("interrupted_after")
    killer = subprocess.Popen(["sh", "-c", f"sleep {seconds}; kill -INT {os.getpid()}"])
    started = time.monotonic()
    try:
        with pytest.raises(KeyboardInterrupt):
            work()
        return time.monotonic() - started - seconds
    finally:
        killer.wait()
