"""Identification: the regressor against RNEA and finite differences, base
parameters against Pinocchio's regressor and a hand derivation, a round
trip from simulated noisy data, identify_from_samples, bad input."""

import os

import numpy as np
import pytest

import scara
from conftest import UR5_URDF, example_robot_data_urdf, random_states
from test_scara_boundary import interrupted_after


def numerical_rank(w, tol=1e-8):
    """Rank of w with its columns scaled to unit norm; columns of rounding
    dust (norm below 1e-10 of the largest: sin(pi) in a DH alpha) are zero."""
    norms = np.linalg.norm(w, axis=0)
    keep = norms > 1e-10 * norms.max()
    w = w[:, keep] / norms[keep]
    s = np.linalg.svd(w, compute_uv=False)
    return int(np.sum(s > tol * s[0]))


def test_regressor_times_parameters_is_rnea(rng, puma, seed):
    ur5 = scara.Robot.from_urdf(example_robot_data_urdf(UR5_URDF))
    for robot in (puma, seed, ur5, puma.with_payload(2.0, (0.0, 0.01, 0.05))):
        q, qd, qdd = random_states(rng, robot, 20)
        for friction in (True, False):
            y = robot.regressor(q, qd, qdd, friction=friction)
            p = robot.parameters(friction=friction)
            assert y.shape == (20, robot.dof, len(p))
            assert len(robot.parameter_names(friction)) == len(p)
            tau = robot.rnea(q, qd, qdd, friction=friction)
            np.testing.assert_allclose(y @ p, tau, rtol=1e-10, atol=1e-10)
        assert robot.regressor(q[0], qd[0], qdd[0]).shape == (robot.dof, len(robot.parameters()))


def test_parameter_names(seed):
    names = seed.parameter_names()
    assert names[:10] == ["m1", "mx1", "my1", "mz1", "Ixx1", "Iyy1", "Izz1", "Ixy1", "Ixz1", "Iyz1"]
    assert names[-3:] == ["fv3", "fc3", "Ia3"]
    assert seed.parameter_names(friction=False)[-1] == "Ia3"


def pinocchio_stack(pin, model, rng, n):
    data = model.createData()
    rows = []
    for _ in range(n):
        q = pin.randomConfiguration(model)
        v, a = rng.uniform(-2, 2, model.nv), rng.uniform(-5, 5, model.nv)
        y = pin.computeJointTorqueRegressor(model, data, q, v, a)
        # Pinocchio keeps armature outside its regressor: τ += armature·q̈.
        rows.append(np.hstack([y, np.diag(a)]))
    return np.vstack(rows)


def test_base_parameter_count_is_pinocchios_rank(pin, rng, seed):
    for robot in (scara.Robot.from_urdf(example_robot_data_urdf(UR5_URDF)), seed):
        model = pin.buildModelFromXML(robot.to_urdf())
        assert model.nv == robot.dof
        stacked = pinocchio_stack(pin, model, rng, 150)
        base = robot.base_parameters(friction=False)
        assert len(base) == numerical_rank(stacked)
        # With friction, two more independent columns a joint (b·q̇, f_c·sign q̇).
        assert len(robot.base_parameters()) == len(base) + 2 * robot.dof


