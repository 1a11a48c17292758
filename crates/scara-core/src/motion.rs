//! Prescribed joint motion: q, q̇, q̈ at any time t.
//!
//! Every joint follows the same kind of motion: constant acceleration (the
//! seed's), cubic or quintic polynomials between waypoints, or (with
//! `alloc`) a sampled trajectory. The data are borrowed, so a motion costs
//! no heap on a microcontroller.

use crate::error::{Error, Quantity, Result};
use crate::model::{check_finite, check_len};

/// A prescribed motion of every joint.
pub trait Motion {
    /// Number of joints the motion drives.
    fn dof(&self) -> usize;
    /// Writes q (rad or m), q̇ and q̈ at time `t` (s); each slice has length dof.
    fn sample(&self, t: f64, q: &mut [f64], qd: &mut [f64], qdd: &mut [f64]);
}

impl<M: Motion + ?Sized> Motion for &M {
    fn dof(&self) -> usize {
        (**self).dof()
    }
    fn sample(&self, t: f64, q: &mut [f64], qd: &mut [f64], qdd: &mut [f64]) {
        (**self).sample(t, q, qd, qdd)
    }
}

/// Constant acceleration from an initial state:
/// q = q₀ + q̇₀ t + ½ q̈ t², q̇ = q̇₀ + q̈ t.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConstantAcceleration<'a> {
    /// q at t = 0.
    pub q0: &'a [f64],
    /// q̇ at t = 0.
    pub qd0: &'a [f64],
    /// The constant q̈.
    pub qdd: &'a [f64],
}

impl<'a> ConstantAcceleration<'a> {
    /// Checks that the three vectors have one entry per joint.
    pub fn new(q0: &'a [f64], qd0: &'a [f64], qdd: &'a [f64]) -> Result<Self> {
        check_len(Quantity::Velocity, q0.len(), qd0.len())?;
        check_len(Quantity::Acceleration, q0.len(), qdd.len())?;
        check_finite(None, Quantity::Position, q0)?;
        check_finite(None, Quantity::Velocity, qd0)?;
        check_finite(None, Quantity::Acceleration, qdd)?;
        Ok(ConstantAcceleration { q0, qd0, qdd })
    }
}

impl Motion for ConstantAcceleration<'_> {
    fn dof(&self) -> usize {
        self.q0.len()
    }
    fn sample(&self, t: f64, q: &mut [f64], qd: &mut [f64], qdd: &mut [f64]) {
        for i in 0..self.q0.len() {
            q[i] = self.q0[i] + self.qd0[i] * t + 0.5 * self.qdd[i] * t * t;
            qd[i] = self.qd0[i] + self.qdd[i] * t;
            qdd[i] = self.qdd[i];
        }
    }
}

/// How waypoints are joined.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interpolation {
    /// Cubic polynomials: position and velocity given at each waypoint.
    Cubic,
    /// Quintic polynomials: position, velocity and acceleration at each waypoint.
    Quintic,
}

/// The coefficients c₀…c₅ of the polynomial q(s) = Σ cₖ sᵏ, 0 ≤ s ≤ T,
/// that meets the boundary values (q, q̇, q̈) at s = 0 and s = T. A cubic
/// ignores the accelerations.
pub(crate) fn segment(interpolation: Interpolation, t: f64, start: [f64; 3], end: [f64; 3]) -> [f64; 6] {
    let ([q0, v0, a0], [q1, v1, a1]) = (start, end);
    let d = q1 - q0;
    match interpolation {
        Interpolation::Cubic => {
            [q0, v0, (3.0 * d - (2.0 * v0 + v1) * t) / (t * t), (-2.0 * d + (v0 + v1) * t) / (t * t * t), 0.0, 0.0]
        }
        Interpolation::Quintic => {
            let (t2, t3) = (t * t, t * t * t);
            [
                q0,
                v0,
                a0 / 2.0,
                (20.0 * d - (8.0 * v1 + 12.0 * v0) * t - (3.0 * a0 - a1) * t2) / (2.0 * t3),
                (-30.0 * d + (14.0 * v1 + 16.0 * v0) * t + (3.0 * a0 - 2.0 * a1) * t2) / (2.0 * t3 * t),
                (12.0 * d - 6.0 * (v1 + v0) * t + (a1 - a0) * t2) / (2.0 * t3 * t2),
            ]
        }
    }
}

