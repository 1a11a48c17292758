//! Joint-state arguments: one state `(dof,)` or a batch `(N, dof)`, from a
//! NumPy array of any dtype and memory order or anything `numpy.asarray`
//! takes, seen as contiguous float64 rows; a batch that is a float64 view of
//! another memory order (a column slice, a reversed or Fortran-ordered array)
//! may be read in place instead ([`batch_arg`]), a few rows at a time.

use std::ffi::c_int;
use std::ops::Range;

use numpy::ndarray::{ArrayView2, ArrayViewD, Ix2};
use numpy::npyffi::{NPY_ARRAY_ALIGNED, NPY_ARRAY_C_CONTIGUOUS, NPY_TYPES};
use numpy::{
    AllowTypeChange, PyArrayDescrMethods, PyArrayDyn, PyArrayLikeDyn, PyArrayMethods, PyReadonlyArrayDyn,
    PyUntypedArray, PyUntypedArrayMethods,
};
use pyo3::exceptions::{PyOverflowError, PyTypeError, PyValueError};
use pyo3::prelude::*;

use crate::errors::{dimension_error, shape_text};
use crate::limits;

enum Data<'py> {
    /// A C-contiguous float64 array, read in place.
    Borrowed(PyReadonlyArrayDyn<'py, f64>),
    /// An aligned float64 array of two dimensions in another memory order,
    /// read in place through its strides ([`batch_arg`] only).
    Strided(PyReadonlyArrayDyn<'py, f64>),
    /// A copy in C order.
    Owned(Vec<f64>),
}

/// The bytes `[start, end)` an array's values lie in, from its data pointer,
/// shape and strides (the bounds NumPy's `may_share_memory` compares); `None`
/// for an array of no values.
pub fn memory_bounds(array: &Bound<'_, PyUntypedArray>) -> Option<Range<usize>> {
    if array.is_empty() {
        return None;
    }
    // SAFETY: the pointer is that of a live NumPy array object; only its data pointer is read.
    let data = unsafe { (*numpy::npyffi::_PyArray_GET_ITEM_DATA(array.as_array_ptr())).data } as usize;
    let (mut start, mut end) = (data, data.saturating_add(array.dtype().itemsize()));
    for (&n, &stride) in array.shape().iter().zip(array.strides()) {
        let reach = stride.unsigned_abs().saturating_mul(n - 1);
        if stride < 0 {
            start = start.saturating_sub(reach);
        } else {
            end = end.saturating_add(reach);
        }
    }
    Some(start..end)
}

/// One argument: its values in C order and how many states it holds.
pub struct StateArg<'py> {
    data: Data<'py>,
    /// `None` for one state of shape `(dof,)`, `Some(n)` for a batch `(n, dof)`.
    pub batch: Option<usize>,
}

impl StateArg<'_> {
    /// The values, row after row; empty for a batch read through its strides
    /// (only [`batch_arg`] makes one: see [`StateArg::strided`]).
    pub fn values(&self) -> &[f64] {
        match &self.data {
            // Checked C-contiguous when made, so `as_slice` cannot fail here.
            Data::Borrowed(array) => array.as_slice().unwrap_or(&[]),
            Data::Strided(_) => &[],
            Data::Owned(values) => values,
        }
    }

    /// The rows of a batch read through its strides, `None` for an
    /// argument whose values are contiguous.
    pub fn strided(&self) -> Option<ArrayView2<'_, f64>> {
        match &self.data {
            Data::Strided(array) => array.as_array().into_dimensionality::<Ix2>().ok(),
            _ => None,
        }
    }

    /// The argument read through a copy if its memory overlaps `bounds`
    /// (those of an `out` array about to be written while it is read). NumPy's
    /// borrow registry sees an overlap only between views of one base
    /// object; two arrays over one buffer (`numpy.frombuffer`, a view of a
    /// view's base) are compared here by the bytes they span.
    pub fn apart_from(self, py: Python<'_>, name: &str, bounds: Option<&Range<usize>>) -> PyResult<Self> {
        let (Data::Borrowed(array) | Data::Strided(array)) = &self.data else { return Ok(self) };
        let overlaps = |b: &Range<usize>| {
            memory_bounds(array.as_untyped()).is_some_and(|mine| mine.start < b.end && b.start < mine.end)
        };
        if !bounds.is_some_and(overlaps) {
            return Ok(self);
        }
        let values = copied(py, name, array.as_array())?;
        Ok(StateArg { data: Data::Owned(values), batch: self.batch })
    }
}