def test_seed_scara_base_parameters_by_hand(seed, rng):
    """The seed SCARA: joints 1, 2 revolute about vertical axes, 3 a vertical
    quill; standard DH, so link frame 1 sits at the elbow (axis 1 at x = −a1
    in it) and link frames 2 and 3 on the quill's axis (axis 2 at x = −a2).

    Gravity is along the axes, so only τ3 feels it. Link 1 only turns about
    axis 1: its inertia about it, Izz1 + 2·a1·mx1 + a1²·m1, and the rotor's
    Ia1 add, with the mass of links 2 and 3 carried at the elbow, a1²(m2 + m3).
    Links 2 and 3 turn together about axis 2 (link 3 only slides along it):
    one planar body of inertia Izz2 + Izz3 + 2·a2·(mx2 + mx3) + a2²(m2 + m3)
    about axis 2 and first moment (mx2 + mx3 + a2(m2 + m3), my2 + my3) from it.
    τ3 = (m3 + Ia3) q̈3 − m3·g, so m3 and Ia3 both stand alone, as does Ia2 (τ2
    only). With friction, fv and fc of each joint. 7 + 6 = 13."""
    a1 = a2 = 1.0
    names = seed.parameter_names()
    ix = {n: k for k, n in enumerate(names)}
    rows = [
        {"Izz1": 1, "mx1": 2 * a1, "m1": a1**2, "Ia1": 1, "m2": a1**2, "m3": a1**2},
        {"Izz2": 1, "Izz3": 1, "mx2": 2 * a2, "mx3": 2 * a2, "m2": a2**2, "m3": a2**2},
        {"mx2": 1, "mx3": 1, "m2": a2, "m3": a2},
        {"my2": 1, "my3": 1},
        {"Ia2": 1},
        {"m3": 1},
        {"Ia3": 1},
    ] + [{f"{f}{j}": 1} for j in (1, 2, 3) for f in ("fv", "fc")]
    hand = np.zeros((len(rows), len(names)))
    for r, row in enumerate(rows):
        for name, c in row.items():
            hand[r, ix[name]] = c
    base = seed.base_parameters()
    k = base.regrouping
    assert len(base) == 13 == np.linalg.matrix_rank(hand)
    # The same combinations: K's rows span the hand derivation's.
    assert np.linalg.matrix_rank(np.vstack([k, hand]), tol=1e-8) == 13
    np.testing.assert_allclose(base.values, k @ seed.parameters(), rtol=1e-12)
    # The base regressor reproduces τ.
    q, qd, qdd = random_states(rng, seed, 10)
    np.testing.assert_allclose(base.regressor(q, qd, qdd) @ base.values, seed.rnea(q, qd, qdd), atol=1e-10)
    assert all(isinstance(n, str) and n for n in base.names)


def scaled(robot, factor):
    """robot with every link's mass and inertia scaled by factor (a wrong prior)."""
    for j in range(robot.dof):
        link = robot.joints[j].link
        robot = robot.replace_link(j, mass=link.mass * factor, inertia=np.asarray(link.inertia) * factor)
    return robot


def noisy_recording(robot, e, n, dt, rng):
    t = np.arange(n) * dt
    q, qd, qdd = e.motion.sample(t)
    tau = robot.rnea(q, qd, qdd)
    noise = 0.01 * (tau.max(axis=0) - tau.min(axis=0))
    return t, q, qd, qdd, tau + rng.normal(0, 1, tau.shape) * noise, noise


@pytest.fixture(scope="module")
def truth():
    puma = scara.Robot.puma560()
    for j in range(6):
        puma = puma.replace_joint(j, viscous=1.0 + 0.1 * j, coulomb=0.5, armature=0.2)
    return puma


def test_round_trip(truth):
    rng = np.random.default_rng(5)
    e = scara.excitation(truth, period=10.0, harmonics=5, seed=0, evaluations=150)
    assert e.coefficients.shape == (6, 5, 2)
    q, qd, qdd = e.sample(np.linspace(0, 10, 2001))
    lo = np.array([j.qlim[0] if j.qlim else -np.pi for j in truth.joints])
    hi = np.array([j.qlim[1] if j.qlim else np.pi for j in truth.joints])
    assert np.all(q >= lo) and np.all(q <= hi)
    t, q, qd, qdd, tau, noise = noisy_recording(truth, e, 5000, 0.002, rng)
    prior = scaled(truth, 1.7)
    with pytest.warns(UserWarning, match="not determined by joint torques"):
        fit = scara.identify(prior, q, qd, qdd, tau, weights="auto")
    true_base = truth.base_parameters()
    assert fit.names == true_base.names
    off = np.abs(fit.estimates - true_base.values)
    assert np.all(off <= 4 * fit.std_devs + 1e-9), [n for n, o, s in zip(fit.names, off, fit.std_devs) if o > 4 * s]
    np.testing.assert_allclose(fit.residual_rms, noise, rtol=0.1)
    # A fresh trajectory: predictions within the noise floor of the truth.
    e2 = scara.excitation(truth, period=6.0, harmonics=3, seed=7, evaluations=10)
    q2, qd2, qdd2 = e2.sample(np.linspace(0, 6, 1500))
    error = fit.predict(q2, qd2, qdd2) - truth.rnea(q2, qd2, qdd2)
    assert np.all(np.sqrt(np.mean(error**2, axis=0)) < noise)
    # A physically consistent robot reproducing the estimates.
    identified = fit.robot
    for joint in identified.joints:
        assert joint.link.mass >= 0
        assert np.linalg.eigvalsh(joint.link.inertia).min() >= -1e-9
    again = identified.base_parameters().values
    assert np.all(np.abs(again - fit.estimates) <= 3 * fit.std_devs + 1e-6 * np.abs(fit.estimates) + 1e-9)
    error = identified.rnea(q2, qd2, qdd2) - truth.rnea(q2, qd2, qdd2)
    assert np.all(np.sqrt(np.mean(error**2, axis=0)) < 2 * noise)
    # The identified robot is a robot file.
    assert scara.Robot.from_toml_str(identified.to_toml()).dof == 6


