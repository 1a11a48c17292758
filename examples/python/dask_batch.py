"""A batch bigger than one call: a Dask array of states mapped through
Robot.rnea, block by block.

Each block of states is one `robot.rnea` call, which runs in Rust with the
GIL released and splits its block across the cores. With the threaded
scheduler the blocks share one process; with `--scheduler processes` (or a
dask.distributed cluster) each worker gets a pickled copy of the robot,
every number exact. Either way the torques equal one call on the whole
batch, bit for bit.

    pip install scara "dask[array]"
    python examples/python/dask_batch.py                            # 10⁶ Puma 560 states
    python examples/python/dask_batch.py --states 100000 --scheduler processes
"""

import argparse
import time

import dask
import dask.array as da
import numpy as np

import scara


def torques(robot, q, qd, qdd):
    """τ for a Dask array of states (N, dof), chunked along N only."""
    return da.map_blocks(robot.rnea, q, qd, qdd, dtype=np.float64)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--states", type=int, default=1_000_000, help="how many states (10⁶)")
    parser.add_argument("--chunk", type=int, default=125_000, help="states per block (125 000)")
    parser.add_argument("--scheduler", choices=["threads", "processes", "synchronous"], default="threads")
    args = parser.parse_args()
    if args.states < 1 or args.chunk < 1:
        parser.error("--states and --chunk must be at least 1")

    robot = scara.Robot.puma560()
    rng = da.random.default_rng(7)
    shape, chunks = (args.states, robot.dof), (args.chunk, robot.dof)
    q, qd, qdd = (rng.uniform(-2, 2, shape, chunks=chunks) for _ in range(3))

    start = time.perf_counter()
    # One compute: the states are drawn once and each block's torques
    # computed where its states are.
    q, qd, qdd, tau = dask.compute(q, qd, qdd, torques(robot, q, qd, qdd), scheduler=args.scheduler)
    elapsed = time.perf_counter() - start
    blocks = -(-args.states // args.chunk)
    print(f"{robot.name}: {args.states} states in {blocks} blocks, {args.scheduler} scheduler")
    print(f"computed in {elapsed:.2f} s ({elapsed / args.states * 1e9:.0f} ns per state, drawing the states included)")
    print(f"τ of the first state: {np.array2string(tau[0], precision=4)} N·m")

    # What must hold: block by block gives what one call gives, bit for bit.
    np.testing.assert_array_equal(tau, robot.rnea(q, qd, qdd))
    print("equal, bit for bit, to one robot.rnea call on the whole batch")


if __name__ == "__main__":
    main()
