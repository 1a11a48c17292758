//! The exceptions of the `scara` package and the one mapping from
//! scara-core's errors to them.
//!
//! The classes are made at import with `type(name, bases, namespace)`, so that
//! each can subclass both `scara.ScaraError` and the built-in exception it
//! refines (`ValueError` where the caller's input was wrong).

use pyo3::exceptions::{PyException, PyIndexError, PyRuntimeError, PyUserWarning, PyValueError};
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::{PyDict, PyString, PyTuple, PyType};
use scara_core::{Category, Error as CoreError, Quantity};

/// The exception classes, in the order of [`Kind`].
static CLASSES: PyOnceLock<Vec<Py<PyType>>> = PyOnceLock::new();

/// One exception class of the package.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// Base class of every error the package raises.
    Scara,
    /// An array or list of the wrong shape or length.
    Dimension,
    /// A robot model that is not valid (negative mass, bad inertia, …).
    Robot,
    /// A robot file that cannot be read or loaded.
    RobotFile,
    /// A method that does not apply to this robot (the SCARA closed form).
    NotApplicable,
    /// A frame that the robot does not have.
    Frame,
    /// A bug in scara: an internal invariant broke.
    Internal,
    /// A motion, time grid, torque input or integrator setting that is not valid.
    Motion,
    /// An adaptive integration that could not meet its tolerances.
    Integration,
    /// A number that is not finite: an argument given, or a result that overflowed.
    Numerical,
    /// A warning: an inertia no rigid body has, computed as given.
    PhysicalConsistency,
}

struct Spec {
    name: &'static str,
    /// Attributes every instance has, `None` until the raise sets them.
    attributes: &'static [&'static str],
    /// Index into the classes made so far (our own bases), or a built-in.
    bases: &'static [Base],
    doc: &'static str,
}

enum Base {
    Own(Kind),
    Exception,
    ValueError,
    IndexError,
    RuntimeError,
    UserWarning,
}

const SPECS: [Spec; 11] = [
    Spec {
        name: "ScaraError",
        attributes: &[],
        bases: &[Base::Exception],
        doc: "Base class of every error raised by scara.",
    },
    Spec {
        name: "DimensionError",
        attributes: &["quantity", "expected", "found"],
        bases: &[Base::Own(Kind::Scara), Base::ValueError],
        doc: "An argument has the wrong shape: a joint vector must have shape (dof,) or (N, dof), \
              a gravity vector shape (3,).\n\nAttributes: quantity (str, the argument's name), \
              expected (str, what would be accepted, e.g. \"(3,) or (N, 3)\"), found (tuple of int, the \
              shape given).",
    },
    Spec {
        name: "RobotError",
        attributes: &["joint", "joint_name", "quantity"],
        bases: &[Base::Own(Kind::Scara), Base::ValueError],
        doc: "A robot model is not valid: a negative mass, an inertia that no rigid body has, a \
              non-finite number, a joint whose parent comes after it, ….\n\nAttributes: joint \
              (int or None, 0-based index), joint_name (str or None), quantity (str or None).",
    },
    Spec {
        name: "RobotFileError",
        attributes: &["file", "line", "column", "kind", "help"],
        bases: &[Base::Own(Kind::Robot)],
        doc: "A robot file (TOML or URDF) cannot be read or does not describe a valid robot.\n\n\
              Attributes: file (str or None), line and column (int or None, 1-based), joint_name (str or \
              None, the joint at fault), quantity (str or None, the key at fault), kind (str: io, \
              syntax, format, physics or unsupported), help (str or None, what would be accepted).",
    },
    Spec {
        name: "NotApplicableError",
        attributes: &[],
        bases: &[Base::Own(Kind::Scara), Base::ValueError],
        doc: "A method does not apply to this robot, e.g. the SCARA closed form asked of a robot of \
              another shape.",
    },
    Spec {
        name: "FrameError",
        attributes: &[],
        bases: &[Base::Own(Kind::Scara), Base::ValueError, Base::IndexError],
        doc: "A frame that the robot does not have: a link index past the last link, or an \
              unknown joint name.",
    },
    Spec {
        name: "InternalError",
        attributes: &[],
        bases: &[Base::Own(Kind::Scara), Base::RuntimeError],
        doc: "A bug in scara (an internal invariant broke). Please report it with the call that raised it.",
    },
    Spec {
        name: "MotionError",
        attributes: &["quantity"],
        bases: &[Base::Own(Kind::Scara), Base::ValueError],
        doc: "A motion or a run that is not valid: times that do not increase, a step or duration that is \
              not positive, a non-finite number, an unknown integrator, gains or tolerances out of range.\n\n\
              Attributes: quantity (str or None, the argument at fault).",
    },
    Spec {
        name: "IntegrationError",
        attributes: &[],
        bases: &[Base::Own(Kind::Scara), Base::RuntimeError],
        doc: "An adaptive integration failed: its step size fell so low that the tolerances cannot be met \
              (the motion is too violent, or rtol and atol too tight for float64).",
    },
    Spec {
        name: "NumericalError",
        attributes: &["joint", "joint_name", "quantity"],
        bases: &[Base::Own(Kind::Scara), Base::ValueError],
        doc: "A number is not finite: an argument holds NaN or an infinity, or a result overflowed float64 \
              (a state or a robot parameter too large), or a simulation diverged.\n\nAttributes: joint (int \
              or None, 0-based index of the joint at fault), joint_name (str or None), quantity (str or None: \
              the argument or the result at fault, e.g. \"q\", \"tau\", \"mass matrix\").",
    },
    Spec {
        name: "PhysicalConsistencyWarning",
        attributes: &[],
        bases: &[Base::UserWarning],
        doc: "A warning, not an error: a link's inertia breaks the triangle inequality (one principal moment \
              is above the sum of the other two), which no rigid body does; published tables such as the Puma \
              560's have such links. The robot is computed as given; the message names the file, line, joint and \
              moments. ``strict=True`` on a constructor refuses such a robot instead.",
    },
];

