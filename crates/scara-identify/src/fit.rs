//! Least squares of the base parameters on measured torques, and a
//! physically consistent robot that reproduces them.
//!
//! With W the base regressor stacked over the samples, τ = W β + ε:
//!
//! - ordinary least squares (OLS): β̂ = (WᵀW)⁻¹ Wᵀτ, σ² = ‖τ − Wβ̂‖²/(r − b)
//!   over r equations, cov β̂ = σ² (WᵀW)⁻¹;
//! - weighted least squares (WLS): each joint's equations weighted by wⱼ,
//!   by default 1/σⱼ² from the OLS residuals of joint j (Gautier and
//!   Poignet 2001), σⱼ floored at the data's rounding ([`NOISE_FLOOR`]) so
//!   that noise-free data are weighted equally; given weights within
//!   [`MAX_WEIGHT_RATIO`] of each other; the covariance is that of OLS on
//!   the weighted equations.
//!
//! Data are refused only by the rank rule that chose the base parameters
//! ([`RANK_TOLERANCE`]); a combination excited below [`WEAKLY_IDENTIFIED`]
//! is kept and warned of.
//!
//! The normal equations are accumulated joint by joint over blocks of
//! samples (one pass, no r × b matrix in memory), then solved in the
//! columns scaled to unit norm by a symmetric eigendecomposition, which also
//! gives the condition number of the stacked regressor.

use scara_core::nalgebra::{DMatrix, DVector, Matrix4, SymmetricEigen};
use scara_core::regressor::{link_from_parameters, link_parameters, LINK_PARAMETERS};
use scara_core::{parameter_count, parameters, Drive, Friction, JointFriction, Robot, State, Workspace};

use crate::base::{BaseParameters, RANK_TOLERANCE};
use crate::error::{IdentifyError, Result};
use crate::interrupt::check;

/// Samples of a motion and the torques measured along it, row-major: one
/// row of dof values per sample.
#[derive(Clone, Copy, Debug)]
pub struct Data<'a> {
    /// Positions.
    pub q: &'a [f64],
    /// Velocities.
    pub qd: &'a [f64],
    /// Accelerations.
    pub qdd: &'a [f64],
    /// Measured joint torques and forces.
    pub tau: &'a [f64],
}

impl Data<'_> {
    /// The number of samples, after checking every array (lengths, finite
    /// numbers; `joint_names` name the joint at fault).
    pub fn check(&self, dof: usize, joint_names: &[String]) -> Result<usize> {
        let samples = self.q.len() / dof.max(1);
        for (what, values) in [("q", self.q), ("qd", self.qd), ("qdd", self.qdd), ("tau", self.tau)] {
            if values.len() != samples * dof {
                return Err(IdentifyError::Length { what, expected: samples * dof, found: values.len(), samples, dof });
            }
            if let Some(at) = values.iter().position(|v| !v.is_finite()) {
                let joint = joint_name(joint_names, at % dof);
                return Err(IdentifyError::NonFinite { what, sample: at / dof, joint, value: values[at] });
            }
        }
        Ok(samples)
    }
}

/// Joint `j`'s name for messages, or its 1-based number where none is given.
fn joint_name(joint_names: &[String], j: usize) -> String {
    joint_names.get(j).cloned().unwrap_or_else(|| format!("{}", j + 1))
}

/// How the joints' equations are weighted.
#[derive(Clone, Debug, PartialEq)]
pub enum Weights {
    /// Ordinary least squares.
    None,
    /// 1/σⱼ² from a first, ordinary pass's residuals.
    Auto,
    /// One weight per joint.
    Given(Vec<f64>),
}

/// The normal equations of each joint: Σ Wⱼᵀ Wⱼ, Σ Wⱼᵀ τⱼ, Σ τⱼ².
struct Normal {
    a: Vec<DMatrix<f64>>,
    g: Vec<DVector<f64>>,
    tt: Vec<f64>,
}

/// What overflowed when finite data give a regressor that is not.
const OVERFLOW: &str = "the regressor (its products of q̇ and q̈ overflow)";

/// Samples per block of the accumulation.
const BLOCK: usize = 512;

