//! Where a command's data goes: standard output (no `-o`, or `-o -`), or a
//! file (`-o`, `--plot`).
//!
//! A file is written whole or not at all: the data goes to a temporary file
//! beside it, renamed over the target once complete, and removed if the
//! command fails midway or is interrupted (Ctrl-C, SIGTERM, SIGHUP: see
//! [`remove_staged_on_signals`]), so that no half-written file is ever left behind.
//! The outputs of one command are put in place together, once every one is
//! written ([`commit_all`]): a command that fails leaves none of them. A symbolic link is written
//! through: the file it points at is replaced, the link stays. A replaced
//! file keeps its permissions; a read-only one (no write permission for
//! anyone) is refused, not replaced. A target that is not a regular file
//! (`/dev/null`, a terminal, a FIFO) is written directly, as there is
//! nothing to rename over it. No output may be one of the command's inputs ([`not_an_input`]).

use std::fs::{File, OpenOptions};
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU32, Ordering};
use std::sync::{Mutex, MutexGuard, PoisonError};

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
    /// Standard output, or the file `path` (`-` for standard output too).
    pub fn open(path: Option<&Path>) -> Result<Self, Failure> {
        let Some(target) = path.filter(|p| !is_stdout(p)) else {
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
    pub fn commit(self) -> Result<(), Failure> {
        self.commit_with(Vec::new())
    }

    /// Flushes the data and puts it in place with the command's other
    /// outputs, `others` (written already): all of them, or none if this one
    /// cannot be completed.
    pub fn commit_with(mut self, others: Vec<Ready>) -> Result<(), Failure> {
        match self.flush() {
            Err(e) if matches!(self.sink, Sink::Stdout(_)) && reader_left(&e) => return commit_all(others),
            Err(e) => return Err(self.failure(&e)),
            Ok(()) => {}
        }
        let Sink::File { file, staged } = self.sink else { return commit_all(others) };
        let target = staged.target().to_path_buf();
        let ready = staged.ready(file.get_ref()).map_err(|e| write_failure(Some(&target), &e))?;
        commit_all(std::iter::once(ready).chain(others).collect())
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

/// Temporary files made and not yet put in place, for the signal handler to
/// remove: a file is listed, renamed and unlisted under this lock, so that
/// an interruption finds each either listed or in place.
static STAGED: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

fn staged_files() -> MutexGuard<'static, Vec<PathBuf>> {
    STAGED.lock().unwrap_or_else(PoisonError::into_inner)
}

/// On Ctrl-C (SIGINT), SIGTERM or SIGHUP, removes the temporary files of
/// the outputs not yet in place and exits with the shell's status for the
/// signal, 128 + its number (130, 143, 129): an interrupted command leaves
/// its old outputs as they were and no temporary file beside them.
#[cfg(unix)]
pub fn remove_staged_on_signals() {
    use signal_hook::consts::{SIGHUP, SIGINT, SIGTERM};
    // Without the handler the signals still end the command, as by default.
    let Ok(mut signals) = signal_hook::iterator::Signals::new([SIGINT, SIGTERM, SIGHUP]) else { return };
    let _ = std::thread::Builder::new().name("signals".into()).spawn(move || {
        if let Some(signal) = signals.forever().next() {
            // Held until the process ends: no file is renamed or staged after this.
            let staged = staged_files();
            for temporary in staged.iter() {
                let _ = std::fs::remove_file(temporary);
            }
            std::process::exit(128 + signal);
        }
    });
}

#[cfg(not(unix))]
pub fn remove_staged_on_signals() {}

/// A file being written in place of a target: a temporary file beside the
/// file the target names, or the target itself where it is a device or a
/// FIFO. Dropped before it is put in place ([`Ready::commit`]), the temporary file is removed.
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
        // `out/` names a folder, there or not: no file can be put in its place.
        if target.as_os_str().to_string_lossy().ends_with(std::path::MAIN_SEPARATOR) {
            return Err(std::io::Error::new(std::io::ErrorKind::IsADirectory, "the name ends in a folder separator"));
        }
        let replaced = resolve(target)?;
        match std::fs::metadata(&replaced) {
            Ok(m) if m.is_dir() => return Err(std::io::ErrorKind::IsADirectory.into()),
            // By its permission bits, not by whether this user could write it anyway (root can).
            Ok(m) if m.permissions().readonly() => {
                return Err(std::io::Error::new(
                    std::io::ErrorKind::PermissionDenied,
                    "the file is read-only (no one may write it): make it writable, or choose another file",
                ))
            }
            _ => {}
        }
        let mut listed = staged_files();
        let (temporary, file) = create_beside(&replaced, extension)?;
        listed.push(temporary.clone());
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

    /// The written `file` (open on [`Staged::path`]), on disk and ready to be put in place.
    pub fn ready(self, file: &File) -> std::io::Result<Ready> {
        if self.temporary.is_some() {
            file.sync_all()?;
        }
        Ok(Ready(self))
    }
}

impl Drop for Staged {
    /// A file not committed is removed: the command failed before it was complete.
    fn drop(&mut self) {
        if let (Some((temporary, _)), false) = (&self.temporary, self.committed) {
            let mut listed = staged_files();
            let _ = std::fs::remove_file(temporary);
            listed.retain(|p| p != temporary);
        }
    }
}

/// An output written whole, to be put in place of its target with the
/// command's other outputs ([`commit_all`]); dropped, it is removed.
pub struct Ready(Staged);

impl Ready {
    /// Renames the file over its target.
    fn commit(mut self) -> std::io::Result<()> {
        if let Some((temporary, replaced)) = &self.0.temporary {
            let mut listed = staged_files();
            std::fs::rename(temporary, replaced)?;
            listed.retain(|p| p != temporary);
        }
        self.0.committed = true;
        Ok(())
    }
}

/// Puts the outputs in place, in order. A rename can still fail (the folder
/// changed under the command): the outputs after it are then removed, and
/// the failure says which ones were already put in place.
pub fn commit_all(outputs: Vec<Ready>) -> Result<(), Failure> {
    let mut done: Vec<String> = Vec::new();
    let mut outputs = outputs.into_iter();
    for output in outputs.by_ref() {
        let target = printable_path(output.0.target());
        if let Err(e) = output.commit() {
            let mut message = format!("cannot put the output {target} in place: {}", io_reason(&e));
            if !done.is_empty() {
                message += &format!("; already written: {}", done.join(", "));
            }
            return Err(Failure::Usage(message));
        }
        done.push(target);
    }
    Ok(())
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
            // A file left by an earlier process of the same id: take the next name.
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists && taken < 100 => taken += 1,
            // The folder refused a new file (read-only, full): the folder is at fault, not the file.
            Err(e) => {
                let folder = folder_of(replaced);
                let message =
                    format!("cannot create a file in the folder {}: {}", printable_path(folder), io_reason(&e));
                return Err(std::io::Error::new(e.kind(), message));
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

/// The folder a file is in (`.` for a bare name).
fn folder_of(path: &Path) -> &Path {
    path.parent().filter(|f| !f.as_os_str().is_empty()).unwrap_or(Path::new("."))
}

/// Whether `-o` names standard output: `-`, as for inputs.
pub fn is_stdout(path: &Path) -> bool {
    path == Path::new("-")
}

/// Refuses two outputs (each with its flag: `-o`, `--plot`, `--plot-envelope`)
/// that name one file: the second would replace the first. Standard output
/// (`-o -`) is no file.
pub fn distinct(outputs: &[(&str, &Path)]) -> Result<(), Failure> {
    for (k, (flag, path)) in outputs.iter().enumerate() {
        if let Some((other, _)) =
            outputs[..k].iter().find(|(_, earlier)| !is_stdout(earlier) && !is_stdout(path) && same_file(earlier, path))
        {
            return Err(Failure::Usage(format!(
                "{other} and {flag} name the same file, {}: give each its own file",
                printable_path(path)
            )));
        }
    }
    Ok(())
}

/// Refuses an output (`flag`, `-o` or `--plot`) that names one of the
/// command's `inputs` (each with the flag or argument that gave it): the
/// input would be replaced by what was computed from it. Checked before
/// anything is computed, by the file itself (links followed, one device and
/// inode), however either path spells it.
pub fn not_an_input(flag: &str, output: Option<&Path>, inputs: &[(&str, &Path)]) -> Result<(), Failure> {
    let Some(output) = output.filter(|p| !is_stdout(p)) else { return Ok(()) };
    match inputs.iter().find(|(_, input)| !is_stdout(input) && same_file(output, input)) {
        None => Ok(()),
        Some((what, input)) => Err(Failure::Usage(format!(
            "{flag} {} is the {what}, {}: writing it would replace an input of the command; choose another file",
            printable_path(output),
            printable_path(input)
        ))),
    }
}

/// Whether two paths name one file: the same device and inode where both
/// exist, else the same absolute path (links followed) of the file either would create.
fn same_file(a: &Path, b: &Path) -> bool {
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        if let (Ok(a), Ok(b)) = (std::fs::metadata(a), std::fs::metadata(b)) {
            return (a.dev(), a.ino()) == (b.dev(), b.ino());
        }
    }
    identity(a) == identity(b)
}

/// The absolute path of the file `path` names, its links followed, whether
/// or not it exists yet: two paths of one identity write one file.
fn identity(path: &Path) -> PathBuf {
    let resolved = resolve(path).unwrap_or_else(|_| path.to_path_buf());
    if let Ok(existing) = std::fs::canonicalize(&resolved) {
        return existing;
    }
    let Some(name) = resolved.file_name() else { return resolved };
    std::fs::canonicalize(folder_of(&resolved)).map_or(resolved.clone(), |folder| folder.join(name))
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

/// Writes `text`, a stream's next rows, to `out` and clears it, flushing
/// `out` too if `flush` (so that a reader sees the rows now, and an
/// interruption keeps them); false if the reader of standard output went
/// away (`| head`), which ends the stream without a failure.
pub fn write_streamed(out: &mut Destination, text: &mut String, flush: bool) -> Result<bool, Failure> {
    let mut written = out.write_all(text.as_bytes());
    if flush && written.is_ok() {
        written = out.flush();
    }
    text.clear();
    match written {
        Ok(()) => Ok(true),
        Err(e) if out.target().is_none() && reader_left(&e) => Ok(false),
        Err(e) => Err(out.failure(&e)),
    }
}

/// Writes `text` to standard output or the file `path`, whole, and puts it
/// in place with the command's other outputs, `others`.
pub fn write_text(path: Option<&Path>, text: &str, others: Vec<Ready>) -> Result<(), Failure> {
    let mut destination = Destination::open(path)?;
    match destination.write_all(text.as_bytes()) {
        Err(e) if reader_left(&e) => return commit_all(others),
        Err(e) => return Err(destination.failure(&e)),
        Ok(()) => {}
    }
    destination.commit_with(others)
}