const KINDS: [Kind; 11] = [
    Kind::Scara,
    Kind::Dimension,
    Kind::Robot,
    Kind::RobotFile,
    Kind::NotApplicable,
    Kind::Frame,
    Kind::Internal,
    Kind::Motion,
    Kind::Integration,
    Kind::Numerical,
    Kind::PhysicalConsistency,
];

fn make_classes(py: Python<'_>) -> PyResult<Vec<Py<PyType>>> {
    let type_ = py.get_type::<PyType>();
    let mut made: Vec<Py<PyType>> = Vec::with_capacity(SPECS.len());
    for spec in &SPECS {
        let mut bases = Vec::with_capacity(spec.bases.len());
        for base in spec.bases {
            let class = match base {
                Base::Own(kind) => made[*kind as usize].bind(py).clone(),
                Base::Exception => py.get_type::<PyException>(),
                Base::ValueError => py.get_type::<PyValueError>(),
                Base::IndexError => py.get_type::<PyIndexError>(),
                Base::RuntimeError => py.get_type::<PyRuntimeError>(),
                Base::UserWarning => py.get_type::<PyUserWarning>(),
            };
            bases.push(class);
        }
        let namespace = PyDict::new(py);
        namespace.set_item("__module__", "scara")?;
        namespace.set_item("__doc__", spec.doc)?;
        for attribute in spec.attributes {
            namespace.set_item(*attribute, py.None())?;
        }
        let class = type_.call1((spec.name, PyTuple::new(py, bases)?, namespace))?;
        made.push(class.cast_into::<PyType>()?.unbind());
    }
    Ok(made)
}

