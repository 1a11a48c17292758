"""Robot.ik_all: every analytic solution of a pose, checked by an
independent forward kinematics (Pinocchio's, on the same URDF) and counted
against IK-Geo's (``ik_geo``), the subproblem solver of Elias and Wen, given
the same arm's axes."""

import numpy as np
import pytest

import scara
from conftest import UR5_URDF, example_robot_data_urdf
from test_scara_ik import Peer, random_q, within_limits


def nearest_on(a_point, a_axis, b_point, b_axis):
    """The point of line b nearest line a (b's foot of the perpendicular
    from a_point when the lines are parallel)."""
    n = np.cross(a_axis, b_axis)
    if np.linalg.norm(n) < 1e-12:
        return b_point + b_axis * np.dot(a_point - b_point, b_axis)
    d = b_point - a_point
    u = np.dot(np.cross(d, a_axis), n) / np.dot(n, n)
    return b_point + b_axis * u


def product_of_exponentials(robot, frame=None):
    """The arm at q = 0 as IK-Geo takes it: the joints' world axes h (6×3),
    the offsets p (7×3) between points on consecutive axes (each chosen
    nearest the axis before, and meeting axes sharing their point), and
    the tool's rotation at q = 0, which IK-Geo's forward kinematics leaves
    out. The axes are read off scara's Jacobian: column k is the tool
    origin's velocity hₖ × (o − pₖ) and hₖ."""
    zero = np.zeros(robot.dof)
    tool = robot.tool_pose(zero) if frame is None else robot.forward_kinematics(zero, frame)
    o = tool[:3, 3]
    j = robot.jacobian(zero, frame)
    h = j[3:].T
    feet = [o + np.cross(h[k], j[:3, k]) for k in range(6)]
    points = [feet[0]]
    for k in range(1, 6):
        points.append(nearest_on(points[-1], h[k - 1], feet[k], h[k]))
    # Axes that meet share the meeting point (a spherical wrist's three).
    for k in range(4, -1, -1):
        if np.linalg.norm(nearest_on(points[k + 1], h[k + 1], points[k], h[k]) - points[k + 1]) < 1e-9:
            points[k] = points[k + 1]
    p = [points[0]] + [points[k] - points[k - 1] for k in range(1, 6)] + [o - points[-1]]
    return h, np.array(p), tool[:3, :3]


def ik_geo_solutions(solver, tool_rotation, target):
    """IK-Geo's exact (not least-squares) solutions of a pose. Its bindings
    read a rotation's nested lists column by column: hence the transpose."""
    found = solver.get_ik((target[:3, :3] @ tool_rotation.T).T, target[:3, 3])
    return [np.array(q) for q, least_squares in found if not least_squares]


def same_angles(a, b):
    return np.all(np.abs(np.angle(np.exp(1j * (np.asarray(a) - np.asarray(b))))) < 1e-6)


@pytest.fixture
def ik_geo():
    return pytest.importorskip("ik_geo")


def ur5(pin):
    path = example_robot_data_urdf(UR5_URDF)
    robot = scara.Robot.from_urdf(path)
    return robot, Peer(pin, path, robot, "tool0")


def test_the_ur5_s_solutions_are_ik_geo_s_and_reach_the_pose_by_pinocchio(pin, rng, ik_geo):
    robot, peer = ur5(pin)
    h, p, tool_rotation = product_of_exponentials(robot, "tool0")
    solver = ik_geo.Robot.three_parallel_two_intersecting(h.tolist(), p.tolist())
    counts = []
    for q in random_q(rng, robot, 50):
        target = peer.pose(q)
        solutions = robot.ik_all(target, "tool0", reference=q)
        assert solutions.shape[1] == 6 and 1 <= len(solutions) <= 8
        # The pose's own q is among them, first: the nearest to it.
        assert np.max(np.abs(solutions[0] - q)) < 1e-9
        distances = np.linalg.norm(solutions - q, axis=1)
        assert np.all(np.diff(distances) >= 0)
        for s in solutions:
            assert within_limits(robot, s)
            position, rotation = peer.errors(target, s)
            assert position < 1e-9 and rotation < 1e-9
        theirs = ik_geo_solutions(solver, tool_rotation, target)
        # Each of IK-Geo's, a whole turn aside, is one of scara's, and no more.
        for s in theirs:
            assert any(same_angles(s, mine) for mine in solutions), s
        assert len(solutions) == len(theirs)
        counts.append(len(solutions))
    # Random poses of a UR5 have eight solutions, and some (a wrist turned
    # past the reach of a branch) fewer.
    assert counts.count(8) >= 25


