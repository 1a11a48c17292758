"""scara-cli against Pinocchio, an independent implementation.

Real URDFs from example-robot-data go through `scara-cli torques --format json`
and must give Pinocchio's `rnea` to 1e-9 relative; DH robots written as URDF by
`scara-cli convert --to urdf` and loaded by Pinocchio must give scara's own
torques. Pinocchio's URDF loader ignores `<dynamics>` friction, so torques are
compared with `--no-friction`; its gravity is (0, 0, -9.81), as scara's.

The binary is `target/release/scara-cli` from the repository root, or $SCARA_CLI.
"""

import glob
import json
import os
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"


def cli_path():
    path = Path(os.environ.get("SCARA_CLI", ROOT / "target" / "release" / "scara-cli"))
    assert path.is_file(), f"scara-cli not found at {path}: build it with `cargo build --release -p scara-cli`"
    return path


def run(*args, expect=0):
    done = subprocess.run([str(cli_path()), *map(str, args)], capture_output=True, text=True, timeout=120)
    assert done.returncode == expect, f"exit {done.returncode}\nstdout:\n{done.stdout}\nstderr:\n{done.stderr}"
    return done


def run_json(*args):
    return json.loads(run(*args, "--format", "json").stdout)


def robots_dir():
    """example-robot-data's robots/ folder inside the environment's share dir."""
    candidates = glob.glob(os.path.join(sys.prefix, "**", "example-robot-data", "robots"), recursive=True)
    try:
        import example_robot_data  # noqa: F401  (present in some builds as a Python module)

        candidates += glob.glob(
            os.path.join(os.path.dirname(example_robot_data.__file__), "**", "robots"), recursive=True
        )
    except ImportError:
        pass
    assert candidates, "example-robot-data is not installed (pip install example-robot-data)"
    return Path(candidates[0])


def erd(relative):
    path = robots_dir() / relative
    assert path.is_file(), path
    return path


def as_list(v):
    return ",".join(repr(float(x)) for x in v)


def pin_configuration(model, names, q):
    """Pinocchio's q for scara's joint values `q` (by joint name); continuous joints take (cos, sin)."""
    qp = pin.neutral(model)
    for name, value in zip(names, q):
        joint = model.joints[model.getJointId(name)]
        if joint.nq == 2:
            qp[joint.idx_q : joint.idx_q + 2] = [np.cos(value), np.sin(value)]
        else:
            qp[joint.idx_q] = value
    return qp


def pin_vector(model, names, v):
    out = np.zeros(model.nv)
    for name, value in zip(names, v):
        out[model.joints[model.getJointId(name)].idx_v] = value
    return out


def from_pin(model, names, tau):
    return np.array([tau[model.joints[model.getJointId(name)].idx_v] for name in names])


def random_state(rng, dof):
    return rng.uniform(-np.pi, np.pi, dof), rng.uniform(-2, 2, dof), rng.uniform(-3, 3, dof)


def assert_close(ours, theirs, rtol=1e-9):
    ours, theirs = np.asarray(ours), np.asarray(theirs)
    scale = max(1.0, np.abs(theirs).max())
    assert np.abs(ours - theirs).max() <= rtol * scale, f"\nscara:     {ours}\npinocchio: {theirs}"


def check_torques_against_pinocchio(urdf_path, model, states=20, seed=1):
    rng = np.random.default_rng(seed)
    data = model.createData()
    names = None
    for _ in range(states):
        dof = run_json("info", urdf_path)["dof"]
        q, qd, qdd = random_state(rng, dof)
        out = run_json(
            "torques", urdf_path, "--method", "rnea", "--no-friction", f"--q={as_list(q)}", f"--qd={as_list(qd)}",
            f"--qdd={as_list(qdd)}",
        )
        names = out["joints"]
        assert out["q"] == pytest.approx(list(q), abs=0)
        tau = pin.rnea(
            model, data, pin_configuration(model, names, q), pin_vector(model, names, qd),
            pin_vector(model, names, qdd),
        )
        assert_close(out["torques"]["rnea"], from_pin(model, names, tau))
    return names


