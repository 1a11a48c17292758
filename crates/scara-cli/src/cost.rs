//! What a command may cost: Euler-Lagrange is O(n⁴) per state, so it runs
//! beside RNEA (its cross-check) only where that stays cheap.
//!
//! The rule, documented in the README and docs/simulate.md: Euler-Lagrange
//! runs while its evaluations × joints⁴ stay within [`LAGRANGE_BUDGET`] (a
//! few seconds of a release build), for a robot of any number of joints: one
//! state of a 64-joint robot is 1.7·10⁷ of it. Beyond it, `torques --method
//! all`, `check` and `simulate` leave it out with a note; asked for by name
//! (`torques --method lagrange`, `terms`), it is refused.

/// The most Euler-Lagrange work a command does: evaluations × joints⁴.
pub const LAGRANGE_BUDGET: f64 = 1e8;

/// The Euler-Lagrange work of `evaluations` evaluations of a robot of `dof` joints.
fn lagrange_work(dof: usize, evaluations: usize) -> f64 {
    evaluations as f64 * (dof as f64).powi(4)
}

/// Whether `evaluations` Euler-Lagrange evaluations of a robot of `dof` joints are within the rule.
pub fn lagrange_affordable(dof: usize, evaluations: usize) -> bool {
    lagrange_work(dof, evaluations) <= LAGRANGE_BUDGET
}

/// The note of a command that left Euler-Lagrange out.
pub fn lagrange_left_out(dof: usize, evaluations: usize) -> String {
    let plural = if evaluations == 1 { "" } else { "s" };
    format!(
        "Euler-Lagrange left out, RNEA alone: it is O(n⁴) per state, and {evaluations} evaluation{plural} at {dof} \
         joints is {:.1e} of work, past its limit of evaluations × joints⁴ at most {:.0e}",
        lagrange_work(dof, evaluations),
        LAGRANGE_BUDGET
    )
}

/// Why a command that needs Euler-Lagrange refuses a robot past the rule.
pub fn lagrange_refused(what: &str, dof: usize) -> String {
    format!(
        "{what} needs Euler-Lagrange, O(n⁴) per state: at {dof} joints that is {:.1e} of work, past scara's limit \
         of joints⁴ at most {:.0e} for one state",
        lagrange_work(dof, 1),
        LAGRANGE_BUDGET
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn euler_lagrange_is_bounded_by_work_alone() {
        assert!(lagrange_affordable(3, 1));
        // One state of the 30-joint PR2, and of a 64-joint chain: milliseconds.
        assert!(lagrange_affordable(30, 1));
        assert!(lagrange_affordable(64, 1));
        assert!(!lagrange_affordable(128, 1));
        // The seed's 0.25 s run and a long run of a 6-axis arm.
        assert!(lagrange_affordable(3, 251));
        assert!(!lagrange_affordable(6, 1_000_000));
        assert!(!lagrange_affordable(30, 1_000));
        assert!(lagrange_left_out(128, 5).contains("evaluations × joints⁴ at most 1e8"));
        assert!(lagrange_refused("terms", 128).contains("at 128 joints"));
    }
}
