//! One call of a `Robot` method: its state arguments read and checked
//! finite, the kernel run on one state or on every state of a batch (in
//! Rust, the GIL released, split across cores when the batch is large, a
//! panic caught, Ctrl-C seen between blocks of states), the result checked
//! finite and returned as a fresh float64 array with the batch dimension
//! first (or written into the caller's `out`). This is the one place where a
//! method's numbers are checked.
//!
//! One state given as plain float64 arrays, the common call in a loop, takes
//! a short way ([`one_plain_state`]): no conversion, no borrow of the arrays,
//! no thread pool; whatever it does not handle goes the general way, which
//! raises the errors.

use std::ops::Range;
use std::panic::{catch_unwind, AssertUnwindSafe};

use numpy::ndarray::{s, ArrayView2, Axis, IxDyn};
use numpy::{PyArrayDyn, PyArrayMethods, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyFloat, PyTuple};
use scara_core::{Error as CoreError, Quantity, Robot};
use scara_io::LoadedRobot;

use crate::batch::{run_chunks, warn_thread_cap, with_scratch, Inputs, Scratch};
use crate::errors::{core_error, error, internal_error, non_finite_sentence, numerical_error, shape_text, Kind};
use crate::limits::{self, SignalClock};
use crate::out::OutArg;
use crate::states::{batch_arg, common_batch, plain_state, StateArg, PLAIN_DOF};

type CoreResult<T> = Result<T, CoreError>;

/// What a method returns per state, to name the joint and the quantity of a
/// value that is not finite.
#[derive(Clone, Copy, Debug)]
pub struct Output {
    /// The core's quantity, if the core names it (its sentence is then the CLI's).
    pub quantity: Option<Quantity>,
    /// Its name in messages, e.g. "mass matrix".
    pub label: &'static str,
    pub layout: Layout,
}

/// How the values of one state's result map to joints.
#[derive(Clone, Copy, Debug)]
pub enum Layout {
    /// Value i is joint i's.
    Vector,
    /// `per_joint` values a joint, joint after joint (rows of D, link poses).
    Blocks(usize),
    /// Columns of a matrix of `dof` columns, joint j's in column j (Jacobian).
    Columns(usize),
    /// Of no one joint (an energy, the tool pose).
    Whole,
}

impl Output {
    pub const TORQUE: Output = Output { quantity: Some(Quantity::Torque), label: "tau", layout: Layout::Vector };
    pub const ACCELERATION: Output =
        Output { quantity: Some(Quantity::Acceleration), label: "qdd", layout: Layout::Vector };

    /// A result of one value a joint, named as the core names `quantity`.
    pub const fn per_joint(quantity: Quantity) -> Output {
        Output { quantity: Some(quantity), label: quantity.name(), layout: Layout::Vector }
    }

    /// A result of `per_joint` values a joint, named as the core names `quantity`.
    pub const fn blocks(quantity: Quantity, per_joint: usize) -> Output {
        Output { quantity: Some(quantity), label: quantity.name(), layout: Layout::Blocks(per_joint) }
    }

    /// A result of no one joint, named as the core names `quantity`.
    pub const fn of_robot(quantity: Quantity) -> Output {
        Output { quantity: Some(quantity), label: quantity.name(), layout: Layout::Whole }
    }

    /// A 6 × dof Jacobian (or its time derivative), joint j's in column j.
    pub const fn jacobian(dof: usize) -> Output {
        Output { quantity: Some(Quantity::Jacobian), label: Quantity::Jacobian.name(), layout: Layout::Columns(dof) }
    }

    /// A result the core has no quantity for (an energy), named `label`.
    pub const fn whole(label: &'static str) -> Output {
        Output { quantity: None, label, layout: Layout::Whole }
    }

    /// The joint of value `index` of one state's result.
    fn joint(&self, index: usize) -> Option<usize> {
        match self.layout {
            Layout::Vector => Some(index),
            Layout::Blocks(n) => Some(index / n.max(1)),
            Layout::Columns(n) => Some(index % n.max(1)),
            Layout::Whole => None,
        }
    }
}

