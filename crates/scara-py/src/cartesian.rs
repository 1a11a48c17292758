//! `scara.CartesianPath`: a motion given as poses of a frame, carried out on
//! a robot when made (scara-io's `CartesianSpec`, as a robot file's
//! Cartesian `[motion]` is), so that it is a motion like the others.

use numpy::ndarray::{Array2, Array3};
use numpy::IntoPyArray;
use pyo3::prelude::*;
use pyo3::types::PyTuple;
use scara_core::cartesian::{CartesianLimits, Profile};
use scara_core::nalgebra::{Isometry3, Vector3};
use scara_core::Link;
use scara_io::{CartesianFault, CartesianSpec, MotionNumbers, WaypointLoad};

use crate::builder::rigid_transform;
use crate::errors::{core_error, made, motion_error};
use crate::frames::parse_frame;
use crate::motion::Motion;
use crate::robot::PyRobot;
use crate::states::array_arg;

/// A Cartesian path of a robot's frame, as joint motion: waypoints as
/// poses, joined by straight lines (slerp of the rotation) or circular arcs
/// through via points, each segment from rest to rest, timed within speed
/// and acceleration limits (trapezoidal or quintic), and turned into joint
/// samples (q, q̇, q̈ every ``dt``) by inverse kinematics along the path,
/// when it is made: the robot is given here, and the path is that robot's.
/// A ``Motion`` like the others (``robot.prescribed(path, path.duration,
/// dt)``), it also carries the loads picked up and put down at waypoints:
/// a prescribed run computes each sample on the robot holding what it holds
/// then (from the pick's time on, until the place's).
///
/// Args:
///     robot: the ``Robot`` that carries the path out.
///     waypoints: poses of the frame in the world, shape (K, 4, 4), K ≥ 2;
///         the first is where the path starts.
///     speed: the frame origin's speed limit along the path, m/s, > 0.
///     acceleration: its acceleration limit along the path, m/s², > 0.
///     angular_speed: the angular speed limit, rad/s, > 0; may be left out
///         with ``position_only``.
///     angular_acceleration: the angular acceleration limit, rad/s², > 0;
///         may be left out with ``position_only``.
///     via: None for straight lines, or a sequence of K entries, each None or
///         the (3,) point an arc passes through on its way to that waypoint
///         (the first entry None).
///     profile: ``"trapezoidal"`` (the default) or ``"quintic"``.
///     frame: the frame moved: None for the tool, a link's index or a
///         frame's name.
///     q0: the seed of the first pose's inverse kinematics, shape (dof,);
///         None for the robot's ``state`` q, else the middle of the limits.
///     dt: the joint samples' spacing, s (1 ms by default).
///     position_only: only the frame's origin counts, its rotation free
///         (a 3-axis SCARA places a point).
///     min_manipulability: the manipulability below which a pose is
///         refused as too near a singularity (1e-4 by default).
///     payloads: None, or a sequence of ``(pick, place, mass, com,
///         inertia)``: the waypoint indices where a load is picked up and
///         put down (``place`` None: held to the end), its mass in kg, its
///         centre of mass in the tool frame (m, default zeros) and its
///         inertia ``(ixx, iyy, izz, ixy, ixz, iyz)`` about it (kg·m²,
///         default zeros). Held beside the robot's own payload.
///
/// Raises:
///     DimensionError: an array of the wrong shape.
///     ValueError: a waypoint that is not a rigid transform.
///     MotionError: a limit not positive, an arc whose via point is on its
///         chord, or a pose out of reach, past a joint limit or too near a
///         singularity (naming the waypoint and the time).
///     RobotError: a load no body has.
#[pyclass(module = "scara", frozen, extends = Motion)]
pub struct CartesianPath {
    spec: CartesianSpec,
}

/// A limit argument, positive and finite, or `free` where it may be left out.
fn limit(py: Python<'_>, name: &str, value: Option<f64>, free: Option<f64>) -> PyResult<f64> {
    match (value, free) {
        (Some(x), _) if x > 0.0 && x.is_finite() => Ok(x),
        (Some(x), _) => Err(motion_error(py, name, format!("{name} is {x}, but must be positive and finite"))),
        (None, Some(x)) => Ok(x),
        (None, None) => {
            Err(motion_error(py, name, format!("{name} is needed unless position_only=True (the rotation free)")))
        }
    }
}

