//! Running one computation over many states: in Rust, without the GIL, split
//! across cores when the batch is large, with one workspace per thread.

use std::any::Any;
use std::cell::RefCell;
use std::sync::atomic::{AtomicPtr, AtomicUsize, Ordering};
use std::sync::{Mutex, PoisonError};
use std::time::{Duration, Instant};

use scara_core::nalgebra::Matrix4;
use scara_core::{BatchWorkspace, Workspace};

/// Per-thread scratch for robots of up to `N` joints: the core's workspace
/// and the buffers the bindings convert through (frames for forward
/// kinematics, a column-major Jacobian).
pub struct Scratch<const N: usize> {
    /// The core's workspace.
    pub ws: Workspace<N>,
    /// Poses of the link frames, column-major 4×4.
    pub frames: [Matrix4<f64>; N],
    /// A 6 × dof matrix in column-major order, a column a joint.
    pub matrix: [[f64; 6]; N],
    /// The core's scratch for RNEA on four states at once.
    pub batch: BatchWorkspace<N>,
    /// A dof × dof matrix the caller does not get back (M⁻¹ when only q̈ is asked for).
    pub square: Vec<f64>,
}

thread_local! {
    // One scratch of each capacity a thread has computed in. Boxed: a
    // workspace for the loader's capacity is tens of kilobytes, too much to
    // rebuild per call and more than a thread's stack should carry around.
    static SCRATCH: RefCell<Vec<Box<dyn Any>>> = const { RefCell::new(Vec::new()) };
}

fn new_scratch<const N: usize>() -> Box<Scratch<N>> {
    Box::new(Scratch {
        ws: Workspace::new(),
        frames: [Matrix4::zeros(); N],
        matrix: [[0.0; 6]; N],
        batch: BatchWorkspace::new(),
        square: Vec::new(),
    })
}

/// Runs `f` with this thread's scratch of capacity `N` (a fresh one if it is in use).
pub fn with_scratch<const N: usize, R>(f: impl FnOnce(&mut Scratch<N>) -> R) -> R {
    SCRATCH.with(|cell| match cell.try_borrow_mut() {
        Ok(mut kept) => {
            if !kept.iter().any(|s| (**s).is::<Scratch<N>>()) {
                kept.push(new_scratch::<N>());
            }
            match kept.iter_mut().find_map(|s| (**s).downcast_mut::<Scratch<N>>()) {
                Some(scratch) => f(scratch),
                None => f(&mut new_scratch()),
            }
        }
        Err(_) => f(&mut new_scratch()),
    })
}

/// Inputs of a computation: `K` arrays of joint vectors of length `dof`, each
/// one state (used for every state of the batch) or `n` states, of which
/// these are the rows from state `first` on.
pub struct Inputs<'a, const K: usize> {
    /// The values of each input, in C order.
    pub values: [&'a [f64]; K],
    /// Whether each input is a batch (else one state for all).
    pub batched: [bool; K],
    /// Length of one state of each input.
    pub dof: usize,
    /// The state of the batch that the first row of each batched input is.
    pub first: usize,
}

impl<'a, const K: usize> Inputs<'a, K> {
    /// The `count` states from `first` of every input, as contiguous rows,
    /// if every input is a batch.
    pub fn rows(&self, first: usize, count: usize) -> Option<[&'a [f64]; K]> {
        if !self.batched.iter().all(|&b| b) {
            return None;
        }
        let start = first - self.first;
        Some(self.values.map(|v| &v[start * self.dof..(start + count) * self.dof]))
    }

    /// The same inputs with the rows of the `count` states from `first` only.
    pub fn from(&self, first: usize, count: usize) -> Self {
        let start = first - self.first;
        let mut values = self.values;
        for (values, batched) in values.iter_mut().zip(self.batched) {
            if batched {
                *values = &values[start * self.dof..(start + count) * self.dof];
            }
        }
        Inputs { values, first, ..*self }
    }

