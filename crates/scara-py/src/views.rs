//! Read-only views of a robot's parameters: `robot.joints[i]`,
//! `robot.links[i]`, `robot.limits`, and the DH table a robot's placements
//! are, where they are one.

use numpy::{IntoPyArray, PyArray2};
use pyo3::prelude::*;
use pyo3::types::{PyTuple, PyType};
use scara_core::{Joint, JointType};
use scara_io::{dh_table, AnyRobot, DhConvention, DhRow, LoadedRobot};

use crate::builder::{homogeneous, PyRow, Row};
use crate::link::PyLink;
use crate::parameters::add_parameter_properties;
use crate::robot::PyRobot;

/// The rows of the robot's DH table, with its joints' names and dynamics.
pub fn dh_rows(loaded: &LoadedRobot) -> Option<(DhConvention, Vec<Row>)> {
    let (convention, table) = dh_table(&loaded.robot)?;
    let rows = table
        .iter()
        .zip(loaded.robot.joints())
        .zip(&loaded.joint_names)
        .map(|((&DhRow { theta, d, a, alpha }, joint), name)| Row {
            kind: joint.kind,
            name: Some(name.clone()),
            theta,
            d,
            a,
            alpha,
            joint: *joint,
        })
        .collect();
    Some((convention, rows))
}

/// One joint of a robot, read-only: ``robot.joints[i]``. Its link is
/// ``.link`` (also ``robot.links[i]``); its DH row, where the robot is a DH
/// table, ``.dh``. Limits are None where there is none.
/// Its friction, drive and limits are properties of
/// [`scara_io::parameters::PARAMETERS`], added by [`JointView::add_parameters`].
#[pyclass(name = "Joint", module = "scara", frozen)]
pub struct JointView {
    index: usize,
    name: String,
    joint: Joint,
    row: Option<Row>,
}

impl JointView {
    /// Adds a property per joint parameter to the class.
    pub fn add_parameters(class: &Bound<'_, PyType>) -> PyResult<()> {
        add_parameter_properties(class, |view| Ok(view.cast::<JointView>()?.get().joint))
    }
}

#[pymethods]
impl JointView {
    /// The joint's place in q, from 0.
    #[getter]
    fn index(&self) -> usize {
        self.index
    }

    /// The joint's name.
    #[getter]
    fn name(&self) -> String {
        self.name.clone()
    }

    /// ``"revolute"`` or ``"prismatic"``.
    #[getter(r#type)]
    fn kind(&self) -> &'static str {
        scara_io::joint_type_name(self.joint.kind)
    }

    /// The index of the parent joint, None for the base.
    #[getter]
    fn parent(&self) -> Option<usize> {
        self.joint.parent
    }

    /// The link the joint moves, a ``scara.Link`` in the link's frame.
    #[getter]
    fn link(&self, py: Python<'_>) -> PyResult<Py<PyLink>> {
        PyLink::object(py, self.joint.link)
    }

    /// The joint's DH row (a ``Revolute`` or ``Prismatic`` with every
    /// parameter of the joint), None unless the robot is a DH table
    /// (``robot.convention``).
    #[getter]
    fn dh(&self, py: Python<'_>) -> PyResult<Option<Py<PyAny>>> {
        self.row.clone().map(|r| PyRow::object(py, r)).transpose()
    }

    /// From the parent's link frame (or frame 0) to the joint frame at
    /// q = 0, whose z axis the joint turns about or slides along; 4×4.
    #[getter]
    fn placement<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        homogeneous(py, &self.joint.placement)
    }

    /// From the moved joint frame to the link's frame (DH frame i), 4×4.
    #[getter]
    fn link_frame<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        homogeneous(py, &self.joint.link_frame)
    }

    fn __repr__(&self) -> String {
        let l = &self.joint.link;
        format!("<scara.Joint {} {:?}: {}, link of {} kg>", self.index, self.name, self.kind(), l.mass)
    }
}

