//! The Python class `scara.Robot`: a robot model, made from a robot file or
//! taken built in, with its names and a settable gravity. Its methods are
//! grouped by what they compute: this file's (making one, its description),
//! `dynamics.rs`, `kinematics.rs` and `simulation.rs`.

use std::path::{Path, PathBuf};
use std::sync::{Arc, RwLock};

use numpy::IntoPyArray;
use pyo3::prelude::*;
use pyo3::types::PyTuple;
use scara_io::{LoadOptions, LoadedRobot, SourceFormat};

use crate::errors::{core_error, load_error};
use crate::load::{load, warn, Source};
use crate::model::{joint_types, Model};
use crate::motion::Motion;
use crate::pickle::{loaded_from_state, loaded_state, RobotState};
use crate::values::vector3;

/// A robot: immutable joints and links, and a settable gravity vector.
///
/// Make one from a robot file with ``Robot.from_toml(path)`` or
/// ``Robot.from_urdf(path)`` (or from its text, ``from_toml_str`` and
/// ``from_urdf_str``), or take a built-in one: ``Robot.seed_scara()``,
/// ``Robot.puma560()``.
///
/// Units are SI throughout: q in rad (revolute) or m (prismatic), q̇ in rad/s
/// or m/s, q̈ in rad/s² or m/s², τ in N·m or N, lengths in m, masses in kg.
///
/// Every method takes one state, shape ``(dof,)``, or a batch, shape
/// ``(N, dof)``: NumPy arrays of any dtype and memory order, or lists. A
/// single state given beside a batch is used for every state of the batch.
/// The results are float64 arrays, with the batch dimension first when there
/// is one. A batch is computed in Rust in one call, with the GIL released, and
/// split across cores when it is large.
#[pyclass(name = "Robot", module = "scara", frozen)]
pub struct PyRobot {
    // Replaced whole when gravity is set; a call takes its own reference, so
    // that a batch running without the GIL sees one robot throughout.
    model: RwLock<Arc<Model>>,
}

impl PyRobot {
    pub fn new(model: LoadedRobot) -> Self {
        PyRobot { model: RwLock::new(Arc::new(Model::new(model))) }
    }

    /// The robot as it is now; later changes (of gravity) do not reach it.
    pub fn model(&self) -> Arc<Model> {
        self.model.read().unwrap_or_else(|poisoned| poisoned.into_inner()).clone()
    }
}

/// A `RobotFileError` naming the right loader when a file (by its
/// extension) or a text (by its first character, `<` for XML) is of the
/// other format than the loader called, rather than that loader's parse error.
fn wrong_loader(py: Python<'_>, path: Option<&Path>, text: Option<&str>, wanted: SourceFormat) -> PyResult<()> {
    let extension = path.and_then(|p| p.extension()).and_then(|e| e.to_str()).map(str::to_ascii_lowercase);
    let xml = text.map(|t| t.trim_start_matches('\u{feff}').trim_start().starts_with('<'));
    let is = match (wanted, extension.as_deref(), xml) {
        (SourceFormat::Toml, Some("urdf" | "xml"), _) | (SourceFormat::Toml, _, Some(true)) => SourceFormat::Urdf,
        (SourceFormat::Urdf | SourceFormat::Mjcf, Some("toml"), _) | (SourceFormat::Urdf, _, Some(false)) => {
            SourceFormat::Toml
        }
        _ => return Ok(()),
    };
    let (what, loader) = match (is, path.is_some()) {
        (SourceFormat::Urdf | SourceFormat::Mjcf, true) => ("a URDF file", "Robot.from_urdf(path)"),
        (SourceFormat::Urdf | SourceFormat::Mjcf, false) => ("URDF (XML) text", "Robot.from_urdf_str(text)"),
        (SourceFormat::Toml, true) => ("a TOML robot file", "Robot.from_toml(path)"),
        (SourceFormat::Toml, false) => {
            ("not URDF: it does not begin with '<'", "Robot.from_toml_str(text) for a TOML robot")
        }
    };
    let called = match wanted {
        SourceFormat::Toml => "the TOML loader",
        SourceFormat::Urdf => "the URDF loader",
        SourceFormat::Mjcf => "the MJCF loader",
    };
    let message = format!("this is {what}, given to {called}: load it with {loader}");
    let help = "Robot.from_toml reads scara's TOML robot files, Robot.from_urdf URDF (and the _str forms their text)";
    let mut err = scara_io::LoadError::new(scara_io::ErrorKind::Format, message).with_help(help);
    if let Some(path) = path {
        err = err.with_path(path);
    }
    Err(load_error(py, &err))
}