    pub fn state(&self, s: usize) -> [&'a [f64]; K] {
        let mut out = self.values;
        for (k, slot) in out.iter_mut().enumerate() {
            let start = if self.batched[k] { (s - self.first) * self.dof } else { 0 };
            *slot = &self.values[k][start..start + self.dof];
        }
        out
    }
}

/// scara's thread pool and the process that made it: a child made by
/// `fork` has a copy of the pool's bookkeeping but none of its threads, so it
/// makes a pool of its own (the parent's is left alone: its threads are not
/// the child's to stop). Lock-free, so that a lock held at the fork cannot
/// deadlock the child.
struct Pool {
    pid: u32,
    pool: rayon::ThreadPool,
}

static POOL: AtomicPtr<Pool> = AtomicPtr::new(std::ptr::null_mut());

/// The most threads a batch runs on: a batch gains nothing from more
/// threads than cores, and making tens of thousands of them takes the
/// process minutes (and memory) before the first state is computed.
pub const MAX_THREADS: usize = 256;

/// The threads a batch runs on: `RAYON_NUM_THREADS` if set to a positive
/// number, else one a core; at most four a core and at most [`MAX_THREADS`].
/// With the number asked for, if it was more.
fn threads_wanted() -> (usize, Option<usize>) {
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let from_env = std::env::var("RAYON_NUM_THREADS").ok().and_then(|v| v.trim().parse::<usize>().ok());
    let wanted = from_env.filter(|&n| n > 0).unwrap_or(cores);
    let most = cores.saturating_mul(4).min(MAX_THREADS);
    if wanted > most {
        (most, Some(wanted))
    } else {
        (wanted, None)
    }
}

/// A `RuntimeWarning`, once a process, if `RAYON_NUM_THREADS` asks for more
/// threads than a batch runs on (see [`threads_wanted`]); the error of a
/// warning filter that makes it one.
pub fn warn_thread_cap(py: pyo3::Python<'_>) -> pyo3::PyResult<()> {
    static WARNED: AtomicUsize = AtomicUsize::new(0);
    let (threads, Some(asked)) = threads_wanted() else { return Ok(()) };
    if WARNED.swap(1, Ordering::Relaxed) != 0 {
        return Ok(());
    }
    let message = format!(
        "RAYON_NUM_THREADS is {asked}: scara's batches run on {threads} threads at most \
         (four a core, at most {MAX_THREADS})"
    );
    let category = py.get_type::<pyo3::exceptions::PyRuntimeWarning>();
    pyo3::PyErr::warn(py, category.as_any(), &std::ffi::CString::new(message).unwrap_or_default(), 1)
}

/// This process's thread pool, made on first use, of one thread fewer than
/// [`threads_wanted`]; `None` if one thread is wanted or the pool cannot be
/// made (a batch then runs on the calling thread alone).
fn pool() -> Option<&'static rayon::ThreadPool> {
    let pid = std::process::id();
    let current = POOL.load(Ordering::Acquire);
    // SAFETY: a pool stored in POOL is leaked (never freed), so the pointer stays valid.
    if let Some(made) = unsafe { current.as_ref() }.filter(|p| p.pid == pid) {
        return Some(&made.pool);
    }
    // The calling thread works beside the pool's: one fewer than the threads wanted.
    let helpers = threads_wanted().0.checked_sub(1).filter(|&h| h > 0)?;
    let pool =
        rayon::ThreadPoolBuilder::new().num_threads(helpers).thread_name(|i| format!("scara-{i}")).build().ok()?;
    let fresh = Box::into_raw(Box::new(Pool { pid, pool }));
    match POOL.compare_exchange(current, fresh, Ordering::AcqRel, Ordering::Acquire) {
        // SAFETY: `fresh` was just leaked into POOL.
        Ok(_) => Some(unsafe { &(*fresh).pool }),
        Err(other) => {
            // Another thread of this process made one first: use that one.
            // SAFETY: `fresh` never left this function; `other` is leaked in POOL.
            drop(unsafe { Box::from_raw(fresh) });
            unsafe { other.as_ref() }.filter(|p| p.pid == pid).map(|p| &p.pool)
        }
    }
}

