//! Exciting trajectories: a finite Fourier series per joint (Swevers, Ganseman,
//! De Schutter and Van Brussel 1997),
//!
//! q_j(t) = q0_j + Σₖ₌₁ᴴ aⱼₖ/(kω) sin(kωt) − bⱼₖ/(kω) cos(kωt),  ω = 2π/period,
//!
//! periodic, so it can be repeated and averaged. Its coefficients are chosen
//! to minimise the condition number of the base regressor stacked over one
//! period: a random search (seeded), then a (1+1) evolution strategy with
//! the 1/5 success rule. Every candidate is made feasible by construction:
//! each joint's oscillation is scaled to the largest amplitude that keeps
//! it within 95 % of its position range and of its speed and acceleration
//! limits on the grid, and centred in its range.
//!
//! Limits: a joint's position limits and velocity limit where the robot has
//! them; otherwise (and the acceleration, which robot files do not give)
//! the defaults of [`ExcitationLimits::of`]: ±π rad or ±0.2 m, 2 rad/s or
//! 0.5 m/s, 10 rad/s² or 2 m/s².

use std::f64::consts::PI;

use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use scara_core::motion::Interpolation;
use scara_core::nalgebra::DMatrix;
use scara_core::{JointType, Robot, State, Workspace};
use scara_io::MotionSpec;

use crate::base::BaseParameters;
use crate::error::{IdentifyError, Result};
use crate::interrupt::check;

/// The limits an exciting motion keeps to, per joint.
#[derive(Clone, Debug, PartialEq)]
pub struct ExcitationLimits {
    /// Lower and upper position, rad or m.
    pub position: Vec<[f64; 2]>,
    /// Largest speed.
    pub velocity: Vec<f64>,
    /// Largest acceleration.
    pub acceleration: Vec<f64>,
}

impl ExcitationLimits {
    /// The robot's limits where it has them, else the module's defaults.
    pub fn of<const N: usize>(robot: &Robot<N>) -> Self {
        let mut limits = ExcitationLimits { position: vec![], velocity: vec![], acceleration: vec![] };
        for joint in robot.joints() {
            let (range, speed, acceleration) = match joint.kind {
                JointType::Revolute => ([-PI, PI], 2.0, 10.0),
                JointType::Prismatic => ([-0.2, 0.2], 0.5, 2.0),
            };
            let [lo, hi] = joint.limits.position.unwrap_or(range);
            let lo = if lo.is_finite() { lo } else { range[0].max(hi - (range[1] - range[0])) };
            let hi = if hi.is_finite() { hi } else { range[1].min(lo + (range[1] - range[0])).max(lo) };
            limits.position.push([lo, hi]);
            limits.velocity.push(joint.limits.velocity.filter(|v| v.is_finite() && *v > 0.0).unwrap_or(speed));
            limits.acceleration.push(acceleration);
        }
        limits
    }

    fn check(&self, dof: usize) -> Result<()> {
        let fault = |what: String| Err(IdentifyError::Excitation { what });
        if self.position.len() != dof || self.velocity.len() != dof || self.acceleration.len() != dof {
            return fault(format!("limits must be given for each of the {dof} joints"));
        }
        for j in 0..dof {
            let [lo, hi] = self.position[j];
            if !(lo.is_finite() && hi.is_finite() && hi > lo) {
                return fault(format!("joint {} has no room to move: position limits [{lo}, {hi}]", j + 1));
            }
            for (what, v) in [("velocity", self.velocity[j]), ("acceleration", self.acceleration[j])] {
                if !(v.is_finite() && v > 0.0) {
                    return fault(format!("joint {}'s {what} limit is {v}, it must be positive", j + 1));
                }
            }
        }
        Ok(())
    }
}

/// A finite Fourier series per joint, within limits.
#[derive(Clone, Debug, PartialEq)]
pub struct Excitation {
    /// Period, s.
    pub period: f64,
    /// Harmonics H.
    pub harmonics: usize,
    /// q0 per joint.
    pub offsets: Vec<f64>,
    /// aⱼₖ, row-major dof × H.
    pub sine: Vec<f64>,
    /// bⱼₖ, row-major dof × H.
    pub cosine: Vec<f64>,
    /// The condition number of the base regressor stacked over one period.
    pub condition_number: f64,
}

impl Excitation {
    /// Joints.
    pub fn dof(&self) -> usize {
        self.offsets.len()
    }

