"""Identities of the dynamics that need no reference data, at random states,
through the Python API: each method checked against the others."""

import pathlib

import numpy as np
import pytest

import scara
from conftest import assert_close, random_states

ROBOTS = [scara.Robot.seed_scara, scara.Robot.puma560]
EXAMPLES = pathlib.Path(__file__).resolve().parents[2] / "examples"


@pytest.mark.parametrize("make", ROBOTS)
def test_rnea_equals_lagrange(make, rng):
    robot = make()
    q, qd, qdd = random_states(rng, robot, 200)
    assert_close(robot.rnea(q, qd, qdd), robot.lagrange(q, qd, qdd))


@pytest.mark.parametrize("make", ROBOTS)
def test_the_mass_matrix_from_rnea_columns(make, rng):
    robot = make()
    dof = robot.dof
    q, _, _ = random_states(rng, robot, 50)
    zero = np.zeros(dof)
    for qi in q:
        g = robot.rnea(qi, zero, zero)
        assert_close(g, robot.gravity_torques(qi))
        columns = np.column_stack([robot.rnea(qi, zero, e) - g for e in np.eye(dof)])
        d = robot.mass_matrix(qi)
        assert_close(d, columns)
        assert_close(d, d.T, rtol=0)
        assert np.all(np.linalg.eigvalsh(d) > 0)


def arm_with_armature():
    """The example arm in modified DH, with friction and armature on every joint."""
    return scara.Robot.from_toml(EXAMPLES / "arm_mdh.toml")


@pytest.mark.parametrize("make", ROBOTS + [arm_with_armature])
def test_the_lagrange_terms_are_the_methods_terms(make, rng):
    robot = make()
    q, qd, qdd = random_states(rng, robot, 100)
    d, h, g, c = robot.lagrange_terms(q, qd)
    # Uicker's D and the composite-rigid-body algorithm's: two algorithms, one matrix.
    assert_close(d, robot.mass_matrix(q), rtol=1e-12)
    np.testing.assert_array_equal(g, robot.gravity_torques(q))
    np.testing.assert_array_equal(c, robot.coriolis_matrix(q, qd))
    assert_close(h, robot.velocity_terms(q, qd), rtol=1e-14)
    tau = np.einsum("nij,nj->ni", d, qdd) + h + g
    assert_close(tau, robot.rnea(q, qd, qdd, friction=False))
    one = robot.lagrange_terms(q[7], qd[7])
    assert isinstance(one, tuple) and [x.shape for x in one] == [d.shape[1:], h.shape[1:], g.shape[1:], c.shape[1:]]


def test_the_mass_matrix_from_rnea_columns_with_friction_excluded_and_armature(rng):
    robot = arm_with_armature()
    q, _, _ = random_states(rng, robot, 30)
    zero = np.zeros(robot.dof)
    for qi in q:
        g = robot.rnea(qi, zero, zero, friction=False)
        columns = np.column_stack([robot.rnea(qi, zero, e, friction=False) - g for e in np.eye(robot.dof)])
        assert_close(columns, robot.mass_matrix(qi))
        assert_close(columns, robot.lagrange_terms(qi, zero)[0])


@pytest.mark.parametrize("make", ROBOTS)
def test_the_split_of_tau(make, rng):
    robot = make()
    q, qd, qdd = random_states(rng, robot, 100)
    d = robot.mass_matrix(q)
    h = robot.velocity_terms(q, qd)
    c = robot.coriolis_matrix(q, qd)
    assert_close(np.einsum("nij,nj->ni", c, qd), h)
    tau = np.einsum("nij,nj->ni", d, qdd) + h + robot.gravity_torques(q)
    assert_close(tau, robot.rnea(q, qd, qdd))


@pytest.mark.parametrize("make", ROBOTS)
def test_mdot_minus_2c_is_skew(make, rng):
    robot = make()
    q, qd, _ = random_states(rng, robot, 20)
    dt = 1e-6
    for qi, qdi in zip(q, qd):
        m_dot = (robot.mass_matrix(qi + dt * qdi) - robot.mass_matrix(qi - dt * qdi)) / (2 * dt)
        s = m_dot - 2 * robot.coriolis_matrix(qi, qdi)
        assert_close(s, -s.T, rtol=1e-7)


@pytest.mark.parametrize("make", ROBOTS)
def test_the_jacobian_is_the_derivative_of_the_tool_pose(make, rng):
    robot = make()
    q, qd, _ = random_states(rng, robot, 20)
    dt = 1e-6
    for qi, qdi in zip(q, qd):
        j = robot.jacobian(qi)
        before, after = robot.tool_pose(qi - dt * qdi), robot.tool_pose(qi + dt * qdi)
        velocity = (after[:3, 3] - before[:3, 3]) / (2 * dt)
        assert_close(j[:3] @ qdi, velocity, rtol=1e-7)
        r_dot = (after[:3, :3] - before[:3, :3]) / (2 * dt)
        omega_hat = r_dot @ robot.tool_pose(qi)[:3, :3].T
        omega = np.array([omega_hat[2, 1], omega_hat[0, 2], omega_hat[1, 0]])
        assert_close(j[3:] @ qdi, omega, rtol=1e-7)


@pytest.mark.parametrize("make", ROBOTS)
def test_power_balance(make, rng):
    # q̇ᵀτ = d/dt (kinetic + potential energy) along any motion.
    robot = make()
    q, qd, qdd = random_states(rng, robot, 20)
    dt = 1e-5
    for qi, qdi, qddi in zip(q, qd, qdd):
        def energy(t):
            qt = qi + qdi * t + 0.5 * qddi * t * t
            return robot.kinetic_energy(qt, qdi + qddi * t) + robot.potential_energy(qt)

        power = qdi @ robot.rnea(qi, qdi, qddi)
        assert_close((energy(dt) - energy(-dt)) / (2 * dt), power, rtol=1e-6)