/// A `TypeError` (a `ValueError` for text) unless argument `name` holds real numbers: NumPy's
/// bool, integer and float dtypes (complex numbers, Python objects, strings,
/// dates are refused rather than cast with a warning or to NaN).
fn check_real(array: &Bound<'_, PyUntypedArray>, name: &str) -> PyResult<()> {
    let dtype = array.dtype();
    let what = match dtype.kind() {
        b'b' | b'i' | b'u' | b'f' => return Ok(()),
        b'c' => "complex numbers",
        // NumPy keeps an int too large for a float as a Python object.
        b'O' if array
            .call_method1("astype", ("float64",))
            .is_err_and(|e| e.is_instance_of::<PyOverflowError>(array.py())) =>
        {
            return Err(PyValueError::new_err(format!(
                "{name} holds an int too large for a float (at most about 1.8e308)"
            )));
        }
        b'O' => "Python objects (dtype object: a list of mixed types, or with None)",
        // Text is a value error, as NumPy's conversion of it is.
        b'U' | b'S' => {
            return Err(PyValueError::new_err(format!("{name} holds text, not numbers: scara takes real numbers")))
        }
        _ => "values that are not real numbers",
    };
    let dtype = dtype.str().map(|s| s.to_string()).unwrap_or_default();
    Err(PyTypeError::new_err(format!("{name} holds {what}, of dtype {dtype}: scara takes real numbers (float64)")))
}

/// The values of `array` in C order, copied, or a `MemoryError` if they
/// cannot be (a broadcast view can be far larger than its memory). A large
/// copy looks for Ctrl-C as it goes: a broadcast view of 10⁸ states takes
/// seconds.
fn copied(py: Python<'_>, name: &str, view: ArrayViewD<'_, f64>) -> PyResult<Vec<f64>> {
    let mut values = limits::vec_with_capacity(py, || format!("a copy of {name}"), view.len())?;
    let mut rest = view.iter().copied();
    while values.len() < view.len() {
        values.extend(rest.by_ref().take(limits::SIGNAL_VALUES));
        py.check_signals()?;
    }
    Ok(values)
}

/// NumPy's flags of the array (C-contiguous, aligned, writeable, …).
pub fn array_flags(array: &Bound<'_, PyUntypedArray>) -> c_int {
    // SAFETY: the pointer is that of a live NumPy array object; only its flags are read.
    unsafe { (*numpy::npyffi::_PyArray_GET_ITEM_DATA(array.as_array_ptr())).flags }
}

/// Whether the array's data is aligned for its dtype (NumPy's ALIGNED flag).
fn is_aligned(array: &Bound<'_, PyUntypedArray>) -> bool {
    array_flags(array) & NPY_ARRAY_ALIGNED != 0
}

/// The argument as float64 values in C order, and its shape; an aligned
/// float64 array of two dimensions in another order is kept as it is if
/// `strided` (read through its strides), else copied.
fn float_array<'py>(ob: &Bound<'py, PyAny>, name: &str, strided: bool) -> PyResult<(Vec<usize>, Data<'py>)> {
    let py = ob.py();
    let mut array = match ob.cast::<PyUntypedArray>() {
        Ok(array) => array.clone(),
        // Lists and other sequences: as NumPy reads them, then checked as an array is.
        Err(_) => py.import("numpy")?.getattr("asarray")?.call1((ob,))?.cast_into::<PyUntypedArray>()?,
    };
    // An array on an unaligned buffer (as a pickle or a cluster's messages
    // can give) cannot be read in place: NumPy copies it to aligned memory.
    // NumPy's own copy (`numpy.array`, a base-class array): a subclass's `copy`
    // may return anything, itself included.
    if !is_aligned(&array) {
        array = py.import("numpy")?.getattr("array")?.call1((&array,))?.cast_into::<PyUntypedArray>()?;
    }
    check_real(&array, name)?;
    let readonly = match array.cast::<PyArrayDyn<f64>>() {
        Ok(array) => match array.try_readonly() {
            Ok(readonly) => readonly,
            // Borrowed mutably elsewhere in Rust: read a copy.
            Err(_) => {
                // SAFETY: the memory is a live array's; a writer elsewhere (this
                // call's `out`, or another thread's call without the GIL) makes
                // the values those of the moment, as NumPy's own copy would.
                let values = copied(py, name, unsafe { array.as_array() })?;
                return Ok((array.shape().to_vec(), Data::Owned(values)));
            }
        },
        Err(_) => array.as_any().extract::<PyArrayLikeDyn<'py, f64, AllowTypeChange>>()?.clone(),
    };
    let shape = readonly.shape().to_vec();
    if readonly.is_c_contiguous() {
        Ok((shape, Data::Borrowed(readonly)))
    } else if strided && shape.len() == 2 {
        Ok((shape, Data::Strided(readonly)))
    } else {
        let values = copied(py, name, readonly.as_array())?;
        Ok((shape, Data::Owned(values)))
    }
}

