"""Arrays on unaligned memory, as unpickled arrays and a cluster's messages
can be (Dask's workers get them so): read through an aligned copy, with the
same results as the aligned array."""

import numpy as np

import scara
from conftest import random_states


def unaligned(a):
    """A C-contiguous copy of `a` one byte off float64 alignment."""
    buffer = bytearray(a.nbytes + 1)
    out = np.frombuffer(buffer, dtype=np.float64, offset=1, count=a.size).reshape(a.shape)
    out[...] = a
    assert not out.flags.aligned and out.flags.c_contiguous
    return out


def test_unaligned_states_give_the_aligned_results(rng):
    robot = scara.Robot.puma560()
    q, qd, qdd = random_states(rng, robot, 16)
    expected = robot.rnea(q, qd, qdd)
    np.testing.assert_array_equal(robot.rnea(unaligned(q), unaligned(qd), unaligned(qdd)), expected)
    np.testing.assert_array_equal(robot.rnea(unaligned(q[0]), qd[0], qdd[0]), expected[0])
    np.testing.assert_array_equal(robot.mass_matrix(unaligned(q)), robot.mass_matrix(q))
