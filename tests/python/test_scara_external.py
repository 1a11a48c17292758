"""The robots users have (issue: literature parameters, drives, payloads,
wrenches, named frames), against independent peers:

- the Robotics Toolbox's Puma 560 with its motors and friction, written into
  a TOML robot file here from the Toolbox's own link attributes;
- Pinocchio's ``rnea`` with ``fext``, a payload body appended to Pinocchio's
  model, and the UR5's ``tool0`` frame from example-robot-data;
- and the identity τ = τ₀ − Jᵀw.
"""

import warnings

import numpy as np
import pytest

import scara
from conftest import UR5_URDF, assert_close, example_robot_data_urdf

STATES = 20


def ur5_urdf():
    return example_robot_data_urdf(UR5_URDF)


def states(rng, dof, n=STATES):
    return rng.uniform(-np.pi, np.pi, (n, dof)), rng.uniform(-2, 2, (n, dof)), rng.uniform(-3, 3, (n, dof))


# --- 1. literature parameters ---------------------------------------------------------------

TRIANGLE = "[[joints]]\nname = \"wrist\"\nmass = 1.0\ninertia = [1.0, 1.0, 5.0, 0, 0, 0]\n"


def test_an_inertia_no_rigid_body_has_warns_with_line_joint_and_moments_and_is_computed_as_given(tmp_path):
    path = tmp_path / "triangle.toml"
    path.write_text(TRIANGLE, encoding="utf-8")
    with pytest.warns(scara.PhysicalConsistencyWarning) as caught:
        robot = scara.Robot.from_toml(path)
    message = str(caught[0].message)
    for fragment in ["triangle.toml:4:11", 'joint "wrist"', "triangle inequality", "[1.0, 1.0, 5.0]"]:
        assert fragment in message, message
    # Izz = 5 kg·m² about the joint's z axis, as given.
    assert_close(robot.rnea([0.0], [0.0], [1.0]), [5.0])
    assert issubclass(scara.PhysicalConsistencyWarning, UserWarning)


@pytest.mark.parametrize("how", ["argument", "key"])
def test_strict_refuses_it(tmp_path, how):
    text = TRIANGLE if how == "argument" else "strict = true\n" + TRIANGLE
    path = tmp_path / "triangle.toml"
    path.write_text(text, encoding="utf-8")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(scara.RobotFileError, match="triangle inequality") as raised:
            scara.Robot.from_toml(path, strict=how == "argument")
    assert raised.value.line == (4 if how == "argument" else 5)
    assert raised.value.joint_name == "wrist"
    with pytest.raises(scara.RobotFileError, match="triangle inequality"):
        scara.Robot.from_toml_str(text, strict=True)


def test_clearly_impossible_inertias_stay_errors():
    for inertia in ["[1.0, 1.0, -5.0, 0, 0, 0]", "[1.0, 1.0, nan, 0, 0, 0]"]:
        with pytest.raises(scara.RobotFileError):
            scara.Robot.from_toml_str(f"[[joints]]\nmass = 1.0\ninertia = {inertia}\n")
    with pytest.raises(scara.RobotFileError, match="zero or positive"):
        scara.Robot.from_toml_str("[[joints]]\nmass = -1.0\n")


def test_the_built_in_puma_is_the_published_table_and_says_so():
    with pytest.warns(scara.PhysicalConsistencyWarning) as caught:
        puma = scara.Robot.puma560()
    said = " ".join(str(w.message) for w in caught)
    assert 'joint "waist"' in said and 'joint "elbow"' in said
    assert "0.0125" in said
    assert puma.joint_names == ["waist", "shoulder", "elbow", "wrist_roll", "wrist_bend", "flange"]


# --- 2. drives, against the Robotics Toolbox ------------------------------------------------