/// How long a block of a batch should take, so that the caller's
/// `between` runs (and Ctrl-C is seen) several times a second.
const BLOCK_TIME: Duration = Duration::from_millis(20);

/// Runs `run(c, chunk)` on each chunk c of `chunk_len` values of `out`, on
/// the calling thread and on `helpers` of the pool's threads, each taking the
/// next chunk not yet taken: the caller starts at once, however long the
/// pool's threads take to wake. The first error seen stops the others.
fn share<E, F>(pool: &rayon::ThreadPool, helpers: usize, out: &mut [f64], chunk_len: usize, run: F) -> Result<(), E>
where
    E: Send,
    F: Fn(usize, &mut [f64]) -> Result<(), E> + Sync,
{
    let chunks: Vec<Mutex<Option<&mut [f64]>>> = out.chunks_mut(chunk_len).map(|c| Mutex::new(Some(c))).collect();
    let next = AtomicUsize::new(0);
    let failed = Mutex::new(None);
    let work = || loop {
        let c = next.fetch_add(1, Ordering::Relaxed);
        let Some(slot) = chunks.get(c) else { return };
        let Some(chunk) = slot.lock().unwrap_or_else(PoisonError::into_inner).take() else { return };
        if let Err(err) = run(c, chunk) {
            failed.lock().unwrap_or_else(PoisonError::into_inner).get_or_insert(err);
            next.store(chunks.len(), Ordering::Relaxed);
            return;
        }
    };
    pool.in_place_scope(|scope| {
        for _ in 0..helpers {
            scope.spawn(|_| work());
        }
        work();
    });
    match failed.into_inner().unwrap_or_else(PoisonError::into_inner) {
        Some(err) => Err(err),
        None => Ok(()),
    }
}

