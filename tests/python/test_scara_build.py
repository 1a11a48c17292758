"""Robots built and read in Python: DH rows, shapes, views of the parameters,
changed copies, the table, and the robot files written back. Each is checked
against an independent truth: the seed's figures, the robot files' own
loader, round trips, and identities of the dynamics (τ is linear in a link's
mass; friction adds b·q̇)."""

import pathlib
import pickle
import warnings

import numpy as np
import pytest

import scara
from conftest import assert_close, random_states

ROOT = pathlib.Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"
SEED_STATE = ([0, 0, 0.5], [0.5, 0.25, 0.125], [1, 1, 1])


def seed_rows():
    """The seed SCARA as rows: two 1 m, 1 kg rods and a 0.5 kg, 1 m quill."""
    arm = scara.rod(1.0, 1.0, axis="x", com=(-0.5, 0, 0))
    return [
        scara.Revolute(a=1.0, alpha=np.pi, inertia=arm),
        scara.Revolute(a=1.0, inertia=arm),
        scara.Prismatic(inertia=scara.rod(0.5, 1.0)),
    ]


def same_dynamics(a, b, rng, n=20, rtol=1e-12, frames=True):
    """The same τ, mass matrix and tool pose (and link frames, if `frames`)."""
    q, qd, qdd = random_states(rng, a, n)
    assert_close(a.rnea(q, qd, qdd), b.rnea(q, qd, qdd), rtol)
    assert_close(a.mass_matrix(q), b.mass_matrix(q), rtol)
    assert_close(a.tool_pose(q), b.tool_pose(q), rtol)
    if frames:
        assert_close(a.forward_kinematics(q), b.forward_kinematics(q), rtol)


def test_the_seed_built_from_rows_gives_the_seeds_figures(rng):
    robot = scara.Robot.dh(seed_rows(), name="built")
    assert_close(robot.rnea(*SEED_STATE), [17 / 6, -1.0, 0.5 - 0.5 * 9.81], 1e-12)
    same_dynamics(robot, scara.Robot.seed_scara(), rng)
    assert robot.name == "built" and robot.joint_names == ["j1", "j2", "j3"]
    assert robot.joint_types == ["revolute", "revolute", "prismatic"]
    assert robot.convention == "dh"


def test_rows_take_the_robotics_toolboxs_spellings_too():
    inertia = [0.02, 0.03, 0.04, 0.001, 0.002, 0.003]
    ours = scara.Revolute(d=0.3, mass=2.0, com=(0.1, 0.0, 0.2), inertia=inertia)
    theirs = scara.Revolute(d=0.3, m=2.0, r=(0.1, 0.0, 0.2), I=inertia)
    assert ours == theirs
    with pytest.raises(TypeError, match="both mass and m"):
        scara.Revolute(mass=1.0, m=1.0)
    with pytest.raises(TypeError, match='unexpected keyword argument "mas".*mass \\(m\\)'):
        scara.Revolute(mas=1.0)


def test_an_inertia_is_a_matrix_six_components_or_three_moments():
    full = np.array([[0.02, 0.001, 0.002], [0.001, 0.03, 0.003], [0.002, 0.003, 0.04]])
    six = scara.Link(1.0, inertia=[0.02, 0.03, 0.04, 0.001, 0.002, 0.003])
    np.testing.assert_array_equal(six.inertia, full)
    np.testing.assert_array_equal(scara.Link(1.0, inertia=full).inertia, full)
    np.testing.assert_array_equal(scara.Link(1.0, inertia=[1, 2, 3]).inertia, np.diag([1.0, 2, 3]))
    with pytest.raises(scara.DimensionError, match="inertia has shape \\(4,\\)"):
        scara.Revolute(inertia=[1, 2, 3, 4])
    with pytest.raises(scara.DimensionError, match="com has shape \\(2,\\), expected \\(3,\\)"):
        scara.Revolute(com=[1, 2])


def test_a_shape_brings_its_mass_and_com_and_a_different_mass_is_refused():
    rod = scara.rod(2.0, 0.5, axis="y", com=(0, 0.25, 0))
    row = scara.Revolute(inertia=rod)
    assert row.link == rod and row.link.mass == 2.0
    assert scara.Revolute(inertia=rod, mass=2.0) == row
    with pytest.raises(ValueError, match="shape of 2 kg but mass is 3 kg"):
        scara.Revolute(inertia=rod, mass=3.0)
    with pytest.raises(ValueError, match='axis is "w"'):
        scara.rod(1.0, 1.0, axis="w")
    with pytest.raises(ValueError, match="length is -1"):
        scara.rod(1.0, -1.0)


