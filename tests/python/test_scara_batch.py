"""A batch gives what single calls give; any memory order and dtype goes in,
float64 of the matching shape comes out."""

import subprocess
import sys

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


def every_batch_method(robot, q, qd, qdd):
    """`calls` and the methods of dynamics and derivatives beside it."""
    tau = qdd * 5.0
    return {
        **calls(robot, q, qd, qdd),
        "forward_dynamics": lambda: robot.forward_dynamics(q, qd, tau),
        "forward_dynamics_aba": lambda: robot.forward_dynamics(q, qd, tau, method="aba"),
        **{f"rnea_derivatives_{i}": (lambda i=i: robot.rnea_derivatives(q, qd, qdd)[i]) for i in range(3)},
        **{
            f"forward_dynamics_derivatives_{i}": (lambda i=i: robot.forward_dynamics_derivatives(q, qd, tau)[i])
            for i in range(3)
        },
        "forward_dynamics_derivatives_qdd": lambda: robot.forward_dynamics_derivatives(q, qd, tau, return_qdd=True)[2],
        "jacobian_dot": lambda: robot.jacobian_dot(q, qd),
    }


def column_slice(a):
    """A view of columns 2.. of a wider array: rows contiguous, a row stride past the row."""
    wide = np.zeros((len(a), a.shape[1] + 5))
    wide[:, 2 : 2 + a.shape[1]] = a
    return wide[:, 2 : 2 + a.shape[1]]


def reversed_rows(a):
    """A view whose row stride is negative, holding a's rows in a's order."""
    return np.ascontiguousarray(a[::-1])[::-1]


def reversed_columns(a):
    """A view whose column stride is negative."""
    return np.ascontiguousarray(a[:, ::-1])[:, ::-1]


def every_third_row(a):
    return np.repeat(a, 3, axis=0)[1::3]


def fortran_column_slice(a):
    """Columns of a wider Fortran-ordered array: neither stride is the row's."""
    wide = np.asfortranarray(np.zeros((len(a), a.shape[1] + 3)))
    wide[:, 1 : 1 + a.shape[1]] = a
    return wide[:, 1 : 1 + a.shape[1]]


LAYOUTS = [np.asfortranarray, column_slice, reversed_rows, reversed_columns, every_third_row, fortran_column_slice]


@pytest.mark.parametrize("layout", LAYOUTS)
@pytest.mark.parametrize("make", ROBOTS)
def test_strided_batches_give_the_contiguous_results(make, layout, rng):
    """Views are read in place, a few rows at a time: the same digits as a
    C-ordered copy, across pieces and chunks (a length that is a multiple of
    neither) and on several cores (past the batch length that splits the O(dof) methods)."""
    robot = make()
    q, qd, qdd = random_states(rng, robot, 2500)
    views = [layout(a) for a in (q, qd, qdd)]
    assert not views[0].flags.c_contiguous
    for a, b in zip(views, (q, qd, qdd)):
        np.testing.assert_array_equal(a, b)
    expected = every_batch_method(robot, q, qd, qdd)
    for name, call in every_batch_method(robot, *views).items():
        np.testing.assert_array_equal(call(), expected[name](), err_msg=name)


@pytest.mark.parametrize("layout", LAYOUTS)
def test_a_strided_batch_beside_contiguous_and_single_states(puma, layout, rng):
    q, qd, qdd = random_states(rng, puma, 300)
    expected = puma.rnea(q, qd, qdd[7])
    assert_close(puma.rnea(layout(q), qd, qdd[7]), expected, rtol=0)
    assert_close(puma.rnea(q, layout(qd), qdd[7]), expected, rtol=0)
    column = np.asfortranarray(np.tile(qdd[7], (2, 1)))[0]
    assert not column.flags.c_contiguous
    assert_close(puma.rnea(layout(q), layout(qd), column), expected, rtol=0)


@pytest.mark.parametrize("layout", LAYOUTS)
def test_a_value_not_finite_in_a_strided_batch_is_named_as_in_a_contiguous_one(puma, layout, rng):
    q, qd, qdd = random_states(rng, puma, 200)
    qd[137, 4] = np.nan
    with pytest.raises(scara.NumericalError) as contiguous:
        puma.forward_dynamics_derivatives(q, qd, qdd)
    with pytest.raises(scara.NumericalError) as strided:
        puma.forward_dynamics_derivatives(layout(q), layout(qd), layout(qdd))
    assert str(strided.value) == str(contiguous.value)
    assert "qd[137, 4]" in str(strided.value)


def test_out_sharing_memory_with_a_strided_batch(puma, rng):
    q, qd, qdd = random_states(rng, puma, 150)
    expected = puma.rnea(q, qd, qdd)
    memory = np.zeros(q.size)
    q_fortran = np.ndarray(q.shape, buffer=memory, order="F")
    q_fortran[:] = q
    out = np.ndarray(q.shape, buffer=memory)
    result = puma.rnea(q_fortran, qd, qdd, out=out)
    assert result is out
    np.testing.assert_array_equal(out, expected)


def test_a_strided_batch_is_not_copied_whole():
    """A Fortran-ordered batch of 48 MB needs no second 48 MB beside its
    result: the peak memory of the process (in a fresh one, so that the peak
    is this call's) grows by the result and little more."""
    script = """
import resource, numpy as np, scara
robot = scara.Robot.puma560()
rng = np.random.default_rng(1)
# Filled a column at a time: no temporary of the batch's size sets the peak before the call.
q = np.empty((1_000_000, 6), order="F")
for j in range(6):
    q[:, j] = rng.uniform(-1, 1, len(q))
robot.gravity_torques(q[:10])
before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
result = robot.gravity_torques(q)
grown = (resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - before) * 1024
np.testing.assert_array_equal(result[::99_999], robot.gravity_torques(np.ascontiguousarray(q[::99_999])))
print(grown / result.nbytes)
"""
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    assert float(done.stdout) < 1.3


@pytest.mark.alone
def test_a_strided_batch_takes_about_the_time_of_a_contiguous_one(puma, rng):
    """The quickest batch method, where reading the rows weighs most: a
    column view and a Fortran-ordered batch against the C-ordered one, the
    best of rounds that take turns (the benchmark's goal is 1.2; the bound
    here leaves room for a machine shared with other work)."""
    import time

    q, qd, qdd = random_states(rng, puma, 20_000)
    forms = {"C": (q, qd, qdd), "view": [column_slice(a) for a in (q, qd, qdd)]}
    forms["Fortran"] = [np.asfortranarray(a) for a in (q, qd, qdd)]
    best = dict.fromkeys(forms, float("inf"))
    for _ in range(15):
        for name, args in forms.items():
            started = time.perf_counter()
            puma.rnea(*args)
            best[name] = min(best[name], time.perf_counter() - started)
    assert best["view"] < 1.6 * best["C"], best
    assert best["Fortran"] < 1.6 * best["C"], best
