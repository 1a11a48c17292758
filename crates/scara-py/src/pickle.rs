//! The pickled form of a robot: the text of its robot file, the one
//! serialisation of a robot (`scara_io::to_toml`, which loads back as the
//! very robot, bit for bit), and beside it only what a robot file cannot
//! hold: the format the robot came from and the warnings its loading gave.

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use scara_io::{LoadedRobot, SourceFormat};

use crate::errors::guarded;

/// A pickled form of `class` that is not one this scara wrote: a `ValueError`.
pub fn not_pickled(class: &str, what: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(format!("not a pickled {class}: {what}"))
}

/// The class [`loaded_from_state`] reads, as its messages name it.
const ROBOT: &str = "scara.Robot";

/// Who the robot file of a pickle says wrote it.
const WRITER: &str = "scara pickle";

/// A robot's pickled form: its robot file, then what a file cannot say,
/// each needed for the unpickled robot to be the one pickled:
///
/// - the format it was loaded from (`"toml"` or `"urdf"`): a robot compares
///   equal only to one of its own format, and a URDF robot is written as
///   URDF placements, never as a DH table, whatever its joints;
/// - the loader's warnings and the physical-consistency warnings, as
///   `robot.warnings` lists them: they speak of the file the robot came
///   from, which the text written from the model does not reproduce.
pub type RobotState = (String, &'static str, Vec<String>, Vec<String>);

/// The pickled form of `loaded` (see [`RobotState`]).
pub fn loaded_state(loaded: &LoadedRobot) -> RobotState {
    (scara_io::to_toml(loaded, WRITER), loaded.format.name(), loaded.warnings.clone(), loaded.physical_warnings.clone())
}

/// The robot of a pickled form: its robot file loaded as every robot file
/// is, so that a tampered one is refused as a file would be.
pub fn loaded_from_state(py: Python<'_>, state: &Bound<'_, PyAny>) -> PyResult<LoadedRobot> {
    let (text, format, warnings, physical): (String, String, Vec<String>, Vec<String>) =
        state.extract().map_err(|_| {
            not_pickled(ROBOT, "expected (robot file text, format, warnings, physical warnings); a robot pickled by scara 0.1 does not load")
        })?;
    let format = match format.as_str() {
        "toml" => SourceFormat::Toml,
        "urdf" => SourceFormat::Urdf,
        "mjcf" => SourceFormat::Mjcf,
        other => return Err(not_pickled(ROBOT, format!("format {other:?}, not \"toml\", \"urdf\" or \"mjcf\""))),
    };
    let mut loaded = guarded(py, || {
        scara_io::load_str(&text, SourceFormat::Toml, None)
            .map_err(|e| not_pickled(ROBOT, format!("its robot file does not load: {e}")))
    })?;
    loaded.format = format;
    loaded.warnings = warnings;
    loaded.physical_warnings = physical;
    Ok(loaded)
}
