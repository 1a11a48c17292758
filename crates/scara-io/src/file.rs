//! Reading the files scara is given: regular files only, of a bounded size,
//! UTF-8 text; and the files a robot or motion file names, confined to its
//! folder.

use std::io::Read;
use std::path::{Path, PathBuf};

use crate::error::{ErrorKind, LoadError, Result};

/// The largest robot file (TOML or URDF) or TOML motion file scara reads,
/// in bytes (4 MiB).
///
/// A robot file of the capacity's 128 joints is a few tens of kB; a larger
/// file is refused before it is read, so that parsing (some 60 bytes of
/// memory per byte of a TOML array, at worst) stays within a few hundred MB.
pub const MAX_FILE_BYTES: u64 = 4 * 1024 * 1024;

/// The largest CSV file of samples scara reads, in bytes (16 MiB): hundreds
/// of thousands of samples, read in some 4 bytes of memory per byte.
pub const MAX_CSV_BYTES: u64 = 16 * 1024 * 1024;

/// The largest recording (CSV of t, q, τ per sample) scara identifies from,
/// in bytes (256 MiB): some ten million samples of a 6-axis arm.
pub const MAX_RECORDING_BYTES: u64 = 256 * 1024 * 1024;

/// A whole number of MiB, as messages state the limit.
fn mib(bytes: u64) -> String {
    format!("{} MiB", bytes / (1024 * 1024))
}

/// The text of a file of size at most `limit` bytes: `what` names the
/// file in messages ("robot file", "motion file"). A leading byte order
/// mark is dropped, and a lone carriage return (the line ending of old Mac
/// files) reads as a line feed: one byte for one, so that every offset into
/// the text stays that of the file.
///
/// Only regular files are read: a directory, a device (`/dev/zero`), a FIFO
/// or a socket is refused before it is opened, so that reading never blocks
/// nor runs out of memory. Errors carry the path.
pub(crate) fn read_text(path: &Path, what: &str, limit: u64) -> Result<String> {
    let io = |message: String| LoadError::new(ErrorKind::Io, message).with_path(path);
    let reason = |e: &std::io::Error| match e.kind() {
        std::io::ErrorKind::NotFound => "no such file".to_string(),
        std::io::ErrorKind::PermissionDenied => "permission denied".to_string(),
        _ => e.to_string(),
    };
    let meta = std::fs::metadata(path).map_err(|e| io(format!("cannot read the {what}: {}", reason(&e))))?;
    if meta.is_dir() {
        return Err(io(format!("is a directory, not a {what}")));
    }
    if !meta.is_file() {
        return Err(io(format!("is not a regular file (a device, a pipe or a socket): expected a {what}")));
    }
    if meta.len() > limit {
        return Err(too_large(meta.len(), what, limit).with_path(path));
    }
    let file = std::fs::File::open(path).map_err(|e| io(format!("cannot read the {what}: {}", reason(&e))))?;
    // The file may grow between the size check and the read: read one byte
    // past the limit at most.
    let mut bytes = Vec::with_capacity(meta.len() as usize);
    file.take(limit + 1).read_to_end(&mut bytes).map_err(|e| io(format!("cannot read the {what}: {}", reason(&e))))?;
    if bytes.len() as u64 > limit {
        return Err(too_large(bytes.len() as u64, what, limit).with_path(path));
    }
    lone_returns_to_line_feeds(&mut bytes);
    let mut text =
        String::from_utf8(bytes).map_err(|_| io(format!("is not a text file (not UTF-8): expected a {what}")))?;
    if text.contains('\0') {
        return Err(io(format!("is not a text file (it holds NUL bytes): expected a {what}")));
    }
    if text.starts_with('\u{feff}') {
        text.drain(..'\u{feff}'.len_utf8());
    }
    Ok(text)
}

/// Turns each CR not followed by LF into LF, leaving CRLF as it is: TOML
/// and XML parsers count lines by LF, and TOML refuses a lone CR.
fn lone_returns_to_line_feeds(bytes: &mut [u8]) {
    for k in 0..bytes.len() {
        if bytes[k] == b'\r' && bytes.get(k + 1) != Some(&b'\n') {
            bytes[k] = b'\n';
        }
    }
}

/// The error of a text longer than `limit` bytes.
fn too_large(bytes: u64, what: &str, limit: u64) -> LoadError {
    LoadError::new(
        ErrorKind::Io,
        format!("is too large for a {what}: {bytes} bytes, more than the limit of {}", mib(limit)),
    )
    .with_help(format!("scara reads {what}s of up to {} ({limit} bytes)", mib(limit)))
}

/// Refuses a text longer than `limit` bytes given as a string.
pub(crate) fn check_length(text: &str, what: &str, limit: u64) -> Result<()> {
    if text.len() as u64 > limit {
        return Err(too_large(text.len() as u64, what, limit));
    }
    Ok(())
}

/// Why a file a robot or motion file names cannot be read, as a sentence
/// (without the key and its location, which the caller adds).
#[derive(Debug)]
pub(crate) enum Refused {
    /// The named path leads out of the folder (`..`, an absolute path, a link).
    Outside(PathBuf),
    /// The named file does not exist (or its folder does not).
    Missing(PathBuf),
}

/// The path of `name`, a file named inside a file of folder `dir` (the
/// current folder when `None`), if it lies in that folder or below once
/// links are resolved.
pub(crate) fn confined(dir: Option<&Path>, name: &str) -> std::result::Result<PathBuf, Refused> {
    let dir = match dir {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let joined = dir.join(name);
    let root = std::fs::canonicalize(&dir).map_err(|_| Refused::Missing(joined.clone()))?;
    let real = std::fs::canonicalize(&joined).map_err(|_| {
        // Say "outside" before "missing" for a path that leaves the folder
        // as written, so that no probing of other folders is possible.
        if Path::new(name).is_absolute() || Path::new(name).components().any(|c| c == std::path::Component::ParentDir) {
            Refused::Outside(joined.clone())
        } else {
            Refused::Missing(joined.clone())
        }
    })?;
    if real.starts_with(&root) {
        Ok(real)
    } else {
        Err(Refused::Outside(joined))
    }
}
