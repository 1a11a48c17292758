"""Robot.ik: every q it returns is checked by an independent forward
kinematics (Pinocchio's, on the same URDF) against the errors and the
success the result reports and against the joint limits; its solve rate is
measured beside TRAC-IK's (pytracik) on the same poses with TRAC-IK's
protocol (random configurations within the limits, seeded at the middle of
the limits); batches, paths and hostile inputs."""

import time

import numpy as np
import pytest

import scara
from conftest import UR5_URDF, assert_releases_the_gil, example_robot_data_urdf, interrupted_after

PANDA_URDF = "panda_description/urdf/panda.urdf"

# (URDF, base link, tip frame) of the arms TRAC-IK's figures are given for.
ARMS = {
    "ur5": (UR5_URDF, "base_link", "tool0"),
    "panda": (PANDA_URDF, "panda_link0", "panda_link8"),
}


class Peer:
    """Pinocchio's model of a URDF, and its forward kinematics of scara's q
    (joints matched by name)."""

    def __init__(self, pin, path, robot, tip):
        self.pin = pin
        self.model = pin.buildModelFromUrdf(path)
        self.data = self.model.createData()
        assert self.model.nq == self.model.nv, "every joint one coordinate"
        names = list(self.model.names)[1:]
        self.index = [self.model.idx_qs[names.index(n) + 1] for n in robot.joint_names]
        self.frame = self.model.getFrameId(tip)

    def pose(self, q):
        """The tip's world pose at scara's q."""
        q_pin = np.zeros(self.model.nq)
        q_pin[self.index] = q
        self.pin.framesForwardKinematics(self.model, self.data, q_pin)
        return self.data.oMf[self.frame].homogeneous.copy()

    def errors(self, target, q):
        """Position error (m) and rotation angle (rad) of the tip at q from target."""
        pose = self.pose(q)
        position = np.linalg.norm(target[:3, 3] - pose[:3, 3])
        rotation = np.linalg.norm(self.pin.log3(target[:3, :3] @ pose[:3, :3].T))
        return position, rotation


def limits(robot):
    """Each joint's (lower, upper) position limits, ±inf where it has none."""
    return np.array([j.qlim if j.qlim is not None else (-np.inf, np.inf) for j in robot.joints])


def random_q(rng, robot, n):
    lim = np.clip(limits(robot), -np.pi, np.pi)
    return rng.uniform(lim[:, 0], lim[:, 1], (n, robot.dof))


def within_limits(robot, q):
    lim = limits(robot)
    return bool(np.all((q >= lim[:, 0]) & (q <= lim[:, 1])))


def arm(pin, name):
    path, _, tip = ARMS[name]
    path = example_robot_data_urdf(path)
    robot = scara.Robot.from_urdf(path)
    return robot, Peer(pin, path, robot, tip), tip


def assert_honest(robot, peer, targets, result, position_tolerance=1e-6, rotation_tolerance=1e-6):
    """The result's q within the limits, its errors Pinocchio's, and success
    exactly when Pinocchio finds both tolerances met (to rounding)."""
    q = np.atleast_2d(result.q)
    success = np.atleast_1d(result.success)
    position, rotation = np.atleast_1d(result.position_error), np.atleast_1d(result.rotation_error)
    for k, target in enumerate(np.reshape(targets, (-1, 4, 4))):
        assert within_limits(robot, q[k]), (k, q[k])
        p, r = peer.errors(target, q[k])
        assert abs(p - position[k]) <= 1e-9 and abs(r - rotation[k]) <= 1e-9, (k, p, position[k], r, rotation[k])
        slack = 1e-12
        if success[k]:
            assert p <= position_tolerance + slack and r <= rotation_tolerance + slack, (k, p, r)
        else:
            assert p > position_tolerance - slack or r > rotation_tolerance - slack, (k, p, r)


