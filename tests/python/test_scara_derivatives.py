"""The derivatives of the dynamics, the articulated-body algorithm and J̇
against Pinocchio (computeRNEADerivatives, aba, computeABADerivatives,
getFrameJacobianTimeVariation in LOCAL_WORLD_ALIGNED), to 1e-9 relative,
friction off (Pinocchio has no Coulomb friction): the seed SCARA and the
Puma 560 rebuilt in Pinocchio from their DH tables, and example-robot-data's
UR5 and Panda (7 arm joints and two prismatic fingers on the hand: a tree)
loaded from their URDFs by both."""

import numpy as np
import pytest

import scara
from conftest import assert_close, example_robot_data_urdf, random_states

pin = pytest.importorskip("pinocchio")
from pinocchio_dh import PUMA_DH, SEED_DH, pinocchio_from_dh  # noqa: E402

STATES = 40
LWA = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED


def symmetric(upper):
    """Pinocchio fills only the upper triangle of M and M⁻¹."""
    return np.triu(upper) + np.triu(upper, 1).T


def check(robot, model, frames, q, qd, qdd):
    """Every derivative and ABA at each state; `frames` maps scara's frame
    argument to Pinocchio's frame id for J̇."""
    data = model.createData()
    dq, dqd, m = robot.rnea_derivatives(q, qd, qdd, friction=False)
    tau = robot.rnea(q, qd, qdd, friction=False)
    by_aba = robot.forward_dynamics(q, qd, tau, friction=False, method="aba")
    by_crba = robot.forward_dynamics(q, qd, tau, friction=False, method="crba")
    fq, fqd, minv = robot.forward_dynamics_derivatives(q, qd, tau, friction=False)
    dots = {frame: robot.jacobian_dot(q, qd, frame=frame) for frame in frames}
    assert dq.shape == (len(q), robot.dof, robot.dof)
    for k in range(len(q)):
        ref_q, ref_qd, ref_m = pin.computeRNEADerivatives(model, data, q[k], qd[k], qdd[k])
        assert_close(dq[k], ref_q)
        assert_close(dqd[k], ref_qd)
        assert_close(m[k], symmetric(ref_m))
        assert_close(m[k], robot.mass_matrix(q[k]), rtol=1e-12)
        ref_qdd = pin.aba(model, data, q[k], qd[k], tau[k])
        assert_close(by_aba[k], ref_qdd)
        assert_close(by_aba[k], by_crba[k], rtol=1e-10)
        assert_close(by_aba[k], qdd[k], rtol=1e-8)
        ref_fq, ref_fqd, ref_minv = pin.computeABADerivatives(model, data, q[k], qd[k], tau[k])
        assert_close(fq[k], ref_fq)
        assert_close(fqd[k], ref_fqd)
        assert_close(minv[k], symmetric(ref_minv))
        pin.computeJointJacobiansTimeVariation(model, data, q[k], qd[k])
        pin.updateFramePlacements(model, data)
        for frame, frame_id in frames.items():
            assert_close(dots[frame][k], pin.getFrameJacobianTimeVariation(model, data, frame_id, LWA))


@pytest.mark.parametrize("make, rows", [(scara.Robot.seed_scara, SEED_DH), (scara.Robot.puma560, PUMA_DH)])
def test_dh_robots_against_pinocchio(make, rows, rng):
    robot = make()
    model, frames = pinocchio_from_dh(rows)
    q, qd, qdd = random_states(rng, robot, STATES)
    # Link frame i is Pinocchio's "link{i+1}"; the tool is the last link's frame.
    check(robot, model, {0: frames[0], len(frames) - 1: frames[-1], None: frames[-1]}, q, qd, qdd)


@pytest.mark.filterwarnings("ignore:joint .* mimics")
@pytest.mark.parametrize(
    "suffix, frame",
    [("ur_description/urdf/ur5_robot.urdf", "tool0"), ("panda_description/urdf/panda.urdf", "panda_hand")],
)
def test_urdf_robots_against_pinocchio(suffix, frame, rng):
    path = example_robot_data_urdf(suffix)
    robot = scara.Robot.from_urdf(path)
    model = pin.buildModelFromUrdf(path)
    assert robot.dof == model.nv
    assert robot.joint_names == list(model.names)[1:]
    q, qd, qdd = random_states(rng, robot, STATES)
    frames = {frame: model.getFrameId(frame), 2: model.getFrameId(model.names[3])}
    check(robot, model, frames, q, qd, qdd)


@pytest.mark.parametrize("friction", [True, False])
def test_return_qdd_gives_the_acceleration_the_derivatives_are_taken_at(puma, rng, friction):
    """(∂q̈/∂q, ∂q̈/∂q̇, q̈) from one call: the matrices of the plain call and
    the q̈ τ gives (the articulated-body algorithm's to rounding), for one
    state (the short way) and a batch, and Pinocchio's q̈ on the UR5 friction
    off."""
    q, qd, qdd = random_states(rng, puma, 6)
    tau = puma.rnea(q, qd, qdd, friction=friction)
    by_q, by_qd, accel = puma.forward_dynamics_derivatives(q, qd, tau, friction=friction, return_qdd=True)
    plain = puma.forward_dynamics_derivatives(q, qd, tau, friction=friction)
    assert accel.shape == (6, 6) and by_q.shape == (6, 6, 6)
    np.testing.assert_array_equal(by_q, plain[0])
    np.testing.assert_array_equal(by_qd, plain[1])
    assert_close(accel, puma.forward_dynamics(q, qd, tau, friction=friction, method="aba"), rtol=1e-11)
    assert_close(accel, qdd)
    for k in range(len(q)):
        one = puma.forward_dynamics_derivatives(q[k], qd[k], tau[k], friction=friction, return_qdd=True)
        assert one[2].shape == (6,)
        for a, b in zip(one, (by_q[k], by_qd[k], accel[k])):
            np.testing.assert_array_equal(a, b)
    ur5 = scara.Robot.from_urdf(example_robot_data_urdf("ur_description/urdf/ur5_robot.urdf"))
    model = pin.buildModelFromUrdf(example_robot_data_urdf("ur_description/urdf/ur5_robot.urdf"))
    data = model.createData()
    q, qd, tau = random_states(rng, ur5, 1)
    _, _, accel = ur5.forward_dynamics_derivatives(q[0], qd[0], tau[0], friction=False, return_qdd=True)
    pin.computeABADerivatives(model, data, q[0], qd[0], tau[0])
    assert_close(accel, data.ddq)


def test_return_qdd_names_a_result_that_overflows(puma):
    """An overflow of q̈ is named as q̈ (the quantity of the third result)."""
    huge = np.full(6, 1e308)
    with pytest.raises(scara.NumericalError, match="overflowed"):
        puma.forward_dynamics_derivatives(np.zeros(6), huge, huge, return_qdd=True)
