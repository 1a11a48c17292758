"""Inverse kinematics side by side, by TRAC-IK's protocol: scara's robot.ik,
TRAC-IK (``pytracik``) and the Robotics Toolbox's Levenberg-Marquardt
(``ik_LM`` in C++ and ``ikine_LM`` in Python) on the same targets, in one
process.

For each arm of example-robot-data (6 and 7 axes): random configurations
within the joint limits (continuous joints within ±π), their tip poses as
targets, every solver seeded at the middle of the limits, full pose to
1e-5 m and 1e-5 rad, TRAC-IK with its 5 ms budget and scara with the same
``timeout``. Every answer is checked by Pinocchio's forward kinematics on
the same URDF: a solve counts when the pose is met to 1e-5 with q within
the limits, whatever the solver says (beside it, the share each solver
said it solved). A solver that says success where the check fails has made
a false success (TRAC-IK bounds each component of the error by its
tolerance, so its successes reach √3 times it by norm); so has one that says success for one
of the unreachable targets (the same orientations, twice as far from the
base as the farthest target).

Timings are from Python, failures included, alternating between the
solvers block by block, so that a machine shared with other work slows
them alike. Beside the single-call loop, scara solves the whole set as one
batch across the machine's cores.

Run: python benches/python_ik_vs_tracik.py [--poses N] [--ikine-poses M] [--arms ur5,panda]
It prints, per arm and solver, the verified solve rate, the false
successes and the mean time per solve; then scara / TRAC-IK (the goal is
≤ 0.25) and the batch's speed-up over the loop (the goal is ≥ 1.6 on 2 cores).
"""

import argparse
import pathlib
import sys
import time
import warnings

import numpy as np
import pinocchio
import pytracik

import scara

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent / "tests" / "python"))
from conftest import example_robot_data_urdf  # noqa: E402
from test_scara_ik import Peer, limits, quaternion  # noqa: E402

# (URDF, TRAC-IK's base link, tip link)
ARMS = {
    "ur5": ("ur_description/urdf/ur5_robot.urdf", "base_link", "tool0"),
    "ur10": ("ur_description/urdf/ur10_robot.urdf", "base_link", "tool0"),
    "panda": ("panda_description/urdf/panda.urdf", "panda_link0", "panda_link8"),
    "xarm7": ("xarm_description/urdf/xarm7.urdf", "link_base", "link7"),
}
TOLERANCE = 1e-5
BUDGET = 0.005
BLOCK = 250


class Arm:
    """One arm as each solver sees it, and the check of an answer."""

    def __init__(self, name, rtb):
        path, base, self.tip = ARMS[name]
        path = example_robot_data_urdf(path)
        self.robot = scara.Robot.from_urdf(path)
        self.peer = Peer(pinocchio, path, self.robot, self.tip)
        self.lim = limits(self.robot)
        self.middle = np.where(np.isfinite(self.lim).all(axis=1), self.lim.mean(axis=1), 0.0)
        # The chain from base to tip: the joints that move the tip, in order.
        jacobian = self.robot.jacobian(self.middle, self.tip)
        self.chain = [i for i in range(self.robot.dof) if not np.allclose(jacobian[:, i], 0.0)]
        with open(path, encoding="utf-8") as f:
            self.tracik = pytracik.TRAC_IK(base, self.tip, f.read(), BUDGET, TOLERANCE, pytracik.SolveType.Speed)
        # pytracik reads some files' limits as zeros: it gets the limits scara reads.
        chain_lim = self.lim[self.chain]
        pytracik.set_joint_limits(self.tracik, list(chain_lim[:, 0]), list(chain_lim[:, 1]))
        self.ets = None
        if rtb is not None:
            from roboticstoolbox.models.URDF.URDFRobot import URDF_file

            share = str(pathlib.Path(path).parents[3])
            links, robot_name, _ = URDF_file(path, extra_packages={"example-robot-data": share})
            self.ets = rtb.Robot(links, name=robot_name).ets(end=self.tip)
            assert self.ets.n == len(self.chain)

    def targets(self, rng, n):
        lim = np.clip(self.lim, -np.pi, np.pi)
        q = rng.uniform(lim[:, 0], lim[:, 1], (n, self.robot.dof))
        return np.array([self.peer.pose(x) for x in q])

    def full_q(self, chain_q):
        q = self.middle.copy()
        q[self.chain] = chain_q
        return q

    def verified(self, target, q):
        position, rotation = self.peer.errors(target, q)
        # TRAC-IK's limits are float32-rounded: a hair past the float64 ones is within them.
        inside = np.all((q >= self.lim[:, 0] - 1e-6) & (q <= self.lim[:, 1] + 1e-6))
        return bool(position <= TOLERANCE and rotation <= TOLERANCE and inside)


