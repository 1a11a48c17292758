"""Plots of scara's runs on matplotlib, an optional dependency.

``pip install scara[plot]`` installs matplotlib; importing scara (or this
module) never imports it, each function does when called.

>>> import scara, scara.plot
>>> robot = scara.Robot.seed_scara()
>>> run = robot.prescribed(scara.ConstantAcceleration([0, 0, 0.5], [0.5, 0.25, 0.125], [1, 1, 1]), 0.25, 1e-3)
>>> ax = scara.plot.plot_torques(run)        # the seed's "MBD Simulation Result" picture
>>> ax.figure.savefig("torques.svg")         # doctest: +SKIP
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, Optional, Sequence, Union

if TYPE_CHECKING:
    from matplotlib.axes import Axes

    from scara._core import Trajectory as _Result

__all__ = ["plot_torques", "plot_joints"]

_TORQUE_UNITS = {"revolute": "N·m", "prismatic": "N"}
_JOINT_UNITS = {
    "q": {"revolute": "rad", "prismatic": "m"},
    "qd": {"revolute": "rad/s", "prismatic": "m/s"},
    "qdd": {"revolute": "rad/s²", "prismatic": "m/s²"},
}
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
    _, ax = _pyplot().subplots()
    return ax


def _units(kinds: Sequence[str], table: dict[str, str]) -> str:
    units = sorted({table[k] for k in kinds}, key=list(table.values()).index)
    return ", ".join(units)


def plot_torques(
    result: _Result,
    ax: Optional[Axes] = None,
    *,
    method: str = "rnea",
    joints: Optional[Sequence[Union[int, str]]] = None,
    title: Optional[str] = None,
    **line_options: Any,
) -> Axes:
    """Joint torques and forces against time, one curve per joint.

    Args:
        result: what ``Robot.prescribed`` or ``Robot.simulate`` returned.
        ax: the matplotlib Axes to draw on; None for a new figure.
        method: for a prescribed run, whose torques: ``"rnea"`` (the
            default), ``"lagrange"`` or ``"closed_form"``. A simulation has
            only the applied torques.
        joints: which joints, by index or name; None for all.
        title: the Axes' title; None for "Joint torques" (and the method).
        **line_options: passed to every ``Axes.plot`` call (``linewidth=2``, …).

    Returns:
        the Axes drawn on. The y axis is labelled with the units (N·m for
        revolute joints, N for prismatic), each curve with its joint's name
        and unit.

    Raises:
        ImportError: matplotlib is not installed (``pip install scara[plot]``).
        ValueError: an unknown method, or one the run does not have.
    """
    attribute = {"rnea": "tau", "lagrange": "tau_lagrange", "closed_form": "tau_closed_form"}.get(method)
    if attribute is None:
        raise ValueError(f"method is {method!r}, expected 'rnea', 'lagrange' or 'closed_form'")
    if method != "rnea" and not hasattr(result, attribute):
        raise ValueError(f"a simulation has only its applied torques, not method={method!r}")
    tau = getattr(result, attribute)
    if tau is None:
        raise ValueError(f"this run has no {method} torques: the closed form applies to the seed's SCARA only")
    ax = _axes(ax)
    chosen = _chosen(result, joints)
    for i in chosen:
        kind = result.joint_types[i]
        name = result.joint_names[i]
        ax.plot(result.t, tau[:, i], label=f"{name} ({_TORQUE_UNITS[kind]})", **line_options)
    kinds = [result.joint_types[i] for i in chosen]
    ax.set_xlabel("time t (s)")
    ax.set_ylabel(f"joint torque / force τ ({_units(kinds, _TORQUE_UNITS)})")
    if title is None:
        title = "Joint torques" if method == "rnea" else f"Joint torques ({method})"
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    ax.legend()
    return ax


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
        title: the Axes' title; None for the quantity's name.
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
    ax.set_title(title if title is not None else f"Joint {_JOINT_LABELS[quantity]}s")
    ax.grid(True, alpha=0.3)
    ax.legend()
    return ax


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
