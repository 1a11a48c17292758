"""MuJoCo's MJCF models read by scara, each checked against MuJoCo's own
compiled model: its joints, limits, armature and damping, its gravity, and
its inverse dynamics (``mj_inverse``), which is what every mass, inertia,
orientation and axis of the model comes down to.

MuJoCo's ``qfrc_inverse`` is M(q)·q̈ + c(q, q̇) − passive − constraint forces:
with the constraints disabled and damping and friction zero it is scara's
rigid RNEA (armature included); with damping on, the difference is MuJoCo's
passive force ``qfrc_passive`` = −b·q̇, scara's viscous friction."""

import pathlib
import pickle
import warnings
import xml.etree.ElementTree as ET

import numpy as np
import pytest

import scara
from conftest import UR5_URDF, assert_close, example_robot_data_urdf

PANDA_URDF = "panda_description/urdf/panda.urdf"


@pytest.fixture
def mujoco():
    """MuJoCo, whose compiler and inverse dynamics are the reference."""
    return pytest.importorskip("mujoco")


def rigid(mujoco, model):
    """The model with what scara's rigid RNEA leaves out taken away: the
    constraints (joint limits, frictionloss) disabled, damping and springs zero."""
    model.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_CONSTRAINT
    model.dof_damping[:] = 0
    model.jnt_stiffness[:] = 0
    return model


def mujoco_inverse(mujoco, model, q, qd, qdd, passive=False):
    """MuJoCo's qfrc_inverse (or with passive, its qfrc_passive) at each state."""
    data = mujoco.MjData(model)
    out = np.empty_like(q)
    for k in range(len(q)):
        data.qpos[:], data.qvel[:], data.qacc[:] = q[k], qd[k], qdd[k]
        mujoco.mj_inverse(model, data)
        out[k] = data.qfrc_passive if passive else data.qfrc_inverse
    return out


def states(rng, n, dof):
    return rng.uniform(-np.pi, np.pi, (n, dof)), rng.uniform(-2, 2, (n, dof)), rng.uniform(-3, 3, (n, dof))


def compiled_urdf(mujoco, urdf, tmp_path, mimic=False):
    """example-robot-data's URDF compiled by MuJoCo (its meshes, which
    MuJoCo cannot find here, stripped) and saved by mj_saveLastXML; without
    mimic, its <mimic> elements (which MuJoCo makes equality constraints)
    stripped too."""
    root = ET.parse(urdf).getroot()
    for link in root.iter("link"):
        for tag in ("visual", "collision"):
            for element in link.findall(tag):
                link.remove(element)
    for joint in root.iter("joint"):
        for element in [] if mimic else joint.findall("mimic"):
            joint.remove(element)
    model = mujoco.MjModel.from_xml_string(ET.tostring(root, encoding="unicode"))
    path = tmp_path / "model.xml"
    mujoco.mj_saveLastXML(str(path), model)
    return path


def check_against_mujoco(mujoco, path, rng, n=40):
    """scara's robot of the MJCF at path against MuJoCo's model of it."""
    robot = scara.Robot.from_mjcf(path)
    model = mujoco.MjModel.from_xml_path(str(path))
    assert robot.dof == model.nv == model.njnt
    assert robot.joint_names == [model.joint(i).name for i in range(model.njnt)]
    assert_close(robot.gravity, model.opt.gravity, rtol=1e-15)
    for i, joint in enumerate(robot.joints):
        assert joint.type == ("revolute" if model.jnt_type[i] == mujoco.mjtJoint.mjJNT_HINGE else "prismatic")
        assert joint.armature == model.dof_armature[i]
        assert joint.viscous == model.dof_damping[i]
        assert joint.coulomb[0] == model.dof_frictionloss[i]
        if model.jnt_limited[i]:
            assert joint.qlim == pytest.approx(tuple(model.jnt_range[i]), abs=1e-15)
        else:
            assert joint.qlim is None
    assert sum(link.mass for link in robot.links) == pytest.approx(float(np.sum(model.body_mass)), rel=1e-13)
    check_inertias(mujoco, robot, model)
    q, qd, qdd = states(rng, n, robot.dof)
    assert_close(robot.rnea(q, qd, qdd, friction=False), mujoco_inverse(mujoco, rigid(mujoco, model), q, qd, qdd))
    return robot, model