fn accumulate<const N: usize>(
    robot: &Robot<N>,
    base: &BaseParameters,
    data: &Data<'_>,
    joint_names: &[String],
) -> Result<Normal> {
    let (dof, b) = (robot.dof(), base.len());
    let mut normal = Normal { a: vec![DMatrix::zeros(b, b); dof], g: vec![DVector::zeros(b); dof], tt: vec![0.0; dof] };
    // Per joint, a block of b × samples (the regressor's rows as columns,
    // contiguous) and its torques; Aⱼ += Wⱼ Wⱼᵀ by a matrix product.
    let mut blocks = vec![DMatrix::zeros(b, BLOCK); dof];
    let mut torques = vec![DVector::zeros(BLOCK); dof];
    // The block's first sample and how many it holds.
    let (mut first, mut n) = (0, 0);
    let add_block = |normal: &mut Normal, blocks: &[DMatrix<f64>], torques: &[DVector<f64>], first, n| {
        for j in 0..dof {
            let (w, t) = (blocks[j].columns(0, n), torques[j].rows(0, n));
            let wt = w.transpose();
            normal.a[j].gemm(1.0, &w, &wt, 1.0);
            normal.g[j].gemv(1.0, &w, &t, 1.0);
            normal.tt[j] += t.norm_squared();
            if let Some(&value) = normal.a[j].iter().find(|v| !v.is_finite()) {
                let joint = joint_name(joint_names, j);
                let what = "WᵀW, the regressor's squares summed over the block of samples from this one,";
                return Err(IdentifyError::NonFinite { what, sample: first, joint, value });
            }
        }
        Ok(())
    };
    each_sample(robot, base, [data.q, data.qd, data.qdd], joint_names, |k, w| {
        for j in 0..dof {
            blocks[j].column_mut(n).copy_from_slice(&w[j * b..(j + 1) * b]);
            torques[j][n] = data.tau[k * dof + j];
        }
        n += 1;
        if n == BLOCK {
            add_block(&mut normal, &blocks, &torques, first, n)?;
            (first, n) = (k + 1, 0);
        }
        Ok(())
    })?;
    if n > 0 {
        add_block(&mut normal, &blocks, &torques, first, n)?;
    }
    Ok(normal)
}

/// The result of an identification.
#[derive(Clone, Debug)]
pub struct Identification {
    /// The base parameters' estimates β̂.
    pub estimates: Vec<f64>,
    /// Their standard deviations.
    pub std_devs: Vec<f64>,
    /// Their covariance, b × b.
    pub covariance: DMatrix<f64>,
    /// The residual RMS of each joint, N·m or N.
    pub residual_rms: Vec<f64>,
    /// The condition number of the stacked base regressor (its columns as they are).
    pub condition_number: f64,
    /// The weights of the joints' equations (all 1 for OLS).
    pub weights: Vec<f64>,
    /// The samples used.
    pub samples: usize,
    /// The base parameters (indices) weighing most in the directions the
    /// data excite weakly (see [`WEAKLY_IDENTIFIED`]).
    pub weakly_identified: Vec<usize>,
}

impl Identification {
    /// What a user should know of this fit of `base`: the weakly identified
    /// combinations with their standard deviations, and the standard
    /// parameters the torques cannot determine alone.
    pub fn warnings(&self, base: &BaseParameters, standard_names: &[String]) -> Vec<String> {
        let mut warnings: Vec<String> = self
            .weakly_identified
            .iter()
            .map(|&k| {
                format!(
                    "`{}` is weakly identified (the data excite it below {WEAKLY_IDENTIFIED:e} of the best-excited \
                     direction): {:.6e} ± {:.3e}; a more exciting motion determines it better",
                    base.names[k], self.estimates[k], self.std_devs[k]
                )
            })
            .collect();
        let undetermined = base.undetermined();
        if !undetermined.is_empty() {
            let list: Vec<&str> = undetermined.iter().map(|&c| standard_names[c].as_str()).collect();
            warnings.push(format!(
                "{} of the {} standard parameters are not determined by joint torques, only their combinations \
                 in the base parameters are: {}; an identified robot keeps the prior's values of them, moved only as \
                 the combinations require",
                undetermined.len(),
                base.standard,
                list.join(", ")
            ));
        }
        warnings
    }
}

