"""Cross-checks against Pinocchio, an independent implementation (spatial
algebra, its own model), at random states, to 1e-9 relative.

- The built-in seed SCARA and Puma 560, rebuilt in Pinocchio by hand from
  their DH tables and mass properties (typed here from the seed and from the
  Robotics Toolbox's ``mdl_puma560``, as published: links 1 and 3 break the
  triangle inequality, which neither Pinocchio nor scara refuses).
- The UR5 of example-robot-data, loaded from its URDF by both.
"""

import numpy as np
import pytest

import scara
from conftest import UR5_URDF, assert_close, example_robot_data_urdf, random_states

pin = pytest.importorskip("pinocchio")
from pinocchio_dh import PUMA_DH, SEED_DH, pinocchio_from_dh  # noqa: E402

STATES = 120


def pinocchio_terms(model, data, q, qd, qdd):
    tau = pin.rnea(model, data, q, qd, qdd).copy()
    m = pin.crba(model, data, q).copy()
    m = np.triu(m) + np.triu(m, 1).T  # crba fills the upper triangle
    g = pin.computeGeneralizedGravity(model, data, q).copy()
    c = pin.computeCoriolisMatrix(model, data, q, qd).copy()
    nle = pin.nonLinearEffects(model, data, q, qd).copy()
    return tau, m, g, c, nle


def check_dynamics(robot, model, data, q, qd, qdd):
    """τ by both methods, D by CRBA and by Uicker, g, C and h + g (Pinocchio's
    nonLinearEffects) against Pinocchio at every state of the batch."""
    tau = robot.rnea(q, qd, qdd, friction=False)
    tau_lagrange = robot.lagrange(q, qd, qdd, friction=False)
    d = robot.mass_matrix(q)
    d_uicker, h, g, c = robot.lagrange_terms(q, qd)
    np.testing.assert_array_equal(g, robot.gravity_torques(q))
    np.testing.assert_array_equal(c, robot.coriolis_matrix(q, qd))
    for k in range(len(q)):
        ref_tau, ref_m, ref_g, ref_c, ref_nle = pinocchio_terms(model, data, q[k], qd[k], qdd[k])
        assert_close(tau[k], ref_tau)
        assert_close(tau_lagrange[k], ref_tau)
        assert_close(d[k], ref_m)
        assert_close(d_uicker[k], ref_m)
        assert_close(g[k], ref_g)
        assert_close(c[k], ref_c)
        assert_close(h[k] + g[k], ref_nle)


@pytest.mark.parametrize("make, rows", [(scara.Robot.seed_scara, SEED_DH), (scara.Robot.puma560, PUMA_DH)])
def test_built_in_robots_against_pinocchio(make, rows, rng):
    robot = make()
    model, frames = pinocchio_from_dh(rows)
    data = model.createData()
    q, qd, qdd = random_states(rng, robot, STATES)
    check_dynamics(robot, model, data, q, qd, qdd)
    poses = robot.forward_kinematics(q)
    jacobians = robot.jacobian(q)
    for k in range(STATES):
        pin.framesForwardKinematics(model, data, q[k])
        for i, frame in enumerate(frames):
            assert_close(poses[k, i], data.oMf[frame].homogeneous)
        pin.computeJointJacobians(model, data, q[k])
        ref_j = pin.getFrameJacobian(model, data, frames[-1], pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
        assert_close(jacobians[k], ref_j)
        assert_close(robot.kinetic_energy(q[k], qd[k]), pin.computeKineticEnergy(model, data, q[k], qd[k]))
        assert_close(robot.potential_energy(q[k]), pin.computePotentialEnergy(model, data, q[k]))


def test_ur5_from_its_urdf_against_pinocchio(rng):
    path = example_robot_data_urdf(UR5_URDF)
    robot = scara.Robot.from_urdf(path)
    model = pin.buildModelFromUrdf(path)
    data = model.createData()
    assert robot.dof == model.nv == 6
    assert robot.joint_names == list(model.names)[1:]
    assert robot.name == model.name
    q = rng.uniform(-np.pi, np.pi, (STATES, 6))
    qd = rng.uniform(-2, 2, (STATES, 6))
    qdd = rng.uniform(-3, 3, (STATES, 6))
    check_dynamics(robot, model, data, q, qd, qdd)
    poses = robot.forward_kinematics(q)
    for k in range(STATES):
        pin.forwardKinematics(model, data, q[k])
        for i in range(6):
            # Pinocchio's joint frame is the URDF child link's frame, as scara reports it.
            assert_close(poses[k, i], data.oMi[i + 1].homogeneous)
        pin.computeJointJacobians(model, data, q[k])
        for i in (2, 5):
            ref_j = pin.getJointJacobian(model, data, i + 1, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
            assert_close(robot.jacobian(q[k], frame=i), ref_j)