/// Runs `chunk(scratch, first, out)` over consecutive chunks of the `n`
/// states, `out` holding `stride` values per state of the chunk that starts
/// at state `first`. Batches of at least `parallel_from` states are split
/// across the cores. The states go in blocks of a few milliseconds' work,
/// with `between()` called after each block: its error stops the batch.
pub fn run_chunks<const N: usize, E, F>(
    n: usize,
    out: &mut [f64],
    stride: usize,
    parallel_from: usize,
    mut between: impl FnMut() -> Result<(), E>,
    chunk: F,
) -> Result<(), E>
where
    E: Send,
    F: Fn(&mut Scratch<N>, usize, &mut [f64]) -> Result<(), E> + Sync,
{
    let in_scratch = |first: usize, out: &mut [f64]| with_scratch(|scratch| chunk(scratch, first, out));
    if stride == 0 || n == 0 {
        return in_scratch(0, out);
    }
    let pool = if n >= parallel_from.max(2) { pool() } else { None };
    // The pool's threads and the caller.
    let threads = pool.map_or(1, |p| p.current_num_threads() + 1);
    // The first block is one state a thread, whatever a state costs (a
    // 64-joint Euler-Lagrange state takes milliseconds, an RNEA state a
    // microsecond); later ones are sized by how long the last one took.
    let mut block = threads.clamp(1, n);
    let mut first = 0;
    while first < n {
        let count = block.min(n - first);
        let started = Instant::now();
        let out = &mut out[first * stride..(first + count) * stride];
        match pool {
            Some(pool) => {
                // Four chunks per thread, so that a thread held up elsewhere does
                // not hold up the block.
                let per_chunk = count.div_ceil(4 * threads).max(parallel_from / 4).max(1);
                share(pool, threads - 1, out, per_chunk * stride, |c, out| in_scratch(first + c * per_chunk, out))?
            }
            None => in_scratch(first, out)?,
        }
        first += count;
        if first < n {
            between()?;
        }
        let took = started.elapsed().as_secs_f64().max(1e-6);
        let scale = (BLOCK_TIME.as_secs_f64() / took).clamp(0.25, 8.0);
        block = ((count as f64 * scale) as usize).max(1);
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use scara_core::{rnea_into, robots, Error, Friction, Result as CoreResult, State};
    use scara_io::AnyRobot;

    /// One state at a time through `run_chunks`, as `Robot::compute` does.
    fn run<const N: usize, const K: usize, F>(
        inputs: &Inputs<'_, K>,
        n: usize,
        out: &mut [f64],
        stride: usize,
        parallel_from: usize,
        kernel: F,
    ) -> CoreResult<()>
    where
        F: Fn(&mut Scratch<N>, [&[f64]; K], &mut [f64]) -> CoreResult<()> + Sync,
    {
        run_chunks(
            n,
            out,
            stride,
            parallel_from,
            || Ok(()),
            |scratch, first, out| {
                for (k, state_out) in out.chunks_exact_mut(stride).enumerate() {
                    kernel(scratch, inputs.state(first + k), state_out)?;
                }
                Ok(())
            },
        )
    }

    fn states(n: usize, dof: usize) -> Vec<f64> {
        (0..n * dof).map(|k| ((k * 7919) % 1000) as f64 / 500.0 - 1.0).collect()
    }

    #[test]
    fn a_batch_split_across_threads_equals_one_state_at_a_time() {
        let robot: AnyRobot = robots::puma560();
        let (n, dof) = (5000, 6);
        let (q, qd, qdd) = (states(n, dof), states(n, dof), states(n, dof));
        let inputs = Inputs { values: [&q[..], &qd[..], &qdd[..]], batched: [true, true, true], dof, first: 0 };
        let mut out = vec![0.0; n * dof];
        run(&inputs, n, &mut out, dof, 64, |s, [q, qd, qdd], out| {
            rnea_into(&robot, &mut s.ws, &State::new(q, qd), qdd, Friction::Included, out)
        })
        .unwrap();
        let mut ws = Workspace::new();
        let mut tau = [0.0; 6];
        for k in 0..n {
            let state = |v: &[f64]| v[k * dof..(k + 1) * dof].to_vec();
            rnea_into(
                &robot,
                &mut ws,
                &State::new(&state(&q), &state(&qd)),
                &state(&qdd),
                Friction::Included,
                &mut tau,
            )
            .unwrap();
            assert_eq!(tau[..], out[k * dof..(k + 1) * dof]);
        }
    }

    #[test]
    fn a_single_state_is_used_for_every_state_of_the_batch() {
        let robot: AnyRobot = robots::seed_scara();
        let q = states(10, 3);
        let zero = [0.0; 3];
        let inputs = Inputs { values: [&q[..], &zero[..], &zero[..]], batched: [true, false, false], dof: 3, first: 0 };
        let mut out = vec![0.0; 30];
        run(&inputs, 10, &mut out, 3, 1, |s, [q, qd, qdd], out| {
            rnea_into(&robot, &mut s.ws, &State::new(q, qd), qdd, Friction::Excluded, out)
        })
        .unwrap();
        assert!(out.chunks(3).all(|tau| (tau[2] + 0.5 * 9.81).abs() < 1e-12));
    }

    #[test]
    fn the_first_error_of_a_batch_is_returned() {
        let q = states(4000, 2);
        let inputs = Inputs { values: [&q[..]], batched: [true], dof: 2, first: 0 };
        let mut out = vec![0.0; 8000];
        let result = run::<{ scara_run::SMALL_CAPACITY }, 1, _>(&inputs, 4000, &mut out, 2, 16, |_, [q], _| {
            if q[0] > 0.99 {
                Err(Error::NoJoints)
            } else {
                Ok(())
            }
        });
        assert_eq!(result, Err(Error::NoJoints));
    }
}
