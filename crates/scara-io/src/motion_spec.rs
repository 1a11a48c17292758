//! The one description of a prescribed motion that scara's front ends share:
//! constant acceleration, waypoints, or samples, owning its numbers in SI
//! units (rad or m, row-major, one row of dof values per time).
//!
//! A [`MotionSpec`] is checked when made, by the core's own rules, so every
//! one in hand is valid; a sampled motion's spline is fitted then, once.
//! It may carry payload events: a load picked up and put down at given times.

use scara_core::motion::{ConstantAcceleration, Interpolation, Motion, SampledMotion, Waypoints};
use scara_core::{check_finite_output, Error, Link, Quantity, Result};

/// A prescribed motion of every joint, in SI units, valid by construction.
///
/// ```
/// use scara_io::MotionSpec;
/// let m = MotionSpec::constant_acceleration(vec![0.0, 0.0], vec![1.0, 0.0], vec![0.0, 2.0])?;
/// let (q, qd, qdd) = m.sample_rows(&[1.0])?;
/// assert_eq!((q, qd, qdd), (vec![1.0, 1.0], vec![1.0, 2.0], vec![0.0, 2.0]));
/// # Ok::<(), scara_core::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct MotionSpec {
    kind: Kind,
    /// The loads carried, in time order, none overlapping.
    payloads: Vec<PayloadEvent>,
}

/// A load the robot carries over part of a motion: picked up at `from` and
/// put down at `to` (s). It is held from the sample at `from` on, and no
/// longer at `to`: an event's time belongs to the stretch after it. While
/// held it is fixed to the tool frame, beside the robot's own payload (a
/// gripper): the robot runs as [`Robot::with_payload`](scara_core::Robot::with_payload)
/// of the two [combined](Link::combined).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PayloadEvent {
    /// When the load is picked up, s.
    pub from: f64,
    /// When it is put down, s; `f64::INFINITY` when it is held to the end.
    pub to: f64,
    /// The load: mass, centre of mass in the tool frame, inertia about it.
    pub payload: Link,
}

#[derive(Clone, Debug, PartialEq)]
enum Kind {
    ConstantAcceleration {
        q0: Vec<f64>,
        qd0: Vec<f64>,
        qdd: Vec<f64>,
    },
    Waypoints {
        interpolation: Interpolation,
        dof: usize,
        times: Vec<f64>,
        q: Vec<f64>,
        qd: Vec<f64>,
        qdd: Vec<f64>,
    },
    Samples {
        times: Vec<f64>,
        q: Vec<f64>,
        qd: Option<Vec<f64>>,
        qdd: Option<Vec<f64>>,
        /// The fit: the samples with every derivative, made once.
        fitted: SampledMotion,
    },
}

/// Why numbers make no [`MotionSpec`]: the core's refusal of the numbers,
/// or finite numbers whose polynomials overflow between two knots (knots
/// too close together for their numbers, or numbers too large).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum MotionFault {
    /// The numbers themselves: lengths, times, a number not finite.
    Numbers(Error),
    /// The polynomials between two knots.
    Overflow(Overflow),
}

/// Where a motion's polynomials overflow.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Overflow {
    /// The knots (times, 0-based) the overflow lies between; one knot twice at the last.
    pub span: (usize, usize),
    /// The joint, 0-based.
    pub joint: usize,
    /// What overflows: q, q̇ or q̈.
    pub quantity: Quantity,
}

impl PayloadEvent {
    /// `robot` while it holds the load: fixed to the tool frame beside the
    /// robot's own payload (a gripper), the two combined.
    ///
    /// # Errors
    /// [`Error::InvalidPayload`] for a load no body has.
    pub fn holder<const N: usize>(&self, robot: &scara_core::Robot<N>) -> Result<scara_core::Robot<N>> {
        robot.with_payload(robot.payload().combined(&self.payload))
    }
}

impl From<Error> for MotionFault {
    fn from(e: Error) -> Self {
        MotionFault::Numbers(e)
    }
}