def solve_scara(arm, target):
    r = arm.robot.ik(
        target, arm.tip, position_tolerance=TOLERANCE, rotation_tolerance=TOLERANCE, timeout=BUDGET
    )
    return r.success, r.q


def solve_tracik(arm, target):
    x, y, z = target[:3, 3]
    w, qx, qy, qz = quaternion(target[:3, :3])
    answer = pytracik.ik(arm.tracik, arm.middle[arm.chain], x, y, z, qx, qy, qz, w)
    return answer[0] >= 0, arm.full_q(answer[1:])


def rtb_solver(method):
    """The Robotics Toolbox's solver `method` of the arm's chain."""

    def solve(arm, target):
        # tol is on ½ eᵀe: 1e-12 asks for errors of about 1e-6, within 1e-5.
        r = getattr(arm.ets, method)(target, q0=arm.middle[arm.chain], tol=1e-12, joint_limits=True)
        return bool(r.success), arm.full_q(r.q)

    return solve


def run(arm, solvers, targets, unreachable):
    """Per solver: verified solves, false successes and seconds per solve."""
    tally = {name: [0, 0, 0.0, 0, 0] for name in solvers}
    for start in range(0, len(targets), BLOCK):
        block = targets[start : start + BLOCK]
        for name, (solve, limit) in solvers.items():
            block_here = block[: max(0, limit - start)]
            if len(block_here) == 0:
                continue
            began = time.perf_counter()
            answers = [solve(arm, t) for t in block_here]
            tally[name][2] += time.perf_counter() - began
            tally[name][3] += len(block_here)
            for t, (said, q) in zip(block_here, answers):
                ok = arm.verified(t, q)
                tally[name][0] += ok
                tally[name][1] += said and not ok
                tally[name][4] += said
    for name, (solve, _) in solvers.items():
        tally[name][1] += sum(solve(arm, t)[0] for t in unreachable)
    return tally


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--poses", type=int, default=10_000)
    parser.add_argument("--ikine-poses", type=int, default=500, help="poses for the (slow) Python ikine_LM")
    parser.add_argument("--unreachable", type=int, default=100)
    parser.add_argument("--arms", default=",".join(ARMS))
    parser.add_argument("--no-rtb", action="store_true", help="leave the Robotics Toolbox out")
    args = parser.parse_args()
    rtb = None
    if not args.no_rtb:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            import roboticstoolbox as rtb
    rng = np.random.default_rng(2008)
    print(f"{args.poses} poses an arm, full pose to {TOLERANCE:g}, seeded at the middle of the limits, {BUDGET * 1e3:g} ms budget")
    for name in args.arms.split(","):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            arm = Arm(name, rtb)
        targets = arm.targets(rng, args.poses)
        # The same orientations at twice the farthest target's distance from the base: out of reach.
        unreachable = targets[: args.unreachable].copy()
        distance = np.linalg.norm(unreachable[:, :3, 3], axis=1, keepdims=True)
        reach = np.max(np.linalg.norm(targets[:, :3, 3], axis=1))
        unreachable[:, :3, 3] *= 2.0 * reach / distance
        solvers = {"scara": (solve_scara, args.poses), "TRAC-IK": (solve_tracik, args.poses)}
        if arm.ets is not None:
            solvers["RTB ik_LM"] = (rtb_solver("ik_LM"), args.poses)
            solvers["RTB ikine_LM"] = (rtb_solver("ikine_LM"), args.ikine_poses)
        tally = run(arm, solvers, targets, unreachable)
        began = time.perf_counter()
        batch = arm.robot.ik(
            targets, arm.tip, position_tolerance=TOLERANCE, rotation_tolerance=TOLERANCE, timeout=BUDGET
        )
        batch_time = (time.perf_counter() - began) / len(targets)
        batch_solved = sum(arm.verified(t, q) for t, q in zip(targets, batch.q))
        print(f"\n{name} ({len(arm.chain)} axes)")
        for solver, (solved, false, seconds, n, said) in tally.items():
            print(
                f"  {solver:13s} {100 * solved / n:7.2f} % of {n} solved ({100 * said / n:.2f} % said), "
                f"{false} false successes, {1e3 * seconds / n:.4f} ms a solve"
            )
        per_solve = {s: t[2] / t[3] for s, t in tally.items()}
        print(f"  scara batch   {100 * batch_solved / len(targets):7.2f} % solved, {1e3 * batch_time:.4f} ms a pose")
        print(f"  scara / TRAC-IK time: {per_solve['scara'] / per_solve['TRAC-IK']:.3f}")
        print(f"  loop / batch: {per_solve['scara'] / batch_time:.2f}")


if __name__ == "__main__":
    main()