/// The class of `kind`.
pub fn class(py: Python<'_>, kind: Kind) -> PyResult<Bound<'_, PyType>> {
    let classes = CLASSES.get_or_try_init(py, || make_classes(py))?;
    Ok(classes[kind as usize].bind(py).clone())
}

/// The class of `PhysicalConsistencyWarning`, for `warnings.warn` (a
/// `UserWarning` should it not be made).
pub fn physical_consistency_warning(py: Python<'_>) -> Bound<'_, PyType> {
    class(py, Kind::PhysicalConsistency).unwrap_or_else(|_| py.get_type::<PyUserWarning>())
}

/// Adds every exception class to the module.
pub fn register(module: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = module.py();
    for (spec, kind) in SPECS.iter().zip(KINDS) {
        module.add(spec.name, class(py, kind)?)?;
    }
    Ok(())
}

/// A new exception of `kind` with `message` and the given attributes.
pub fn error(py: Python<'_>, kind: Kind, message: String, attributes: &[(&str, Py<PyAny>)]) -> PyErr {
    let build = || -> PyResult<PyErr> {
        let err = PyErr::from_type(class(py, kind)?, message.clone());
        let value = err.value(py);
        for (name, attribute) in attributes {
            value.setattr(*name, attribute)?;
        }
        Ok(err)
    };
    build().unwrap_or_else(|e| e)
}

/// A `DimensionError` about argument `quantity`.
pub fn dimension_error(py: Python<'_>, quantity: &str, expected: &str, found: &[usize]) -> PyErr {
    let found_text = shape_text(found);
    let message = format!("{quantity} has shape {found_text}, expected {expected}");
    let mut attributes: Vec<(&str, Py<PyAny>)> = vec![
        ("quantity", PyString::new(py, quantity).into_any().unbind()),
        ("expected", PyString::new(py, expected).into_any().unbind()),
    ];
    if let Ok(value) = PyTuple::new(py, found) {
        attributes.push(("found", value.into_any().unbind()));
    }
    error(py, Kind::Dimension, message, &attributes)
}

/// The `DimensionError` of argument `what` that has `found` joints where
/// `dof` are wanted, worded by `message`.
pub fn joint_count_error(py: Python<'_>, what: &str, message: String, dof: usize, found: usize) -> PyErr {
    let err = dimension_error(py, what, &format!("{dof} joints"), &[found]);
    let _ = err.value(py).setattr("args", (message,));
    err
}

/// A shape as Python prints it: `(3,)`, `(2, 3)`.
pub fn shape_text(shape: &[usize]) -> String {
    match shape {
        [n] => format!("({n},)"),
        _ => format!("({})", shape.iter().map(|n| n.to_string()).collect::<Vec<_>>().join(", ")),
    }
}

/// The exception of a scara-core error, its message the sentence the CLI
/// prints for it (`scara_io::core_error_message`: the joint at fault named
/// by `joint_names`).
pub fn core_error(py: Python<'_>, err: &CoreError, joint_names: &[String]) -> PyErr {
    let kind = match err.category() {
        Category::Dimension => Kind::Dimension,
        Category::NotApplicable => Kind::NotApplicable,
        Category::Frame => Kind::Frame,
        Category::Motion => Kind::Motion,
        Category::Integration => Kind::Integration,
        Category::Numerical => Kind::Numerical,
        _ => Kind::Robot,
    };
    let joint = err.joint();
    let joint_name = joint.and_then(|i| joint_names.get(i)).cloned();
    let message = scara_io::core_error_message(err, joint_names);
    let quantity = err.quantity().map(|q| q.name());
    let mut attributes: Vec<(&str, Py<PyAny>)> = Vec::new();
    if kind == Kind::Motion {
        let value = quantity.into_pyobject(py).map(|o| o.unbind());
        attributes.extend(value.ok().map(|v| ("quantity", v)));
    }
    if kind == Kind::Robot || kind == Kind::Numerical {
        let values = [
            ("joint", joint.into_pyobject(py).map(|o| o.unbind())),
            ("joint_name", joint_name.into_pyobject(py).map(|o| o.unbind())),
            ("quantity", quantity.into_pyobject(py).map(|o| o.unbind())),
        ];
        attributes.extend(values.into_iter().filter_map(|(name, value)| value.ok().map(|v| (name, v))));
    }
    error(py, kind, message, &attributes)
}

/// The error of a motion's or a run's input (the robot itself is valid):
/// what the core would call a fault of the model is here a `MotionError`,
/// since the numbers at fault are the motion's, not the robot's.
pub fn input_error(py: Python<'_>, err: &CoreError, joint_names: &[String]) -> PyErr {
    // A number the caller gave that is not finite is the caller's too,
    // wherever the core would file it.
    // A model that fails along the run (a mass matrix gone singular) stays
    // the robot's fault.
    let given = matches!(err, CoreError::NonFinite { .. } | CoreError::Negative { .. })
        || (err.category() == Category::Model && !matches!(err, CoreError::SingularMassMatrix { .. }));
    match err.quantity() {
        Some(quantity) if given => motion_error(py, quantity.name(), scara_io::core_error_message(err, joint_names)),
        _ => core_error(py, err, joint_names),
    }
}

/// A description scara-io made, its error that of the caller's input.
pub fn made<T>(py: Python<'_>, made: scara_core::Result<T>) -> PyResult<T> {
    made.map_err(|e| input_error(py, &e, &[]))
}

/// A `MotionError` about argument `quantity`.
pub fn motion_error(py: Python<'_>, quantity: &str, message: String) -> PyErr {
    error(py, Kind::Motion, message, &[("quantity", PyString::new(py, quantity).into_any().unbind())])
}

/// A `NumericalError`: `quantity` at `joint` (if one is at fault) is not
/// finite; `message` says so.
pub fn numerical_error(
    py: Python<'_>,
    joint: Option<usize>,
    quantity: &str,
    joint_names: &[String],
    message: String,
) -> PyErr {
    let joint_name = joint.and_then(|i| joint_names.get(i)).cloned();
    let values = [
        ("joint", joint.into_pyobject(py).map(|o| o.unbind())),
        ("joint_name", joint_name.into_pyobject(py).map(|o| o.unbind())),
        ("quantity", PyString::new(py, quantity).into_any().into_pyobject(py).map(|o| o.unbind())),
    ];
    let attributes: Vec<(&str, Py<PyAny>)> =
        values.into_iter().filter_map(|(name, value)| value.ok().map(|v| (name, v))).collect();
    error(py, Kind::Numerical, message, &attributes)
}

/// The sentence that `quantity` of `joint` is not finite, as the CLI words
/// it: the core's sentence (`scara_io::core_error_message`) for a quantity
/// the core names, else the same sentence about `label`.
pub fn non_finite_sentence(joint: Option<usize>, quantity: Option<Quantity>, label: &str, names: &[String]) -> String {
    match quantity {
        Some(quantity) => scara_io::core_error_message(&CoreError::NonFinite { joint, quantity }, names),
        None => match joint.and_then(|j| names.get(j)) {
            Some(name) => format!("joint {name:?}: {label} is not a finite number"),
            None => format!("{label} is not a finite number"),
        },
    }
}

/// A `MemoryError` for a result or a copy of `count` values of 8 bytes
/// (saturated), `what` saying which.
pub fn memory_error(what: &str, count: usize) -> PyErr {
    let bytes = count.saturating_mul(8);
    pyo3::exceptions::PyMemoryError::new_err(format!(
        "{what}: {count} float64 values ({:.3} GB) is more memory than this machine can give: \
         split the batch or ask for fewer samples",
        bytes as f64 / 1e9
    ))
}

/// Keeps Rust's panic messages and backtraces off the user's terminal: a
/// panic in scara is caught where a call enters the core and raised as an
/// `InternalError`, which carries its message.
pub fn quiet_panics() {
    std::panic::set_hook(Box::new(|_| {}));
}

/// Runs `f`, a panic in it caught and raised as an `InternalError`: the
/// guard of every entry point that is not a computation (those are guarded
/// where they run, with the GIL released).
pub fn guarded<T>(py: Python<'_>, f: impl FnOnce() -> PyResult<T>) -> PyResult<T> {
    std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)).unwrap_or_else(|payload| Err(internal_error(py, payload)))
}