def check_inertias(mujoco, robot, model):
    """Each body's mass, centre of mass and inertia in its frame, MuJoCo's
    body_mass, body_ipos and body_iquat·body_inertia, on the link of the
    body's last joint (bodies without joints, welded to theirs, aside)."""
    welded = {model.body_parentid[b] for b in range(1, model.nbody) if model.body_jntnum[b] == 0}
    for b in range(1, model.nbody):
        if model.body_jntnum[b] == 0 or b in welded:
            continue
        link = robot.joints[model.body_jntadr[b] + model.body_jntnum[b] - 1].link
        rotation = np.empty(9)
        mujoco.mju_quat2Mat(rotation, model.body_iquat[b])
        rotation = rotation.reshape(3, 3)
        assert link.mass == pytest.approx(model.body_mass[b], rel=1e-12)
        assert_close(link.com, model.body_ipos[b], rtol=1e-12)
        assert_close(link.inertia, rotation @ np.diag(model.body_inertia[b]) @ rotation.T, rtol=1e-9)


@pytest.mark.parametrize("suffix", [UR5_URDF, PANDA_URDF])
def test_example_robot_data_compiled_by_mujoco_has_mujocos_inverse_dynamics(mujoco, rng, tmp_path, suffix):
    path = compiled_urdf(mujoco, example_robot_data_urdf(suffix), tmp_path)
    robot, _ = check_against_mujoco(mujoco, path, rng)
    # The same file through the loader's detection by its root element.
    assert scara.Robot.from_urdf(path).joint_names == robot.joint_names
    assert pickle.loads(pickle.dumps(robot)) == robot


def test_an_equality_constraint_mujoco_makes_of_a_mimic_joint_is_refused(mujoco, tmp_path):
    path = compiled_urdf(mujoco, example_robot_data_urdf(PANDA_URDF), tmp_path, mimic=True)
    with pytest.raises(scara.RobotFileError, match=r"<equality><joint> is not supported") as error:
        scara.Robot.from_mjcf(path)
    assert error.value.line is not None


@pytest.mark.parametrize("suffix", [UR5_URDF, PANDA_URDF])
def test_damping_is_mujocos_passive_force(mujoco, rng, tmp_path, suffix):
    path = compiled_urdf(mujoco, example_robot_data_urdf(suffix), tmp_path)
    root = ET.parse(path).getroot()
    for k, joint in enumerate(root.iter("joint")):
        joint.set("damping", str(0.25 * (k + 1)))
        joint.attrib.pop("frictionloss", None)
    ET.ElementTree(root).write(path)
    robot = scara.Robot.from_mjcf(path)
    model = mujoco.MjModel.from_xml_path(str(path))
    assert [j.viscous for j in robot.joints] == list(model.dof_damping)
    q, qd, qdd = states(rng, 30, robot.dof)
    friction = robot.rnea(q, qd, qdd) - robot.rnea(q, qd, qdd, friction=False)
    assert_close(friction, -mujoco_inverse(mujoco, model, q, qd, qdd, passive=True))
    assert np.abs(friction).max() > 0.1


ARM = """
<mujoco model="{name}">
  {compiler}
  {defaults}
  <worldbody>
    <body name="upper" pos="0.1 0 0.3" {upper}>
      <joint name="shoulder" {shoulder}/>
      {upper_mass}
      <body name="fore" pos="0 0.2 0.4" {fore}>
        <joint name="elbow" {elbow}/>
        {fore_mass}
        <site name="tip" pos="0.3 0.1 0" euler="10 20 30"/>
      </body>
    </body>
  </worldbody>
  {actuators}
</mujoco>
"""

GEOMS = '<geom type="capsule" size="0.05 0.2" pos="0 0 0.1" euler="30 0 10"/><geom type="box" size="0.1 0.05 0.02" pos="0.1 0 0"/>'
INERTIAL = '<inertial pos="0.05 0.02 0.1" quat="0.9 0.1 0.3 0.2" mass="2.5" diaginertia="0.03 0.02 0.015"/>'