def test_the_shapes_are_the_robot_files_shapes():
    text = """
[[joints]]
mass = 2.0
com = [0.1, 0, 0]
inertia = { cylinder = { radius = 0.05, length = 0.4, axis = "x" } }
[[joints]]
a = 0.5
mass = 1.5
inertia = { box = { size = [0.1, 0.2, 0.3] } }
[[joints]]
mass = 0.5
inertia = { sphere = { radius = 0.1 } }
[[joints]]
mass = 0.25
inertia = { rod = { length = 0.3, axis = "y" } }
"""
    loaded = scara.Robot.from_toml_str(text)
    made = [
        scara.cylinder(2.0, 0.05, 0.4, axis="x", com=(0.1, 0, 0)),
        scara.cuboid(1.5, (0.1, 0.2, 0.3)),
        scara.sphere(0.5, 0.1),
        scara.rod(0.25, 0.3, axis="y"),
    ]
    assert list(loaded.links) == made


def test_bad_rows_name_the_row_and_the_quantity():
    with pytest.raises(TypeError, match="row 2 is a float"):
        scara.Robot.dh([scara.Revolute(), 1.0])
    with pytest.raises(ValueError, match='row 2 is named "a", as row 1 is'):
        scara.Robot.dh([scara.Revolute(name="a"), scara.Revolute(name="a")])
    with pytest.raises(ValueError, match="row 1: the joint's name \"base\""):
        scara.Robot.dh([scara.Revolute(name="base")])
    with pytest.raises(scara.RobotError) as info:
        scara.Robot.dh([scara.Revolute(), scara.Revolute(name="elbow", mass=-1.0)])
    assert (info.value.joint, info.value.joint_name, info.value.quantity) == (1, "elbow", "mass")
    with pytest.raises(ValueError, match="base is not a rigid transform"):
        scara.Robot.dh(seed_rows(), base=np.diag([2.0, 1, 1, 1]))
    with pytest.raises(scara.RobotError, match="no joints"):
        scara.Robot.dh([])


def test_base_tool_and_gravity_of_a_built_robot(rng):
    base = np.eye(4)
    base[:3, 3] = (0.1, -0.2, 0.3)
    c, s = np.cos(0.4), np.sin(0.4)
    tool = np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0.1], [0, 0, 0, 1]])
    robot = scara.Robot.dh(seed_rows(), base=base, tool=tool, gravity=(0, 0, -1.62))
    q = random_states(rng, robot, 5)[0]
    plain = scara.Robot.dh(seed_rows())
    np.testing.assert_allclose(robot.tool_pose(q), base @ plain.tool_pose(q) @ tool, atol=1e-12)
    assert_close(robot.gravity, [0, 0, -1.62])

    class SE3:  # spatialmath's SE3 gives its matrix as .A
        A = base

    np.testing.assert_array_equal(scara.Robot.dh(seed_rows(), base=SE3()).tool_pose(q), base @ plain.tool_pose(q))


def test_the_views_give_every_parameter_of_a_robot_file():
    robot = scara.Robot.from_toml(EXAMPLES / "puma560.toml")
    joints = robot.joints
    assert [j.name for j in joints] == robot.joint_names
    assert [j.index for j in joints] == list(range(6)) and [j.parent for j in joints] == [None, 0, 1, 2, 3, 4]
    shoulder = joints[1]
    assert shoulder.type == "revolute" and shoulder.link == robot.links[1]
    assert shoulder.link.mass == 17.4
    np.testing.assert_array_equal(shoulder.link.com, [-0.3638, 0.006, 0.2275])
    assert shoulder.qlim == pytest.approx(np.radians([-110, 110]))
    assert shoulder.dh.a == 0.4318 and shoulder.dh.alpha == 0.0 and shoulder.dh.name == "shoulder"
    assert joints[0].dh.alpha == pytest.approx(np.pi / 2, abs=1e-15)
    limits = robot.limits
    assert limits.position.shape == (6, 2) and limits.velocity.shape == (6,) and limits.effort.shape == (6,)
    for j, (lower, upper) in zip(joints, limits.position):
        assert (lower, upper) == (j.qlim if j.qlim is not None else (-np.inf, np.inf))
    for j, v, e in zip(joints, limits.velocity, limits.effort):
        assert v == (np.inf if j.velocity_limit is None else j.velocity_limit)
        assert e == (np.inf if j.effort_limit is None else j.effort_limit)


