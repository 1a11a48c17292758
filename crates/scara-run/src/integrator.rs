//! The integrators of forward runs by name, with their tolerances checked:
//! one rule, and one wording, for the CLI's `--integrator`, `--rtol` and
//! `--atol` and Python's `integrator=`, `rtol=` and `atol=`.

use scara_core::simulate::Integrator;

use scara_io::{quote, short_number};

/// The integrators' names: classical Runge-Kutta, semi-implicit Euler and
/// adaptive Dormand-Prince 5(4).
pub const INTEGRATOR_NAMES: [&str; 3] = ["rk4", "euler", "dopri"];

/// The name of `integrator`, as [`integrator`] takes it.
pub fn integrator_name(integrator: &Integrator) -> &'static str {
    match integrator {
        Integrator::Rk4 => "rk4",
        Integrator::SemiImplicitEuler => "euler",
        Integrator::DormandPrince { .. } => "dopri",
    }
}

/// Why no integrator is made of a name and tolerances.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum IntegratorError {
    /// The name is none of [`INTEGRATOR_NAMES`].
    #[error("integrator is {}, expected \"rk4\", \"euler\" (semi-implicit) or \"dopri\" (Dormand-Prince 5(4))", quote(.0))]
    Unknown(String),
    /// Tolerances given to a fixed-step integrator, which has none.
    #[error("rtol and atol are the tolerances of the \"dopri\" integrator; they do not apply to \"{0}\"")]
    NotAdaptive(&'static str),
    /// A tolerance that is not a positive number.
    #[error("{name} is {}, but a tolerance must be a positive number", short_number(*.value))]
    NotPositive {
        /// `"rtol"` or `"atol"`.
        name: &'static str,
        /// What was given.
        value: f64,
    },
}

impl IntegratorError {
    /// The argument at fault: `"integrator"`, `"rtol"` or `"atol"`.
    pub fn quantity(&self) -> &'static str {
        match self {
            IntegratorError::Unknown(_) | IntegratorError::NotAdaptive(_) => "integrator",
            IntegratorError::NotPositive { name, .. } => name,
        }
    }
}

/// The integrator `name` of [`INTEGRATOR_NAMES`]; Dormand-Prince with
/// `rtol` and `atol`, each [`Integrator::DEFAULT_RTOL`] and
/// [`Integrator::DEFAULT_ATOL`] when not given.
///
/// # Errors
/// An unknown name, tolerances given to a fixed-step integrator, or a
/// tolerance that is not positive and finite.
///
/// ```
/// use scara_core::simulate::Integrator;
/// assert_eq!(scara_run::integrator("rk4", None, None), Ok(Integrator::Rk4));
/// let adaptive = scara_run::integrator("dopri", Some(1e-9), None).unwrap();
/// assert_eq!(adaptive, Integrator::DormandPrince { rtol: 1e-9, atol: Integrator::DEFAULT_ATOL });
/// // One wording for every front end, naming the argument at fault.
/// let err = scara_run::integrator("euler", Some(1e-9), None).unwrap_err();
/// assert_eq!(err.quantity(), "integrator");
/// assert!(err.to_string().contains("do not apply to \"euler\""), "{err}");
/// ```
pub fn integrator(name: &str, rtol: Option<f64>, atol: Option<f64>) -> Result<Integrator, IntegratorError> {
    let fixed = match name {
        "rk4" => Some(Integrator::Rk4),
        "euler" => Some(Integrator::SemiImplicitEuler),
        "dopri" => None,
        other => return Err(IntegratorError::Unknown(other.to_string())),
    };
    if let Some(fixed) = fixed {
        if rtol.is_some() || atol.is_some() {
            return Err(IntegratorError::NotAdaptive(integrator_name(&fixed)));
        }
        return Ok(fixed);
    }
    let rtol = rtol.unwrap_or(Integrator::DEFAULT_RTOL);
    let atol = atol.unwrap_or(Integrator::DEFAULT_ATOL);
    for (name, value) in [("rtol", rtol), ("atol", atol)] {
        if !(value.is_finite() && value > 0.0) {
            return Err(IntegratorError::NotPositive { name, value });
        }
    }
    Ok(Integrator::DormandPrince { rtol, atol })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_name_makes_its_integrator_and_tolerances_are_checked_once() {
        for name in INTEGRATOR_NAMES {
            assert_eq!(integrator_name(&integrator(name, None, None).unwrap()), name);
        }
        assert_eq!(
            integrator("dopri", Some(1e-6), None),
            Ok(Integrator::DormandPrince { rtol: 1e-6, atol: Integrator::DEFAULT_ATOL })
        );
        assert_eq!(integrator("rk4", None, Some(1e-6)), Err(IntegratorError::NotAdaptive("rk4")));
        for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            let e = integrator("dopri", None, Some(bad)).unwrap_err();
            assert_eq!(e.quantity(), "atol");
            assert!(e.to_string().starts_with(&format!("atol is {bad}, but a tolerance must be a positive")), "{e}");
        }
        assert_eq!(integrator("rk45", None, None).unwrap_err().quantity(), "integrator");
    }
}