def arm(**parts):
    base = dict(
        name="arm",
        compiler="",
        defaults="",
        upper="",
        fore="",
        shoulder='axis="0 1 0"',
        elbow='axis="1 0 1"',
        upper_mass=INERTIAL,
        fore_mass=GEOMS,
        actuators="",
    )
    base.update(parts)
    return ARM.format(**base)


# One model per rule of MuJoCo's compiler and defaults, each checked against
# MuJoCo's own compilation of it.
MODELS = {
    "degrees by default": arm(shoulder='axis="0 1 0" range="-90 120" ref="15"'),
    "radians": arm(compiler='<compiler angle="radian"/>', shoulder='axis="0 1 0" range="-1.5 2" ref="0.3"'),
    "euler sequences": arm(compiler='<compiler eulerseq="zYx"/>', upper='euler="20 -35 50"', fore='euler="5 60 -10"'),
    "extrinsic euler": arm(compiler='<compiler eulerseq="XYZ" angle="radian"/>', upper='euler="0.4 -0.7 1.1"'),
    "quat": arm(upper='quat="0.8 0.2 -0.4 0.3"'),
    "axisangle": arm(upper='axisangle="1 2 -0.5 75"', fore='axisangle="0 0 1 -30"'),
    "xyaxes": arm(upper='xyaxes="0 1 0 -1 0.2 0"', fore='xyaxes="1 1 0 0 1 1"'),
    "zaxis": arm(upper='zaxis="1 1 1"', fore='zaxis="0 0 -1"'),
    "autolimits off": arm(compiler='<compiler autolimits="false"/>', shoulder='axis="0 1 0" limited="true" range="-30 60"'),
    "limited false": arm(shoulder='axis="0 1 0" limited="false" range="-30 60"'),
    "inertia from geoms always": arm(compiler='<compiler inertiafromgeom="true"/>', upper_mass=INERTIAL + GEOMS),
    # MuJoCo refuses a moving body without mass: a welded one shows the rule.
    "inertia from geoms never": arm(
        compiler='<compiler inertiafromgeom="false"/>',
        fore_mass=GEOMS + INERTIAL + '<body name="hand" pos="0.3 0 0"><geom type="sphere" size="0.05"/></body>',
    ),
    "geom mass and density": arm(
        fore_mass='<geom type="cylinder" size="0.04 0.15" mass="1.2" zaxis="1 0 0"/>'
        '<geom type="ellipsoid" size="0.03 0.05 0.08" density="2700" pos="0 0.1 0"/>'
        '<geom type="sphere" size="0.06" density="500" pos="0.2 0 0"/>'
    ),
    "fromto": arm(
        fore_mass='<geom type="capsule" size="0.03" fromto="0 0 0 0.3 0.1 0.05"/>'
        '<geom type="box" size="0.02" fromto="0 0 0 0 0.2 0.1"/>'
        '<geom type="cylinder" size="0.02" fromto="0.1 0 0 0.1 0 0.3"/>'
    ),
    "fullinertia": arm(fore_mass='<inertial pos="0.05 0 0.1" mass="2" fullinertia="0.04 0.03 0.02 0.003 -0.002 0.001"/>'),
    "boundmass and boundinertia": arm(
        compiler='<compiler boundmass="0.7" boundinertia="0.004"/>',
        upper_mass='<inertial pos="0 0 0.1" mass="0.2" diaginertia="0.02 0.001 0.02"/>',
    ),
    "balanceinertia": arm(
        compiler='<compiler balanceinertia="true"/>',
        upper_mass='<inertial pos="0 0 0.1" mass="1" diaginertia="0.01 0.01 0.05"/>',
    ),
    "settotalmass": arm(compiler='<compiler settotalmass="7"/>'),
    "inertiagrouprange": arm(
        compiler='<compiler inertiagrouprange="0 2"/>',
        fore_mass=GEOMS + '<geom type="sphere" size="0.3" group="3"/>',
    ),
    "nested defaults and childclass": arm(
        defaults='<default><joint damping="0.3" armature="0.01"/><geom density="800"/>'
        '<default class="heavy"><geom density="7800"/><joint frictionloss="0.2"/>'
        '<default class="stiff"><joint damping="2" axis="1 0 0"/></default></default></default>',
        fore='childclass="heavy"',
        elbow='class="stiff"',
    ),
    "class on a geom": arm(
        defaults='<default><default class="light"><geom density="100" type="box" size="0.1 0.1 0.1"/></default></default>',
        fore_mass='<geom class="light"/><geom class="light" pos="0 0 0.2" size="0.05 0.05 0.05"/>',
    ),
    "joint pos and ref on a slide": arm(
        shoulder='type="slide" axis="0 0.6 0.8" range="-0.2 0.5" ref="0.1" pos="0.1 0.2 0"',
        elbow='axis="0 0 1" pos="0.05 -0.1 0.2" ref="20"',
    ),
    "two joints in a body": arm(elbow='axis="1 0 0" pos="0 0 0.1"/><joint name="wrist" axis="0 1 0.5" pos="0.1 0 0" ref="10"'),
    "armature, damping, frictionloss": arm(shoulder='axis="0 1 0" armature="0.05" damping="1.5" frictionloss="0.4"'),
    "frames": arm(
        elbow='axis="1 0 0"/><frame pos="0 0.1 0" zaxis="1 0 1"><joint name="wrist" axis="0 1 1" pos="0.1 0 0"/>'
        '</frame><site name="mid"',
        fore_mass='<frame pos="0.1 0 0" euler="0 30 0"><geom type="box" size="0.1 0.02 0.03"/>'
        '<frame euler="20 0 0"><geom type="capsule" size="0.02 0.1"/></frame></frame>',
    ),
    "a site along a segment": arm(fore_mass=GEOMS + '<site name="along" type="capsule" size="0.01" fromto="0 0.1 0 0.2 0 0.3"/>'),
    "geom pose from defaults": arm(
        defaults='<default><default class="offset">'
        '<geom pos="0.1 0 0" euler="0 45 0" type="box" size="0.1 0.02 0.05"/></default></default>',
        fore_mass='<geom class="offset"/><geom class="offset" pos="0 0.1 0"/><geom class="offset" quat="1 1 0 0"/>',
    ),
    "option gravity": arm(compiler='<option gravity="0.5 -1 -3.7"/>'),
    "a welded body": arm(
        fore_mass=GEOMS + '<body name="hand" pos="0.3 0 0" euler="0 90 0"><geom type="sphere" size="0.05" pos="0.05 0 0"/></body>'
    ),
}