#[pymethods]
impl PyRobot {
    /// The 3-axis SCARA of the seed: two 1 m thin-rod arms of 1 kg turning
    /// about vertical axes, and a 0.5 kg vertical quill (prismatic, 1 m rod),
    /// without friction. Standard DH: (θ, d, a, α) = (q₁, 0, 1 m, 180°),
    /// (q₂, 0, 1 m, 0), (0, q₃, 0, 0). Gravity (0, 0, −9.81) m/s².
    ///
    /// At q = (0, 0, 0.5 m), q̇ = (0.5, 0.25, 0.125), q̈ = (1, 1, 1) its
    /// inverse dynamics is τ = (17/6 N·m, −1 N·m, 0.5 − 0.5·9.81 N).
    ///
    /// Named ``seed-scara``, its joints ``j1``, ``j2``, ``j3``, as in scara's
    /// CLI; its ``state`` is the seed's (q, q̇, q̈) above and its ``motion``
    /// the seed's constant acceleration from it (run for 0.25 s).
    #[staticmethod]
    fn seed_scara() -> Self {
        PyRobot::new(scara_run::builtin::seed_scara())
    }

    /// Loads a robot from a TOML robot file (the format of scara's CLI: DH,
    /// modified DH or URDF-style placements, SI units unless the file says
    /// otherwise). The file's ``[state]`` and ``[motion]`` tables are kept
    /// as ``robot.state`` and ``robot.motion``.
    ///
    /// An inertia that no rigid body has (one principal moment above the
    /// sum of the other two, as in published Puma 560 tables) is computed as
    /// given with a ``PhysicalConsistencyWarning`` naming the file, line,
    /// joint and moments; ``strict=True`` (or ``strict = true`` in the file)
    /// refuses it instead.
    ///
    /// Args:
    ///     path: the file, str or os.PathLike.
    ///     strict: refuse inertias no rigid body has.
    ///     tool: the joint (or ``"tool"``) whose frame is the tool, instead
    ///         of the file's.
    ///
    /// Raises:
    ///     RobotFileError: the file cannot be read, is not valid TOML, or does
    ///         not describe a valid robot; the message and the attributes give
    ///         the file, line, column, joint and quantity at fault.
    #[staticmethod]
    #[pyo3(signature = (path, *, strict = false, tool = None))]
    fn from_toml(py: Python<'_>, path: PathBuf, strict: bool, tool: Option<String>) -> PyResult<Self> {
        wrong_loader(py, Some(&path), None, SourceFormat::Toml)?;
        load(py, Source::Path(&path), SourceFormat::Toml, &LoadOptions { strict, tool }).map(PyRobot::new)
    }

    /// Loads a robot from the text of a TOML robot file; see ``from_toml``.
    ///
    /// Raises:
    ///     RobotFileError: the text is not valid TOML or not a valid robot
    ///         (with line, column, joint and quantity).
    #[staticmethod]
    #[pyo3(signature = (text, *, strict = false, tool = None))]
    fn from_toml_str(py: Python<'_>, text: &str, strict: bool, tool: Option<String>) -> PyResult<Self> {
        wrong_loader(py, None, Some(text), SourceFormat::Toml)?;
        load(py, Source::Text(text), SourceFormat::Toml, &LoadOptions { strict, tool }).map(PyRobot::new)
    }