/// A combination of base parameters whose relative singular value (of the
/// column-scaled regressor) is below this is weakly identified: kept, with
/// its standard deviation, and named in [`Identification::warnings`].
pub const WEAKLY_IDENTIFIED: f64 = 1e-4;

/// The largest ratio of two joints' weights. The normal equations sum the
/// joints' equations times their weights: past 10¹² the lighter joint's
/// share falls below the rounding of the heavier's in f64 (16 digits, and
/// the normal equations square the regressor's condition), and its torques
/// would silently stop counting.
pub const MAX_WEIGHT_RATIO: f64 = 1e12;

/// A solution of the weighted normal equations.
struct Solution {
    beta: DVector<f64>,
    inverse: DMatrix<f64>,
    /// Base parameters weighing most in each weakly identified direction.
    weak: Vec<usize>,
}

/// Below this relative singular value, the normal equations' eigenvalues
/// (accurate to about b·ε of the largest) no longer resolve a direction: it
/// is measured again on the data themselves, ‖W d‖² summed sample by sample.
const RESOLVED: f64 = 1e-6;

/// ‖W d‖² of each direction `d` (in the base parameters), each joint's
/// equations weighted by `weights`: one more pass over the samples.
fn squares_along<const N: usize>(
    robot: &Robot<N>,
    base: &BaseParameters,
    data: &Data<'_>,
    weights: &[f64],
    directions: &[DVector<f64>],
    joint_names: &[String],
) -> Result<Vec<f64>> {
    let b = base.len();
    let mut sums = vec![0.0; directions.len()];
    each_sample(robot, base, [data.q, data.qd, data.qdd], joint_names, |_, w| {
        for (j, weight) in weights.iter().enumerate() {
            let row = &w[j * b..(j + 1) * b];
            for (sum, d) in sums.iter_mut().zip(directions) {
                let along: f64 = row.iter().zip(d.iter()).map(|(r, x)| r * x).sum();
                *sum += weight * along * along;
            }
        }
        Ok(())
    })?;
    Ok(sums)
}

/// Calls `f(k, W)` with the base regressor W (dof × b, row-major) of each
/// sample k of a motion (row-major q, q̇, q̈), polling the interrupt hook;
/// a regressor that overflows is an error naming the sample and joint, and
/// an error of `f` stops the pass.
fn each_sample<const N: usize>(
    robot: &Robot<N>,
    base: &BaseParameters,
    [q, qd, qdd]: [&[f64]; 3],
    joint_names: &[String],
    mut f: impl FnMut(usize, &[f64]) -> Result<()>,
) -> Result<()> {
    let (dof, b) = (robot.dof(), base.len());
    let mut ws = Workspace::new();
    let mut full = DMatrix::zeros(dof, base.standard);
    let mut one = vec![0.0; dof * b];
    for k in 0..q.len() / dof.max(1) {
        check()?;
        let at = k * dof..(k + 1) * dof;
        base.regressor_into(
            robot,
            &mut ws,
            &State::new(&q[at.clone()], &qd[at.clone()]),
            &qdd[at],
            &mut full,
            &mut one,
        )?;
        if let Some(at) = one.iter().position(|v| !v.is_finite()) {
            let joint = joint_name(joint_names, at / b.max(1));
            return Err(IdentifyError::NonFinite { what: OVERFLOW, sample: k, joint, value: one[at] });
        }
        f(k, &one)?;
    }
    Ok(())
}

/// ‖W d‖² of directions d, measured on the data (see [`squares_along`]).
type Measure<'a> = dyn FnMut(&[DVector<f64>]) -> Result<Vec<f64>> + 'a;

