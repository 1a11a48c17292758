//! `Robot.codegen`: code specialised to the robot (scara-codegen's
//! `generate`, as `scara-cli codegen` writes it), returned as texts.

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString};
use scara_codegen::{check_name, default_name, generate, near_quarter_turns, Function, Language, Options, Scalar};

use crate::display::user_warning;
use crate::robot::PyRobot;

/// A `ValueError` naming argument `name`.
fn refused(name: &str, why: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(format!("{name}: {why}"))
}

/// The functions of argument `functions`: every one for None, else a
/// comma-separated string or a sequence of names, by `Function`'s own parsing.
fn functions(ob: Option<&Bound<'_, PyAny>>) -> PyResult<Vec<Function>> {
    let Some(ob) = ob.filter(|ob| !ob.is_none()) else { return Ok(Function::ALL.to_vec()) };
    if let Ok(list) = ob.cast::<PyString>() {
        return Function::parse_list(&list.to_cow()?).map_err(|e| refused("functions", e));
    }
    let names: Vec<String> = ob.extract().map_err(|_| {
        refused("functions", "expected a list of function names such as [\"rnea\", \"mass_matrix\"], or None for all")
    })?;
    Function::from_names(names.iter().map(String::as_str)).map_err(|e| refused("functions", e))
}

#[pymethods]
impl PyRobot {
    /// Code specialised to this robot, for controllers and firmware: its
    /// structure unrolled and its constants folded, the same results as
    /// ``rnea``, ``mass_matrix``, … (with the robot's gravity, drives,
    /// payload and tool), and the same bytes ``scara-cli codegen`` writes.
    ///
    /// Args:
    ///     lang: ``"c"`` (``NAME.h`` and ``NAME.c``, C99 needing only
    ///         ``<math.h>``) or ``"rust"`` (``NAME.rs``, a ``no_std`` module).
    ///     name: the files' name and the prefix of the C names, a C
    ///         identifier; by default the robot's name made one.
    ///     scalar: ``"f64"`` or ``"f32"`` (for single-precision FPUs).
    ///     functions: names among ``rnea``, ``gravity``, ``mass_matrix``,
    ///         ``forward_dynamics``, ``rnea_derivatives``, ``fk``,
    ///         ``jacobian`` (a list, or one comma-separated string); None for all.
    ///     friction: include the joints' and drives' friction in τ.
    ///
    /// Returns:
    ///     a dict of file name to its text, in the order the CLI writes them.
    ///
    /// Raises:
    ///     ValueError: an argument the generator refuses (naming it), or a
    ///         robot past its limits (too many joints; numbers beyond f32).
    ///
    /// Warns:
    ///     UserWarning: joints placed by rounded quarter turns (1.5708 rad
    ///         for π/2), which the code computes with as given, and what
    ///         the functions would save with them written in full.
    ///
    /// Example:
    ///     >>> files = scara.Robot.seed_scara().codegen("c", name="arm", functions=["rnea"])
    ///     >>> sorted(files)
    ///     ['arm.c', 'arm.h']
    ///     >>> "#define ARM_DOF 3" in files["arm.h"]
    ///     True
    #[pyo3(signature = (lang, *, name = None, scalar = "f64", functions = None, friction = true))]
    fn codegen<'py>(
        &self,
        py: Python<'py>,
        lang: &str,
        name: Option<String>,
        scalar: &str,
        functions: Option<&Bound<'py, PyAny>>,
        friction: bool,
    ) -> PyResult<Bound<'py, PyDict>> {
        let language = match lang {
            "c" => Language::C,
            "rust" => Language::Rust,
            _ => return Err(refused("lang", format!("{lang:?} is not a language: \"c\" or \"rust\""))),
        };
        let scalar = match scalar {
            "f64" => Scalar::F64,
            "f32" => Scalar::F32,
            _ => return Err(refused("scalar", format!("{scalar:?} is not a scalar type: \"f64\" or \"f32\""))),
        };
        let functions = self::functions(functions)?;
        if let Some(name) = &name {
            check_name(name, language).map_err(|e| refused("name", e))?;
        }
        let model = self.model();
        let name = name.unwrap_or_else(|| default_name(&model.name));
        let options = Options { scalar, functions, friction, ..Options::new(language, name) };
        let (files, near) = py
            .detach(|| {
                let files = generate(&model, &options)?;
                Ok::<_, scara_codegen::Error>((files, near_quarter_turns(&model, &options.functions, friction)))
            })
            .map_err(|e| PyValueError::new_err(e.to_string()))?;
        if let Some(near) = near {
            user_warning(py, &near.message())?;
        }
        let dict = PyDict::new(py);
        for file in files {
            dict.set_item(file.name, file.text)?;
        }
        Ok(dict)
    }
}
