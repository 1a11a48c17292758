//! The base parameters: the combinations of the standard parameters π that
//! the joint torques determine (Gautier 1990; SymPyBotics' `calc_base_parms`).
//!
//! The regressor is stacked over random states (seeded, so the result is the
//! same every run), its columns scaled to unit norm. Its rank r comes from a
//! QR decomposition with column pivoting (rank: the diagonal of R above
//! 1e-8 of its largest). The r independent columns are then chosen in the
//! parameters' order, link 1 first: a column is kept when it is not a
//! combination of the columns kept before it, so the later parameters (the
//! outer links') are regrouped into the earlier ones, as Khalil's rules
//! regroup link j into link j − 1. With W = [W₁ W₂] (kept, regrouped),
//! W₂ = W₁ X, and the base parameters are β = π₁ + X π₂, the base regressor
//! W₁: τ = W₁ β for every state.

use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use scara_core::nalgebra::{DMatrix, DVector};
use scara_core::{parameter_count, parameters, regressor_into, Friction, JointType, Robot, State, Workspace};

use crate::error::Result;
use crate::interrupt::check;

/// The one rank rule of identification: a direction of the regressor, its
/// columns scaled to unit norm, counts when its singular value is above
/// this fraction of the largest. The base parameters are chosen by it (the
/// diagonal of R), and a fit refuses data only by it (see
/// [`crate::fit::identify`]), so data that excite every base parameter are
/// never refused for a direction the base parameters kept.
pub const RANK_TOLERANCE: f64 = 1e-8;
/// Coefficients of regrouping below this (relative to the columns' scales) are zero.
const COEFFICIENT_TOLERANCE: f64 = 1e-9;

/// The names of the parameters, in the regressor's order: per link (1-based)
/// `m1, mx1, my1, mz1, Ixx1, Iyy1, Izz1, Ixy1, Ixz1, Iyz1`, then per joint
/// `fv1, fc1, Ia1` (friction included) or `Ia1`.
pub fn parameter_names(dof: usize, friction: Friction) -> Vec<String> {
    let link = ["m", "mx", "my", "mz", "Ixx", "Iyy", "Izz", "Ixy", "Ixz", "Iyz"];
    let drive: &[&str] = match friction {
        Friction::Included => &["fv", "fc", "Ia"],
        Friction::Excluded => &["Ia"],
    };
    let mut names: Vec<String> = (1..=dof).flat_map(|i| link.iter().map(move |n| format!("{n}{i}"))).collect();
    names.extend((1..=dof).flat_map(|i| drive.iter().map(move |n| format!("{n}{i}"))));
    names
}

/// The base parameters of a robot: which standard parameters stay, and how
/// the others regroup into them.
#[derive(Clone, Debug, PartialEq)]
pub struct BaseParameters {
    /// Friction columns included or not.
    pub friction: Friction,
    /// The standard parameters' count p.
    pub standard: usize,
    /// Indices (into π) of the independent parameters, one per base parameter.
    pub independent: Vec<usize>,
    /// The regrouping matrix K, b × p: β = K π.
    pub regroup: DMatrix<f64>,
    /// Readable combinations, e.g. `Izz1 + Iyy2 + 0.1225*m2`.
    pub names: Vec<String>,
    /// This robot's base parameters, K π.
    pub values: Vec<f64>,
}

/// A state drawn for the base parameters: within the position limits where
/// finite, else ±π rad or ±1 m; speeds ±2, accelerations ±5 (per s, per s²).
fn random_state<const N: usize>(robot: &Robot<N>, rng: &mut StdRng, q: &mut [f64], qd: &mut [f64], qdd: &mut [f64]) {
    for (i, joint) in robot.joints().iter().enumerate() {
        let default = match joint.kind {
            JointType::Revolute => [-std::f64::consts::PI, std::f64::consts::PI],
            JointType::Prismatic => [-1.0, 1.0],
        };
        let [lo, hi] = joint.limits.position.unwrap_or(default);
        let (lo, hi) = (if lo.is_finite() { lo } else { default[0] }, if hi.is_finite() { hi } else { default[1] });
        q[i] = if hi > lo { rng.random_range(lo..hi) } else { lo };
        qd[i] = rng.random_range(-2.0..2.0);
        qdd[i] = rng.random_range(-5.0..5.0);
    }
}

