"""Robots from files, through the one loader the CLI uses too: TOML and URDF,
paths and text, and errors that say file, line and joint."""

import pathlib
import warnings

import numpy as np
import pytest

import scara
from conftest import assert_close, random_states

ROOT = pathlib.Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"
SCARA_TOML = EXAMPLES / "scara.toml"
SEED_TAU = [17.0 / 6.0, -1.0, 0.5 - 0.5 * 9.81]

TWO_LINK_URDF = """<?xml version="1.0"?>
<robot name="two_link">
  <link name="base"/>
  <link name="upper">
    <inertial>
      <origin xyz="0.5 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.2" iyz="0" izz="0.2"/>
    </inertial>
  </link>
  <link name="fore">
    <inertial>
      <origin xyz="0.4 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.005" ixy="0" ixz="0" iyy="0.06" iyz="0" izz="0.06"/>
    </inertial>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="upper"/>
    <origin xyz="0 0 0.3"/><axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <joint name="elbow" type="continuous">
    <parent link="upper"/><child link="fore"/>
    <origin xyz="1.0 0 0"/><axis xyz="0 1 0"/>
  </joint>
</robot>
"""


def test_the_example_scara_file_is_the_seed(rng):
    robot = scara.Robot.from_toml(SCARA_TOML)
    assert robot.name == "scara-3axis"
    assert robot.joint_names == ["j1", "j2", "j3"]
    assert robot.joint_types == ["revolute", "revolute", "prismatic"]
    assert_close(robot.rnea([0.0, 0.0, 0.5], [0.5, 0.25, 0.125], [1.0, 1.0, 1.0]), SEED_TAU, rtol=1e-12)
    # The same robot as the built-in one, at any state, by every method.
    seed = scara.Robot.seed_scara()
    q, qd, qdd = random_states(rng, seed, 50)
    assert_close(robot.rnea(q, qd, qdd), seed.rnea(q, qd, qdd))
    assert_close(robot.closed_form(q, qd, qdd), seed.rnea(q, qd, qdd))
    assert_close(robot.mass_matrix(q), seed.mass_matrix(q))
    # A path as str or pathlib, and the text itself, give the same robot.
    from_str = scara.Robot.from_toml(str(SCARA_TOML))
    from_text = scara.Robot.from_toml_str(SCARA_TOML.read_text(encoding="utf-8"))
    assert_close(from_str.rnea(q, qd, qdd), robot.rnea(q, qd, qdd), rtol=0)
    assert_close(from_text.rnea(q, qd, qdd), robot.rnea(q, qd, qdd), rtol=0)


def test_a_urdf_from_text_and_from_a_file(tmp_path):
    robot = scara.Robot.from_urdf_str(TWO_LINK_URDF)
    assert robot.name == "two_link"
    assert robot.joint_names == ["shoulder", "elbow"]
    assert robot.dof == 2
    path = tmp_path / "two_link.urdf"
    path.write_text(TWO_LINK_URDF, encoding="utf-8")
    assert scara.Robot.from_urdf(path).joint_names == ["shoulder", "elbow"]
    # Static torques by hand: both links straight out along x at q = 0, the
    # axes along y, gravity along −z: each joint holds the weight outboard of it.
    g = robot.gravity_torques([0.0, 0.0])
    assert_close(abs(g[1]), 1.0 * 9.81 * 0.4, rtol=1e-12)
    assert_close(abs(g[0]), 2.0 * 9.81 * 0.5 + 1.0 * 9.81 * 1.4, rtol=1e-12)
    assert np.sign(g[0]) == np.sign(g[1])
    assert_close(robot.jacobian([0.0, 0.0], frame="elbow")[:3, 0], [0.0, 0.0, -1.0], rtol=1e-12)


