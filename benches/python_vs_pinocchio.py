"""Times scara's robot.rnea against pinocchio.rnea on the same robot (the UR5
of example-robot-data, loaded from its URDF by both), in one process.

- one state per call, from Python, both sides: µs per call;
- a batch of 100 000 states: scara's one batched call against a Python loop
  over pinocchio.rnea.

Run: python benches/python_vs_pinocchio.py [--states N] [--repeat R]
It prints the times and the ratios (> 1 means scara is faster).
"""

import argparse
import importlib.metadata
import time

import numpy as np
import pinocchio as pin

import scara


def ur5_urdf():
    for f in importlib.metadata.files("example-robot-data") or []:
        if str(f).endswith("ur_description/urdf/ur5_robot.urdf"):
            return str(f.locate())
    raise SystemExit("example-robot-data with the UR5 URDF is needed")


def best_of(repeat, f):
    """The fastest of `repeat` runs of f(), in seconds."""
    best = float("inf")
    for _ in range(repeat):
        start = time.perf_counter()
        f()
        best = min(best, time.perf_counter() - start)
    return best


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--states", type=int, default=100_000, help="batch size (default 100000)")
    parser.add_argument("--calls", type=int, default=20_000, help="single calls per timing (default 20000)")
    parser.add_argument("--repeat", type=int, default=5, help="timings, the best is kept (default 5)")
    args = parser.parse_args()

    path = ur5_urdf()
    robot = scara.Robot.from_urdf(path)
    model = pin.buildModelFromUrdf(path)
    data = model.createData()
    rng = np.random.default_rng(1)
    n = args.states
    q = rng.uniform(-np.pi, np.pi, (n, 6))
    qd = rng.uniform(-2, 2, (n, 6))
    qdd = rng.uniform(-3, 3, (n, 6))

    # Same answer first: the comparison is of equals.
    for k in range(100):
        expected = pin.rnea(model, data, q[k], qd[k], qdd[k])
        np.testing.assert_allclose(robot.rnea(q[k], qd[k], qdd[k], friction=False), expected, rtol=1e-9, atol=1e-9)

    q1, qd1, qdd1 = q[0].copy(), qd[0].copy(), qdd[0].copy()
    calls = args.calls

    def scara_single():
        rnea = robot.rnea
        for _ in range(calls):
            rnea(q1, qd1, qdd1)

    def pin_single():
        rnea = pin.rnea
        for _ in range(calls):
            rnea(model, data, q1, qd1, qdd1)

    def scara_batch():
        robot.rnea(q, qd, qdd)

    def pin_loop():
        rnea = pin.rnea
        for k in range(n):
            rnea(model, data, q[k], qd[k], qdd[k])

    t_scara_single = best_of(args.repeat, scara_single) / calls
    t_pin_single = best_of(args.repeat, pin_single) / calls
    t_scara_batch = best_of(args.repeat, scara_batch) / n
    t_pin_loop = best_of(max(1, args.repeat // 2), pin_loop) / n

    us = 1e6
    print(f"robot: UR5 ({path.split('robots/')[-1]}), {robot.dof} joints; pinocchio {pin.__version__}, scara {scara.__version__}")
    print(f"one state per call   scara.rnea      {t_scara_single * us:8.3f} µs/call")
    print(f"                     pinocchio.rnea  {t_pin_single * us:8.3f} µs/call")
    print(f"                     ratio pinocchio/scara = {t_pin_single / t_scara_single:6.2f}x")
    print(f"batch of {n} states  scara.rnea(batch)          {t_scara_batch * us:8.3f} µs/state")
    print(f"                     python loop of pinocchio   {t_pin_loop * us:8.3f} µs/state")
    print(f"                     ratio pinocchio loop/scara batch = {t_pin_loop / t_scara_batch:6.1f}x")


if __name__ == "__main__":
    main()
