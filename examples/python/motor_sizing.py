"""Motor sizing: how hard does each joint work carrying a payload?

Loads an arm from a URDF (by default the UR5 of example-robot-data), hangs a
payload on its tool, drives it through a pick-and-place motion and prints,
per joint, the peak and RMS torque, the peak speed and power, and their share
of the limits the URDF gives. The torques are plotted to an image file.

    pip install scara matplotlib example-robot-data
    python examples/python/motor_sizing.py                       # UR5, 3 kg, 1 ms steps
    python examples/python/motor_sizing.py arm.urdf --payload 5 --plot arm.png
"""

import argparse
import importlib.metadata

import matplotlib

matplotlib.use("Agg")  # draw to a file, with or without a display

import matplotlib.pyplot as plt
import numpy as np

import scara
import scara.plot


def ur5_urdf():
    """The UR5's URDF as example-robot-data installs it."""
    try:
        for f in importlib.metadata.files("example-robot-data") or []:
            if str(f).endswith("ur_description/urdf/ur5_robot.urdf"):
                return str(f.locate())
    except importlib.metadata.PackageNotFoundError:
        pass
    return None


def pick_and_place(robot, duration):
    """From the middle of each joint's range out to a pick pose, over to a
    place pose and back, at rest at each waypoint (quintic segments)."""
    low, high = robot.limits.position.T
    # A joint without limits (URDF "continuous") counts as ±π.
    low, high = np.where(np.isfinite(low), low, -np.pi), np.where(np.isfinite(high), high, np.pi)
    middle, half = (low + high) / 2, (high - low) / 2
    reach = np.minimum(half, 1.2)  # rad (or m): well inside every range
    poses = np.array([middle, middle + 0.6 * reach, middle - 0.6 * reach, middle])
    return scara.Waypoints(times=np.linspace(0, duration, len(poses)), q=poses)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("urdf", nargs="?", help="the arm's URDF (default: example-robot-data's UR5)")
    parser.add_argument("--payload", type=float, default=3.0, help="kg at the tool, 5 cm out along its z (3)")
    parser.add_argument("--duration", type=float, default=3.0, help="s for the whole motion (3)")
    parser.add_argument("--dt", type=float, default=1e-3, help="s between samples (0.001)")
    parser.add_argument("--plot", default="motor_sizing.png", help="the image to draw the torques in (.png, .svg, .pdf)")
    args = parser.parse_args()
    if not args.duration > 0:
        parser.error("--duration must be positive")

    path = args.urdf or ur5_urdf()
    if path is None:
        parser.error("no URDF given and example-robot-data is not installed (pip install example-robot-data)")
    try:
        arm = scara.Robot.from_urdf(path)
        com = (0.0, 0.0, 0.05)  # m, in the tool frame
        held = arm.with_payload(args.payload, com=com)
        run = held.prescribed(pick_and_place(held, args.duration), args.duration, args.dt)
    except (OSError, scara.ScaraError) as err:
        parser.error(str(err))  # exit code 2, as for any bad argument

    report = run.summary()
    print(f"{held.name}: {held.dof} joints, {args.payload} kg payload, {len(run.t)} samples over {args.duration} s")
    print(report)
    if np.isfinite(report.effort_share).any():
        hardest = int(np.nanargmax(report.effort_share))
        print(f"working hardest: {report.joint_names[hardest]}, at {report.effort_share[hardest]:.0%} of its effort limit")
    exceeded = [name for name, over in zip(report.joint_names, report.effort_exceeded) if over]
    print(f"joints past their effort limit: {', '.join(exceeded) or 'none'}")

    # What must hold: at rest, the payload adds exactly the torques that hold
    # its weight, τ = −Jᵀw with w the weight's wrench on the tool (world
    # axes, moment about the tool frame's origin).
    q0 = run.q[0]
    pose = arm.tool_pose(q0)
    weight = args.payload * arm.gravity
    lever = pose[:3, :3] @ np.array(com)
    wrench = np.concatenate([weight, np.cross(lever, weight)])
    rest = np.zeros(arm.dof)
    added = held.rnea(q0, rest, rest) - arm.rnea(q0, rest, rest)
    np.testing.assert_allclose(added, -arm.jacobian(q0).T @ wrench, atol=1e-9 * max(1.0, abs(added).max()))
    print(f"payload's holding torques at the start: {np.array2string(added, precision=3)} (= −Jᵀw, N·m or N)")

    figure, ax = plt.subplots(figsize=(8, 4.5))
    scara.plot.plot_torques(run, ax, title=f"{held.name} carrying {args.payload} kg: pick and place")
    try:
        figure.savefig(args.plot, dpi=120, bbox_inches="tight")
    except (OSError, ValueError) as err:  # a missing folder, an unknown extension
        parser.error(f"cannot write the plot: {err}")
    print(f"torques plotted to {args.plot}")


if __name__ == "__main__":
    main()