/// Solves the weighted normal equations; the rank check names a base
/// parameter. `measure` gives ‖W d‖² of directions the normal equations
/// cannot resolve (see [`RESOLVED`]).
fn solve(normal: &Normal, weights: &[f64], names: &[String], measure: &mut Measure<'_>) -> Result<Solution> {
    let b = names.len();
    let mut a = DMatrix::zeros(b, b);
    let mut g = DVector::zeros(b);
    for (j, w) in weights.iter().enumerate() {
        a += &normal.a[j] * *w;
        g += &normal.g[j] * *w;
    }
    let d: Vec<f64> = (0..b).map(|k| if a[(k, k)] > 0.0 { 1.0 / a[(k, k)].sqrt() } else { 0.0 }).collect();
    let scaled = DMatrix::from_fn(b, b, |r, c| a[(r, c)] * d[r] * d[c]);
    let mut eigen = SymmetricEigen::new(scaled);
    let largest = eigen.eigenvalues.max();
    if largest.is_finite() && !d.contains(&0.0) {
        let unresolved: Vec<usize> = (0..b)
            .filter(|&k| eigen.eigenvalues[k].is_nan() || eigen.eigenvalues[k] <= RESOLVED * RESOLVED * largest)
            .collect();
        if !unresolved.is_empty() {
            let directions: Vec<DVector<f64>> =
                unresolved.iter().map(|&k| DVector::from_fn(b, |r, _| eigen.eigenvectors[(r, k)] * d[r])).collect();
            for (&k, measured) in unresolved.iter().zip(measure(&directions)?) {
                eigen.eigenvalues[k] = measured;
            }
        }
    }
    let smallest = eigen.eigenvalues.min();
    let condition = (largest / smallest.max(0.0)).sqrt();
    // The eigenvalues of the normal equations are the squared singular values.
    let relative = |l: f64| (l.max(0.0) / largest).sqrt();
    if smallest.is_nan() || relative(smallest) <= RANK_TOLERANCE || d.contains(&0.0) {
        let weakest = eigen.eigenvalues.imin();
        let v = eigen.eigenvectors.column(weakest);
        let parameter = names[v.iamax()].clone();
        return Err(IdentifyError::RankDeficient { parameter, condition, tolerance: RANK_TOLERANCE });
    }
    let mut weak: Vec<usize> = (0..b)
        .filter(|&k| relative(eigen.eigenvalues[k]) < WEAKLY_IDENTIFIED)
        .map(|k| eigen.eigenvectors.column(k).iamax())
        .collect();
    weak.sort_unstable();
    weak.dedup();
    let inverse_scaled = &eigen.eigenvectors
        * DMatrix::from_diagonal(&eigen.eigenvalues.map(|l| 1.0 / l))
        * eigen.eigenvectors.transpose();
    let inverse = DMatrix::from_fn(b, b, |r, c| inverse_scaled[(r, c)] * d[r] * d[c]);
    let beta = &inverse * g;
    Ok(Solution { beta, inverse, weak })
}

/// Given weights checked (one positive finite number per joint, within
/// [`MAX_WEIGHT_RATIO`] of each other) and scaled so that the largest is 1:
/// the estimates and covariance do not depend on their scale.
fn given_weights(w: &[f64], dof: usize, joint_names: &[String]) -> Result<Vec<f64>> {
    if w.len() != dof {
        return Err(IdentifyError::Weights { dof, what: format!("{} given", w.len()) });
    }
    if let Some(j) = w.iter().position(|x| !(x.is_finite() && *x > 0.0)) {
        let joint = joint_name(joint_names, j);
        return Err(IdentifyError::Weights {
            dof,
            what: format!("joint {joint}'s {} is not positive and finite", w[j]),
        });
    }
    let (heaviest, lightest) = (argmax(w), argmax(&w.iter().map(|x| -x).collect::<Vec<_>>()));
    if w[heaviest] / w[lightest] > MAX_WEIGHT_RATIO {
        return Err(IdentifyError::Weights {
            dof,
            what: format!(
                "joint {}'s weight {:e} is {:.3e} times lighter than joint {}'s {:e}, past the ratio of \
                 {MAX_WEIGHT_RATIO:e} that f64 carries (its equations would be lost to rounding)",
                joint_name(joint_names, lightest),
                w[lightest],
                w[heaviest] / w[lightest],
                joint_name(joint_names, heaviest),
                w[heaviest]
            ),
        });
    }
    Ok(w.iter().map(|x| x / w[heaviest]).collect())
}

/// The index of the largest value.
fn argmax(values: &[f64]) -> usize {
    (0..values.len()).fold(0, |best, k| if values[k] > values[best] { k } else { best })
}

/// Each joint's torque below this fraction of the largest joint's RMS torque
/// is rounding of the data, not noise: the floor of σⱼ in automatic weights,
/// so that noise-free data (residuals of 10⁻¹⁵) are weighted equally, as by
/// ordinary least squares, rather than by the inverse of rounding.
pub const NOISE_FLOOR: f64 = 1e-9;