def test_the_example_model_is_mujocos(mujoco, rng):
    example = pathlib.Path(__file__).resolve().parents[2] / "examples" / "arm.xml"
    robot, model = check_against_mujoco(mujoco, example, rng)
    assert [j.gear_ratio for j in robot.joints][:3] == list(model.actuator_gear[:, 0])


@pytest.mark.parametrize("name", MODELS)
def test_hand_written_models_are_mujocos(mujoco, rng, tmp_path, name):
    path = tmp_path / "arm.xml"
    path.write_text(MODELS[name])
    robot, model = check_against_mujoco(mujoco, path, rng)
    # Each site is a named frame where MuJoCo puts it, each body's frame too.
    q = rng.uniform(-1, 1, robot.dof)
    data = mujoco.MjData(model)
    data.qpos[:] = q
    mujoco.mj_kinematics(model, data)
    sites = [data.site(k) for k in range(model.nsite)]
    bodies = [data.body(k) for k in range(1, model.nbody)]
    for placed in sites + bodies:
        pose = robot.forward_kinematics(q, placed.name)
        assert_close(pose[:3, 3], placed.xpos)
        assert_close(pose[:3, :3], placed.xmat.reshape(3, 3))


def test_motor_gear_and_ranges_are_the_drive_and_effort_limit(mujoco, tmp_path):
    path = tmp_path / "arm.xml"
    path.write_text(
        arm(
            shoulder='axis="0 1 0" actuatorfrcrange="-40 40"',
            actuators='<actuator><motor joint="shoulder" gear="50" ctrlrange="-1 1" forcerange="-0.5 0.5"/>'
            '<motor joint="elbow" gear="-20" ctrlrange="-2 2"/></actuator>',
        )
    )
    robot = scara.Robot.from_mjcf(path)
    model = mujoco.MjModel.from_xml_path(str(path))
    assert [j.gear_ratio for j in robot.joints] == [model.actuator_gear[0, 0], model.actuator_gear[1, 0]]
    # 50 × min(1, 0.5) = 25 N·m below the joint's own 40; 20 × 2 = 40 N·m.
    assert [j.effort_limit for j in robot.joints] == [25.0, 40.0]