def test_ur5_torques_match_pinocchio_at_random_states():
    path = erd("ur_description/urdf/ur5_robot.urdf")
    model = pin.buildModelFromUrdf(str(path))
    names = check_torques_against_pinocchio(path, model, states=40)
    # Pinocchio's joint order (depth-first) is scara's.
    assert names == list(model.names)[1:]


def test_ur5_lagrange_and_rnea_agree_through_the_cli():
    path = erd("ur_description/urdf/ur5_robot.urdf")
    out = run_json("torques", path, "--q=0.1,-0.5,1.0,0.3,-0.7,0.2", "--qd=1,2,-1,0.5,0.3,-2", "--qdd=0.5,1,1,-1,2,3")
    assert set(out["torques"]) == {"rnea", "lagrange"}
    assert_close(out["torques"]["lagrange"], out["torques"]["rnea"], rtol=1e-10)
    assert out["max_difference"] < 1e-9


@pytest.mark.parametrize(
    "relative",
    [
        "ur_description/urdf/ur5_gripper.urdf",  # fixed joints to merge
        "panda_description/urdf/panda.urdf",  # a hand with two fingers: a tree, a mimic joint
        "z1_description/urdf/z1.urdf",
        "kinova_description/robots/kinova.urdf",
        "double_pendulum_description/urdf/double_pendulum_continuous.urdf",  # continuous joints
        "so_arm_description/urdf/so101.urdf",
        "xarm_description/urdf/xarm7.urdf",
    ],
)
def test_more_real_urdfs_match_pinocchio(relative):
    matches = list(robots_dir().glob(f"**/{Path(relative).name}"))
    assert matches, relative
    path = matches[0]
    model = pin.buildModelFromUrdf(str(path))
    names = check_torques_against_pinocchio(path, model, states=8)
    assert sorted(names) == sorted(list(model.names)[1:])
    assert names == list(model.names)[1:], "joint order differs from Pinocchio's"


