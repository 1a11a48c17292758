//! Loading robot files (or their text) through scara-io, the one loader the
//! CLI uses too.

use std::ffi::CString;
use std::path::Path;

use pyo3::exceptions::PyUserWarning;
use pyo3::prelude::*;
use scara_io::{LoadOptions, LoadedRobot, SourceFormat};

use crate::errors::{guarded, load_error, physical_consistency_warning};

/// Where a robot description comes from.
pub enum Source<'a> {
    Path(&'a Path),
    Text(&'a str),
}

/// Loads a robot file (or its text) of `format` as `options` say; the
/// loader's warnings become Python `UserWarning`s, and inertias no rigid body
/// has `PhysicalConsistencyWarning`s (see [`warn`]).
pub fn load(py: Python<'_>, source: Source<'_>, format: SourceFormat, options: &LoadOptions) -> PyResult<LoadedRobot> {
    let loaded = guarded(py, || load_unguarded(py, source, format, options))?;
    warn(py, &loaded)?;
    Ok(loaded)
}

/// Issues a robot's warnings through Python's `warnings`: what the loader
/// changed or could not model as `UserWarning`, inertias that break the
/// triangle inequality as `PhysicalConsistencyWarning`.
pub fn warn(py: Python<'_>, loaded: &LoadedRobot) -> PyResult<()> {
    let user = py.get_type::<PyUserWarning>();
    let physical = physical_consistency_warning(py);
    let all = loaded.warnings.iter().map(|w| (w, &user)).chain(loaded.physical_warnings.iter().map(|w| (w, &physical)));
    for (warning, category) in all {
        let text = CString::new(warning.replace('\0', " ")).unwrap_or_default();
        PyErr::warn(py, category, &text, 2)?;
    }
    Ok(())
}

fn load_unguarded(
    py: Python<'_>,
    source: Source<'_>,
    format: SourceFormat,
    options: &LoadOptions,
) -> PyResult<LoadedRobot> {
    // scara-io reads regular files only, up to its size limit, as the CLI does.
    let loaded = match source {
        Source::Path(path) => scara_io::load_with(path, format, options),
        Source::Text(text) => scara_io::load_str_with(text, format, None, options),
    }
    .map_err(|e| load_error(py, &e))?;
    Ok(loaded)
}
