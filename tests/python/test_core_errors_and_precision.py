"""The core's errors as Python raises them (class from the error's category,
joints by name), its mass matrix far out on a prismatic joint, and runs that
diverge told as such."""

import re

import numpy as np
import pytest

import scara

Q0 = np.array([0.0, 0.0, 0.5])
QD0 = np.array([0.5, 0.25, 0.125])


def test_a_controller_on_a_model_of_other_joints_says_how_many_each_has():
    motion = scara.ConstantAcceleration(Q0, QD0, [1.0, 1.0, 1.0])
    with pytest.raises(scara.DimensionError, match="the controller's model has 6 joints, but the robot it drives"):
        scara.ComputedTorque(motion, 1.0, 1.0, model=scara.Robot.puma560())
    six = scara.ConstantAcceleration(np.zeros(6), np.zeros(6), np.zeros(6))
    controller = scara.ComputedTorque(six, 1.0, 1.0, model=scara.Robot.puma560())
    with pytest.raises(scara.DimensionError) as info:
        scara.Robot.seed_scara().simulate(Q0, QD0, 0.1, 0.01, torque=controller)
    assert "q has length" not in str(info.value)


@pytest.mark.parametrize("quill", [0.5, 1e4, 1e8])
def test_the_mass_matrix_keeps_the_quills_lever_arm_far_out(quill):
    seed = scara.Robot.seed_scara()
    q = [0.3, -0.7, quill]
    m = seed.mass_matrix(q)
    # About the elbow: the rod about its end (1/3) and the 0.5 kg quill 1 m out (0.5).
    assert m[1, 1] == pytest.approx(1 / 3 + 0.5, abs=1e-12)
    d = seed.lagrange_terms(q, [0.0, 0.0, 0.0])[0]
    np.testing.assert_allclose(m, d, rtol=1e-6, atol=1e-6)
    # Forward dynamics there inverts inverse dynamics, instead of blaming the model.
    tau = seed.rnea(q, [0.0, 0.0, 0.0], [1.0, -1.0, 0.5])
    np.testing.assert_allclose(seed.forward_dynamics(q, [0.0, 0.0, 0.0], tau), [1.0, -1.0, 0.5], atol=1e-6)


def test_a_run_that_blows_up_is_diverged_not_a_singular_model():
    seed = scara.Robot.seed_scara()
    controller = scara.ComputedTorque(scara.ConstantAcceleration(Q0, QD0, [1.0, 1.0, 1.0]), 1e12, 0.0)
    for method in ("aba", "crba"):
        with pytest.raises(scara.NumericalError, match=r"the simulation diverged at t = "):
            seed.simulate(Q0, QD0, 1.0, 0.001, torque=controller, method=method)


def test_the_closed_forms_refusal_names_the_joint_by_its_name():
    text = scara.Robot.seed_scara().to_toml()
    coms = re.findall(r"^com = \[.*\]$", text, flags=re.M)
    assert len(coms) == 3
    head, quill = text.rsplit(coms[2], 1)
    off_axis = scara.Robot.from_toml_str(head + "com = [0.1, 0.0, 0.0]" + quill)
    with pytest.raises(scara.NotApplicableError, match=r'the link of joint "j3" must have its centre of mass on'):
        off_axis.closed_form(Q0, QD0, [1.0, 1.0, 1.0])


def test_an_inertia_past_float64_is_refused_naming_the_joint():
    text = scara.Robot.seed_scara().to_toml()
    huge = re.sub(r"^inertia = .*$", "inertia = [1e308, 1e308, 1e308, 1e308, 1e308, 1e308]", text, count=1, flags=re.M)
    with pytest.raises(scara.RobotFileError, match='joint "j1": inertia has a principal moment past the range of float64') as info:
        scara.Robot.from_toml_str(huge)
    assert info.value.quantity == "inertia"
