//! Identification from Python: `Robot.regressor`, `Robot.parameters`,
//! `Robot.parameter_names`, `Robot.base_parameters`, and the functions
//! `scara.identify`, `scara.identify_from_samples` and `scara.excitation`,
//! thin wrappers over scara-core's regressor and scara-identify.

use std::cell::RefCell;
use std::sync::{Arc, Mutex};

use numpy::ndarray::{Array2, Array3};
use numpy::IntoPyArray;
use pyo3::exceptions::{PyKeyboardInterrupt, PyUserWarning, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyTuple;
use scara_core::nalgebra::{DMatrix, DMatrixViewMut};
use scara_core::{parameter_count, parameters, regressor_into, Friction, Quantity, State};
use scara_identify::{BaseParameters, Data, Excitation, ExcitationLimits, IdentifyError, Weights, BASE_SEED};
use scara_io::LoadedRobot;
use scara_run::on_fitted;

use crate::compute::{compute, Output, PARALLEL_FROM_SLOW};
use crate::errors::{core_error, error, Kind};
use crate::limits::SignalClock;
use crate::model::{friction_switch, Model};
use crate::motion::{sample_with, Motion};
use crate::robot::PyRobot;
use crate::states::array_arg;

/// The Python exception of an identification error.
fn identify_error(py: Python<'_>, err: &IdentifyError, joint_names: &[String]) -> PyErr {
    match err {
        IdentifyError::Length { .. } | IdentifyError::NoSamples { .. } => {
            error(py, Kind::Dimension, err.to_string(), &[])
        }
        IdentifyError::NonFinite { .. } => error(py, Kind::Numerical, err.to_string(), &[]),
        IdentifyError::Excitation { .. } => error(py, Kind::Motion, err.to_string(), &[]),
        IdentifyError::Core(e) => core_error(py, e, joint_names),
        _ => PyValueError::new_err(err.to_string()),
    }
}

/// Runs identification `work` with the GIL released, its loops polling the
/// signal handlers every `SIGNAL_INTERVAL`: Ctrl-C stops it with the
/// handler's exception (KeyboardInterrupt), other errors as their classes.
fn detached<T: Send>(
    py: Python<'_>,
    joint_names: &[String],
    work: impl FnOnce() -> scara_identify::Result<T> + Send,
) -> PyResult<T> {
    let raised: Arc<Mutex<Option<PyErr>>> = Arc::default();
    let seen = raised.clone();
    let done = py.detach(move || {
        let clock = RefCell::new(SignalClock::new());
        let stop = move || match clock.borrow_mut().check() {
            Ok(()) => false,
            Err(err) => {
                *seen.lock().unwrap_or_else(|p| p.into_inner()) = Some(err);
                true
            }
        };
        scara_identify::interruptible(stop, work)
    });
    match done {
        Ok(value) => Ok(value),
        Err(IdentifyError::Interrupted) => Err(raised
            .lock()
            .unwrap_or_else(|p| p.into_inner())
            .take()
            .unwrap_or_else(|| PyKeyboardInterrupt::new_err("interrupted"))),
        Err(e) => Err(identify_error(py, &e, joint_names)),
    }
}

fn base_of(py: Python<'_>, model: &Model, friction: Friction) -> PyResult<BaseParameters> {
    let fitted = model.fitted();
    detached(py, &model.joint_names, || on_fitted!(fitted, |r| scara_identify::base_parameters(r, friction, BASE_SEED)))
}

#[pymethods]
impl PyRobot {
    /// The joint-torque regressor Y(q, q̇, q̈): τ = Y π, with π
    /// ``parameters(friction)`` in the order of ``parameter_names(friction)``:
    /// per link ``m, mx, my, mz, Ixx, Iyy, Izz, Ixy, Ixz, Iyz`` (the first
    /// moment m·c and the inertia about the link frame's origin, link axes),
    /// then per joint ``fv, fc, Ia`` (viscous, Coulomb, armature: the totals
    /// of the joint and its drive, reflected), or ``Ia`` alone without
    /// friction. The Coulomb column is sign(q̇): Y π equals ``rnea`` for
    /// symmetric Coulomb friction.
    ///
    /// Returns:
    ///     float64, shape (dof, p) or (N, dof, p).
    #[pyo3(signature = (q, qd, qdd, friction = true))]
    fn regressor<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        qdd: &Bound<'py, PyAny>,
        friction: bool,
    ) -> PyResult<Bound<'py, PyAny>> {
        let friction = friction_switch(friction);
        let model = self.model();
        let (dof, p) = (model.robot.dof(), parameter_count(model.robot.dof(), friction));
        let output = Output::blocks(Quantity::Torque, p);
        on_fitted!(model.fitted(), |robot| compute(
            py,
            &model,
            robot,
            [(q, "q"), (qd, "qd"), (qdd, "qdd")],
            &[dof, p],
            output,
            PARALLEL_FROM_SLOW,
            None,
            |r, s, [q, qd, qdd], out| {
                // The core writes column-major: its transpose, p × dof, is row-major (dof, p).
                let mut y = DMatrix::zeros(dof, p);
                regressor_into(r, &mut s.ws, &State::new(q, qd), qdd, friction, y.as_view_mut())?;
                DMatrixViewMut::from_slice(out, p, dof).tr_copy_from(&y);
                Ok(())
            },
        ))
    }

    /// The robot's parameters π (see ``regressor``), float64 of shape (p,):
    /// the payload is part of the tool's link, the friction and armature
    /// the totals of the joint and its drive, the Coulomb level the mean of
    /// its two directions.
    #[pyo3(signature = (friction = true))]
    fn parameters<'py>(&self, py: Python<'py>, friction: bool) -> Bound<'py, PyAny> {
        parameters(&self.model().robot, friction_switch(friction)).into_pyarray(py).into_any()
    }

    /// The names of the parameters: ``m1, mx1, …, Iyz1, …, fv1, fc1, Ia1, …``.
    #[pyo3(signature = (friction = true))]
    fn parameter_names(&self, friction: bool) -> Vec<String> {
        scara_identify::parameter_names(self.model().robot.dof(), friction_switch(friction))
    }

    /// The base parameters: the combinations of the parameters that the
    /// joint torques determine, from the regressor stacked over random
    /// states (seeded) by QR with column pivoting.
    #[pyo3(signature = (friction = true))]
    fn base_parameters(&self, py: Python<'_>, friction: bool) -> PyResult<PyBaseParameters> {
        let model = self.model();
        let base = base_of(py, &model, friction_switch(friction))?;
        Ok(PyBaseParameters { model, base: Arc::new(base) })
    }
}