@pytest.mark.parametrize(
    "make, convention",
    [
        (scara.Robot.puma560, "dh"),
        (scara.Robot.seed_scara, "dh"),
        (lambda: scara.Robot.from_toml(EXAMPLES / "arm_mdh.toml"), "mdh"),
    ],
)
def test_a_robots_dh_rows_build_the_same_robot(make, convention, rng):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        robot = make()
    assert robot.convention == convention
    rows = [j.dh for j in robot.joints]
    build = scara.Robot.dh if convention == "dh" else scara.Robot.mdh
    again = build(rows, name=robot.name, gravity=robot.gravity, base=robot.base, tool=robot.tool)
    same_dynamics(robot, again, rng)
    assert again.joint_names == robot.joint_names
    assert [j.dh for j in again.joints] == rows


def test_a_urdf_robot_has_no_dh_table():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        robot = scara.Robot.from_urdf(EXAMPLES / "gripper.urdf")
    assert robot.convention is None
    assert all(j.dh is None for j in robot.joints)
    assert "URDF-style placements" in repr(robot)


def test_a_changed_link_is_a_new_robot_and_tau_is_linear_in_its_mass(rng):
    robot = scara.Robot.puma560()
    q, qd, qdd = random_states(rng, robot, 10)
    taus = [robot.replace_link("elbow", mass=m).rnea(q, qd, qdd) for m in (2.0, 4.0, 6.0)]
    assert_close(taus[2] - taus[1], taus[1] - taus[0], 1e-10)
    assert robot.links[2].mass == 4.8  # unchanged
    changed = robot.replace_link(2, m=2.0, r=(0, 0, 0), I=scara.Link(2.0, inertia=[0.1, 0.1, 0.1]).inertia)
    assert changed.links[2] == scara.Link(2.0, inertia=[0.1, 0.1, 0.1])
    assert robot.replace_link(-1, inertia=scara.sphere(1.0, 0.1)).links[5] == scara.sphere(1.0, 0.1)
    with pytest.raises(IndexError):
        robot.replace_link(6, mass=1.0)
    with pytest.raises(ValueError, match="no joint is named"):
        robot.replace_link("knee", mass=1.0)
    with pytest.raises(scara.RobotError) as info:
        robot.replace_link("elbow", mass=-1.0)
    assert info.value.joint_name == "elbow" and info.value.quantity == "mass"


def test_a_changed_joints_friction_adds_to_tau(rng):
    robot = scara.Robot.seed_scara()
    q, qd, qdd = random_states(rng, robot, 10)
    rubbed = robot.replace_joint("j2", viscous=0.3, coulomb=0.2, qlim=(-1, 1), name="elbow")
    assert rubbed.joint_names == ["j1", "elbow", "j3"]
    extra = rubbed.rnea(q, qd, qdd) - robot.rnea(q, qd, qdd)
    assert_close(extra[:, 1], 0.3 * qd[:, 1] + 0.2 * np.sign(qd[:, 1]), 1e-12)
    assert_close(extra[:, [0, 2]], np.zeros((10, 2)), 1e-12)
    assert_close(rubbed.rnea(q, qd, qdd, friction=False), robot.rnea(q, qd, qdd), 1e-12)
    assert rubbed.joints[1].qlim == (-1.0, 1.0) and rubbed.joints[1].coulomb == (0.2, -0.2)
    assert rubbed.limits.position[1].tolist() == [-1.0, 1.0]
    with pytest.raises(ValueError, match='is named "j1", as row 1 is'):
        robot.replace_joint(2, name="j1")


@pytest.mark.parametrize("make", [scara.Robot.puma560, scara.Robot.seed_scara, lambda: scara.Robot.dh(seed_rows())])
def test_the_written_files_load_back_as_the_same_robot(make, rng):
    robot = make()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        from_toml = scara.Robot.from_toml_str(robot.to_toml())
        from_urdf = scara.Robot.from_urdf_str(robot.to_urdf())
    # The writers put each link frame on its joint's axis: the same bodies, other link frames.
    same_dynamics(robot, from_toml, rng, rtol=1e-10, frames=False)
    same_dynamics(robot, from_urdf, rng, rtol=1e-10, frames=False)
    assert from_toml.joint_names == robot.joint_names and from_toml.name == robot.name


