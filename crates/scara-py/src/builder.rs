//! Robots built in Python: the rows `scara.Revolute` and `scara.Prismatic`, `Robot.dh` and `Robot.mdh`
//! from a table of rows, and `replace_link` / `replace_joint`, which return
//! a changed copy of a robot for parameter sweeps.

use numpy::PyArray2;
use pyo3::exceptions::{PyAttributeError, PyIndexError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyInt, PyType};
use scara_core::nalgebra::{Isometry3, Matrix3, Rotation3, Translation3, UnitQuaternion, Vector3};
use scara_core::{Joint, JointType};
use scara_io::{AnyRobot, DhRow, LoadedRobot, CAPACITY};

use crate::errors::core_error;
use crate::link::PyLink;
use crate::model::{built, physical_check, rebuilt};
use crate::names::{joint_names, robot_name};
use crate::parameters::{add_parameter_properties, apply_joint, apply_link, keywords, JOINT_KEYS, LINK_KEYS};
use crate::robot::PyRobot;
use crate::values::{a_type, vector3};

/// A pose as a 4×4 homogeneous matrix.
pub fn homogeneous<'py>(py: Python<'py>, pose: &Isometry3<f64>) -> Bound<'py, PyArray2<f64>> {
    let m = pose.to_homogeneous();
    let rows: Vec<Vec<f64>> = (0..4).map(|r| (0..4).map(|c| m[(r, c)]).collect()).collect();
    PyArray2::from_vec2(py, &rows).expect("four rows of four")
}

/// One row of a DH table: the joint's constants θ, d, a, α (θ the offset of
/// a revolute joint, d that of a prismatic one) and everything else of the
/// joint, its placement aside, in a core joint.
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    pub kind: JointType,
    pub name: Option<String>,
    pub theta: f64,
    pub d: f64,
    pub a: f64,
    pub alpha: f64,
    pub joint: Joint,
}

/// Standard or modified DH, scara-io's.
pub use scara_io::DhConvention as Convention;

impl Row {
    /// The core joint of this row under `convention`: the row's dynamics
    /// with the placement its θ, d, a, α give.
    pub fn joint(&self, convention: Convention) -> Joint {
        let placed = convention.joint(self.kind, DhRow { theta: self.theta, d: self.d, a: self.a, alpha: self.alpha });
        Joint { kind: self.kind, placement: placed.placement, link_frame: placed.link_frame, ..self.joint }
    }

    /// The offset added to q: θ of a revolute joint, d of a prismatic one.
    pub fn offset(&self) -> f64 {
        match self.kind {
            JointType::Revolute => self.theta,
            JointType::Prismatic => self.d,
        }
    }
}

/// One row of a DH table, standard (``Robot.dh``) or modified
/// (``Robot.mdh``): the base class of ``Revolute`` and ``Prismatic``, which
/// make one. ``robot.joints[i].dh`` returns the row of a robot's joint.
#[pyclass(name = "DHRow", module = "scara", frozen, subclass)]
pub struct PyRow {
    pub row: Row,
}

impl PyRow {
    /// Adds a property per joint parameter (friction, drive, limits) to the class.
    pub fn add_parameters(class: &Bound<'_, PyType>) -> PyResult<()> {
        add_parameter_properties(class, |row| Ok(row.cast::<PyRow>()?.get().row.joint))
    }

    /// The Python object of `row`: a Revolute or a Prismatic.
    pub fn object(py: Python<'_>, row: Row) -> PyResult<Py<PyAny>> {
        let kind = row.kind;
        let base = PyClassInitializer::from(PyRow { row });
        Ok(match kind {
            JointType::Revolute => Py::new(py, base.add_subclass(Revolute))?.into_any(),
            JointType::Prismatic => Py::new(py, base.add_subclass(Prismatic))?.into_any(),
        })
    }
}

fn make_row(
    kind: JointType,
    [theta, d, a, alpha]: [f64; 4],
    name: Option<String>,
    kwargs: Option<&Bound<'_, PyDict>>,
    what: &str,
) -> PyResult<PyClassInitializer<PyRow>> {
    let given = keywords(kwargs, &[&LINK_KEYS, &JOINT_KEYS[..]], &[], what)?;
    let mut joint = Joint { kind, ..Joint::default() };
    apply_link(&mut joint.link, &given)?;
    apply_joint(&mut joint, &given)?;
    Ok(PyClassInitializer::from(PyRow { row: Row { kind, name, theta, d, a, alpha, joint } }))
}