def toml_of_rtb(dh):
    """A TOML robot file of an RTB DHRobot's table, dynamics and drives, typed
    from its link attributes (a path independent of ``Robot.from_rtb``)."""
    lines = ['name = "from-rtb"', 'convention = "dh"', f"gravity = {list(map(float, dh.gravity))}"]
    for i, link in enumerate(dh.links):
        inertia = np.asarray(link.I, float)
        tc = [float(x) for x in np.ravel(link.Tc)]
        lines += [
            "[[joints]]",
            f'name = "j{i + 1}"',
            f"theta = {float(link.offset)!r}",
            f"d = {float(link.d)!r}",
            f"a = {float(link.a)!r}",
            f"alpha = {float(link.alpha)!r}",
            f"mass = {float(link.m)!r}",
            f"com = {[float(x) for x in link.r]}",
            "inertia = [{}, {}, {}, {}, {}, {}]".format(
                *(repr(float(v)) for v in (inertia[0, 0], inertia[1, 1], inertia[2, 2], inertia[0, 1], inertia[0, 2], inertia[1, 2]))
            ),
            f"gear_ratio = {float(link.G)!r}",
            f"motor_inertia = {float(link.Jm)!r}",
            f"motor_viscous = {float(link.B)!r}",
            f"motor_coulomb = [{tc[0]!r}, {tc[1]!r}]",
        ]
    return "\n".join(lines) + "\n"


def test_the_puma_with_motors_and_friction_equals_the_toolboxs_rne(rtb, rng):
    dh = rtb.models.DH.Puma560()
    with pytest.warns(scara.PhysicalConsistencyWarning):
        robot = scara.Robot.from_toml_str(toml_of_rtb(dh))
    q, qd, qdd = states(rng, 6)
    qd[0] = 0.0  # at rest: no Coulomb friction, in either
    qd[1, 2] = 0.0
    tau = robot.rnea(q, qd, qdd)
    for k in range(STATES):
        expected = dh.rne(q[k], qd[k], qdd[k])
        assert_close(tau[k], expected, rtol=1e-9)
    # Without friction, the motors' inertia stays: G²Jm q̈ on top of the rigid τ.
    rigid = scara.Robot.from_toml_str(toml_of_rtb(dh).replace("gear_ratio", "# gear_ratio").replace("motor_", "# motor_"))
    reflected = np.array([float(l.G) ** 2 * float(l.Jm) for l in dh.links])
    assert_close(robot.rnea(q, qd, qdd, friction=False), rigid.rnea(q, qd, qdd) + reflected * qdd, rtol=1e-12)
    assert_close(robot.mass_matrix(q[0]), rigid.mass_matrix(q[0]) + np.diag(reflected), rtol=1e-12)


def test_asymmetric_coulomb_and_the_drive_add_as_the_toolbox_writes_them():
    text = (
        "[[joints]]\nname = \"a\"\nviscous = 0.5\ncoulomb = [0.3, -0.2]\narmature = 0.01\n"
        "gear_ratio = -10.0\nmotor_inertia = 1e-4\nmotor_viscous = 2e-3\nmotor_coulomb = [0.01, -0.04]\n"
    )
    robot = scara.Robot.from_toml_str(text)
    for qd, coulomb in [(1.5, 0.3 + 10 * 0.01), (-1.5, -0.2 - 10 * 0.04), (0.0, 0.0)]:
        viscous = (0.5 + 100 * 2e-3) * qd
        inertia = (0.01 + 100 * 1e-4) * 2.0
        assert_close(robot.rnea([0.0], [qd], [2.0]), [viscous + coulomb + inertia], rtol=1e-12)
    with pytest.raises(scara.RobotFileError, match="must be zero or negative") as raised:
        scara.Robot.from_toml_str("[[joints]]\nname = \"a\"\ncoulomb = [0.3, 0.2]\n")
    assert raised.value.line == 3 and raised.value.joint_name == "a"


# --- 3. payloads and wrenches, against Pinocchio -------------------------------------------


def ur5_pair(pin):
    path = ur5_urdf()
    return scara.Robot.from_urdf(path), pin.buildModelFromUrdf(path), path


