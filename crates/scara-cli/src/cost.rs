//! What a command may cost: Euler-Lagrange is O(n⁴) per state, so it runs
//! beside RNEA (its cross-check) only where that stays cheap.
//!
//! The rule, documented in the README and docs/simulate.md: Euler-Lagrange
//! runs for robots of at most [`LAGRANGE_MAX_JOINTS`] joints, and only while
//! its evaluations × joints⁴ stay within [`LAGRANGE_BUDGET`] (a few seconds
//! of a release build). Beyond it, `torques --method all`, `check` and
//! `simulate` leave it out with a note; asked for by name (`torques --method
//! lagrange`, `terms`), it is refused.

/// The most joints Euler-Lagrange is run for.
pub const LAGRANGE_MAX_JOINTS: usize = 24;

/// The most Euler-Lagrange work a command does: evaluations × joints⁴.
pub const LAGRANGE_BUDGET: f64 = 1e8;

/// Whether `evaluations` Euler-Lagrange evaluations of a robot of `dof` joints are within the rule.
pub fn lagrange_affordable(dof: usize, evaluations: usize) -> bool {
    dof <= LAGRANGE_MAX_JOINTS && evaluations as f64 * (dof as f64).powi(4) <= LAGRANGE_BUDGET
}

/// The note of a command that left Euler-Lagrange out.
pub fn lagrange_left_out(dof: usize, evaluations: usize) -> String {
    let plural = if evaluations == 1 { "" } else { "s" };
    format!(
        "Euler-Lagrange left out, RNEA alone: it is O(n⁴) per state, and {evaluations} evaluation{plural} at {dof} \
         joints is past its limit (at most {LAGRANGE_MAX_JOINTS} joints, and evaluations × joints⁴ at most {:.0e})",
        LAGRANGE_BUDGET
    )
}

/// Why a command that needs Euler-Lagrange refuses a robot past the rule.
pub fn lagrange_refused(what: &str, dof: usize) -> String {
    format!(
        "{what} needs Euler-Lagrange, O(n⁴) per state, which scara runs for robots of at most \
         {LAGRANGE_MAX_JOINTS} joints; this robot has {dof}"
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn euler_lagrange_is_bounded_by_joints_and_by_work() {
        assert!(lagrange_affordable(3, 1));
        assert!(lagrange_affordable(LAGRANGE_MAX_JOINTS, 10));
        assert!(!lagrange_affordable(LAGRANGE_MAX_JOINTS + 1, 1));
        assert!(!lagrange_affordable(128, 1));
        // The seed's 0.25 s run and a long run of a 6-axis arm.
        assert!(lagrange_affordable(3, 251));
        assert!(!lagrange_affordable(6, 1_000_000));
        assert!(lagrange_left_out(128, 5).contains("at most 24 joints"));
    }
}
