//! One `[[joints]]` table read into a core joint.

use std::ops::Range;

use scara_core::nalgebra::Vector3;
use scara_core::{Joint, JointType, Link};
use toml::Spanned;

use crate::dh::{DhConvention, DhRow};

use crate::error::{quote, ErrorKind, LoadError, Result};
use crate::motor::{MotorEnvelope, MOTOR_KEYS};
use crate::pose::axis_joint;

use super::joint_named;
use super::schema::{Convention, JointToml, KindToml};
use super::spans::JointSpans;
use crate::toml_values::inertia;
use crate::toml_values::Reader;

#[allow(clippy::too_many_arguments)]
pub(super) fn read_joint(
    i: usize,
    j: &JointToml,
    name: &str,
    earlier: &[String],
    convention: Convention,
    angle: f64,
    js: &mut JointSpans,
) -> Result<Joint> {
    let kind = match j.kind.as_ref().map(|k| *k.get_ref()) {
        Some(KindToml::Prismatic) => JointType::Prismatic,
        _ => JointType::Revolute,
    };
    let mut r = Reader { joint: Some(name.to_string()), spans: &mut js.spans };
    let misplaced = |key: &str, span: Range<usize>, allowed: &str| {
        let c = match convention {
            Convention::Dh => "dh",
            Convention::Mdh => "mdh",
            Convention::Urdf => "urdf",
        };
        LoadError::new(ErrorKind::Format, format!("key `{key}` does not belong to convention = \"{c}\""))
            .with_span(span)
            .with_joint(name)
            .with_quantity(key)
            .with_help(format!("with convention = \"{c}\" a joint's placement is given by {allowed}"))
    };
    let mut joint = match convention {
        Convention::Dh | Convention::Mdh => {
            let urdf_form = [
                ("xyz", j.xyz.as_ref().map(Spanned::span)),
                ("rpy", j.rpy.as_ref().map(Spanned::span)),
                ("quat", j.quat.as_ref().map(Spanned::span)),
                ("axis", j.axis.as_ref().map(Spanned::span)),
                ("placement", j.placement.as_ref().map(Spanned::span)),
                ("link_frame", j.link_frame.as_ref().map(Spanned::span)),
            ];
            if let Some((key, Some(span))) = urdf_form.into_iter().find(|(_, s)| s.is_some()) {
                return Err(misplaced(key, span, "theta, d, a and alpha"));
            }
            let theta = r.number("theta", &j.theta, 0.0, "theta: an angle, in the file's `angles` unit")? * angle;
            let d = r.number("d", &j.d, 0.0, "d: a length in m")?;
            let a = r.number("a", &j.a, 0.0, "a: a length in m")?;
            let alpha = r.number("alpha", &j.alpha, 0.0, "alpha: an angle, in the file's `angles` unit")? * angle;
            let rows = if convention == Convention::Dh { DhConvention::Dh } else { DhConvention::Mdh };
            rows.joint(kind, DhRow { theta, d, a, alpha })
        }
        Convention::Urdf => {
            for (key, v) in [("theta", &j.theta), ("d", &j.d), ("a", &j.a), ("alpha", &j.alpha)] {
                if let Some(v) = v {
                    return Err(misplaced(key, v.span(), "xyz, rpy (or quat) and axis, or placement and link_frame"));
                }
            }
            if j.placement.is_some() || j.link_frame.is_some() {
                // The model's own terms, which state every joint exactly.
                let axis_form = [("xyz", &j.xyz), ("rpy", &j.rpy), ("quat", &j.quat), ("axis", &j.axis)];
                if let Some((key, v)) = axis_form.into_iter().find_map(|(key, v)| Some((key, v.as_ref()?))) {
                    let message =
                        format!("key `{key}` beside `placement` or `link_frame`: a joint gives one form of placement");
                    return Err(LoadError::new(ErrorKind::Format, message)
                        .with_span(v.span())
                        .with_joint(name)
                        .with_quantity(key)
                        .with_help(
                            "xyz, rpy (or quat) and axis as URDF gives a joint, or placement = { xyz, rpy } (the \
                             joint frame, its z the axis, in the parent's link frame) and link_frame = { xyz, rpy } \
                             (the link's frame in the moved joint frame)",
                        ));
                }
                for pose in [&j.placement, &j.link_frame] {
                    if let Some(link) = pose.as_ref().and_then(|p| p.get_ref().link.as_ref()) {
                        return Err(LoadError::new(ErrorKind::Format, "a joint's frames have no `link`")
                            .with_span(link.span())
                            .with_joint(name)
                            .with_quantity("link")
                            .with_help("placement = { xyz = [x, y, z], rpy = [roll, pitch, yaw] }"));
                    }
                }
                let mut joint = Joint::new(kind, r.pose("placement", &j.placement, angle)?);
                joint.link_frame = r.pose("link_frame", &j.link_frame, angle)?;
                joint
            } else {
                let origin = r.placed(&j.xyz, &j.rpy, &j.quat, angle)?;
                let axis = r.vector("axis", &j.axis, [0.0, 0.0, 1.0], "axis = [x, y, z], a direction")?;
                match axis_joint(kind, origin, Vector3::from(axis)) {
                    Some(joint) => joint,
                    None => {
                        let span = j.axis.as_ref().map_or(js.whole.clone(), |a| a.span());
                        return Err(LoadError::new(ErrorKind::Format, "axis is zero: a joint axis needs a direction")
                            .with_span(span)
                            .with_joint(name)
                            .with_quantity("axis")
                            .with_help("axis = [x, y, z], not all zero, e.g. [0, 0, 1]"));
                    }
                }
            }
        }
    };
    let mass = r.number("mass", &j.mass, 0.0, "mass: kg, zero or positive")?;
    let com = Vector3::from(r.vector("com", &j.com, [0.0; 3], "com = [x, y, z] in m, in this link's frame")?);
    joint.link = match &j.inertia {
        None => Link::point_mass(mass, com),
        Some(v) => {
            r.spans.push(("inertia", v.span()));
            inertia(v, mass, com, Some(name))?
        }
    };
    for (p, value) in &j.parameters {
        r.parameter(p, value, kind, angle, &mut joint)?;
    }
    joint.parent = match &j.parent {
        None => i.checked_sub(1),
        Some(p) => {
            r.spans.push(("parent", p.span()));
            let wanted = p.get_ref();
            joint_named(wanted, earlier, "parent = \"base\" or the name of an earlier joint").map_err(|help| {
                LoadError::new(ErrorKind::Format, format!("parent {} is not an earlier joint", quote(wanted)))
                    .with_span(p.span())
                    .with_joint(name)
                    .with_quantity("parent")
                    .with_help(help)
            })?
        }
    };
    Ok(joint)
}