/// The base parameters of a robot: ``len()``, ``names``, ``values``,
/// ``regressor(q, qd, qdd)``; ``independent`` (indices of the parameters
/// kept) and ``regrouping`` (K, b × p: β = K π).
#[pyclass(name = "BaseParameters", module = "scara", frozen)]
pub struct PyBaseParameters {
    model: Arc<Model>,
    base: Arc<BaseParameters>,
}

#[pymethods]
impl PyBaseParameters {
    fn __len__(&self) -> usize {
        self.base.len()
    }

    /// Each base parameter as its combination of parameters, e.g. ``Izz1 + Iyy2 + 0.09*m2``.
    #[getter]
    fn names(&self) -> Vec<String> {
        self.base.names.clone()
    }

    /// This robot's base parameters, float64 of shape (b,).
    #[getter]
    fn values<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        self.base.values.clone().into_pyarray(py).into_any()
    }

    /// Indices into ``parameter_names`` of the parameters kept, one per base parameter.
    #[getter]
    fn independent(&self) -> Vec<usize> {
        self.base.independent.clone()
    }

    /// The names of the standard parameters (``parameter_names``) that no
    /// base parameter isolates: joint torques determine them only in
    /// combination with others (or not at all), so an identified robot's
    /// values of them are the prior's, moved only as the combinations require.
    #[getter]
    fn undetermined(&self) -> Vec<String> {
        let names = scara_identify::parameter_names(self.model.robot.dof(), self.base.friction);
        self.base.undetermined().into_iter().map(|c| names[c].clone()).collect()
    }

    /// The regrouping matrix K (b × p): base = K @ parameters.
    #[getter]
    fn regrouping<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        matrix(py, &self.base.regroup)
    }

    /// The base regressor: τ = W β, shape (dof, b) or (N, dof, b).
    fn regressor<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        qdd: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        base_regressor(py, &self.model, &self.base, q, qd, qdd)
    }

    fn __repr__(&self) -> String {
        format!("BaseParameters({} of {} parameters of {})", self.base.len(), self.base.standard, self.model.name)
    }
}

