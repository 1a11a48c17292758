"""Identities of the dynamics that need no reference data, at random states,
through the Python API: each method checked against the others."""

import numpy as np
import pytest

import scara
from conftest import assert_close, random_states

ROBOTS = [scara.Robot.seed_scara, scara.Robot.puma560]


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
