"""The ``out=`` keyword of the methods that return one array: the result
written into the caller's array, the same digits as the plain call, the array
itself returned; a clear error for an ``out`` that cannot take the result;
an argument that is ``out`` itself (or shares its memory) read before ``out``
is written."""

import numpy as np
import pytest

import scara
from conftest import random_states

# Method, its state arguments (by position: q, qd, third), its keywords.
METHODS = [
    ("rnea", 3, {}),
    ("rnea", 3, {"friction": False}),
    ("forward_dynamics", 3, {}),
    ("forward_dynamics", 3, {"method": "aba"}),
    ("lagrange", 3, {}),
    ("closed_form", 3, {}),
    ("mass_matrix", 1, {}),
    ("velocity_terms", 2, {}),
    ("gravity_torques", 1, {}),
    ("coriolis_matrix", 2, {}),
    ("forward_kinematics", 1, {}),
    ("forward_kinematics", 1, {"frame": 1}),
    ("tool_pose", 1, {}),
    ("jacobian", 1, {}),
]


def args_of(states, count):
    return list(states[:count])


def same_bits(a, b):
    return a.shape == b.shape and a.dtype == b.dtype and a.tobytes() == b.tobytes()


@pytest.mark.parametrize("name, count, keywords", METHODS)
@pytest.mark.parametrize("n", [None, 7, 3000])
def test_out_holds_the_plain_result_and_is_returned(seed, rng, name, count, keywords, n):
    states = random_states(rng, seed, n or 1)
    if n is None:
        states = tuple(s[0] for s in states)
    args = args_of(states, count)
    method = getattr(seed, name)
    plain = method(*args, **keywords)
    out = np.full(plain.shape, np.nan)
    returned = method(*args, **keywords, out=out)
    assert returned is out
    assert same_bits(out, plain)


def test_a_batch_with_one_state_given_for_all_fills_out(puma, rng):
    q, qd, qdd = random_states(rng, puma, 50)
    plain = puma.rnea(q, qd[0], qdd[0])
    out = np.empty((50, 6))
    assert puma.rnea(q, qd[0], qdd[0], out=out) is out
    assert same_bits(out, plain)


def test_out_none_is_the_plain_call(seed):
    q = np.array([0.0, 0.0, 0.5])
    assert same_bits(seed.rnea(q, q, q, out=None), seed.rnea(q, q, q))


def test_out_is_keyword_only(seed):
    q = np.zeros(3)
    with pytest.raises(TypeError):
        seed.gravity_torques(q, np.empty(3))


@pytest.mark.parametrize(
    "out, error, words",
    [
        ([0.0, 0.0, 0.0], TypeError, "it is a list"),
        (np.zeros(3, dtype=np.float32), TypeError, "its dtype is float32"),
        (np.zeros(3, dtype=np.int64), TypeError, "its dtype is int64"),
        (np.zeros(3, dtype=">f8"), TypeError, "its dtype is >f8"),
        (np.zeros(6)[::2], ValueError, "not C-contiguous"),
    ],
)
def test_an_out_of_the_wrong_kind_is_refused(seed, out, error, words):
    q = np.zeros(3)
    with pytest.raises(error) as info:
        seed.rnea(q, q, q, out=out)
    said = str(info.value)
    assert said.startswith("out must be a writeable, C-contiguous float64 NumPy array of the result's shape")
    assert "(3,) or (N, 3)" in said
    assert words in said


def test_a_read_only_out_is_refused_and_left_alone(seed):
    q = np.zeros(3)
    out = np.full(3, 7.0)
    out.flags.writeable = False
    with pytest.raises(ValueError, match="it is read-only"):
        seed.rnea(q, q, q, out=out)
    assert np.all(out == 7.0)


def test_an_unaligned_out_is_refused(seed):
    buffer = bytearray(3 * 8 + 1)
    out = np.frombuffer(buffer, dtype=np.float64, offset=1, count=3)
    assert not out.flags.aligned
    with pytest.raises(ValueError, match="not aligned"):
        seed.gravity_torques(np.zeros(3), out=out)


def test_a_fortran_ordered_batch_out_is_refused(seed):
    q = np.zeros((4, 3))
    with pytest.raises(ValueError, match=r"not C-contiguous"):
        seed.rnea(q, q, q, out=np.asfortranarray(np.zeros((4, 3))))