    /// q, q̇, q̈ at time `t` into the three slices (dof each).
    pub fn sample(&self, t: f64, q: &mut [f64], qd: &mut [f64], qdd: &mut [f64]) {
        let w = 2.0 * PI / self.period;
        let h = self.harmonics;
        for j in 0..self.dof() {
            let (mut p, mut v, mut a) = (self.offsets[j], 0.0, 0.0);
            for k in 1..=h {
                let (s, c) = (k as f64 * w * t).sin_cos();
                let (ak, bk, kw) = (self.sine[j * h + k - 1], self.cosine[j * h + k - 1], k as f64 * w);
                p += ak / kw * s - bk / kw * c;
                v += ak * c + bk * s;
                a += -ak * kw * s + bk * kw * c;
            }
            (q[j], qd[j], qdd[j]) = (p, v, a);
        }
    }

    /// The motion sampled every `step` s over one period (both ends), as
    /// quintic waypoints through q, q̇, q̈: a motion `simulate` runs.
    ///
    /// # Errors
    /// [`IdentifyError::Excitation`] for a step that is not positive or that
    /// makes more than [`MAX_WAYPOINTS`] waypoints.
    pub fn motion(&self, step: f64) -> Result<MotionSpec> {
        let n = (self.period / step).ceil().max(2.0);
        if !(step > 0.0 && n < MAX_WAYPOINTS as f64) {
            return Err(IdentifyError::Excitation {
                what: format!(
                    "a period of {} s every {} s makes {n:.3e} waypoints, more than the {MAX_WAYPOINTS} a motion \
                     may have: use a longer step",
                    scara_core::Seconds(self.period),
                    scara_core::Seconds(step)
                ),
            });
        }
        let n = n as usize;
        let dof = self.dof();
        let times: Vec<f64> = (0..=n).map(|k| self.period * k as f64 / n as f64).collect();
        let (q, qd, qdd) = scara_io::sample_rows(dof, &times, |t, q, qd, qdd| self.sample(t, q, qd, qdd))?;
        Ok(MotionSpec::waypoints(Interpolation::Quintic, dof, times, q, Some(qd), Some(qdd))
            .map_err(scara_core::Error::from)?)
    }
}

/// The most waypoints [`Excitation::motion`] makes: 100 s at 1 ms.
pub const MAX_WAYPOINTS: usize = 100_000;

/// The most work [`excitation`] does, in evaluations × grid points × joints
/// × base parameters² (the stacked regressor's normal matrix): about ten
/// seconds of one core. The Puma 560's default search is 1.3·10⁹.
pub const EXCITATION_WORK: f64 = 2e10;

/// Grid points per period at which the limits and the condition number are evaluated.
fn grid(harmonics: usize) -> usize {
    (40 * harmonics).max(200)
}

/// Makes a candidate feasible: scales each joint's coefficients and sets its offset.
fn fit_to_limits(e: &mut Excitation, limits: &ExcitationLimits) {
    let (dof, m) = (e.dof(), grid(e.harmonics));
    e.offsets.iter_mut().for_each(|o| *o = 0.0);
    let (mut lo, mut hi) = (vec![f64::INFINITY; dof], vec![f64::NEG_INFINITY; dof]);
    let (mut v, mut a) = (vec![0.0_f64; dof], vec![0.0_f64; dof]);
    let (mut q, mut qd, mut qdd) = (vec![0.0; dof], vec![0.0; dof], vec![0.0; dof]);
    for k in 0..m {
        e.sample(e.period * k as f64 / m as f64, &mut q, &mut qd, &mut qdd);
        for j in 0..dof {
            (lo[j], hi[j]) = (lo[j].min(q[j]), hi[j].max(q[j]));
            (v[j], a[j]) = (v[j].max(qd[j].abs()), a[j].max(qdd[j].abs()));
        }
    }
    let h = e.harmonics;
    for j in 0..dof {
        let [pl, ph] = limits.position[j];
        let span = (hi[j] - lo[j]).max(1e-300);
        let scale = (0.95 * (ph - pl) / span)
            .min(0.95 * limits.velocity[j] / v[j].max(1e-300))
            .min(0.95 * limits.acceleration[j] / a[j].max(1e-300));
        for k in 0..h {
            e.sine[j * h + k] *= scale;
            e.cosine[j * h + k] *= scale;
        }
        e.offsets[j] = (pl + ph) / 2.0 - scale * (hi[j] + lo[j]) / 2.0;
    }
}

