"""The seed's SCARA: its printed figures, and its closed form checked by
algorithms that share no code with it."""

import numpy as np
import pytest

import scara
from conftest import assert_close, random_states

Q = [0.0, 0.0, 0.5]
QD = [0.5, 0.25, 0.125]
QDD = [1.0, 1.0, 1.0]
# The seed's simulation at t = 0: 2.83 N·m, −1 N·m, −4.41 N; exactly 17/6, −1, 0.5 − 0.5·9.81.
SEED_TAU = [17.0 / 6.0, -1.0, 0.5 - 0.5 * 9.81]


def seed_mass_matrix(q, m1=1.0, m2=1.0, m3=0.5, a1=1.0, a2=1.0):
    """D(q) of the seed's SCARA (Schilling, ch. 6), written out by hand."""
    c2 = np.cos(q[1])
    d11 = (m1 / 3 + m2 + m3) * a1**2 + (m2 + 2 * m3) * a1 * a2 * c2 + (m2 / 3 + m3) * a2**2
    d12 = -((m2 / 2 + m3) * a1 * a2 * c2 + (m2 / 3 + m3) * a2**2)
    d22 = (m2 / 3 + m3) * a2**2
    return np.array([[d11, d12, 0.0], [d12, d22, 0.0], [0.0, 0.0, m3]])


def test_the_built_in_robot_is_the_seeds(seed):
    assert seed.dof == 3
    assert seed.name == "seed-scara"
    assert seed.joint_types == ["revolute", "revolute", "prismatic"]
    assert seed.joint_names == ["j1", "j2", "j3"]
    assert_close(seed.gravity, [0.0, 0.0, -9.81])
    assert "seed-scara" in repr(seed)


def test_the_built_in_robots_have_the_clis_names(puma):
    # As `scara-cli torques` with no robot file names the seed, and as robot files name joints.
    assert puma.name == "puma560"
    # The names of examples/puma560.toml and of the CLI's built-in Puma.
    assert puma.joint_names == ["waist", "shoulder", "elbow", "wrist_roll", "wrist_bend", "flange"]
    assert_close(puma.jacobian(np.zeros(6), frame="flange"), puma.jacobian(np.zeros(6), frame=5), rtol=0)


@pytest.mark.parametrize("method", ["rnea", "lagrange", "closed_form"])
def test_the_seeds_figures(seed, method):
    tau = getattr(seed, method)(Q, QD, QDD)
    assert tau.dtype == np.float64 and tau.shape == (3,)
    assert_close(tau, SEED_TAU, rtol=1e-12)
    # As the seed prints them.
    assert np.max(np.abs(tau - [2.83, -1.0, -4.41])) < 0.006


def test_the_seeds_terms_one_by_one(seed):
    assert_close(seed.mass_matrix(Q), seed_mass_matrix(Q), rtol=1e-12)
    assert_close(seed.gravity_torques(Q), [0.0, 0.0, -0.5 * 9.81], rtol=1e-12)
    d = seed.mass_matrix(Q)
    tau = d @ QDD + seed.velocity_terms(Q, QD) + seed.gravity_torques(Q)
    assert_close(tau, SEED_TAU, rtol=1e-12)


def test_the_closed_form_away_from_the_seeds_state(seed, rng):
    # At the seed's state the printed typos vanish (q̈2 = 1, θ2 = 0); elsewhere
    # the three methods agree only if the closed form is right.
    q, qd, qdd = random_states(rng, seed, 200)
    closed = seed.closed_form(q, qd, qdd)
    assert_close(closed, seed.rnea(q, qd, qdd))
    assert_close(closed, seed.lagrange(q, qd, qdd))
    for qi in q[:20]:
        assert_close(seed.mass_matrix(qi), seed_mass_matrix(qi), rtol=1e-12)


def test_the_closed_form_by_hand_at_another_state(seed):
    # τ2 at q2 = π/2 with only q̇1 ≠ 0 is the centrifugal term (m2/2 + m3) a1 a2 sin q2 q̇1² = 1·4 = 4.
    tau = seed.closed_form([0.3, np.pi / 2, 0.1], [2.0, 0.0, 0.0], [0.0, 0.0, 0.0])
    assert_close(tau[1], 4.0, rtol=1e-12)
    assert_close(seed.rnea([0.3, np.pi / 2, 0.1], [2.0, 0.0, 0.0], [0.0, 0.0, 0.0]), tau)


