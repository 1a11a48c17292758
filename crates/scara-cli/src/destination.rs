//! Where a command's data goes: standard output, or the file of `-o`.
//!
//! A file is written whole or not at all: the data goes to a temporary file
//! beside it, renamed over the target once complete, and removed if the
//! command fails midway, so that no half-written file is ever left behind.
//! A target that is not a regular file (`/dev/null`, a FIFO) is written
//! directly, as there is nothing to rename over it.

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

use crate::failure::{io_reason, printable_path, Failure};

/// An open destination of data; [`Destination::commit`] completes it.
pub struct Destination {
    sink: Sink,
}

enum Sink {
    Stdout(BufWriter<std::io::Stdout>),
    /// A temporary file, renamed to `target` on commit.
    Temporary {
        file: BufWriter<File>,
        temporary: PathBuf,
        target: PathBuf,
        committed: bool,
    },
    /// A device or FIFO, written as it is.
    Direct {
        file: BufWriter<File>,
        target: PathBuf,
    },
}

impl Destination {
    /// Standard output, or the file `path`.
    pub fn open(path: Option<&Path>) -> Result<Self, Failure> {
        let Some(target) = path else {
            return Ok(Destination { sink: Sink::Stdout(BufWriter::with_capacity(1 << 16, std::io::stdout())) });
        };
        let refused = |e: std::io::Error| write_failure(Some(target), &e);
        let special = std::fs::metadata(target).is_ok_and(|m| !m.is_file() && !m.is_dir());
        if special {
            let file = std::fs::OpenOptions::new().write(true).open(target).map_err(refused)?;
            return Ok(Destination { sink: Sink::Direct { file: BufWriter::new(file), target: target.to_path_buf() } });
        }
        if target.is_dir() {
            return Err(Failure::Usage(format!("-o {}: is a directory, not a file", printable_path(target))));
        }
        let temporary = temporary_beside(target);
        let file = std::fs::OpenOptions::new().write(true).create_new(true).open(&temporary).map_err(refused)?;
        Ok(Destination {
            sink: Sink::Temporary {
                file: BufWriter::with_capacity(1 << 16, file),
                temporary,
                target: target.to_path_buf(),
                committed: false,
            },
        })
    }

    /// The file written to, if not standard output.
    fn target(&self) -> Option<&Path> {
        match &self.sink {
            Sink::Stdout(_) => None,
            Sink::Temporary { target, .. } | Sink::Direct { target, .. } => Some(target),
        }
    }

    /// The failure of an error `e` while writing here.
    pub fn failure(&self, e: &std::io::Error) -> Failure {
        write_failure(self.target(), e)
    }

    /// Flushes the data and, for a file, puts it in place of the target.
    pub fn commit(mut self) -> Result<(), Failure> {
        match self.flush() {
            Err(e) if matches!(self.sink, Sink::Stdout(_)) && reader_left(&e) => return Ok(()),
            Err(e) => return Err(self.failure(&e)),
            Ok(()) => {}
        }
        if let Sink::Temporary { file, temporary, target, committed } = &mut self.sink {
            file.get_ref().sync_all().map_err(|e| write_failure(Some(target), &e))?;
            std::fs::rename(&*temporary, &*target).map_err(|e| write_failure(Some(target), &e))?;
            *committed = true;
        }
        Ok(())
    }
}

impl Write for Destination {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        match &mut self.sink {
            Sink::Stdout(out) => out.write(buf),
            Sink::Temporary { file, .. } | Sink::Direct { file, .. } => file.write(buf),
        }
    }

    fn write_all(&mut self, buf: &[u8]) -> std::io::Result<()> {
        match &mut self.sink {
            Sink::Stdout(out) => out.write_all(buf),
            Sink::Temporary { file, .. } | Sink::Direct { file, .. } => file.write_all(buf),
        }
    }

    fn flush(&mut self) -> std::io::Result<()> {
        match &mut self.sink {
            Sink::Stdout(out) => out.flush(),
            Sink::Temporary { file, .. } | Sink::Direct { file, .. } => file.flush(),
        }
    }
}

impl Drop for Destination {
    /// A file not committed is removed: the command failed before it was complete.
    fn drop(&mut self) {
        if let Sink::Temporary { temporary, committed: false, .. } = &self.sink {
            let _ = std::fs::remove_file(temporary);
        }
    }
}

/// A fresh name in the folder of `target`: `.<name>.<pid>.scara-tmp`.
fn temporary_beside(target: &Path) -> PathBuf {
    let name = target.file_name().map_or_else(|| "output".into(), |n| n.to_string_lossy().into_owned());
    target.with_file_name(format!(".{name}.{}.scara-tmp", std::process::id()))
}

/// The failure of writing to `target` (standard output when `None`).
fn write_failure(target: Option<&Path>, e: &std::io::Error) -> Failure {
    match target {
        Some(path) => Failure::Usage(format!("cannot write the output to {}: {}", printable_path(path), io_reason(e))),
        None => Failure::Usage(format!("cannot write the output: {}", io_reason(e))),
    }
}

/// Whether a write failed because the reader of standard output went away
/// (`| head`): the reader's choice, not a failure.
pub fn reader_left(e: &std::io::Error) -> bool {
    e.kind() == std::io::ErrorKind::BrokenPipe
}

/// Writes `text` to standard output or the file `path`, whole.
pub fn write_text(path: Option<&Path>, text: &str) -> Result<(), Failure> {
    let mut destination = Destination::open(path)?;
    match destination.write_all(text.as_bytes()) {
        Err(e) if reader_left(&e) => return Ok(()),
        Err(e) => return Err(destination.failure(&e)),
        Ok(()) => {}
    }
    destination.commit()
}