    /// Loads a robot from a URDF file: fixed joints merged into their parent
    /// link, any joint axis, trees of revolute, continuous and prismatic
    /// joints; ``<dynamics damping friction>`` as viscous and Coulomb friction.
    /// Meshes are never read. What scara cannot model is reported as a
    /// ``UserWarning``; an inertia no rigid body has as a
    /// ``PhysicalConsistencyWarning`` (``strict=True`` refuses it).
    ///
    /// Every link, fixed ones included (merged into their parent for their
    /// mass), and every fixed joint stays a named frame for ``jacobian`` and
    /// ``frame_pose``. The tool is, by default, the deepest link of the main
    /// chain (the chain to the moving joint with the most moving joints
    /// above it), fixed links included: for UR arms, ``tool0``.
    ///
    /// Args:
    ///     path: the file, str or os.PathLike.
    ///     strict: refuse inertias no rigid body has.
    ///     tool: the link, joint or fixed joint whose frame is the tool.
    ///
    /// Raises:
    ///     RobotFileError: the file cannot be read, is not valid XML, or does
    ///         not describe a robot scara can model (floating joints, …).
    #[staticmethod]
    #[pyo3(signature = (path, *, strict = false, tool = None))]
    fn from_urdf(py: Python<'_>, path: PathBuf, strict: bool, tool: Option<String>) -> PyResult<Self> {
        wrong_loader(py, Some(&path), None, SourceFormat::Urdf)?;
        load(py, Source::Path(&path), SourceFormat::Urdf, &LoadOptions { strict, tool }).map(PyRobot::new)
    }

    /// Loads a robot from the text of a URDF file; see ``from_urdf``.
    ///
    /// Raises:
    ///     RobotFileError: the text is not a valid URDF robot scara can model.
    #[staticmethod]
    #[pyo3(signature = (text, *, strict = false, tool = None))]
    fn from_urdf_str(py: Python<'_>, text: &str, strict: bool, tool: Option<String>) -> PyResult<Self> {
        wrong_loader(py, None, Some(text), SourceFormat::Urdf)?;
        load(py, Source::Text(text), SourceFormat::Urdf, &LoadOptions { strict, tool }).map(PyRobot::new)
    }

    /// Loads a robot from a MuJoCo model (MJCF, root ``<mujoco>``), as
    /// MuJoCo's compiler reads it: ``<compiler>`` angles (degrees unless
    /// ``angle="radian"``), Euler sequences, limits and inertias from geoms;
    /// ``<default>`` classes; every orientation form; hinge and slide joints
    /// with ``range``, ``armature``, ``damping`` (viscous friction) and
    /// ``frictionloss`` (Coulomb friction); ``<motor gear>`` and its ranges
    /// as the drive's gear ratio and effort limit; ``<site>`` elements as
    /// named frames; ``<include>`` files from the model's folder. q is
    /// MuJoCo's ``qpos``, in its order. A body with several joints moves
    /// through a massless link per joint but the last. Free and ball joints,
    /// ``<equality>`` constraints and tendons are refused; what scara cannot
    /// model (springs, other actuators) is a ``UserWarning``.
    ///
    /// ``from_urdf`` reads MJCF too: the root element decides.
    ///
    /// Raises:
    ///     RobotFileError: the model cannot be read or is not one scara
    ///         models (file, line, joint and quantity in the message).
    #[staticmethod]
    #[pyo3(signature = (path, *, strict = false, tool = None))]
    fn from_mjcf(py: Python<'_>, path: PathBuf, strict: bool, tool: Option<String>) -> PyResult<Self> {
        wrong_loader(py, Some(&path), None, SourceFormat::Mjcf)?;
        load(py, Source::Path(&path), SourceFormat::Mjcf, &LoadOptions { strict, tool }).map(PyRobot::new)
    }

    /// The Unimation Puma 560 in standard DH, with the rigid-body parameters
    /// of Armstrong, Khatib and Burdick (1986) exactly as the Robotics
    /// Toolbox publishes them (``models.DH.Puma560()``, ``mdl_puma560``):
    /// link masses, centres of mass in DH frame i and principal moments
    /// about them. No motor inertia, gearing, friction or joint limits (RTB's
    /// model adds its drives; ``Robot.from_rtb`` brings them over).
    ///
    /// Two of the published inertias are no rigid body's and are kept as
    /// published: link 1 is massless with 0.35 kg·m² about its axis only,
    /// and link 3's moments (0.066, 0.086, 0.0125) kg·m² break the triangle
    /// inequality. A ``PhysicalConsistencyWarning`` says so at each call.
    ///
    /// Named ``puma560``, its joints ``waist``, ``shoulder``, ``elbow``,
    /// ``wrist_roll``, ``wrist_bend``, ``flange``, as in scara's CLI and
    /// ``examples/puma560.toml``.
    #[staticmethod]
    fn puma560(py: Python<'_>) -> PyResult<Self> {
        let loaded = scara_run::builtin::puma560();
        warn(py, &loaded)?;
        Ok(PyRobot::new(loaded))
    }

