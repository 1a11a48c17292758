"""scara.plot: figures of runs on matplotlib, an optional dependency that
importing scara never pulls in."""

import pathlib
import subprocess
import sys

import numpy as np
import pytest

import scara
import scara.plot

EXAMPLES = pathlib.Path(__file__).resolve().parents[2] / "examples"


def seed_run():
    motion = scara.ConstantAcceleration([0, 0, 0.5], [0.5, 0.25, 0.125], [1, 1, 1])
    return scara.Robot.seed_scara().prescribed(motion, 0.25, 1e-3, methods="all")


def test_importing_scara_does_not_import_matplotlib():
    code = "import sys, scara, scara.plot; print('matplotlib' in sys.modules)"
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert result.stdout.strip() == "False"


def test_without_matplotlib_a_plot_names_the_extra():
    # Block matplotlib's import in a fresh interpreter, as if it were not installed.
    code = (
        "import sys; sys.modules['matplotlib'] = None; sys.modules['matplotlib.pyplot'] = None\n"
        "import scara, scara.plot\n"
        "run = scara.Robot.seed_scara().prescribed("
        "scara.ConstantAcceleration([0, 0, 0.5], [0.5, 0.25, 0.125], [1, 1, 1]), 0.25, 0.05)\n"
        "try:\n    scara.plot.plot_torques(run)\nexcept ImportError as e:\n    print(e)\n"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert "pip install scara[plot]" in result.stdout


@pytest.fixture
def pyplot():
    matplotlib = pytest.importorskip("matplotlib")
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    yield plt
    plt.close("all")


def test_plot_torques_draws_one_labelled_curve_per_joint(pyplot, tmp_path):
    run = seed_run()
    ax = scara.plot.plot_torques(run)
    lines = ax.get_lines()
    assert len(lines) == 3
    for i, line in enumerate(lines):
        np.testing.assert_array_equal(line.get_xdata(), run.t)
        np.testing.assert_array_equal(line.get_ydata(), run.tau[:, i])
    assert [line.get_label() for line in lines] == ["j1 (N·m)", "j2 (N·m)", "j3 (N)"]
    assert ax.get_xlabel() == "time t (s)" and ax.get_ylabel() == "joint torque / force τ (N·m, N)"
    assert ax.get_title() == "seed-scara: prescribed constant-acceleration motion"
    # The legend stands beside the axes, clear of the curves.
    ax.figure.canvas.draw()
    legend = ax.get_legend().get_window_extent()
    assert legend.x0 >= ax.get_window_extent().x1
    path = tmp_path / "torques.png"
    ax.figure.savefig(path)
    assert path.stat().st_size > 1000


def test_plot_options(pyplot):
    run = seed_run()
    fig, ax = pyplot.subplots()
    assert scara.plot.plot_torques(run, ax, method="closed_form", joints=["j3"], linewidth=3) is ax
    (line,) = ax.get_lines()
    np.testing.assert_array_equal(line.get_ydata(), run.tau_closed_form[:, 2])
    assert line.get_linewidth() == 3 and ax.get_ylabel() == "joint force f (N)"
    assert "(closed_form)" in ax.get_title()
    ax = scara.plot.plot_joints(run, "qd", joints=[0, -1])
    assert [line.get_label() for line in ax.get_lines()] == ["j1 (rad/s)", "j3 (m/s)"]
    puma = scara.Robot.puma560()
    sim = puma.simulate(np.zeros(6), np.zeros(6), 0.1, 0.01)
    ax = scara.plot.plot_torques(sim)
    assert len(ax.get_lines()) == 6 and ax.get_ylabel() == "joint torque τ (N·m)"
    assert ax.get_title().startswith("puma560: forward run under zero torque")
    with pytest.raises(ValueError, match="closed form"):
        scara.plot.plot_torques(puma.prescribed(scara.ConstantAcceleration([0] * 6, [0] * 6, [1] * 6), 0.1, 0.01,
                                                methods="all"), method="closed_form")
    with pytest.raises(ValueError, match="methods='all'"):
        scara.plot.plot_torques(puma.prescribed(scara.ConstantAcceleration([0] * 6, [0] * 6, [1] * 6), 0.1, 0.01),
                                method="lagrange")
    with pytest.raises(ValueError, match="only its applied torques"):
        scara.plot.plot_torques(sim, method="lagrange")
    with pytest.raises(ValueError, match="no joint named"):
        scara.plot.plot_torques(run, joints=["elbow"])
    with pytest.raises(ValueError, match="quantity"):
        scara.plot.plot_joints(run, "tau")


def test_one_panel_per_joint(pyplot):
    run = seed_run()
    axes = scara.plot.plot_torques(run, layout="joints")
    assert len(axes) == 3
    assert [a.get_ylabel() for a in axes] == ["j1 (N·m)", "j2 (N·m)", "j3 (N)"]
    for i, a in enumerate(axes):
        (line,) = a.get_lines()
        np.testing.assert_array_equal(line.get_ydata(), run.tau[:, i])
    assert axes[0].figure._suptitle.get_text() == "seed-scara: prescribed constant-acceleration motion"
    assert axes[-1].get_xlabel() == "time t (s)"
    fig, given = pyplot.subplots(2, 1)
    assert scara.plot.plot_torques(run, list(given), joints=[0, 2], layout="joints") == list(given)
    with pytest.raises(ValueError, match="layout"):
        scara.plot.plot_torques(run, layout="grid")
    with pytest.raises(ValueError, match="2 joints"):
        scara.plot.plot_torques(run, [given[0]], joints=[0, 2], layout="joints")


def test_plot_envelope_draws_each_motor_at_tau_over_g_and_g_qd(pyplot):
    robot = scara.Robot.from_toml(EXAMPLES / "flywheel.toml")
    run = robot.prescribed(scara.ConstantAcceleration([0], [2], [-4]), 0.5, 1e-3)
    (ax,) = scara.plot.plot_envelope(run)
    points = ax.collections[0].get_offsets()
    np.testing.assert_allclose(points[:, 0], 10 * run.qd[:, 0], rtol=1e-15)
    np.testing.assert_allclose(points[:, 1], run.tau[:, 0] / 10, rtol=1e-15)
    assert ax.get_title() == "hub (G = 10)" and ax.get_xlabel() == "motor speed G·q̇ (rad/s)"
    labels = {t.get_text() for t in ax.get_legend().get_texts()}
    assert labels == {"the run", "rated torque", "peak torque", "maximum speed"}
    # A summary given draws its envelope: no maximum speed, the torque lines across the panel.
    s = run.summary(motor_max_speed=[np.nan])
    (ax,) = scara.plot.plot_envelope(run, s, pyplot.subplots()[1])
    assert "maximum speed" not in {t.get_text() for t in ax.get_legend().get_texts()}
    # Only the joints with a drive or a motor have a panel: here the one given a motor.
    seed = seed_run()
    with pytest.raises(ValueError, match="no joint has a drive"):
        scara.plot.plot_envelope(seed)
    (ax,) = scara.plot.plot_envelope(seed, seed.summary(motor_peak_torque=[np.nan, 5.0, np.nan]))
    assert ax.get_title() == "j2 (G = 1)"
    with pytest.raises(ValueError, match="draws 1 motors, but ax holds 2"):
        scara.plot.plot_envelope(run, ax=list(pyplot.subplots(2)[1]))