#[pymethods]
impl PyRow {
    /// ``"revolute"`` or ``"prismatic"``.
    #[getter(r#type)]
    fn kind(&self) -> &'static str {
        scara_io::joint_type_name(self.row.kind)
    }

    /// The joint's name, or None (then j1, j2, … by its place).
    #[getter]
    fn name(&self) -> Option<String> {
        self.row.name.clone()
    }

    /// θ, rad: constant of a prismatic joint; of a revolute one the offset (θ = q + offset).
    #[getter]
    fn theta(&self) -> f64 {
        self.row.theta
    }

    /// d, m: constant of a revolute joint; of a prismatic one the offset (d = q + offset).
    #[getter]
    fn d(&self) -> f64 {
        self.row.d
    }

    /// a, m (of modified DH: a₍ᵢ₋₁₎).
    #[getter]
    fn a(&self) -> f64 {
        self.row.a
    }

    /// α, rad (of modified DH: α₍ᵢ₋₁₎).
    #[getter]
    fn alpha(&self) -> f64 {
        self.row.alpha
    }

    /// The offset added to q: rad (revolute, to θ) or m (prismatic, to d).
    #[getter]
    fn offset(&self) -> f64 {
        self.row.offset()
    }

    /// The link, a ``scara.Link`` in this row's link frame.
    #[getter]
    fn link(&self, py: Python<'_>) -> PyResult<Py<PyLink>> {
        PyLink::object(py, self.row.joint.link)
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other.cast::<PyRow>().is_ok_and(|o| o.get().row == self.row)
    }

    fn __repr__(&self) -> String {
        let r = &self.row;
        let mut parts = Vec::new();
        match r.kind {
            JointType::Revolute => parts.push(format!("d={:?}", r.d)),
            JointType::Prismatic => parts.push(format!("theta={:?}", r.theta)),
        }
        parts.push(format!("a={:?}", r.a));
        parts.push(format!("alpha={:?}", r.alpha));
        if r.offset() != 0.0 {
            parts.push(format!("offset={:?}", r.offset()));
        }
        if let Some(name) = &r.name {
            parts.push(format!("name={name:?}"));
        }
        let j = &r.joint;
        if j.link.mass != 0.0 {
            parts.push(format!("mass={:?}", j.link.mass));
        }
        let class = match r.kind {
            JointType::Revolute => "Revolute",
            JointType::Prismatic => "Prismatic",
        };
        format!("{class}({})", parts.join(", "))
    }
}

/// A revolute joint's row: θ = q + ``offset``, and the constants ``d``,
/// ``a``, ``alpha`` (m, m, rad), as the Robotics Toolbox's ``RevoluteDH``.
///
/// Keywords (SI units), all optional: ``name``; the link: ``mass`` (or
/// ``m``), ``com`` (or ``r``, in the link frame), ``inertia`` (or ``I``:
/// 3×3, six components [ixx, iyy, izz, ixy, ixz, iyz] or three moments,
/// about the centre of mass; or a shape such as ``scara.rod(…)``, which
/// brings its mass and com); at the joint: ``viscous``, ``coulomb`` (c, or
/// (c₊, c₋) signed), ``armature``; the drive, motor side, reflected to the
/// joint as the Robotics Toolbox's ``rne`` does (G²·Jm·q̈ + G²·B·q̇ +
/// |G|·Tc₊ or |G|·Tc₋ by the sign of q̇): ``gear_ratio`` (``G``, default 1),
/// ``motor_inertia`` (``Jm``), ``motor_viscous`` (``B``), ``motor_coulomb``
/// (``Tc``, c or (c₊, c₋)); limits: ``qlim`` (lower, upper),
/// ``velocity_limit``, ``effort_limit``.
#[pyclass(module = "scara", frozen, extends = PyRow)]
pub struct Revolute;