@pytest.mark.parametrize("name", ["ur5", "panda"])
def test_every_q_returned_is_checked_by_pinocchio(pin, rng, name):
    robot, peer, tip = arm(pin, name)
    targets = np.array([peer.pose(q) for q in random_q(rng, robot, 20)])
    one = robot.ik(targets[0], tip)
    assert isinstance(one.success, bool) and one.q.shape == (robot.dof,)
    assert isinstance(one.iterations, int) and isinstance(one.restarts, int)
    assert_honest(robot, peer, targets[0], one)
    batch = robot.ik(targets, tip)
    assert batch.q.shape == (20, robot.dof) and batch.success.dtype == bool
    assert batch.iterations.shape == batch.restarts.shape == (20,)
    assert_honest(robot, peer, targets, batch)
    assert batch.success.all()
    assert "20 of 20 poses solved" in repr(batch)
    assert repr(one).startswith("<scara.IkResult: solved")


def tracik_solver(name, tolerance, lower, upper):
    """TRAC-IK on the same URDF with its 5 ms budget, its chain's limits `lower`, `upper`."""
    pytracik = pytest.importorskip("pytracik")
    path, base, tip = ARMS[name]
    with open(example_robot_data_urdf(path), encoding="utf-8") as f:
        urdf = f.read()
    solver = pytracik.TRAC_IK(base, tip, urdf, 0.005, tolerance, pytracik.SolveType.Speed)
    # pytracik reads panda.urdf's limits as zeros (its solutions then break
    # them): both solvers are given the limits scara reads from the file.
    pytracik.set_joint_limits(solver, list(lower), list(upper))
    return pytracik, solver


@pytest.mark.parametrize("tolerance", [1e-5, 1e-6])
@pytest.mark.parametrize("name", ["ur5", "panda"])
def test_the_solve_rate_is_at_least_tracik_s_on_the_same_poses(pin, name, tolerance):
    robot, peer, tip = arm(pin, name)
    rng = np.random.default_rng(2011)
    configurations = random_q(rng, robot, 300)
    targets = np.array([peer.pose(q) for q in configurations])
    lim = limits(robot)
    middle = np.where(np.isfinite(lim).all(axis=1), lim.mean(axis=1), 0.0)

    started = time.perf_counter()
    results = [robot.ik(t, tip, position_tolerance=tolerance, rotation_tolerance=tolerance) for t in targets]
    scara_time = (time.perf_counter() - started) / len(targets)
    scara_solved = 0
    for target, result in zip(targets, results):
        assert_honest(robot, peer, target, result, tolerance, tolerance)
        scara_solved += result.success

    # TRAC-IK's chain from its base to its tip: the arm's joints, in order.
    chain = [i for i, _ in enumerate(robot.joint_names) if not np.allclose(robot.jacobian(middle, tip)[:, i], 0.0)]
    pytracik, solver = tracik_solver(name, tolerance, lim[chain, 0], lim[chain, 1])
    seed = middle[chain]
    tracik_claimed = tracik_verified = 0
    started = time.perf_counter()
    answers = []
    for target in targets:
        x, y, z = target[:3, 3]
        w, qx, qy, qz = quaternion(target[:3, :3])
        answers.append(pytracik.ik(solver, seed, x, y, z, qx, qy, qz, w))
    tracik_time = (time.perf_counter() - started) / len(targets)
    for target, answer in zip(targets, answers):
        if answer[0] < 0:
            continue
        tracik_claimed += 1
        q = middle.copy()
        q[chain] = answer[1:]
        p, r = peer.errors(target, q)
        # TRAC-IK's limits are float32-rounded: a hair past scara's float64 ones is within them.
        inside = np.all((q >= lim[:, 0] - 1e-6) & (q <= lim[:, 1] + 1e-6))
        tracik_verified += bool(p <= tolerance and r <= tolerance and inside)

    n = len(targets)
    print(
        f"\n{name}, tolerance {tolerance:g}: scara {scara_solved}/{n} solved, {1e3 * scara_time:.3f} ms a solve; "
        f"TRAC-IK {tracik_claimed}/{n} claimed ({tracik_verified} verified), {1e3 * tracik_time:.3f} ms a solve"
    )
    assert scara_solved >= 0.99 * n
    assert scara_solved >= tracik_claimed


