"""Shared fixtures of the Python tests of scara."""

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


def random_states(rng, robot, n):
    """n random states (q, qd, qdd) of robot, each of shape (n, dof)."""
    dof = robot.dof
    q = rng.uniform(-np.pi, np.pi, (n, dof))
    for i, kind in enumerate(robot.joint_types):
        if kind == "prismatic":
            q[:, i] = rng.uniform(-0.5, 0.5, n)
    return q, rng.uniform(-2, 2, (n, dof)), rng.uniform(-3, 3, (n, dof))


def assert_releases_the_gil(work, shortest):
    """While work() runs in another thread, this thread keeps running Python:
    the longest pause it sees is far shorter than the work, which takes at
    least `shortest` seconds (else it is too short to tell)."""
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