/// The value, first and second derivative of Σ cₖ sᵏ.
pub(crate) fn evaluate(c: &[f64; 6], s: f64) -> [f64; 3] {
    let q = ((((c[5] * s + c[4]) * s + c[3]) * s + c[2]) * s + c[1]) * s + c[0];
    let qd = (((5.0 * c[5] * s + 4.0 * c[4]) * s + 3.0 * c[3]) * s + 2.0 * c[2]) * s + c[1];
    let qdd = ((20.0 * c[5] * s + 12.0 * c[4]) * s + 6.0 * c[3]) * s + 2.0 * c[2];
    [q, qd, qdd]
}

/// The segment [times[k], times[k+1]] holding t, with t clamped to the
/// span, and whether t was inside it.
pub(crate) fn locate(times: &[f64], t: f64) -> (usize, f64, bool) {
    let last = times.len() - 1;
    let inside = times[0] <= t && t <= times[last];
    let t = t.clamp(times[0], times[last]);
    let k = times.partition_point(|&x| x <= t).clamp(1, last) - 1;
    (k, t, inside)
}

/// Checks a waypoint series: at least two strictly increasing finite times.
pub(crate) fn check_times(times: &[f64]) -> Result<()> {
    check_finite(None, Quantity::Time, times)?;
    if times.len() < 2 {
        return Err(Error::DimensionMismatch { quantity: Quantity::Time, expected: 2, found: times.len() });
    }
    match times.windows(2).position(|w| w[1] <= w[0]) {
        Some(k) => Err(Error::TimesNotIncreasing { index: k + 1 }),
        None => Ok(()),
    }
}

/// Polynomials between waypoints. `q`, `qd` and `qdd` hold one row of dof
/// values per waypoint (row-major); `qdd` may be empty for a cubic. Before
/// the first and after the last waypoint the robot rests at that waypoint's
/// position (q̇ = q̈ = 0).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Waypoints<'a> {
    interpolation: Interpolation,
    dof: usize,
    times: &'a [f64],
    q: &'a [f64],
    qd: &'a [f64],
    qdd: &'a [f64],
}

impl<'a> Waypoints<'a> {
    /// Checks the lengths (times: K ≥ 2, strictly increasing; q and qd: K × dof;
    /// qdd: K × dof, or empty for a cubic) and that every number is finite.
    pub fn new(
        interpolation: Interpolation,
        dof: usize,
        times: &'a [f64],
        q: &'a [f64],
        qd: &'a [f64],
        qdd: &'a [f64],
    ) -> Result<Self> {
        check_times(times)?;
        let rows = times.len() * dof;
        check_len(Quantity::Position, rows, q.len())?;
        check_len(Quantity::Velocity, rows, qd.len())?;
        if interpolation == Interpolation::Quintic || !qdd.is_empty() {
            check_len(Quantity::Acceleration, rows, qdd.len())?;
        }
        check_finite(None, Quantity::Position, q)?;
        check_finite(None, Quantity::Velocity, qd)?;
        check_finite(None, Quantity::Acceleration, qdd)?;
        Ok(Waypoints { interpolation, dof, times, q, qd, qdd })
    }

    fn boundary(&self, k: usize, i: usize) -> [f64; 3] {
        let at = k * self.dof + i;
        [self.q[at], self.qd[at], self.qdd.get(at).copied().unwrap_or(0.0)]
    }
}

impl Motion for Waypoints<'_> {
    fn dof(&self) -> usize {
        self.dof
    }
    fn sample(&self, t: f64, q: &mut [f64], qd: &mut [f64], qdd: &mut [f64]) {
        let (k, t, inside) = locate(self.times, t);
        let span = self.times[k + 1] - self.times[k];
        for i in 0..self.dof {
            let c = segment(self.interpolation, span, self.boundary(k, i), self.boundary(k + 1, i));
            [q[i], qd[i], qdd[i]] = evaluate(&c, t - self.times[k]);
            if !inside {
                (qd[i], qdd[i]) = (0.0, 0.0);
            }
        }
    }
}

#[cfg(feature = "alloc")]
mod sampled {
    use alloc::vec;
    use alloc::vec::Vec;

    use super::*;

