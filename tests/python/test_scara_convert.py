"""Robots written back as files from Python and read again: a robot of DH
rows is written as its DH table and reads back equal, the headers say who
wrote them, names follow the robot files' one rule, and `Robot.frames`
lists the names the kinematics take. The truths are the robots themselves
(equality, their rows, Jacobians of each frame) and the loaders."""

import pathlib
import pickle
import warnings

import numpy as np
import pytest

import scara
from conftest import assert_close, random_states

ROOT = pathlib.Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"


def turned(rpy, xyz):
    """The 4×4 pose of URDF roll-pitch-yaw `rpy` and translation `xyz`."""
    r, p, y = rpy
    rx = np.array([[1, 0, 0], [0, np.cos(r), -np.sin(r)], [0, np.sin(r), np.cos(r)]])
    ry = np.array([[np.cos(p), 0, np.sin(p)], [0, 1, 0], [-np.sin(p), 0, np.cos(p)]])
    rz = np.array([[np.cos(y), -np.sin(y), 0], [np.sin(y), np.cos(y), 0], [0, 0, 1]])
    pose = np.eye(4)
    pose[:3, :3] = rz @ ry @ rx
    pose[:3, 3] = xyz
    return pose


def rows(rng):
    """Rows of random constants, links, friction, drives and limits."""
    out = []
    for i in range(6):
        link = dict(mass=rng.uniform(0.1, 3), com=rng.uniform(-0.2, 0.2, 3), inertia=rng.uniform(0.01, 0.02, 3))
        angles = dict(alpha=rng.choice([0, np.pi / 2, -np.pi / 2, np.pi, rng.uniform(-3, 3)]), offset=rng.uniform(-3, 3))
        if i == 2:
            out.append(scara.Prismatic(theta=rng.uniform(-3, 3), a=rng.uniform(-1, 1), qlim=(0.0, 0.5), **link,
                                       alpha=angles["alpha"], offset=rng.uniform(-1, 1), name=f"slide{i}"))
        else:
            out.append(scara.Revolute(d=rng.uniform(-1, 1), a=rng.uniform(-1, 1), viscous=0.1, coulomb=(0.2, -0.1),
                                      G=-50.0, Jm=1e-4, effort_limit=10.0, **link, **angles))
    return out


@pytest.mark.parametrize("build", [scara.Robot.dh, scara.Robot.mdh])
def test_a_robot_of_dh_rows_reads_back_from_its_toml_as_the_same_robot(build, rng):
    for trial in range(6):
        # A rotation given as a matrix may have no rpy angles of floats that
        # rebuild it exactly: turned bases and tools are the same to rounding.
        turn = trial >= 3
        robot = build(rows(rng), name=f"arm {trial}", gravity=(0.1, -0.2, -9.7),
                      base=turned(rng.uniform(-1, 1, 3) * turn, rng.uniform(-1, 1, 3)),
                      tool=turned(rng.uniform(-1, 1, 3) * turn, rng.uniform(-0.1, 0.1, 3)))
        text = robot.to_toml()
        again = scara.Robot.from_toml_str(text)
        if turn:
            assert_close(again.base, robot.base, 1e-15)
            assert_close(again.tool, robot.tool, 1e-15)
        else:
            assert again == robot, text
        assert again.convention == robot.convention == build.__name__
        assert [j.dh for j in again.joints] == [j.dh for j in robot.joints]
        q, _, _ = random_states(rng, robot, 4)
        for frame in range(robot.dof):
            assert_close(again.jacobian(q, frame=frame), robot.jacobian(q, frame=frame), 1e-15)
        for link_a, link_b in zip(again.links, robot.links):
            assert_close(link_a.com, link_b.com, 0)


