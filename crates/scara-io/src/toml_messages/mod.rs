//! The messages of TOML files: a serde error of the `toml` crate, as a robot
//! file or a motion file met it, turned into a located [`LoadError`].

use crate::error::{did_you_mean, shorten, ErrorKind, LoadError};
use crate::motor::MOTOR_KEYS;
use crate::parameters::PARAMETERS;

mod lines;

use lines::{joint_at, key_at};

/// Keys of the robot file's top level, for "did you mean".
pub(crate) const TOP_KEYS: &[&str] = &[
    "name",
    "convention",
    "angles",
    "gravity",
    "base",
    "tool",
    "strict",
    "payload",
    "joints",
    "state",
    "motion",
    "frames",
];

/// The keys of a `[[joints]]` table other than its [`PARAMETERS`].
pub(crate) const PLACEMENT_KEYS: [&str; 16] = [
    "name",
    "type",
    "parent",
    "theta",
    "d",
    "a",
    "alpha",
    "xyz",
    "rpy",
    "quat",
    "axis",
    "placement",
    "link_frame",
    "mass",
    "com",
    "inertia",
];

/// Every key of a joint table: [`PLACEMENT_KEYS`], the parameters', then the motor's.
pub(crate) const JOINT_KEYS: [&str; PLACEMENT_KEYS.len() + PARAMETERS.len() + MOTOR_KEYS.len()] = {
    let mut keys = [""; PLACEMENT_KEYS.len() + PARAMETERS.len() + MOTOR_KEYS.len()];
    let mut i = 0;
    while i < PLACEMENT_KEYS.len() {
        keys[i] = PLACEMENT_KEYS[i];
        i += 1;
    }
    let mut k = 0;
    while k < PARAMETERS.len() {
        keys[i + k] = PARAMETERS[k].key;
        k += 1;
    }
    let mut m = 0;
    while m < MOTOR_KEYS.len() {
        keys[i + k + m] = MOTOR_KEYS[m];
        m += 1;
    }
    keys
};

/// Turns a serde error of the `toml` crate into a [`LoadError`], with "did you
/// mean" for unknown keys and values, and the joint the span falls in.
pub(crate) fn parse_error(err: &toml::de::Error, text: &str) -> LoadError {
    let message = err.message().trim().to_string();
    let span = err.span();
    let is_syntax = !message.starts_with("unknown field")
        && !message.starts_with("unknown variant")
        && !message.starts_with("invalid type")
        && !message.starts_with("missing field")
        && !message.starts_with("invalid length")
        && !message.starts_with("duplicate field");
    let kind = if is_syntax { ErrorKind::Syntax } else { ErrorKind::Format };
    let mut error = LoadError::new(kind, clean_message(&message).replace("expected f64", "expected a number"));
    let joint = span.as_ref().and_then(|s| joint_at(text, s.start).or_else(|| inline_joint_at(text, s.start)));
    if let Some(word) = backticked(&message) {
        if message.starts_with("unknown field") {
            let candidates = if joint.is_some() { &JOINT_KEYS[..] } else { TOP_KEYS };
            let accepted = expected_list(&message);
            let accepted: Vec<&str> = if accepted.is_empty() { candidates.to_vec() } else { accepted };
            error.message = format!("unknown key `{}`", shorten(word));
            error.quantity = Some(word.to_string());
            error.help = Some(match did_you_mean(word, accepted.iter().copied()) {
                Some(close) => format!("did you mean `{close}`? Accepted keys here: {}", accepted.join(", ")),
                None => format!("accepted keys here: {}", accepted.join(", ")),
            });
        } else if message.starts_with("unknown variant") {
            let accepted = expected_list(&message);
            error.message = format!("unknown value \"{}\"", shorten(word));
            error.help = Some(match did_you_mean(word, accepted.iter().copied()) {
                Some(close) => format!("did you mean \"{close}\"? Accepted: {}", quote_all(&accepted)),
                None => format!("accepted: {}", quote_all(&accepted)),
            });
        } else if message.starts_with("missing field") {
            error.message = format!("missing key `{}`", shorten(word));
            error.quantity = Some(word.to_string());
        }
    }
    if message.starts_with("invalid type") {
        error.help =
            Some("numbers are written like 1.0 or 180, vectors like [0.0, 0.0, -9.81], names in quotes".into());
    }
    if let Some((index, name)) = joint {
        error.joint = Some(name.unwrap_or_else(|| default_name(index)));
    }
    if let Some(span) = span {
        error = error.with_span(span);
        if error.quantity.is_none() {
            error.quantity = key_at(text, error.span.as_ref().map_or(0, |s| s.start));
        }
    }
    error
}

/// Which joint of an inline `joints = [{ … }, …]` byte `offset` falls in,
/// and its name if it has one, from the spans of the parsed document.
fn inline_joint_at(text: &str, offset: usize) -> Option<(usize, Option<String>)> {
    let document = toml::de::DeTable::parse(text).ok()?;
    let joints = document.get_ref().get("joints")?;
    let tables = joints.get_ref().as_array()?;
    let (index, table) = tables.iter().enumerate().find(|(_, t)| t.span().contains(&offset))?;
    let name = table.get_ref().as_table()?.get("name").and_then(|n| n.get_ref().as_str()).map(str::to_string);
    Some((index, name))
}

/// `"s"` after a count of `n` things, unless `n` is one.
pub(crate) fn plural(n: usize) -> &'static str {
    if n == 1 {
        ""
    } else {
        "s"
    }
}

/// The name of the joint at 0-based `index` when its table has no `name`.
pub(crate) fn default_name(index: usize) -> String {
    format!("j{}", index + 1)
}

fn clean_message(message: &str) -> String {
    message.lines().next().unwrap_or(message).trim_end_matches('.').to_string()
}

fn quote_all(words: &[&str]) -> String {
    words.iter().map(|w| format!("\"{w}\"")).collect::<Vec<_>>().join(", ")
}

/// The first `word` in backticks of a message.
fn backticked(message: &str) -> Option<&str> {
    let start = message.find('`')? + 1;
    let end = start + message[start..].find('`')?;
    Some(&message[start..end])
}

/// The names after "expected" in serde's messages: "expected one of `a`, `b`" or "expected `a` or `b`".
pub(crate) fn expected_list(message: &str) -> Vec<&str> {
    let Some(at) = message.find("expected") else { return Vec::new() };
    message[at..].split('`').skip(1).step_by(2).collect()
}
