//! Why a command did not succeed, and how that is told: the exit code and
//! the lines on stderr.

use std::io::Write;

use scara_io::{LoadError, LoadedRobot};

/// Why a command did not succeed.
pub enum Failure {
    /// Bad input or usage: exit 2.
    Input(Box<LoadError>),
    /// Bad input or usage, said in a line: exit 2.
    Usage(String),
    /// A check that ran and failed: exit 1, after printing the output.
    CheckFailed(String),
}

impl From<LoadError> for Failure {
    fn from(e: LoadError) -> Self {
        Failure::Input(Box::new(e))
    }
}

impl Failure {
    /// The process's exit code: 1 for a check that failed, 2 for bad input or usage.
    pub fn exit_code(&self) -> u8 {
        match self {
            Failure::CheckFailed(_) => 1,
            Failure::Input(_) | Failure::Usage(_) => 2,
        }
    }

    /// Tells the failure on `stderr`.
    pub fn print(&self, stderr: &mut impl Write) {
        match self {
            Failure::Input(e) => print_load_error(stderr, e),
            Failure::Usage(message) => {
                let _ = writeln!(stderr, "error: {message}");
            }
            Failure::CheckFailed(message) => {
                let _ = writeln!(stderr, "check failed: {message}");
            }
        }
    }
}

/// A load error as scara-io reports it (the one rendering, shared with Python).
fn print_load_error(stderr: &mut impl Write, e: &LoadError) {
    let _ = write!(stderr, "error: {}", e.report());
}

/// A path as it may be printed: control characters escaped
/// ([`scara_io::escape_controls`]), so that no input can clear or retitle a terminal.
pub fn printable_path(path: &std::path::Path) -> String {
    scara_io::escape_controls(&path.display().to_string()).into_owned()
}

/// Why a write or read failed, as a sentence without Rust's "(os error N)".
pub fn io_reason(e: &std::io::Error) -> String {
    let text = e.to_string();
    match text.find(" (os error") {
        Some(at) => text[..at].to_string(),
        None => text,
    }
}

/// Checks a result finite before it is shown ([`scara_core::check_finite_output`]):
/// `values` holds rows of one number per joint; an overflow is a failure
/// naming the joint and the quantity.
pub fn finite(loaded: &LoadedRobot, quantity: scara_core::Quantity, values: &[f64]) -> Result<(), Failure> {
    scara_core::check_finite_output(quantity, values, loaded.robot.dof()).map_err(core_failure(loaded))
}

/// A core error as a failure of bad input, its joint named as the robot
/// file names it ([`LoadedRobot::describe`]).
pub fn core_failure(loaded: &LoadedRobot) -> impl Fn(scara_core::Error) -> Failure + '_ {
    move |e| Failure::Usage(loaded.describe(&e))
}