fn matrix<'py>(py: Python<'py>, m: &DMatrix<f64>) -> Bound<'py, PyAny> {
    Array2::from_shape_fn((m.nrows(), m.ncols()), |(r, c)| m[(r, c)]).into_pyarray(py).into_any()
}

fn base_regressor<'py>(
    py: Python<'py>,
    model: &Model,
    base: &BaseParameters,
    q: &Bound<'py, PyAny>,
    qd: &Bound<'py, PyAny>,
    qdd: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyAny>> {
    let (dof, b) = (model.robot.dof(), base.len());
    let output = Output::blocks(Quantity::Torque, b);
    on_fitted!(model.fitted(), |robot| compute(
        py,
        model,
        robot,
        [(q, "q"), (qd, "qd"), (qdd, "qdd")],
        &[dof, b],
        output,
        PARALLEL_FROM_SLOW,
        None,
        |r, s, [q, qd, qdd], out| {
            let mut full = DMatrix::zeros(dof, base.standard);
            base.regressor_into(r, &mut s.ws, &State::new(q, qd), qdd, &mut full, out).map_err(|e| match e {
                IdentifyError::Core(e) => e,
                _ => scara_core::Error::NonFinite { joint: None, quantity: Quantity::Output },
            })
        },
    ))
}

/// Rows (N, dof) of argument `name`, N that of argument `like` where given.
fn series(ob: &Bound<'_, PyAny>, name: &str, dof: usize, like: Option<(usize, &str)>) -> PyResult<(Vec<f64>, usize)> {
    let expected = match like {
        Some((n, like)) => format!("({n}, {dof}): one row per sample, like {like}"),
        None => format!("(N, {dof}): one row per sample, one column per joint"),
    };
    let (values, shape) = array_arg(ob, name, &[like.map(|(n, _)| n), Some(dof)], &expected)?;
    Ok((values, shape[0]))
}

/// The weighting: ``"auto"`` (the default, also None), as the command line's
/// default; ``"ols"`` for ordinary least squares; or one weight per joint.
fn weights_arg(ob: Option<&Bound<'_, PyAny>>) -> PyResult<Weights> {
    let Some(ob) = ob.filter(|o| !o.is_none()) else { return Ok(Weights::Auto) };
    if let Ok(text) = ob.extract::<String>() {
        return match text.as_str() {
            "auto" => Ok(Weights::Auto),
            "ols" => Ok(Weights::None),
            other => Err(PyValueError::new_err(format!(
                "weights must be \"auto\", \"ols\" or one number per joint, not {other:?}"
            ))),
        };
    }
    Ok(Weights::Given(array_arg(ob, "weights", &[None], "(dof,)")?.0))
}

/// The result of ``scara.identify``: the base parameters' estimates and
/// their standard deviations, the fit's quality, predictions, and a
/// physically consistent robot.
#[pyclass(name = "Identification", module = "scara", frozen)]
pub struct PyIdentification {
    model: Arc<Model>,
    base: Arc<BaseParameters>,
    fit: scara_identify::Identification,
}

