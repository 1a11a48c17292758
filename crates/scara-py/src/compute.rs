//! One call of a `Robot` method: its state arguments read, the kernel run on
//! one state or on every state of a batch (in Rust, the GIL released, split
//! across cores when the batch is large), the result returned as a fresh
//! float64 array with the batch dimension first.

use std::panic::{catch_unwind, AssertUnwindSafe};

use numpy::ndarray::IxDyn;
use numpy::{PyArrayDyn, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyFloat;
use scara_core::Result as CoreResult;
use scara_io::{AnyRobot, LoadedRobot};

use crate::batch::{run_chunks, Inputs, Scratch};
use crate::errors::{core_error, error, internal_error, Kind};
use crate::states::{common_batch, state_arg, StateArg};

/// Batches at least this long are split across cores, by the cost of one
/// state: O(dof) methods (RNEA, kinematics) and O(dof²) or more (the
/// Lagrange terms, forward dynamics).
pub const PARALLEL_FROM_FAST: usize = 2048;
pub const PARALLEL_FROM_SLOW: usize = 64;

/// The state arguments of a call, read and checked against each other.
struct Call<'py, const K: usize> {
    args: Vec<StateArg<'py>>,
    /// `None` if every argument is one state, else the batch's length.
    batch: Option<usize>,
    dof: usize,
}

