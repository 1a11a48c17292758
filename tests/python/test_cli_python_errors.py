"""The CLI and Python say the same sentence for the same fault: both load
through scara-io and word a core error with scara_io::core_error_message, so
the sentence after the decoration (the CLI's `error:` and file location,
Python's exception class) is one text. The binary is $SCARA_CLI, as in
test_cli_urdf_pinocchio.py."""

import re
import subprocess

import numpy as np
import pytest

import scara
from test_cli_urdf_pinocchio import EXAMPLES, cli_path

SEED_STATE = ["--q=0,0,0.5", "--qd=0.5,0.25,0.125", "--qdd=1,1,1"]


def sentence(python_message):
    """The core sentence of a Python message: its first line, after a `file:line:column: ` location."""
    first = python_message.splitlines()[0]
    return re.sub(r"^.*?:\d+:\d+: ", "", first)


def cli_error(command, path, *args):
    """What `scara-cli command path args` writes to stderr; it must fail."""
    done = subprocess.run([str(cli_path()), command, str(path), *args], capture_output=True, text=True, timeout=60)
    assert done.returncode != 0, done.stdout
    return done.stderr


def a_negative_mass(tmp_path):
    text = (EXAMPLES / "scara.toml").read_text(encoding="utf-8")
    first = text.index("mass = 1.0")
    second = text.index("mass = 1.0", first + 1)  # joint j2's link
    path = tmp_path / "negative_mass.toml"
    path.write_text(text[:second] + "mass = -2.0" + text[second + len("mass = 1.0"):], encoding="utf-8")
    return path, scara.Robot.from_toml


def a_malformed_urdf(tmp_path):
    path = tmp_path / "malformed.urdf"
    path.write_text('<robot name="broken"><link name="base"/><joint name="j1" type="revolute">', encoding="utf-8")
    return path, scara.Robot.from_urdf


@pytest.mark.parametrize("make", [a_negative_mass, a_malformed_urdf])
def test_a_bad_robot_file_gives_one_sentence(make, tmp_path):
    path, load = make(tmp_path)
    with pytest.raises(scara.RobotFileError) as info:
        load(path)
    said = sentence(str(info.value))
    assert len(said) > 10
    assert said in cli_error("torques", path, *SEED_STATE)


def test_the_negative_mass_names_its_joint(tmp_path):
    path, load = a_negative_mass(tmp_path)
    with pytest.raises(scara.RobotFileError) as info:
        load(path)
    assert info.value.joint_name == "j2"
    assert 'joint "j2"' in sentence(str(info.value))
    assert "-2" in sentence(str(info.value))


def test_a_core_error_at_run_time_gives_one_sentence(tmp_path):
    # The quill without mass, inertia or armature: forward dynamics finds D singular at j3.
    text = (EXAMPLES / "scara.toml").read_text(encoding="utf-8")
    quill = text.index('name = "j3"')
    rest = text[quill:].replace("mass = 0.5", "mass = 0.0", 1)
    rest = rest.replace('inertia = { rod = { length = 1.0, axis = "z" } }', "inertia = [0, 0, 0, 0, 0, 0]", 1)
    path = tmp_path / "massless_quill.toml"
    path.write_text(text[:quill] + rest, encoding="utf-8")
    with pytest.raises(scara.RobotError) as info:
        scara.Robot.from_toml(path).forward_dynamics([0, 0, 0.5], [0, 0, 0], [0, 0, 0])
    assert (info.value.joint, info.value.joint_name) == (2, "j3")
    said = str(info.value)
    assert said.startswith('the mass matrix is singular at joint "j3"')
    assert said in cli_error("simulate", path, "--forward")


def test_a_wrong_length_state_names_the_same_numbers():
    # A q of 2 values for the 3-joint seed: the CLI checks its flag, Python its
    # array; both name the argument, the length given and the robot's dof.
    with pytest.raises(scara.DimensionError) as info:
        scara.Robot.from_toml(EXAMPLES / "scara.toml").rnea([0, 0], [0, 0, 0], [0, 0, 0])
    assert (info.value.quantity, info.value.found) == ("q", (2,))
    said = cli_error("torques", EXAMPLES / "scara.toml", "--q=0,0", "--qd=0,0,0", "--qdd=0,0,0")
    assert re.search(r"--q has 2 values?, but robot .* has 3 joints", said), said
    assert "(3,)" in str(info.value)
