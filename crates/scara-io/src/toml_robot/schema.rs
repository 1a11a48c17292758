//! The serde structure of a TOML robot file, key by key as `docs/robot-file.md`
//! documents it; every value keeps its span for errors.

use std::ops::Range;

use serde::de::{Deserializer, IgnoredAny, MapAccess, SeqAccess, Visitor};
use serde::Deserialize;
use toml::Spanned;

use crate::motor::MOTOR_KEYS;
use crate::parameters::{parameter, Parameter};
use crate::robot::CAPACITY;
use crate::toml_messages::{JOINT_KEYS, PLACEMENT_KEYS};

use crate::motion::MotionToml;
use crate::toml_values::{PayloadToml, PoseToml};

/// The whole file.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct FileToml {
    pub(super) name: Option<Spanned<String>>,
    pub(super) convention: Option<Spanned<Convention>>,
    pub(super) angles: Option<Spanned<AngleUnit>>,
    pub(super) gravity: Option<Spanned<Vec<f64>>>,
    pub(super) base: Option<Spanned<PoseToml>>,
    pub(super) tool: Option<Spanned<PoseToml>>,
    pub(super) strict: Option<Spanned<bool>>,
    pub(super) payload: Option<Spanned<PayloadToml>>,
    pub(super) joints: Option<Spanned<Joints>>,
    pub(super) state: Option<StateToml>,
    pub(super) motion: Option<Spanned<MotionToml>>,
    pub(super) frames: Option<Vec<Spanned<FrameToml>>>,
}

/// The `[[joints]]` tables (or the inline `joints = [{ … }]`), each with its
/// span: the first [`CAPACITY`] are read, the others only counted, so that
/// a file of very many joints is refused before any joint is checked.
#[derive(Default)]
pub(super) struct Joints {
    pub(super) tables: Vec<Spanned<JointToml>>,
    /// How many joints the file has, the uncounted ones included.
    pub(super) count: usize,
    /// The span of the first joint past the capacity.
    pub(super) first_extra: Option<Range<usize>>,
}

impl<'de> Deserialize<'de> for Joints {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct Visit;
        impl<'de> Visitor<'de> for Visit {
            type Value = Joints;
            fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str("a list of joint tables")
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Joints, A::Error> {
                let mut joints = Joints::default();
                loop {
                    if joints.count < CAPACITY {
                        match seq.next_element::<Spanned<JointToml>>()? {
                            Some(t) => joints.tables.push(t),
                            None => break,
                        }
                    } else {
                        match seq.next_element::<Spanned<IgnoredAny>>()? {
                            Some(t) => {
                                joints.first_extra.get_or_insert(t.span());
                            }
                            None => break,
                        }
                    }
                    joints.count += 1;
                }
                Ok(joints)
            }
        }
        deserializer.deserialize_seq(Visit)
    }
}

/// How joints are placed: `convention = "dh"`, `"mdh"` or `"urdf"`.
#[derive(Deserialize, Clone, Copy, PartialEq, Eq, Default)]
#[serde(rename_all = "lowercase")]
pub(super) enum Convention {
    #[default]
    Dh,
    Mdh,
    Urdf,
}

/// The unit of the file's angles: `angles = "rad"` or `"deg"`.
#[derive(Deserialize, Clone, Copy, PartialEq, Eq, Default)]
#[serde(rename_all = "lowercase")]
pub(super) enum AngleUnit {
    #[default]
    Rad,
    Deg,
}

/// A joint's `type`.
#[derive(Deserialize, Clone, Copy, PartialEq, Eq, Default)]
#[serde(rename_all = "lowercase")]
pub(super) enum KindToml {
    #[default]
    Revolute,
    Prismatic,
}

/// A `[[frames]]` table: a named frame welded to a joint's link (or to
/// frame 0, `link = "base"`), at a pose in that link's frame.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct FrameToml {
    pub(super) name: Spanned<String>,
    pub(super) link: Spanned<String>,
    pub(super) xyz: Option<Spanned<Vec<f64>>>,
    pub(super) rpy: Option<Spanned<Vec<f64>>>,
    pub(super) quat: Option<Spanned<Vec<f64>>>,
}