def test_the_built_in_robots_read_back_equal():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        puma = scara.Robot.puma560()
        assert scara.Robot.from_toml_str(puma.to_toml()) == puma
    # The seed's robot carries its state and motion, which the file keeps.
    seed = scara.Robot.seed_scara()
    again = scara.Robot.from_toml_str(seed.to_toml())
    assert [j.dh for j in again.joints] == [j.dh for j in seed.joints] and again.convention == "dh"
    assert all((a == b).all() for a, b in zip(again.state, seed.state))
    assert again.motion is not None and again.motion.dof == seed.motion.dof
    assert again == seed


def test_the_written_files_say_python_wrote_them():
    robot = scara.Robot.seed_scara()
    assert robot.to_toml().startswith("# written by scara Python to_toml\n")
    assert "<!-- written by scara Python to_urdf:" in robot.to_urdf()
    assert "scara-cli" not in robot.to_toml()


BAD_NAMES = ["", "a\x07b", "tab\there", "x" * 257, "a\u200bb", "ab\u202ecd", "a\u2028b", "\u2066x"]


@pytest.mark.parametrize("name", BAD_NAMES)
def test_a_robot_name_no_robot_file_can_hold_is_refused(name):
    with pytest.raises(ValueError, match="the robot's name"):
        scara.Robot.dh([scara.Revolute(a=1.0)], name=name)
    with pytest.raises(ValueError, match="the robot's name"):
        scara.Robot.mdh([scara.Revolute(a=1.0)], name=name)


@pytest.mark.parametrize("name", BAD_NAMES + ["base", "tool"])
def test_a_joint_name_no_robot_file_can_hold_is_refused(name):
    with pytest.raises(ValueError, match="row 1: the joint's name"):
        scara.Robot.dh([scara.Revolute(a=1.0, name=name)])


def test_every_name_a_python_robot_takes_loads_back_from_both_files():
    for name in ["é", "関節", "a b", "x" * 256, "robot <&> \"q\""]:
        robot = scara.Robot.dh([scara.Revolute(a=1.0, name=name)], name=name)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            from_urdf = scara.Robot.from_urdf_str(robot.to_urdf())
        assert scara.Robot.from_toml_str(robot.to_toml()) == robot
        assert (from_urdf.name, from_urdf.joint_names) == (name, [name])


def test_an_unpickled_robot_keeps_the_rule_of_names():
    robot = scara.Robot.dh([scara.Revolute(a=1.0)], name="arm")
    make, (state,) = robot.__reduce__()
    assert make(state) == robot
    for name in ["", "a\\u202eb", "x" * 300]:
        tampered = (state[0].replace('name = "arm"', f'name = "{name}"'),) + tuple(state[1:])
        with pytest.raises(ValueError, match="the robot's name"):
            make(tampered)
    assert pickle.loads(pickle.dumps(robot)) == robot


def test_frames_are_the_names_the_kinematics_take(rng):
    seed = scara.Robot.seed_scara()
    assert seed.frames == ["base", "j1", "j2", "j3", "tool"]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        gripper = scara.Robot.from_urdf(EXAMPLES / "gripper.urdf")
    assert len(set(gripper.frames)) == len(gripper.frames)
    assert set(gripper.joint_names) <= set(gripper.frames)
    q, _, _ = random_states(rng, gripper, 1)
    for name in gripper.frames:
        assert gripper.jacobian(q[0], frame=name).shape == (6, gripper.dof)
        assert gripper.forward_kinematics(q[0], frame=name).shape == (4, 4)


# Joint x moves link arm; a link elsewhere is also called x.
SHARED_NAME = ROOT / "crates" / "scara-cli" / "tests" / "robots" / "shared_frame_name.urdf"


def test_a_name_two_frames_share_is_no_frame_and_the_error_names_both():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        robot = scara.Robot.from_urdf(SHARED_NAME)
    assert "x" not in robot.frames
    assert robot.frames.count("base") == 1
    with pytest.raises(scara.FrameError, match='ambiguous: it names joint "x".s link frame and the file.s link'):
        robot.jacobian([0.2], frame="x")
    assert_close(robot.jacobian([0.2], frame="arm"), robot.jacobian([0.2], frame=0), 0)
