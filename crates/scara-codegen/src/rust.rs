//! The Rust writer: `NAME.rs`, a module that compiles under `#![no_std]`
//! with nothing beyond `core`: `pub const DOF`, the functions on arrays of
//! `DOF`, and its own sine and cosine (core has none).

use std::fmt::Write;

use crate::emit::{decimal, input_name, SinCos};
use crate::options::{Function, GeneratedFile, Scalar};
use crate::source::{body, uses_trigonometry, Source};
use crate::trig;

pub(crate) struct Syntax(pub Scalar);

impl crate::emit::Syntax for Syntax {
    fn literal(&self, value: f64) -> String {
        let real = scalar_type(self.0);
        match decimal(value, self.0) {
            Some(text) => text,
            None if value.is_nan() => format!("{real}::NAN"),
            None => format!("{}{real}::INFINITY", if value < 0.0 { "-" } else { "" }),
        }
    }

    fn coulomb(&self, x: &str, forward: &str, back: &str) -> String {
        format!("if {x} > 0.0 {{ {forward} }} else if {x} < 0.0 {{ {back} }} else {{ 0.0 }}")
    }

    fn unused(&self, input: &str) -> String {
        format!("let _ = {input};")
    }

    fn comment(&self, text: &str) -> String {
        format!("// {text}")
    }

    fn value(&self, name: &str, expression: &str) -> String {
        format!("let {name} = {expression};")
    }

    fn sin_cos(&self, joints: &[SinCos]) -> String {
        let pair = |j: &SinCos| {
            format!(
                "let ({}, {}) = sin_cos(q[{}]);",
                j.sin.as_deref().unwrap_or("_"),
                j.cos.as_deref().unwrap_or("_"),
                j.joint
            )
        };
        joints.iter().map(pair).collect::<Vec<_>>().join("\n")
    }

    fn fail_if(&self, condition: &str) -> String {
        format!("if {condition} {{\n    return Err(NotPositiveDefinite);\n}}")
    }

    fn succeed(&self) -> &'static str {
        "Ok(())"
    }
}

/// The Rust type of `scalar`.
fn scalar_type(scalar: Scalar) -> &'static str {
    match scalar {
        Scalar::F64 => "f64",
        Scalar::F32 => "f32",
    }
}

/// sin and cos for the module, as `core` has none (see [`crate::trig`]).
/// The conversion to i32 saturates, so that an angle beyond the range
/// (or NaN) still gives a number (or NaN), never a panic.
fn sin_cos_source(scalar: Scalar) -> String {
    let real = scalar_type(scalar);
    let range = trig::Reduction::of(scalar).range;
    let remainder: String =
        trig::remainder_sin_cos(scalar, &Syntax(scalar)).iter().map(|line| format!("    {line}\n")).collect();
    format!(
        "
/// (sin x, cos x), within about an ulp for |x| < {range:e} rad, with nothing but `core`.
#[inline]
#[allow(clippy::all, clippy::pedantic)]
fn sin_cos(x: {real}) -> ({real}, {real}) {{
    let y = x;
    let t = y * core::{real}::consts::FRAC_2_PI;
    let quarter = (t + if t < 0.0 {{ -0.5 }} else {{ 0.5 }}) as i32;
    let k = quarter as {real};
{remainder}    let swap = (quarter & 1) as {real};
    let keep = 1.0 - swap;
    let sin_sign = 1.0 - (quarter & 2) as {real};
    let cos_sign = 1.0 - (quarter.wrapping_add(1) & 2) as {real};
    (sin_sign * (s * keep + c * swap), cos_sign * (c * keep + s * swap))
}}
"
    )
}

fn doc_lines(out: &mut String, prefix: &str, lines: &[String]) {
    for line in lines {
        if line.is_empty() {
            let _ = writeln!(out, "{prefix}");
        } else {
            let _ = writeln!(out, "{prefix} {line}");
        }
    }
}

/// `NAME.rs`.
pub(crate) fn file(source: &Source<'_>) -> GeneratedFile {
    let real = scalar_type(source.options.scalar);
    let mut out = String::new();
    // Plain comments and attributes on items, never inner ones: the file is
    // a module (`mod NAME;`) or the body of one (`include!` from OUT_DIR).
    doc_lines(&mut out, "//", &source.preamble());
    let _ = writeln!(
        out,
        "//\n// For `#![no_std]` code: it needs nothing beyond `core`. Use it as a module\n\
         // (`mod {name};`) or include it in one (`mod {name} {{ include!(...); }}`).\n",
        name = source.options.name
    );
    let _ = writeln!(
        out,
        "/// Degrees of freedom: the length of q, qd, qdd and tau.\npub const DOF: usize = {};",
        source.joints.len()
    );
    let forward = source.functions.iter().any(|(f, _)| *f == Function::ForwardDynamics);
    if forward {
        let _ = writeln!(
            out,
            "\n/// The mass matrix at q is not positive definite (or not a number): no q̈ solves it.\n\
             #[derive(Clone, Copy, Debug, PartialEq, Eq)]\npub struct NotPositiveDefinite;"
        );
    }
    for (function, lowered) in &source.functions {
        let _ = writeln!(out);
        let mut lines: Vec<String> = function.description().lines().map(str::to_string).collect();
        if *function == Function::ForwardDynamics {
            lines.push(String::new());
            lines.push("# Errors".into());
            lines.push("`NotPositiveDefinite` when M(q) is not positive definite.".into());
        }
        doc_lines(&mut out, "///", &lines);
        let mut parameters: Vec<String> =
            function.inputs().iter().map(|&i| format!("{}: &[{real}; DOF]", input_name(i))).collect();
        for (output, shape) in function.outputs() {
            parameters.push(format!("{output}: &mut [{real}; {}]", shape.written("DOF")));
        }
        let returns = if *function == Function::ForwardDynamics { " -> Result<(), NotPositiveDefinite>" } else { "" };
        let _ = writeln!(
            out,
            "#[allow(non_snake_case, unused_parens, clippy::all, clippy::pedantic)]\npub fn {}({}){returns} {{",
            function.name(),
            parameters.join(", ")
        );
        out.push_str(&body(*function, source.joints.len(), lowered, &Syntax(source.options.scalar)));
        let _ = writeln!(out, "}}");
    }
    if uses_trigonometry(source) {
        out.push_str(&sin_cos_source(source.options.scalar));
    }
    GeneratedFile { name: format!("{}.rs", source.options.name), text: out }
}