#[pymethods]
impl PyIdentification {
    /// The base parameters identified (``base``'s combinations), shape (b,).
    #[getter]
    fn estimates<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        self.fit.estimates.clone().into_pyarray(py).into_any()
    }

    /// Their standard deviations, shape (b,).
    #[getter]
    fn std_devs<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        self.fit.std_devs.clone().into_pyarray(py).into_any()
    }

    /// Their covariance, shape (b, b).
    #[getter]
    fn covariance<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        matrix(py, &self.fit.covariance)
    }

    /// The names of the base parameters.
    #[getter]
    fn names(&self) -> Vec<String> {
        self.base.names.clone()
    }

    /// The base parameters of the robot given (the prior): kinematics, names, regrouping.
    #[getter]
    fn base(&self) -> PyBaseParameters {
        PyBaseParameters { model: self.model.clone(), base: self.base.clone() }
    }

    /// The RMS of each joint's residual τ − W β̂, N·m or N, shape (dof,).
    #[getter]
    fn residual_rms<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        self.fit.residual_rms.clone().into_pyarray(py).into_any()
    }

    /// The condition number of the stacked base regressor.
    #[getter]
    fn condition_number(&self) -> f64 {
        self.fit.condition_number
    }

    /// The weights of the joints' equations (ones for ordinary least squares).
    #[getter]
    fn weights<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        self.fit.weights.clone().into_pyarray(py).into_any()
    }

    /// The samples used.
    #[getter]
    fn samples(&self) -> usize {
        self.fit.samples
    }

    /// The base parameters the data excite weakly (kept, with their
    /// standard deviations; see ``warnings``).
    #[getter]
    fn weakly_identified(&self) -> Vec<String> {
        self.fit.weakly_identified.iter().map(|&k| self.base.names[k].clone()).collect()
    }

    /// What to know of this fit, also issued as UserWarning by ``identify``:
    /// the weakly identified combinations with their standard deviations,
    /// and the standard parameters the torques cannot determine alone
    /// (``base.undetermined``).
    #[getter]
    fn warnings(&self) -> Vec<String> {
        self.fit.warnings(&self.base, &scara_identify::parameter_names(self.model.robot.dof(), self.base.friction))
    }

    /// Validates the fit on a second recording: the RMS error (N·m or N) of
    /// each joint's torques that the estimates predict along it, shape (dof,).
    ///
    /// Args:
    ///     q, qd, qdd: the second motion, each (N, dof).
    ///     tau: the torques measured along it, (N, dof).
    fn validate<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        qdd: &Bound<'py, PyAny>,
        tau: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let dof = self.model.robot.dof();
        let (q, n) = series(q, "q", dof, None)?;
        let (qd, _) = series(qd, "qd", dof, Some((n, "q")))?;
        let (qdd, _) = series(qdd, "qdd", dof, Some((n, "q")))?;
        let (tau, _) = series(tau, "tau", dof, Some((n, "q")))?;
        let data = Data { q: &q, qd: &qd, qdd: &qdd, tau: &tau };
        let (fitted, names) = (self.model.fitted(), &self.model.joint_names);
        let rms = detached(py, names, || {
            on_fitted!(fitted, |r| scara_identify::validate(r, &self.base, &self.fit.estimates, &data, names))
        })?;
        Ok(rms.into_pyarray(py).into_any())
    }

    /// The torques the identified parameters predict, shape (dof,) or (N, dof).
    fn predict<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        qdd: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let (base, beta) = (&self.base, &self.fit.estimates);
        let dof = self.model.robot.dof();
        on_fitted!(self.model.fitted(), |robot| compute(
            py,
            &self.model,
            robot,
            [(q, "q"), (qd, "qd"), (qdd, "qdd")],
            &[dof],
            Output::TORQUE,
            PARALLEL_FROM_SLOW,
            None,
            |r, s, [q, qd, qdd], out| {
                let mut full = DMatrix::zeros(dof, base.standard);
                let mut w = vec![0.0; dof * base.len()];
                base.regressor_into(r, &mut s.ws, &State::new(q, qd), qdd, &mut full, &mut w)
                    .map_err(|_| scara_core::Error::NonFinite { joint: None, quantity: Quantity::Output })?;
                for (j, t) in out.iter_mut().enumerate() {
                    *t = w[j * beta.len()..(j + 1) * beta.len()].iter().zip(beta).map(|(a, b)| a * b).sum();
                }
                Ok(())
            },
        ))
    }

    /// A full robot, physically consistent (every link's mass ≥ 0 and its
    /// pseudo-inertia positive semi-definite, so its inertia is too), whose
    /// base parameters are the estimates (within 3 standard deviations): the
    /// nearest to the prior robot's parameters, by alternating projections.
    /// Raises ValueError when no consistent robot reproduces the estimates.
    #[getter]
    fn robot(&self, py: Python<'_>) -> PyResult<PyRobot> {
        let (prior, fitted) = (&self.model.robot, self.model.fitted());
        let (estimates, std_devs) = (&self.fit.estimates, &self.fit.std_devs);
        let robot = detached(py, &self.model.joint_names, || {
            let pi = on_fitted!(fitted, |r| scara_identify::consistent_parameters(r, &self.base, estimates, std_devs))?;
            scara_identify::robot_with_parameters(prior, self.base.friction, &pi)
        })?;
        let mut loaded = LoadedRobot { robot, ..LoadedRobot::clone(&self.model) };
        loaded.name = format!("{} (identified)", self.model.name);
        loaded.warnings.clear();
        loaded.physical_warnings.clear();
        Ok(PyRobot::new(loaded))
    }

    fn __repr__(&self) -> String {
        format!(
            "Identification({} base parameters from {} samples, condition number {:.4e})",
            self.base.len(),
            self.fit.samples,
            self.fit.condition_number
        )
    }
}