/// 1/σⱼ² of each joint from its residual sum of squares `rss` and its share
/// `per_joint` of the degrees of freedom, σⱼ floored at [`NOISE_FLOOR`] of the
/// largest RMS torque and σⱼ² at 1/[`MAX_WEIGHT_RATIO`] of the largest σ²;
/// scaled so that the largest weight is 1. All ones (ordinary least
/// squares) when every torque is zero.
fn auto_weights(rss: &[f64], per_joint: f64, torque_squares: &[f64], samples: usize) -> Vec<f64> {
    let variances: Vec<f64> = rss.iter().map(|r| r / per_joint).collect();
    let largest_torque = torque_squares.iter().map(|t| t / samples.max(1) as f64).fold(0.0, f64::max);
    let largest = variances.iter().copied().fold(0.0, f64::max);
    let floor = (largest / MAX_WEIGHT_RATIO).max(NOISE_FLOOR * NOISE_FLOOR * largest_torque);
    if !(floor > 0.0 && floor.is_finite()) {
        return vec![1.0; rss.len()];
    }
    let least = variances.iter().map(|v| v.max(floor)).fold(f64::INFINITY, f64::min);
    variances.iter().map(|v| least / v.max(floor)).collect()
}

/// Each joint's residual sum of squares at β: τⱼᵀτⱼ − 2βᵀgⱼ + βᵀAⱼβ.
fn residuals(normal: &Normal, beta: &DVector<f64>) -> Vec<f64> {
    (0..normal.a.len())
        .map(|j| (normal.tt[j] - 2.0 * beta.dot(&normal.g[j]) + beta.dot(&(&normal.a[j] * beta))).max(0.0))
        .collect()
}

/// The condition number of the stacked base regressor, columns unscaled.
fn raw_condition(normal: &Normal) -> f64 {
    let a = normal.a.iter().fold(DMatrix::zeros(normal.a[0].nrows(), normal.a[0].ncols()), |s, a| s + a);
    let e = a.symmetric_eigenvalues();
    (e.max() / e.min().max(0.0)).sqrt()
}

/// Identifies the base parameters `base` of `robot` (whose kinematics are
/// used; its masses and inertias may be wrong) from `data`, weighted by
/// `weights`; `joint_names` name joints in errors.
pub fn identify<const N: usize>(
    robot: &Robot<N>,
    base: &BaseParameters,
    data: &Data<'_>,
    weights: &Weights,
    joint_names: &[String],
) -> Result<Identification> {
    let dof = robot.dof();
    let samples = data.check(dof, joint_names)?;
    let b = base.len();
    if samples * dof <= b {
        return Err(IdentifyError::TooShort { samples, dof, rows: samples * dof, parameters: b });
    }
    let given = match weights {
        Weights::Given(w) => Some(given_weights(w, dof, joint_names)?),
        _ => None,
    };
    let normal = accumulate(robot, base, data, joint_names)?;
    let ones = vec![1.0; dof];
    let measure = |w: &[f64], directions: &[DVector<f64>]| squares_along(robot, base, data, w, directions, joint_names);
    let mut solution = solve(&normal, &ones, &base.names, &mut |d| measure(&ones, d))?;
    let mut rss = residuals(&normal, &solution.beta);
    let free = (samples * dof - b) as f64;
    let weights = match (weights, given) {
        (_, Some(w)) => w,
        (Weights::Auto, _) => auto_weights(&rss, free / dof as f64, &normal.tt, samples),
        _ => ones,
    };
    if weights.iter().any(|&w| w != 1.0) {
        solution = solve(&normal, &weights, &base.names, &mut |d| measure(&weights, d))?;
        rss = residuals(&normal, &solution.beta);
    }
    let Solution { beta, inverse, weak } = solution;
    let weighted: f64 = rss.iter().zip(&weights).map(|(r, w)| r * w).sum();
    let sigma2 = weighted / free;
    let covariance = inverse * sigma2;
    let std_devs = (0..b).map(|k| covariance[(k, k)].max(0.0).sqrt()).collect();
    Ok(Identification {
        estimates: beta.as_slice().to_vec(),
        std_devs,
        covariance,
        residual_rms: rss.iter().map(|r| (r / samples as f64).sqrt()).collect(),
        condition_number: raw_condition(&normal),
        weights,
        samples,
        weakly_identified: weak,
    })
}