HOSTILE = {
    "NaN": (arm(fore_mass='<geom size="0.1" pos="0 nan 0"/>'), r"`nan` is not a finite number", "pos"),
    "entities": (
        '<!DOCTYPE mujoco [<!ENTITY a "ha"><!ENTITY b "&a;&a;&a;&a;">]>' + arm(name="&b;"),
        r"it has a DTD",
        None,
    ),
    "include out of the folder": (
        arm(compiler='<include file="../elsewhere.xml"/>'),
        r"lies outside the model's folder",
        "include",
    ),
    "include by an absolute path": (arm(compiler='<include file="/etc/passwd"/>'), r"outside the model's folder", "include"),
    "a ball joint": (arm(elbow='type="ball"'), r"a ball joint is not supported", "type"),
    "a tendon": (arm(actuators='<tendon><fixed><joint joint="elbow" coef="1"/></fixed></tendon>'), r"tendons", "tendon"),
}


@pytest.mark.parametrize("name", HOSTILE)
def test_hostile_models_are_errors_at_their_line(tmp_path, name):
    text, message, quantity = HOSTILE[name]
    path = tmp_path / "models" / "arm.xml"
    path.parent.mkdir()
    path.write_text(text)
    (tmp_path / "elsewhere.xml").write_text("<mujoco/>")
    with pytest.raises(scara.RobotFileError, match=message) as error:
        scara.Robot.from_mjcf(path)
    assert error.value.file == str(path)
    assert error.value.line is not None
    assert error.value.quantity == quantity


def test_deep_and_huge_models_are_refused_or_read_without_recursion(tmp_path):
    path = tmp_path / "arm.xml"
    deep = 30000
    path.write_text(arm(fore_mass=GEOMS + '<body><geom size="0.1"/>' * deep + "</body>" * deep))
    assert scara.Robot.from_mjcf(path).dof == 2
    path.write_text(arm(fore_mass=GEOMS + "<!--" + "x" * (4 << 20) + "-->"))
    with pytest.raises(scara.RobotFileError, match="too large"):
        scara.Robot.from_mjcf(path)


def test_degrees_where_radians_were_meant_warn(tmp_path):
    path = tmp_path / "arm.xml"
    path.write_text(arm(compiler='<compiler angle="radian"/>', shoulder='axis="0 1 0" range="-170 170"'))
    with pytest.warns(UserWarning, match=r'joint "shoulder": its range -170 170 is past a full turn in radians'):
        robot = scara.Robot.from_mjcf(path)
    assert robot.joints[0].qlim == (-170.0, 170.0)


# scara's export: `Robot.to_mjcf()`, checked in MuJoCo's compiled model.

EXAMPLES = pathlib.Path(__file__).resolve().parents[2] / "examples"