def driven_arm():
    """Two joints with every friction and drive term, gear ratios of both signs."""
    return scara.Robot.dh([
        scara.Revolute(a=0.4, mass=2.0, com=(-0.2, 0, 0), inertia=[0.01, 0.03, 0.03], viscous=0.05,
                       coulomb=(0.1, -0.2), armature=0.01, G=-60.0, Jm=2e-4, B=1.5e-3, Tc=(0.4, -0.3)),
        scara.Prismatic(mass=1.0, inertia=[0.002, 0.002, 0.001], gear_ratio=20.0, motor_inertia=1e-4,
                        motor_viscous=1e-3, motor_coulomb=0.2),
    ], name="driven")


def test_a_drive_adds_what_the_toolbox_adds(rng):
    """τ gains G²·Jm·q̈ + G²·B·q̇ + |G|·Tc± beside the joint's own friction and
    armature; friction=False keeps only the inertias."""
    robot = driven_arm()
    bare = robot.replace_joint(0, viscous=0, coulomb=0, armature=0, G=1, Jm=0, B=0, Tc=0)
    bare = bare.replace_joint(1, gear_ratio=1, motor_inertia=0, motor_viscous=0, motor_coulomb=0)
    q, qd, qdd = random_states(rng, robot, 20)
    extra = robot.rnea(q, qd, qdd) - bare.rnea(q, qd, qdd)
    on = qd > 0
    expected = np.empty_like(extra)
    expected[:, 0] = (0.01 + 3600 * 2e-4) * qdd[:, 0] + (0.05 + 3600 * 1.5e-3) * qd[:, 0] + np.where(
        on[:, 0], 0.1 + 60 * 0.4, -0.2 - 60 * 0.3)
    expected[:, 1] = 400 * 1e-4 * qdd[:, 1] + 400 * 1e-3 * qd[:, 1] + np.where(on[:, 1], 20 * 0.2, -20 * 0.2)
    assert_close(extra, expected, 1e-10)
    inertia_only = robot.rnea(q, qd, qdd, friction=False) - bare.rnea(q, qd, qdd, friction=False)
    assert_close(inertia_only, np.column_stack([(0.01 + 3600 * 2e-4) * qdd[:, 0], 400 * 1e-4 * qdd[:, 1]]), 1e-10)
    first = robot.joints[0]
    assert (first.gear_ratio, first.motor_inertia, first.motor_viscous) == (-60.0, 2e-4, 1.5e-3)
    assert first.motor_coulomb == (0.4, -0.3) and first.coulomb == (0.1, -0.2)
    assert robot.joints[1].motor_coulomb == (0.2, -0.2)
    # The TOML file holds the drive (URDF cannot, and says so).
    same_dynamics(robot, scara.Robot.from_toml_str(robot.to_toml()), rng, rtol=1e-10, frames=False)
    with pytest.warns(UserWarning, match="URDF has no motors or gears"):
        robot.to_urdf()


def test_an_inertia_no_rigid_body_has_warns_unless_strict():
    row = scara.Revolute(mass=1.0, inertia=[0.0, 0.35, 0.0], name="waist")  # the Puma 560's first link
    with pytest.warns(Warning, match='joint "waist": inertia violates the triangle inequality'):
        robot = scara.Robot.dh([row])
    assert robot.links[0].inertia[1, 1] == 0.35
    with pytest.raises(scara.RobotError, match="triangle inequality") as info:
        scara.Robot.dh([row], strict=True)
    assert info.value.joint_name == "waist" and info.value.quantity == "inertia"


def test_urdf_says_what_it_cannot_hold():
    robot = scara.Robot.seed_scara()
    robot.gravity = (0, 0, -1.62)
    with pytest.warns(UserWarning, match="URDF has no gravity"):
        robot.to_urdf()


def test_the_repr_is_the_robots_table():
    text = repr(scara.Robot.puma560())
    lines = text.splitlines()
    assert lines[0].startswith('Robot "puma560": 6 joints (RRRRRR), standard DH')
    assert lines[1].split() == ["joint", "θ", "d", "(m)", "a", "(m)", "α", "mass", "(kg)", "qlim"]
    assert lines[3].split()[:6] == ["shoulder", "q", "0", "0.4318", "0°", "17.4"]
    assert len(lines) == 8
    seed = repr(scara.Robot.seed_scara())
    assert seed.splitlines()[4].split()[:3] == ["j3", "0°", "q"]
    html = scara.Robot.dh([scara.Revolute(name="<b>&")])._repr_html_()
    assert "<table>" in html and "&lt;b&gt;&amp;" in html and "<b>&" not in html.replace("<b>scara", "")