/// The RMS error of each joint (N·m or N) of the torques that base
/// parameters `estimates` predict along a second recording `data`, its
/// own validation of an identification.
pub fn validate<const N: usize>(
    robot: &Robot<N>,
    base: &BaseParameters,
    estimates: &[f64],
    data: &Data<'_>,
    joint_names: &[String],
) -> Result<Vec<f64>> {
    let dof = robot.dof();
    let samples = data.check(dof, joint_names)?;
    if samples == 0 {
        return Err(IdentifyError::NoSamples { what: "recording to validate on" });
    }
    let predicted = predicted(robot, base, estimates, [data.q, data.qd, data.qdd], joint_names)?;
    let mut squares = vec![0.0; dof];
    for (k, (p, t)) in predicted.iter().zip(data.tau).enumerate() {
        squares[k % dof] += (p - t).powi(2);
    }
    Ok(squares.iter().map(|s| (s / samples.max(1) as f64).sqrt()).collect())
}

/// Predicted torques (row-major, samples × dof) of identified base
/// parameters `estimates` along a motion.
pub fn predict<const N: usize>(
    robot: &Robot<N>,
    base: &BaseParameters,
    estimates: &[f64],
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
) -> Result<Vec<f64>> {
    predicted(robot, base, estimates, [q, qd, qdd], &[])
}

/// [`predict`], `joint_names` naming the joint of an overflow.
fn predicted<const N: usize>(
    robot: &Robot<N>,
    base: &BaseParameters,
    estimates: &[f64],
    [q, qd, qdd]: [&[f64]; 3],
    joint_names: &[String],
) -> Result<Vec<f64>> {
    let (dof, b) = (robot.dof(), base.len());
    let mut tau = vec![0.0; q.len()];
    each_sample(robot, base, [q, qd, qdd], joint_names, |k, w| {
        for (j, t) in tau[k * dof..(k + 1) * dof].iter_mut().enumerate() {
            *t = (0..b).map(|c| w[j * b + c] * estimates[c]).sum();
        }
        Ok(())
    })?;
    Ok(tau)
}

// ---------------------------------------------------------------------------
// A physically consistent robot.

/// Link parameters [m, h, I about the origin] → the entries of the
/// pseudo-inertia J = [[Σ, h], [hᵀ, m]], Σ = tr(I)/2·1 − I, scaled so that
/// the Euclidean norm of the entries is J's Frobenius norm.
fn to_pseudo(p: &[f64]) -> [f64; LINK_PARAMETERS] {
    let [m, hx, hy, hz, ixx, iyy, izz, ixy, ixz, iyz] = p.try_into().unwrap_or([0.0; LINK_PARAMETERS]);
    let s2 = std::f64::consts::SQRT_2;
    [
        (iyy + izz - ixx) / 2.0,
        (ixx + izz - iyy) / 2.0,
        (ixx + iyy - izz) / 2.0,
        -ixy * s2,
        -ixz * s2,
        -iyz * s2,
        hx * s2,
        hy * s2,
        hz * s2,
        m,
    ]
}

fn from_pseudo(z: &[f64]) -> [f64; LINK_PARAMETERS] {
    let s2 = std::f64::consts::SQRT_2;
    let (sxx, syy, szz) = (z[0], z[1], z[2]);
    [z[9], z[6] / s2, z[7] / s2, z[8] / s2, syy + szz, sxx + szz, sxx + syy, -z[3] / s2, -z[4] / s2, -z[5] / s2]
}

fn pseudo_matrix(z: &[f64]) -> Matrix4<f64> {
    let s2 = std::f64::consts::SQRT_2;
    let (xy, xz, yz, hx, hy, hz) = (z[3] / s2, z[4] / s2, z[5] / s2, z[6] / s2, z[7] / s2, z[8] / s2);
    Matrix4::new(z[0], xy, xz, hx, xy, z[1], yz, hy, xz, yz, z[2], hz, hx, hy, hz, z[9])
}

