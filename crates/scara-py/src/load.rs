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
    let loaded = match source {
        // Regular files only: a device (/dev/zero) or a FIFO would be read forever.
        Source::Path(path) if std::fs::metadata(path).is_ok_and(|m| !m.is_file() && !m.is_dir()) => {
            let message = "cannot read the file: it is not a regular file (a device, a FIFO or a socket)".to_string();
            Err(scara_io::LoadError::new(scara_io::ErrorKind::Io, message).with_path(path))
        }
        Source::Path(path) => match std::fs::read_to_string(path) {
            Ok(text) => scara_io::load_str(&text, format, Some(path)),
            Err(e) => {
                let reason = match e.kind() {
                    std::io::ErrorKind::NotFound => "no such file".to_string(),
                    std::io::ErrorKind::InvalidData => "is not a text file (not UTF-8)".to_string(),
                    _ if path.is_dir() => "is a directory, not a robot file".to_string(),
                    _ => e.to_string(),
                };
                let message = format!("cannot read the file: {reason}");
                Err(scara_io::LoadError::new(scara_io::ErrorKind::Io, message).with_path(path))
            }
        },
        Source::Text(text) => scara_io::load_str(text, format, None),
    }
    .map_err(|e| load_error(py, &e))?;
    Ok(loaded)
}
