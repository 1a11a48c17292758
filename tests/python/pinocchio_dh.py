"""The seed SCARA and the Puma 560 rebuilt in Pinocchio by hand from their
DH tables and mass properties (typed here from the seed and from the
Robotics Toolbox's ``mdl_puma560``, as published: links 1 and 3 break the
triangle inequality, which neither Pinocchio nor scara refuses). Shared by
the tests against Pinocchio and by benches/python_vs_pinocchio.py; it needs
pinocchio, which the importer checks for."""

import numpy as np
import pinocchio as pin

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
