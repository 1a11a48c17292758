//! The `out=` argument of the methods that return one array: a writeable,
//! C-contiguous, aligned float64 NumPy array of exactly the result's shape,
//! written in place and returned.
//!
//! It is borrowed for writing before the state arguments are read, so that
//! an argument that is `out` itself, or shares memory with it, is read
//! through a copy (as any array borrowed for writing is, see
//! `states::float_array`, and any whose bytes overlap `out`'s, see
//! `StateArg::apart_from`): the result is the same as without `out`.

use std::ops::Range;

use numpy::npyffi::{NPY_ARRAY_ALIGNED, NPY_ARRAY_C_CONTIGUOUS, NPY_ARRAY_WRITEABLE};
use numpy::{PyArrayDyn, PyArrayMethods, PyReadwriteArrayDyn, PyUntypedArray, PyUntypedArrayMethods};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;

use crate::errors::{dimension_error, shape_text};
use crate::states::{array_flags, memory_bounds};
use crate::values::a_type;

/// The bytes argument `out` spans, if it is an array: what an argument read
/// before `out` is borrowed must not share.
pub fn bounds_of(out: Option<&Bound<'_, PyAny>>) -> Option<Range<usize>> {
    out.and_then(|ob| ob.cast::<PyUntypedArray>().ok()).and_then(memory_bounds)
}

/// A caller's `out` array, borrowed for writing.
pub struct OutArg<'py> {
    array: PyReadwriteArrayDyn<'py, f64>,
}

/// What `out` must be, for methods whose result is `per_state` per state:
/// "(6,) or (N, 6)".
fn expected_shapes(per_state: &[usize]) -> String {
    let batch: Vec<String> = std::iter::once("N".to_string()).chain(per_state.iter().map(|n| n.to_string())).collect();
    format!("{} or ({})", shape_text(per_state), batch.join(", "))
}

impl<'py> OutArg<'py> {
    /// Reads argument `out` of a method whose result is `per_state` per
    /// state; `None` if it is absent or None. Its shape is checked by
    /// [`OutArg::check_shape`], once the state arguments say the result's.
    pub fn new(ob: Option<&Bound<'py, PyAny>>, per_state: &[usize]) -> PyResult<Option<Self>> {
        let Some(ob) = ob.filter(|ob| !ob.is_none()) else { return Ok(None) };
        let must = || {
            format!(
                "out must be a writeable, C-contiguous float64 NumPy array of the result's shape, {}",
                expected_shapes(per_state)
            )
        };
        let Ok(untyped) = ob.cast::<PyUntypedArray>() else {
            return Err(PyTypeError::new_err(format!("{}; it is {}", must(), a_type(ob))));
        };
        let Ok(array) = untyped.cast::<PyArrayDyn<f64>>() else {
            let dtype = untyped.dtype().str().map(|s| s.to_string()).unwrap_or_default();
            return Err(PyTypeError::new_err(format!("{}; its dtype is {dtype}", must())));
        };
        let flags = array_flags(untyped);
        let wrong = if flags & NPY_ARRAY_C_CONTIGUOUS == 0 {
            Some("it is not C-contiguous")
        } else if flags & NPY_ARRAY_ALIGNED == 0 {
            Some("it is not aligned for float64")
        } else if flags & NPY_ARRAY_WRITEABLE == 0 {
            Some("it is read-only")
        } else {
            None
        };
        if let Some(wrong) = wrong {
            return Err(PyValueError::new_err(format!("{}; {wrong}", must())));
        }
        match array.try_readwrite() {
            Ok(array) => Ok(Some(OutArg { array })),
            Err(_) => Err(PyValueError::new_err(format!("{}; it is in use elsewhere (borrowed by Rust code)", must()))),
        }
    }

    /// A `DimensionError` unless its shape is `shape`, the result's.
    pub fn check_shape(&self, py: Python<'_>, shape: &[usize]) -> PyResult<()> {
        if self.array.shape() == shape {
            return Ok(());
        }
        let expected = format!("{}, the result's shape", shape_text(shape));
        Err(dimension_error(py, "out", &expected, self.array.shape()))
    }

    /// The bytes its values span, to tell an argument that shares them.
    pub fn bounds(&self) -> Option<Range<usize>> {
        memory_bounds(self.array.as_untyped())
    }

    /// Its values, to be written, in C order.
    pub fn values(&mut self) -> PyResult<&mut [f64]> {
        // Checked C-contiguous when borrowed, so this cannot fail.
        self.array.as_slice_mut().map_err(|e| PyValueError::new_err(format!("out: {e}")))
    }

    /// The array itself, to be returned.
    pub fn array(&self) -> Bound<'py, PyAny> {
        self.array.as_any().clone()
    }
}