impl From<MotionFault> for Error {
    /// The fault as the core's error: an overflow is a number not finite.
    fn from(fault: MotionFault) -> Self {
        match fault {
            MotionFault::Numbers(e) => e,
            MotionFault::Overflow(o) => Error::NonFinite { joint: Some(o.joint), quantity: o.quantity },
        }
    }
}

/// The numbers a [`MotionSpec`] was made from, borrowed (row-major, SI).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum MotionNumbers<'a> {
    /// q = q₀ + q̇₀ t + ½ q̈ t².
    ConstantAcceleration {
        /// q at t = 0.
        q0: &'a [f64],
        /// q̇ at t = 0.
        qd0: &'a [f64],
        /// The constant q̈.
        qdd: &'a [f64],
    },
    /// Cubic or quintic polynomials between waypoints.
    Waypoints {
        /// Cubic (q, q̇ met at each waypoint) or quintic (q, q̇, q̈).
        interpolation: Interpolation,
        /// Waypoint times, s.
        times: &'a [f64],
        /// Positions, one row per waypoint.
        q: &'a [f64],
        /// Velocities, one row per waypoint (zeros where none were given).
        qd: &'a [f64],
        /// Accelerations, one row per waypoint (zeros where none were given).
        qdd: &'a [f64],
    },
    /// A sampled trajectory.
    Samples {
        /// Sample times, s.
        times: &'a [f64],
        /// Positions, one row per sample.
        q: &'a [f64],
        /// Velocities, if they were given.
        qd: Option<&'a [f64]>,
        /// Accelerations, if they were given.
        qdd: Option<&'a [f64]>,
    },
}

/// A motion as read from a file, with the duration the file asks for.
#[derive(Clone, Debug, PartialEq)]
pub struct LoadedMotion {
    /// The motion.
    pub spec: MotionSpec,
    /// The `duration` key, s, if the file gives one.
    pub duration: Option<f64>,
    /// The CSV file a samples motion's `file` names, read with it (an input
    /// of any command that loads the motion, never to be written over).
    pub samples_file: Option<std::path::PathBuf>,
}

