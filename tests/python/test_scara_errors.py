"""Every exception of the package: its class, its place in the hierarchy,
its message and attributes. A Rust panic never reaches Python."""

import numpy as np
import pytest

import scara

THREE = [0.0, 0.0, 0.0]


def test_the_hierarchy():
    for cls in (scara.DimensionError, scara.RobotError, scara.RobotFileError, scara.NotApplicableError,
                scara.FrameError):
        assert issubclass(cls, scara.ScaraError)
        assert issubclass(cls, ValueError), cls
    assert issubclass(scara.RobotFileError, scara.RobotError)
    assert issubclass(scara.FrameError, IndexError)
    assert issubclass(scara.InternalError, scara.ScaraError)
    assert issubclass(scara.InternalError, RuntimeError)
    assert not issubclass(scara.InternalError, ValueError)
    assert issubclass(scara.ScaraError, Exception)
    for cls in (scara.ScaraError, scara.DimensionError, scara.RobotFileError, scara.InternalError):
        assert cls.__module__ == "scara"
        assert cls.__doc__


@pytest.mark.parametrize(
    "call, quantity, found",
    [
        (lambda r: r.rnea([0.0, 0.0], THREE, THREE), "q", (2,)),
        (lambda r: r.rnea(THREE, [0.0] * 4, THREE), "qd", (4,)),
        (lambda r: r.rnea(THREE, THREE, np.zeros((2, 2))), "qdd", (2, 2)),
        (lambda r: r.lagrange(np.zeros((2, 3, 3)), THREE, THREE), "q", (2, 3, 3)),
        (lambda r: r.mass_matrix(0.5), "q", ()),
        (lambda r: r.mass_matrix([]), "q", (0,)),
        (lambda r: r.coriolis_matrix(THREE, np.zeros((4, 2))), "qd", (4, 2)),
        (lambda r: r.jacobian(np.zeros((5, 4))), "q", (5, 4)),
        (lambda r: r.closed_form(THREE, THREE, [1.0]), "qdd", (1,)),
    ],
)
def test_dimension_error(seed, call, quantity, found):
    with pytest.raises(scara.DimensionError) as info:
        call(seed)
    assert info.value.quantity == quantity
    assert info.value.found == found
    assert isinstance(info.value.expected, str) and "(3,) or (N, 3)" in info.value.expected
    assert f"{quantity} has shape" in str(info.value)
    assert "(3,) or (N, 3)" in str(info.value)


def test_the_dimension_error_docstring_gives_the_attributes_types():
    doc = scara.DimensionError.__doc__
    assert "expected (str" in doc and "found (tuple of int" in doc


def test_batches_of_different_sizes(seed):
    with pytest.raises(scara.DimensionError, match=r"qd has shape \(4, 3\), expected \(5, 3\) like q"):
        seed.rnea(np.zeros((5, 3)), np.zeros((4, 3)), THREE)


def test_gravity_of_the_wrong_shape(seed):
    with pytest.raises(scara.DimensionError, match="gravity"):
        seed.gravity = [0.0, -9.81]
    with pytest.raises(scara.DimensionError):
        seed.gravity = np.zeros((2, 3))
    np.testing.assert_array_equal(seed.gravity, [0.0, 0.0, -9.81])


def test_robot_error_for_an_invalid_gravity(seed):
    with pytest.raises(scara.RobotError, match="gravity is not a finite number") as info:
        seed.gravity = [0.0, np.nan, -9.81]
    assert info.value.quantity == "gravity"
    assert info.value.joint is None
    np.testing.assert_array_equal(seed.gravity, [0.0, 0.0, -9.81])


def test_not_applicable_error(puma, seed):
    with pytest.raises(scara.NotApplicableError, match="SCARA closed form does not apply"):
        puma.closed_form(np.zeros(6), np.zeros(6), np.zeros(6))
    seed.gravity = [1.0, 0.0, -9.81]
    with pytest.raises(scara.NotApplicableError, match="gravity"):
        seed.closed_form(THREE, THREE, THREE)


@pytest.mark.parametrize("frame", [3, -4, 100, 2**63, -(2**70), "no such joint", "Tool"])
def test_frame_error(seed, frame):
    with pytest.raises(scara.FrameError, match="does not exist"):
        seed.jacobian(THREE, frame=frame)


@pytest.mark.parametrize("frame", [1.5, True, np.True_, [1]])
def test_a_frame_of_the_wrong_type(seed, frame):
    with pytest.raises(TypeError, match="frame must be a link's index"):
        seed.jacobian(THREE, frame=frame)


def test_a_numpy_integer_is_a_link_index(seed):
    assert np.array_equal(seed.jacobian(THREE, frame=np.int64(1)), seed.jacobian(THREE, frame=1))


def test_values_that_are_not_numbers(seed):
    with pytest.raises(ValueError):
        seed.rnea(["a", "b", "c"], THREE, THREE)
    with pytest.raises(ValueError):
        seed.rnea([[0.0, 0.0, 0.0], [0.0]], THREE, THREE)  # ragged
    with pytest.raises(TypeError):
        seed.rnea(THREE, THREE)


def test_non_finite_states_raise_numerical_error(seed):
    with pytest.raises(scara.NumericalError, match='joint "j1": q is not a finite number'):
        seed.rnea([np.nan, 0.0, 0.0], THREE, THREE)


def test_the_properties_are_read_only_but_gravity(seed):
    for name in ("dof", "name", "joint_names", "joint_types"):
        with pytest.raises(AttributeError):
            setattr(seed, name, 1)
    with pytest.raises(TypeError):
        scara.Robot()
