//! Where a command's data goes: standard output, or a file (`-o`, `--plot`).
//!
//! A file is written whole or not at all: the data goes to a temporary file
//! beside it, renamed over the target once complete, and removed if the
//! command fails midway, so that no half-written file is ever left behind. A symbolic link is written
//! through: the file it points at is replaced, the link stays. A replaced
//! file keeps its permissions. A target that is not a regular file
//! (`/dev/null`, a terminal, a FIFO) is written directly, as there is
//! nothing to rename over it.

use std::fs::{File, OpenOptions};
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU32, Ordering};

use crate::failure::{io_reason, printable_path, Failure};

/// How many symbolic links are followed from a target before it is refused (Linux's own limit).
const MAX_LINKS: usize = 40;

/// An open destination of data; [`Destination::commit`] completes it.
pub struct Destination {
    sink: Sink,
}

enum Sink {
    Stdout(BufWriter<std::io::Stdout>),
    File { file: BufWriter<File>, staged: Staged },
}

impl Destination {
    /// Standard output, or the file `path`.
    pub fn open(path: Option<&Path>) -> Result<Self, Failure> {
        let Some(target) = path else {
            return Ok(Destination { sink: Sink::Stdout(BufWriter::with_capacity(1 << 16, std::io::stdout())) });
        };
        if target.is_dir() {
            return Err(Failure::Usage(format!("-o {}: is a directory, not a file", printable_path(target))));
        }
        let (staged, file) = Staged::open(target, None).map_err(|e| write_failure(Some(target), &e))?;
        Ok(Destination { sink: Sink::File { file: BufWriter::with_capacity(1 << 16, file), staged } })
    }

    /// The file written to, if not standard output.
    fn target(&self) -> Option<&Path> {
        match &self.sink {
            Sink::Stdout(_) => None,
            Sink::File { staged, .. } => Some(staged.target()),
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
        let Sink::File { file, staged } = self.sink else { return Ok(()) };
        let target = staged.target().to_path_buf();
        staged.commit(file.get_ref()).map_err(|e| write_failure(Some(&target), &e))
    }
}

impl Write for Destination {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        match &mut self.sink {
            Sink::Stdout(out) => out.write(buf),
            Sink::File { file, .. } => file.write(buf),
        }
    }

    fn write_all(&mut self, buf: &[u8]) -> std::io::Result<()> {
        match &mut self.sink {
            Sink::Stdout(out) => out.write_all(buf),
            Sink::File { file, .. } => file.write_all(buf),
        }
    }

    fn flush(&mut self) -> std::io::Result<()> {
        match &mut self.sink {
            Sink::Stdout(out) => out.flush(),
            Sink::File { file, .. } => file.flush(),
        }
    }
}

/// A file being written in place of a target: a temporary file beside the
/// file the target names, or the target itself where it is a device or a
/// FIFO. Dropped before [`Staged::commit`], the temporary file is removed.
pub struct Staged {
    /// The path as given, for messages.
    target: PathBuf,
    /// The temporary file, and the file it replaces (`target`, its links followed).
    temporary: Option<(PathBuf, PathBuf)>,
    committed: bool,
}

impl Staged {
    /// Starts writing `target`: the staging, and the file to write to, open.
    /// A temporary file's name ends in `.tmp`, and then in `.extension` if
    /// given (for writers that choose a format by the name).
    pub fn open(target: &Path, extension: Option<&str>) -> std::io::Result<(Self, File)> {
        let mut staged = Staged { target: target.to_path_buf(), temporary: None, committed: false };
        if is_special(target) {
            let file = OpenOptions::new().write(true).open(target)?;
            return Ok((staged, file));
        }
        let replaced = resolve(target)?;
        if replaced.is_dir() {
            return Err(std::io::ErrorKind::IsADirectory.into());
        }
        let (temporary, file) = create_beside(&replaced, extension)?;
        staged.temporary = Some((temporary, replaced));
        Ok((staged, file))
    }

    /// The path as given.
    pub fn target(&self) -> &Path {
        &self.target
    }

    /// Where to write: the temporary file, or the target itself.
    pub fn path(&self) -> &Path {
        self.temporary.as_ref().map_or(&self.target, |(temporary, _)| temporary)
    }

    /// Puts the written `file` (open on [`Staged::path`]) in place of the target.
    pub fn commit(mut self, file: &File) -> std::io::Result<()> {
        if let Some((temporary, replaced)) = &self.temporary {
            file.sync_all()?;
            std::fs::rename(temporary, replaced)?;
        }
        self.committed = true;
        Ok(())
    }
}

