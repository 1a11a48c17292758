//! Running one computation over many states: in Rust, without the GIL, split
//! across cores when the batch is large, with one workspace per thread.

use std::cell::RefCell;

use rayon::prelude::*;
use scara_core::nalgebra::Matrix4;
use scara_core::{BatchWorkspace, Result as CoreResult, Workspace};
use scara_io::CAPACITY;

/// Per-thread scratch: the core's workspace and the buffers the bindings
/// convert through (frames for forward kinematics, a column-major Jacobian).
pub struct Scratch {
    /// The core's workspace.
    pub ws: Workspace<CAPACITY>,
    /// Poses of the link frames, column-major 4×4.
    pub frames: [Matrix4<f64>; CAPACITY],
    /// A 6 × dof matrix in column-major order.
    pub matrix: [f64; 6 * CAPACITY],
    /// The core's scratch for RNEA on four states at once.
    pub batch: BatchWorkspace<CAPACITY>,
}

thread_local! {
    // Boxed: a workspace for CAPACITY joints is tens of kilobytes, too much to
    // rebuild per call and more than a thread's stack should carry around.
    static SCRATCH: RefCell<Option<Box<Scratch>>> = const { RefCell::new(None) };
}

fn new_scratch() -> Box<Scratch> {
    Box::new(Scratch {
        ws: Workspace::new(),
        frames: [Matrix4::zeros(); CAPACITY],
        matrix: [0.0; 6 * CAPACITY],
        batch: BatchWorkspace::new(),
    })
}

/// Runs `f` with this thread's scratch (a fresh one if it is in use).
pub fn with_scratch<R>(f: impl FnOnce(&mut Scratch) -> R) -> R {
    SCRATCH.with(|cell| match cell.try_borrow_mut() {
        Ok(mut slot) => f(slot.get_or_insert_with(new_scratch)),
        Err(_) => f(&mut new_scratch()),
    })
}

/// Inputs of a computation: `K` arrays of joint vectors of length `dof`, each
/// one state (used for every state of the batch) or `n` states.
pub struct Inputs<'a, const K: usize> {
    /// The values of each input, in C order.
    pub values: [&'a [f64]; K],
    /// Whether each input is a batch (else one state for all).
    pub batched: [bool; K],
    /// Length of one state of each input.
    pub dof: usize,
}

impl<'a, const K: usize> Inputs<'a, K> {
    /// The `count` states from `first` of every input, as contiguous rows,
    /// if every input is a batch.
    pub fn rows(&self, first: usize, count: usize) -> Option<[&'a [f64]; K]> {
        if !self.batched.iter().all(|&b| b) {
            return None;
        }
        Some(self.values.map(|v| &v[first * self.dof..(first + count) * self.dof]))
    }

    pub fn state(&self, s: usize) -> [&'a [f64]; K] {
        let mut out = self.values;
        for (k, slot) in out.iter_mut().enumerate() {
            let start = if self.batched[k] { s * self.dof } else { 0 };
            *slot = &self.values[k][start..start + self.dof];
        }
        out
    }
}

/// Runs `chunk(scratch, first, out)` over consecutive chunks of the `n`
/// states, `out` holding `stride` values per state of the chunk that starts
/// at state `first`. Batches of at least `parallel_from` states are split
/// across the cores.
pub fn run_chunks<F>(n: usize, out: &mut [f64], stride: usize, parallel_from: usize, chunk: F) -> CoreResult<()>
where
    F: Fn(&mut Scratch, usize, &mut [f64]) -> CoreResult<()> + Sync,
{
    let in_scratch = |first: usize, out: &mut [f64]| with_scratch(|scratch| chunk(scratch, first, out));
    let threads = rayon::current_num_threads();
    if n < parallel_from.max(2) || threads < 2 || stride == 0 {
        return in_scratch(0, out);
    }
    // A few chunks per thread, so that a thread held up elsewhere does not hold up the batch.
    let states_per_chunk = n.div_ceil(4 * threads).max(parallel_from / 4).max(1);
    out.par_chunks_mut(states_per_chunk * stride)
        .enumerate()
        .try_for_each(|(c, out)| in_scratch(c * states_per_chunk, out))
}

#[cfg(test)]
mod tests {
    use super::*;
    use scara_core::{rnea_into, robots, Error, Friction};
    use scara_io::AnyRobot;

    /// One state at a time through `run_chunks`, as `Robot::compute` does.
    fn run<const K: usize, F>(
        inputs: &Inputs<'_, K>,
        n: usize,
        out: &mut [f64],
        stride: usize,
        parallel_from: usize,
        kernel: F,
    ) -> CoreResult<()>
    where
        F: Fn(&mut Scratch, [&[f64]; K], &mut [f64]) -> CoreResult<()> + Sync,
    {
        run_chunks(n, out, stride, parallel_from, |scratch, first, out| {
            for (k, state_out) in out.chunks_exact_mut(stride).enumerate() {
                kernel(scratch, inputs.state(first + k), state_out)?;
            }
            Ok(())
        })
    }

    fn states(n: usize, dof: usize) -> Vec<f64> {
        (0..n * dof).map(|k| ((k * 7919) % 1000) as f64 / 500.0 - 1.0).collect()
    }

    #[test]
    fn a_batch_split_across_threads_equals_one_state_at_a_time() {
        let robot: AnyRobot = robots::puma560();
        let (n, dof) = (5000, 6);
        let (q, qd, qdd) = (states(n, dof), states(n, dof), states(n, dof));
        let inputs = Inputs { values: [&q[..], &qd[..], &qdd[..]], batched: [true, true, true], dof };
        let mut out = vec![0.0; n * dof];
        run(&inputs, n, &mut out, dof, 64, |s, [q, qd, qdd], out| {
            rnea_into(&robot, &mut s.ws, q, qd, qdd, Friction::Included, out)
        })
        .unwrap();
        let mut ws = Workspace::new();
        let mut tau = [0.0; 6];
        for k in 0..n {
            let state = |v: &[f64]| v[k * dof..(k + 1) * dof].to_vec();
            rnea_into(&robot, &mut ws, &state(&q), &state(&qd), &state(&qdd), Friction::Included, &mut tau).unwrap();
            assert_eq!(tau[..], out[k * dof..(k + 1) * dof]);
        }
    }

    #[test]
    fn a_single_state_is_used_for_every_state_of_the_batch() {
        let robot: AnyRobot = robots::seed_scara();
        let q = states(10, 3);
        let zero = [0.0; 3];
        let inputs = Inputs { values: [&q[..], &zero[..], &zero[..]], batched: [true, false, false], dof: 3 };
        let mut out = vec![0.0; 30];
        run(&inputs, 10, &mut out, 3, 1, |s, [q, qd, qdd], out| {
            rnea_into(&robot, &mut s.ws, q, qd, qdd, Friction::Excluded, out)
        })
        .unwrap();
        assert!(out.chunks(3).all(|tau| (tau[2] + 0.5 * 9.81).abs() < 1e-12));
    }

    #[test]
    fn the_first_error_of_a_batch_is_returned() {
        let q = states(4000, 2);
        let inputs = Inputs { values: [&q[..]], batched: [true], dof: 2 };
        let mut out = vec![0.0; 8000];
        let result =
            run(&inputs, 4000, &mut out, 2, 16, |_, [q], _| if q[0] > 0.99 { Err(Error::NoJoints) } else { Ok(()) });
        assert_eq!(result, Err(Error::NoJoints));
    }
}