def quaternion(r):
    """The unit quaternion (w, x, y, z) of rotation matrix r."""
    w = 0.5 * np.sqrt(max(0.0, 1 + r[0, 0] + r[1, 1] + r[2, 2]))
    x = 0.5 * np.copysign(np.sqrt(max(0.0, 1 + r[0, 0] - r[1, 1] - r[2, 2])), r[2, 1] - r[1, 2])
    y = 0.5 * np.copysign(np.sqrt(max(0.0, 1 - r[0, 0] + r[1, 1] - r[2, 2])), r[0, 2] - r[2, 0])
    z = 0.5 * np.copysign(np.sqrt(max(0.0, 1 - r[0, 0] - r[1, 1] + r[2, 2])), r[1, 0] - r[0, 1])
    return w, x, y, z


def test_an_unreachable_pose_is_a_failure_with_q_within_the_limits(pin):
    robot, peer, tip = arm(pin, "ur5")
    target = np.eye(4)
    target[:3, 3] = [3.0, 0.5, 0.2]  # the UR5 reaches 0.85 m
    result = robot.ik(target, tip, restarts=10)
    assert result.success is False
    assert result.position_error > 1e-6
    assert result.restarts == 10
    assert_honest(robot, peer, target, result)
    # Position alone, a point out of reach: still no success.
    only = robot.ik(target, tip, position_only=True, restarts=5)
    assert only.success is False and only.position_error > 1.0
    assert within_limits(robot, only.q)


def test_a_batch_equals_its_poses_one_at_a_time_bit_for_bit(pin, rng):
    robot, peer, tip = arm(pin, "panda")
    targets = np.array([peer.pose(q) for q in random_q(rng, robot, 40)])
    targets[7, :3, 3] = [2.0, 0.0, 0.0]  # out of reach: the longest solve
    seeds = random_q(rng, robot, 40)
    batch = robot.ik(targets, tip, seed=seeds, restarts=20)
    assert not batch.success[7] and batch.success.sum() >= 38
    for k, target in enumerate(targets):
        one = robot.ik(target, tip, seed=seeds[k], restarts=20)
        assert np.array_equal(one.q, batch.q[k]), k
        assert (one.success, one.position_error, one.rotation_error, one.iterations, one.restarts) == (
            batch.success[k], batch.position_error[k], batch.rotation_error[k], batch.iterations[k], batch.restarts[k])
    # One seed for every pose, the default one included.
    assert np.array_equal(robot.ik(targets[:3], tip).q[1], robot.ik(targets[1], tip).q)


def test_a_batch_releases_the_gil(pin):
    robot, _, tip = arm(pin, "ur5")
    far = np.tile(np.eye(4), (16, 1, 1))
    far[:, 0, 3] = 3.0
    assert_releases_the_gil(lambda: robot.ik(far, tip, restarts=200), shortest=0.05)


@pytest.mark.parametrize("poses", [1, 64])
def test_ctrl_c_stops_a_long_solve(puma, poses):
    far = np.tile(np.eye(4), (poses, 1, 1))
    far[:, 0, 3] = 5.0
    # Some 10 s of restarts for poses out of reach, tens of µs each: the
    # signal comes within the first solve.
    restarts = 300_000 // poses * 16 if poses > 1 else 300_000
    delay = interrupted_after(0.5, lambda: puma.ik(far[0] if poses == 1 else far, restarts=restarts))
    assert delay < 1.0