@pytest.mark.parametrize(
    "call, shape, expected",
    [
        (lambda r, out: r.rnea(np.zeros(3), np.zeros(3), np.zeros(3), out=out), (4,), "(3,)"),
        (lambda r, out: r.rnea(np.zeros(3), np.zeros(3), np.zeros(3), out=out), (1, 3), "(3,)"),
        (lambda r, out: r.rnea(np.zeros((5, 3)), np.zeros(3), np.zeros(3), out=out), (3,), "(5, 3)"),
        (lambda r, out: r.rnea(np.zeros((5, 3)), np.zeros(3), np.zeros(3), out=out), (4, 3), "(5, 3)"),
        (lambda r, out: r.mass_matrix(np.zeros(3), out=out), (9,), "(3, 3)"),
        (lambda r, out: r.jacobian([0.0, 0.0, 0.0], out=out), (3, 6), "(6, 3)"),
    ],
)
def test_an_out_of_the_wrong_shape_is_a_dimension_error(seed, call, shape, expected):
    out = np.full(shape, 7.0)
    with pytest.raises(scara.DimensionError) as info:
        call(seed, out)
    assert info.value.quantity == "out"
    assert info.value.found == shape
    assert info.value.expected.startswith(expected)
    assert str(info.value).startswith(f"out has shape {scara_shape(shape)}, expected {expected}")
    assert np.all(out == 7.0)


def scara_shape(shape):
    return f"({shape[0]},)" if len(shape) == 1 else "(" + ", ".join(map(str, shape)) + ")"


@pytest.mark.parametrize("n", [None, 9, 3000])
@pytest.mark.parametrize("which", [0, 1, 2])
def test_an_argument_that_is_out_is_read_before_out_is_written(puma, rng, n, which):
    states = random_states(rng, puma, n or 1)
    if n is None:
        states = tuple(s[0].copy() for s in states)
    plain = puma.rnea(*states)
    given = [s.copy() for s in states]
    out = given[which]
    assert puma.rnea(*given, out=out) is out
    assert same_bits(out, plain)


@pytest.mark.parametrize("wrench", ["tool_wrench", "link_wrenches"])
@pytest.mark.parametrize("n", [None, 9])
def test_an_argument_that_is_out_is_read_before_out_is_written_under_wrenches(puma, rng, wrench, n):
    states = random_states(rng, puma, n or 1)
    if n is None:
        states = tuple(s[0].copy() for s in states)
    w = rng.normal(size=6) if wrench == "tool_wrench" else rng.normal(size=(puma.dof, 6))
    plain = puma.rnea(*states, **{wrench: w})
    given = [s.copy() for s in states]
    assert puma.rnea(*given, **{wrench: w}, out=given[2]) is given[2]
    assert same_bits(given[2], plain)


def test_forward_dynamics_into_its_own_tau(puma, rng):
    q, qd, qdd = random_states(rng, puma, 20)
    tau = puma.rnea(q, qd, qdd)
    expected = puma.forward_dynamics(q, qd, tau)
    puma.forward_dynamics(q, qd, tau, out=tau)
    assert same_bits(tau, expected)


def test_an_out_overlapping_an_argument_is_read_before_it_is_written(puma, rng):
    # out is the last 5 rows of q's buffer, q its first 5: they share rows 1 to 4.
    q, qd, qdd = random_states(rng, puma, 6)
    expected = puma.rnea(q[:5], qd[:5], qdd[:5])
    buffer = q.copy()
    assert same_bits(puma.rnea(buffer[:5], qd[:5], qdd[:5], out=buffer[1:]), expected)


def test_an_error_is_raised_as_without_out(seed, puma):
    q = np.array([np.nan, 0.0, 0.0])
    with pytest.raises(scara.NumericalError, match='joint "j1": q is not a finite number'):
        seed.rnea(q, np.zeros(3), np.zeros(3), out=np.empty(3))
    qd = np.zeros((3, 6))
    qd[1] = 1e155
    with pytest.raises(scara.NumericalError, match=r"state 1 of the batch"):
        puma.rnea(np.zeros((3, 6)), qd, np.zeros((3, 6)), out=np.empty((3, 6)))