impl<'py, const K: usize> Call<'py, K> {
    /// Reads the arguments `args` (each of shape `(dof,)` or `(N, dof)`).
    fn new(py: Python<'py>, model: &LoadedRobot, args: [(&Bound<'py, PyAny>, &str); K]) -> PyResult<Self> {
        let dof = model.robot.dof();
        let parsed = args.iter().map(|(ob, name)| state_arg(ob, name, &[dof])).collect::<PyResult<Vec<_>>>()?;
        let named: Vec<(&StateArg<'_>, &str)> = parsed.iter().zip(args.iter().map(|(_, name)| *name)).collect();
        let batch = common_batch(py, &named, dof)?;
        Ok(Call { args: parsed, batch, dof })
    }

    /// The shape of a result of `per_state` values per state.
    fn shape(&self, per_state: &[usize]) -> Vec<usize> {
        self.batch.iter().copied().chain(per_state.iter().copied()).collect()
    }

    /// Runs `kernel` over the states into `out` (`stride` values a state);
    /// a batch runs without the GIL.
    fn run<F>(
        &self,
        py: Python<'_>,
        model: &LoadedRobot,
        out: &mut [f64],
        stride: usize,
        parallel_from: usize,
        kernel: F,
    ) -> PyResult<()>
    where
        F: Fn(&AnyRobot, &mut Scratch, &Inputs<'_, K>, usize, &mut [f64]) -> CoreResult<()> + Sync,
    {
        let inputs = Inputs {
            values: std::array::from_fn(|k| self.args[k].values()),
            batched: std::array::from_fn(|k| self.args[k].batch.is_some()),
            dof: self.dof,
        };
        let n = self.batch.unwrap_or(1);
        let robot = &model.robot;
        let mut all = || {
            catch_unwind(AssertUnwindSafe(|| {
                run_chunks(n, out, stride, parallel_from, |scratch, first, out| {
                    kernel(robot, scratch, &inputs, first, out)
                })
            }))
        };
        let outcome = if self.batch.is_some() { py.detach(all) } else { all() };
        match outcome {
            Ok(Ok(())) => Ok(()),
            Ok(Err(err)) => Err(core_error(py, &err, &model.joint_names)),
            Err(payload) => Err(internal_error(py, payload)),
        }
    }
}

/// The kernel of a chunk of states from a kernel of one state whose result
/// is `stride` values (one for a scalar).
fn each_state<const K: usize, F>(
    stride: usize,
    kernel: F,
) -> impl Fn(&AnyRobot, &mut Scratch, &Inputs<'_, K>, usize, &mut [f64]) -> CoreResult<()> + Sync
where
    F: Fn(&AnyRobot, &mut Scratch, [&[f64]; K], &mut [f64]) -> CoreResult<()> + Sync,
{
    move |robot, scratch, inputs, first, out| {
        for (k, state_out) in out.chunks_exact_mut(stride.max(1)).enumerate() {
            kernel(robot, scratch, inputs.state(first + k), state_out)?;
        }
        Ok(())
    }
}

/// Runs `kernel` on each state of the arguments `args`, with `per_state` the
/// shape of one state's result (empty for a scalar: a float for one state).
pub fn compute<'py, const K: usize, F>(
    py: Python<'py>,
    model: &LoadedRobot,
    args: [(&Bound<'py, PyAny>, &str); K],
    per_state: &[usize],
    parallel_from: usize,
    kernel: F,
) -> PyResult<Bound<'py, PyAny>>
where
    F: Fn(&AnyRobot, &mut Scratch, [&[f64]; K], &mut [f64]) -> CoreResult<()> + Sync,
{
    let stride = per_state.iter().product::<usize>();
    compute_chunks(py, model, args, per_state, parallel_from, each_state(stride, kernel))
}

/// [`compute`] for a result of one joint vector, shape (dof,), per state.
pub fn joint_vectors<'py, const K: usize, F>(
    py: Python<'py>,
    model: &LoadedRobot,
    args: [(&Bound<'py, PyAny>, &str); K],
    parallel_from: usize,
    kernel: F,
) -> PyResult<Bound<'py, PyAny>>
where
    F: Fn(&AnyRobot, &mut Scratch, [&[f64]; K], &mut [f64]) -> CoreResult<()> + Sync,
{
    compute(py, model, args, &[model.robot.dof()], parallel_from, kernel)
}

/// As [`compute`], with a kernel that computes a whole chunk of consecutive
/// states (from state `first`) into its part of the output.
pub fn compute_chunks<'py, const K: usize, F>(
    py: Python<'py>,
    model: &LoadedRobot,
    args: [(&Bound<'py, PyAny>, &str); K],
    per_state: &[usize],
    parallel_from: usize,
    kernel: F,
) -> PyResult<Bound<'py, PyAny>>
where
    F: Fn(&AnyRobot, &mut Scratch, &Inputs<'_, K>, usize, &mut [f64]) -> CoreResult<()> + Sync,
{
    let call = Call::new(py, model, args)?;
    let scalar = call.batch.is_none() && per_state.is_empty();
    let shape = if scalar { vec![1] } else { call.shape(per_state) };
    // The result is written in place into a fresh NumPy array.
    let array = PyArrayDyn::<f64>::zeros(py, IxDyn(&shape), false);
    // SAFETY: the array was made just above and no other reference to it
    // exists yet, so this is the only view of its (initialised) data.
    let out = unsafe { array.as_slice_mut() }
        .map_err(|e| error(py, Kind::Internal, format!("internal error in scara: {e}"), &[]))?;
    call.run(py, model, out, per_state.iter().product(), parallel_from, kernel)?;
    if scalar {
        let value = out.first().copied().unwrap_or(f64::NAN);
        return Ok(PyFloat::new(py, value).into_any());
    }
    Ok(array.into_any())
}

/// Runs `kernel` on each state, writing several results at once: one state's
/// output holds the parts one after the other, each of shape `parts[i]`; the
/// results come back as one array per part, the batch dimension first.
pub fn compute_parts<'py, const K: usize, const P: usize, F>(
    py: Python<'py>,
    model: &LoadedRobot,
    args: [(&Bound<'py, PyAny>, &str); K],
    parts: [&[usize]; P],
    parallel_from: usize,
    kernel: F,
) -> PyResult<[Bound<'py, PyAny>; P]>
where
    F: Fn(&AnyRobot, &mut Scratch, [&[f64]; K], &mut [f64]) -> CoreResult<()> + Sync,
{
    let call = Call::new(py, model, args)?;
    let sizes = parts.map(|shape| shape.iter().product::<usize>());
    let stride: usize = sizes.iter().sum();
    let n = call.batch.unwrap_or(1);
    let mut out = vec![0.0; n * stride];
    call.run(py, model, &mut out, stride, parallel_from, each_state(stride, kernel))?;
    let mut offset = 0;
    let mut results = Vec::with_capacity(P);
    for (shape, size) in parts.iter().zip(sizes) {
        let mut values = Vec::with_capacity(n * size);
        for state in out.chunks_exact(stride.max(1)) {
            values.extend_from_slice(&state[offset..offset + size]);
        }
        offset += size;
        let array = numpy::ndarray::ArrayD::from_shape_vec(IxDyn(&call.shape(shape)), values)
            .map_err(|e| error(py, Kind::Internal, format!("internal error in scara: {e}"), &[]))?;
        results.push(numpy::IntoPyArray::into_pyarray(array, py).into_any());
    }
    results.try_into().map_err(|_| error(py, Kind::Internal, "internal error in scara: parts".to_string(), &[]))
}