/// Every joint's limits as arrays, ``robot.limits``: ``position`` (dof, 2)
/// (lower, upper), ``velocity`` (dof,) and ``effort`` (dof,), in SI units;
/// −inf / inf where a joint has no limit.
#[pyclass(name = "Limits", module = "scara", frozen)]
pub struct LimitsView {
    position: Vec<[f64; 2]>,
    velocity: Vec<f64>,
    effort: Vec<f64>,
}

#[pymethods]
impl LimitsView {
    /// (lower, upper) per joint, rad or m, shape (dof, 2); ∓inf where none.
    #[getter]
    fn position<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let rows: Vec<Vec<f64>> = self.position.iter().map(|p| p.to_vec()).collect();
        PyArray2::from_vec2(py, &rows).expect("rows of two")
    }

    /// Largest speed per joint, rad/s or m/s, shape (dof,); inf where none.
    #[getter]
    fn velocity<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        self.velocity.clone().into_pyarray(py).into_any()
    }

    /// Largest effort per joint, N·m or N, shape (dof,); inf where none.
    #[getter]
    fn effort<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        self.effort.clone().into_pyarray(py).into_any()
    }

    fn __repr__(&self) -> String {
        format!("<scara.Limits of {} joints>", self.velocity.len())
    }
}

#[pymethods]
impl PyRobot {
    /// The joints, read-only: a tuple of ``scara.Joint``, in the order of q.
    #[getter]
    fn joints<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyTuple>> {
        let model = self.model();
        let mut rows = dh_rows(&model).map(|(_, rows)| rows.into_iter().map(Some).collect::<Vec<_>>());
        let views = model.robot.joints().iter().enumerate().map(|(index, joint)| JointView {
            index,
            name: model.joint_names[index].clone(),
            joint: *joint,
            row: rows.as_mut().and_then(|r| r[index].take()),
        });
        let objects = views.map(|v| Py::new(py, v)).collect::<PyResult<Vec<_>>>()?;
        PyTuple::new(py, objects)
    }

    /// The links, read-only: a tuple of ``scara.Link``, link i in its frame
    /// (DH frame i, or the URDF link frame).
    #[getter]
    fn links<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyTuple>> {
        let model = self.model();
        let links = model.robot.joints().iter().map(|j| PyLink::object(py, j.link)).collect::<PyResult<Vec<_>>>()?;
        PyTuple::new(py, links)
    }

    /// Every joint's limits: ``.position`` (dof, 2), ``.velocity`` and
    /// ``.effort`` (dof,), SI units, ∓inf where a joint has no limit.
    #[getter]
    fn limits(&self) -> LimitsView {
        let model = self.model();
        let joints = model.robot.joints();
        let inf = f64::INFINITY;
        LimitsView {
            position: joints.iter().map(|j| j.limits.position.unwrap_or([-inf, inf])).collect(),
            velocity: joints.iter().map(|j| j.limits.velocity.unwrap_or(inf)).collect(),
            effort: joints.iter().map(|j| j.limits.effort.unwrap_or(inf)).collect(),
        }
    }

    /// Frame 0 in the world, a 4×4 homogeneous matrix (the ``base`` of
    /// ``Robot.dh``, the robot file's ``base``).
    #[getter]
    fn base<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        homogeneous(py, &self.model().robot.base())
    }

    /// The tool frame in the last link's frame, a 4×4 homogeneous matrix.
    #[getter]
    fn tool<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        homogeneous(py, &self.model().robot.tool())
    }

    /// ``"dh"`` or ``"mdh"`` when the robot's joints are a chain of standard
    /// or modified DH rows (whichever front door built it), else None.
    #[getter]
    fn convention(&self) -> Option<&'static str> {
        dh_table(&self.model().robot).map(|(c, _)| c.key())
    }
}

/// The joints' types as letters, base to tip: R revolute, P prismatic.
pub fn letters(robot: &AnyRobot) -> String {
    robot
        .joints()
        .iter()
        .map(|j| match j.kind {
            JointType::Revolute => 'R',
            JointType::Prismatic => 'P',
        })
        .collect()
}
