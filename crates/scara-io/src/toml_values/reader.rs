//! Numbers, vectors and poses read out of the file's structure.

use std::ops::Range;

use scara_core::nalgebra::{Isometry3, Translation3, UnitQuaternion};
use scara_core::{Joint, JointType};
use toml::Spanned;

use crate::error::{ErrorKind, LoadError, Result};
use crate::parameters::{Access, Parameter};
use crate::pose::{unit_quaternion, UNIT_TOLERANCE};
use crate::toml_messages::plural;

use super::PoseToml;

/// Reads numbers out of the file's structure, checking lengths and finiteness,
/// recording where each quantity was written.
pub(crate) struct Reader<'a> {
    pub(crate) joint: Option<String>,
    pub(crate) spans: &'a mut Vec<(&'static str, Range<usize>)>,
}

impl Reader<'_> {
    pub(crate) fn fault(&self, key: &str, span: Range<usize>, message: String, help: &str) -> LoadError {
        let mut e = LoadError::new(ErrorKind::Format, message).with_span(span).with_quantity(key).with_help(help);
        e.joint = self.joint.clone();
        e
    }

    pub(crate) fn number(
        &mut self,
        key: &'static str,
        value: &Option<Spanned<f64>>,
        default: f64,
        unit: &str,
    ) -> Result<f64> {
        let Some(v) = value else { return Ok(default) };
        self.spans.push((key, v.span()));
        let x = *v.get_ref();
        if !x.is_finite() {
            return Err(self.fault(key, v.span(), format!("{key} is {x}, not a finite number"), unit));
        }
        Ok(x)
    }

    pub(crate) fn vector<const L: usize>(
        &mut self,
        key: &'static str,
        value: &Option<Spanned<Vec<f64>>>,
        default: [f64; L],
        what: &str,
    ) -> Result<[f64; L]> {
        self.numbers(key, value, default, what, |x| x.is_finite())
    }

    /// Parameter `p` of a joint of `kind`, as written at `value`, set on
    /// `joint`; `angle` is the file's angle unit in radians. Only the form
    /// and finiteness are checked here: the core checks signs and ranges,
    /// and its errors point back at the key.
    pub(crate) fn parameter(
        &mut self,
        p: &'static Parameter,
        value: &Spanned<toml::Value>,
        kind: JointType,
        angle: f64,
        joint: &mut Joint,
    ) -> Result<()> {
        let key = p.key;
        self.spans.push((key, value.span()));
        let per = if p.angular && kind == JointType::Revolute { angle } else { 1.0 };
        let units = if p.angular {
            format!("{} (revolute, in the file's `angles` unit) or {} (prismatic)", p.units[0], p.units[1])
        } else {
            p.units_text()
        };
        let v = value.get_ref();
        let fault = |message: String, help: String| self.fault(key, value.span(), message, &help);
        let finite = |help: String| match number(v) {
            Some(x) if x.is_finite() => Ok(x * per),
            Some(x) => Err(fault(format!("{key} is {x}, not a finite number"), help)),
            None => Err(fault(format!("{key} is {}, not a number", v.type_str()), help)),
        };
        match p.access {
            Access::Number { set, .. } => set(joint, finite(format!("{key}: {}, {units}", p.description))?),
            Access::OptionalNumber { set, .. } => {
                set(joint, Some(finite(format!("{key}: {}, {units}", p.description))?))
            }
            Access::Coulomb { set, .. } => {
                let help = format!(
                    "{key} = f in {units}, the same both ways, or {key} = [positive, negative]: the friction at q̇ > 0 \
                     (≥ 0) and at q̇ < 0 (≤ 0), signed as it adds to τ"
                );
                match pair(v).or_else(|| number(v).map(|f| [f, -f])) {
                    Some(c) if c.iter().all(|x| x.is_finite()) => set(joint, c),
                    Some(_) => return Err(fault(format!("{key} is not a finite number"), help)),
                    None => return Err(fault(format!("{key} is neither a number nor two numbers"), help)),
                }
            }
            Access::Limits { set, .. } => {
                let help = format!("{key} = [lower, upper], in {units}; -inf or inf: no limit that side");
                let Some(limits) = pair(v) else {
                    let message = match v {
                        toml::Value::Array(items) => {
                            format!("{key} has {} number{}, expected 2", items.len(), plural(items.len()))
                        }
                        _ => format!("{key} is {}, not two numbers", v.type_str()),
                    };
                    return Err(fault(message, help));
                };
                if let Some(x) = limits.iter().find(|x| x.is_nan()) {
                    return Err(fault(format!("{key} holds {x}, not a finite number"), help));
                }
                set(joint, Some(limits.map(|x| x * per)));
            }
        }
        Ok(())
    }

    fn numbers<const L: usize>(
        &mut self,
        key: &'static str,
        value: &Option<Spanned<Vec<f64>>>,
        default: [f64; L],
        what: &str,
        accepted: fn(&f64) -> bool,
    ) -> Result<[f64; L]> {
        let Some(v) = value else { return Ok(default) };
        self.spans.push((key, v.span()));
        let items = v.get_ref();
        if items.len() != L {
            let message = format!("{key} has {} number{}, expected {L}", items.len(), plural(items.len()));
            return Err(self.fault(key, v.span(), message, what));
        }
        if let Some(x) = items.iter().find(|x| !accepted(x)) {
            return Err(self.fault(key, v.span(), format!("{key} holds {x}, not a finite number"), what));
        }
        let mut out = [0.0; L];
        out.copy_from_slice(items);
        Ok(out)
    }

    /// The pose table `key` (`base`, `tool`, a joint's `placement` or
    /// `link_frame`, a frame): identity where the file gives none.
    pub(crate) fn pose(
        &mut self,
        key: &'static str,
        value: &Option<Spanned<PoseToml>>,
        angle: f64,
    ) -> Result<Isometry3<f64>> {
        let Some(p) = value else { return Ok(Isometry3::identity()) };
        self.spans.push((key, p.span()));
        let mut inner = Vec::new();
        let mut reader = Reader { joint: self.joint.clone(), spans: &mut inner };
        let t = p.get_ref();
        reader.placed(&t.xyz, &t.rpy, &t.quat, angle)
    }

    /// The pose of `xyz` and a rotation given by `rpy` or `quat` (at most one).
    pub(crate) fn placed(
        &mut self,
        xyz: &Option<Spanned<Vec<f64>>>,
        rpy: &Option<Spanned<Vec<f64>>>,
        quat: &Option<Spanned<Vec<f64>>>,
        angle: f64,
    ) -> Result<Isometry3<f64>> {
        let [x, y, z] = self.vector("xyz", xyz, [0.0; 3], "xyz = [x, y, z] in m")?;
        let rotation = self.rotation(rpy, quat, angle)?;
        Ok(Isometry3::from_parts(Translation3::new(x, y, z), rotation))
    }

    /// A rotation as URDF roll-pitch-yaw angles (R = Rz(yaw)·Ry(pitch)·Rx(roll),
    /// in the file's `angles` unit) or as a unit quaternion `[w, x, y, z]`,
    /// which states any rotation exactly; the identity where neither is given.
    fn rotation(
        &mut self,
        rpy: &Option<Spanned<Vec<f64>>>,
        quat: &Option<Spanned<Vec<f64>>>,
        angle: f64,
    ) -> Result<UnitQuaternion<f64>> {
        const HELP: &str = "the rotation as rpy = [roll, pitch, yaw] as in URDF, or as quat = [w, x, y, z], a unit \
                            quaternion";
        if let (Some(_), Some(q)) = (rpy, quat) {
            let message = "both rpy and quat give the rotation: give one of them".to_string();
            return Err(self.fault("quat", q.span(), message, HELP));
        }
        let Some(q) = quat else {
            let [r, p, y] = self.vector("rpy", rpy, [0.0; 3], "rpy = [roll, pitch, yaw] as in URDF")?;
            return Ok(UnitQuaternion::from_euler_angles(r * angle, p * angle, y * angle));
        };
        let numbers = self.vector("quat", quat, [1.0, 0.0, 0.0, 0.0], HELP)?;
        unit_quaternion(numbers).ok_or_else(|| {
            let norm = numbers.iter().map(|x| x * x).sum::<f64>().sqrt();
            let message = format!("quat {numbers:?} is not a unit quaternion: its norm is {norm}");
            let help =
                format!("quat = [w, x, y, z] of norm 1 (within {UNIT_TOLERANCE}), w the cosine of half the angle");
            self.fault("quat", q.span(), message, &help)
        })
    }
}

/// A TOML number as a float.
fn number(v: &toml::Value) -> Option<f64> {
    match v {
        toml::Value::Float(x) => Some(*x),
        toml::Value::Integer(i) => Some(*i as f64),
        _ => None,
    }
}

/// Two TOML numbers.
fn pair(v: &toml::Value) -> Option<[f64; 2]> {
    match v {
        toml::Value::Array(items) if items.len() == 2 => Some([number(&items[0])?, number(&items[1])?]),
        _ => None,
    }
}