    /// The first and second derivatives, at the samples, of the natural cubic
    /// spline through (times, values) of one joint: the smooth fit used where a
    /// trajectory gives no derivatives. `stride` steps between one joint's values.
    fn spline_derivatives(times: &[f64], values: impl Fn(usize) -> f64) -> (Vec<f64>, Vec<f64>) {
        let n = times.len();
        let h: Vec<f64> = times.windows(2).map(|w| w[1] - w[0]).collect();
        let slope: Vec<f64> = (0..n - 1).map(|k| (values(k + 1) - values(k)) / h[k]).collect();
        // Second derivatives m with m₀ = mₙ₋₁ = 0, by the Thomas algorithm.
        let mut m = vec![0.0; n];
        if n > 2 {
            let mut diag = vec![0.0; n];
            let mut rhs = vec![0.0; n];
            for k in 1..n - 1 {
                diag[k] = 2.0 * (h[k - 1] + h[k]);
                rhs[k] = 6.0 * (slope[k] - slope[k - 1]);
                if k > 1 {
                    let w = h[k - 1] / diag[k - 1];
                    diag[k] -= w * h[k - 1];
                    rhs[k] -= w * rhs[k - 1];
                }
            }
            for k in (1..n - 1).rev() {
                m[k] = (rhs[k] - if k + 1 < n - 1 { h[k] * m[k + 1] } else { 0.0 }) / diag[k];
            }
        }
        let mut first: Vec<f64> = (0..n - 1).map(|k| slope[k] - h[k] * (2.0 * m[k] + m[k + 1]) / 6.0).collect();
        first.push(slope[n - 2] + h[n - 2] * (m[n - 2] + 2.0 * m[n - 1]) / 6.0);
        (first, m)
    }

    /// A sampled trajectory: times and q, with q̇ and q̈ where known. Missing
    /// derivatives come from a natural cubic spline through the samples (q̇
    /// and q̈ from q; or q̈ from q̇). Between samples the motion is the
    /// quintic through the samples' (q, q̇, q̈); outside them the robot rests
    /// at the first or last sample's position.
    #[derive(Clone, Debug, PartialEq)]
    pub struct SampledMotion {
        dof: usize,
        times: Vec<f64>,
        q: Vec<f64>,
        qd: Vec<f64>,
        qdd: Vec<f64>,
    }

    impl SampledMotion {
        /// `q`, `qd` and `qdd` hold one row of dof values per sample (row-major).
        pub fn new(
            dof: usize,
            times: Vec<f64>,
            q: Vec<f64>,
            qd: Option<Vec<f64>>,
            qdd: Option<Vec<f64>>,
        ) -> Result<Self> {
            check_times(&times)?;
            let rows = times.len() * dof;
            check_len(Quantity::Position, rows, q.len())?;
            check_finite(None, Quantity::Position, &q)?;
            let fit = |series: &[f64], derivative: usize| {
                let mut out = vec![0.0; rows];
                for i in 0..dof {
                    let (first, second) = spline_derivatives(&times, |k| series[k * dof + i]);
                    let chosen = if derivative == 1 { first } else { second };
                    for (k, v) in chosen.into_iter().enumerate() {
                        out[k * dof + i] = v;
                    }
                }
                out
            };
            let given = |v: Option<Vec<f64>>, quantity| -> Result<Option<Vec<f64>>> {
                if let Some(v) = &v {
                    check_len(quantity, rows, v.len())?;
                    check_finite(None, quantity, v)?;
                }
                Ok(v)
            };
            let (qd, qdd) = match (given(qd, Quantity::Velocity)?, given(qdd, Quantity::Acceleration)?) {
                (Some(qd), Some(qdd)) => (qd, qdd),
                (Some(qd), None) => {
                    let qdd = fit(&qd, 1);
                    (qd, qdd)
                }
                (None, qdd) => {
                    let qdd = qdd.unwrap_or_else(|| fit(&q, 2));
                    (fit(&q, 1), qdd)
                }
            };
            Ok(SampledMotion { dof, times, q, qd, qdd })
        }

        /// The samples' times, then q, q̇ and q̈ (those given, else fitted),
        /// one row of dof values per time: what a caller keeps or writes.
        pub fn into_parts(self) -> (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>) {
            (self.times, self.q, self.qd, self.qdd)
        }

        fn waypoints(&self) -> Waypoints<'_> {
            Waypoints {
                interpolation: Interpolation::Quintic,
                dof: self.dof,
                times: &self.times,
                q: &self.q,
                qd: &self.qd,
                qdd: &self.qdd,
            }
        }
    }

    impl Motion for SampledMotion {
        fn dof(&self) -> usize {
            self.dof
        }
        fn sample(&self, t: f64, q: &mut [f64], qd: &mut [f64], qdd: &mut [f64]) {
            self.waypoints().sample(t, q, qd, qdd)
        }
    }
}

#[cfg(feature = "alloc")]
pub use sampled::SampledMotion;