def test_a_path_is_solved_pose_after_pose_without_branch_flips(pin):
    robot, peer, tip = arm(pin, "ur5")
    start = np.array([0.3, -1.2, 1.5, -1.9, -1.4, 0.4])
    first = peer.pose(start)
    steps = 100
    line = np.tile(first, (steps, 1, 1))
    line[:, :3, 3] += np.linspace(0.0, 1.0, steps)[:, None] * np.array([-0.25, 0.3, -0.2])
    result = robot.ik(line, tip, seed=start, path=True)
    assert result.success.all()
    assert_honest(robot, peer, line, result)
    cartesian_step = np.linalg.norm(line[1, :3, 3] - line[0, :3, 3])
    joint_steps = np.abs(np.diff(np.vstack([start, result.q]), axis=0)).max(axis=1)
    # A few mm a step: the joints move by hundredths of a radian, never by a flip of a branch.
    assert joint_steps.max() < 20 * cartesian_step, joint_steps.max()
    # Each pose seeded with the previous q: the same as solving them one by one that way.
    q = start
    for k in (0, 1, 2):
        q = robot.ik(line[k], tip, seed=q).q
        assert np.array_equal(q, result.q[k])
    # The independent solves from the middle of the limits, by contrast, are
    # free to take other branches: only the path promises continuity.
    with pytest.raises(scara.DimensionError):
        robot.ik(line, tip, seed=np.tile(start, (steps, 1)), path=True)


def test_masks_and_a_time_budget(puma):
    target = puma.tool_pose([0.3, -0.5, 0.8, 0.2, 0.6, -0.4])
    moved = target.copy()
    moved[:3, :3] = np.eye(3)
    position = puma.ik(moved, position_only=True)
    assert position.success and position.rotation_error == 0.0
    np.testing.assert_allclose(puma.tool_pose(position.q)[:3, 3], moved[:3, 3], atol=1e-6)
    z_only = puma.ik(moved, mask=[False, False, True, False, False, False])
    assert z_only.success and abs(puma.tool_pose(z_only.q)[2, 3] - moved[2, 3]) <= 1e-6
    assert np.array_equal(puma.ik(moved, mask=np.array([0, 0, 1, 0, 0, 0])).q, z_only.q)
    far = target.copy()
    far[0, 3] = 5.0
    started = time.perf_counter()
    budget = puma.ik(far, timeout=0.02, restarts=10**6)
    assert time.perf_counter() - started < 2.0
    assert not budget.success and budget.restarts < 10**6


@pytest.mark.parametrize(
    "pose, error, match",
    [
        (np.full((4, 4), np.nan), ValueError, r"pose is not a rigid transform \(a value is not finite\)"),
        (np.diag([1, 1, np.inf, 1.0]), ValueError, "not finite"),
        (np.diag([2.0, 2.0, 2.0, 1.0]), ValueError, "not a rotation"),
        (np.array([[1, 0.1, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]]), ValueError, "not a rotation"),
        (np.diag([1.0, 1.0, -1.0, 1.0]), ValueError, "not a rotation"),
        (np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 1, 1.0]]), ValueError, "last row"),
        (np.eye(4)[:3], scara.DimensionError, r"pose has shape \(3, 4\), expected \(4, 4\) or \(N, 4, 4\)"),
        (np.zeros((5, 4, 3)), scara.DimensionError, r"\(5, 4, 3\)"),
        (np.float64(1.0), scara.DimensionError, r"pose has shape \(\)"),
        (np.zeros((2, 2, 4, 4)), scara.DimensionError, r"\(2, 2, 4, 4\)"),
        ("eye", ValueError, "text"),
        (np.eye(4, dtype=complex), TypeError, "complex"),
    ],
)
def test_a_bad_pose_is_a_clear_error(puma, pose, error, match):
    with pytest.raises(error, match=match):
        puma.ik(pose)


def test_a_bad_pose_in_a_batch_is_named_by_its_index(puma):
    poses = np.tile(np.eye(4), (6, 1, 1))
    poses[4, 1, 1] = 1.5
    with pytest.raises(ValueError, match=r"pose\[4\] is not a rigid transform"):
        puma.ik(poses)


