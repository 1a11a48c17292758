"""Plots of scara's runs on matplotlib, an optional dependency.

``pip install scara[plot]`` installs matplotlib; importing scara (or this
module) never imports it, each function does when called.

>>> import scara, scara.plot
>>> robot = scara.Robot.seed_scara()
>>> run = robot.prescribed(scara.ConstantAcceleration([0, 0, 0.5], [0.5, 0.25, 0.125], [1, 1, 1]), 0.25, 1e-3)
>>> ax = scara.plot.plot_torques(run)        # the seed's torque-time picture, titled with robot and motion
>>> ax.figure.savefig("torques.svg")         # doctest: +SKIP
>>> axes = scara.plot.plot_torques(run, layout="joints")   # one panel per joint

``plot_envelope(run)`` draws each motor's torque against its speed over the
run within its rated torque, peak torque and maximum speed (a robot with
drives: ``gear_ratio``, ``motor_rated_torque``, … in its file).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, List, Optional, Sequence, Union

from scara import _core

if TYPE_CHECKING:
    from matplotlib.axes import Axes

    from scara._core import Trajectory as _Result

__all__ = ["plot_torques", "plot_joints", "plot_envelope"]

# The units the native module gives every front end, by joint type.
_TORQUE_UNITS = _core.UNITS["tau"]
_JOINT_UNITS = {quantity: _core.UNITS[quantity] for quantity in ("q", "qd", "qdd")}
_JOINT_LABELS = {"q": "position", "qd": "velocity", "qdd": "acceleration"}


def _pyplot() -> Any:
    try:
        import matplotlib.pyplot as plt
    except ImportError as e:  # pragma: no cover - depends on the environment
        raise ImportError(
            "scara.plot needs matplotlib, an optional dependency of scara: "
            "pip install scara[plot] (or pip install matplotlib)"
        ) from e
    return plt


def _axes(ax: Optional[Axes]) -> Axes:
    if ax is not None:
        return ax
    # Constrained layout keeps a legend placed beside the axes inside the figure.
    _, ax = _pyplot().subplots(layout="constrained")
    return ax


def _effort_label(kinds: Sequence[str]) -> str:
    """The torque axis's title: torque (N·m) for revolute joints, force (N)
    for prismatic ones, both only when both occur."""
    if all(k == "prismatic" for k in kinds):
        return "joint force f (N)"
    if all(k == "revolute" for k in kinds):
        return "joint torque τ (N·m)"
    return "joint torque / force τ (N·m, N)"


def _legend_beside(ax: Axes) -> None:
    """A legend to the right of the axes, clear of the curves."""
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0)


def _units(kinds: Sequence[str], table: dict[str, str]) -> str:
    units = sorted({table[k] for k in kinds}, key=list(table.values()).index)
    return ", ".join(units)


def plot_torques(
    result: _Result,
    ax: Union[None, Axes, Sequence[Axes]] = None,
    *,
    method: str = "rnea",
    joints: Optional[Sequence[Union[int, str]]] = None,
    title: Optional[str] = None,
    layout: str = "together",
    **line_options: Any,
) -> Union[Axes, List[Axes]]:
    """Joint torques and forces against time, one curve per joint.

    Args:
        result: what ``Robot.prescribed`` or ``Robot.simulate`` returned.
        ax: the matplotlib Axes to draw on (for ``layout="joints"``, one per
            joint drawn); None for a new figure.
        method: for a prescribed run, whose torques: ``"rnea"`` (the
            default), ``"lagrange"`` or ``"closed_form"`` (the last two need
            a run made with ``methods="all"``). A simulation has only the
            applied torques.
        joints: which joints, by index or name; None for all.
        title: the title; None for the robot and the run (``result.robot_name``
            and ``result.motion``), and the method where it is not RNEA.
        layout: ``"together"`` (every joint on one Axes, the legend beside
            it) or ``"joints"`` (one Axes per joint, stacked, sharing the time axis).
        **line_options: passed to every ``Axes.plot`` call (``linewidth=2``, …).

    Returns:
        the Axes drawn on; for ``layout="joints"`` a list of them, one per
        joint. The torque axis says "joint torque τ (N·m)" for revolute
        joints, "joint force f (N)" for prismatic ones, and both only where
        both occur; each curve is labelled with its joint's name and unit.

    Raises:
        ImportError: matplotlib is not installed (``pip install scara[plot]``).
        ValueError: an unknown method or layout, or a method the run does not have.
    """
    attribute = {"rnea": "tau", "lagrange": "tau_lagrange", "closed_form": "tau_closed_form"}.get(method)
    if attribute is None:
        raise ValueError(f"method is {method!r}, expected 'rnea', 'lagrange' or 'closed_form'")
    if layout not in ("together", "joints"):
        raise ValueError(f"layout is {layout!r}, expected 'together' or 'joints'")
    if method != "rnea" and not hasattr(result, attribute):
        raise ValueError(f"a simulation has only its applied torques, not method={method!r}")
    tau = getattr(result, attribute)
    if tau is None:
        why = "the closed form applies to the seed's SCARA only" if method == "closed_form" else ""
        raise ValueError(f"this run has no {method} torques: run Robot.prescribed with methods='all'; {why}".rstrip("; "))
    chosen = _chosen(result, joints)
    if title is None:
        title = f"{result.robot_name}: {result.motion}" + ("" if method == "rnea" else f" ({method})")
    if layout == "joints":
        return _per_joint(result, tau, chosen, ax, title, line_options)
    ax = _axes(ax)  # type: ignore[arg-type]
    for i in chosen:
        kind = result.joint_types[i]
        name = result.joint_names[i]
        ax.plot(result.t, tau[:, i], label=f"{name} ({_TORQUE_UNITS[kind]})", **line_options)
    ax.set_xlabel("time t (s)")
    ax.set_ylabel(_effort_label([result.joint_types[i] for i in chosen]))
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    _legend_beside(ax)
    return ax


def _per_joint(
    result: _Result, tau: Any, chosen: list[int], ax: Any, title: str, line_options: dict[str, Any]
) -> List[Axes]:
    """One Axes per chosen joint, stacked, each titled by its joint and unit."""
    if ax is None:
        figure, axes = _pyplot().subplots(len(chosen), 1, sharex=True, squeeze=False, layout="constrained",
                                          figsize=(6.4, 1.6 + 1.4 * len(chosen)))
        axes = list(axes[:, 0])
        figure.suptitle(title)
    else:
        axes = list(ax)
        if len(axes) != len(chosen):
            raise ValueError(f"layout='joints' draws {len(chosen)} joints, but ax holds {len(axes)} Axes")
        axes[0].set_title(title)
    for axis, i in zip(axes, chosen):
        kind = result.joint_types[i]
        label = f"{result.joint_names[i]} ({_TORQUE_UNITS[kind]})"
        axis.plot(result.t, tau[:, i], label=label, **line_options)
        axis.set_ylabel(label)
        axis.grid(True, alpha=0.3)
    axes[-1].set_xlabel("time t (s)")
    return axes


def plot_joints(
    result: _Result,
    quantity: str = "q",
    ax: Optional[Axes] = None,
    *,
    joints: Optional[Sequence[Union[int, str]]] = None,
    title: Optional[str] = None,
    **line_options: Any,
) -> Axes:
    """Joint positions (``"q"``), velocities (``"qd"``) or accelerations
    (``"qdd"``) against time, one curve per joint, labelled with units.

    Args:
        result: what ``Robot.prescribed`` or ``Robot.simulate`` returned.
        quantity: ``"q"``, ``"qd"`` or ``"qdd"``.
        ax: the matplotlib Axes to draw on; None for a new figure.
        joints: which joints, by index or name; None for all.
        title: the Axes' title; None for the robot, the quantity and the run.
        **line_options: passed to every ``Axes.plot`` call.

    Returns:
        the Axes drawn on.

    Raises:
        ImportError: matplotlib is not installed (``pip install scara[plot]``).
        ValueError: an unknown quantity.
    """
    if quantity not in _JOINT_UNITS:
        raise ValueError(f"quantity is {quantity!r}, expected 'q', 'qd' or 'qdd'")
    values = getattr(result, quantity)
    units = _JOINT_UNITS[quantity]
    ax = _axes(ax)
    chosen = _chosen(result, joints)
    for i in chosen:
        kind = result.joint_types[i]
        ax.plot(result.t, values[:, i], label=f"{result.joint_names[i]} ({units[kind]})", **line_options)
    kinds = [result.joint_types[i] for i in chosen]
    ax.set_xlabel("time t (s)")
    ax.set_ylabel(f"joint {_JOINT_LABELS[quantity]} {quantity} ({_units(kinds, units)})")
    ax.set_title(title if title is not None else f"{result.robot_name}: joint {_JOINT_LABELS[quantity]}s, {result.motion}")
    ax.grid(True, alpha=0.3)
    _legend_beside(ax)
    return ax


def plot_envelope(
    result: _Result,
    summary: Any = None,
    ax: Union[None, Axes, Sequence[Axes]] = None,
    *,
    title: Optional[str] = None,
    **marker_options: Any,
) -> List[Axes]:
    """Each motor's torque τ/G against its speed G·q̇ at every sample of the
    run, one Axes per joint with a drive, within the motor's envelope: its
    rated torque and peak torque (±, out to the maximum speed where it is
    given) and its maximum speed (±).

    Args:
        result: what ``Robot.prescribed`` or ``Robot.simulate`` returned.
        summary: the run's ``Summary`` (``result.summary(...)``, with its
            motors' envelope); None for ``result.summary()``.
        ax: the Axes to draw on, one per joint with a drive; None for a new figure.
        title: the figure's (or first Axes') title; None for the robot and the run.
        **marker_options: passed to every ``Axes.scatter`` call of the samples.

    Returns:
        the Axes drawn on, one per joint with a drive, in the robot's order.

    Raises:
        ImportError: matplotlib is not installed (``pip install scara[plot]``).
        ValueError: no joint has a drive, or ``ax`` holds another number of Axes.
    """
    import numpy as np

    s = result.summary() if summary is None else summary
    chosen = [i for i, g in enumerate(s.gear_ratio) if not np.isnan(g)]
    if not chosen:
        raise ValueError(
            "no joint has a drive or a motor envelope (gear_ratio, motor_inertia, motor_rated_torque, …): "
            "there is no motor side to draw"
        )
    if title is None:
        title = f"{result.robot_name}: motor torque against speed, {result.motion}"
    if ax is None:
        columns = int(np.ceil(np.sqrt(len(chosen))))
        rows = int(np.ceil(len(chosen) / columns))
        figure, grid = _pyplot().subplots(rows, columns, squeeze=False, layout="constrained",
                                          figsize=(4.8 * columns, 3.6 * rows))
        axes = list(grid.ravel())
        for extra in axes[len(chosen):]:
            extra.set_visible(False)
        axes = axes[: len(chosen)]
        figure.suptitle(title)
    else:
        axes = [ax] if not isinstance(ax, Sequence) else list(ax)
        if len(axes) != len(chosen):
            raise ValueError(f"plot_envelope draws {len(chosen)} motors, but ax holds {len(axes)} Axes")
        axes[0].set_title(title)
    options = {"s": 4, **marker_options}
    for axis, i in zip(axes, chosen):
        g = s.gear_ratio[i]
        speed, torque = g * result.qd[:, i], result.tau[:, i] / g
        axis.scatter(speed, torque, label="the run", **options)
        rated, peak, top = s.motor_rated_torque[i], s.motor_peak_torque[i], s.motor_max_speed[i]
        reach = (-top, top) if not np.isnan(top) else None
        for value, label, color in ((rated, "rated torque", "tab:green"), (peak, "peak torque", "tab:red")):
            if np.isnan(value):
                continue
            if reach is None:
                axis.axhline(value, color=color, label=label)
                axis.axhline(-value, color=color)
            else:
                axis.hlines([value, -value], *reach, colors=color, label=label)
        if reach is not None:
            axis.axvline(top, color="tab:gray", label="maximum speed")
            axis.axvline(-top, color="tab:gray")
        axis.set_title(f"{result.joint_names[i]} (G = {g:g})")
        axis.set_xlabel("motor speed G·q̇ (rad/s)")
        axis.set_ylabel("motor torque τ/G (N·m)")
        axis.grid(True, alpha=0.3)
        axis.legend(fontsize="small")
    return axes


def _chosen(result: _Result, joints: Optional[Sequence[Union[int, str]]]) -> list[int]:
    names = list(result.joint_names)
    if joints is None:
        return list(range(len(names)))
    chosen = []
    for joint in joints:
        if isinstance(joint, str):
            if joint not in names:
                raise ValueError(f"no joint named {joint!r}: the joints are {names}")
            chosen.append(names.index(joint))
        else:
            index = int(joint)
            if not -len(names) <= index < len(names):
                raise ValueError(f"joint {index} does not exist: the robot has joints 0 to {len(names) - 1}")
            chosen.append(index % len(names))
    return chosen