/// A joint table's motor envelope (`motor_rated_torque`, `motor_peak_torque`,
/// `motor_max_speed`): each positive, the peak torque not below the rated
/// one, and a gear ratio that turns the motor (not 0).
pub(super) fn read_motor(j: &JointToml, name: &str, joint: &Joint, js: &mut JointSpans) -> Result<MotorEnvelope> {
    let whole = js.whole.clone();
    let mut r = Reader { joint: Some(name.to_string()), spans: &mut js.spans };
    let help = |key: &str| match key {
        "motor_max_speed" => {
            format!("{key}: the motor's largest speed, rad/s at the motor shaft, positive; gear_ratio not 0")
        }
        _ => {
            format!("{key}: N·m at the motor shaft, positive; motor_peak_torque ≥ motor_rated_torque; gear_ratio not 0")
        }
    };
    let mut values = [None; MOTOR_KEYS.len()];
    for ((key, value), out) in MOTOR_KEYS.iter().zip(&j.motor).zip(&mut values) {
        if value.is_some() {
            *out = Some(r.number(key, value, 0.0, &help(key))?);
        }
    }
    let envelope = MotorEnvelope::from_values(values);
    let span_of = |key: &str| {
        let i = MOTOR_KEYS.iter().position(|k| *k == key).unwrap_or(0);
        j.motor[i].as_ref().map_or(whole.clone(), |v| v.span())
    };
    match envelope.fault(joint.drive.gear_ratio) {
        Some((key, message)) => Err(r.fault(key, span_of(key), message, &help(key))),
        None => Ok(envelope),
    }
}