def test_gravity_is_settable(seed):
    seed.gravity = (0.0, 0.0, -1.62)
    assert_close(seed.gravity, [0.0, 0.0, -1.62])
    expected = [17.0 / 6.0, -1.0, 0.5 - 0.5 * 1.62]
    for method in (seed.rnea, seed.lagrange, seed.closed_form):
        assert_close(method(Q, QD, QDD), expected, rtol=1e-12)
    # Another robot object is unaffected.
    assert_close(scara.Robot.seed_scara().rnea(Q, QD, QDD), SEED_TAU, rtol=1e-12)


def test_friction_flag_without_friction_changes_nothing(seed):
    assert_close(seed.rnea(Q, QD, QDD, friction=False), seed.rnea(Q, QD, QDD), rtol=0)
    assert_close(seed.lagrange(Q, QD, QDD, friction=False), SEED_TAU, rtol=1e-12)


def test_forward_kinematics_of_the_seed(seed):
    frames = seed.forward_kinematics(Q)
    assert frames.shape == (3, 4, 4)
    # Arm 1 along x to (1, 0, 0), arm 2 to (2, 0, 0); α1 = 180° turns z down,
    # so the quill at d3 = 0.5 m sits 0.5 m below the arm.
    assert_close(frames[0][:3, 3], [1.0, 0.0, 0.0], rtol=1e-12)
    assert_close(frames[1][:3, 3], [2.0, 0.0, 0.0], rtol=1e-12)
    assert_close(frames[2][:3, 3], [2.0, 0.0, -0.5], rtol=1e-12)
    assert_close(frames[:, 3, :], np.tile([0.0, 0.0, 0.0, 1.0], (3, 1)), rtol=0)
    assert_close(seed.tool_pose(Q), frames[2], rtol=1e-12)
    # At q1 = 90° the arms point along y.
    assert_close(seed.forward_kinematics([np.pi / 2, 0.0, 0.0])[1][:3, 3], [0.0, 2.0, 0.0], rtol=1e-12)


def test_jacobian_of_the_seed(seed):
    j = seed.jacobian(Q)
    assert j.shape == (6, 3)
    # Tool at (2, 0, −0.5): joint 1 (z up at the origin) moves it along +y at 2 m/s per rad/s,
    # joint 2 (z down at (1, 0, 0), α1 = 180°) along −y at 1; joint 3 pushes it down.
    assert_close(j[:3, 0], [0.0, 2.0, 0.0], rtol=1e-12)
    assert_close(j[:3, 1], [0.0, -1.0, 0.0], rtol=1e-12)
    assert_close(j[3:, 1], [0.0, 0.0, -1.0], rtol=1e-12)
    assert_close(j[:3, 2], [0.0, 0.0, -1.0], rtol=1e-12)
    assert_close(j[3:, 0], [0.0, 0.0, 1.0], rtol=1e-12)
    assert_close(j[3:, 2], [0.0, 0.0, 0.0], rtol=1e-12)
    # Link frame 0 does not move with joints 2 and 3.
    j0 = seed.jacobian(Q, frame=0)
    assert_close(j0[:, 1:], np.zeros((6, 2)), rtol=0)
    assert_close(seed.jacobian(Q, frame=-1), j, rtol=0)
    assert_close(seed.jacobian(Q, frame="tool"), j, rtol=0)
    assert_close(seed.jacobian(Q, frame=seed.joint_names[0]), j0, rtol=0)


def test_energies_of_the_seed(seed):
    d = seed_mass_matrix(Q)
    assert_close(seed.kinetic_energy(Q, QD), 0.5 * np.array(QD) @ d @ QD, rtol=1e-12)
    assert isinstance(seed.kinetic_energy(Q, QD), float)
    # Only the quill moves vertically: its centre of mass at z = −0.5 m.
    assert_close(seed.potential_energy(Q), 0.5 * 9.81 * -0.5, rtol=1e-12)