def test_the_default_tool_of_a_ur_arm_is_tool0_and_named_frames_are_pinocchios(pin, rng):
    robot, model, path = ur5_pair(pin)
    data = model.createData()
    q, _, _ = states(rng, 6, 8)
    tool0 = model.getFrameId("tool0")
    for k in range(len(q)):
        pin.framesForwardKinematics(model, data, q[k])
        pin.computeJointJacobians(model, data, q[k])
        expected_j = pin.getFrameJacobian(model, data, tool0, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
        assert_close(robot.forward_kinematics(q[k], frame="tool0"), data.oMf[tool0].homogeneous)
        for frame in [None, "tool", "tool0"]:
            assert_close(robot.jacobian(q[k], frame=frame), expected_j)
        assert_close(robot.tool_pose(q[k]), data.oMf[tool0].homogeneous)
        for name in ["ee_link", "wrist_3_link", "base_link", "shoulder_pan_joint"]:
            f = model.getFrameId(name)
            assert_close(robot.forward_kinematics(q[k], frame=name), data.oMf[f].homogeneous)
            assert_close(robot.jacobian(q[k], frame=name), pin.getFrameJacobian(model, data, f, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED))
    other = scara.Robot.from_urdf(path, tool="wrist_3_link")
    pin.framesForwardKinematics(model, data, q[0])
    assert_close(other.tool_pose(q[0]), data.oMf[model.getFrameId("wrist_3_link")].homogeneous)
    with pytest.raises(scara.FrameError, match="tool1"):
        robot.jacobian(q[0], frame="tool1")
    with pytest.raises(scara.RobotFileError, match="did you mean"):
        scara.Robot.from_urdf(path, tool="tool1")


def pin_force(pin, model, data, joint, world_wrench, point):
    """The wrench [f, m] (world axes, moment about `point`) as Pinocchio's
    fext of `joint`: in the joint's local frame, about its origin."""
    o = data.oMi[joint]
    f = np.asarray(world_wrench[:3], float)
    m = np.asarray(world_wrench[3:], float) + np.cross(point - o.translation, f)
    return pin.Force(o.rotation.T @ f, o.rotation.T @ m)


def test_tool_and_link_wrenches_equal_pinocchios_rnea_with_fext(pin, rng):
    robot, model, _ = ur5_pair(pin)
    data = model.createData()
    q, qd, qdd = states(rng, 6)
    tool_w = rng.uniform(-20, 20, (STATES, 6))
    link_w = rng.uniform(-20, 20, (STATES, 6, 6))
    tau_tool = robot.rnea(q, qd, qdd, friction=False, tool_wrench=tool_w)
    tau_links = robot.rnea(q, qd, qdd, friction=False, link_wrenches=link_w)
    tool0 = model.getFrameId("tool0")
    for k in range(STATES):
        pin.framesForwardKinematics(model, data, q[k])
        parent = model.frames[tool0].parentJoint
        fext = [pin.Force.Zero() for _ in range(model.njoints)]
        fext[parent] = pin_force(pin, model, data, parent, tool_w[k], data.oMf[tool0].translation)
        assert_close(tau_tool[k], pin.rnea(model, data, q[k], qd[k], qdd[k], fext), rtol=1e-9)
        pin.framesForwardKinematics(model, data, q[k])
        fext = [pin.Force.Zero()] + [
            pin_force(pin, model, data, i + 1, link_w[k, i], data.oMi[i + 1].translation) for i in range(6)
        ]
        assert_close(tau_links[k], pin.rnea(model, data, q[k], qd[k], qdd[k], fext), rtol=1e-9)
    # τ = τ₀ − Jᵀw, one state, one wrench for all.
    w = tool_w[0]
    expected = robot.rnea(q[0], qd[0], qdd[0]) - robot.jacobian(q[0]).T @ w
    assert_close(robot.rnea(q[0], qd[0], qdd[0], tool_wrench=w), expected, rtol=1e-10)
    assert_close(robot.rnea(q, qd, qdd, tool_wrench=w)[3], robot.rnea(q[3], qd[3], qdd[3], tool_wrench=w))


def test_wrench_arguments_are_checked():
    robot = scara.Robot.seed_scara()
    s = robot.state
    with pytest.raises(scara.DimensionError, match="tool_wrench"):
        robot.rnea(*s, tool_wrench=[1.0, 2.0, 3.0])
    with pytest.raises(scara.DimensionError, match="link_wrenches"):
        robot.rnea(*s, link_wrenches=np.zeros((2, 6)))
    with pytest.raises(scara.DimensionError, match="tool_wrench"):
        robot.rnea(*s, tool_wrench=np.zeros((4, 6)))
    with pytest.raises(scara.NumericalError, match="tool_wrench"):
        robot.rnea(*s, tool_wrench=[0, 0, np.nan, 0, 0, 0])


def test_a_payload_equals_a_body_appended_to_pinocchios_model(pin, rng):
    robot, model, _ = ur5_pair(pin)
    mass, com, inertia = 3.5, np.array([0.01, -0.02, 0.08]), np.array([0.02, 0.03, 0.015, 0.001, -0.002, 0.0005])
    loaded = robot.with_payload(mass, tuple(com), tuple(inertia))
    assert loaded.payload[0] == mass and robot.payload[0] == 0.0
    tool0 = model.frames[model.getFrameId("tool0")]
    i = inertia
    tensor = np.array([[i[0], i[3], i[4]], [i[3], i[1], i[5]], [i[4], i[5], i[2]]])
    model.appendBodyToJoint(tool0.parentJoint, pin.Inertia(mass, com, tensor), tool0.placement)
    data = model.createData()
    q, qd, qdd = states(rng, 6)
    tau = loaded.rnea(q, qd, qdd, friction=False)
    tau_lagrange = loaded.lagrange(q, qd, qdd, friction=False)
    m = loaded.mass_matrix(q)
    for k in range(STATES):
        assert_close(tau[k], pin.rnea(model, data, q[k], qd[k], qdd[k]))
        assert_close(tau_lagrange[k], pin.rnea(model, data, q[k], qd[k], qdd[k]))
        ref = pin.crba(model, data, q[k])
        assert_close(m[k], np.triu(ref) + np.triu(ref, 1).T)
    assert_close(loaded.forward_dynamics(q, qd, tau, friction=False), qdd, rtol=1e-8)
    assert_close(loaded.with_payload(0.0).rnea(q, qd, qdd), robot.rnea(q, qd, qdd), rtol=0)
    with pytest.raises(scara.RobotError, match="payload"):
        robot.with_payload(-1.0)


def test_the_readmes_example_of_payloads_wrenches_and_frames_runs():
    import pathlib

    readme = pathlib.Path(__file__).resolve().parents[2] / "crates" / "scara-py" / "README.md"
    text = readme.read_text(encoding="utf-8")
    section = text[text.index("## Payloads, wrenches and named frames") :]
    code = section[section.index("```python") + len("```python") : section.index("```", section.index("```python") + 9)]
    exec(compile(code.replace('"ur5_robot.urdf"', repr(ur5_urdf())), "README.md", "exec"), {})


def test_payloads_tools_and_named_frames_survive_pickling_and_the_toml_writer(rng):
    import pickle

    path = ur5_urdf()
    robot = scara.Robot.from_urdf(path, tool="wrist_3_link").with_payload(1.5, (0.0, 0.02, 0.05), (0.01, 0.02, 0.01, 0, 0, 0))
    q, qd, qdd = states(rng, 6, 4)
    back = pickle.loads(pickle.dumps(robot))
    assert back == robot
    np.testing.assert_array_equal(back.rnea(q, qd, qdd), robot.rnea(q, qd, qdd))
    np.testing.assert_array_equal(back.jacobian(q, frame="ee_link"), robot.jacobian(q, frame="ee_link"))
    np.testing.assert_array_equal(back.tool_pose(q), robot.tool_pose(q))
    written = scara.Robot.from_toml_str(robot.to_toml())
    assert_close(written.rnea(q, qd, qdd), robot.rnea(q, qd, qdd), rtol=1e-12)
    assert_close(written.tool_pose(q), robot.tool_pose(q), rtol=1e-12)
