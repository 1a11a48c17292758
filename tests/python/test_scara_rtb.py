"""Robots of the Robotics Toolbox for Python (RTB) through ``Robot.from_rtb``:
scara's ``rnea`` equals RTB's own ``rne`` (its C code, and its Python code)
at random states, to 1e-9 relative. RTB is the independent peer here; scara
reads its robots by their attributes and never imports it."""

import numpy as np
import pytest

import scara
from conftest import assert_close, random_states

STATES = 25


def rne(robot, q, qd, qdd):
    return np.array([robot.rne(q[k], qd[k], qdd[k]) for k in range(len(q))])


def three_links(revolute, prismatic):
    """A 3-joint arm with every constant, inertia product and offset non-zero."""
    return [
        revolute(d=0.3, a=0.2, alpha=np.pi / 2, offset=0.1, m=2.0, r=[0.1, 0.02, -0.03],
                 I=[0.02, 0.03, 0.04, 0.001, 0.002, 0.003], qlim=[-2.0, 2.0]),
        prismatic(theta=0.4, a=0.1, alpha=-np.pi / 2, offset=0.2, m=1.5, r=[0.0, 0.1, 0.2], I=[0.05, 0.04, 0.03]),
        revolute(d=0.1, a=0.3, alpha=0.3, m=1.0, r=[0.1, 0.0, 0.0], I=np.diag([0.01, 0.02, 0.02])),
    ]


@pytest.mark.parametrize("mdh", [False, True], ids=["dh", "mdh"])
def test_a_toolbox_arm_has_the_toolboxs_inverse_dynamics(rtb, mdh, rng):
    if mdh:
        links = three_links(rtb.RevoluteMDH, rtb.PrismaticMDH)
    else:
        links = three_links(rtb.RevoluteDH, rtb.PrismaticDH)
    theirs = rtb.DHRobot(links, name="three")
    ours = scara.Robot.from_rtb(theirs)
    assert ours.convention == ("mdh" if mdh else "dh")
    assert ours.name == "three" and ours.joint_types == ["revolute", "prismatic", "revolute"]
    assert ours.joints[0].qlim == (-2.0, 2.0)
    q, qd, qdd = random_states(rng, ours, STATES)
    assert_close(ours.rnea(q, qd, qdd), rne(theirs, q, qd, qdd))
    assert_close(ours.rnea(q, qd, qdd), theirs.rne_python(q, qd, qdd))
    # The rows scara reads back are the toolbox's numbers.
    row = ours.joints[1].dh
    assert (row.theta, row.offset, row.a) == pytest.approx((0.4, 0.2, 0.1), abs=1e-15)


def test_a_toolbox_robots_base_and_gravity_are_kept(rtb, rng):
    sm = pytest.importorskip("spatialmath")
    theirs = rtb.DHRobot(three_links(rtb.RevoluteDH, rtb.PrismaticDH), base=sm.SE3.Rx(0.3) * sm.SE3(0.1, 0, 0.2),
                         gravity=[0.5, 0, -9.0])
    ours = scara.Robot.from_rtb(theirs)
    q, qd, qdd = random_states(rng, ours, STATES)
    assert_close(ours.rnea(q, qd, qdd), rne(theirs, q, qd, qdd))
    np.testing.assert_allclose(ours.tool_pose(q[0]), theirs.fkine(q[0]).A, atol=1e-12)


def test_not_a_toolbox_robot_is_a_type_error():
    with pytest.raises(TypeError, match="no links"):
        scara.Robot.from_rtb(object())


@pytest.mark.parametrize("model", ["Puma560", "Stanford"])
def test_the_literature_robots_with_their_drives_equal_the_toolboxs_rne(rtb, model, rng):
    """RTB's rne adds each joint's drive: G²Jm q̈ + G²B q̇ + |G|Tc± (its
    Coulomb term by the sign of q̇); the literature inertias that break the
    triangle inequality are computed as given."""
    theirs = getattr(rtb.models.DH, model)()
    with pytest.warns(Warning, match="triangle inequality"):
        ours = scara.Robot.from_rtb(theirs)
    with pytest.raises(scara.RobotError, match="triangle inequality"):
        scara.Robot.from_rtb(theirs, strict=True)
    q, qd, qdd = random_states(rng, ours, STATES)
    assert_close(ours.rnea(q, qd, qdd), rne(theirs, q, qd, qdd))
    assert_close(ours.rnea(q, qd, qdd), theirs.rne_python(q, qd, qdd))
    # Without friction, motor inertia kept: the toolbox's robot with no friction.
    bare = theirs.nofriction(coulomb=True, viscous=True)
    assert_close(ours.rnea(q, qd, qdd, friction=False), rne(bare, q, qd, qdd))
    for joint, link in zip(ours.joints, theirs.links):
        assert joint.gear_ratio == link.G and joint.motor_inertia == link.Jm
        assert joint.motor_viscous == link.B and joint.motor_coulomb == tuple(link.Tc)
