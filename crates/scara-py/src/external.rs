//! What the environment adds to a robot: a payload carried at the tool
//! (`with_payload`) and the wrenches of `rnea`'s `tool_wrench` and
//! `link_wrenches` arguments.

use std::ops::Range;

use pyo3::prelude::*;
use scara_core::nalgebra::Vector3;
use scara_core::{Link, Wrenches};

use crate::errors::{dimension_error, numerical_error, shape_text};
use crate::robot::PyRobot;
use crate::states::{state_arg, StateArg};

/// The wrench arguments of one `rnea` call, read and checked: each a single
/// wrench (set) for every state, or one per state of the batch.
pub struct WrenchArgs<'py> {
    tool: Option<StateArg<'py>>,
    links: Option<StateArg<'py>>,
}

impl<'py> WrenchArgs<'py> {
    /// Reads `tool_wrench` ((6,) or (N, 6)) and `link_wrenches` ((dof, 6) or
    /// (N, dof, 6)); `states` is the batch of the state arguments. One that
    /// shares memory with `out` (its bytes `out_bounds`) is read through a copy.
    pub fn new(
        py: Python<'py>,
        tool: Option<&Bound<'py, PyAny>>,
        links: Option<&Bound<'py, PyAny>>,
        dof: usize,
        states: Option<usize>,
        joint_names: &[String],
        out_bounds: Option<&Range<usize>>,
    ) -> PyResult<Option<Self>> {
        let read = |ob: Option<&Bound<'py, PyAny>>, name: &str, per: &[usize]| -> PyResult<Option<StateArg<'py>>> {
            let Some(ob) = ob.filter(|o| !o.is_none()) else { return Ok(None) };
            let arg = state_arg(ob, name, per)?.apart_from(py, name, out_bounds)?;
            if arg.batch.is_some() && arg.batch != states {
                let mut shape: Vec<usize> = arg.batch.into_iter().collect();
                shape.extend(per);
                let expected = match states {
                    Some(n) => {
                        let batch: Vec<usize> = std::iter::once(n).chain(per.iter().copied()).collect();
                        format!("{} or {} like the states", shape_text(per), shape_text(&batch))
                    }
                    None => format!("{} for one state", shape_text(per)),
                };
                return Err(dimension_error(py, name, &expected, &shape));
            }
            if let Some(at) = arg.values().iter().position(|v| !v.is_finite()) {
                let joint = (per.len() == 2).then(|| at / 6 % dof.max(1));
                let message =
                    format!("{name} holds {} (value {at} of it): every argument must be finite", arg.values()[at]);
                return Err(numerical_error(py, joint, name, joint_names, message));
            }
            Ok(Some(arg))
        };
        let tool = read(tool, "tool_wrench", &[6])?;
        let links = read(links, "link_wrenches", &[dof, 6])?;
        Ok((tool.is_some() || links.is_some()).then_some(WrenchArgs { tool, links }))
    }

    /// The values, which (unlike the arguments) may cross threads.
    pub fn rows(&self) -> WrenchRows<'_> {
        WrenchRows { tool: self.tool.as_ref().map(Rows::of), links: self.links.as_ref().map(Rows::of) }
    }
}

/// One wrench argument's values: a row for every state, or one for all.
#[derive(Clone, Copy)]
struct Rows<'a> {
    values: &'a [f64],
    batched: bool,
}

impl<'a> Rows<'a> {
    fn of(arg: &'a StateArg<'_>) -> Self {
        Rows { values: arg.values(), batched: arg.batch.is_some() }
    }

    fn of_state(&self, state: usize, width: usize) -> &'a [f64] {
        let at = if self.batched { state * width } else { 0 };
        &self.values[at..at + width]
    }
}

/// The values of [`WrenchArgs`].
#[derive(Clone, Copy)]
pub struct WrenchRows<'a> {
    tool: Option<Rows<'a>>,
    links: Option<Rows<'a>>,
}

impl<'a> WrenchRows<'a> {
    /// The wrenches on state `state` of the batch, of a robot of `dof` joints.
    pub fn of_state(&self, state: usize, dof: usize) -> Wrenches<'a> {
        let tool = self.tool.map(|t| {
            let w = t.of_state(state, 6);
            [w[0], w[1], w[2], w[3], w[4], w[5]]
        });
        let links = self.links.map_or(&[][..], |l| l.of_state(state, 6 * dof).as_chunks::<6>().0);
        Wrenches { tool, links }
    }
}

#[pymethods]
impl PyRobot {
    /// The same robot carrying a payload: a rigid body fixed to the tool
    /// frame, seen by every method (RNEA, Lagrange, the mass matrix, forward
    /// dynamics, simulation). A robot carries one payload: this replaces any
    /// payload it had (``with_payload(0)`` removes it).
    ///
    /// Args:
    ///     mass: kg, zero or positive.
    ///     com: its centre of mass in the tool frame, m.
    ///     inertia: ``(ixx, iyy, izz, ixy, ixz, iyz)`` about its centre of
    ///         mass, tool-frame axes, kg·m².
    ///
    /// Returns:
    ///     A new Robot; this one is unchanged.
    ///
    /// Raises:
    ///     RobotError: a negative mass, a number that is not finite, an
    ///         inertia that is not symmetric positive semi-definite.
    #[pyo3(
        signature = (mass, com = [0.0; 3], inertia = [0.0; 6]),
        text_signature = "(self, /, mass, com=(0.0, 0.0, 0.0), inertia=(0.0, 0.0, 0.0, 0.0, 0.0, 0.0))"
    )]
    fn with_payload(&self, py: Python<'_>, mass: f64, com: [f64; 3], inertia: [f64; 6]) -> PyResult<PyRobot> {
        let mut model = scara_io::LoadedRobot::clone(&self.model());
        let payload = Link::from_components(mass, Vector3::from(com), inertia);
        model.robot = model
            .robot
            .clone()
            .with_payload(payload)
            .map_err(|e| crate::errors::core_error(py, &e, &model.joint_names))?;
        Ok(PyRobot::new(model))
    }

    /// The payload at the tool: ``(mass, com, inertia)`` as ``with_payload``
    /// takes them (zeros when there is none).
    #[getter]
    fn payload(&self) -> (f64, [f64; 3], [f64; 6]) {
        let p = self.model().robot.payload();
        let i = &p.inertia;
        (p.mass, [p.com.x, p.com.y, p.com.z], [i[(0, 0)], i[(1, 1)], i[(2, 2)], i[(0, 1)], i[(0, 2)], i[(1, 2)]])
    }
}
