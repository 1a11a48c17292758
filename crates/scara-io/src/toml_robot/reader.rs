//! Numbers, vectors and poses read out of the file's structure.

use std::ops::Range;

use scara_core::nalgebra::Isometry3;
use toml::Spanned;

use crate::error::{ErrorKind, LoadError, Result};
use crate::pose::from_xyz_rpy;
use crate::toml_messages::plural;

use super::schema::PoseToml;

/// Reads numbers out of the file's structure, checking lengths and finiteness,
/// recording where each quantity was written.
pub(super) struct Reader<'a> {
    pub(super) joint: Option<String>,
    pub(super) spans: &'a mut Vec<(&'static str, Range<usize>)>,
}

impl Reader<'_> {
    fn fault(&self, key: &str, span: Range<usize>, message: String, help: &str) -> LoadError {
        let mut e = LoadError::new(ErrorKind::Format, message).with_span(span).with_quantity(key).with_help(help);
        e.joint = self.joint.clone();
        e
    }

    pub(super) fn number(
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

    pub(super) fn vector<const L: usize>(
        &mut self,
        key: &'static str,
        value: &Option<Spanned<Vec<f64>>>,
        default: [f64; L],
        what: &str,
    ) -> Result<[f64; L]> {
        self.numbers(key, value, default, what, |x| x.is_finite())
    }

    /// A Coulomb friction: one magnitude f (the same both ways, [f, −f]), or
    /// `[at q̇ > 0, at q̇ < 0]` signed as it adds to τ.
    pub(super) fn coulomb(&mut self, key: &'static str, value: &Option<Spanned<toml::Value>>) -> Result<[f64; 2]> {
        let Some(v) = value else { return Ok([0.0; 2]) };
        self.spans.push((key, v.span()));
        let what = format!(
            "{key} = f in N·m or N, the same both ways, or {key} = [positive, negative]: the friction at q̇ > 0 \
             (≥ 0) and at q̇ < 0 (≤ 0), signed as it adds to τ"
        );
        let number = |x: &toml::Value| match x {
            toml::Value::Float(x) => Some(*x),
            toml::Value::Integer(i) => Some(*i as f64),
            _ => None,
        };
        let pair = match v.get_ref() {
            toml::Value::Array(items) if items.len() == 2 => match (number(&items[0]), number(&items[1])) {
                (Some(p), Some(n)) => Some([p, n]),
                _ => None,
            },
            x => number(x).map(|f| [f, -f]),
        };
        match pair {
            Some(pair) if pair.iter().all(|x| x.is_finite()) => Ok(pair),
            Some(_) => Err(self.fault(key, v.span(), format!("{key} is not a finite number"), &what)),
            None => Err(self.fault(key, v.span(), format!("{key} is neither a number nor two numbers"), &what)),
        }
    }

    /// Position limits: finite numbers, or ±inf for no limit on that side.
    pub(super) fn limits(&mut self, value: &Option<Spanned<Vec<f64>>>, what: &str) -> Result<[f64; 2]> {
        self.numbers("limits", value, [0.0; 2], what, |x| !x.is_nan())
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

    pub(super) fn pose(
        &mut self,
        key: &'static str,
        value: &Option<Spanned<PoseToml>>,
        angle: f64,
    ) -> Result<Isometry3<f64>> {
        let Some(p) = value else { return Ok(Isometry3::identity()) };
        self.spans.push((key, p.span()));
        let mut inner = Vec::new();
        let mut reader = Reader { joint: self.joint.clone(), spans: &mut inner };
        let xyz = reader.vector("xyz", &p.get_ref().xyz, [0.0; 3], "xyz = [x, y, z] in m")?;
        let rpy = reader.vector("rpy", &p.get_ref().rpy, [0.0; 3], "rpy = [roll, pitch, yaw] as in URDF")?;
        Ok(from_xyz_rpy(xyz, rpy.map(|r| r * angle)))
    }
}
