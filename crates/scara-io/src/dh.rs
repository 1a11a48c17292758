//! Denavit-Hartenberg rows: the joint a row builds, and the row read back
//! from a joint's placement, so that a robot built from a DH table (a TOML
//! file, Python's `Robot.dh`) is written back as that table.
//!
//! A row's angles are read back from the placement's rotation by atan2 and
//! then, where rebuilding the row misses the placement by rounding, nudged
//! by a few units in the last place until it rebuilds the joint bit for bit:
//! the written file then loads as the very robot that was written.

use scara_core::nalgebra::Isometry3;
use scara_core::{Joint, JointType, Robot};

use crate::pose::{nearly_equal, nudged};

/// Standard (distal) or modified (proximal, Craig) DH.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DhConvention {
    /// A = Rz(θ)·Tz(d)·Tx(a)·Rx(α); link i in DH frame i, at the link's far end.
    Dh,
    /// A = Rx(α₍ᵢ₋₁₎)·Tx(a₍ᵢ₋₁₎)·Rz(θ)·Tz(d); link i in frame i, on joint i's axis.
    Mdh,
}

impl DhConvention {
    /// `"dh"` or `"mdh"`, as a robot file's `convention` says it.
    pub const fn key(self) -> &'static str {
        match self {
            DhConvention::Dh => "dh",
            DhConvention::Mdh => "mdh",
        }
    }

    /// `"standard DH"` or `"modified DH"`.
    pub const fn describe(self) -> &'static str {
        match self {
            DhConvention::Dh => "standard DH",
            DhConvention::Mdh => "modified DH",
        }
    }

    /// The joint of `row` under this convention: its placement and link
    /// frame, the rest of the joint at its defaults.
    pub fn joint(self, kind: JointType, row: DhRow) -> Joint {
        let DhRow { theta, d, a, alpha } = row;
        match self {
            DhConvention::Dh => Joint::dh(kind, theta, d, a, alpha),
            DhConvention::Mdh => Joint::mdh(kind, alpha, a, theta, d),
        }
    }
}

/// One row's constants, SI units (rad, m): θ is the offset added to a
/// revolute joint's q, d that of a prismatic one; of modified DH, `a` and
/// `alpha` are a₍ᵢ₋₁₎ and α₍ᵢ₋₁₎.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct DhRow {
    /// θ, rad.
    pub theta: f64,
    /// d, m.
    pub d: f64,
    /// a, m.
    pub a: f64,
    /// α, rad.
    pub alpha: f64,
}

/// How far a placement may be from the row read from it when no row
/// rebuilds it exactly (rounding of the angles taken back from the rotation).
const TOLERANCE: f64 = 1e-12;

/// How many units in the last place an angle or length read back is nudged
/// each way in search of the row that rebuilds the joint exactly.
const NUDGE: usize = 3;

fn close(a: &Isometry3<f64>, b: &Isometry3<f64>) -> bool {
    nearly_equal(a, b, TOLERANCE)
}

fn same_frames(a: &Joint, b: &Joint) -> bool {
    a.placement == b.placement && a.link_frame == b.link_frame
}

/// The row read from the rotation and translation, before any nudging.
fn estimate(joint: &Joint, convention: DhConvention) -> DhRow {
    let p = &joint.placement;
    let r = p.rotation.to_rotation_matrix().into_inner();
    let t = p.translation.vector;
    match convention {
        DhConvention::Dh => {
            let l = joint.link_frame.rotation.to_rotation_matrix().into_inner();
            DhRow {
                theta: r[(1, 0)].atan2(r[(0, 0)]),
                d: t.z,
                a: joint.link_frame.translation.vector.x,
                alpha: l[(2, 1)].atan2(l[(1, 1)]),
            }
        }
        DhConvention::Mdh => {
            let alpha = (-r[(1, 2)]).atan2(r[(2, 2)]);
            DhRow { theta: (-r[(0, 1)]).atan2(r[(0, 0)]), d: -t.y * alpha.sin() + t.z * alpha.cos(), a: t.x, alpha }
        }
    }
}

