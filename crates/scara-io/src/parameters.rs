//! A joint's parameters beside its placement and link: friction, armature,
//! drive and limits, each described once. The TOML reader and writer, the
//! spans of errors, `scara-cli info` and the Python package's keywords,
//! views and Robotics Toolbox import all read this table, so that a
//! parameter added here reaches every front end.

use scara_core::{Joint, JointType, Quantity};

/// How a parameter's value is held, read and written, with its accessors on
/// a core [`Joint`].
#[derive(Clone, Copy)]
pub enum Access {
    /// A number (the core checks its sign where it has one).
    Number {
        /// The value of a joint.
        get: fn(&Joint) -> f64,
        /// Sets it on a joint.
        set: fn(&mut Joint, f64),
    },
    /// A Coulomb friction `[at q̇ > 0, at q̇ < 0]`, signed as it adds to τ;
    /// written as one magnitude f when it is `[f, −f]`.
    Coulomb {
        /// The value of a joint.
        get: fn(&Joint) -> [f64; 2],
        /// Sets it on a joint.
        set: fn(&mut Joint, [f64; 2]),
    },
    /// Position limits `[lower, upper]`, ±inf for no limit on a side; `None` for none.
    Limits {
        /// The value of a joint.
        get: fn(&Joint) -> Option<[f64; 2]>,
        /// Sets it on a joint.
        set: fn(&mut Joint, Option<[f64; 2]>),
    },
    /// A number that may be absent (a limit a joint need not have).
    OptionalNumber {
        /// The value of a joint.
        get: fn(&Joint) -> Option<f64>,
        /// Sets it on a joint.
        set: fn(&mut Joint, Option<f64>),
    },
}

/// A parameter's value, whichever its [`Access`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Value {
    /// Of [`Access::Number`].
    Number(f64),
    /// Of [`Access::Coulomb`].
    Coulomb([f64; 2]),
    /// Of [`Access::Limits`].
    Limits(Option<[f64; 2]>),
    /// Of [`Access::OptionalNumber`].
    OptionalNumber(Option<f64>),
}

/// One joint parameter.
pub struct Parameter {
    /// Its key in a robot file, its keyword and attribute in Python (unless
    /// [`Parameter::python`] says otherwise) and its name in `info`.
    pub key: &'static str,
    /// Its name in Python where that differs from the key.
    pub python: Option<&'static str>,
    /// The Robotics Toolbox's attribute of a link holding it, if the toolbox
    /// has one; Python accepts it as a keyword beside scara's name.
    pub rtb: Option<&'static str>,
    /// The quantity core errors name it by.
    pub quantity: Quantity,
    /// What it is, one phrase.
    pub description: &'static str,
    /// Its unit at a revolute and at a prismatic joint, SI.
    pub units: [&'static str; 2],
    /// Whether a robot file gives it in its `angles` unit (per that unit) at a revolute joint.
    pub angular: bool,
    /// How it is held, read and written.
    pub access: Access,
}

impl Parameter {
    /// Its name in Python.
    pub fn python_name(&self) -> &'static str {
        self.python.unwrap_or(self.key)
    }