    /// The robot's name (from its file, or of the built-in robot).
    #[getter]
    fn name(&self) -> String {
        self.model().name.clone()
    }

    /// Degrees of freedom: the number of joints.
    #[getter]
    fn dof(&self) -> usize {
        self.model().robot.dof()
    }

    /// The joints' names, in the order of q.
    #[getter]
    fn joint_names(&self) -> Vec<String> {
        self.model().joint_names.clone()
    }

    /// Each joint's type, in the order of q: ``"revolute"`` (q in rad, τ in
    /// N·m) or ``"prismatic"`` (q in m, τ in N).
    #[getter]
    fn joint_types(&self) -> Vec<&'static str> {
        joint_types(&self.model())
    }

    /// The names of the robot's frames, in order, as ``forward_kinematics``,
    /// ``frame_pose`` and ``jacobian(frame=…)`` take them: ``"base"``
    /// (frame 0, unless the file names a frame so), each joint's link frame by
    /// its name, ``"tool"``, then the file's named frames (a URDF's links and
    /// fixed joints). A name that two different frames of a URDF share is
    /// left out, since it calls neither (a ``FrameError`` names both).
    #[getter]
    fn frames(&self) -> Vec<String> {
        self.model().frame_names().into_iter().map(str::to_string).collect()
    }

    /// Gravity, a vector in the world frame, m/s², shape (3,); (0, 0, −9.81)
    /// by default. Settable: ``robot.gravity = (0, 0, -1.62)``.
    #[getter]
    fn get_gravity<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        let g = self.model().robot.gravity();
        vec![g.x, g.y, g.z].into_pyarray(py).into_any()
    }

    #[setter]
    fn set_gravity(&self, py: Python<'_>, value: &Bound<'_, PyAny>) -> PyResult<()> {
        let g = vector3(value, "gravity")?;
        let mut guard = self.model.write().unwrap_or_else(|poisoned| poisoned.into_inner());
        let mut model = LoadedRobot::clone(&guard);
        model.robot = model.robot.with_gravity(g).map_err(|e| core_error(py, &e, &model.joint_names))?;
        *guard = Arc::new(Model::new(model));
        Ok(())
    }

    /// The example state of the robot file's ``[state]`` table, in SI
    /// units: the tuple ``(q, qd, qdd)`` of float64 arrays of shape (dof,);
    /// None when the file has none (and for URDF files).
    #[getter]
    fn state<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyTuple>> {
        let model = self.model();
        let state = model.state.as_ref()?;
        let arrays = [&state.q, &state.qd, &state.qdd].map(|v| v.clone().into_pyarray(py));
        PyTuple::new(py, arrays).ok()
    }

    /// The prescribed motion of the robot file's ``[motion]`` table: a
    /// ``ConstantAcceleration``, ``Waypoints`` or ``Samples``; None when the
    /// file has none (and for URDF files).
    #[getter]
    fn motion(&self, py: Python<'_>) -> PyResult<Option<Py<PyAny>>> {
        let model = self.model();
        model.motion.as_ref().map(|m| Motion::object(py, m.spec.clone())).transpose()
    }

    /// Pickling (and ``copy.copy``, ``copy.deepcopy``): the robot's robot
    /// file as ``to_toml`` writes it, which loads back as this very robot
    /// (every number, name, frame, state and motion), with the format it
    /// came from and its warnings.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, (RobotState,))> {
        let state = loaded_state(&slf.get().model());
        Ok((slf.get_type().getattr("_from_pickle")?, (state,)))
    }

    /// The robot of a pickled form (see ``__reduce__``).
    #[staticmethod]
    fn _from_pickle(py: Python<'_>, state: &Bound<'_, PyAny>) -> PyResult<Self> {
        loaded_from_state(py, state).map(PyRobot::new)
    }

    /// Two robots are equal when every number of their models, their names,
    /// gravity, named frames, file format, state and motion are.
    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        let Ok(other) = other.cast::<PyRobot>() else { return false };
        let (a, b) = (self.model(), other.get().model());
        a.robot == b.robot
            && a.name == b.name
            && a.joint_names == b.joint_names
            && a.format == b.format
            && a.frames == b.frames
            && a.state == b.state
            && a.motion.as_ref().map(|m| (&m.spec, m.duration)) == b.motion.as_ref().map(|m| (&m.spec, m.duration))
    }
}