def test_a_built_robot_pickles():
    robot = scara.Robot.dh(seed_rows(), name="built", gravity=(0, 0, -1))
    again = pickle.loads(pickle.dumps(robot))
    assert again == robot
    link = scara.rod(1.0, 2.0)
    assert pickle.loads(pickle.dumps(link)) == link


def test_each_loader_names_the_other_for_the_other_format(tmp_path):
    urdf = tmp_path / "arm.urdf"
    urdf.write_text(scara.Robot.seed_scara().to_urdf())
    with pytest.raises(scara.RobotFileError, match=r"URDF file.*Robot\.from_urdf\(path\)"):
        scara.Robot.from_toml(urdf)
    toml = tmp_path / "arm.toml"
    toml.write_text(scara.Robot.seed_scara().to_toml())
    with pytest.raises(scara.RobotFileError, match=r"TOML robot file.*Robot\.from_toml\(path\)"):
        scara.Robot.from_urdf(toml)
    with pytest.raises(scara.RobotFileError, match=r"Robot\.from_urdf_str"):
        scara.Robot.from_toml_str(urdf.read_text())
    with pytest.raises(scara.RobotFileError, match=r"Robot\.from_toml_str"):
        scara.Robot.from_urdf_str(toml.read_text())


def test_a_gravity_of_the_wrong_shape_says_only_3_is_allowed():
    robot = scara.Robot.seed_scara()
    for bad in ([0, -9.81], np.zeros((2, 3))):
        with pytest.raises(scara.DimensionError) as info:
            robot.gravity = bad
        assert info.value.expected == "(3,)" and "(N, 3)" not in str(info.value)


def test_waypoints_default_velocities_and_accelerations_alike_to_zero():
    times, q = [0.0, 0.5, 1.0], [[0, 0, 0], [0.5, -0.2, 0.1], [0.3, 0.1, 0.2]]
    zeros = np.zeros((3, 3))
    t = np.linspace(0, 1, 21)
    plain = scara.Waypoints(times, q).sample(t)
    given = scara.Waypoints(times, q, qd=zeros, qdd=zeros).sample(t)
    only_qdd = scara.Waypoints(times, q, qdd=zeros).sample(t)
    for a, b, c in zip(plain, given, only_qdd):
        np.testing.assert_array_equal(a, b)
        np.testing.assert_array_equal(a, c)


def test_a_drive_names_the_product_that_overflows_and_refuses_a_motor_that_never_turns():
    # A huge gear ratio without a motor reflects nothing.
    robot = scara.Robot.dh([scara.Revolute(a=1.0, mass=1.0, G=1e200)])
    assert robot.joints[0].gear_ratio == 1e200
    assert np.isfinite(robot.mass_matrix([0.0])).all()
    with pytest.raises(scara.RobotError, match=r"gear_ratio²·motor_inertia is not a finite number") as info:
        scara.Robot.dh([scara.Revolute(a=1.0, mass=1.0, G=1e200, Jm=1e-4)])
    assert info.value.quantity == "gear_ratio²·motor_inertia"
    with pytest.raises(scara.RobotError, match="a motor that never turns") as info:
        scara.Robot.dh([scara.Revolute(a=1.0, mass=1.0, gear_ratio=0.0, motor_inertia=1e-4)])
    assert (info.value.quantity, info.value.joint) == ("gear_ratio", 0)
    with pytest.raises(scara.RobotError, match="a motor that never turns"):
        scara.Robot.dh([scara.Revolute(a=1.0, mass=1.0, Jm=1e-4)]).replace_joint(0, G=0)


def test_every_joint_parameter_reads_back_from_keywords_rows_and_views():
    values = {
        "viscous": 0.5,
        "coulomb": (0.25, -0.125),
        "armature": 0.01,
        "gear_ratio": -12.5,
        "motor_inertia": 1e-4,
        "motor_viscous": 2e-3,
        "motor_coulomb": (0.03, -0.04),
        "qlim": (-1.5, 2.0),
        "velocity_limit": 3.0,
        "effort_limit": 40.0,
    }
    assert set(values) == set(scara.JOINT_PARAMETERS)
    row = scara.Revolute(a=1.0, mass=1.0, **values)
    robot = scara.Robot.dh([row])
    changed = scara.Robot.dh([scara.Revolute(a=1.0, mass=1.0)]).replace_joint(0, **values)
    for name, value in values.items():
        assert getattr(row, name) == value, name
        assert getattr(robot.joints[0], name) == value, name
        assert getattr(changed.joints[0], name) == value, name
        assert getattr(robot.joints[0].dh, name) == value, name
    assert changed == robot
