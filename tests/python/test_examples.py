"""The scripts of examples/python, each run as a user runs it (a child
process of this Python, so against the installed scara) at a small size:
each must exit 0, print its result, and pass the checks it asserts itself.
Every script in the folder has a case here, so none can rot unrun."""

import importlib.metadata
import importlib.util
import pathlib
import subprocess
import sys

import pytest

EXAMPLES = pathlib.Path(__file__).resolve().parents[2] / "examples" / "python"


def needs(*modules):
    """Skips (a failure under CI) when a module the script imports is missing."""
    for module in modules:
        if importlib.util.find_spec(module) is None:
            pytest.skip(f"{module} is not installed")


def run(script, *args, cwd, expect=0):
    done = subprocess.run(
        [sys.executable, str(EXAMPLES / script), *map(str, args)],
        cwd=cwd,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert done.returncode == expect, f"{script} exited {done.returncode}\n{done.stdout}\n{done.stderr}"
    return done.stdout, done.stderr


def test_motor_sizing_of_the_ur5_with_a_payload_writes_its_plot(tmp_path):
    needs("matplotlib")
    try:
        importlib.metadata.distribution("example-robot-data")
    except importlib.metadata.PackageNotFoundError:
        pytest.skip("example-robot-data is not installed")
    plot = tmp_path / "torques.png"
    out, _ = run("motor_sizing.py", "--payload", 3, "--dt", 0.02, "--plot", plot, cwd=tmp_path)
    assert "ur5: 6 joints, 3.0 kg payload, 151 samples" in out, out
    for heading in ["peak", "rms", "shoulder_pan_joint", "wrist_3_joint", "= −Jᵀw", "working hardest: shoulder_lift_joint", f"plotted to {plot}"]:
        assert heading in out, out
    assert plot.read_bytes().startswith(b"\x89PNG\r\n\x1a\n")


def test_motor_sizing_takes_any_urdf_and_refuses_a_bad_one_naming_it(tmp_path):
    needs("matplotlib")
    gripper = EXAMPLES.parent / "gripper.urdf"
    out, _ = run("motor_sizing.py", gripper, "--payload", 0.5, "--dt", 0.05, "--plot", tmp_path / "g.png", cwd=tmp_path)
    assert "arm-gripper: 4 joints, 0.5 kg payload" in out, out
    bad = tmp_path / "bad.urdf"
    bad.write_text('<robot name="r"><link name="a"/><joint name="j" type="revolute"><parent link="a"/></joint></robot>')
    _, err = run("motor_sizing.py", bad, "--plot", tmp_path / "bad.png", cwd=tmp_path, expect=2)
    assert "bad.urdf" in err and "Traceback" not in err, err
    assert not (tmp_path / "bad.png").exists()
    _, err = run("motor_sizing.py", tmp_path / "missing.urdf", cwd=tmp_path, expect=2)
    assert "missing.urdf" in err and "Traceback" not in err, err


def test_mpc_derivatives_over_a_short_horizon(tmp_path):
    out, _ = run("mpc_derivatives.py", "--horizon", 20, cwd=tmp_path)
    assert "A (20, 12, 12), B (20, 12, 6)" in out, out
    assert "error ratio for half the perturbation" in out, out
    _, err = run("mpc_derivatives.py", "--horizon", 0, cwd=tmp_path, expect=2)
    assert "--horizon" in err, err


def test_identification_end_to_end_predicts_a_second_recording_within_the_noise(tmp_path):
    robot = tmp_path / "identified.toml"
    out, _ = run(
        "identification.py", "--period", 6, "--harmonics", 4, "--dt", 0.004, "--evaluations", 60,
        "--output", robot, cwd=tmp_path,
    )
    assert "to within the noise" in out and f"written to {robot}" in out, out
    assert robot.read_text(encoding="utf-8").startswith(("#", "name", "["))


def test_identification_refuses_a_bad_period_naming_it(tmp_path):
    _, err = run("identification.py", "--period", -1, cwd=tmp_path, expect=2)
    assert "period" in err and "Traceback" not in err, err


@pytest.mark.parametrize("scheduler", ["threads", "processes"])
def test_dask_batch_equals_one_call(tmp_path, scheduler):
    needs("dask")
    out, _ = run("dask_batch.py", "--states", 20_000, "--chunk", 3_000, "--scheduler", scheduler, cwd=tmp_path)
    assert f"20000 states in 7 blocks, {scheduler} scheduler" in out, out
    assert "bit for bit" in out, out


def test_every_example_script_is_run_here():
    source = pathlib.Path(__file__).read_text(encoding="utf-8")
    scripts = sorted(p.name for p in EXAMPLES.glob("*.py"))
    assert scripts, f"no scripts in {EXAMPLES}"
    unrun = [s for s in scripts if f'run("{s}"' not in source]
    assert not unrun, f"examples without a test: {unrun}"
