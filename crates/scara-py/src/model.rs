//! The small translations about the robot every method shares. A `Robot`
//! wraps a [`Model`]: scara-io's `LoadedRobot` (the model, its names, and
//! what its file said beside it) and the model its computations run in.

use std::ops::Deref;

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use scara_core::simulate::ForwardDynamics;
use scara_core::{Friction, Joint, Robot};
use scara_io::{AnyRobot, LoadedRobot, SourceFormat};
use scara_run::{Fitted, SMALL_CAPACITY};

use crate::errors::core_error;

/// A robot as a `Robot` holds it: the loaded robot, and for a small one its
/// copy in a small model, made once, that every computation runs on (a
/// 3-joint robot's scratch is then a sixteenth of the loader's, and a call
/// does not rebuild it).
#[derive(Clone, Debug)]
pub struct Model {
    loaded: LoadedRobot,
    small: Option<Robot<SMALL_CAPACITY>>,
}

impl Model {
    pub fn new(loaded: LoadedRobot) -> Self {
        // A valid robot always fits the small model when it has few enough
        // joints; were it refused, the loaded model computes the same numbers.
        let small = scara_run::small_model(&loaded.robot).ok().flatten();
        Model { loaded, small }
    }

    /// The model computations run on: run code on it with `scara_run::on_fitted!`.
    pub fn fitted(&self) -> Fitted<'_> {
        Fitted::new(&self.loaded.robot, self.small.as_ref())
    }
}

impl Deref for Model {
    type Target = LoadedRobot;
    fn deref(&self) -> &LoadedRobot {
        &self.loaded
    }
}

/// Each joint's type, ``"revolute"`` or ``"prismatic"``, in the order of q.
pub fn joint_types(loaded: &LoadedRobot) -> Vec<&'static str> {
    loaded.robot.joints().iter().map(|j| scara_io::joint_type_name(j.kind)).collect()
}

/// The friction switch of a call's `friction` argument.
pub fn friction_switch(friction: bool) -> Friction {
    if friction {
        Friction::Included
    } else {
        Friction::Excluded
    }
}

/// The forward-dynamics algorithm a call's `method` names: ``"crba"``,
/// ``"aba"``, or ``"auto"``, the faster for the robot's size.
pub fn forward_method(method: &str) -> PyResult<ForwardDynamics> {
    match method {
        "crba" => Ok(ForwardDynamics::Crba),
        "aba" => Ok(ForwardDynamics::Aba),
        "auto" => Ok(ForwardDynamics::Fastest),
        _ => Err(PyValueError::new_err(format!("method must be \"crba\", \"aba\" or \"auto\", not {method:?}"))),
    }
}

/// A robot made in Python (not read from a file): no state, motion or warnings.
pub fn built(robot: AnyRobot, name: String, joint_names: Vec<String>) -> LoadedRobot {
    LoadedRobot::new(robot, name, joint_names, SourceFormat::Toml)
}

/// The robot `loaded` with other joints (the same number), its gravity,
/// base, tool and payload kept, checked as every robot is; its names, state and
/// motion kept too.
pub fn rebuilt(py: Python<'_>, loaded: &LoadedRobot, joints: &[Joint]) -> PyResult<LoadedRobot> {
    let old = &loaded.robot;
    let robot = AnyRobot::tree(joints)
        .and_then(|r| r.with_gravity(old.gravity()))
        .and_then(|r| r.with_base(old.base()))
        .and_then(|r| r.with_tool_on(old.tool_parent(), old.tool()))
        .and_then(|r| r.with_payload(old.payload()))
        .map_err(|e| core_error(py, &e, &loaded.joint_names))?;
    // A motor envelope the file gave must still have a motor that turns.
    for (i, joint) in joints.iter().enumerate() {
        if let Some((key, why)) = loaded.motor(i).fault(joint.drive.gear_ratio) {
            let name = loaded.joint_names.get(i).cloned().unwrap_or_default();
            let message = format!("joint \"{}\": {why}", scara_io::escape_controls(&name));
            let attributes = [
                ("joint", i.into_pyobject(py).map(|o| o.into_any().unbind())),
                ("joint_name", name.into_pyobject(py).map(|o| o.into_any().unbind())),
                ("quantity", key.into_pyobject(py).map(|o| o.into_any().unbind())),
            ];
            let attributes: Vec<_> = attributes.into_iter().filter_map(|(k, v)| Some((k, v.ok()?))).collect();
            return Err(crate::errors::error(py, crate::errors::Kind::Robot, message, &attributes));
        }
    }
    Ok(LoadedRobot { robot, ..loaded.clone() })
}

/// Records, and warns of, the inertias of `loaded` that break the triangle
/// inequality (literature tables have them; they are computed as given), or
/// refuses the first of them when `strict`. The warning is scara's
/// `PhysicalConsistencyWarning` where the package has it, else a `UserWarning`.
pub fn physical_check(py: Python<'_>, loaded: &mut LoadedRobot, strict: bool) -> PyResult<()> {
    if strict {
        loaded.robot.check_triangle_inequality().map_err(|e| core_error(py, &e, &loaded.joint_names))?;
    }
    let sentences: Vec<String> = loaded
        .robot
        .triangle_errors()
        .map(|e| format!("{}; computed as given (strict=True refuses it)", loaded.describe(&e)))
        .collect();
    let category = match py.import("scara._core").and_then(|m| m.getattr("PhysicalConsistencyWarning")) {
        Ok(class) => class,
        Err(_) => py.get_type::<pyo3::exceptions::PyUserWarning>().into_any(),
    };
    for sentence in &sentences {
        let text = std::ffi::CString::new(sentence.replace('\0', " ")).unwrap_or_default();
        PyErr::warn(py, &category, &text, 1)?;
    }
    loaded.physical_warnings = sentences;
    Ok(())
}

#[cfg(test)]
mod tests {
    use std::mem::size_of_val;

    use scara_io::CAPACITY;
    use scara_run::on_fitted;

    use super::*;
    use crate::batch::{with_scratch, Scratch};

    #[test]
    fn a_small_robot_computes_in_a_small_model_and_scratch() {
        // What a method's kernel is handed: the model and this thread's scratch.
        fn sizes<const N: usize>(robot: &Robot<N>) -> (usize, usize) {
            with_scratch(|scratch: &mut Scratch<N>| (size_of_val(robot), size_of_val(scratch)))
        }
        let handed = |model: &Model| on_fitted!(model.fitted(), |r| sizes(r));
        let seed = Model::new(scara_run::builtin::seed_scara());
        let (robot, scratch) = handed(&seed);
        assert!(robot * 8 < std::mem::size_of::<AnyRobot>(), "{robot} bytes");
        assert!(scratch * 8 < std::mem::size_of::<Scratch<CAPACITY>>(), "{scratch} bytes");
        // The thread keeps it: the next call is handed the same one.
        let kept = || with_scratch(|s: &mut Scratch<SMALL_CAPACITY>| std::ptr::from_mut(s) as usize);
        assert_eq!(kept(), kept());
        // A robot of more joints than the small model holds keeps the loaded one.
        let puma = Box::new(scara_run::builtin::puma560());
        let joints = [puma.robot.joints(), &puma.robot.joints()[..3]].concat();
        let names = (1..=9).map(|i| format!("j{i}")).collect();
        let nine = Box::new(Model::new(built(Robot::chain(&joints).unwrap(), "nine".into(), names)));
        assert!(matches!(nine.fitted(), Fitted::Loaded(r) if std::ptr::eq(r, &nine.robot)));
    }
}