#[pymethods]
impl Revolute {
    #[new]
    #[pyo3(signature = (d = 0.0, a = 0.0, alpha = 0.0, offset = 0.0, *, name = None, **params))]
    fn new(
        d: f64,
        a: f64,
        alpha: f64,
        offset: f64,
        name: Option<String>,
        params: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<PyClassInitializer<Self>> {
        Ok(make_row(JointType::Revolute, [offset, d, a, alpha], name, params, "Revolute")?.add_subclass(Revolute))
    }
}

/// A prismatic joint's row: d = q + ``offset``, and the constants
/// ``theta``, ``a``, ``alpha`` (rad, m, rad), as the Robotics Toolbox's
/// ``PrismaticDH``. The keywords are those of ``Revolute``.
#[pyclass(module = "scara", frozen, extends = PyRow)]
pub struct Prismatic;

#[pymethods]
impl Prismatic {
    #[new]
    #[pyo3(signature = (theta = 0.0, a = 0.0, alpha = 0.0, offset = 0.0, *, name = None, **params))]
    fn new(
        theta: f64,
        a: f64,
        alpha: f64,
        offset: f64,
        name: Option<String>,
        params: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<PyClassInitializer<Self>> {
        Ok(make_row(JointType::Prismatic, [theta, offset, a, alpha], name, params, "Prismatic")?
            .add_subclass(Prismatic))
    }
}

/// A pose argument: None (the identity), a 4×4 homogeneous matrix, or an
/// object with one as ``.A`` (spatialmath's ``SE3``).
pub fn pose_arg(value: Option<&Bound<'_, PyAny>>, name: &str) -> PyResult<Isometry3<f64>> {
    let Some(value) = value.filter(|v| !v.is_none()) else { return Ok(Isometry3::identity()) };
    let value = homogeneous_matrix(value)?;
    let expected = "(4, 4): a homogeneous transform [[R, p], [0, 0, 0, 1]]";
    let (m, _) = crate::states::array_arg(&value, name, &[Some(4), Some(4)], expected)?;
    rigid_transform(&m, name)
}

/// The matrix of a pose argument: the argument itself, or its ``.A`` if it
/// has one and is no array (spatialmath's ``SE3``).
pub fn homogeneous_matrix<'py>(value: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    // Only a missing `.A` is no SE3: an error its property raises is the caller's to see.
    match value.getattr("A") {
        Ok(a) if !value.hasattr("shape")? => Ok(a),
        Ok(_) => Ok(value.clone()),
        Err(err) if err.is_instance_of::<PyAttributeError>(value.py()) => Ok(value.clone()),
        Err(err) => Err(err),
    }
}

/// The rigid transform of the 4×4 homogeneous matrix `m` (row-major), or a
/// `ValueError` naming `name` and what [`rigid_fault`] finds wrong.
pub fn rigid_transform(m: &[f64], name: &str) -> PyResult<Isometry3<f64>> {
    rigid_fault(m).map_err(|fault| {
        PyValueError::new_err(format!(
            "{name} is not a rigid transform ({fault}): expected a 4×4 [[R, p], [0, 0, 0, 1]] with R a rotation"
        ))
    })
}

/// The rigid transform of the 4×4 homogeneous matrix `m` (row-major), or
/// what is wrong with it: a value that is not finite, a last row other than
/// 0 0 0 1, or a rotation block that is no rotation (orthonormal to 1e-9
/// with determinant +1: not scaled, sheared or mirrored).
pub fn rigid_fault(m: &[f64]) -> Result<Isometry3<f64>, &'static str> {
    let r = Matrix3::new(m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]);
    let p = Vector3::new(m[3], m[7], m[11]);
    let bottom = [m[12], m[13], m[14], m[15]];
    if !m.iter().all(|x| x.is_finite()) {
        return Err("a value is not finite");
    }
    if bottom != [0.0, 0.0, 0.0, 1.0] {
        return Err("its last row is not 0, 0, 0, 1");
    }
    if (r.transpose() * r - Matrix3::identity()).amax() >= 1e-9 || r.determinant() <= 0.0 {
        return Err("its rotation block R is not a rotation: RᵀR = I to 1e-9 and det R = +1");
    }
    let rotation = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(r));
    Ok(Isometry3::from_parts(Translation3::from(p), rotation))
}

/// The robot of `rows` under `convention`, with its name, gravity, base and tool.
#[allow(clippy::too_many_arguments)]
pub fn robot_of_rows(
    py: Python<'_>,
    rows: &[Row],
    convention: Convention,
    name: String,
    gravity: Vector3<f64>,
    base: Isometry3<f64>,
    tool: Isometry3<f64>,
    strict: bool,
) -> PyResult<LoadedRobot> {
    let name = robot_name(name)?;
    let names = joint_names(&rows.iter().map(|r| r.name.clone()).collect::<Vec<_>>())?;
    let joints: Vec<Joint> = rows.iter().map(|r| r.joint(convention)).collect();
    let robot = AnyRobot::chain(&joints)
        .and_then(|r| r.with_gravity(gravity))
        .and_then(|r| r.with_base(base))
        .and_then(|r| r.with_tool(tool))
        .map_err(|e| core_error(py, &e, &names))?;
    let mut loaded = built(robot, name, names);
    physical_check(py, &mut loaded, strict)?;
    Ok(loaded)
}