/// The row of `joint` under `convention`, if its placement and link frame
/// are those of such a row: the one that rebuilds them exactly where one
/// is near, else one that rebuilds them to rounding.
pub fn dh_row(joint: &Joint, convention: DhConvention) -> Option<DhRow> {
    let row = estimate(joint, convention);
    let rebuilt = |row: DhRow| convention.joint(joint.kind, row);
    let again = rebuilt(row);
    if !(close(&again.placement, &joint.placement) && close(&again.link_frame, &joint.link_frame)) {
        return None;
    }
    if same_frames(&again, joint) {
        return Some(row);
    }
    // θ and α are the rounded ones; of modified DH d too (a is read exactly).
    // An angle read back lies in (−π, π]; the file's may have been a turn
    // beyond, which rebuilds the rotation with other rounding.
    let turns = |angle: f64| {
        let tau = std::f64::consts::TAU;
        [angle, angle - tau, angle + tau].into_iter().flat_map(|a| nudged(a, NUDGE))
    };
    let exact = turns(row.theta).find_map(|theta| {
        turns(row.alpha).find_map(|alpha| {
            let ds: Vec<f64> = match convention {
                DhConvention::Dh => vec![row.d],
                DhConvention::Mdh => nudged(row.d, NUDGE),
            };
            ds.into_iter().map(|d| DhRow { theta, d, alpha, ..row }).find(|&r| same_frames(&rebuilt(r), joint))
        })
    });
    Some(exact.unwrap_or(row))
}

/// The robot's DH table where its rows rebuild every joint bit for bit
/// (see [`dh_table`]): the table a robot file can state the robot by.
pub(crate) fn exact_dh_table<const N: usize>(robot: &Robot<N>) -> Option<(DhConvention, Vec<DhRow>)> {
    dh_table(robot).filter(|(convention, rows)| {
        rows.iter().zip(robot.joints()).all(|(row, joint)| same_frames(&convention.joint(joint.kind, *row), joint))
    })
}

/// The robot's DH table: standard if its joints are a chain of standard DH
/// rows, else modified if they are one of modified rows; `None` for other
/// robots (trees, URDF placements).
pub fn dh_table<const N: usize>(robot: &Robot<N>) -> Option<(DhConvention, Vec<DhRow>)> {
    let joints = robot.joints();
    if joints.iter().enumerate().any(|(i, j)| j.parent != i.checked_sub(1)) {
        return None;
    }
    [DhConvention::Dh, DhConvention::Mdh].into_iter().find_map(|convention| {
        let table: Option<Vec<DhRow>> = joints.iter().map(|j| dh_row(j, convention)).collect();
        table.map(|t| (convention, t))
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    #[test]
    fn rows_read_back_rebuild_their_joints_bit_for_bit() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(7);
        let mut exact = 0;
        let total = 2000;
        for k in 0..total {
            let convention = if k % 2 == 0 { DhConvention::Dh } else { DhConvention::Mdh };
            let kind = if k % 3 == 0 { JointType::Prismatic } else { JointType::Revolute };
            let angle = |rng: &mut rand::rngs::StdRng| {
                let quarter = std::f64::consts::FRAC_PI_2 * f64::from(rng.random_range(-2..=2));
                if rng.random_bool(0.5) {
                    quarter
                } else {
                    rng.random_range(-3.1..3.1)
                }
            };
            let row = DhRow {
                theta: angle(&mut rng),
                d: rng.random_range(-1.0..1.0),
                a: rng.random_range(-1.0..1.0),
                alpha: angle(&mut rng),
            };
            let joint = convention.joint(kind, row);
            let back = dh_row(&joint, convention).expect("a row");
            let again = convention.joint(kind, back);
            assert!(close(&again.placement, &joint.placement), "{row:?} -> {back:?}");
            if same_frames(&again, &joint) {
                exact += 1;
            }
        }
        assert_eq!(exact, total, "rows rebuilt exactly");
    }

    #[test]
    fn a_placement_no_row_gives_is_no_row() {
        let mut joint = DhConvention::Dh.joint(JointType::Revolute, DhRow { a: 1.0, ..DhRow::default() });
        joint.placement.translation.vector.y = 0.5;
        assert_eq!(dh_row(&joint, DhConvention::Dh), None);
        assert_eq!(dh_row(&joint, DhConvention::Mdh), None);
    }
}