/// Projects a link's pseudo-inertia entries onto the positive semi-definite cone.
fn project_link(z: &mut [f64]) {
    let eigen = SymmetricEigen::new(pseudo_matrix(z));
    if eigen.eigenvalues.min() >= 0.0 {
        return;
    }
    let clipped = eigen.eigenvalues.map(|l| l.max(0.0));
    let j = eigen.eigenvectors * Matrix4::from_diagonal(&clipped) * eigen.eigenvectors.transpose();
    let s2 = std::f64::consts::SQRT_2;
    let entries = [j[(0, 0)], j[(1, 1)], j[(2, 2)], j[(0, 1)] * s2, j[(0, 2)] * s2, j[(1, 2)] * s2];
    z[..6].copy_from_slice(&entries);
    z[6..9].copy_from_slice(&[j[(0, 3)] * s2, j[(1, 3)] * s2, j[(2, 3)] * s2]);
    z[9] = j[(3, 3)];
}

/// The consistent set: every link's pseudo-inertia PSD, the drive parameters ≥ 0.
fn project_consistent(z: &mut [f64], dof: usize) {
    let (links, drives) = z.split_at_mut(LINK_PARAMETERS * dof);
    links.chunks_exact_mut(LINK_PARAMETERS).for_each(project_link);
    drives.iter_mut().for_each(|x| *x = x.max(0.0));
}

/// The standard parameters π nearest the prior `robot`'s (in the pseudo-inertia
/// entries' Euclidean norm, that is Σ‖Jᵢ − Jᵢ,prior‖²_F plus the drive
/// parameters' squares) among those that are physically consistent and
/// reproduce the base parameters `beta`: by Dykstra's alternating projections
/// onto the affine set {K π = β} and the consistent set (a product of PSD
/// cones and half-lines), which converge to that nearest point when the two
/// sets meet.
///
/// # Errors
/// [`IdentifyError::Inconsistent`] when, after the projections, a base
/// parameter is off by more than 3 standard deviations (`std_devs`) and
/// 10⁻⁶ of its size: no consistent robot reproduces `beta`.
pub fn consistent_parameters<const N: usize>(
    robot: &Robot<N>,
    base: &BaseParameters,
    beta: &[f64],
    std_devs: &[f64],
) -> Result<Vec<f64>> {
    let dof = robot.dof();
    let p = base.standard;
    let prior = parameters(robot, base.friction);
    let to_z = |pi: &[f64]| -> Vec<f64> {
        let mut z = Vec::with_capacity(p);
        for block in pi[..LINK_PARAMETERS * dof].chunks_exact(LINK_PARAMETERS) {
            z.extend(to_pseudo(block));
        }
        z.extend_from_slice(&pi[LINK_PARAMETERS * dof..]);
        z
    };
    let to_pi = |z: &[f64]| -> Vec<f64> {
        let mut pi = Vec::with_capacity(p);
        for block in z[..LINK_PARAMETERS * dof].chunks_exact(LINK_PARAMETERS) {
            pi.extend(from_pseudo(block));
        }
        pi.extend_from_slice(&z[LINK_PARAMETERS * dof..]);
        pi
    };
    // C = K M, M the map z → π (linear): its columns are π of unit z's.
    let mut m = DMatrix::zeros(p, p);
    for c in 0..p {
        let mut e = vec![0.0; p];
        e[c] = 1.0;
        m.set_column(c, &DVector::from_vec(to_pi(&e)));
    }
    let c = &base.regroup * m;
    let beta_v = DVector::from_column_slice(beta);
    // Projection onto {C z = β}: z − Cᵀ (C Cᵀ)⁻¹ (C z − β), by the
    // pseudo-inverse of C (rows scaled by β's standard deviations' sizes are
    // not needed: the projection is exact in z's metric).
    let pinv = c.clone().pseudo_inverse(1e-12).map_err(|_| IdentifyError::Inconsistent {
        parameter: base.names.first().cloned().unwrap_or_default(),
        mismatch: f64::NAN,
        sigmas: f64::NAN,
    })?;
    let project_affine = |z: &DVector<f64>| -> DVector<f64> { z - &pinv * (&c * z - &beta_v) };
    let mut y = DVector::from_vec(to_z(&prior));
    let (mut pa, mut pc) = (DVector::zeros(p), DVector::zeros(p));
    for _ in 0..20_000 {
        check()?;
        let a = project_affine(&(&y + &pa));
        pa = &y + &pa - &a;
        let mut next = &a + &pc;
        project_consistent(next.as_mut_slice(), dof);
        pc = &a + &pc - &next;
        let step = (&next - &y).norm();
        let gap = (&a - &next).norm();
        y = next;
        if gap <= 1e-12 * (1.0 + y.norm()) && step <= 1e-12 * (1.0 + y.norm()) {
            break;
        }
    }
    let pi = to_pi(y.as_slice());
    let reproduced = base.of(&pi);
    let mut worst: Option<(usize, f64, f64)> = None;
    for k in 0..base.len() {
        let mismatch = (reproduced[k] - beta[k]).abs();
        let allowed = (3.0 * std_devs.get(k).copied().unwrap_or(0.0)).max(1e-6 * beta[k].abs()).max(1e-9);
        if mismatch > allowed && worst.is_none_or(|(_, _, s)| mismatch / allowed > s) {
            worst = Some((k, mismatch, mismatch / allowed));
        }
    }
    if let Some((k, mismatch, _)) = worst {
        let sigma = std_devs.get(k).copied().unwrap_or(0.0);
        let sigmas = if sigma > 0.0 { mismatch / sigma } else { f64::INFINITY };
        return Err(IdentifyError::Inconsistent { parameter: base.names[k].clone(), mismatch, sigmas });
    }
    Ok(pi)
}