/// Calls `each(i, item)` on the items of iterable `rows` (`what` in
/// messages: "rows", "links"), a `ValueError` once there are more than a
/// robot may have joints ([`CAPACITY`]): an endless iterable stops there.
pub fn each_row<'py>(
    rows: &Bound<'py, PyAny>,
    what: &str,
    mut each: impl FnMut(usize, Bound<'py, PyAny>) -> PyResult<()>,
) -> PyResult<()> {
    for (i, item) in rows.try_iter()?.enumerate() {
        if i == CAPACITY {
            return Err(PyValueError::new_err(format!(
                "{what} holds more than {CAPACITY} joints, the most a robot may have (scara.CAPACITY)"
            )));
        }
        each(i, item?)?;
    }
    Ok(())
}

fn rows_arg(rows: &Bound<'_, PyAny>) -> PyResult<Vec<Row>> {
    let mut out = Vec::new();
    each_row(rows, "rows", |i, item| match item.cast::<PyRow>() {
        Ok(row) => {
            out.push(row.get().row.clone());
            Ok(())
        }
        Err(_) => Err(PyTypeError::new_err(format!(
            "row {} is {}, expected a scara.Revolute or scara.Prismatic",
            i + 1,
            a_type(&item)
        ))),
    })?;
    Ok(out)
}

/// The index of the joint `joint` names: an int (negative from the end) or a joint name.
pub fn joint_arg(loaded: &LoadedRobot, joint: &Bound<'_, PyAny>) -> PyResult<usize> {
    let dof = loaded.robot.dof();
    if let Ok(name) = joint.extract::<String>() {
        return loaded.joint_index(&name).ok_or_else(|| {
            PyValueError::new_err(format!("no joint is named {name:?}; the joints: {}", loaded.joint_names.join(", ")))
        });
    }
    let out_of_range = |i: &dyn std::fmt::Display| {
        PyIndexError::new_err(format!("joint {i} is out of range for a robot of {dof} joints"))
    };
    if !joint.is_instance_of::<PyInt>() && joint.call_method0("__index__").is_err() {
        return Err(PyTypeError::new_err("a joint is an int index or a joint name"));
    }
    // An int past isize (10**30) is out of range, not of the wrong type.
    let Ok(i) = joint.extract::<isize>() else { return Err(out_of_range(joint)) };
    let k = if i < 0 { i + dof as isize } else { i };
    if k < 0 || k >= dof as isize {
        return Err(out_of_range(&i));
    }
    Ok(k as usize)
}

fn gravity_arg(gravity: &Bound<'_, PyAny>) -> PyResult<Vector3<f64>> {
    vector3(gravity, "gravity")
}

#[pymethods]
impl PyRobot {
    /// A robot of standard (distal) DH rows, base to tip: for row i,
    /// A = Rz(θ)·Tz(d)·Tx(a)·Rx(α), q added to θ (``Revolute``) or d
    /// (``Prismatic``), each link described in its DH frame i, as the
    /// Robotics Toolbox's ``DHRobot``.
    ///
    /// Args:
    ///     rows: ``scara.Revolute`` and ``scara.Prismatic`` rows.
    ///     name: the robot's name.
    ///     gravity: the gravity vector in the world frame, m/s², shape (3,).
    ///     base: frame 0 in the world, a 4×4 homogeneous matrix (or an
    ///         object with one as ``.A``, e.g. spatialmath's SE3); None for
    ///         the identity.
    ///     tool: the tool frame in the last link's frame, the same way.
    ///     strict: refuse inertias that break the triangle inequality
    ///         (``RobotError``) instead of computing them as given with a
    ///         ``PhysicalConsistencyWarning`` (literature tables have them).
    ///
    /// Raises:
    ///     TypeError: a row is not a ``Revolute`` or ``Prismatic``.
    ///     ValueError: two rows have one name, or a pose is not rigid.
    ///     RobotError: a row's numbers are not a valid robot (negative mass,
    ///         an inertia no rigid body has, …), naming the joint and quantity.
    #[staticmethod]
    #[pyo3(signature = (rows, *, name = "robot", gravity = None, base = None, tool = None, strict = false))]
    fn dh(
        py: Python<'_>,
        rows: &Bound<'_, PyAny>,
        name: &str,
        gravity: Option<&Bound<'_, PyAny>>,
        base: Option<&Bound<'_, PyAny>>,
        tool: Option<&Bound<'_, PyAny>>,
        strict: bool,
    ) -> PyResult<Self> {
        from_rows(py, rows, Convention::Dh, name.to_string(), gravity, base, tool, strict)
    }