/// The regressor stacked over `states` random states (rows state by state).
pub fn stacked_regressor<const N: usize>(
    robot: &Robot<N>,
    friction: Friction,
    states: usize,
    seed: u64,
) -> Result<DMatrix<f64>> {
    let (dof, p) = (robot.dof(), parameter_count(robot.dof(), friction));
    let mut rng = StdRng::seed_from_u64(seed);
    let mut ws = Workspace::new();
    let mut stacked = DMatrix::zeros(states * dof, p);
    let (mut q, mut qd, mut qdd) = (vec![0.0; dof], vec![0.0; dof], vec![0.0; dof]);
    for k in 0..states {
        check()?;
        random_state(robot, &mut rng, &mut q, &mut qd, &mut qdd);
        regressor_into(robot, &mut ws, &State::new(&q, &qd), &qdd, friction, stacked.rows_mut(k * dof, dof))?;
    }
    Ok(stacked)
}

/// The numerical rank of `w` by QR with column pivoting, its columns scaled
/// to unit norm first (columns of rounding dust set to zero).
pub fn numerical_rank(w: &DMatrix<f64>) -> usize {
    let scaled = scaled_columns(w).0;
    let qr = scaled.col_piv_qr();
    let r = qr.r();
    let diagonal: Vec<f64> = (0..r.nrows().min(r.ncols())).map(|k| r[(k, k)].abs()).collect();
    let largest = diagonal.iter().copied().fold(0.0, f64::max);
    diagonal.iter().filter(|&&d| d > RANK_TOLERANCE * largest).count()
}

/// Columns of norm below this, relative to the largest, are rounding dust
/// (sin π = 1.2e−16 in a DH table's α = π) and count as zero.
const ZERO_COLUMN: f64 = 1e-10;

/// `w` with each column scaled to unit norm, and the norms; columns of
/// rounding dust (see [`ZERO_COLUMN`]) are set to zero, their norm 0.
fn scaled_columns(w: &DMatrix<f64>) -> (DMatrix<f64>, Vec<f64>) {
    let mut norms: Vec<f64> = w.column_iter().map(|c| c.norm()).collect();
    let largest = norms.iter().copied().fold(0.0, f64::max);
    norms.iter_mut().filter(|n| **n <= ZERO_COLUMN * largest).for_each(|n| *n = 0.0);
    let mut scaled = w.clone();
    for (mut c, n) in scaled.column_iter_mut().zip(&norms) {
        if *n > 0.0 {
            c /= *n;
        } else {
            c.fill(0.0);
        }
    }
    (scaled, norms)
}

/// A coefficient as the names print it: 6 significant digits.
fn coefficient(c: f64) -> String {
    let text = format!("{:.6e}", c);
    let value: f64 = text.parse().unwrap_or(c);
    let mut shown = format!("{value}");
    if shown.len() > 14 {
        shown = format!("{value:.6e}");
    }
    shown
}