def test_identify_from_samples(truth):
    rng = np.random.default_rng(6)
    e = scara.excitation(truth, period=10.0, harmonics=5, seed=0, evaluations=150)
    t, q, qd, qdd, tau, noise = noisy_recording(truth, e, 10000, 0.001, rng)
    # The same samples as identify_from_samples keeps (one cutoff period, 100
    # samples, dropped at each end), with the exact q̇ and q̈; one weighting
    # for both (automatic weights would follow each fit's own residuals).
    keep = slice(100, -100)
    exact = scara.identify(truth, q[keep], qd[keep], qdd[keep], tau[keep], weights="ols")
    sampled = scara.identify_from_samples(truth, t, q, tau, cutoff_hz=10.0, weights="ols")
    assert sampled.samples == exact.samples
    true_base = truth.base_parameters().values
    assert np.all(np.abs(sampled.estimates - exact.estimates) <= 0.1 * exact.std_devs + 1e-9)
    assert np.all(np.abs(sampled.estimates - true_base) <= 5 * sampled.std_devs + 1e-9)


def test_bad_input(truth, seed):
    q = np.zeros((100, 6))
    with pytest.raises(scara.DimensionError, match="qd"):
        scara.identify(truth, q, np.zeros((99, 6)), q, q)
    bad = q.copy()
    bad[17, 2] = np.nan
    with pytest.raises(scara.NumericalError):
        scara.identify(truth, q, q, q, bad)
    with pytest.raises(ValueError, match="fewer than the"):
        scara.identify(truth, q[:3], q[:3], q[:3], q[:3])
    with pytest.raises(ValueError, match="rank deficient"):
        scara.identify(truth, q, q, q, q)
    with pytest.raises(ValueError, match="weights"):
        scara.identify(truth, q, q, q, q, weights=[1, 2])
    with pytest.raises(ValueError, match='"ols"'):
        scara.identify(truth, q, q, q, q, weights="wls")
    with pytest.raises(ValueError, match="Nyquist"):
        scara.identify_from_samples(truth, np.arange(100) * 0.01, q, q, cutoff_hz=80.0)
    t = np.arange(100) * 0.01
    t[50] += 0.005
    with pytest.raises(ValueError, match="uniform"):
        scara.identify_from_samples(truth, t, q, q, cutoff_hz=5.0)
    with pytest.raises(scara.MotionError, match="acceleration"):
        scara.excitation(seed, max_acceleration=0.0, evaluations=2)
    with pytest.raises(scara.MotionError, match="period"):
        scara.excitation(seed, period=-1.0, evaluations=2)


def noise_free(robot, n, seed):
    rng = np.random.default_rng(seed)
    q, qd, qdd = (rng.uniform(-a, a, (n, robot.dof)) for a in (3.0, 2.0, 5.0))
    return q, qd, qdd, robot.rnea(q, qd, qdd)


