//! What a call may ask of the machine: the memory of its results, checked
//! before they are allocated (an allocation that fails would abort the
//! interpreter), and how often a long call looks for Ctrl-C.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Mutex, OnceLock, PoisonError};
use std::thread::ThreadId;
use std::time::{Duration, Instant};

use pyo3::prelude::*;

use crate::errors::memory_error;

/// A long call looks for signals (Ctrl-C) at least this often.
pub const SIGNAL_INTERVAL: Duration = Duration::from_millis(50);

/// A copy of values looks for signals every this many values (a few ms).
pub const SIGNAL_VALUES: usize = 1 << 20;

/// The machine's physical memory, bytes (as the OS reports it to Python's
/// `os.sysconf`), or `isize::MAX` where it cannot say.
fn physical_memory(py: Python<'_>) -> usize {
    static MEMORY: OnceLock<usize> = OnceLock::new();
    *MEMORY.get_or_init(|| {
        let query = || -> PyResult<usize> {
            let os = py.import("os")?;
            let pages: usize = os.call_method1("sysconf", ("SC_PHYS_PAGES",))?.extract()?;
            let size: usize = os.call_method1("sysconf", ("SC_PAGE_SIZE",))?.extract()?;
            Ok(pages.saturating_mul(size))
        };
        query().ok().filter(|&bytes| bytes > 0).unwrap_or(isize::MAX as usize)
    })
}

/// The number of float64 values of `counts` multiplied, or a `MemoryError`
/// naming `what()` when they could not fit in this machine's memory.
pub fn values(py: Python<'_>, what: impl Fn() -> String, counts: &[usize]) -> PyResult<usize> {
    let count = counts.iter().try_fold(1usize, |acc, &n| acc.checked_mul(n));
    match count {
        Some(n) if n.checked_mul(8).is_some_and(|bytes| bytes <= physical_memory(py)) => Ok(n),
        _ => Err(memory_error(&what(), counts.iter().fold(1usize, |acc, &n| acc.saturating_mul(n)))),
    }
}

/// An empty vector with room for `count` values, or a `MemoryError`.
pub fn vec_with_capacity(py: Python<'_>, what: impl Fn() -> String, count: usize) -> PyResult<Vec<f64>> {
    values(py, &what, &[count])?;
    let mut out = Vec::new();
    out.try_reserve_exact(count).map_err(|_| memory_error(&what(), count))?;
    Ok(out)
}

/// A clock for a long computation without the GIL: says when it is time to
/// look for signals again.
pub struct SignalClock {
    last: Instant,
}

impl SignalClock {
    pub fn new() -> Self {
        SignalClock { last: Instant::now() }
    }

    /// Looks for signals (taking the GIL for a moment) if the last look was
    /// [`SIGNAL_INTERVAL`] ago: the exception of a signal's handler (the
    /// `KeyboardInterrupt` of Ctrl-C), if one raised.
    pub fn check(&mut self) -> PyResult<()> {
        if self.last.elapsed() < SIGNAL_INTERVAL {
            return Ok(());
        }
        self.last = Instant::now();
        check_signals()
    }
}

/// A watch for signals over a computation without the GIL, asked as often
/// as the computation likes (on any of its threads): it looks, on the thread
/// that made it (where Python runs signal handlers), at most every
/// [`SIGNAL_INTERVAL`], and keeps the exception of a handler that raised.
pub struct Watch {
    clock: Mutex<SignalClock>,
    owner: ThreadId,
    raised: AtomicBool,
    interrupted: Mutex<Option<PyErr>>,
}

impl Watch {
    pub fn new() -> Self {
        Watch {
            clock: Mutex::new(SignalClock::new()),
            owner: std::thread::current().id(),
            raised: AtomicBool::new(false),
            interrupted: Mutex::new(None),
        }
    }

    /// Whether a signal's handler has raised (Ctrl-C): the computation should stop.
    pub fn interrupted(&self) -> bool {
        if self.raised.load(Ordering::Relaxed) {
            return true;
        }
        if std::thread::current().id() != self.owner {
            return false;
        }
        match self.clock.lock().unwrap_or_else(PoisonError::into_inner).check() {
            Ok(()) => false,
            Err(err) => {
                *self.interrupted.lock().unwrap_or_else(PoisonError::into_inner) = Some(err);
                self.raised.store(true, Ordering::Relaxed);
                true
            }
        }
    }

    /// The exception of the handler that raised, if one did.
    pub fn into_error(self) -> Option<PyErr> {
        self.interrupted.into_inner().unwrap_or_else(PoisonError::into_inner)
    }
}

/// Looks for signals now, taking the GIL for a moment.
pub fn check_signals() -> PyResult<()> {
    Python::attach(|py| py.check_signals())
}