/// Why a batch stopped.
enum Stop {
    Core(CoreError),
    /// Value `index` of state `state`'s result is not finite.
    NonFinite {
        state: usize,
        index: usize,
    },
    /// A signal's handler raised (Ctrl-C).
    Signal(PyErr),
    /// A value of a batched argument is not finite.
    Argument,
}

impl From<CoreError> for Stop {
    fn from(err: CoreError) -> Self {
        Stop::Core(err)
    }
}

/// The index of the first value that is NaN or infinite. The values are
/// checked in blocks without a branch per value (so in SIMD lanes): a batch's
/// arguments and results are checked at memory speed.
fn first_not_finite(values: &[f64]) -> Option<usize> {
    let block = values.chunks(64).position(|block| !block.iter().fold(true, |finite, v| finite & v.is_finite()))?;
    let start = block * 64;
    values[start..].iter().position(|v| !v.is_finite()).map(|at| start + at)
}

/// The core's quantity of state argument `name`.
fn argument_quantity(name: &str) -> Option<Quantity> {
    match name {
        "q" => Some(Quantity::Position),
        "qd" => Some(Quantity::Velocity),
        "qdd" => Some(Quantity::Acceleration),
        "tau" => Some(Quantity::Torque),
        _ => None,
    }
}

/// A `NumericalError` if a value of argument `name` (rows of `dof` values)
/// is NaN or infinite, naming the joint and where it is.
pub fn check_finite_argument(
    py: Python<'_>,
    values: &[f64],
    name: &str,
    dof: usize,
    batched: bool,
    joint_names: &[String],
) -> PyResult<()> {
    match first_not_finite(values) {
        Some(at) => Err(not_finite_argument(py, at, values[at], name, dof, batched, joint_names)),
        None => Ok(()),
    }
}

/// The `NumericalError` of value `at` (rows of `dof` values) of argument
/// `name`, `value`, which is NaN or infinite.
fn not_finite_argument(
    py: Python<'_>,
    at: usize,
    value: f64,
    name: &str,
    dof: usize,
    batched: bool,
    joint_names: &[String],
) -> PyErr {
    let (state, joint) = (at / dof.max(1), at % dof.max(1));
    let sentence = non_finite_sentence(Some(joint), argument_quantity(name), name, joint_names);
    let place = if batched { format!("{name}[{state}, {joint}]") } else { format!("{name}[{joint}]") };
    let message = format!("{sentence} ({place} is {value}): every argument must be finite");
    numerical_error(py, Some(joint), name, joint_names, message)
}

/// The `NumericalError` of a result that is not finite although the
/// arguments were: value `index` of state `state` of a result of `parts`
/// (one after the other in a state's output).
fn result_error(
    py: Python<'_>,
    parts: &[(Output, usize)],
    state: usize,
    index: usize,
    batched: bool,
    joint_names: &[String],
) -> PyErr {
    let mut offset = 0;
    let mut found = (Output::whole("result"), index);
    for (output, size) in parts {
        if index < offset + size {
            found = (*output, index - offset);
            break;
        }
        offset += size;
    }
    let (output, index) = found;
    let joint = output.joint(index);
    let sentence = non_finite_sentence(joint, output.quantity, output.label, joint_names);
    let place = if batched { format!(" in state {state} of the batch") } else { String::new() };
    let message = format!(
        "{sentence}{place}: the arguments are finite, so the result overflowed float64 \
         (a state or a robot parameter is too large)"
    );
    numerical_error(py, joint, output.label, joint_names, message)
}

/// Batches at least this long are split across cores, by the cost of one
/// state: O(dof) methods (RNEA, kinematics) and O(dof²) or more (the
/// Lagrange terms, forward dynamics).
pub const PARALLEL_FROM_FAST: usize = 2048;
pub const PARALLEL_FROM_SLOW: usize = 64;

/// The state arguments of a call, read and checked against each other.
struct Call<'py, const K: usize> {
    args: Vec<StateArg<'py>>,
    /// The arguments' names, for messages.
    names: Vec<String>,
    /// `None` if every argument is one state, else the batch's length.
    batch: Option<usize>,
    dof: usize,
}