def test_weights_beyond_what_f64_carries_are_a_value_error_naming_the_joint(truth):
    q, qd, qdd, tau = noise_free(truth, 400, 1)
    for weights, lightest in (((1e-50, 1, 1, 1, 1, 1), truth.joints[0].name), ((1e20, 1, 1, 1, 1, 1), truth.joints[1].name)):
        with pytest.raises(ValueError, match=f"joint {lightest}'s weight .* past the ratio of 1e12"):
            scara.identify(truth, q, qd, qdd, tau, weights=weights)
    # Within the ratio, noise-free data give the exact parameters.
    fit = scara.identify(truth, q, qd, qdd, tau, weights=(1e-9, 1, 1, 1, 1, 1))
    np.testing.assert_allclose(fit.estimates, truth.base_parameters().values, rtol=1e-6, atol=1e-6)
    assert fit.weights[0] == pytest.approx(1e-9)


def test_one_default_weighting_as_the_command_line(truth):
    rng = np.random.default_rng(2)
    q, qd, qdd, tau = noise_free(truth, 400, 2)
    tau = tau + rng.normal(0, 1, tau.shape) * np.array([1.0, 0.1, 0.1, 0.01, 0.01, 0.01])
    default = scara.identify(truth, q, qd, qdd, tau)
    auto = scara.identify(truth, q, qd, qdd, tau, weights="auto")
    np.testing.assert_array_equal(default.weights, auto.weights)
    assert default.weights.min() < 1e-3 and default.weights.max() == 1.0
    assert np.all(scara.identify(truth, q, qd, qdd, tau, weights="ols").weights == 1.0)
    # Noise-free data (residuals of rounding, often exactly 0) fit exactly under the default.
    q, qd, qdd, tau = noise_free(truth, 400, 3)
    for torques in (tau, np.zeros_like(tau)):
        fit = scara.identify(truth, q, qd, qdd, torques)
        assert np.all(np.isfinite(fit.weights)), fit.weights
    np.testing.assert_allclose(fit.estimates, 0.0, atol=1e-12)


def test_validate_on_a_second_recording(truth):
    q, qd, qdd, tau = noise_free(truth, 400, 4)
    rng = np.random.default_rng(4)
    noise = 0.01 * (tau.max(axis=0) - tau.min(axis=0))
    fit = scara.identify(truth, q, qd, qdd, tau + rng.normal(0, 1, tau.shape) * noise)
    q2, qd2, qdd2, tau2 = noise_free(truth, 300, 5)
    rms = fit.validate(q2, qd2, qdd2, tau2)
    assert rms.shape == (6,)
    assert np.all(rms < noise), (rms, noise)
    np.testing.assert_allclose(rms, np.sqrt(np.mean((fit.predict(q2, qd2, qdd2) - tau2) ** 2, axis=0)), rtol=1e-9)
    with pytest.raises(scara.DimensionError, match="tau"):
        fit.validate(q2, qd2, qdd2, tau2[:-1])
    with pytest.raises(scara.DimensionError, match="no samples"):
        fit.validate(q2[:0], qd2[:0], qdd2[:0], tau2[:0])
    with pytest.raises(scara.NumericalError, match="overflow"):
        fit.validate(q2, qd2 * 1e200, qdd2, tau2)


def test_undetermined_standard_parameters_are_named(truth):
    base = truth.base_parameters()
    assert "m1" in base.undetermined and "fv1" not in base.undetermined
    assert set(base.undetermined) <= set(truth.parameter_names())
    q, qd, qdd, tau = noise_free(truth, 300, 6)
    with pytest.warns(UserWarning, match="m1"):
        fit = scara.identify(truth, q, qd, qdd, tau)
    assert any("not determined" in w and "m1" in w for w in fit.warnings)
    assert fit.weakly_identified == []


@pytest.mark.skipif(os.name != "posix", reason="SIGINT to oneself")
def test_ctrl_c_interrupts_identification_within_a_second(truth):
    rng = np.random.default_rng(7)
    q = rng.uniform(-1, 1, (1_000_000, 6))
    assert interrupted_after(0.5, lambda: scara.identify(truth, q, q, q, q)) < 1.0
    assert interrupted_after(0.5, lambda: scara.identify_from_samples(truth, np.arange(len(q)) * 1e-3, q, q, 10.0)) < 1.0
    assert interrupted_after(0.5, lambda: scara.excitation(truth, evaluations=5000)) < 1.0
    e = scara.excitation(truth, period=2.0, harmonics=2, evaluations=2)
    assert interrupted_after(0.5, lambda: e.sample(np.linspace(0, 2, 3_000_000))) < 1.0