/// The scara-core motion of a [`MotionSpec`], borrowing its numbers.
#[derive(Clone, Copy, Debug)]
pub enum MotionView<'a> {
    /// Constant acceleration.
    ConstantAcceleration(ConstantAcceleration<'a>),
    /// Waypoints.
    Waypoints(Waypoints<'a>),
    /// Samples, fitted.
    Samples(&'a SampledMotion),
}

impl Motion for MotionView<'_> {
    fn dof(&self) -> usize {
        match self {
            MotionView::ConstantAcceleration(m) => m.dof(),
            MotionView::Waypoints(m) => m.dof(),
            MotionView::Samples(m) => m.dof(),
        }
    }

    fn sample(&self, t: f64, q: &mut [f64], qd: &mut [f64], qdd: &mut [f64]) {
        match self {
            MotionView::ConstantAcceleration(m) => m.sample(t, q, qd, qdd),
            MotionView::Waypoints(m) => m.sample(t, q, qd, qdd),
            MotionView::Samples(m) => m.sample(t, q, qd, qdd),
        }
    }
}

impl MotionSpec {
    /// q = q₀ + q̇₀ t + ½ q̈ t², q̇ = q̇₀ + q̈ t (the seed's motion).
    ///
    /// # Errors
    /// [`Error::DimensionMismatch`] when the vectors differ in length,
    /// [`Error::NonFinite`] when a number is not finite.
    pub fn constant_acceleration(q0: Vec<f64>, qd0: Vec<f64>, qdd: Vec<f64>) -> Result<Self> {
        ConstantAcceleration::new(&q0, &qd0, &qdd)?;
        Ok(MotionSpec { kind: Kind::ConstantAcceleration { q0, qd0, qdd }, payloads: Vec::new() })
    }

    /// Polynomials between waypoints: `q`, and `qd` and `qdd` where given,
    /// hold one row of `dof` values per time (zeros where not given). A cubic
    /// meets positions and velocities only, so it does not use `qdd`.
    ///
    /// # Errors
    /// [`Error::DimensionMismatch`] for fewer than two times or rows of the
    /// wrong length, [`Error::TimesNotIncreasing`], [`Error::NonFinite`]
    /// (as [`MotionFault::Numbers`]); polynomials that overflow between two
    /// waypoints as [`MotionFault::Overflow`] (`Error::NonFinite` through `From`).
    pub fn waypoints(
        interpolation: Interpolation,
        dof: usize,
        times: Vec<f64>,
        q: Vec<f64>,
        qd: Option<Vec<f64>>,
        qdd: Option<Vec<f64>>,
    ) -> Result<Self, MotionFault> {
        let rows = times.len() * dof;
        let qd = qd.unwrap_or_else(|| vec![0.0; rows]);
        let qdd = qdd.unwrap_or_else(|| vec![0.0; rows]);
        Waypoints::new(interpolation, dof, &times, &q, &qd, &qdd)?;
        MotionSpec { kind: Kind::Waypoints { interpolation, dof, times, q, qd, qdd }, payloads: Vec::new() }
            .finite_between_knots()
    }

    /// A sampled trajectory of `dof` joints; the derivatives not given come
    /// from a natural cubic spline through the samples, fitted here, once
    /// (see [`SampledMotion`]).
    ///
    /// # Errors
    /// As [`MotionSpec::waypoints`].
    pub fn samples(
        dof: usize,
        times: Vec<f64>,
        q: Vec<f64>,
        qd: Option<Vec<f64>>,
        qdd: Option<Vec<f64>>,
    ) -> Result<Self, MotionFault> {
        let fitted = SampledMotion::new(dof, times.clone(), q.clone(), qd.clone(), qdd.clone())?;
        MotionSpec { kind: Kind::Samples { times, q, qd, qdd, fitted }, payloads: Vec::new() }.finite_between_knots()
    }

    /// A sampled motion of the core's, its samples kept as they are (a
    /// Cartesian path's joint motion, whose q̇ and q̈ come from the path).
    ///
    /// # Errors
    /// As [`MotionSpec::samples`].
    pub fn from_sampled(motion: SampledMotion) -> Result<Self, MotionFault> {
        let dof = motion.dof();
        let (times, q, qd, qdd) = motion.into_parts();
        MotionSpec::samples(dof, times, q, Some(qd), Some(qdd))
    }

    /// The same motion carrying `events`, in time order: each picked up
    /// before it is put down, and put down no later than the next is picked
    /// up (the same time swaps one load for the next).
    ///
    /// # Errors
    /// [`Error::NonFinite`] (of [`Quantity::Time`]) for a time that is NaN or
    /// a pick-up at infinity; [`Error::TimesNotIncreasing`] with the index,
    /// in the list of every event's `from` then `to`, of the first time out
    /// of order. The loads themselves are checked where the robot takes
    /// them on ([`Robot::with_payload`](scara_core::Robot::with_payload)).
    pub fn with_payloads(mut self, events: Vec<PayloadEvent>) -> Result<Self> {
        if events.iter().any(|e| !e.from.is_finite() || e.to.is_nan()) {
            return Err(Error::NonFinite { joint: None, quantity: Quantity::Time });
        }
        let times: Vec<f64> = events.iter().flat_map(|e| [e.from, e.to]).collect();
        if let Some(k) =
            times.windows(2).enumerate().position(|(k, w)| if k % 2 == 0 { w[1] <= w[0] } else { w[1] < w[0] })
        {
            return Err(Error::TimesNotIncreasing { index: k + 1 });
        }
        self.payloads = events;
        Ok(self)
    }

    /// The loads the motion carries, in time order.
    pub fn payloads(&self) -> &[PayloadEvent] {
        &self.payloads
    }

    /// The motion, if its polynomials stay finite: checked at every knot and
    /// at a quarter, half and three quarters of every span, where numbers
    /// that are finite but huge, or knots too close together, overflow.
    fn finite_between_knots(self) -> Result<Self, MotionFault> {
        let times = self.times().unwrap_or(&[]);
        let motion = self.view()?;
        let n = self.dof();
        let (mut q, mut qd, mut qdd) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        let last = times.len().saturating_sub(1);
        let ends = times.last().map(|&t| (last, t, 0.0));
        let points = times
            .windows(2)
            .enumerate()
            .flat_map(|(k, pair)| [0.0, 0.25, 0.5, 0.75].map(|f| (k, pair[0], f * (pair[1] - pair[0]))));
        for (knot, t0, offset) in points.chain(ends) {
            motion.sample(t0 + offset, &mut q, &mut qd, &mut qdd);
            for (values, quantity) in
                [(&q, Quantity::Position), (&qd, Quantity::Velocity), (&qdd, Quantity::Acceleration)]
            {
                if let Some(joint) = values.iter().position(|v| !v.is_finite()) {
                    let span = if knot < last { (knot, knot + 1) } else { (knot, knot) };
                    return Err(MotionFault::Overflow(Overflow { span, joint, quantity }));
                }
            }
        }
        Ok(self)
    }

    /// `"constant-acceleration"`, `"cubic"`, `"quintic"` or `"samples"`.
    pub fn kind_name(&self) -> &'static str {
        match &self.kind {
            Kind::ConstantAcceleration { .. } => "constant-acceleration",
            Kind::Waypoints { interpolation: Interpolation::Cubic, .. } => "cubic",
            Kind::Waypoints { .. } => "quintic",
            Kind::Samples { .. } => "samples",
        }
    }

    /// The number of joints the motion drives.
    pub fn dof(&self) -> usize {
        match &self.kind {
            Kind::ConstantAcceleration { q0, .. } => q0.len(),
            Kind::Waypoints { dof, .. } => *dof,
            Kind::Samples { fitted, .. } => fitted.dof(),
        }
    }

    /// The waypoints' or samples' times, s; none for constant acceleration.
    pub fn times(&self) -> Option<&[f64]> {
        match &self.kind {
            Kind::ConstantAcceleration { .. } => None,
            Kind::Waypoints { times, .. } | Kind::Samples { times, .. } => Some(times),
        }
    }

    /// The last waypoint's or sample's time, s; none for constant acceleration.
    pub fn end_time(&self) -> Option<f64> {
        self.times().and_then(|t| t.last().copied())
    }

    /// How waypoints are joined; none for the other kinds.
    pub fn interpolation(&self) -> Option<Interpolation> {
        match &self.kind {
            Kind::Waypoints { interpolation, .. } => Some(*interpolation),
            _ => None,
        }
    }

    /// The numbers the motion was made from.
    pub fn numbers(&self) -> MotionNumbers<'_> {
        match &self.kind {
            Kind::ConstantAcceleration { q0, qd0, qdd } => MotionNumbers::ConstantAcceleration { q0, qd0, qdd },
            Kind::Waypoints { interpolation, times, q, qd, qdd, .. } => {
                MotionNumbers::Waypoints { interpolation: *interpolation, times, q, qd, qdd }
            }
            Kind::Samples { times, q, qd, qdd, .. } => {
                MotionNumbers::Samples { times, q, qd: qd.as_deref(), qdd: qdd.as_deref() }
            }
        }
    }

    /// The fitted trajectory of a sampled motion (made when the motion was).
    pub fn fitted(&self) -> Option<&SampledMotion> {
        match &self.kind {
            Kind::Samples { fitted, .. } => Some(fitted),
            _ => None,
        }
    }

    /// The motion as a scara-core [`Motion`], borrowing the numbers.
    ///
    /// # Errors
    /// None in practice: the numbers were checked when the motion was made,
    /// and the core checks them again.
    pub fn view(&self) -> Result<MotionView<'_>> {
        Ok(match &self.kind {
            Kind::ConstantAcceleration { q0, qd0, qdd } => {
                MotionView::ConstantAcceleration(ConstantAcceleration::new(q0, qd0, qdd)?)
            }
            Kind::Waypoints { interpolation, dof, times, q, qd, qdd } => {
                MotionView::Waypoints(Waypoints::new(*interpolation, *dof, times, q, qd, qdd)?)
            }
            Kind::Samples { fitted, .. } => MotionView::Samples(fitted),
        })
    }

    /// The motion as a boxed scara-core [`Motion`] (see [`MotionSpec::view`]).
    ///
    /// # Errors
    /// As [`MotionSpec::view`].
    pub fn build(&self) -> Result<Box<dyn Motion + '_>> {
        Ok(Box::new(self.view()?))
    }

    /// Runs `f` with the scara-core motion (see [`MotionSpec::view`]).
    ///
    /// # Errors
    /// As [`MotionSpec::view`], or `f`'s.
    pub fn with<R>(&self, f: impl FnOnce(&dyn Motion) -> Result<R>) -> Result<R> {
        f(&self.view()?)
    }

    /// q, q̇ and q̈ at each of `times` (s), one row of dof values per time.
    ///
    /// # Errors
    /// As [`sample_rows`].
    pub fn sample_rows(&self, times: &[f64]) -> Result<(Vec<f64>, Vec<f64>, Vec<f64>)> {
        let motion = self.view()?;
        sample_rows(self.dof(), times, |t, q, qd, qdd| motion.sample(t, q, qd, qdd))
    }

    /// [`MotionSpec::sample_rows`] into rows the caller allocated.
    ///
    /// # Errors
    /// As [`sample_rows_into`].
    pub fn sample_rows_into(&self, times: &[f64], q: &mut [f64], qd: &mut [f64], qdd: &mut [f64]) -> Result<()> {
        let motion = self.view()?;
        sample_rows_into(self.dof(), times, q, qd, qdd, |t, q, qd, qdd| motion.sample(t, q, qd, qdd))
    }
}