def test_the_puma_s_eight_are_ik_geo_s(puma, rng, ik_geo):
    robot = puma
    h, p, tool_rotation = product_of_exponentials(robot)
    solver = ik_geo.Robot.spherical_two_parallel(h.tolist(), p.tolist())
    for q in rng.uniform(-1.5, 1.5, (30, 6)):
        target = robot.tool_pose(q)
        solutions = robot.ik_all(target, reference=q)
        assert np.max(np.abs(solutions[0] - q)) < 1e-9
        for s in solutions:
            assert np.max(np.abs(robot.tool_pose(s) - target)) < 1e-9
        theirs = ik_geo_solutions(solver, tool_rotation, target)
        assert len(solutions) == len(theirs) == 8
        for s in theirs:
            assert any(same_angles(s, mine) for mine in solutions), s


def test_the_seed_scara_has_both_elbows(seed):
    q = np.array([0.6, 0.9, 0.05])
    solutions = seed.ik_all(seed.tool_pose(q), reference=q)
    assert solutions.shape == (2, 3)
    assert np.max(np.abs(solutions[0] - q)) < 1e-12
    # The other elbow mirrors joint 2 and shares the quill's travel.
    assert abs(solutions[1][1] + q[1]) < 1e-9 and abs(solutions[1][2] - q[2]) < 1e-12
    for s in solutions:
        assert np.max(np.abs(seed.tool_pose(s)[:3, 3] - seed.tool_pose(q)[:3, 3])) < 1e-12


def test_an_unreachable_pose_has_no_solutions(puma):
    target = np.eye(4)
    target[:3, 3] = [5.0, 0.0, 0.0]
    solutions = puma.ik_all(target)
    assert solutions.shape == (0, 6) and solutions.dtype == np.float64


def test_an_arm_without_a_closed_form_is_refused_saying_why(pin):
    panda = scara.Robot.from_urdf(example_robot_data_urdf("panda_description/urdf/panda.urdf"))
    with pytest.raises(scara.NotApplicableError, match="no analytic inverse kinematics fits the robot"):
        panda.ik_all(np.eye(4))


@pytest.mark.parametrize(
    "call, error, match",
    [
        (lambda r: r.ik_all(np.stack([np.eye(4)] * 2)), scara.DimensionError, r"\(4, 4\)"),
        (lambda r: r.ik_all(np.eye(3)), scara.DimensionError, "pose"),
        (lambda r: r.ik_all(np.full((4, 4), np.nan)), ValueError, "not finite"),
        (lambda r: r.ik_all(np.eye(4), reference=np.zeros(5)), scara.DimensionError, "reference"),
        (lambda r: r.ik_all(np.eye(4), reference=[0, 0, np.nan, 0, 0, 0]), scara.NumericalError, "reference"),
        (lambda r: r.ik_all(np.eye(4), 2), scara.NotApplicableError, "last link"),
        (lambda r: r.ik_all(np.eye(4), "no_such_frame"), scara.FrameError, "no_such_frame"),
    ],
)
def test_bad_arguments_are_clear_errors(puma, call, error, match):
    with pytest.raises(error, match=match):
        call(puma)
