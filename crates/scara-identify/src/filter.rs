//! Measured positions to velocities and accelerations: a zero-phase
//! Butterworth low-pass filter, then central differences.
//!
//! The filter is a 4th-order Butterworth low-pass (two biquad sections from
//! the bilinear transform, the cutoff pre-warped), run forward and then
//! backward over the samples (as SciPy's `filtfilt`): no phase lag, the
//! magnitude response squared (−6 dB at the cutoff, an 8th-order roll-off).
//! Each end is padded with the odd reflection of the signal (about its end
//! value) for three cutoff periods, and each pass starts in the steady state
//! of its first value, so the ends carry no start-up transient. The
//! reflection is anchored on the end samples as they are, noise included,
//! so about one cutoff period at each end is less accurate:
//! [`derivatives`]' callers drop it ([`trim`]).
//!
//! Velocities and accelerations are central differences of the filtered
//! positions, (q₊ − q₋)/2h and (q₊ − 2q + q₋)/h², second-order one-sided
//! differences at the two ends. The torques are not filtered: their noise
//! stays white, so the standard deviations of least squares hold.

use crate::error::{IdentifyError, Result};
use crate::interrupt::check;

/// One second-order section, direct form II transposed.
#[derive(Clone, Copy, Debug)]
struct Biquad {
    b: [f64; 3],
    a: [f64; 2],
}

impl Biquad {
    /// Filters `x` in place, starting in the steady state of `x[0]`.
    fn run(&self, x: &mut [f64]) {
        let Some(&first) = x.first() else { return };
        let [b0, b1, b2] = self.b;
        let [a1, a2] = self.a;
        let (mut z1, mut z2) = ((1.0 - b0) * first, (b2 - a2) * first);
        for v in x.iter_mut() {
            let u = *v;
            let y = b0 * u + z1;
            z1 = b1 * u - a1 * y + z2;
            z2 = b2 * u - a2 * y;
            *v = y;
        }
    }
}

/// The two sections of a 4th-order Butterworth low-pass at `cutoff` Hz for
/// samples at `rate` Hz.
fn butterworth4(cutoff: f64, rate: f64) -> [Biquad; 2] {
    let k = (std::f64::consts::PI * cutoff / rate).tan();
    [1, 3].map(|m| {
        // 2ζ of the pole pair at angle mπ/8 from the imaginary axis.
        let c = 2.0 * (m as f64 * std::f64::consts::PI / 8.0).sin();
        let norm = 1.0 / (1.0 + c * k + k * k);
        let b0 = k * k * norm;
        Biquad { b: [b0, 2.0 * b0, b0], a: [2.0 * (k * k - 1.0) * norm, (1.0 - c * k + k * k) * norm] }
    })
}

/// The sample spacing of `t`, checked uniform (within 1 % of the mean step)
/// and increasing.
pub fn uniform_step(t: &[f64]) -> Result<f64> {
    if t.len() < 4 {
        return Err(IdentifyError::Times { what: format!("are {} samples, fewer than 4", t.len()) });
    }
    if let Some(k) = t.iter().position(|v| !v.is_finite()) {
        return Err(IdentifyError::Times { what: format!("have t[{k}] = {}, not a finite number", t[k]) });
    }
    let h = (t[t.len() - 1] - t[0]) / (t.len() - 1) as f64;
    for (k, w) in t.windows(2).enumerate() {
        let step = w[1] - w[0];
        if step <= 0.0 {
            return Err(IdentifyError::Times { what: format!("do not increase at sample {}", k + 1) });
        }
        if (step - h).abs() > 0.01 * h {
            return Err(IdentifyError::Times {
                what: format!("are not uniform: step {step} s at sample {} against the mean {h} s", k + 1),
            });
        }
    }
    Ok(h)
}

/// Zero-phase low-pass filtering of one signal (see the module).
pub fn filtfilt(x: &[f64], cutoff: f64, rate: f64) -> Result<Vec<f64>> {
    let nyquist = rate / 2.0;
    if !(cutoff > 0.0 && cutoff < nyquist) {
        return Err(IdentifyError::Cutoff { cutoff, nyquist });
    }
    let n = x.len();
    let pad = ((3.0 * rate / cutoff).ceil() as usize).clamp(1, n.saturating_sub(1).max(1));
    let mut padded = Vec::with_capacity(n + 2 * pad);
    padded.extend((1..=pad).rev().map(|k| 2.0 * x[0] - x[k.min(n - 1)]));
    padded.extend_from_slice(x);
    padded.extend((1..=pad).map(|k| 2.0 * x[n - 1] - x[n - 1 - k.min(n - 1)]));
    let sections = butterworth4(cutoff, rate);
    for s in &sections {
        s.run(&mut padded);
    }
    padded.reverse();
    for s in &sections {
        s.run(&mut padded);
    }
    padded.reverse();
    Ok(padded[pad..pad + n].to_vec())
}

