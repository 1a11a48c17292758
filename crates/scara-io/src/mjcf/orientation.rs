//! MJCF's five ways to write a frame's orientation, as MuJoCo's compiler
//! resolves them: `quat` (w x y z, normalised), `axisangle`, `euler` in the
//! compiler's `eulerseq`, `xyaxes` (y made orthogonal to x) and `zaxis`
//! (the smallest rotation taking z to it). Angles are in degrees unless
//! `<compiler angle="radian">`.

use roxmltree::Node;
use scara_core::nalgebra::{Matrix3, Quaternion, Rotation3, Unit, UnitQuaternion, Vector3};

use crate::error::{ErrorKind, Result};
use crate::urdf::document::{head, numbers, value_span, Site};

/// Below this a length is zero to MuJoCo (`mjEPS`).
pub(super) const EPS: f64 = 1e-14;

/// The attributes that give an orientation; an element gives one at most.
pub(super) const FORMS: [&str; 5] = ["quat", "axisangle", "euler", "xyaxes", "zaxis"];

/// The compiler's rules for angles.
#[derive(Clone, Copy)]
pub(super) struct Angles {
    /// `angle="degree"`, MJCF's default.
    pub degree: bool,
    /// `eulerseq`: each of x, y, z; lower case about the moving axes, upper
    /// case about the fixed ones.
    pub eulerseq: [u8; 3],
}

impl Angles {
    /// An angle as written, in radians.
    pub(super) fn radians(&self, angle: f64) -> f64 {
        if self.degree {
            angle / 180.0 * std::f64::consts::PI
        } else {
            angle
        }
    }

    /// The orientation `node` gives (identity without one).
    pub(super) fn of(&self, node: Node<'_, '_>, site: Site<'_>) -> Result<UnitQuaternion<f64>> {
        let given: Vec<&str> = FORMS.iter().copied().filter(|f| node.has_attribute(*f)).collect();
        if let [first, second, ..] = given.as_slice() {
            return Err(site
                .error(
                    ErrorKind::Format,
                    format!("<{}> gives its orientation twice, as {first} and as {second}", node.tag_name().name()),
                )
                .with_quantity(*second)
                .with_help("one of quat, axisangle, euler, xyaxes or zaxis")
                .with_span(head(node)));
        }
        let Some(form) = given.first().copied() else { return Ok(UnitQuaternion::identity()) };
        let degenerate = |what: &str| {
            site.error(ErrorKind::Format, format!("<{} {form}>: {what}", node.tag_name().name()))
                .with_quantity(form)
                .with_span(value_span(node, form).unwrap_or_else(|| head(node)))
        };
        let unit = |v: Vector3<f64>, what: &str| {
            let n = v.norm();
            if n < EPS {
                Err(degenerate(&format!("{what} has no direction")))
            } else {
                Ok(v / n)
            }
        };
        match form {
            "quat" => {
                let Some(q) = numbers::<4>(node, form, site)? else { unreachable!("given") };
                normalised(q).ok_or_else(|| degenerate("a rotation needs a nonzero quaternion"))
            }
            "axisangle" => {
                let Some([x, y, z, angle]) = numbers::<4>(node, form, site)? else { unreachable!("given") };
                let axis = unit(Vector3::new(x, y, z), "the axis")?;
                let half = self.radians(angle) / 2.0;
                let (s, c) = half.sin_cos();
                Ok(UnitQuaternion::new_unchecked(Quaternion::new(c, s * axis.x, s * axis.y, s * axis.z)))
            }
            "euler" => {
                let Some(angles) = numbers::<3>(node, form, site)? else { unreachable!("given") };
                let mut q = UnitQuaternion::identity();
                for (angle, axis) in angles.iter().zip(self.eulerseq) {
                    let about = match axis.to_ascii_lowercase() {
                        b'x' => Vector3::x_axis(),
                        b'y' => Vector3::y_axis(),
                        _ => Vector3::z_axis(),
                    };
                    let turn = UnitQuaternion::from_axis_angle(&about, self.radians(*angle));
                    q = if axis.is_ascii_lowercase() { q * turn } else { turn * q };
                }
                Ok(q)
            }
            "xyaxes" => {
                let Some(v) = numbers::<6>(node, form, site)? else { unreachable!("given") };
                let x = unit(Vector3::new(v[0], v[1], v[2]), "the x axis")?;
                let y = Vector3::new(v[3], v[4], v[5]);
                let y = unit(y - x * x.dot(&y), "the y axis, made orthogonal to x,")?;
                let z = unit(x.cross(&y), "the z axis (x × y)")?;
                let r = Rotation3::from_matrix_unchecked(Matrix3::from_columns(&[x, y, z]));
                Ok(UnitQuaternion::from_rotation_matrix(&r))
            }
            _ => {
                let Some(v) = numbers::<3>(node, form, site)? else { unreachable!("given") };
                Ok(z_to(&unit(Vector3::from(v), "the z axis")?))
            }
        }
    }
}

/// The rotation of a `quat` (w x y z) as MuJoCo normalises it: scaled by
/// its largest entry first, so that no length overflows; `None` for zero.
pub(super) fn normalised([w, x, y, z]: [f64; 4]) -> Option<UnitQuaternion<f64>> {
    let q = Quaternion::new(w, x, y, z);
    let scale = q.coords.amax();
    (scale != 0.0).then(|| UnitQuaternion::from_quaternion(q / scale))
}

/// A joint's `axis` as MuJoCo reads it, of unit length; `None` for one of
/// no direction.
pub(super) fn direction(axis: Vector3<f64>) -> Option<Vector3<f64>> {
    let length = axis.norm();
    (length >= EPS).then(|| axis / length)
}

/// The smallest rotation taking z to the unit vector `v`, as MuJoCo makes it
/// (a half turn about x for −z).
pub(super) fn z_to(v: &Vector3<f64>) -> UnitQuaternion<f64> {
    let cross = Vector3::z().cross(v);
    let s = cross.norm();
    let axis = if s < 1e-10 { Vector3::x_axis() } else { Unit::new_unchecked(cross / s) };
    UnitQuaternion::from_axis_angle(&axis, s.atan2(v.z))
}
