"""`scara-cli torques --states`: the CLI's streamed batch equals Python's
`robot.rnea` on the same states (both the core's SIMD batch RNEA, reached
through two front ends), and `simulate --report` equals `result.summary()`.
The binary is $SCARA_CLI, as in test_cli_urdf_pinocchio.py."""

import json
import os
import pathlib
import subprocess

import numpy as np

import scara
from conftest import random_states

ROOT = pathlib.Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"


def cli_path():
    # As test_cli_urdf_pinocchio.py finds it, without importing that module's Pinocchio.
    path = pathlib.Path(os.environ.get("SCARA_CLI", ROOT / "target" / "release" / "scara-cli"))
    assert path.is_file(), f"scara-cli not found at {path}: build it with `cargo build --release -p scara-cli`"
    return path


def cli(*args, stdin=None):
    done = subprocess.run([str(cli_path()), *args], capture_output=True, text=True, timeout=120, input=stdin)
    assert done.returncode == 0, done.stderr
    return done.stdout


def test_states_rows_equal_python_rnea_batch(tmp_path, rng):
    robot = scara.Robot.from_toml(EXAMPLES / "puma560.toml")
    q, qd, qdd = random_states(rng, robot, 4099)  # a whole chunk of 4096 and three states beyond
    names = robot.joint_names
    header = [f"{p}_{j}" for p in ("q", "qd", "qdd") for j in names]
    path = tmp_path / "states.csv"
    np.savetxt(path, np.hstack([q, qd, qdd]), delimiter=",", header=",".join(header), comments="", fmt="%.17g")
    out = cli("torques", str(EXAMPLES / "puma560.toml"), "--states", str(path), "-f", "csv")
    assert out.splitlines()[0] == ",".join(f"tau_{j}" for j in names)
    tau = np.loadtxt(out.splitlines()[1:], delimiter=",")
    np.testing.assert_array_equal(tau, robot.rnea(q, qd, qdd))
    piped = cli("torques", str(EXAMPLES / "puma560.toml"), "--states", "-", "-f", "json", stdin=path.read_text())
    np.testing.assert_allclose(np.array(json.loads(piped)), tau, rtol=1e-15, atol=0)


def test_simulate_report_equals_the_summary():
    robot = scara.Robot.from_toml(EXAMPLES / "arm_mdh.toml")
    doc = json.loads(cli("simulate", str(EXAMPLES / "arm_mdh.toml"), "--report", "-f", "json"))
    # The same run in Python: the file's [motion], or its [state] as a constant acceleration.
    motion = robot.motion if robot.motion is not None else scara.ConstantAcceleration(*robot.state)
    summary = robot.prescribed(motion, 0.25, 1e-3).summary()
    for key in ("peak_effort", "rms_effort", "peak_velocity", "peak_power", "mean_power", "rms_power", "energy",
                "regenerated_energy"):
        np.testing.assert_allclose([j[key] for j in doc["joints"]], getattr(summary, key), rtol=1e-12, err_msg=key)
    shares = [np.nan if j["effort_share"] is None else j["effort_share"] for j in doc["joints"]]
    np.testing.assert_allclose(shares, summary.effort_share, rtol=1e-12)
    np.testing.assert_allclose(doc["total"]["energy"], summary.total_energy, rtol=1e-12)