/// Reads argument `name`, which must have `per_state` as its trailing shape
/// (`[dof]` for a joint vector) with at most one batch dimension before it.
pub fn state_arg<'py>(ob: &Bound<'py, PyAny>, name: &str, per_state: &[usize]) -> PyResult<StateArg<'py>> {
    read_state_arg(ob, name, per_state, false)
}

/// [`state_arg`] of a joint vector, `per_state` `[dof]`, that reads a batch
/// of float64 in any memory order in place: a batch of a column slice, a
/// reversed or a Fortran-ordered array is not copied whole, its rows are
/// read a few at a time through [`StateArg::strided`].
pub fn batch_arg<'py>(ob: &Bound<'py, PyAny>, name: &str, dof: usize) -> PyResult<StateArg<'py>> {
    read_state_arg(ob, name, &[dof], true)
}

fn read_state_arg<'py>(
    ob: &Bound<'py, PyAny>,
    name: &str,
    per_state: &[usize],
    strided: bool,
) -> PyResult<StateArg<'py>> {
    let py = ob.py();
    let batch_of = |shape: &[usize]| -> PyResult<Option<usize>> {
        if shape == per_state {
            Ok(None)
        } else if shape.len() == per_state.len() + 1 && shape[1..] == *per_state {
            Ok(Some(shape[0]))
        } else {
            let one = shape_text(per_state);
            let mut batch = vec!["N".to_string()];
            batch.extend(per_state.iter().map(|n| n.to_string()));
            let expected = format!("{one} or ({})", batch.join(", "));
            Err(dimension_error(py, name, &expected, shape))
        }
    };
    // An array's shape is checked before its values are read or copied.
    if let Ok(array) = ob.cast::<PyUntypedArray>() {
        batch_of(array.shape())?;
    }
    let (shape, data) = float_array(ob, name, strided && per_state.len() == 1)?;
    let batch = batch_of(&shape)?;
    Ok(StateArg { data, batch })
}

/// Robots of at most this many joints have their single states read by
/// [`plain_state`], into buffers on the stack.
pub const PLAIN_DOF: usize = 32;

/// Copies argument `ob` into `into` if it is one state in the form NumPy
/// arrays usually have: a 1-D float64 array of `into.len()` values,
/// C-contiguous, aligned, in this machine's byte order, every value finite.
/// Anything else (a list, another dtype, a batch, a strided view, a NaN) is
/// `false`, left for [`state_arg`] to read and check.
///
/// The values are copied out through the array's data pointer, without
/// NumPy's borrow registry, as [`float_array`] reads an array borrowed for
/// writing elsewhere: through a copy.
pub fn plain_state(ob: &Bound<'_, PyAny>, into: &mut [f64]) -> bool {
    let Ok(array) = ob.cast::<PyUntypedArray>() else { return false };
    let plain = NPY_ARRAY_C_CONTIGUOUS | NPY_ARRAY_ALIGNED;
    if array.ndim() != 1 || array.shape()[0] != into.len() || array_flags(array) & plain != plain {
        return false;
    }
    let dtype = array.dtype();
    if dtype.num() != NPY_TYPES::NPY_DOUBLE as c_int || dtype.is_native_byteorder() == Some(false) {
        return false;
    }
    if !into.is_empty() {
        // SAFETY: the array is live and holds `into.len()` aligned float64
        // values, contiguous from its data pointer.
        unsafe {
            let data = (*numpy::npyffi::_PyArray_GET_ITEM_DATA(array.as_array_ptr())).data;
            std::ptr::copy_nonoverlapping(data.cast::<f64>(), into.as_mut_ptr(), into.len());
        }
    }
    into.iter().all(|v| v.is_finite())
}