    /// Its unit at a joint of `kind`.
    pub fn unit(&self, kind: JointType) -> &'static str {
        match kind {
            JointType::Revolute => self.units[0],
            JointType::Prismatic => self.units[1],
        }
    }

    /// Its units, as a help text gives them: one, or "revolute or prismatic".
    pub fn units_text(&self) -> String {
        match self.units {
            [r, p] if r == p => r.to_string(),
            [r, p] => format!("{r} or {p}"),
        }
    }

    /// Its value at `joint`.
    pub fn get(&self, joint: &Joint) -> Value {
        match self.access {
            Access::Number { get, .. } => Value::Number(get(joint)),
            Access::Coulomb { get, .. } => Value::Coulomb(get(joint)),
            Access::Limits { get, .. } => Value::Limits(get(joint)),
            Access::OptionalNumber { get, .. } => Value::OptionalNumber(get(joint)),
        }
    }

    /// Its value at a joint that does not give it.
    pub fn default_value(&self) -> Value {
        self.get(&Joint::default())
    }

    /// Whether `joint` gives it other than by default.
    pub fn is_set(&self, joint: &Joint) -> bool {
        self.get(joint) != self.default_value()
    }

    /// Its value at `joint` as plain numbers, every digit kept: one for a
    /// number, two for a pair, none for an absent limit.
    pub fn numbers(&self, joint: &Joint) -> Vec<f64> {
        match self.get(joint) {
            Value::Number(x) | Value::OptionalNumber(Some(x)) => vec![x],
            Value::Coulomb(pair) | Value::Limits(Some(pair)) => pair.to_vec(),
            Value::Limits(None) | Value::OptionalNumber(None) => Vec::new(),
        }
    }

    /// Sets it on `joint` from [`Parameter::numbers`]; `false` (and `joint`
    /// unchanged) when they are not of its form.
    pub fn set_numbers(&self, joint: &mut Joint, numbers: &[f64]) -> bool {
        match (self.access, numbers) {
            (Access::Number { set, .. }, &[x]) => set(joint, x),
            (Access::Coulomb { set, .. }, &[p, n]) => set(joint, [p, n]),
            (Access::Limits { set, .. }, &[l, u]) => set(joint, Some([l, u])),
            (Access::Limits { set, .. }, &[]) => set(joint, None),
            (Access::OptionalNumber { set, .. }, &[x]) => set(joint, Some(x)),
            (Access::OptionalNumber { set, .. }, &[]) => set(joint, None),
            _ => return false,
        }
        true
    }
}

macro_rules! field {
    ($($path:ident).+) => {
        (|j: &Joint| j.$($path).+, |j: &mut Joint, v| j.$($path).+ = v)
    };
}

/// A getter and a setter of one field of a joint.
type Accessors<T> = (fn(&Joint) -> T, fn(&mut Joint, T));

const fn number((get, set): Accessors<f64>) -> Access {
    Access::Number { get, set }
}

const fn coulomb((get, set): Accessors<[f64; 2]>) -> Access {
    Access::Coulomb { get, set }
}

const fn limits((get, set): Accessors<Option<[f64; 2]>>) -> Access {
    Access::Limits { get, set }
}

const fn optional((get, set): Accessors<Option<f64>>) -> Access {
    Access::OptionalNumber { get, set }
}

/// Every joint parameter, in the order files, tables and keywords list them.
pub const PARAMETERS: [Parameter; 10] = [
    Parameter {
        key: "viscous",
        python: None,
        rtb: None,
        quantity: Quantity::Viscous,
        description: "viscous friction at the joint",
        units: ["N·m·s/rad", "N·s/m"],
        angular: false,
        access: number(field!(friction.viscous)),
    },
    Parameter {
        key: "coulomb",
        python: None,
        rtb: None,
        quantity: Quantity::Coulomb,
        description: "Coulomb friction at the joint, (at q̇ > 0, at q̇ < 0), signed",
        units: ["N·m", "N"],
        angular: false,
        access: coulomb(field!(friction.coulomb)),
    },
    Parameter {
        key: "armature",
        python: None,
        rtb: None,
        quantity: Quantity::Armature,
        description: "armature (reflected rotor inertia at the joint)",
        units: ["kg·m²", "kg"],
        angular: false,
        access: number(field!(armature)),
    },
    Parameter {
        key: "gear_ratio",
        python: None,
        rtb: Some("G"),
        quantity: Quantity::GearRatio,
        description: "the drive's gear ratio G, motor speed over joint speed (1 without a gearbox)",
        units: ["1", "rad/m"],
        angular: false,
        access: number(field!(drive.gear_ratio)),
    },
    Parameter {
        key: "motor_inertia",
        python: None,
        rtb: Some("Jm"),
        quantity: Quantity::MotorInertia,
        description: "the motor's rotor inertia Jm, motor side (G²·Jm at the joint)",
        units: ["kg·m²", "kg·m²"],
        angular: false,
        access: number(field!(drive.motor_inertia)),
    },
    Parameter {
        key: "motor_viscous",
        python: None,
        rtb: Some("B"),
        quantity: Quantity::MotorViscous,
        description: "the motor's viscous friction B, motor side (G²·B at the joint)",
        units: ["N·m·s/rad", "N·m·s/rad"],
        angular: false,
        access: number(field!(drive.motor_viscous)),
    },
    Parameter {
        key: "motor_coulomb",
        python: None,
        rtb: Some("Tc"),
        quantity: Quantity::MotorCoulomb,
        description: "the motor's Coulomb friction Tc, (at q̇ > 0, at q̇ < 0), motor side, signed (|G|·Tc at the joint)",
        units: ["N·m", "N·m"],
        angular: false,
        access: coulomb(field!(drive.motor_coulomb)),
    },
    Parameter {
        key: "limits",
        python: Some("qlim"),
        rtb: Some("qlim"),
        quantity: Quantity::PositionLimits,
        description: "position limits (lower, upper), -inf or inf for no limit on a side; none if absent",
        units: ["rad", "m"],
        angular: true,
        access: limits(field!(limits.position)),
    },
    Parameter {
        key: "velocity_limit",
        python: None,
        rtb: None,
        quantity: Quantity::VelocityLimit,
        description: "velocity limit; none if absent",
        units: ["rad/s", "m/s"],
        angular: true,
        access: optional(field!(limits.velocity)),
    },
    Parameter {
        key: "effort_limit",
        python: None,
        rtb: None,
        quantity: Quantity::EffortLimit,
        description: "effort limit; none if absent",
        units: ["N·m", "N"],
        angular: false,
        access: optional(field!(limits.effort)),
    },
];