fn run_identify(
    py: Python<'_>,
    model: Arc<Model>,
    data: Data<'_>,
    friction: Friction,
    weights: Weights,
) -> PyResult<PyIdentification> {
    let base = base_of(py, &model, friction)?;
    let (fitted, names) = (model.fitted(), &model.joint_names);
    let fit =
        detached(py, names, || on_fitted!(fitted, |r| scara_identify::identify(r, &base, &data, &weights, names)))?;
    let standard = scara_identify::parameter_names(model.robot.dof(), friction);
    let category = py.get_type::<PyUserWarning>();
    for warning in fit.warnings(&base, &standard) {
        let message = std::ffi::CString::new(warning.replace('\0', " ")).unwrap_or_default();
        PyErr::warn(py, &category, &message, 1)?;
    }
    Ok(PyIdentification { model, base: Arc::new(base), fit })
}

/// Identifies the base parameters of ``robot`` from measured torques.
///
/// The robot supplies the kinematics (and the prior for ``.robot``); its
/// masses and inertias may be wrong. Weighted least squares by default
/// (``weights="auto"``, as ``scara-cli identify``: 1/σⱼ² of each joint from
/// a first, ordinary pass's residuals, σⱼ floored at 10⁻⁹ of the largest RMS
/// torque, so noise-free data are weighted equally), ``weights="ols"``
/// ordinary, or one weight per joint (within a ratio of 10¹² of each other).
/// Weakly identified combinations and the standard parameters the torques
/// cannot determine are issued as UserWarning (``.warnings``);
/// ``.validate(...)`` predicts a second recording.
///
/// Args:
///     robot: a ``scara.Robot``.
///     q, qd, qdd: the motion, each (N, dof).
///     tau: the measured torques and forces, (N, dof).
///     friction: identify viscous and Coulomb friction too.
///     weights: ``"auto"`` (default; None is the same), ``"ols"`` or an array (dof,).
///
/// Returns:
///     an ``Identification``.
#[pyfunction]
#[pyo3(signature = (robot, q, qd, qdd, tau, friction = true, weights = None))]
#[allow(clippy::too_many_arguments)]
pub fn identify(
    py: Python<'_>,
    robot: &PyRobot,
    q: &Bound<'_, PyAny>,
    qd: &Bound<'_, PyAny>,
    qdd: &Bound<'_, PyAny>,
    tau: &Bound<'_, PyAny>,
    friction: bool,
    weights: Option<&Bound<'_, PyAny>>,
) -> PyResult<PyIdentification> {
    let model = robot.model();
    let dof = model.robot.dof();
    let (q, n) = series(q, "q", dof, None)?;
    let (qd, _) = series(qd, "qd", dof, Some((n, "q")))?;
    let (qdd, _) = series(qdd, "qdd", dof, Some((n, "q")))?;
    let (tau, _) = series(tau, "tau", dof, Some((n, "q")))?;
    let weights = weights_arg(weights)?;
    run_identify(py, model, Data { q: &q, qd: &qd, qdd: &qdd, tau: &tau }, friction_switch(friction), weights)
}