/// q, q̇ and q̈ of `dof` joints at each of `times` (s), one row per time, from
/// `sample(t, q, q̇, q̈)`, which fills one row.
///
/// # Errors
/// [`Error::NonFinite`] (of [`Quantity::Time`]) when a time is not finite,
/// and of the joint and quantity that overflowed at a time far out.
pub fn sample_rows(
    dof: usize,
    times: &[f64],
    sample: impl FnMut(f64, &mut [f64], &mut [f64], &mut [f64]),
) -> Result<(Vec<f64>, Vec<f64>, Vec<f64>)> {
    let values = times.len() * dof;
    let (mut q, mut qd, mut qdd) = (vec![0.0; values], vec![0.0; values], vec![0.0; values]);
    sample_rows_into(dof, times, &mut q, &mut qd, &mut qdd, sample)?;
    Ok((q, qd, qdd))
}

/// [`sample_rows`] into rows the caller allocated, each `times.len() · dof`
/// values (so that a caller may allocate them fallibly, or sample a long
/// series in blocks).
///
/// # Errors
/// As [`sample_rows`]; [`Error::DimensionMismatch`] for rows of another length.
pub fn sample_rows_into(
    dof: usize,
    times: &[f64],
    q: &mut [f64],
    qd: &mut [f64],
    qdd: &mut [f64],
    mut sample: impl FnMut(f64, &mut [f64], &mut [f64], &mut [f64]),
) -> Result<()> {
    if times.iter().any(|t| !t.is_finite()) {
        return Err(Error::NonFinite { joint: None, quantity: Quantity::Time });
    }
    let values = times.len() * dof;
    for (quantity, rows) in [(Quantity::Position, &*q), (Quantity::Velocity, &*qd), (Quantity::Acceleration, &*qdd)] {
        if rows.len() != values {
            return Err(Error::DimensionMismatch { quantity, expected: values, found: rows.len() });
        }
    }
    for (k, &t) in times.iter().enumerate() {
        let at = k * dof..(k + 1) * dof;
        sample(t, &mut q[at.clone()], &mut qd[at.clone()], &mut qdd[at]);
    }
    // A finite time far out can still overflow q = q₀ + q̇₀t + q̈t²/2.
    check_finite_output(Quantity::Position, q, dof)?;
    check_finite_output(Quantity::Velocity, qd, dof)?;
    check_finite_output(Quantity::Acceleration, qdd, dof)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Three waypoints of two joints.
    fn times() -> Vec<f64> {
        vec![0.0, 0.5, 1.5]
    }

    fn q() -> Vec<f64> {
        vec![0.0, 1.0, 0.5, -1.0, 2.0, 0.0]
    }

    #[test]
    fn constant_acceleration_checks_lengths_and_numbers() {
        let err = MotionSpec::constant_acceleration(vec![0.0, 0.0], vec![0.0], vec![0.0, 0.0]).unwrap_err();
        assert_eq!(err, Error::DimensionMismatch { quantity: Quantity::Velocity, expected: 2, found: 1 });
        let err = MotionSpec::constant_acceleration(vec![0.0], vec![0.0], vec![f64::NAN]).unwrap_err();
        assert_eq!(err, Error::NonFinite { joint: None, quantity: Quantity::Acceleration });
        let m = MotionSpec::constant_acceleration(vec![1.0], vec![2.0], vec![4.0]).unwrap();
        assert_eq!((m.kind_name(), m.dof(), m.end_time(), m.times()), ("constant-acceleration", 1, None, None));
        // q = 1 + 2t + 2t², q̇ = 2 + 4t at t = 0.5.
        assert_eq!(m.sample_rows(&[0.5]).unwrap(), (vec![2.5], vec![4.0], vec![4.0]));
    }

    #[test]
    fn waypoints_check_times_and_rows() {
        let quintic = |times: Vec<f64>, q: Vec<f64>| {
            MotionSpec::waypoints(Interpolation::Quintic, 2, times, q, None, None).map_err(Error::from)
        };
        assert_eq!(quintic(vec![0.0, 1.0, 1.0], q()).unwrap_err(), Error::TimesNotIncreasing { index: 2 });
        assert_eq!(quintic(vec![0.0, 2.0, 1.0], q()).unwrap_err(), Error::TimesNotIncreasing { index: 2 });
        assert_eq!(
            quintic(vec![0.0], vec![0.0, 0.0]).unwrap_err(),
            Error::DimensionMismatch { quantity: Quantity::Time, expected: 2, found: 1 }
        );
        assert_eq!(
            quintic(times(), vec![0.0; 5]).unwrap_err(),
            Error::DimensionMismatch { quantity: Quantity::Position, expected: 6, found: 5 }
        );
        let short_qd = MotionSpec::waypoints(Interpolation::Cubic, 2, times(), q(), Some(vec![0.0; 4]), None);
        assert_eq!(
            Error::from(short_qd.unwrap_err()),
            Error::DimensionMismatch { quantity: Quantity::Velocity, expected: 6, found: 4 }
        );
        let nan_qdd = MotionSpec::waypoints(Interpolation::Quintic, 2, times(), q(), None, Some(vec![f64::NAN; 6]));
        assert_eq!(
            Error::from(nan_qdd.unwrap_err()),
            Error::NonFinite { joint: None, quantity: Quantity::Acceleration }
        );
    }

    #[test]
    fn an_overflow_between_knots_is_located() {
        // Finite numbers, knots 1e-300 s apart: the polynomial between the first two overflows.
        let close = MotionSpec::waypoints(Interpolation::Quintic, 2, vec![0.0, 1e-300, 1.0], q(), None, None);
        let Err(MotionFault::Overflow(o)) = close else { panic!("not an overflow: {close:?}") };
        assert_eq!((o.span, o.joint), ((0, 1), 0));
        let err = Error::from(MotionFault::Overflow(o));
        assert_eq!(err, Error::NonFinite { joint: Some(0), quantity: o.quantity });
        // Far enough apart, the same numbers make a motion.
        assert!(MotionSpec::waypoints(Interpolation::Quintic, 2, times(), q(), None, None).is_ok());
    }

    #[test]
    fn waypoints_default_to_rest_and_pass_through_their_positions() {
        let m = MotionSpec::waypoints(Interpolation::Quintic, 2, times(), q(), None, None).unwrap();
        assert_eq!((m.kind_name(), m.dof(), m.end_time()), ("quintic", 2, Some(1.5)));
        assert_eq!(m.interpolation(), Some(Interpolation::Quintic));
        let MotionNumbers::Waypoints { qd, qdd, .. } = m.numbers() else { panic!("not waypoints") };
        assert_eq!((qd, qdd), (&[0.0; 6][..], &[0.0; 6][..]));
        let (q, qd, qdd) = m.sample_rows(&times()).unwrap();
        assert_eq!(q, self::q());
        assert!(qd.iter().chain(&qdd).all(|x| x.abs() < 1e-12));
        let cubic = MotionSpec::waypoints(Interpolation::Cubic, 2, times(), self::q(), None, None).unwrap();
        assert_eq!(cubic.kind_name(), "cubic");
    }

    #[test]
    fn samples_are_fitted_once_when_made() {
        let (t, q) = (vec![0.0, 0.1, 0.3, 0.4], vec![0.0, 1.0, 0.2, 0.5, 0.1, 0.0, 0.3, -0.5]);
        let qd = Some(vec![1.0, 0.0, 0.5, 0.5, 0.0, 1.0, -1.0, 0.0]);
        let m = MotionSpec::samples(2, t.clone(), q.clone(), qd.clone(), None).unwrap();
        let core = SampledMotion::new(2, t.clone(), q.clone(), qd.clone(), None).unwrap();
        assert_eq!(m.fitted(), Some(&core));
        // The motion in hand is that fit, not a new one.
        assert!(matches!(m.view().unwrap(), MotionView::Samples(fit) if std::ptr::eq(fit, m.fitted().unwrap())));
        let at = [-0.1, 0.0, 0.05, 0.2, 0.37, 0.4, 1.0];
        let (mut q1, mut qd1, mut qdd1) = ([0.0; 2], [0.0; 2], [0.0; 2]);
        let (rows_q, rows_qd, rows_qdd) = m.sample_rows(&at).unwrap();
        for (k, &time) in at.iter().enumerate() {
            core.sample(time, &mut q1, &mut qd1, &mut qdd1);
            assert_eq!(&rows_q[2 * k..2 * k + 2], &q1);
            assert_eq!(&rows_qd[2 * k..2 * k + 2], &qd1);
            assert_eq!(&rows_qdd[2 * k..2 * k + 2], &qdd1);
        }
        // The numbers given are kept as given.
        assert_eq!(m.numbers(), MotionNumbers::Samples { times: &t, q: &q, qd: qd.as_deref(), qdd: None });
        assert_eq!((m.kind_name(), m.dof(), m.end_time()), ("samples", 2, Some(0.4)));
        assert_eq!(
            Error::from(MotionSpec::samples(2, vec![0.0, 0.0], vec![0.0; 4], None, None).unwrap_err()),
            Error::TimesNotIncreasing { index: 1 }
        );
    }

    #[test]
    fn sampling_refuses_a_time_that_is_not_finite() {
        let m = MotionSpec::constant_acceleration(vec![0.0], vec![0.0], vec![0.0]).unwrap();
        let err = m.sample_rows(&[0.0, f64::INFINITY]).unwrap_err();
        assert_eq!(err, Error::NonFinite { joint: None, quantity: Quantity::Time });
        assert_eq!(err.to_string(), "t is not a finite number");
    }

    #[test]
    fn every_view_is_the_same_motion() {
        let m = MotionSpec::waypoints(Interpolation::Cubic, 2, times(), q(), None, None).unwrap();
        let boxed = m.build().unwrap();
        let (mut a, mut b) = ([[0.0; 2]; 3], [[0.0; 2]; 3]);
        let [qa, qda, qdda] = &mut a;
        boxed.sample(0.7, qa, qda, qdda);
        m.with(|motion| {
            let [qb, qdb, qddb] = &mut b;
            motion.sample(0.7, qb, qdb, qddb);
            Ok(())
        })
        .unwrap();
        assert_eq!(a, b);
        assert_eq!(m.sample_rows(&[0.7]).unwrap(), (a[0].to_vec(), a[1].to_vec(), a[2].to_vec()));
    }
}