/// The base parameters of `robot`, from its regressor stacked over random
/// states drawn from `seed` (see the module).
pub fn base_parameters<const N: usize>(robot: &Robot<N>, friction: Friction, seed: u64) -> Result<BaseParameters> {
    let (dof, p) = (robot.dof(), parameter_count(robot.dof(), friction));
    let states = 40 + 3 * p / dof.max(1);
    let w = stacked_regressor(robot, friction, states, seed)?;
    let rank = numerical_rank(&w);
    let (scaled, norms) = scaled_columns(&w);
    // Gram-Schmidt in the parameters' order, twice for orthogonality.
    let mut basis: Vec<DVector<f64>> = Vec::with_capacity(rank);
    let mut independent = Vec::with_capacity(rank);
    for (c, &norm) in norms.iter().enumerate() {
        if norm == 0.0 || basis.len() == rank {
            continue;
        }
        check()?;
        let mut v = scaled.column(c).into_owned();
        for _ in 0..2 {
            for b in &basis {
                let along = b.dot(&v);
                v.axpy(-along, b, 1.0);
            }
        }
        let n = v.norm();
        if n > 1e-6 {
            basis.push(v / n);
            independent.push(c);
        }
    }
    // W₂ = W₁ X by least squares on the kept columns, in the scaled columns.
    let kept = DMatrix::from_fn(scaled.nrows(), independent.len(), |r, k| scaled[(r, independent[k])]);
    let qr = kept.clone().qr();
    let (q, r) = (qr.q(), qr.r());
    let mut regroup = DMatrix::zeros(independent.len(), p);
    for (k, &c) in independent.iter().enumerate() {
        regroup[(k, c)] = 1.0;
    }
    for c in (0..p).filter(|c| !independent.contains(c)) {
        if norms[c] == 0.0 {
            continue;
        }
        check()?;
        let rhs = q.tr_mul(&scaled.column(c));
        let x = r.solve_upper_triangular(&rhs).unwrap_or_else(|| DVector::zeros(independent.len()));
        for (k, &i) in independent.iter().enumerate() {
            if x[k].abs() > COEFFICIENT_TOLERANCE {
                // Unscaled: W₂ⱼ = Σ W₁ₖ x_k nⱼ / nₖ.
                regroup[(k, c)] = x[k] * norms[c] / norms[i];
            }
        }
    }
    let names = names(&regroup, &parameter_names(dof, friction));
    let values = (&regroup * DVector::from_vec(parameters(robot, friction))).as_slice().to_vec();
    Ok(BaseParameters { friction, standard: p, independent, regroup, names, values })
}

/// `Izz1 + Iyy2 + 0.1225*m2`: each base parameter as its combination.
fn names(regroup: &DMatrix<f64>, standard: &[String]) -> Vec<String> {
    regroup
        .row_iter()
        .map(|row| {
            let mut text = String::new();
            for (c, &k) in row.iter().enumerate() {
                if k == 0.0 {
                    continue;
                }
                let (sign, magnitude) = if k < 0.0 { ("-", -k) } else { ("+", k) };
                let unit = (magnitude - 1.0).abs() < 1e-9;
                let term =
                    if unit { standard[c].clone() } else { format!("{}*{}", coefficient(magnitude), standard[c]) };
                if text.is_empty() {
                    text = if sign == "-" { format!("-{term}") } else { term };
                } else {
                    text.push_str(&format!(" {sign} {term}"));
                }
            }
            text
        })
        .collect()
}

impl BaseParameters {
    /// The number of base parameters b.
    pub fn len(&self) -> usize {
        self.independent.len()
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.independent.is_empty()
    }

    /// The base regressor (dof × b) of one state into `out`, with `full` a
    /// dof × p scratch for the full regressor.
    pub fn regressor_into<const N: usize>(
        &self,
        robot: &Robot<N>,
        ws: &mut Workspace<N>,
        state: &State<'_>,
        qdd: &[f64],
        full: &mut DMatrix<f64>,
        out: &mut [f64],
    ) -> Result<()> {
        regressor_into(robot, ws, state, qdd, self.friction, full.as_view_mut())?;
        let (dof, b) = (robot.dof(), self.len());
        for j in 0..dof {
            for (k, &c) in self.independent.iter().enumerate() {
                out[j * b + k] = full[(j, c)];
            }
        }
        Ok(())
    }

    /// The standard parameters (indices into π) that no combination of the
    /// base parameters isolates: the torques determine them only together
    /// with others (or not at all), so an identified robot's values of them
    /// are the prior's, moved only as the combinations require.
    pub fn undetermined(&self) -> Vec<usize> {
        // πc is determined when e_c lies in K's row space: its projection
        // there, Kᵀ (K Kᵀ)⁺ K e_c, is e_c itself.
        let k = &self.regroup;
        let Ok(pinv) = k.clone().pseudo_inverse(1e-12) else { return (0..self.standard).collect() };
        let projector = pinv * k;
        (0..self.standard).filter(|&c| (projector[(c, c)] - 1.0).abs() > 1e-6).collect()
    }

    /// The base parameters β = K π of standard parameters `pi`.
    pub fn of(&self, pi: &[f64]) -> Vec<f64> {
        (&self.regroup * DVector::from_column_slice(pi)).as_slice().to_vec()
    }
}