impl<'py, const K: usize> Call<'py, K> {
    /// Reads the arguments `args` (each of shape `(dof,)` or `(N, dof)`),
    /// through a copy where one overlaps `out`'s memory `out_bounds`.
    fn new(
        py: Python<'py>,
        model: &LoadedRobot,
        args: [(&Bound<'py, PyAny>, &str); K],
        out_bounds: Option<&Range<usize>>,
    ) -> PyResult<Self> {
        let dof = model.robot.dof();
        let parsed = args
            .iter()
            .map(|(ob, name)| batch_arg(ob, name, dof)?.apart_from(py, name, out_bounds))
            .collect::<PyResult<Vec<_>>>()?;
        let named: Vec<(&StateArg<'_>, &str)> = parsed.iter().zip(args.iter().map(|(_, name)| *name)).collect();
        let batch = common_batch(py, &named, dof)?;
        // A batch's values are checked chunk by chunk as they are computed,
        // on every core and while in cache (see `run`).
        let names = args.iter().map(|(_, name)| name.to_string()).collect();
        let call = Call { args: parsed, names, batch, dof };
        call.check_finite(py, model, |arg| arg.batch.is_none())?;
        Ok(call)
    }

    /// A `NumericalError` naming the first value that is not finite of the
    /// first argument `which` picks that has one.
    fn check_finite(&self, py: Python<'_>, model: &LoadedRobot, which: impl Fn(&StateArg<'_>) -> bool) -> PyResult<()> {
        let names = self.names.iter();
        for (arg, name) in self.args.iter().zip(names).filter(|(arg, _)| which(arg)) {
            // A batch read through its strides is searched in place, row after row.
            let found = match arg.strided() {
                Some(rows) => rows.iter().enumerate().find(|(_, v)| !v.is_finite()).map(|(at, &v)| (at, v)),
                None => first_not_finite(arg.values()).map(|at| (at, arg.values()[at])),
            };
            if let Some((at, value)) = found {
                let batched = arg.batch.is_some();
                return Err(not_finite_argument(py, at, value, name, self.dof, batched, &model.joint_names));
            }
        }
        Ok(())
    }

    /// The shape of a result of `per_state` values per state.
    fn shape(&self, per_state: &[usize]) -> Vec<usize> {
        self.batch.iter().copied().chain(per_state.iter().copied()).collect()
    }

    /// Runs `kernel` over the states into `out` (`stride` values a state,
    /// the `parts` one after the other) and checks every value finite; a
    /// batch runs without the GIL.
    #[allow(clippy::too_many_arguments)]
    fn run<const N: usize, F>(
        &self,
        py: Python<'_>,
        model: &LoadedRobot,
        robot: &Robot<N>,
        out: &mut [f64],
        parts: &[(Output, usize)],
        parallel_from: usize,
        kernel: F,
    ) -> PyResult<()>
    where
        F: Fn(&Robot<N>, &mut Scratch<N>, &Inputs<'_, K>, usize, &mut [f64]) -> CoreResult<()> + Sync,
    {
        let stride: usize = parts.iter().map(|(_, size)| size).sum();
        let strided: [_; K] = std::array::from_fn(|k| self.args[k].strided());
        let batched = std::array::from_fn(|k| self.args[k].batch.is_some());
        // The inputs read in place: a batch read through its strides stands
        // in as if it were one state (it is never read from here).
        let inputs = Inputs {
            values: std::array::from_fn(|k| self.args[k].values()),
            batched: std::array::from_fn(|k| batched[k] && strided[k].is_none()),
            dof: self.dof,
            first: 0,
        };
        let (n, dof) = (self.batch.unwrap_or(1), self.dof);
        // States `first..` into `out`, their inputs' rows in `inputs`.
        let piece = |scratch: &mut Scratch<N>, inputs: &Inputs<'_, K>, first: usize, out: &mut [f64]| {
            let batched = inputs.values.iter().zip(inputs.batched).filter(|(_, batched)| *batched);
            if batched.into_iter().any(|(values, _)| first_not_finite(values).is_some()) {
                return Err(Stop::Argument);
            }
            kernel(robot, scratch, inputs, first, out)?;
            match first_not_finite(out) {
                Some(at) => Err(Stop::NonFinite { state: first + at / stride.max(1), index: at % stride.max(1) }),
                None => Ok(()),
            }
        };
        let mut all = || {
            let mut clock = SignalClock::new();
            catch_unwind(AssertUnwindSafe(|| {
                let between = || clock.check().map_err(Stop::Signal);
                run_chunks(n, out, stride, parallel_from, between, |scratch, first, out| {
                    let count = out.len() / stride.max(1);
                    if strided.iter().all(Option::is_none) {
                        return piece(scratch, &inputs.from(first, count), first, out);
                    }
                    // Rows read through strides are gathered a few states at a
                    // time, into a buffer that stays in cache.
                    let mut gathered = vec![0.0; K * STRIDED_PIECE * dof];
                    for (p, out) in out.chunks_mut(STRIDED_PIECE * stride.max(1)).enumerate() {
                        let (start, len) = (first + p * STRIDED_PIECE, out.len() / stride.max(1));
                        let mut buffers = gathered.chunks_exact_mut(STRIDED_PIECE * dof.max(1));
                        for (rows, buffer) in strided.iter().zip(buffers.by_ref()) {
                            if let Some(rows) = rows {
                                gather(rows, start, len, &mut buffer[..len * dof]);
                            }
                        }
                        let local = inputs.from(start, len);
                        let mut buffers = gathered.chunks_exact(STRIDED_PIECE * dof.max(1));
                        let values = std::array::from_fn(|k| match (&strided[k], buffers.next()) {
                            (Some(_), Some(buffer)) => &buffer[..len * dof],
                            _ => local.values[k],
                        });
                        piece(scratch, &Inputs { values, batched, ..local }, start, out)?;
                    }
                    Ok(())
                })
            }))
        };
        if stride == 0 {
            // No chunk holds a state to check.
            self.check_finite(py, model, |_| true)?;
        }
        if self.batch.is_some_and(|n| n >= parallel_from) {
            warn_thread_cap(py)?;
        }
        let outcome = if self.batch.is_some() { py.detach(all) } else { all() };
        if matches!(outcome, Ok(Err(ref stop)) if !matches!(stop, Stop::Signal(_))) {
            // A batched argument that is not finite is reported first, as if
            // it had been checked before anything ran (not after Ctrl-C,
            // which is answered at once).
            self.check_finite(py, model, |_| true)?;
        }
        match outcome {
            Ok(Ok(())) => Ok(()),
            Ok(Err(Stop::Core(err))) => Err(core_error(py, &err, &model.joint_names)),
            Ok(Err(Stop::NonFinite { state, index })) => {
                Err(result_error(py, parts, state, index, self.batch.is_some(), &model.joint_names))
            }
            Ok(Err(Stop::Signal(err))) => Err(err),
            Ok(Err(Stop::Argument)) => {
                Err(error(py, Kind::Internal, "internal error in scara: an argument was not finite".to_string(), &[]))
            }
            Err(payload) => Err(internal_error(py, payload)),
        }
    }
}

/// States gathered at a time from rows read through their strides: the
/// buffer of a piece stays in a core's cache (18 KB for three arguments
/// of 6 joints).
const STRIDED_PIECE: usize = 128;

/// Rows `start..start + len` of `rows` into `into`, in C order: along the
/// smaller of the two strides, so that the reads go through memory in order
/// (a Fortran-ordered batch column by column), a contiguous row or column
/// copied as a slice.
fn gather(rows: &ArrayView2<'_, f64>, start: usize, len: usize, into: &mut [f64]) {
    let dof = rows.ncols();
    let piece = rows.slice(s![start..start + len, ..]);
    let [along_rows, along_columns] = [0, 1].map(|axis| piece.stride_of(Axis(axis)).unsigned_abs());
    if along_rows < along_columns {
        for (j, column) in piece.columns().into_iter().enumerate() {
            let into = into[j..].iter_mut().step_by(dof.max(1));
            match column.as_slice() {
                Some(column) => into.zip(column).for_each(|(into, &value)| *into = value),
                None => into.zip(column).for_each(|(into, &value)| *into = value),
            }
        }
    } else {
        for (row, into) in piece.rows().into_iter().zip(into.chunks_exact_mut(dof.max(1))) {
            match row.as_slice() {
                Some(row) => into.copy_from_slice(row),
                None => into.iter_mut().zip(row).for_each(|(into, &value)| *into = value),
            }
        }
    }
}

/// The kernel of a chunk of states from a kernel of one state whose result
/// is `stride` values (one for a scalar).
fn each_state<const N: usize, const K: usize, F>(
    stride: usize,
    kernel: F,
) -> impl Fn(&Robot<N>, &mut Scratch<N>, &Inputs<'_, K>, usize, &mut [f64]) -> CoreResult<()> + Sync
where
    F: Fn(&Robot<N>, &mut Scratch<N>, [&[f64]; K], &mut [f64]) -> CoreResult<()> + Sync,
{
    move |robot, scratch, inputs, first, out| {
        for (k, state_out) in out.chunks_exact_mut(stride.max(1)).enumerate() {
            match kernel(robot, scratch, inputs.state(first + k), state_out) {
                // The arguments were checked finite before any kernel ran, so a
                // value the core finds not finite is the result's (forward
                // dynamics' q̈): marked there, for the result check that names
                // the state and says it overflowed.
                Err(CoreError::NonFinite { joint, .. }) => match joint.and_then(|j| state_out.get_mut(j)) {
                    Some(value) => *value = f64::NAN,
                    None => state_out.fill(f64::NAN),
                },
                other => other?,
            }
        }
        Ok(())
    }
}

/// Runs `kernel` on each state of the arguments `args`, with `per_state` the
/// shape of one state's result (empty for a scalar: a float for one state),
/// which `output` describes; written into `out` if given (see [`OutArg`]).
#[allow(clippy::too_many_arguments)]
pub fn compute<'py, const N: usize, const K: usize, F>(
    py: Python<'py>,
    model: &LoadedRobot,
    robot: &Robot<N>,
    args: [(&Bound<'py, PyAny>, &str); K],
    per_state: &[usize],
    output: Output,
    parallel_from: usize,
    out: Option<&Bound<'py, PyAny>>,
    kernel: F,
) -> PyResult<Bound<'py, PyAny>>
where
    F: Fn(&Robot<N>, &mut Scratch<N>, [&[f64]; K], &mut [f64]) -> CoreResult<()> + Sync,
{
    let stride = per_state.iter().product::<usize>();
    compute_chunks(py, model, robot, args, per_state, output, parallel_from, out, each_state(stride, kernel))
}

/// [`compute`] for a result of one joint vector, shape (dof,), per state.
#[allow(clippy::too_many_arguments)]
pub fn joint_vectors<'py, const N: usize, const K: usize, F>(
    py: Python<'py>,
    model: &LoadedRobot,
    robot: &Robot<N>,
    args: [(&Bound<'py, PyAny>, &str); K],
    output: Output,
    parallel_from: usize,
    out: Option<&Bound<'py, PyAny>>,
    kernel: F,
) -> PyResult<Bound<'py, PyAny>>
where
    F: Fn(&Robot<N>, &mut Scratch<N>, [&[f64]; K], &mut [f64]) -> CoreResult<()> + Sync,
{
    compute(py, model, robot, args, &[model.robot.dof()], output, parallel_from, out, kernel)
}

/// As [`compute`], with a kernel that computes a whole chunk of consecutive
/// states (from state `first`) into its part of the output.
#[allow(clippy::too_many_arguments)]
pub fn compute_chunks<'py, const N: usize, const K: usize, F>(
    py: Python<'py>,
    model: &LoadedRobot,
    robot: &Robot<N>,
    args: [(&Bound<'py, PyAny>, &str); K],
    per_state: &[usize],
    output: Output,
    parallel_from: usize,
    out: Option<&Bound<'py, PyAny>>,
    kernel: F,
) -> PyResult<Bound<'py, PyAny>>
where
    F: Fn(&Robot<N>, &mut Scratch<N>, &Inputs<'_, K>, usize, &mut [f64]) -> CoreResult<()> + Sync,
{
    // Borrowed for writing before any argument is read: see `out`.
    let mut out = OutArg::new(out, per_state)?;
    if let Some(result) = one_plain_state(py, model, robot, &args, per_state, out.as_mut(), &kernel)? {
        return Ok(result);
    }
    check_result_size(py, &args, per_state)?;
    let call = Call::new(py, model, args, out.as_ref().and_then(OutArg::bounds).as_ref())?;
    let mut result = Destination::new(py, call.batch, per_state, out.as_mut())?;
    call.run(py, model, robot, result.values(py)?, &[(output, per_state.iter().product())], parallel_from, kernel)?;
    Ok(result.finish(py))
}

/// One state's results of at most this many values are computed by
/// [`one_plain_state`] into `out`, and by [`compute_parts`] on its short way.
const PLAIN_RESULT: usize = 256;

/// The values of the arguments if they are all one plain state each (see
/// [`plain_state`]) of a robot of at most [`PLAIN_DOF`] joints, copied to the stack.
fn plain_values<const K: usize>(
    model: &LoadedRobot,
    args: &[(&Bound<'_, PyAny>, &str); K],
) -> Option<[[f64; PLAIN_DOF]; K]> {
    let dof = model.robot.dof();
    if dof > PLAIN_DOF {
        return None;
    }
    let mut values = [[0.0; PLAIN_DOF]; K];
    args.iter().zip(&mut values).all(|((ob, _), values)| plain_state(ob, &mut values[..dof])).then_some(values)
}

/// Runs `kernel` on this thread on the one state of `values` into `result`:
/// whether it succeeded with every value finite (a failure, a panic or a
/// value that is not finite is left for the general path to raise).
fn run_plain<const N: usize, const K: usize, F>(
    robot: &Robot<N>,
    values: &[[f64; PLAIN_DOF]; K],
    dof: usize,
    kernel: &F,
    result: &mut [f64],
) -> bool
where
    F: Fn(&Robot<N>, &mut Scratch<N>, &Inputs<'_, K>, usize, &mut [f64]) -> CoreResult<()> + Sync,
{
    let inputs = Inputs { values: values.each_ref().map(|v| &v[..dof]), batched: [false; K], dof, first: 0 };
    let ran = catch_unwind(AssertUnwindSafe(|| {
        with_scratch(|scratch| kernel(robot, scratch, &inputs, 0, &mut *result).is_ok())
    }));
    ran.unwrap_or(false) && first_not_finite(result).is_none()
}

/// The short way of one state, for arguments that are all plain arrays (see
/// [`plain_values`]): the values copied to the stack and `kernel` run on this
/// thread into a new array (or into a buffer on the stack, then copied to
/// `out`). `None` if the arguments are not all plain, or the kernel fails,
/// panics or gives a value that is not finite: the general path of
/// [`compute_chunks`] then reads the arguments (`out` untouched) and raises
/// what it finds.
#[allow(clippy::too_many_arguments)]
fn one_plain_state<'py, const N: usize, const K: usize, F>(
    py: Python<'py>,
    model: &LoadedRobot,
    robot: &Robot<N>,
    args: &[(&Bound<'py, PyAny>, &str); K],
    per_state: &[usize],
    out: Option<&mut OutArg<'py>>,
    kernel: &F,
) -> PyResult<Option<Bound<'py, PyAny>>>
where
    F: Fn(&Robot<N>, &mut Scratch<N>, &Inputs<'_, K>, usize, &mut [f64]) -> CoreResult<()> + Sync,
{
    let dof = model.robot.dof();
    let Some(values) = plain_values(model, args) else { return Ok(None) };
    let mut destination = Destination::new(py, None, per_state, out)?;
    let computed = match &mut destination {
        // `out` may be an argument too: it is written only once the result is
        // known good, so that the general path reads the arguments as given.
        Destination::Out(out) => {
            let mut buffer = [0.0; PLAIN_RESULT];
            let Some(result) = buffer.get_mut(..per_state.iter().product::<usize>()) else { return Ok(None) };
            let computed = run_plain(robot, &values, dof, kernel, result);
            if computed {
                out.values()?.copy_from_slice(result);
            }
            computed
        }
        fresh => run_plain(robot, &values, dof, kernel, fresh.values(py)?),
    };
    Ok(computed.then(|| destination.finish(py)))
}

/// Where a call's result goes.
enum Destination<'a, 'py> {
    /// The caller's `out`.
    Out(&'a mut OutArg<'py>),
    /// A fresh float64 array.
    Fresh(Bound<'py, PyArrayDyn<f64>>),
    /// The value of a scalar result of one state, returned as a float.
    Scalar(f64),
}

impl<'a, 'py> Destination<'a, 'py> {
    /// For the result of `batch` states (`None`: one) of shape `per_state`
    /// each: `out` if given (a `DimensionError` if it is not of that shape),
    /// else a fresh array, or a float for one state of a scalar.
    fn new(
        py: Python<'py>,
        batch: Option<usize>,
        per_state: &[usize],
        out: Option<&'a mut OutArg<'py>>,
    ) -> PyResult<Self> {
        let batch_shape: Vec<usize>;
        let shape = match batch {
            None => per_state,
            Some(n) => {
                batch_shape = std::iter::once(n).chain(per_state.iter().copied()).collect();
                &batch_shape
            }
        };
        Ok(match out {
            Some(out) => {
                out.check_shape(py, shape)?;
                Destination::Out(out)
            }
            None if shape.is_empty() => Destination::Scalar(0.0),
            None => Destination::Fresh(new_array(py, shape)?),
        })
    }

    /// The values to write, in C order.
    fn values(&mut self, py: Python<'_>) -> PyResult<&mut [f64]> {
        match self {
            Destination::Out(out) => out.values(),
            // SAFETY: the array was made by `new` and no other reference to
            // it exists yet, so this is the only view of its (initialised) data.
            Destination::Fresh(array) => unsafe { array.as_slice_mut() }
                .map_err(|e| error(py, Kind::Internal, format!("internal error in scara: {e}"), &[])),
            Destination::Scalar(value) => Ok(std::slice::from_mut(value)),
        }
    }

    /// The result: `out`, the fresh array or the float.
    fn finish(self, py: Python<'py>) -> Bound<'py, PyAny> {
        match self {
            Destination::Out(out) => out.array(),
            Destination::Fresh(array) => array.into_any(),
            Destination::Scalar(value) => PyFloat::new(py, value).into_any(),
        }
    }
}

/// A `MemoryError` if the result of a batch as long as the longest array
/// argument's first dimension, `per_state` its shape per state, would not fit
/// in memory: seen before any argument is copied.
fn check_result_size(py: Python<'_>, args: &[(&Bound<'_, PyAny>, &str)], per_state: &[usize]) -> PyResult<()> {
    let n = args
        .iter()
        .filter_map(|(ob, _)| ob.cast::<numpy::PyUntypedArray>().ok())
        .filter(|a| a.ndim() == 2)
        .map(|a| a.shape()[0])
        .max();
    match n {
        Some(n) => {
            let shape: Vec<usize> = std::iter::once(n).chain(per_state.iter().copied()).collect();
            limits::values(py, || format!("a result of shape {} (N = {n})", shape_text(&shape)), &shape).map(|_| ())
        }
        None => Ok(()),
    }
}

/// Results of at most this many values (8 MB) are made directly, without
/// calling into NumPy's Python API.
const SMALL_RESULT: usize = 1 << 20;

/// A fresh float64 array of zeros of `shape`, or a `MemoryError` (before
/// allocating) if it would not fit in memory.
fn new_array<'py>(py: Python<'py>, shape: &[usize]) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let count = limits::values(py, || format!("a result of shape {}", shape_text(shape)), shape)?;
    if count <= SMALL_RESULT {
        return Ok(PyArrayDyn::<f64>::zeros(py, IxDyn(shape), false));
    }
    // A large one is made by NumPy, so that an allocation that fails is NumPy's MemoryError.
    let zeros = py.import("numpy")?.getattr("zeros")?.call1((PyTuple::new(py, shape)?,))?;
    Ok(zeros.cast_into::<PyArrayDyn<f64>>()?)
}

/// Runs `kernel` on each state, writing several results at once: one state's
/// output holds the parts one after the other, each of shape `parts[i]`; the
/// results come back as one array per part, the batch dimension first.
#[allow(clippy::too_many_arguments)]
pub fn compute_parts<'py, const N: usize, const K: usize, const P: usize, F>(
    py: Python<'py>,
    model: &LoadedRobot,
    robot: &Robot<N>,
    args: [(&Bound<'py, PyAny>, &str); K],
    parts: [(&[usize], Output); P],
    parallel_from: usize,
    kernel: F,
) -> PyResult<[Bound<'py, PyAny>; P]>
where
    F: Fn(&Robot<N>, &mut Scratch<N>, [&[f64]; K], &mut [f64]) -> CoreResult<()> + Sync,
{
    let sizes = parts.map(|(shape, _)| shape.iter().product::<usize>());
    let stride: usize = sizes.iter().sum();
    let kernel = each_state(stride, kernel);
    // The short way of one plain state, as `one_plain_state`'s.
    if let Some(values) = plain_values(model, &args) {
        let (mut on_stack, mut on_heap) = ([0.0; PLAIN_RESULT], Vec::new());
        let result = match on_stack.get_mut(..stride) {
            Some(result) => result,
            None => {
                on_heap.resize(stride, 0.0);
                &mut on_heap[..]
            }
        };
        if run_plain(robot, &values, model.robot.dof(), &kernel, result) {
            let mut results = Vec::with_capacity(P);
            let mut rest = &result[..];
            for (shape, _) in &parts {
                let (part, after) = rest.split_at(shape.iter().product());
                let array = new_array(py, shape)?;
                // SAFETY: the array was just made and no other reference to it exists.
                unsafe { array.as_slice_mut() }
                    .map_err(|e| error(py, Kind::Internal, format!("internal error in scara: {e}"), &[]))?
                    .copy_from_slice(part);
                results.push(array.into_any());
                rest = after;
            }
            return one_array_a_part(py, results);
        }
    }
    check_result_size(py, &args, &[stride, 2])?;
    let call = Call::new(py, model, args, None)?;
    let n = call.batch.unwrap_or(1);
    // The results and their gathered copies, twice the values.
    let what = || format!("the results of {n} states of {stride} values");
    limits::values(py, what, &[n, stride, 2])?;
    let mut out = limits::vec_with_capacity(py, what, n * stride)?;
    out.resize(n * stride, 0.0);
    let described: Vec<(Output, usize)> = parts.iter().zip(sizes).map(|((_, output), size)| (*output, size)).collect();
    call.run(py, model, robot, &mut out, &described, parallel_from, kernel)?;
    let mut offset = 0;
    let mut results = Vec::with_capacity(P);
    for ((shape, _), size) in parts.iter().zip(sizes) {
        let mut values = limits::vec_with_capacity(py, what, n * size)?;
        for state in out.chunks_exact(stride.max(1)) {
            values.extend_from_slice(&state[offset..offset + size]);
        }
        offset += size;
        let array = numpy::ndarray::ArrayD::from_shape_vec(IxDyn(&call.shape(shape)), values)
            .map_err(|e| error(py, Kind::Internal, format!("internal error in scara: {e}"), &[]))?;
        results.push(numpy::IntoPyArray::into_pyarray(array, py).into_any());
    }
    one_array_a_part(py, results)
}

/// The results of [`compute_parts`], one array a part.
fn one_array_a_part<'py, const P: usize>(
    py: Python<'py>,
    results: Vec<Bound<'py, PyAny>>,
) -> PyResult<[Bound<'py, PyAny>; P]> {
    results.try_into().map_err(|_| error(py, Kind::Internal, "internal error in scara: parts".to_string(), &[]))
}

#[cfg(test)]
mod tests {
    use super::first_not_finite;

    #[test]
    fn the_first_value_not_finite_is_found_in_any_block() {
        assert_eq!(first_not_finite(&[]), None);
        assert_eq!(first_not_finite(&[1.0; 200]), None);
        for at in [0, 1, 63, 64, 65, 127, 128, 199] {
            for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                let mut values = vec![1.0; 200];
                values[at] = bad;
                values[199] = f64::NAN;
                assert_eq!(first_not_finite(&values), Some(at));
            }
        }
    }
}
