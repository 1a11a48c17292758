//! Why an identification step could not be done, in the robot's terms.

/// An identification error: each names what was wrong and what would do.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum IdentifyError {
    /// An array of samples has the wrong length.
    #[error("{what} has {found} values, expected {expected} ({samples} samples of {dof} joints)")]
    Length {
        /// Which array.
        what: &'static str,
        /// Values expected.
        expected: usize,
        /// Values found.
        found: usize,
        /// Samples implied by the first array.
        samples: usize,
        /// Joints of the robot.
        dof: usize,
    },
    /// A value is NaN or infinite.
    #[error("{what} of joint {joint} at sample {sample} is not a finite number ({value})")]
    NonFinite {
        /// Which array.
        what: &'static str,
        /// The sample (row), 0-based.
        sample: usize,
        /// The joint's name.
        joint: String,
        /// The value.
        value: f64,
    },
    /// No samples at all, where at least one is needed.
    #[error("the {what} has no samples: give at least one row")]
    NoSamples {
        /// What has none.
        what: &'static str,
    },
    /// Fewer samples than the parameters need.
    #[error("{samples} samples of {dof} joints give {rows} equations, fewer than the {parameters} base parameters: record a longer motion")]
    TooShort {
        /// Samples given.
        samples: usize,
        /// Joints.
        dof: usize,
        /// Equations (samples × joints).
        rows: usize,
        /// Base parameters.
        parameters: usize,
    },
    /// The motion does not excite a combination of base parameters: its
    /// singular value, relative to the largest of the column-scaled
    /// regressor, is below [`crate::base::RANK_TOLERANCE`], the rule that
    /// chose the base parameters.
    #[error("the data do not excite every base parameter: the regressor is rank deficient (condition number {condition:.3e} in its columns scaled to unit norm, past 1/{tolerance:e}, the rank tolerance of the base parameters), mostly in `{parameter}`; use an exciting motion (scara.excitation, scara-cli excite)")]
    RankDeficient {
        /// The base parameter weighing most in the least excited direction.
        parameter: String,
        /// Condition number of the column-scaled regressor.
        condition: f64,
        /// The rank tolerance it is past.
        tolerance: f64,
    },
    /// Weights that are not one positive finite number per joint.
    #[error("weights must be one positive finite number per joint ({dof}): {what}")]
    Weights {
        /// Joints.
        dof: usize,
        /// What is wrong.
        what: String,
    },
    /// Times that are not uniformly spaced, or do not increase.
    #[error("the sample times {what}: identify_from_samples needs uniformly spaced, increasing times")]
    Times {
        /// What is wrong.
        what: String,
    },
    /// A filter cutoff at or above the Nyquist frequency, or not positive.
    #[error("cutoff {cutoff} Hz must be positive and below the Nyquist frequency {nyquist} Hz (half the sample rate)")]
    Cutoff {
        /// The cutoff asked for.
        cutoff: f64,
        /// Half the sample rate.
        nyquist: f64,
    },
    /// No physically consistent robot reproduces the identified base parameters.
    #[error("no physically consistent robot reproduces the identified base parameters: `{parameter}` is off by {mismatch:.3e} ({sigmas:.1} standard deviations) after the fit; the estimate is physically impossible, often from too little excitation or biased data")]
    Inconsistent {
        /// The base parameter matched worst.
        parameter: String,
        /// Its mismatch.
        mismatch: f64,
        /// The mismatch in standard deviations.
        sigmas: f64,
    },
    /// Excitation settings out of range.
    #[error("excitation: {what}")]
    Excitation {
        /// What is wrong.
        what: String,
    },
    /// The work was stopped by the hook of [`crate::interruptible`].
    #[error("interrupted")]
    Interrupted,
    /// An error of the dynamics core.
    #[error("{0}")]
    Core(#[from] scara_core::Error),
}

/// A result of this crate.
pub type Result<T> = std::result::Result<T, IdentifyError>;