/// The robot of standard parameters `pi` with `robot`'s kinematics: each
/// link from its ten parameters (the payload, being in them, is removed);
/// with friction, each joint's symmetric viscous and Coulomb friction and
/// armature the identified totals, its drive's gear ratio kept and the
/// motor's own inertia and friction zero (they are in the totals); without,
/// the prior's friction kept and the armature the identified total.
pub fn robot_with_parameters<const N: usize>(robot: &Robot<N>, friction: Friction, pi: &[f64]) -> Result<Robot<N>> {
    let dof = robot.dof();
    if pi.len() != parameter_count(dof, friction) {
        return Err(scara_core::Error::DimensionMismatch {
            quantity: scara_core::Quantity::Output,
            expected: parameter_count(dof, friction),
            found: pi.len(),
        }
        .into());
    }
    let mut joints = robot.joints().to_vec();
    let drives = &pi[LINK_PARAMETERS * dof..];
    for (i, joint) in joints.iter_mut().enumerate() {
        let block: [f64; LINK_PARAMETERS] = pi[LINK_PARAMETERS * i..][..LINK_PARAMETERS].try_into().unwrap_or_default();
        let mut link = link_from_parameters(&block);
        // Rounding can leave a massless link's moments at −1e−18.
        link.mass = link.mass.max(0.0);
        joint.link = link;
        match friction {
            Friction::Included => {
                joint.friction = JointFriction::symmetric(drives[3 * i].max(0.0), drives[3 * i + 1].max(0.0));
                joint.armature = drives[3 * i + 2].max(0.0);
                joint.drive = Drive { gear_ratio: joint.drive.gear_ratio, ..Drive::default() };
            }
            Friction::Excluded => {
                joint.armature = drives[i].max(0.0);
                joint.drive.motor_inertia = 0.0;
            }
        }
    }
    Ok(Robot::tree(&joints)?
        .with_gravity(robot.gravity())?
        .with_base(robot.base())?
        .with_tool_on(robot.tool_parent(), robot.tool())?)
}

/// Whether every link of `robot` is physically consistent: mass ≥ 0 and the
/// pseudo-inertia positive semi-definite (so the inertia about the centre of
/// mass is PSD and obeys the triangle inequality), to a relative `tolerance`.
pub fn is_consistent<const N: usize>(robot: &Robot<N>, tolerance: f64) -> bool {
    robot.joints().iter().all(|j| {
        let z = to_pseudo(&link_parameters(&j.link));
        let e = pseudo_matrix(&z).symmetric_eigenvalues();
        j.link.mass >= 0.0 && e.min() >= -tolerance * e.amax().max(1e-300)
    })
}