/// Central first and second differences of `x`, step `h`.
pub fn differences(x: &[f64], h: f64) -> (Vec<f64>, Vec<f64>) {
    let n = x.len();
    let mut d = vec![0.0; n];
    let mut dd = vec![0.0; n];
    for k in 1..n - 1 {
        d[k] = (x[k + 1] - x[k - 1]) / (2.0 * h);
        dd[k] = (x[k + 1] - 2.0 * x[k] + x[k - 1]) / (h * h);
    }
    d[0] = (-3.0 * x[0] + 4.0 * x[1] - x[2]) / (2.0 * h);
    d[n - 1] = (3.0 * x[n - 1] - 4.0 * x[n - 2] + x[n - 3]) / (2.0 * h);
    if n >= 4 {
        dd[0] = (2.0 * x[0] - 5.0 * x[1] + 4.0 * x[2] - x[3]) / (h * h);
        dd[n - 1] = (2.0 * x[n - 1] - 5.0 * x[n - 2] + 4.0 * x[n - 3] - x[n - 4]) / (h * h);
    }
    (d, dd)
}

/// The samples dropped at each end after filtering at `cutoff` Hz for
/// samples at `rate` Hz: one cutoff period, at most a tenth of `n`.
pub fn trim(n: usize, cutoff: f64, rate: f64) -> usize {
    ((rate / cutoff).ceil() as usize).min(n / 10)
}

/// Filtered positions and their derivatives from samples `q` (row-major,
/// `dof` a row) at times `t`: (q, q̇, q̈), each row-major.
pub fn derivatives(t: &[f64], q: &[f64], dof: usize, cutoff: f64) -> Result<(Vec<f64>, Vec<f64>, Vec<f64>)> {
    let h = uniform_step(t)?;
    let n = t.len();
    let (mut qf, mut qd, mut qdd) = (vec![0.0; n * dof], vec![0.0; n * dof], vec![0.0; n * dof]);
    for j in 0..dof {
        check()?;
        let column: Vec<f64> = (0..n).map(|k| q[k * dof + j]).collect();
        let filtered = filtfilt(&column, cutoff, 1.0 / h)?;
        let (d, dd) = differences(&filtered, h);
        for k in 0..n {
            qf[k * dof + j] = filtered[k];
            qd[k * dof + j] = d[k];
            qdd[k * dof + j] = dd[k];
        }
    }
    Ok((qf, qd, qdd))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_slow_sine_passes_and_a_fast_one_is_removed() {
        let rate = 1000.0;
        let t: Vec<f64> = (0..5000).map(|k| k as f64 / rate).collect();
        let slow: Vec<f64> = t.iter().map(|t| (2.0 * std::f64::consts::PI * 1.0 * t).sin()).collect();
        let fast: Vec<f64> = t.iter().map(|t| 0.1 * (2.0 * std::f64::consts::PI * 200.0 * t).sin()).collect();
        let sum: Vec<f64> = slow.iter().zip(&fast).map(|(a, b)| a + b).collect();
        let f = filtfilt(&sum, 20.0, rate).unwrap();
        // The odd reflection is anchored on the end samples, noise and all
        // (as filtfilt's), so three cutoff periods at each end are left out.
        let inner = 150..4850;
        let err = f[inner.clone()].iter().zip(&slow[inner]).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
        assert!(err < 2e-3, "{err}");
    }

    #[test]
    fn differences_of_a_parabola_are_exact() {
        let x: Vec<f64> = (0..10).map(|k| 0.5 * (k as f64 * 0.1).powi(2)).collect();
        let (d, dd) = differences(&x, 0.1);
        for k in 0..10 {
            assert!((d[k] - k as f64 * 0.1).abs() < 1e-12);
            assert!((dd[k] - 1.0).abs() < 1e-9);
        }
    }
}