/// The batch size shared by the arguments: `None` if every argument is one
/// state; a single state given beside a batch is used for every state of it.
pub fn common_batch(py: Python<'_>, args: &[(&StateArg<'_>, &str)], dof: usize) -> PyResult<Option<usize>> {
    let mut batch: Option<(usize, &str)> = None;
    for (arg, name) in args {
        if let Some(n) = arg.batch {
            match batch {
                None => batch = Some((n, name)),
                Some((m, first)) if m != n => {
                    let expected = format!("({m}, {dof}) like {first}, or ({dof},)");
                    return Err(dimension_error(py, name, &expected, &[n, dof]));
                }
                Some(_) => {}
            }
        }
    }
    Ok(batch.map(|(n, _)| n))
}

/// An array argument whose shape must fit `shape` (`None` for a length the
/// caller does not fix), copied into C order; `expected` says the shape in
/// the error, e.g. `"(K, dof)"`. Returns the values and the shape found.
pub fn array_arg(
    ob: &Bound<'_, PyAny>,
    name: &str,
    shape: &[Option<usize>],
    expected: &str,
) -> PyResult<(Vec<f64>, Vec<usize>)> {
    let fits = |found: &[usize]| -> PyResult<()> {
        let fits = found.len() == shape.len() && found.iter().zip(shape).all(|(n, want)| want.is_none_or(|w| w == *n));
        if fits {
            Ok(())
        } else {
            Err(dimension_error(ob.py(), name, expected, found))
        }
    };
    // An array's shape is checked before its values are read or copied.
    if let Ok(array) = ob.cast::<PyUntypedArray>() {
        fits(array.shape())?;
    }
    let (found, data) = float_array(ob, name, false)?;
    fits(&found)?;
    let values = match data {
        // Not made here (`strided` false), copied were it.
        Data::Strided(array) => copied(ob.py(), name, array.as_array())?,
        Data::Borrowed(array) => {
            let mut values = limits::vec_with_capacity(ob.py(), || format!("a copy of {name}"), array.len())?;
            values.extend_from_slice(array.as_slice().unwrap_or_default());
            values
        }
        Data::Owned(values) => values,
    };
    Ok((values, found))
}

/// Rows of a series: shape (K, dof), with K and dof fixed where given.
pub fn rows(ob: &Bound<'_, PyAny>, name: &str, k: usize, dof: Option<usize>) -> PyResult<(Vec<f64>, usize)> {
    let expected = match dof {
        Some(d) => format!("({k}, {d}): one row per time, one column per joint"),
        None => format!("({k}, dof): one row per time"),
    };
    let (values, shape) = array_arg(ob, name, &[Some(k), dof], &expected)?;
    Ok((values, shape[1]))
}

/// Rows of a series that may be left out (None): shape (K, dof).
pub fn optional_rows(ob: Option<&Bound<'_, PyAny>>, name: &str, k: usize, dof: usize) -> PyResult<Option<Vec<f64>>> {
    ob.filter(|a| !a.is_none()).map(|a| rows(a, name, k, Some(dof)).map(|(values, _)| values)).transpose()
}

/// Times of a series: shape (K,) with K ≥ 2.
pub fn times(ob: &Bound<'_, PyAny>, name: &str) -> PyResult<Vec<f64>> {
    let expected = "(K,) with K ≥ 2";
    let times = array_arg(ob, name, &[None], expected)?.0;
    if times.len() < 2 {
        return Err(dimension_error(ob.py(), name, expected, &[times.len()]));
    }
    Ok(times)
}

/// The arrays of a series of joint vectors over time: times (K,), positions
/// (K, dof), and velocities and accelerations (K, dof) where given.
pub struct JointSeries {
    pub times: Vec<f64>,
    pub dof: usize,
    pub q: Vec<f64>,
    pub qd: Option<Vec<f64>>,
    pub qdd: Option<Vec<f64>>,
}

impl JointSeries {
    /// Reads the arguments; `times_name` is the name of the times' argument.
    pub fn new(
        times: &Bound<'_, PyAny>,
        times_name: &str,
        q: &Bound<'_, PyAny>,
        qd: Option<&Bound<'_, PyAny>>,
        qdd: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let times = self::times(times, times_name)?;
        let k = times.len();
        let (q, dof) = rows(q, "q", k, None)?;
        let (qd, qdd) = (optional_rows(qd, "qd", k, dof)?, optional_rows(qdd, "qdd", k, dof)?);
        Ok(JointSeries { times, dof, q, qd, qdd })
    }
}