/// Identifies from sampled positions and torques: q filtered by a zero-phase
/// 4th-order Butterworth low-pass at ``cutoff_hz`` (forward and backward),
/// differentiated by central differences, one cutoff period dropped at each
/// end; τ used as measured (unfiltered, so its noise stays white). The
/// times must be uniformly spaced.
#[pyfunction]
#[pyo3(signature = (robot, t, q, tau, cutoff_hz, friction = true, weights = None))]
#[allow(clippy::too_many_arguments)]
pub fn identify_from_samples(
    py: Python<'_>,
    robot: &PyRobot,
    t: &Bound<'_, PyAny>,
    q: &Bound<'_, PyAny>,
    tau: &Bound<'_, PyAny>,
    cutoff_hz: f64,
    friction: bool,
    weights: Option<&Bound<'_, PyAny>>,
) -> PyResult<PyIdentification> {
    let model = robot.model();
    let dof = model.robot.dof();
    let (t, _) = array_arg(t, "t", &[None], "(N,)")?;
    let (q, _) = series(q, "q", dof, Some((t.len(), "t")))?;
    let (tau, _) = series(tau, "tau", dof, Some((t.len(), "t")))?;
    let weights = weights_arg(weights)?;
    let (qf, qd, qdd) = detached(py, &model.joint_names, || scara_identify::derivatives(&t, &q, dof, cutoff_hz))?;
    let h = (t[t.len() - 1] - t[0]) / (t.len() - 1) as f64;
    let cut = scara_identify::filter::trim(t.len(), cutoff_hz, 1.0 / h);
    let keep = cut * dof..(t.len() - cut) * dof;
    let data = Data { q: &qf[keep.clone()], qd: &qd[keep.clone()], qdd: &qdd[keep.clone()], tau: &tau[keep] };
    run_identify(py, model.clone(), data, friction_switch(friction), weights)
}

/// An exciting motion: ``scara.excitation``'s result.
#[pyclass(name = "Excitation", module = "scara", frozen)]
pub struct PyExcitation {
    excitation: Excitation,
    motion: Py<PyAny>,
}

#[pymethods]
impl PyExcitation {
    /// The motion, quintic waypoints through the series every 10 ms over one
    /// period: ``robot.prescribed(e.motion, ...)`` and ``simulate`` take it.
    #[getter]
    fn motion(&self, py: Python<'_>) -> Py<PyAny> {
        self.motion.clone_ref(py)
    }

