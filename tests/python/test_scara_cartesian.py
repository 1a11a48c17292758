"""scara.CartesianPath: a motion given as poses, carried out on its robot.
The tool's poses at the joint samples, by Pinocchio's forward kinematics of
the robot's URDF, lie on the path's straight line; a prescribed run of it
gives robot.rnea's torques at its samples; the loads it picks and places
make each sample the torques of the robot holding what it holds then
(robot.with_payload, computed directly); and bad input is refused, naming
the waypoint."""

import numpy as np
import pytest

import scara


def pose(xyz, rotation=None):
    T = np.eye(4)
    T[:3, 3] = xyz
    if rotation is not None:
        T[:3, :3] = rotation
    return T


def rot_x(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def pin_tool_poses(pin, robot, q):
    """The last link's world poses at each row of q, by Pinocchio on the robot's URDF."""
    model = pin.buildModelFromXML(robot.to_urdf())
    data = model.createData()
    frame = model.getFrameId(f"{robot.joint_names[-1]}_link")
    poses = []
    for row in q:
        qp = pin.neutral(model)
        for name, value in zip(robot.joint_names, row):
            joint = model.joints[model.getJointId(name)]
            if joint.nq == 2:
                qp[joint.idx_q : joint.idx_q + 2] = [np.cos(value), np.sin(value)]
            else:
                qp[joint.idx_q] = value
        pin.framesForwardKinematics(model, data, qp)
        poses.append(data.oMf[frame].homogeneous.copy())
    return np.array(poses)


def seed_line(seed, **kwargs):
    a, b = np.array([1.642425, -0.164792, -0.3]), np.array([1.0, 0.6, -0.45])
    path = scara.CartesianPath(
        seed, np.array([pose(a), pose(b)]), speed=0.4, acceleration=1.5, position_only=True, q0=[0.5, 1.2, 0.3], **kwargs
    )
    return path, a, b


def test_the_seed_scaras_tool_follows_the_line_by_pinocchios_kinematics(seed, pin):
    path, a, b = seed_line(seed)
    t, q, qd, qdd = path.joint_samples()
    assert q.shape == (len(t), 3) and qd.shape == qdd.shape == q.shape
    assert t[0] == 0 and abs(t[-1] - path.duration) < 1e-12
    # The tool is the last link's frame: Pinocchio's pose of that link is the tool's.
    assert np.allclose(seed.tool_pose(q[5]), seed.forward_kinematics(q[5], 2), atol=1e-15)
    origins = pin_tool_poses(pin, seed, q)[:, :3, 3]
    along = (origins - a) @ (b - a) / np.linalg.norm(b - a)
    off = np.linalg.norm(np.cross(origins - a, b - a), axis=1) / np.linalg.norm(b - a)
    assert off.max() < 1e-9
    assert along.min() > -1e-9 and along.max() < np.linalg.norm(b - a) + 1e-9
    # The tool's speed J q̇ within the limit, reaching it while cruising.
    speeds = np.array([np.linalg.norm((seed.jacobian(qk) @ vk)[:3]) for qk, vk in zip(q, qd)])
    assert speeds.max() <= 0.4 * (1 + 1e-6) and speeds.max() > 0.4 * (1 - 1e-6)
    # The Cartesian samples are the path the joint samples carry out.
    poses, twists, accelerations = path.cartesian(t)
    assert poses.shape == (len(t), 4, 4) and twists.shape == accelerations.shape == (len(t), 6)
    assert np.abs(poses[:, :3, 3] - origins).max() < 1e-9
    assert np.abs(np.linalg.norm(twists[:, :3], axis=1) - speeds).max() < 1e-6


def test_the_pumas_full_pose_path_and_its_torques(puma, pin):
    q0 = np.radians([11.5, -34.4, 22.9, 17.2, 40.1, -11.5])
    start = puma.tool_pose(q0)
    end = pose(start[:3, 3] + [-0.03, 0.1, -0.08], start[:3, :3] @ rot_x(0.35))
    via = [None, start[:3, 3] + [0.0, 0.06, -0.02]]
    path = scara.CartesianPath(
        puma, np.array([start, end]), via=via, speed=0.3, acceleration=1.0, angular_speed=0.5,
        angular_acceleration=1.5, profile="quintic", q0=q0,
    )
    t, q, qd, qdd = path.joint_samples()
    poses = pin_tool_poses(pin, puma, q[::25])
    wanted, _, _ = path.cartesian(t[::25])
    assert np.abs(poses - wanted).max() < 1e-9
    assert np.abs(pin_tool_poses(pin, puma, q[-1:])[0] - end).max() < 1e-9
    # A prescribed run at the samples' own spacing gives RNEA's torques at them.
    run = puma.prescribed(path, path.duration, 1e-3)
    k = min(len(run.t), len(t))
    assert np.abs(run.t[:k] - t[:k]).max() < 1e-12
    assert np.allclose(run.q[:k], q[:k], atol=1e-12) and np.allclose(run.qdd[:k], qdd[:k], atol=1e-9)
    assert np.allclose(run.tau, puma.rnea(run.q, run.qd, run.qdd), rtol=1e-12, atol=1e-12)


def test_loads_between_pick_and_place_are_the_loaded_robots_torques(seed):
    waypoints = np.array([pose([1.642425, -0.164792, -0.3]), pose([1.2, 0.5, -0.4]), pose([0.8, 0.9, -0.4]),
                          pose([1.2, 0.5, -0.3])])
    load = (2.0, (0.0, 0.0, 0.05), (1e-3, 1e-3, 2e-3, 0.0, 0.0, 0.0))
    path = scara.CartesianPath(
        seed, waypoints, via=[None, None, [1.1, 0.9, -0.4], None], speed=0.5, acceleration=2.0,
        position_only=True, q0=[0.5, 1.2, 0.3], payloads=[(1, 2, *load)],
    )
    [(start, stop, mass)] = path.payload_events
    assert mass == 2.0 and 0 < start < stop < path.duration
    run = seed.prescribed(path, path.duration, 1e-3)
    holding = (run.t >= start) & (run.t < stop)
    assert holding.any() and (~holding).any()
    empty = seed.rnea(run.q, run.qd, run.qdd)
    loaded = seed.with_payload(*load).rnea(run.q, run.qd, run.qdd)
    assert np.allclose(run.tau[~holding], empty[~holding], rtol=1e-12, atol=1e-12)
    assert np.allclose(run.tau[holding], loaded[holding], rtol=1e-12, atol=1e-12)
    # A step in the quill's force at the pick: the load's weight, nearly (the tool barely moving).
    pick = np.argmax(holding)
    step = run.tau[pick, 2] - run.tau[pick - 1, 2]
    assert abs(abs(step) - 2.0 * 9.81) < 0.5
    # A forward run cannot carry them.
    with pytest.raises(scara.MotionError, match="picks up and puts down loads"):
        seed.simulate([0.5, 1.2, 0.3], [0, 0, 0], 0.1, 1e-3, torque=scara.ComputedTorque(path, 100.0, 20.0))


def test_bad_paths_are_refused_naming_the_waypoint(seed):
    a, b = pose([1.642425, -0.164792, -0.3]), pose([1.2, 0.5, -0.4])
    line = dict(speed=0.5, acceleration=2.0, position_only=True, q0=[0.5, 1.2, 0.3])
    with pytest.raises(scara.MotionError, match=r"waypoint 2 of 2: at t = .*out of reach"):
        scara.CartesianPath(seed, np.array([a, pose([2.5, 0.5, -0.4])]), **line)
    with pytest.raises(scara.MotionError, match="the path takes no time"):
        scara.CartesianPath(seed, np.array([a, a]), **line)
    with pytest.raises(scara.MotionError, match="more than the 1000000"):
        scara.CartesianPath(seed, np.array([a, b]), **{**line, "dt": 1e-9})
    with pytest.raises(scara.MotionError, match="via point on the line|no circle passes"):
        scara.CartesianPath(seed, np.array([a, b]), via=[None, (a[:3, 3] + b[:3, 3]) / 2], **line)
    with pytest.raises(scara.MotionError, match="via\\[0\\] is given"):
        scara.CartesianPath(seed, np.array([a, b]), via=[[0, 0, 0], None], **line)
    with pytest.raises(scara.DimensionError):
        scara.CartesianPath(seed, np.array([a, b]), via=[None], **line)
    with pytest.raises(scara.DimensionError):
        scara.CartesianPath(seed, np.array([a[:3], b[:3]]), **line)
    nan = a.copy()
    nan[0, 3] = np.nan
    with pytest.raises(ValueError, match=r"waypoints\[0\] is not a rigid transform"):
        scara.CartesianPath(seed, np.array([nan, b]), **line)
    with pytest.raises(scara.MotionError, match="speed is -1"):
        scara.CartesianPath(seed, np.array([a, b]), **{**line, "speed": -1.0})
    with pytest.raises(scara.MotionError, match="angular_speed is needed"):
        scara.CartesianPath(seed, np.array([a, b]), **{**line, "position_only": False})
    with pytest.raises(scara.MotionError, match="profile"):
        scara.CartesianPath(seed, np.array([a, b]), profile="cubic", **line)
    with pytest.raises(scara.RobotError, match=r"payloads\[0\]"):
        scara.CartesianPath(seed, np.array([a, b]), payloads=[(0, 1, -2.0)], **line)
    with pytest.raises(scara.MotionError, match=r"payloads\[0\]"):
        scara.CartesianPath(seed, np.array([a, b]), payloads=[(1, 0, 2.0)], **line)
    with pytest.raises(TypeError, match="payloads\\[0\\] must be a tuple"):
        scara.CartesianPath(seed, np.array([a, b]), payloads=[(1,)], **line)
    with pytest.raises(scara.FrameError):
        scara.CartesianPath(seed, np.array([a, b]), frame="gripper", **line)
    path, _, _ = seed_line(seed)
    with pytest.raises(TypeError, match="does not pickle"):
        import pickle

        pickle.dumps(path)
    assert "CartesianPath: 2 waypoints" in repr(path)
