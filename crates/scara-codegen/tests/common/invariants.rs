//! What the generator must do with any robot a loader accepts, shared (by
//! path) with the fuzz target `codegen_robot`, so that a crash there and a
//! failure here mean the same thing. A violation is `invariant-name: details`.
//!
//! - `generate-refused`: every function, in C and Rust, f64 and f32, with and
//!   without friction, is generated, or refused for the two reasons a loaded
//!   robot can give (more joints than [`MAX_DOF`]; f32 code of a number f32
//!   cannot hold).
//! - `generate-deterministic`: generating again gives the same bytes.
//! - `generate-dof`: the files say the robot's number of joints.
//! - `generate-comment`: every comment of the C ends where it should (a
//!   name holding `*/` cannot end it early), and no comment line of the Rust
//!   runs on into code.
//! - `generate-trigraph`: no `??` in the C, which C99 reads as the start of
//!   a trigraph (`??/` is a backslash, and ends a comment's line early).
//! - `generate-literal`: no number is written as a word C or Rust does not
//!   know (`inf`, `nan`): non-finite values are `<math.h>`'s and `core`'s names.
//! - `operation-counts`: the operation counts are given for the same robot.
//! - `quarter-turns`: joints placed by rounded quarter turns are named, each
//!   off by more than nothing and at most a milliradian, and their exact
//!   turns cost no more operations than the rounded ones.

use scara_codegen::{
    generate, near_quarter_turns, operation_counts, Error, Function, GeneratedFile, Language, Options, Scalar, MAX_DOF,
};
use scara_io::LoadedRobot;

/// The most joints the checks generate code for: each robot is generated
/// eight ways, and a 64-joint robot's derivatives alone are 17 MB of C.
pub const MOST_JOINTS: usize = 16;

/// Every function named `robot`, in each language and scalar, with friction and without.
pub fn all_options() -> Vec<Options> {
    let mut all = Vec::new();
    for language in [Language::C, Language::Rust] {
        for scalar in [Scalar::F64, Scalar::F32] {
            for friction in [true, false] {
                all.push(Options { scalar, friction, ..Options::new(language, "robot") });
            }
        }
    }
    all
}

/// The invariants above, for a robot a loader accepted.
pub fn generated(loaded: &LoadedRobot) -> Result<(), String> {
    let dof = loaded.robot.dof();
    for options in all_options() {
        let context = format!("{:?}, {:?}, friction {}", options.language, options.scalar, options.friction);
        let first = generate(loaded, &options);
        let files = match &first {
            Ok(files) => files,
            Err(Error::TooManyJoints { .. }) if dof > MAX_DOF => continue,
            Err(Error::BeyondF32 { .. }) if options.scalar == Scalar::F32 => continue,
            Err(e) => return Err(format!("generate-refused: {context}: {e}")),
        };
        if generate(loaded, &options) != first {
            return Err(format!("generate-deterministic: {context}: a second run wrote other bytes"));
        }
        for file in files {
            text(file, options.language, dof).map_err(|e| format!("{e} ({context}, {})", file.name))?;
        }
    }
    match operation_counts(loaded, &Function::ALL, true) {
        Ok(counts) if counts.len() == Function::ALL.len() => {}
        Err(Error::TooManyJoints { .. }) if dof > MAX_DOF => {}
        other => return Err(format!("operation-counts: {other:?}")),
    }
    quarter_turns(loaded)
}

fn quarter_turns(loaded: &LoadedRobot) -> Result<(), String> {
    let Some(near) = near_quarter_turns(loaded, &Function::ALL, true) else { return Ok(()) };
    let off = |angle: f64| !(angle > 0.0 && angle <= 1e-3);
    if near.joints.is_empty() || near.joints.iter().any(|&(_, angle)| off(angle)) {
        return Err(format!("quarter-turns: joints and angles {:?}", near.joints));
    }
    if let Some(more) = near.operations.iter().find(|&&(_, given, exact)| exact > given) {
        return Err(format!("quarter-turns: exact turns cost more: {more:?}"));
    }
    if near.operations.len() != Function::ALL.len() || near.message().contains(['\n', '\r']) {
        return Err(format!("quarter-turns: {near:?} said as {:?}", near.message()));
    }
    Ok(())
}

fn text(file: &GeneratedFile, language: Language, dof: usize) -> Result<(), String> {
    let code = match language {
        Language::C => c_code(&file.text)?,
        Language::Rust => rust_code(&file.text)?,
    };
    let said = match language {
        Language::C if file.name.ends_with(".h") => Some(format!("#define ROBOT_DOF {dof}\n")),
        Language::Rust => Some(format!("pub const DOF: usize = {dof};\n")),
        Language::C => None,
    };
    if let Some(said) = said.filter(|said| !code.contains(said.as_str())) {
        return Err(format!("generate-dof: no `{}`", said.trim_end()));
    }
    let words = code.split(|c: char| !(c.is_ascii_alphanumeric() || c == '_'));
    // What printing a non-finite f64 gives (`{}`, `{:?}`, printf), which neither language reads.
    if let Some(word) = words.into_iter().find(|w| ["inf", "nan", "NaN", "infinity", "Infinity"].contains(w)) {
        return Err(format!("generate-literal: the word `{word}` in the code"));
    }
    Ok(())
}

/// The C without its comments; each `/*` must find its `*/`, and no `*/` may
/// stand outside a comment.
fn c_code(text: &str) -> Result<String, String> {
    if text.contains("??") {
        return Err("generate-trigraph: a `??` in the C".into());
    }
    let mut code = String::new();
    let mut rest = text;
    while let Some(open) = rest.find("/*") {
        let before = &rest[..open];
        if before.contains("*/") {
            return Err("generate-comment: a `*/` outside any comment".into());
        }
        code.push_str(before);
        let Some(close) = rest[open + 2..].find("*/") else {
            return Err("generate-comment: a comment that never ends".into());
        };
        rest = &rest[open + 2 + close + 2..];
    }
    if rest.contains("*/") {
        return Err("generate-comment: a `*/` outside any comment".into());
    }
    code.push_str(rest);
    Ok(code)
}

/// The Rust without its comments: every line's `//` comment ends the line,
/// and the lines are split only at `\n` (what ends a Rust comment).
fn rust_code(text: &str) -> Result<String, String> {
    if let Some(c) = text.chars().find(|&c| c.is_control() && c != '\n') {
        return Err(format!("generate-comment: the control character {c:?} in the Rust"));
    }
    Ok(text.lines().map(|line| line.split_once("//").map_or(line, |(code, _)| code)).collect::<Vec<_>>().join("\n"))
}
