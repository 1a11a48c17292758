//! Loading robot files (or their text) through scara-io, the one loader the
//! CLI uses too.

use std::ffi::CString;
use std::path::Path;

use pyo3::exceptions::PyUserWarning;
use pyo3::prelude::*;
use scara_io::{LoadedRobot, SourceFormat};

use crate::errors::{guarded, load_error};

/// Where a robot description comes from.
pub enum Source<'a> {
    Path(&'a Path),
    Text(&'a str),
}

/// Loads a robot file (or its text) of `format`; the loader's warnings
/// become Python `UserWarning`s.
pub fn load(py: Python<'_>, source: Source<'_>, format: SourceFormat) -> PyResult<LoadedRobot> {
    let loaded = guarded(py, || load_unguarded(py, source, format))?;
    let category = py.get_type::<PyUserWarning>();
    for warning in &loaded.warnings {
        let text = CString::new(warning.replace('\0', " ")).unwrap_or_default();
        PyErr::warn(py, &category, &text, 2)?;
    }
    Ok(loaded)
}

fn load_unguarded(py: Python<'_>, source: Source<'_>, format: SourceFormat) -> PyResult<LoadedRobot> {
    // scara-io reads regular files only, up to its size limit, as the CLI does.
    let loaded = match source {
        Source::Path(path) => scara_io::load_as(path, format),
        Source::Text(text) => scara_io::load_str(text, format, None),
    }
    .map_err(|e| load_error(py, &e))?;
    Ok(loaded)
}
