#!/usr/bin/env python3
"""Writes a CSV of random joint states for `scara-cli torques --states`.

    python3 scripts/states_csv.py 1000000 waist,shoulder,elbow,wrist_roll,wrist_bend,flange > states.csv

The header names q_<joint>, qd_<joint> and qdd_<joint> for every joint given;
the numbers are uniform in [-1, 1] (rad, rad/s, rad/s²), seeded, so that runs
can be compared. Used to measure the throughput of `--states`.
"""

import random
import sys


def main() -> None:
    rows, joints = int(sys.argv[1]), sys.argv[2].split(",")
    rng = random.Random(10)
    out = sys.stdout
    out.write(",".join(f"{p}_{j}" for p in ("q", "qd", "qdd") for j in joints) + "\n")
    width = 3 * len(joints)
    for _ in range(rows):
        out.write(",".join(f"{rng.uniform(-1, 1):.6f}" for _ in range(width)) + "\n")


if __name__ == "__main__":
    main()