/// The SI unit of `quantity` at a joint of `kind`: of its state (q, q̇, q̈),
/// its torque or force, or one of its [`PARAMETERS`]; `None` for other quantities.
pub fn unit(quantity: Quantity, kind: JointType) -> Option<&'static str> {
    let [revolute, prismatic] = match quantity {
        Quantity::Position => ["rad", "m"],
        Quantity::Velocity => ["rad/s", "m/s"],
        Quantity::Acceleration => ["rad/s²", "m/s²"],
        Quantity::Torque => ["N·m", "N"],
        q => return parameter_of(q).map(|p| p.unit(kind)),
    };
    Some(match kind {
        JointType::Revolute => revolute,
        JointType::Prismatic => prismatic,
    })
}

/// The parameter of robot-file key `key`.
pub fn parameter(key: &str) -> Option<&'static Parameter> {
    PARAMETERS.iter().find(|p| p.key == key)
}

/// The parameter core errors name by `quantity`.
pub fn parameter_of(quantity: Quantity) -> Option<&'static Parameter> {
    PARAMETERS.iter().find(|p| p.quantity == quantity)
}

/// The parameter of Python keyword `name`, scara's or the Robotics Toolbox's.
pub fn python_parameter(name: &str) -> Option<&'static Parameter> {
    PARAMETERS.iter().find(|p| p.python_name() == name || p.rtb == Some(name))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each accessor reaches its own field: setting one parameter changes
    /// that parameter alone.
    #[test]
    fn each_parameter_sets_its_own_field() {
        for (i, p) in PARAMETERS.iter().enumerate() {
            let mut joint = Joint::default();
            match p.access {
                Access::Number { set, .. } => set(&mut joint, 0.25),
                Access::Coulomb { set, .. } => set(&mut joint, [0.25, -0.5]),
                Access::Limits { set, .. } => set(&mut joint, Some([-0.25, 0.5])),
                Access::OptionalNumber { set, .. } => set(&mut joint, Some(0.25)),
            }
            for (k, other) in PARAMETERS.iter().enumerate() {
                assert_eq!(other.is_set(&joint), i == k, "setting {} changed {}", p.key, other.key);
            }
            let mut again = Joint::default();
            assert!(p.set_numbers(&mut again, &p.numbers(&joint)), "{}", p.key);
            assert_eq!(again, joint, "{}", p.key);
            assert!(!p.set_numbers(&mut again, &[1.0, 2.0, 3.0]), "{}", p.key);
            assert!(parameter(p.key).is_some_and(|q| q.key == p.key));
            assert!(parameter_of(p.quantity).is_some_and(|q| q.key == p.key));
        }
    }
}