def test_ur5_mass_matrix_jacobian_and_poses_match_pinocchio():
    path = erd("ur_description/urdf/ur5_robot.urdf")
    model = pin.buildModelFromUrdf(str(path))
    data = model.createData()
    rng = np.random.default_rng(7)
    for _ in range(5):
        q, qd, _ = random_state(rng, model.nv)
        terms = run_json("terms", path, f"--q={as_list(q)}", f"--qd={as_list(qd)}")
        mass = pin.crba(model, data, q)
        mass = np.triu(mass) + np.triu(mass, 1).T
        assert_close(np.array(terms["mass_matrix"]), mass)
        assert_close(terms["gravity_torques"], pin.computeGeneralizedGravity(model, data, q))
        nle = pin.nonLinearEffects(model, data, q, qd)
        assert_close(np.array(terms["velocity_terms"]) + terms["gravity_torques"], nle)
        assert_close(np.array(terms["coriolis_matrix"]) @ qd, np.array(terms["velocity_terms"]))

        fk = run_json("fk", path, f"--q={as_list(q)}")
        pin.forwardKinematics(model, data, q)
        frames = {f["name"]: f for f in fk["frames"]}
        for jid in range(1, model.njoints):
            frame = frames[model.names[jid]]
            assert_close(frame["position"], data.oMi[jid].translation)
            assert_close(np.array(frame["rotation"]), data.oMi[jid].rotation)

        jac = run_json("jacobian", path, f"--q={as_list(q)}", "--frame", "wrist_3_joint")
        pin.computeJointJacobians(model, data, q)
        expected = pin.getJointJacobian(model, data, model.njoints - 1, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
        assert_close(np.array(jac["jacobian"]), expected)


def dynamics_of(urdf_path):
    """Each moving joint's <dynamics damping friction>, read with the standard library."""
    out = {}
    for joint in ET.parse(urdf_path).getroot().iter("joint"):
        d = joint.find("dynamics")
        if d is not None:
            out[joint.get("name")] = (float(d.get("damping", 0)), float(d.get("friction", 0)))
    return out


def test_tree_gripper_matches_pinocchio_and_friction_is_read():
    path = EXAMPLES / "gripper.urdf"
    model = pin.buildModelFromUrdf(str(path))
    names = check_torques_against_pinocchio(path, model, states=20)
    assert names == ["shoulder", "elbow", "finger_left_joint", "finger_right_joint"]
    # Friction: the difference with and without it is b·q̇ + f_c·sign(q̇), from the file.
    q, qd, qdd = [0.3, -0.4, 0.01, 0.02], [0.7, -1.5, 0.1, -0.05], [0.0, 0.0, 0.0, 0.0]
    args = [f"--q={as_list(q)}", f"--qd={as_list(qd)}", f"--qdd={as_list(qdd)}", "--method", "rnea"]
    done = run("torques", path, *args, "--format", "json")
    assert "mimics" in done.stderr
    with_friction = np.array(json.loads(done.stdout)["torques"]["rnea"])
    without = np.array(run_json("torques", path, *args, "--no-friction")["torques"]["rnea"])
    dyn = dynamics_of(path)
    expected = [dyn.get(n, (0, 0))[0] * v + dyn.get(n, (0, 0))[1] * np.sign(v) for n, v in zip(names, qd)]
    assert_close(with_friction - without, expected, rtol=1e-12)


@pytest.mark.parametrize("example", ["scara.toml", "puma560.toml", "arm_mdh.toml"])
def test_dh_robots_converted_to_urdf_give_the_same_torques_in_pinocchio(example, tmp_path):
    source = EXAMPLES / example
    urdf = tmp_path / (source.stem + ".urdf")
    run("convert", source, "--to", "urdf", "-o", urdf)
    model = pin.buildModelFromUrdf(str(urdf))
    data = model.createData()
    info = run_json("info", source)
    names = [j["name"] for j in info["joints"]]
    assert list(model.names)[1:] == names
    # URDF has no armature; scara's rigid model includes the file's, so Pinocchio is given it too.
    armature = model.armature.copy()
    for joint in info["joints"]:
        armature[model.joints[model.getJointId(joint["name"])].idx_v] = joint.get("armature", 0.0)
    model.armature = armature
    assert example != "arm_mdh.toml" or armature.max() > 0
    rng = np.random.default_rng(3)
    for _ in range(15):
        q, qd, qdd = random_state(rng, info["dof"])
        state = [f"--q={as_list(q)}", f"--qd={as_list(qd)}", f"--qdd={as_list(qdd)}"]
        ours = run_json("torques", source, "--method", "rnea", "--no-friction", *state)["torques"]["rnea"]
        theirs = pin.rnea(model, data, pin_configuration(model, names, q), qd, qdd)
        assert_close(ours, from_pin(model, names, theirs))


def test_seed_scara_through_pinocchio_gives_the_seed_figures(tmp_path):
    urdf = tmp_path / "scara.urdf"
    run("convert", EXAMPLES / "scara.toml", "--to", "urdf", "-o", urdf)
    model = pin.buildModelFromUrdf(str(urdf))
    q = pin_configuration(model, ["j1", "j2", "j3"], [0.0, 0.0, 0.5])  # j1, j2 have no limits: continuous
    tau = pin.rnea(model, model.createData(), q, np.array([0.5, 0.25, 0.125]), np.ones(3))
    assert_close(tau, [17 / 6, -1.0, 0.5 - 0.5 * 9.81], rtol=1e-12)


def test_urdf_to_toml_round_trip_keeps_the_torques(tmp_path):
    for path in [erd("ur_description/urdf/ur5_gripper.urdf"), EXAMPLES / "gripper.urdf"]:
        toml = tmp_path / (path.stem + ".toml")
        run("convert", path, "--to", "toml", "-o", toml)
        dof = run_json("info", path)["dof"]
        rng = np.random.default_rng(11)
        q, qd, qdd = random_state(rng, dof)
        state = [f"--q={as_list(q)}", f"--qd={as_list(qd)}", f"--qdd={as_list(qdd)}"]
        a = run_json("torques", path, *state)
        b = run_json("torques", toml, *state)
        assert a["joints"] == b["joints"]
        assert_close(b["torques"]["rnea"], a["torques"]["rnea"], rtol=1e-12)
