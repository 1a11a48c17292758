"""A batch gives what single calls give; any memory order and dtype goes in,
float64 of the matching shape comes out."""

import numpy as np
import pytest

import scara
from conftest import assert_close, assert_releases_the_gil, random_states

ROBOTS = [scara.Robot.seed_scara, scara.Robot.puma560]


def calls(robot, q, qd, qdd):
    """Every method, as a function of one batch or one state."""
    return {
        "rnea": lambda: robot.rnea(q, qd, qdd),
        "rnea_rigid": lambda: robot.rnea(q, qd, qdd, friction=False),
        "lagrange": lambda: robot.lagrange(q, qd, qdd),
        "mass_matrix": lambda: robot.mass_matrix(q),
        "velocity_terms": lambda: robot.velocity_terms(q, qd),
        "gravity_torques": lambda: robot.gravity_torques(q),
        "coriolis_matrix": lambda: robot.coriolis_matrix(q, qd),
        **{f"lagrange_terms_{name}": (lambda i=i: robot.lagrange_terms(q, qd)[i]) for i, name in enumerate("DhgC")},
        "forward_kinematics": lambda: robot.forward_kinematics(q),
        "tool_pose": lambda: robot.tool_pose(q),
        "jacobian": lambda: robot.jacobian(q),
        "jacobian_link0": lambda: robot.jacobian(q, frame=0),
        "kinetic_energy": lambda: robot.kinetic_energy(q, qd),
        "potential_energy": lambda: robot.potential_energy(q),
    }


def per_state_shape(name, dof):
    return {
        "mass_matrix": (dof, dof),
        "coriolis_matrix": (dof, dof),
        "lagrange_terms_D": (dof, dof),
        "lagrange_terms_C": (dof, dof),
        "forward_kinematics": (dof, 4, 4),
        "tool_pose": (4, 4),
        "jacobian": (6, dof),
        "jacobian_link0": (6, dof),
        "kinetic_energy": (),
        "potential_energy": (),
    }.get(name, (dof,))


@pytest.mark.parametrize("make", ROBOTS)
def test_a_batch_equals_single_calls(make, rng):
    robot = make()
    n = 25
    q, qd, qdd = random_states(rng, robot, n)
    batched = {name: f() for name, f in calls(robot, q, qd, qdd).items()}
    for name, result in batched.items():
        assert result.dtype == np.float64
        assert result.shape == (n,) + per_state_shape(name, robot.dof), name
    for k in range(n):
        single = calls(robot, q[k], qd[k], qdd[k])
        for name, f in single.items():
            one = f()
            assert np.shape(one) == per_state_shape(name, robot.dof)
            # The same code runs for both: equal to the last bit.
            np.testing.assert_array_equal(one, batched[name][k], err_msg=name)


@pytest.mark.parametrize("make", ROBOTS)
def test_a_large_batch_split_across_cores_equals_single_calls(make, rng):
    robot = make()
    n = 5000  # beyond the size from which batches are split across threads
    q, qd, qdd = random_states(rng, robot, n)
    tau = robot.rnea(q, qd, qdd)
    d = robot.mass_matrix(q)
    picks = rng.choice(n, 50, replace=False)
    for k in picks:
        np.testing.assert_array_equal(robot.rnea(q[k], qd[k], qdd[k]), tau[k])
        np.testing.assert_array_equal(robot.mass_matrix(q[k]), d[k])


def test_a_single_state_beside_a_batch_is_used_for_every_state(puma, rng):
    q, qd, qdd = random_states(rng, puma, 7)
    tau = puma.rnea(q, np.zeros(6), qdd[0])
    assert tau.shape == (7, 6)
    for k in range(7):
        np.testing.assert_array_equal(tau[k], puma.rnea(q[k], np.zeros(6), qdd[0]))


def test_the_seed_closed_form_batched(seed, rng):
    q, qd, qdd = random_states(rng, seed, 10)
    batch = seed.closed_form(q, qd, qdd)
    for k in range(10):
        np.testing.assert_array_equal(batch[k], seed.closed_form(q[k], qd[k], qdd[k]))


def test_an_empty_batch(puma):
    empty = np.zeros((0, 6))
    assert puma.rnea(empty, empty, empty).shape == (0, 6)
    assert puma.mass_matrix(empty).shape == (0, 6, 6)


def test_any_memory_order_and_dtype(puma, rng):
    q, qd, qdd = random_states(rng, puma, 12)
    expected = puma.rnea(q, qd, qdd)
    fortran = [np.asfortranarray(a) for a in (q, qd, qdd)]
    assert_close(puma.rnea(*fortran), expected, rtol=0)
    # Strided views: every other row of a larger array, and a transposed array.
    wide = [np.repeat(a, 2, axis=0)[::2] for a in (q, qd, qdd)]
    assert not wide[0].flags.c_contiguous
    assert_close(puma.rnea(*wide), expected, rtol=0)
    transposed = [np.ascontiguousarray(a.T).T for a in (q, qd, qdd)]
    assert_close(puma.rnea(*transposed), expected, rtol=0)
    # Lists, tuples, integers and float32.
    assert_close(puma.rnea(q.tolist(), qd.tolist(), qdd.tolist()), expected, rtol=0)
    one = puma.rnea(tuple(q[0]), list(qd[0]), qdd[0])
    assert_close(one, expected[0], rtol=0)
    ints = np.arange(6)
    assert_close(puma.rnea(ints, ints, ints), puma.rnea(ints.astype(float), ints * 1.0, ints * 1.0), rtol=0)
    f32 = [a.astype(np.float32) for a in (q, qd, qdd)]
    assert_close(puma.rnea(*f32), puma.rnea(*[a.astype(np.float64) for a in f32]), rtol=0)
    # A read-only array.
    frozen = q.copy()
    frozen.flags.writeable = False
    assert_close(puma.rnea(frozen, qd, qdd), expected, rtol=0)


def test_inputs_are_not_changed(puma, rng):
    q, qd, qdd = random_states(rng, puma, 3)
    before = [a.copy() for a in (q, qd, qdd)]
    puma.rnea(q, qd, qdd)
    puma.coriolis_matrix(q, qd)
    for a, b in zip((q, qd, qdd), before):
        np.testing.assert_array_equal(a, b)


def test_results_are_fresh_writable_arrays(puma):
    a = puma.rnea(np.zeros(6), np.zeros(6), np.zeros(6))
    b = puma.rnea(np.zeros(6), np.zeros(6), np.zeros(6))
    a[0] = 123.0
    assert b[0] != 123.0
    assert a.flags.c_contiguous and a.flags.writeable


def test_a_batch_releases_the_gil(puma, rng):
    q, qd, _ = random_states(rng, puma, 20_000)
    assert_releases_the_gil(lambda: puma.coriolis_matrix(q, qd), shortest=0.05)


def test_derivatives_batch_and_friction(puma, rng):
    q, qd, qdd = random_states(rng, puma, 5)
    batched = puma.rnea_derivatives(q, qd, qdd)
    for k in range(5):
        one = puma.rnea_derivatives(q[k], qd[k], qdd[k])
        for a, b in zip(batched, one):
            assert b.shape == (6, 6)
            np.testing.assert_array_equal(a[k], b)
    with pytest.raises(ValueError, match="method"):
        puma.forward_dynamics(q[0], qd[0], qdd[0], method="euler")
    assert puma.jacobian_dot(q, qd).shape == (5, 6, 6)
