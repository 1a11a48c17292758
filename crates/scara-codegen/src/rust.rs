//! The Rust writer: `NAME.rs`, a module that compiles under `#![no_std]`
//! with nothing beyond `core`: `pub const DOF`, the functions on arrays of
//! `DOF`, and its own sine and cosine (core has none).

use std::fmt::Write;

use crate::emit::{decimal, input_name, Statement};
use crate::options::{Function, GeneratedFile, Scalar};
use crate::source::{output_entries, Source};

pub(crate) struct Syntax(pub Scalar);

impl crate::emit::Syntax for Syntax {
    fn literal(&self, value: f64) -> String {
        decimal(value, self.0)
    }

    fn coulomb(&self, x: &str, forward: &str, back: &str) -> String {
        format!("if {x} > 0.0 {{ {forward} }} else if {x} < 0.0 {{ {back} }} else {{ 0.0 }}")
    }
}

/// sin and cos in f64 for the module: the angle less the nearest multiple
/// k of π/2 (π/2 in three parts, the first two short enough that k times
/// them is exact for |k| < 2¹⁹), then the Taylor series of the remainder
/// |r| ≤ π/4 to r¹⁷ and r¹⁶, whose next terms are below half an ulp, and
/// the quadrant k mod 4. Within about an ulp of libm for |x| < 8·10⁵ rad.
const SIN_COS_F64: &str = "
/// (sin x, cos x), within about an ulp for |x| < 8e5 rad, with nothing but `core`.
#[inline]
fn sin_cos(x: f64) -> (f64, f64) {
    const HEAD: f64 = 1.5707963267341256;
    const MIDDLE: f64 = 6.077100506303966e-11;
    const TAIL: f64 = 2.0222662487959506e-21;
    let quarter = (x * core::f64::consts::FRAC_2_PI + if x < 0.0 { -0.5 } else { 0.5 }) as i64;
    let k = quarter as f64;
    let r = ((x - k * HEAD) - k * MIDDLE) - k * TAIL;
    let r2 = r * r;
    let odd = -1.0 / 6.0 + r2 * (1.0 / 120.0 + r2 * (-1.0 / 5040.0 + r2 * (1.0 / 362880.0
        + r2 * (-1.0 / 39916800.0 + r2 * (1.0 / 6227020800.0 + r2 * (-1.0 / 1307674368000.0
        + r2 * (1.0 / 355687428096000.0)))))));
    let even = 1.0 / 24.0 + r2 * (-1.0 / 720.0 + r2 * (1.0 / 40320.0 + r2 * (-1.0 / 3628800.0
        + r2 * (1.0 / 479001600.0 + r2 * (-1.0 / 87178291200.0 + r2 * (1.0 / 20922789888000.0))))));
    let s = r + r * r2 * odd;
    let c = 1.0 - (0.5 * r2 - r2 * r2 * even);
    match quarter & 3 {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
}
";

/// The same in f32: π/2 in three parts of 11, 24 and 24 bits, the series to
/// r⁹ and r¹⁰. Within about an ulp of f32 for |x| < 10⁴ rad.
const SIN_COS_F32: &str = "
/// (sin x, cos x), within about an ulp of f32 for |x| < 1e4 rad, with nothing but `core`.
#[inline]
fn sin_cos(x: f32) -> (f32, f32) {
    const HEAD: f32 = 1.5703125;
    const MIDDLE: f32 = 4.837512969970703125e-4;
    const TAIL: f32 = 7.54978995489188216e-8;
    let quarter = (x * core::f32::consts::FRAC_2_PI + if x < 0.0 { -0.5 } else { 0.5 }) as i32;
    let k = quarter as f32;
    let r = ((x - k * HEAD) - k * MIDDLE) - k * TAIL;
    let r2 = r * r;
    let odd = -1.0 / 6.0 + r2 * (1.0 / 120.0 + r2 * (-1.0 / 5040.0 + r2 * (1.0 / 362880.0)));
    let even = 1.0 / 24.0 + r2 * (-1.0 / 720.0 + r2 * (1.0 / 40320.0 + r2 * (-1.0 / 3628800.0)));
    let s = r + r * r2 * odd;
    let c = 1.0 - (0.5 * r2 - r2 * r2 * even);
    match quarter & 3 {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
}
";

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
    let real = match source.options.scalar {
        Scalar::F64 => "f64",
        Scalar::F32 => "f32",
    };
    let mut out = String::new();
    doc_lines(&mut out, "//!", &source.preamble());
    let _ = writeln!(out, "//!\n//! A module for `#![no_std]` code: it needs nothing beyond `core`.\n");
    // The unrolled arithmetic is written as the recursion gives it, not as a person would.
    let _ = writeln!(out, "#![allow(clippy::all, clippy::pedantic, unused_parens)]\n");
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
    let mut trigonometry = false;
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
            "#[allow(non_snake_case)]\npub fn {}({}){returns} {{",
            function.name(),
            parameters.join(", ")
        );
        for input in function.inputs() {
            if !lowered.reads.contains(input) {
                let _ = writeln!(out, "    let _ = {};", input_name(*input));
            }
        }
        for statement in &lowered.statements {
            match statement {
                Statement::Section(title) => {
                    let _ = writeln!(out, "    // {title}");
                }
                Statement::Value { name, expression } => {
                    let _ = writeln!(out, "    let {name} = {expression};");
                }
                Statement::SinCos { joint, sin, cos } => {
                    trigonometry = true;
                    let (s, c) = (sin.as_deref().unwrap_or("_"), cos.as_deref().unwrap_or("_"));
                    let _ = writeln!(out, "    let ({s}, {c}) = sin_cos(q[{joint}]);");
                }
            }
        }
        if !lowered.positive.is_empty() {
            let failed: Vec<String> = lowered.positive.iter().map(|p| format!("!({p} > 0.0)")).collect();
            let _ =
                writeln!(out, "    if {} {{\n        return Err(NotPositiveDefinite);\n    }}", failed.join(" || "));
        }
        for (output, i, expression) in output_entries(*function, source.joints.len(), &lowered.outputs) {
            let _ = writeln!(out, "    {output}[{i}] = {expression};");
        }
        if *function == Function::ForwardDynamics {
            let _ = writeln!(out, "    Ok(())");
        }
        let _ = writeln!(out, "}}");
    }
    if trigonometry {
        out.push_str(match source.options.scalar {
            Scalar::F64 => SIN_COS_F64,
            Scalar::F32 => SIN_COS_F32,
        });
    }
    GeneratedFile { name: format!("{}.rs", source.options.name), text: out }
}