@pytest.mark.parametrize(
    "keywords, error, match",
    [
        ({"seed": [0.0] * 5}, scara.DimensionError, r"seed has shape \(5,\)"),
        ({"seed": [0, 0, np.nan, 0, 0, 0]}, scara.NumericalError, "seed"),
        ({"seed": np.zeros((3, 6))}, scara.DimensionError, "seed"),
        ({"position_tolerance": -1e-6}, ValueError, "tolerance"),
        ({"rotation_tolerance": np.nan}, ValueError, "tolerance"),
        ({"position_tolerance": 0.0}, ValueError, "tolerance"),
        ({"timeout": -1.0}, ValueError, "timeout"),
        ({"timeout": np.nan}, ValueError, "timeout"),
        ({"max_iterations": -1}, ValueError, "max_iterations"),
        ({"restarts": -3}, ValueError, "restarts"),
        ({"mask": [True] * 5}, scara.DimensionError, "mask"),
        ({"mask": [False] * 6}, ValueError, "no component"),
        ({"mask": "xyz"}, TypeError, "mask"),
        ({"mask": [0, 1, 2, 0, 0, 0]}, TypeError, "mask"),
        ({"mask": [True] * 6, "position_only": True}, ValueError, "not both"),
        ({"path": True}, ValueError, "batch"),
    ],
)
def test_bad_options_are_clear_errors(puma, keywords, error, match):
    with pytest.raises(error, match=match):
        puma.ik(np.eye(4), **keywords)


@pytest.mark.parametrize("frame", ["no_such_link", 6, -7])
def test_an_unknown_frame_is_a_frame_error(puma, frame):
    with pytest.raises(scara.FrameError, match="does not exist"):
        puma.ik(np.eye(4), frame)


def test_a_huge_batch_is_refused_before_it_is_allocated(puma):
    huge = np.broadcast_to(np.eye(4), (10**13, 4, 4))
    with pytest.raises(MemoryError):
        puma.ik(huge)


def test_a_result_pickles_and_copies(puma):
    import copy
    import pickle

    target = puma.tool_pose([0.3, -0.5, 0.8, 0.2, 0.6, -0.4])
    for result in (puma.ik(target), puma.ik(np.stack([target, target]))):
        for again in (pickle.loads(pickle.dumps(result)), copy.deepcopy(result)):
            assert repr(again) == repr(result)
            assert np.array_equal(again.q, result.q) and np.array_equal(again.success, result.success)
            assert np.array_equal(again.iterations, result.iterations)
    with pytest.raises(ValueError, match="not a pickled scara.IkResult"):
        scara.IkResult._from_pickle("q", True, 0.0, 0.0, 1, 0, "")


def test_an_empty_batch_is_an_empty_result(puma):
    result = puma.ik(np.zeros((0, 4, 4)))
    assert result.q.shape == (0, 6) and result.success.shape == (0,)


def test_the_readmes_example_of_inverse_kinematics_runs():
    import pathlib

    readme = pathlib.Path(__file__).resolve().parents[2] / "crates" / "scara-py" / "README.md"
    text = readme.read_text(encoding="utf-8")
    section = text[text.index("## Inverse kinematics") :]
    code = section[section.index("```python") + len("```python") : section.index("```", section.index("```python") + 9)]
    path = repr(example_robot_data_urdf(UR5_URDF))
    exec(compile(code.replace('"ur5_robot.urdf"', path), "README.md", "exec"), {})


def test_the_side_by_side_benchmark_runs_and_finds_scara_honest():
    import pathlib
    import subprocess
    import sys

    script = pathlib.Path(__file__).resolve().parents[2] / "benches" / "python_ik_vs_tracik.py"
    args = ["--poses", "20", "--ikine-poses", "2", "--unreachable", "5", "--arms", "ur5"]
    done = subprocess.run([sys.executable, str(script), *args], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    scara_line = next(line for line in done.stdout.splitlines() if line.strip().startswith("scara "))
    assert "100.00 % of 20 solved" in scara_line and " 0 false successes" in scara_line, done.stdout
    assert "TRAC-IK" in done.stdout and "RTB ik_LM" in done.stdout and "loop / batch" in done.stdout