/// The exception for a caught Rust panic, which must never reach Python as one.
pub fn internal_error(py: Python<'_>, payload: Box<dyn std::any::Any + Send>) -> PyErr {
    let what = payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".to_string());
    error(py, Kind::Internal, format!("internal error in scara (please report it): {what}"), &[])
}

/// The `RobotFileError` of a robot file that could not be loaded: the CLI's
/// one-line message (`file:line:column: joint "name": what`), its help, and
/// each piece as an attribute.
pub fn load_error(py: Python<'_>, err: &scara_io::LoadError) -> PyErr {
    // The CLI's rendering of the same error, so both show the same text.
    let message = err.report().trim_end().to_string();
    let mut attributes: Vec<(&str, Py<PyAny>)> = Vec::new();
    let mut text = |name: &'static str, value: Option<&str>| {
        let value = match value {
            Some(v) => PyString::new(py, v).into_any().unbind(),
            None => py.None(),
        };
        attributes.push((name, value));
    };
    let file = err.path.as_ref().map(|p| p.display().to_string());
    text("file", file.as_deref());
    text("joint_name", err.joint.as_deref());
    text("quantity", err.quantity.as_deref());
    text("kind", Some(err.kind.name()));
    text("help", err.help.as_deref());
    for (name, value) in [("line", err.line), ("column", err.column)] {
        let value = match value {
            Some(v) => v.into_pyobject(py).map(|o| o.into_any().unbind()).unwrap_or_else(|_| py.None()),
            None => py.None(),
        };
        attributes.push((name, value));
    }
    error(py, Kind::RobotFile, message, &attributes)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shapes_print_as_python_does() {
        assert_eq!(shape_text(&[3]), "(3,)");
        assert_eq!(shape_text(&[2, 3]), "(2, 3)");
        assert_eq!(shape_text(&[]), "()");
    }
}