def exported(robot, path):
    """robot.to_mjcf() written to path, with the warnings it raised."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        text = robot.to_mjcf()
    path.write_text(text)
    return text, [str(w.message) for w in caught]


def source(name):
    """A robot of examples/ or example-robot-data, by name."""
    if name in ("ur5", "panda"):
        return scara.Robot.from_urdf(example_robot_data_urdf(UR5_URDF if name == "ur5" else PANDA_URDF))
    path = EXAMPLES / name
    return scara.Robot.from_mjcf(path) if path.suffix == ".xml" else scara.Robot.from_toml(path)


def assert_rnea_is_mujocos(mujoco, robot, model, rng, n=40):
    """scara's rigid RNEA of robot is MuJoCo's mj_inverse of model at random states."""
    q, qd, qdd = states(rng, n, robot.dof)
    assert_close(robot.rnea(q, qd, qdd, friction=False), mujoco_inverse(mujoco, rigid(mujoco, model), q, qd, qdd))


@pytest.mark.parametrize("name", ["ur5", "panda", "scara.toml", "puma560.toml", "arm_mdh.toml", "arm.xml"])
def test_an_export_loads_in_mujoco_with_scaras_inverse_dynamics(mujoco, rng, tmp_path, name):
    robot = source(name)
    path = tmp_path / "exported.xml"
    _, said = exported(robot, path)
    model = mujoco.MjModel.from_xml_path(str(path))
    assert [model.joint(i).name for i in range(model.njnt)] == robot.joint_names
    assert_close(model.opt.gravity, robot.gravity, rtol=1e-15)
    back = scara.Robot.from_mjcf(path)
    # The file is the model MuJoCo compiles, whatever MuJoCo had to change.
    assert_rnea_is_mujocos(mujoco, back, model, rng)
    balanced = [w for w in said if "balanceinertia" in w]
    if name == "puma560.toml":
        # Two of the published inertias are no rigid body's: MuJoCo refuses
        # them, and the model says to balance them, which changes the robot.
        assert len(balanced) == 1 and '"waist"' in balanced[0] and '"elbow"' in balanced[0], said
        return
    assert not balanced, said
    assert_rnea_is_mujocos(mujoco, robot, model, rng)


@pytest.mark.parametrize("name", ["ur5", "panda", "arm_mdh.toml"])
def test_an_exports_damping_is_mujocos_passive_force(mujoco, rng, tmp_path, name):
    robot = source(name)
    for k in range(robot.dof):
        robot = robot.replace_joint(k, viscous=0.25 * (k + 1), coulomb=0.0)
    path = tmp_path / "damped.xml"
    exported(robot, path)
    model = mujoco.MjModel.from_xml_path(str(path))
    assert list(model.dof_damping) == [0.25 * (k + 1) for k in range(robot.dof)]
    q, qd, qdd = states(rng, 30, robot.dof)
    friction = robot.rnea(q, qd, qdd) - robot.rnea(q, qd, qdd, friction=False)
    assert_close(friction, -mujoco_inverse(mujoco, model, q, qd, qdd, passive=True))
    assert np.abs(friction).max() > 0.1


def saved_by_mujoco(mujoco, name, tmp_path):
    """A model as MuJoCo writes one: example-robot-data's compiled and saved, or examples/arm.xml."""
    if name == "arm.xml":
        return EXAMPLES / name
    return compiled_urdf(mujoco, example_robot_data_urdf(UR5_URDF if name == "ur5" else PANDA_URDF), tmp_path)


@pytest.mark.parametrize("name", ["ur5", "panda", "arm.xml"])
def test_mjcf_through_scara_and_back_is_the_same_robot_bit_for_bit(mujoco, rng, tmp_path, name):
    first = scara.Robot.from_mjcf(saved_by_mujoco(mujoco, name, tmp_path))
    text, _ = exported(first, tmp_path / "first.xml")
    second = scara.Robot.from_mjcf(tmp_path / "first.xml")
    again, _ = exported(second, tmp_path / "second.xml")
    # A model scara wrote writes again as the same text, and reads as the same robot.
    assert again == text
    assert scara.Robot.from_mjcf(tmp_path / "second.xml") == second
    # Every number, the joints' frames, links, limits, friction, drives, the frames and names.
    assert second == first
    assert second.to_toml() == first.to_toml()


DRIVEN = """
name = "driven"
angles = "rad"
gravity = [0.5, -0.2, -9.7]
base = { xyz = [0.1, -0.2, 0.3], rpy = [0.2, -0.1, 0.4] }
tool = { xyz = [0.05, 0, 0.12], rpy = [0, 0.3, 0] }

[[joints]]
name = "slew"
d = 0.4
a = 0.1
alpha = 1.5707963267948966
mass = 3.0
com = [-0.05, 0.0, 0.02]
inertia = [0.02, 0.03, 0.025, 0.001, -0.002, 0.0005]
limits = [-2.5, 2.0]
effort_limit = 120.0
armature = 0.01
viscous = 0.3
coulomb = [0.4, -0.2]
gear_ratio = 50.0
motor_inertia = 2e-5
motor_viscous = 1e-4

[[joints]]
name = "lift"
type = "prismatic"
theta = 0.3
a = 0.25
mass = 1.5
com = [-0.1, 0.0, 0.0]
inertia = [0.004, 0.006, 0.005, 0.0, 0.0, 0.0]
limits = [0.0, 0.4]
effort_limit = 300.0
velocity_limit = 0.5
gear_ratio = -7.0
"""


