"""One state given as plain float64 arrays (1-D, C-contiguous, aligned) takes
a short way through the bindings; anything else the general one. Both give
the same digits, and the same errors, whatever form the state comes in."""

import pathlib

import numpy as np
import pytest

import scara
from conftest import random_states

EXAMPLES = pathlib.Path(__file__).resolve().parents[2] / "examples"


def forms(state):
    """The same joint vector as a plain array and in the forms that are not."""
    strided = np.zeros(2 * len(state))
    strided[::2] = state
    return {
        "plain": np.ascontiguousarray(state, dtype=np.float64),
        "list": [float(v) for v in state],
        "strided": strided[::2],
        "big-endian": state.astype(">f8"),
        "read-only": read_only(state),
    }


def read_only(state):
    copy = np.array(state, dtype=np.float64)
    copy.flags.writeable = False
    return copy


def same_bits(a, b):
    a, b = np.asarray(a), np.asarray(b)
    return a.shape == b.shape and a.dtype == b.dtype and a.tobytes() == b.tobytes()


@pytest.mark.parametrize(
    "name, count, keywords",
    [
        ("rnea", 3, {}),
        ("forward_dynamics", 3, {"method": "aba"}),
        ("mass_matrix", 1, {}),
        ("gravity_torques", 1, {}),
        ("jacobian", 1, {}),
        ("forward_kinematics", 1, {}),
        ("kinetic_energy", 2, {}),
        ("potential_energy", 1, {}),
    ],
)
def test_every_form_of_one_state_gives_the_same_digits(puma, rng, name, count, keywords):
    states = [s[0] for s in random_states(rng, puma, 1)][:count]
    method = getattr(puma, name)
    by_form = [forms(s) for s in states]
    expected = method(*[f["list"] for f in by_form], **keywords)
    # One state's scalar results are floats, its arrays new float64 arrays.
    assert isinstance(expected, float) or expected.dtype == np.float64
    for form in by_form[0]:
        got = method(*[f[form] for f in by_form], **keywords)
        assert type(got) is type(expected)
        assert same_bits(got, expected), form


def test_one_state_equals_its_row_of_a_batch(puma, rng):
    q, qd, qdd = random_states(rng, puma, 8)
    batch = puma.rnea(q, qd, qdd)
    for k in range(8):
        assert same_bits(puma.rnea(q[k], qd[k], qdd[k]), batch[k])


def test_a_fresh_array_each_call(seed):
    q = np.zeros(3)
    first, second = seed.rnea(q, q, q), seed.rnea(q, q, q)
    assert first is not second
    assert first.flags.owndata and first.flags.writeable and first.flags.c_contiguous


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
@pytest.mark.parametrize("which, name", [(0, "q"), (1, "qd"), (2, "qdd")])
def test_a_value_not_finite_in_a_plain_array_names_joint_and_argument(seed, bad, which, name):
    args = [np.zeros(3), np.zeros(3), np.zeros(3)]
    args[which][1] = bad
    with pytest.raises(scara.NumericalError) as info:
        seed.rnea(*args)
    assert str(info.value).startswith(f'joint "j2": {name} is not a finite number ({name}[1] is ')
    assert info.value.joint == 1
    with pytest.raises(scara.NumericalError) as from_lists:
        seed.rnea(*[a.tolist() for a in args])
    assert str(info.value) == str(from_lists.value)


def test_a_result_that_overflows_from_plain_arrays_says_so(puma):
    with pytest.raises(scara.NumericalError, match="overflowed"):
        puma.rnea(np.zeros(6), np.full(6, 1e155), np.zeros(6))


def test_a_core_error_from_plain_arrays_is_the_core_error(tmp_path):
    # The seed's quill without mass, inertia or armature: D is singular at j3.
    text = (EXAMPLES / "scara.toml").read_text(encoding="utf-8")
    quill = text.index('name = "j3"')
    rest = text[quill:].replace("mass = 0.5", "mass = 0.0", 1)
    rest = rest.replace('inertia = { rod = { length = 1.0, axis = "z" } }', "inertia = [0, 0, 0, 0, 0, 0]", 1)
    massless = scara.Robot.from_toml_str(text[:quill] + rest)
    q = np.array([0.0, 0.0, 0.5])
    with pytest.raises(scara.RobotError, match='the mass matrix is singular at joint "j3"') as info:
        massless.forward_dynamics(q, np.zeros(3), np.zeros(3))
    assert info.value.joint == 2