def test_robot_file_error_from_text_has_line_and_joint():
    bad = TWO_LINK_URDF.replace('<mass value="1.0"/>', '<mass value="-1.0"/>')
    with pytest.raises(scara.RobotFileError) as info:
        scara.Robot.from_urdf_str(bad)
    err = info.value
    assert isinstance(err, ValueError) and isinstance(err, scara.RobotError)
    assert err.joint_name == "elbow"
    lines = bad.splitlines()
    # The line of the link, or of its mass.
    assert err.line in (lines.index('  <link name="fore">') + 1, lines.index('      <mass value="-1.0"/>') + 1)
    assert str(err).startswith(f"line {err.line}, column")
    assert "elbow" in str(err) and "mass" in str(err)
    assert err.kind == "physics"
    assert err.file is None


def test_robot_file_error_names_the_file(tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text('name = "x"\n[[joints]]\na = 1.0\nmass = "heavy"\n', encoding="utf-8")
    with pytest.raises(scara.RobotFileError) as info:
        scara.Robot.from_toml(path)
    err = info.value
    assert err.file == str(path)
    assert err.line == 4
    assert str(err).startswith(f"{path}:4")


def test_robot_file_error_for_syntax_and_missing_files(tmp_path):
    with pytest.raises(scara.RobotFileError) as info:
        scara.Robot.from_toml_str("name = \n")
    assert info.value.kind == "syntax" and info.value.line == 1
    with pytest.raises(scara.RobotFileError) as info:
        scara.Robot.from_urdf_str("<robot name='x'><link name='a'>")
    assert info.value.kind == "syntax"
    with pytest.raises(scara.RobotFileError, match="no such file") as info:
        scara.Robot.from_urdf(tmp_path / "missing.urdf")
    assert info.value.kind == "io"
    with pytest.raises(scara.RobotFileError, match="directory"):
        scara.Robot.from_toml(tmp_path)
    with pytest.raises(scara.RobotFileError, match="empty"):
        scara.Robot.from_toml_str("   ")


def test_loader_warnings_are_python_warnings():
    mimic = TWO_LINK_URDF.replace(
        '<origin xyz="1.0 0 0"/><axis xyz="0 1 0"/>',
        '<origin xyz="1.0 0 0"/><axis xyz="0 1 0"/><mimic joint="shoulder"/>',
    )
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        scara.Robot.from_urdf_str(mimic)
    assert any(issubclass(w.category, UserWarning) for w in caught)


def test_a_robot_file_keeps_its_state_and_motion():
    puma = scara.Robot.from_toml(EXAMPLES / "puma560.toml")
    # [state] in degrees in the file, SI here.
    q, qd, qdd = puma.state
    assert_close(q, np.radians([0, 90, -90, 0, 0, 0]), rtol=1e-15)
    assert_close(qd, np.zeros(6), rtol=0) and qdd.shape == (6,)
    # [motion]: quintic waypoints, met at each waypoint's time.
    motion = puma.motion
    assert isinstance(motion, scara.Waypoints) and motion.dof == 6
    at, at_qd, _ = motion.sample(0.5)
    assert_close(at, np.radians([30, 60, -60, 20, 45, 10]), rtol=1e-14)
    assert_close(at_qd, np.radians([40, -40, 40, 30, 0, 20]), rtol=1e-14)
    # A file with a [state] and no [motion]; a URDF has neither.
    arm = scara.Robot.from_toml(EXAMPLES / "arm_mdh.toml")
    assert arm.state is not None and arm.motion is None
    urdf = scara.Robot.from_urdf_str(TWO_LINK_URDF)
    assert urdf.state is None and urdf.motion is None


def test_the_built_in_seed_carries_the_seeds_state_and_motion():
    seed = scara.Robot.seed_scara()
    q, qd, qdd = seed.state
    assert_close(np.concatenate([q, qd, qdd]), [0, 0, 0.5, 0.5, 0.25, 0.125, 1, 1, 1], rtol=0)
    assert isinstance(seed.motion, scara.ConstantAcceleration)
    assert_close(seed.prescribed(seed.motion, 0.25, 0.05).tau[0], seed.rnea(q, qd, qdd), rtol=1e-14)
    assert scara.Robot.puma560().state is None