/// The condition number of the base regressor stacked over one period's grid.
fn condition<const N: usize>(
    robot: &Robot<N>,
    base: &BaseParameters,
    e: &Excitation,
    ws: &mut Workspace<N>,
) -> Result<f64> {
    let (dof, b, m) = (robot.dof(), base.len(), grid(e.harmonics));
    let mut full = DMatrix::zeros(dof, base.standard);
    let mut one = vec![0.0; dof * b];
    let mut w = DMatrix::zeros(m * dof, b);
    let (mut q, mut qd, mut qdd) = (vec![0.0; dof], vec![0.0; dof], vec![0.0; dof]);
    for k in 0..m {
        check()?;
        e.sample(e.period * k as f64 / m as f64, &mut q, &mut qd, &mut qdd);
        if base.regressor_into(robot, ws, &State::new(&q, &qd), &qdd, &mut full, &mut one).is_err() {
            return Ok(f64::INFINITY);
        }
        for j in 0..dof {
            for c in 0..b {
                w[(k * dof + j, c)] = one[j * b + c];
            }
        }
    }
    let e = w.tr_mul(&w).symmetric_eigenvalues();
    let c = (e.max() / e.min()).sqrt();
    Ok(if c.is_finite() && e.min() > 0.0 { c } else { f64::INFINITY })
}

fn normal(rng: &mut StdRng) -> f64 {
    let (u, v): (f64, f64) = (rng.random_range(f64::EPSILON..1.0), rng.random_range(0.0..1.0));
    (-2.0 * u.ln()).sqrt() * (2.0 * PI * v).cos()
}

/// An exciting motion of `robot` for its base parameters `base`: `period`
/// s, `harmonics` per joint, within `limits`, from `seed`, after about
/// `evaluations` evaluations of the condition number.
pub fn excitation<const N: usize>(
    robot: &Robot<N>,
    base: &BaseParameters,
    period: f64,
    harmonics: usize,
    seed: u64,
    limits: &ExcitationLimits,
    evaluations: usize,
) -> Result<Excitation> {
    let dof = robot.dof();
    if !(period.is_finite() && period > 0.0) {
        return Err(IdentifyError::Excitation { what: format!("the period must be positive, not {period}") });
    }
    if harmonics == 0 || harmonics > 50 {
        return Err(IdentifyError::Excitation { what: format!("harmonics must be 1 to 50, not {harmonics}") });
    }
    limits.check(dof)?;
    let work = evaluations as f64 * grid(harmonics) as f64 * dof as f64 * (base.len() as f64).powi(2);
    if work > EXCITATION_WORK {
        return Err(IdentifyError::Excitation {
            what: format!(
                "{evaluations} evaluations of {dof} joints and {} base parameters would be {work:.1e} units of work \
                 (evaluations × {} grid points × joints × parameters²), past the {EXCITATION_WORK:.0e} a search may \
                 take: ask for fewer evaluations or harmonics",
                base.len(),
                grid(harmonics)
            ),
        });
    }
    let mut rng = StdRng::seed_from_u64(seed);
    let mut ws = Workspace::new();
    let h = harmonics;
    let evaluate = |e: &mut Excitation, ws: &mut Workspace<N>| {
        fit_to_limits(e, limits);
        e.condition_number = condition(robot, base, e, ws)?;
        Ok::<f64, IdentifyError>(e.condition_number)
    };
    let random = |rng: &mut StdRng| {
        let coefficient = |rng: &mut StdRng, k: usize| rng.random_range(-1.0..1.0) / (k % h + 1) as f64;
        Excitation {
            period,
            harmonics,
            offsets: vec![0.0; dof],
            sine: (0..dof * h).map(|k| coefficient(rng, k)).collect(),
            cosine: (0..dof * h).map(|k| coefficient(rng, k)).collect(),
            condition_number: f64::INFINITY,
        }
    };
    let searched = (evaluations / 4).max(1);
    let mut best = random(&mut rng);
    evaluate(&mut best, &mut ws)?;
    for _ in 1..searched {
        let mut candidate = random(&mut rng);
        if evaluate(&mut candidate, &mut ws)? < best.condition_number {
            best = candidate;
        }
    }
    let mut sigma = 0.3;
    for _ in searched..evaluations {
        let mut candidate = best.clone();
        for x in candidate.sine.iter_mut().chain(candidate.cosine.iter_mut()) {
            *x += sigma * x.abs().max(0.05) * normal(&mut rng);
        }
        if evaluate(&mut candidate, &mut ws)? < best.condition_number {
            best = candidate;
            sigma *= 1.5;
        } else {
            sigma *= 1.5_f64.powf(-0.25);
        }
        sigma = sigma.clamp(1e-3, 1.0);
    }
    if !best.condition_number.is_finite() {
        return Err(IdentifyError::Excitation {
            what: "no motion within the limits excites every base parameter".to_string(),
        });
    }
    Ok(best)
}
