//! Where each quantity was written, so that errors the core finds after
//! parsing point at the key in the file.

use std::ops::Range;

use scara_core::Quantity;

use crate::parameters::parameter_of;

/// Where each quantity of one joint was written, to point errors at it.
#[derive(Default, Clone)]
pub(super) struct JointSpans {
    pub(super) spans: Vec<(&'static str, Range<usize>)>,
    pub(super) whole: Range<usize>,
}

impl JointSpans {
    fn get(&self, key: &str) -> Option<Range<usize>> {
        self.spans.iter().find(|(k, _)| *k == key).map(|(_, s)| s.clone())
    }
}

/// Spans of the quantities of the whole file, for errors found after parsing.
#[derive(Default)]
pub(super) struct FileSpans {
    pub(super) joints: Vec<JointSpans>,
    pub(super) top: Vec<(&'static str, Range<usize>)>,
}

impl FileSpans {
    /// The key and span in the file where a core error about `quantity` of `joint` points.
    pub(super) fn locate(&self, joint: Option<usize>, quantity: Option<Quantity>) -> Option<Range<usize>> {
        let quantity = quantity?;
        let own;
        let keys: &[&str] = match quantity {
            Quantity::Mass => &["mass"],
            Quantity::CenterOfMass => &["com"],
            Quantity::Inertia | Quantity::Shape => &["inertia"],
            Quantity::Placement => &["theta", "d", "xyz", "rpy", "quat", "axis", "placement", "a", "alpha"],
            Quantity::LinkFrame => &["a", "alpha", "axis", "link_frame"],
            Quantity::Payload => &["payload"],
            Quantity::Parent => &["parent"],
            Quantity::Gravity => &["gravity"],
            Quantity::Base => &["base"],
            Quantity::Tool => &["tool"],
            // The total armature, armature + G²·Jm, is the armature's.
            Quantity::Armature => &["armature", "motor_inertia", "gear_ratio"],
            Quantity::ReflectedInertia | Quantity::ReflectedFriction => &["gear_ratio", "motor_inertia"],
            q => match parameter_of(q) {
                Some(p) => {
                    own = [p.key];
                    &own
                }
                None => &[],
            },
        };
        match joint {
            Some(i) => {
                let spans = self.joints.get(i)?;
                keys.iter().find_map(|k| spans.get(k)).or_else(|| Some(spans.whole.clone()))
            }
            None => keys.iter().find_map(|k| self.top.iter().find(|(t, _)| t == k).map(|(_, s)| s.clone())),
        }
    }
}
