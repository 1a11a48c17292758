"""Cross-checks against Pinocchio, an independent implementation (spatial
algebra, its own model), at random states, to 1e-9 relative.

- The built-in seed SCARA and Puma 560, rebuilt in Pinocchio by hand from
  their DH tables and mass properties (typed here from the seed and from the
  Robotics Toolbox's ``mdl_puma560``, as published: links 1 and 3 break the
  triangle inequality, which neither Pinocchio nor scara refuses).
- The UR5 of example-robot-data, loaded from its URDF by both.
"""

import importlib.metadata

import numpy as np
import pytest

import scara
from conftest import assert_close, random_states

pin = pytest.importorskip("pinocchio")

STATES = 120
REVOLUTE, PRISMATIC = "R", "P"


def rod_across(m, length, axis):
    moments = [m * length**2 / 12.0] * 3
    moments["xyz".index(axis)] = 0.0
    return np.diag(moments)


# (type, θ offset, d, a, α, mass kg, centre of mass m, inertia about it kg·m²), standard DH.
SEED_DH = [
    (REVOLUTE, 0.0, 0.0, 1.0, np.pi, 1.0, [-0.5, 0.0, 0.0], rod_across(1.0, 1.0, "x")),
    (REVOLUTE, 0.0, 0.0, 1.0, 0.0, 1.0, [-0.5, 0.0, 0.0], rod_across(1.0, 1.0, "x")),
    (PRISMATIC, 0.0, 0.0, 0.0, 0.0, 0.5, [0.0, 0.0, 0.0], rod_across(0.5, 1.0, "z")),
]
PUMA_DH = [
    (REVOLUTE, 0.0, 0.0, 0.0, np.pi / 2, 0.0, [0.0, 0.0, 0.0], np.diag([0.0, 0.35, 0.0])),
    (REVOLUTE, 0.0, 0.0, 0.4318, 0.0, 17.4, [-0.3638, 0.006, 0.2275], np.diag([0.13, 0.524, 0.539])),
    (REVOLUTE, 0.0, 0.15005, 0.0203, -np.pi / 2, 4.8, [-0.0203, -0.0141, 0.070], np.diag([0.066, 0.086, 0.0125])),
    (REVOLUTE, 0.0, 0.4318, 0.0, np.pi / 2, 0.82, [0.0, 0.019, 0.0], np.diag([1.8e-3, 1.3e-3, 1.8e-3])),
    (REVOLUTE, 0.0, 0.0, 0.0, -np.pi / 2, 0.34, [0.0, 0.0, 0.0], np.diag([0.3e-3, 0.4e-3, 0.3e-3])),
    (REVOLUTE, 0.0, 0.0, 0.0, 0.0, 0.09, [0.0, 0.0, 0.032], np.diag([0.15e-3, 0.15e-3, 0.04e-3])),
]


def rot_x(angle):
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def rot_z(angle):
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def pinocchio_from_dh(rows):
    """A Pinocchio model of a standard-DH chain, A_i = Rz(θ_i) Tz(d_i) Tx(a_i) Rx(α_i).

    Joint i turns about (or slides along) z of DH frame i−1; the constant rest
    Tx(a_i) Rx(α_i) takes the joint frame to DH frame i, in which link i's
    mass properties are given. Returns the model and the ids of frames "link{i}".
    """
    model = pin.Model()
    parent = 0
    rest_of_previous = pin.SE3.Identity()
    frames = []
    for i, (kind, theta, d, a, alpha, mass, com, inertia) in enumerate(rows):
        # Rz(θ) Tz(d) is a screw about z: it commutes with the joint's own motion.
        placement = rest_of_previous * pin.SE3(rot_z(theta), np.array([0.0, 0.0, d]))
        joint = pin.JointModelRZ() if kind == REVOLUTE else pin.JointModelPZ()
        joint_id = model.addJoint(parent, joint, placement, f"joint{i + 1}")
        rest = pin.SE3(rot_x(alpha), np.array([a, 0.0, 0.0]))
        model.appendBodyToJoint(joint_id, pin.Inertia(mass, np.array(com, float), np.array(inertia, float)), rest)
        frames.append(model.addFrame(pin.Frame(f"link{i + 1}", joint_id, rest, pin.FrameType.OP_FRAME)))
        parent = joint_id
        rest_of_previous = rest
    return model, frames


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


def ur5_urdf():
    try:
        files = importlib.metadata.files("example-robot-data") or []
    except importlib.metadata.PackageNotFoundError:
        pytest.skip("example-robot-data is not installed")
    for f in files:
        if str(f).endswith("ur_description/urdf/ur5_robot.urdf"):
            return str(f.locate())
    pytest.skip("example-robot-data has no UR5 URDF")


def test_ur5_from_its_urdf_against_pinocchio(rng):
    if not hasattr(scara.Robot, "from_urdf"):
        pytest.skip("this build of scara has no URDF loader")
    path = ur5_urdf()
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
