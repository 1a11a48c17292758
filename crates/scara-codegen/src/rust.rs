//! The Rust writer: `NAME.rs`, a module that compiles under `#![no_std]`
//! with nothing beyond `core`: `pub const DOF`, the functions on arrays of
//! `DOF`, and its own sine and cosine (core has none).

use std::fmt::Write;

use crate::emit::{decimal, input_name};
use crate::options::{Function, GeneratedFile, Scalar};
use crate::source::{body, uses_trigonometry, Source};

pub(crate) struct Syntax(pub Scalar);

impl crate::emit::Syntax for Syntax {
    fn literal(&self, value: f64) -> String {
        let real = if self.0 == Scalar::F32 { "f32" } else { "f64" };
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

    fn sin_cos(&self, joint: usize, sin: Option<&str>, cos: Option<&str>) -> String {
        format!("let ({}, {}) = sin_cos(q[{joint}]);", sin.unwrap_or("_"), cos.unwrap_or("_"))
    }

    fn fail_if(&self, condition: &str) -> String {
        format!("if {condition} {{\n    return Err(NotPositiveDefinite);\n}}")
    }

    fn succeed(&self) -> &'static str {
        "Ok(())"
    }
}

/// (c₀ + r2 (c₁ + r2 (…))), the coefficients as written.
fn horner(coefficients: &[String]) -> String {
    match coefficients {
        [] => String::new(),
        [last] => last.clone(),
        [first, rest @ ..] => format!("{first} + r2 * ({})", horner(rest)),
    }
}

/// ±1/n! for n from `first` in steps of 2, `count` of them, the sign alternating from −.
fn inverse_factorials(first: u32, count: u32) -> Vec<String> {
    (0..count)
        .map(|k| {
            let n = first + 2 * k;
            let factorial: u64 = (1..=u64::from(n)).product();
            format!("{}1.0 / {factorial}.0", if k % 2 == 0 { "-" } else { "" })
        })
        .collect()
}

/// sin and cos for the module, as `core` has none: the angle less the
/// nearest multiple k of π/2 (π/2 in three parts, the first two short
/// enough that k times them is exact while |k| < 2¹⁹ in f64, 2¹³ in f32),
/// then the Taylor series of the remainder |r| ≤ π/4 to the term whose
/// successor is below half an ulp (r¹⁷ and r¹⁶ in f64, r⁹ and r¹⁰ in f32),
/// and the quadrant k mod 4.
fn sin_cos_source(scalar: Scalar) -> String {
    let (real, int, range, [head, middle, tail], terms) = match scalar {
        Scalar::F64 => {
            ("f64", "i64", "8e5", ["1.5707963267341256", "6.077100506303966e-11", "2.0222662487959506e-21"], 8)
        }
        Scalar::F32 => ("f32", "i32", "1e4", ["1.5703125", "4.837512969970703125e-4", "7.54978995489188216e-8"], 4),
    };
    let odd = horner(&inverse_factorials(3, terms));
    // cos: 1 − r²/2 + r⁴ (1/4! − r²/6! + …), the bracket of one term fewer in f64.
    let even: Vec<String> = inverse_factorials(4, if scalar == Scalar::F64 { terms - 1 } else { terms })
        .into_iter()
        .map(|c| c.strip_prefix('-').map_or_else(|| format!("-{c}"), str::to_string))
        .collect();
    let even = horner(&even);
    format!(
        "
/// (sin x, cos x), within about an ulp for |x| < {range} rad, with nothing but `core`.
#[inline]
#[allow(clippy::all, clippy::pedantic)]
fn sin_cos(x: {real}) -> ({real}, {real}) {{
    const HEAD: {real} = {head};
    const MIDDLE: {real} = {middle};
    const TAIL: {real} = {tail};
    let quarter = (x * core::{real}::consts::FRAC_2_PI + if x < 0.0 {{ -0.5 }} else {{ 0.5 }}) as {int};
    let k = quarter as {real};
    let r = ((x - k * HEAD) - k * MIDDLE) - k * TAIL;
    let r2 = r * r;
    let odd = {odd};
    let even = {even};
    let s = r + r * r2 * odd;
    let c = 1.0 - (0.5 * r2 - r2 * r2 * even);
    match quarter & 3 {{
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }}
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
    let real = match source.options.scalar {
        Scalar::F64 => "f64",
        Scalar::F32 => "f32",
    };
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
