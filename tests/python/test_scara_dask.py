"""Beyond one machine: a Robot pickles, so Dask can send it to worker
processes. A million states of the Puma 560, cut in chunks and mapped over a
two-process ``LocalCluster``, give exactly the torques of one call.

The recipe is the one in crates/scara-py/README.md ("Beyond one machine")."""

import numpy as np
import pytest

import scara

distributed = pytest.importorskip("distributed")

STATES = 1_000_000
CHUNK = 125_000


def test_rnea_mapped_over_a_dask_cluster_equals_one_call():
    robot = scara.Robot.puma560()
    rng = np.random.default_rng(7)
    q, qd, qdd = (rng.uniform(-2, 2, (STATES, robot.dof)) for _ in range(3))
    expected = robot.rnea(q, qd, qdd)

    with distributed.LocalCluster(
        processes=True, n_workers=2, threads_per_worker=1, dashboard_address=None
    ) as cluster, distributed.Client(cluster) as client:
        shared = client.scatter(robot, broadcast=True)  # sent once to each worker
        starts = range(0, STATES, CHUNK)
        q_, qd_, qdd_ = (client.scatter([x[s : s + CHUNK] for s in starts]) for x in (q, qd, qdd))
        chunks = client.map(scara.Robot.rnea, [shared] * len(starts), q_, qd_, qdd_)
        tau = np.concatenate(client.gather(chunks))
        # The workers are other processes: each ran the robot it unpickled.
        pids = client.run(lambda: __import__("os").getpid())
        assert len(set(pids.values())) == 2

    assert tau.shape == (STATES, robot.dof)
    np.testing.assert_array_equal(tau, expected)