impl Drop for Staged {
    /// A file not committed is removed: the command failed before it was complete.
    fn drop(&mut self) {
        if let (Some((temporary, _)), false) = (&self.temporary, self.committed) {
            let _ = std::fs::remove_file(temporary);
        }
    }
}

/// Whether `path` names (through its links) something that exists and is
/// neither a regular file nor a folder: a device, a FIFO, a socket.
fn is_special(path: &Path) -> bool {
    std::fs::metadata(path).is_ok_and(|m| !m.is_file() && !m.is_dir())
}

/// `path` with its symbolic links followed to the file they name, which
/// need not exist yet (a dangling link names the file it would create).
fn resolve(path: &Path) -> std::io::Result<PathBuf> {
    let mut path = path.to_path_buf();
    for _ in 0..MAX_LINKS {
        if !std::fs::symlink_metadata(&path).is_ok_and(|m| m.file_type().is_symlink()) {
            return Ok(path);
        }
        let link = std::fs::read_link(&path)?;
        // A relative link is relative to the folder it is in; an absolute one replaces the path.
        path = path.parent().map_or_else(|| link.clone(), |folder| folder.join(&link));
    }
    Err(std::io::Error::other("too many levels of symbolic links"))
}

/// A new, empty file beside `replaced`, with the permissions of `replaced`
/// if it exists: `.scara-<pid>-<n>.tmp[.extension]`, short so that any name
/// the filesystem takes for `replaced` leaves room for it.
fn create_beside(replaced: &Path, extension: Option<&str>) -> std::io::Result<(PathBuf, File)> {
    static NEXT: AtomicU32 = AtomicU32::new(0);
    let mode = kept_mode(replaced);
    let mut taken = 0;
    loop {
        let n = NEXT.fetch_add(1, Ordering::Relaxed);
        let mut name = format!(".scara-{}-{n}.tmp", std::process::id());
        if let Some(extension) = extension {
            name = format!("{name}.{extension}");
        }
        let temporary = replaced.with_file_name(name);
        match create_new(&temporary, mode) {
            Ok(file) => return Ok((temporary, file)),
            Err(e) => {
                // A file left by an earlier process of the same id: take the next name.
                if e.kind() != std::io::ErrorKind::AlreadyExists || taken == 100 {
                    return Err(e);
                }
                taken += 1;
            }
        }
    }
}

/// The permission bits of the existing file `path`, to give the file that replaces it.
#[cfg(unix)]
fn kept_mode(path: &Path) -> Option<u32> {
    use std::os::unix::fs::PermissionsExt;
    std::fs::metadata(path).ok().map(|m| m.permissions().mode() & 0o777)
}

#[cfg(not(unix))]
fn kept_mode(_path: &Path) -> Option<u32> {
    None
}

/// Creates `path`, which must not exist, with permission bits `mode`, or the
/// usual ones of a new file. It is private until the bits are set, so that
/// no one can open it in between; where the filesystem keeps no such bits,
/// it stays as created.
#[cfg(unix)]
fn create_new(path: &Path, mode: Option<u32>) -> std::io::Result<File> {
    use std::os::unix::fs::{OpenOptionsExt, PermissionsExt};
    let mut options = OpenOptions::new();
    options.write(true).create_new(true);
    if mode.is_some() {
        options.mode(0o600);
    }
    let file = options.open(path)?;
    if let Some(mode) = mode {
        let _ = file.set_permissions(std::fs::Permissions::from_mode(mode));
    }
    Ok(file)
}

#[cfg(not(unix))]
fn create_new(path: &Path, _mode: Option<u32>) -> std::io::Result<File> {
    OpenOptions::new().write(true).create_new(true).open(path)
}

/// Refuses two outputs of one command that name the same file, `-o` and
/// `--plot`: the one written last would replace the other.
pub fn distinct(output: Option<&Path>, plot: Option<&Path>) -> Result<(), Failure> {
    let (Some(output), Some(plot)) = (output, plot) else { return Ok(()) };
    if identity(output) != identity(plot) {
        return Ok(());
    }
    Err(Failure::Usage(format!("-o and --plot name the same file, {}: give each its own file", printable_path(plot))))
}

/// The absolute path of the file `path` names, its links followed, whether
/// or not it exists yet: two paths of one identity write one file.
fn identity(path: &Path) -> PathBuf {
    let resolved = resolve(path).unwrap_or_else(|_| path.to_path_buf());
    if let Ok(existing) = std::fs::canonicalize(&resolved) {
        return existing;
    }
    let (Some(folder), Some(name)) = (resolved.parent(), resolved.file_name()) else { return resolved };
    let folder = if folder.as_os_str().is_empty() { Path::new(".") } else { folder };
    std::fs::canonicalize(folder).map_or(resolved.clone(), |folder| folder.join(name))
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