def test_armature_limits_motors_and_sites_are_in_mujocos_model(mujoco, rng, tmp_path):
    robot = scara.Robot.from_toml_str(DRIVEN)
    path = tmp_path / "driven.xml"
    _, said = exported(robot, path)
    model = mujoco.MjModel.from_xml_path(str(path))
    joints = robot.joints
    # The armature scara's mass matrix counts: the joint's own and the drive's G²·Jm.
    assert list(model.dof_armature) == [0.01 + 50.0**2 * 2e-5, 0.0]
    assert list(model.dof_damping) == [0.3 + 50.0**2 * 1e-4, 0.0]
    # Asymmetric Coulomb friction: its symmetric part, and a warning.
    assert list(model.dof_frictionloss) == [(0.4 - -0.2) / 2, 0.0]
    assert any("[0.4, -0.2]" in w and "symmetric part" in w for w in said), said
    assert any("velocity limits" in w and '"lift"' in w for w in said), said
    assert any("folded into the joint's" in w and '"slew"' in w for w in said), said
    assert [tuple(r) for r in model.jnt_range] == [joint.qlim for joint in joints]
    assert list(model.jnt_limited) == [1, 1]
    # The effort limit at the joint, and through the gear at the motor.
    assert [tuple(r) for r in model.jnt_actfrcrange] == [(-120.0, 120.0), (-300.0, 300.0)]
    assert list(model.actuator_gear[:, 0]) == [50.0, -7.0]
    bound = model.actuator_forcerange[:, 1] * np.abs(model.actuator_gear[:, 0])
    assert_close(bound, [120.0, 300.0], rtol=1e-15)
    assert np.all(bound >= [120.0, 300.0])
    assert list(model.actuator_ctrlrange[:, 1]) == list(model.actuator_forcerange[:, 1])
    # The tool as a site where scara puts it, the base folded into the bodies.
    data = mujoco.MjData(model)
    for q in rng.uniform(-0.4, 0.4, (5, 2)) + [0, 0.2]:
        data.qpos[:] = q
        mujoco.mj_kinematics(model, data)
        tool = robot.tool_pose(q)
        assert_close(data.site("tool").xpos, tool[:3, 3], rtol=1e-12)
        assert_close(data.site("tool").xmat.reshape(3, 3), tool[:3, :3], rtol=1e-12)
    # And the robot it reads back as does what the robot does.
    back = scara.Robot.from_mjcf(path)
    q, qd, qdd = states(rng, 20, 2)
    assert_close(back.rnea(q, qd, qdd, friction=False), robot.rnea(q, qd, qdd, friction=False), rtol=1e-12)
    assert_rnea_is_mujocos(mujoco, robot, model, rng)


def test_sites_of_a_model_are_sites_of_its_export(mujoco, rng, tmp_path):
    path = tmp_path / "arm.xml"
    path.write_text(MODELS[next(iter(MODELS))])
    robot = scara.Robot.from_mjcf(path)
    exported(robot, tmp_path / "exported.xml")
    original = mujoco.MjModel.from_xml_path(str(path))
    model = mujoco.MjModel.from_xml_path(str(tmp_path / "exported.xml"))
    names = {original.site(k).name for k in range(original.nsite)}
    assert names <= {model.site(k).name for k in range(model.nsite)}
    a, b = mujoco.MjData(original), mujoco.MjData(model)
    for q in rng.uniform(-1, 1, (5, robot.dof)):
        for model_, data in ((original, a), (model, b)):
            data.qpos[:] = q
            mujoco.mj_kinematics(model_, data)
        for name in names:
            assert_close(b.site(name).xpos, a.site(name).xpos, rtol=1e-12)
            assert_close(b.site(name).xmat, a.site(name).xmat, rtol=1e-12)