    /// The coefficients: (dof, harmonics, 2), [a_jk, b_jk] of
    /// q_j = q0_j + Σ a/(kω) sin(kωt) − b/(kω) cos(kωt).
    #[getter]
    fn coefficients<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        let e = &self.excitation;
        let h = e.harmonics;
        Array3::from_shape_fn((e.dof(), h, 2), |(j, k, c)| if c == 0 { e.sine[j * h + k] } else { e.cosine[j * h + k] })
            .into_pyarray(py)
            .into_any()
    }

    /// q0 of each joint.
    #[getter]
    fn offsets<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        self.excitation.offsets.clone().into_pyarray(py).into_any()
    }

    /// The condition number of the base regressor over one period.
    #[getter]
    fn condition_number(&self) -> f64 {
        self.excitation.condition_number
    }

    /// The period, s.
    #[getter]
    fn period(&self) -> f64 {
        self.excitation.period
    }

    /// The harmonics per joint.
    #[getter]
    fn harmonics(&self) -> usize {
        self.excitation.harmonics
    }

    /// q, q̇, q̈ of the series itself at time ``t`` (s, a float or an array
    /// of K times): a tuple of three float64 arrays of shape (dof,) or (K, dof).
    fn sample<'py>(&self, py: Python<'py>, t: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyTuple>> {
        let e = &self.excitation;
        sample_with(py, e.dof(), t, |ts, q, qd, qdd| {
            scara_io::sample_rows_into(e.dof(), ts, q, qd, qdd, |t, q, qd, qdd| e.sample(t, q, qd, qdd))
        })
    }

    fn __repr__(&self) -> String {
        let e = &self.excitation;
        format!(
            "Excitation(period {} s, {} harmonics, condition number {:.4e})",
            e.period, e.harmonics, e.condition_number
        )
    }
}

/// An exciting motion for identifying ``robot``: a Fourier series per joint
/// (``period`` s, ``harmonics`` terms) within the joints' position and
/// velocity limits (±π rad or ±0.2 m and 2 rad/s or 0.5 m/s where the robot
/// has none) and ``max_acceleration`` (10 rad/s² or 2 m/s² by default),
/// optimised to minimise the condition number of the base regressor (a
/// seeded random search, then a (1+1) evolution strategy, ``evaluations``
/// evaluations in all). ``seed`` None is the command line's default seed,
/// so ``scara-cli excite`` and this give one motion.
#[pyfunction]
#[pyo3(signature = (robot, period = 10.0, harmonics = 5, seed = None, friction = true, max_velocity = None, max_acceleration = None, evaluations = 400))]
#[allow(clippy::too_many_arguments)]
pub fn excitation(
    py: Python<'_>,
    robot: &PyRobot,
    period: f64,
    harmonics: usize,
    seed: Option<u64>,
    friction: bool,
    max_velocity: Option<&Bound<'_, PyAny>>,
    max_acceleration: Option<&Bound<'_, PyAny>>,
    evaluations: usize,
) -> PyResult<PyExcitation> {
    let model = robot.model();
    let dof = model.robot.dof();
    let mut limits = ExcitationLimits::of(&model.robot);
    let per_joint = |ob: &Bound<'_, PyAny>, name: &str| -> PyResult<Vec<f64>> {
        if let Ok(x) = ob.extract::<f64>() {
            return Ok(vec![x; dof]);
        }
        Ok(array_arg(ob, name, &[Some(dof)], "a float or (dof,)")?.0)
    };
    if let Some(v) = max_velocity.filter(|o| !o.is_none()) {
        limits.velocity = per_joint(v, "max_velocity")?;
    }
    if let Some(a) = max_acceleration.filter(|o| !o.is_none()) {
        limits.acceleration = per_joint(a, "max_acceleration")?;
    }
    let friction = friction_switch(friction);
    let base = base_of(py, &model, friction)?;
    let fitted = model.fitted();
    let (excitation, motion) = detached(py, &model.joint_names, || {
        let e = on_fitted!(fitted, |r| scara_identify::excitation(
            r,
            &base,
            period,
            harmonics,
            seed.unwrap_or(scara_identify::EXCITATION_SEED),
            &limits,
            evaluations.max(1),
        ))?;
        let motion = e.motion(0.01)?;
        Ok((e, motion))
    })?;
    Ok(PyExcitation { excitation, motion: Motion::object(py, motion)? })
}