/// One load of the `payloads` argument.
fn load(ob: &Bound<'_, PyAny>, k: usize) -> PyResult<WaypointLoad> {
    type Full = (usize, Option<usize>, f64, [f64; 3], [f64; 6]);
    let full: Full = if let Ok(v) = ob.extract::<Full>() {
        v
    } else if let Ok((pick, place, mass, com)) = ob.extract::<(usize, Option<usize>, f64, [f64; 3])>() {
        (pick, place, mass, com, [0.0; 6])
    } else if let Ok((pick, place, mass)) = ob.extract::<(usize, Option<usize>, f64)>() {
        (pick, place, mass, [0.0; 3], [0.0; 6])
    } else {
        return Err(pyo3::exceptions::PyTypeError::new_err(format!(
            "payloads[{k}] must be a tuple (pick, place, mass[, com[, inertia]]): waypoint indices (place None for \
             held to the end), kg, (3,) m and (6,) kg·m²"
        )));
    };
    let (pick, place, mass, com, inertia) = full;
    Ok(WaypointLoad { pick, place, payload: Link::from_components(mass, Vector3::from(com), inertia) })
}

#[pymethods]
impl CartesianPath {
    #[new]
    #[pyo3(signature = (robot, waypoints, *, speed, acceleration, angular_speed = None, angular_acceleration = None,
        via = None, profile = "trapezoidal", frame = None, q0 = None, dt = scara_core::simulate::TimeGrid::DEFAULT_DT,
        position_only = false, min_manipulability = scara_core::cartesian::DEFAULT_MIN_MANIPULABILITY, payloads = None))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        robot: PyRef<'_, PyRobot>,
        waypoints: &Bound<'_, PyAny>,
        speed: f64,
        acceleration: f64,
        angular_speed: Option<f64>,
        angular_acceleration: Option<f64>,
        via: Option<&Bound<'_, PyAny>>,
        profile: &str,
        frame: Option<&Bound<'_, PyAny>>,
        q0: Option<&Bound<'_, PyAny>>,
        dt: f64,
        position_only: bool,
        min_manipulability: f64,
        payloads: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<PyClassInitializer<Self>> {
        let model = robot.model();
        let dof = model.robot.dof();
        let (values, shape) = array_arg(waypoints, "waypoints", &[None, Some(4), Some(4)], "(K, 4, 4)")?;
        let poses: Vec<Isometry3<f64>> = values
            .chunks(16)
            .enumerate()
            .map(|(k, m)| rigid_transform(m, &format!("waypoints[{k}]")))
            .collect::<PyResult<_>>()?;
        let count = shape[0];
        let free = position_only.then_some(f64::MAX);
        let limits = CartesianLimits {
            speed: limit(py, "speed", Some(speed), None)?,
            acceleration: limit(py, "acceleration", Some(acceleration), None)?,
            angular_speed: limit(py, "angular_speed", angular_speed, free)?,
            angular_acceleration: limit(py, "angular_acceleration", angular_acceleration, free)?,
        };
        let profile = match profile {
            "trapezoidal" => Profile::Trapezoidal,
            "quintic" => Profile::Quintic,
            other => {
                let message = format!("profile is {}, expected \"trapezoidal\" or \"quintic\"", scara_io::quote(other));
                return Err(motion_error(py, "profile", message));
            }
        };
        let seed = match q0.filter(|q| !q.is_none()) {
            Some(q) => array_arg(q, "q0", &[Some(dof)], &format!("({dof},)"))?.0,
            None => CartesianSpec::default_seed(&model.robot, model.state.as_ref()),
        };
        let mut spec = CartesianSpec::new(poses, limits, seed);
        if let Some(via) = via.filter(|v| !v.is_none()) {
            let entries: Vec<Bound<'_, PyAny>> = via.try_iter()?.collect::<PyResult<_>>()?;
            if entries.len() != count {
                return Err(crate::errors::dimension_error(
                    py,
                    "via",
                    &format!("({count},), one per waypoint"),
                    &[entries.len()],
                ));
            }
            for (k, entry) in entries.iter().enumerate() {
                if entry.is_none() {
                    continue;
                }
                if k == 0 {
                    let message = "via[0] is given, but the first waypoint is where the path starts: a via point \
                                   belongs to the arc that arrives at a later waypoint";
                    return Err(motion_error(py, "via", message.into()));
                }
                let (point, _) = array_arg(entry, &format!("via[{k}]"), &[Some(3)], "(3,) or None")?;
                spec.via[k] = Some(Vector3::new(point[0], point[1], point[2]));
            }
        }
        if let Some(payloads) = payloads.filter(|p| !p.is_none()) {
            for (k, item) in payloads.try_iter()?.enumerate() {
                spec.loads.push(load(&item?, k)?);
            }
        }
        spec.frame = parse_frame(py, &model, frame)?;
        spec.profile = profile;
        spec.dt = dt;
        spec.position_only = position_only;
        spec.min_manipulability = min_manipulability;
        let names = &model.joint_names;
        let joint = py.detach(|| spec.joint_motion(&model.robot)).map_err(|fault| match fault {
            CartesianFault::Path(scara_core::Error::NotPositive { quantity: scara_core::Quantity::Time, .. }) => {
                motion_error(
                    py,
                    "waypoints",
                    "every waypoint is at the first one's pose: the path takes no time".into(),
                )
            }
            CartesianFault::Path(e) => made::<()>(py, Err(e)).unwrap_err(),
            CartesianFault::Carried { waypoint, at_waypoint, error } => {
                let (message, help) = CartesianFault::carried(&error, at_waypoint, names);
                motion_error(py, "waypoints", format!("waypoint {} of {count}: {message} ({help})", waypoint + 1))
            }
            CartesianFault::Load { load, error } => {
                let err = core_error(py, &error, names);
                let message = format!("payloads[{load}]: {}", err.value(py));
                match error {
                    scara_core::Error::InvalidPayload { .. } => {
                        crate::errors::error(py, crate::errors::Kind::Robot, message, &[])
                    }
                    _ => motion_error(py, "payloads", message),
                }
            }
        })?;
        Ok(Motion::init(joint, CartesianPath { spec }))
    }

    /// How long the path takes, s: the last joint sample's time.
    #[getter]
    fn duration(slf: PyRef<'_, Self>) -> f64 {
        slf.as_super().spec().end_time().unwrap_or(0.0)
    }

    /// The loads the path carries: ``(from, to, mass)`` per load, the times
    /// (s) the frame reaches the waypoints that pick and place it (``to``
    /// infinite where it is held to the end).
    #[getter]
    fn payload_events(slf: PyRef<'_, Self>) -> Vec<(f64, f64, f64)> {
        slf.as_super().spec().payloads().iter().map(|e| (e.from, e.to, e.payload.mass)).collect()
    }

    /// The joint samples the path was turned into: ``(t, q, qd, qdd)``,
    /// float64 arrays of shape (K,) and (K, dof).
    fn joint_samples<'py>(slf: PyRef<'py, Self>, py: Python<'py>) -> PyResult<Bound<'py, PyTuple>> {
        let spec = slf.as_super().spec();
        let MotionNumbers::Samples { times, q, qd: Some(qd), qdd: Some(qdd) } = spec.numbers() else {
            return Err(pyo3::exceptions::PyRuntimeError::new_err("a Cartesian path's motion is its samples"));
        };
        let dof = spec.dof();
        let rows = |v: &[f64]| -> PyResult<Bound<'py, PyAny>> {
            let a = Array2::from_shape_vec((times.len(), dof), v.to_vec())
                .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))?;
            Ok(a.into_pyarray(py).into_any())
        };
        PyTuple::new(py, [times.to_vec().into_pyarray(py).into_any(), rows(q)?, rows(qd)?, rows(qdd)?])
    }

    /// The frame on the path at times ``t`` (s, shape (K,)): its poses
    /// (K, 4, 4), twists (K, 6) and their derivatives (K, 6), linear then
    /// angular, world frame: what the joint samples carry out.
    fn cartesian<'py>(&self, py: Python<'py>, t: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyTuple>> {
        let (times, _) = array_arg(t, "t", &[None], "(K,)")?;
        if times.iter().any(|x| !x.is_finite()) {
            return Err(motion_error(py, "t", "t holds a time that is not finite".into()));
        }
        let samples = self.spec.samples(&times).map_err(|_| motion_error(py, "t", "the path is not valid".into()))?;
        let k = samples.len();
        let poses: Vec<f64> =
            samples.iter().flat_map(|s| s.pose.to_homogeneous().transpose().as_slice().to_vec()).collect();
        let twists: Vec<f64> = samples.iter().flat_map(|s| s.twist.as_slice().to_vec()).collect();
        let accelerations: Vec<f64> = samples.iter().flat_map(|s| s.acceleration.as_slice().to_vec()).collect();
        let fail = |e: numpy::ndarray::ShapeError| pyo3::exceptions::PyRuntimeError::new_err(e.to_string());
        let poses = Array3::from_shape_vec((k, 4, 4), poses).map_err(fail)?;
        let twists = Array2::from_shape_vec((k, 6), twists).map_err(fail)?;
        let accelerations = Array2::from_shape_vec((k, 6), accelerations).map_err(fail)?;
        PyTuple::new(
            py,
            [
                poses.into_pyarray(py).into_any(),
                twists.into_pyarray(py).into_any(),
                accelerations.into_pyarray(py).into_any(),
            ],
        )
    }

    /// A path is made for one robot and carried out when made: it does not
    /// pickle. Pickle the robot and the arguments, or its ``joint_samples()``.
    fn __reduce__(&self) -> PyResult<()> {
        Err(pyo3::exceptions::PyTypeError::new_err(
            "a scara.CartesianPath does not pickle: it is carried out on its robot when made; pickle the robot \
             and the arguments, or its joint_samples() (a scara.Samples of them)",
        ))
    }

    fn __repr__(&self) -> String {
        let loads = self.spec.loads.len();
        format!(
            "<scara.CartesianPath: {} waypoints of the {}, {loads} load{}>",
            self.spec.waypoints.len(),
            if self.spec.position_only { "frame's origin" } else { "frame's pose" },
            if loads == 1 { "" } else { "s" }
        )
    }
}