/// One `[[joints]]` table: its name, type, parent, placement and link by
/// key, and the parameters of [`PARAMETERS`](crate::parameters::PARAMETERS) as written, each read by its
/// own [`Access`](crate::parameters::Access).
#[derive(Default)]
pub(super) struct JointToml {
    pub(super) name: Option<Spanned<String>>,
    pub(super) kind: Option<Spanned<KindToml>>,
    pub(super) parent: Option<Spanned<String>>,
    pub(super) theta: Option<Spanned<f64>>,
    pub(super) d: Option<Spanned<f64>>,
    pub(super) a: Option<Spanned<f64>>,
    pub(super) alpha: Option<Spanned<f64>>,
    pub(super) xyz: Option<Spanned<Vec<f64>>>,
    pub(super) rpy: Option<Spanned<Vec<f64>>>,
    pub(super) quat: Option<Spanned<Vec<f64>>>,
    pub(super) axis: Option<Spanned<Vec<f64>>>,
    pub(super) placement: Option<Spanned<PoseToml>>,
    pub(super) link_frame: Option<Spanned<PoseToml>>,
    pub(super) mass: Option<Spanned<f64>>,
    pub(super) com: Option<Spanned<Vec<f64>>>,
    pub(super) inertia: Option<Spanned<toml::Value>>,
    pub(super) parameters: Vec<(&'static Parameter, Spanned<toml::Value>)>,
    /// The motor's envelope, in the order of [`MOTOR_KEYS`].
    pub(super) motor: [Option<Spanned<f64>>; MOTOR_KEYS.len()],
}

/// A key of a joint table: the index of a placement key, a parameter, or the index of a motor key.
enum JointKey {
    Placement(usize),
    Parameter(&'static Parameter),
    Motor(usize),
}

impl<'de> Deserialize<'de> for JointKey {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct Visit;
        impl Visitor<'_> for Visit {
            type Value = JointKey;
            fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str("a joint key")
            }
            fn visit_str<E: serde::de::Error>(self, key: &str) -> Result<JointKey, E> {
                if let Some(i) = PLACEMENT_KEYS.iter().position(|k| *k == key) {
                    return Ok(JointKey::Placement(i));
                }
                if let Some(i) = MOTOR_KEYS.iter().position(|k| *k == key) {
                    return Ok(JointKey::Motor(i));
                }
                parameter(key).map(JointKey::Parameter).ok_or_else(|| E::unknown_field(key, &JOINT_KEYS))
            }
        }
        // Refused here, while the key is read, an unknown key's error points at the key.
        deserializer.deserialize_identifier(Visit)
    }
}

impl<'de> Deserialize<'de> for JointToml {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct Visit;
        impl<'de> Visitor<'de> for Visit {
            type Value = JointToml;
            fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str("a joint table")
            }
            fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<JointToml, A::Error> {
                let mut j = JointToml::default();
                while let Some(key) = map.next_key::<JointKey>()? {
                    match key {
                        JointKey::Parameter(p) => j.parameters.push((p, map.next_value()?)),
                        JointKey::Motor(i) => j.motor[i] = Some(map.next_value()?),
                        JointKey::Placement(i) => match PLACEMENT_KEYS[i] {
                            "name" => j.name = Some(map.next_value()?),
                            "type" => j.kind = Some(map.next_value()?),
                            "parent" => j.parent = Some(map.next_value()?),
                            "theta" => j.theta = Some(map.next_value()?),
                            "d" => j.d = Some(map.next_value()?),
                            "a" => j.a = Some(map.next_value()?),
                            "alpha" => j.alpha = Some(map.next_value()?),
                            "xyz" => j.xyz = Some(map.next_value()?),
                            "rpy" => j.rpy = Some(map.next_value()?),
                            "quat" => j.quat = Some(map.next_value()?),
                            "axis" => j.axis = Some(map.next_value()?),
                            "placement" => j.placement = Some(map.next_value()?),
                            "link_frame" => j.link_frame = Some(map.next_value()?),
                            "mass" => j.mass = Some(map.next_value()?),
                            "com" => j.com = Some(map.next_value()?),
                            _ => j.inertia = Some(map.next_value()?),
                        },
                    }
                }
                Ok(j)
            }
        }
        deserializer.deserialize_map(Visit)
    }
}

/// The `[state]` table, in the file's units.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct StateToml {
    pub(super) q: Option<Spanned<Vec<f64>>>,
    pub(super) qd: Option<Spanned<Vec<f64>>>,
    pub(super) qdd: Option<Spanned<Vec<f64>>>,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::toml_messages::{expected_list, TOP_KEYS};

    /// The keys "did you mean" offers are the keys the schema accepts.
    #[test]
    fn suggested_keys_are_the_schema_keys() {
        let top = toml::from_str::<FileToml>("bogus = 1").err().expect("an unknown top-level key");
        assert!(top.message().starts_with("unknown field `bogus`"), "{}", top.message());
        assert_eq!(expected_list(top.message()), TOP_KEYS);
        let joint = toml::from_str::<FileToml>("[[joints]]\nbogus = 1").err().expect("an unknown joint key");
        assert!(joint.message().starts_with("unknown field `bogus`"), "{}", joint.message());
        assert_eq!(expected_list(joint.message()), JOINT_KEYS);
    }
}