    /// A robot of modified (proximal, Craig) DH rows, base to tip: for row
    /// i, A = Rx(α)·Tx(a)·Rz(θ)·Tz(d) with a, α those of the link before
    /// (a₍ᵢ₋₁₎, α₍ᵢ₋₁₎), q added to θ or d, each link described in frame i,
    /// as the Robotics Toolbox's ``DHRobot`` of ``RevoluteMDH`` rows. The
    /// arguments are those of ``Robot.dh``.
    #[staticmethod]
    #[pyo3(signature = (rows, *, name = "robot", gravity = None, base = None, tool = None, strict = false))]
    fn mdh(
        py: Python<'_>,
        rows: &Bound<'_, PyAny>,
        name: &str,
        gravity: Option<&Bound<'_, PyAny>>,
        base: Option<&Bound<'_, PyAny>>,
        tool: Option<&Bound<'_, PyAny>>,
        strict: bool,
    ) -> PyResult<Self> {
        from_rows(py, rows, Convention::Mdh, name.to_string(), gravity, base, tool, strict)
    }

    /// A copy of the robot with link ``joint`` (an index or a joint name)
    /// changed: any of ``mass`` (``m``), ``com`` (``r``) and ``inertia``
    /// (``I``, or a shape such as ``scara.rod(…)``), as a row takes them.
    /// The robot itself is unchanged; for parameter sweeps.
    ///
    /// Raises:
    ///     IndexError, ValueError: no such joint.
    ///     RobotError: the new link is not valid.
    #[pyo3(signature = (joint, **link))]
    fn replace_link(
        &self,
        py: Python<'_>,
        joint: &Bound<'_, PyAny>,
        link: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let model = self.model();
        let i = joint_arg(&model, joint)?;
        let given = keywords(link, &[&LINK_KEYS], &[], "replace_link")?;
        let mut joints = model.robot.joints().to_vec();
        apply_link(&mut joints[i].link, &given)?;
        let mut changed = rebuilt(py, &model, &joints)?;
        physical_check(py, &mut changed, false)?;
        Ok(PyRobot::new(changed))
    }

    /// A copy of the robot with joint ``joint`` (an index or a joint name)
    /// changed: any of ``viscous``, ``coulomb``, ``armature``, the drive's
    /// ``gear_ratio`` (``G``), ``motor_inertia`` (``Jm``), ``motor_viscous``
    /// (``B``) and ``motor_coulomb`` (``Tc``), ``qlim``, ``velocity_limit``,
    /// ``effort_limit`` and ``name``, as a row takes them. The robot itself is unchanged.
    ///
    /// Raises:
    ///     IndexError, ValueError: no such joint, or the name is taken.
    ///     RobotError: the new values are not valid.
    #[pyo3(signature = (joint, **params))]
    fn replace_joint(
        &self,
        py: Python<'_>,
        joint: &Bound<'_, PyAny>,
        params: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let model = self.model();
        let i = joint_arg(&model, joint)?;
        let given = keywords(params, &[&JOINT_KEYS[..]], &["name"], "replace_joint")?;
        let mut joints = model.robot.joints().to_vec();
        apply_joint(&mut joints[i], &given)?;
        let mut renamed = LoadedRobot::clone(&model);
        if let Some(name) = params.map(|p| p.get_item("name")).transpose()?.flatten() {
            let mut names: Vec<Option<String>> = model.joint_names.iter().cloned().map(Some).collect();
            names[i] = Some(name.extract()?);
            renamed.joint_names = joint_names(&names)?;
        }
        rebuilt(py, &renamed, &joints).map(PyRobot::new)
    }
}

#[allow(clippy::too_many_arguments)]
fn from_rows(
    py: Python<'_>,
    rows: &Bound<'_, PyAny>,
    convention: Convention,
    name: String,
    gravity: Option<&Bound<'_, PyAny>>,
    base: Option<&Bound<'_, PyAny>>,
    tool: Option<&Bound<'_, PyAny>>,
    strict: bool,
) -> PyResult<PyRobot> {
    let rows = rows_arg(rows)?;
    let gravity = gravity.map(gravity_arg).transpose()?.unwrap_or(Vector3::from(scara_io::DEFAULT_GRAVITY));
    let (base, tool) = (pose_arg(base, "base")?, pose_arg(tool, "tool")?);
    robot_of_rows(py, &rows, convention, name, gravity, base, tool, strict).map(PyRobot::new)
}
