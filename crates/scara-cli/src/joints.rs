//! How the output names and measures joints (their types and units), and
//! how far apart the methods' values for them are.

use scara_core::{JointType, Quantity};
use scara_io::{joint_type_name, LoadedRobot};

/// The type of every joint, in order.
pub fn kinds(loaded: &LoadedRobot) -> Vec<JointType> {
    loaded.robot.joints().iter().map(|j| j.kind).collect()
}

/// Every joint's type as the robot files spell it.
pub fn type_names(kinds: &[JointType]) -> Vec<&'static str> {
    kinds.iter().map(|k| joint_type_name(*k)).collect()
}

/// The unit of a joint's `quantity` (its state or torque).
pub fn unit(quantity: Quantity, kind: JointType) -> &'static str {
    scara_io::parameters::unit(quantity, kind).unwrap_or_default()
}

/// The unit of a joint's torque or force.
pub fn effort_unit(kind: JointType) -> &'static str {
    unit(Quantity::Torque, kind)
}

/// Every joint's unit of torque or force.
pub fn effort_units(kinds: &[JointType]) -> Vec<&'static str> {
    kinds.iter().map(|k| effort_unit(*k)).collect()
}

/// The unit of a joint's position.
pub fn position_unit(kind: JointType) -> &'static str {
    unit(Quantity::Position, kind)
}

/// The largest difference between any two methods' values, entry by entry;
/// NaN if any difference is NaN (a NaN is never skipped).
pub fn max_difference(methods: &[&[f64]]) -> f64 {
    let mut worst: f64 = 0.0;
    for (i, a) in methods.iter().enumerate() {
        for b in &methods[i + 1..] {
            for (x, y) in a.iter().zip(b.iter()) {
                let d = (x - y).abs();
                if d.is_nan() {
                    return f64::NAN;
                }
                worst = worst.max(d);
            }
        }
    }
    worst
}

#[cfg(test)]
mod tests {
    use super::max_difference;

    #[test]
    fn max_difference_is_the_largest_gap_between_any_two_methods() {
        assert_eq!(max_difference(&[]), 0.0);
        assert_eq!(max_difference(&[&[1.0, 2.0]]), 0.0);
        assert_eq!(max_difference(&[&[1.0, 2.0], &[1.5, 2.0], &[1.0, -1.0]]), 3.0);
    }

    #[test]
    fn max_difference_does_not_skip_nan() {
        assert!(max_difference(&[&[1.0, f64::NAN], &[1.0, 2.0]]).is_nan());
        assert!(max_difference(&[&[1.0, 2.0], &[f64::NAN, 2.0], &[5.0, 2.0]]).is_nan());
        assert!(max_difference(&[&[f64::INFINITY], &[f64::INFINITY]]).is_nan());
        assert_eq!(max_difference(&[&[f64::INFINITY], &[0.0]]), f64::INFINITY);
    }
}
