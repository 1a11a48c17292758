//! The C99 writer: `NAME.h` with the `NAME_DOF` macro and the prototypes,
//! `NAME.c` with the functions. No heap, no globals: every value lives in
//! the call, so the functions are reentrant; only `<math.h>` is included.

use std::fmt::Write;

use crate::emit::{decimal, input_name, SinCos, Syntax as _};
use crate::options::{Function, GeneratedFile, Scalar};
use crate::source::{body, uses_trigonometry, Source};
use crate::trig;

/// The scalar type, and the name that prefixes the file's own functions.
pub(crate) struct Syntax<'a>(pub Scalar, pub &'a str);

impl crate::emit::Syntax for Syntax<'_> {
    fn literal(&self, value: f64) -> String {
        let suffix = if self.0 == Scalar::F32 { "f" } else { "" };
        match decimal(value, self.0) {
            Some(text) => format!("{text}{suffix}"),
            // <math.h>'s names (C99): an overflow the robot's numbers carry.
            // NAN is a float: cast, so that f64 code promotes nothing implicitly.
            None if value.is_nan() => if self.0 == Scalar::F32 { "NAN" } else { "((double)NAN)" }.into(),
            None => format!("{}HUGE_VAL{}", if value < 0.0 { "-" } else { "" }, suffix.to_uppercase()),
        }
    }

    fn coulomb(&self, x: &str, forward: &str, back: &str) -> String {
        let zero = self.literal(0.0);
        format!("{x} > {zero} ? {forward} : ({x} < {zero} ? {back} : {zero})")
    }

    fn unused(&self, input: &str) -> String {
        format!("(void){input};")
    }

    fn comment(&self, text: &str) -> String {
        format!("/* {} */", in_comment(text))
    }

    fn value(&self, name: &str, expression: &str) -> String {
        format!("const {} {name} = {expression};", scalar_type(self.0))
    }

    fn sin_cos(&self, joints: &[SinCos]) -> String {
        let (real, n) = (scalar_type(self.0), joints.len());
        let angles: Vec<String> = joints.iter().map(|j| format!("q[{}]", j.joint)).collect();
        let mut lines = vec![
            format!("{real} angle[{n}] = {{{}}}, sine[{n}], cosine[{n}];", angles.join(", ")),
            format!("{}_sin_cos({n}, angle, sine, cosine);", self.1),
        ];
        for (k, j) in joints.iter().enumerate() {
            lines.extend(j.sin.iter().map(|s| format!("const {real} {s} = sine[{k}];")));
            lines.extend(j.cos.iter().map(|c| format!("const {real} {c} = cosine[{k}];")));
        }
        lines.join("\n")
    }

    fn fail_if(&self, condition: &str) -> String {
        format!("if ({condition}) {{\n    return 1;\n}}")
    }

    fn succeed(&self) -> &'static str {
        "return 0;"
    }
}

fn scalar_type(scalar: Scalar) -> &'static str {
    match scalar {
        Scalar::F64 => "double",
        Scalar::F32 => "float",
    }
}

/// Text that cannot end the comment it is in nor open one inside it (which
/// `-Wall` warns of), nor form a trigraph: names are the user's.
fn in_comment(text: &str) -> String {
    let mut text = text.replace("*/", "* /").replace("/*", "/ *");
    // "???" leaves a "??" after one pass.
    while text.contains("??") {
        text = text.replace("??", "? ?");
    }
    text
}

/// `/* … */` of some lines, each indented by `indent`.
fn block_comment(out: &mut String, indent: &str, lines: &[String]) {
    let _ = writeln!(out, "{indent}/*");
    for line in lines {
        let line = in_comment(line);
        if line.is_empty() {
            let _ = writeln!(out, "{indent} *");
        } else {
            let _ = writeln!(out, "{indent} * {line}");
        }
    }
    let _ = writeln!(out, "{indent} */");
}

/// The prototype of `function`, without its `;` or body.
fn prototype(source: &Source<'_>, function: Function) -> String {
    let name = &source.options.name;
    let real = scalar_type(source.options.scalar);
    let dof = format!("{}_DOF", name.to_ascii_uppercase());
    let mut parameters: Vec<String> =
        function.inputs().iter().map(|&i| format!("const {real} {}[{dof}]", input_name(i))).collect();
    for (output, shape) in function.outputs() {
        parameters.push(format!("{real} {output}[{}]", shape.written(&dof)));
    }
    let returns = if function == Function::ForwardDynamics { "int" } else { "void" };
    format!("{returns} {name}_{}({})", function.name(), parameters.join(", "))
}

fn header(source: &Source<'_>) -> String {
    let name = &source.options.name;
    let upper = name.to_ascii_uppercase();
    let mut out = String::new();
    block_comment(&mut out, "", &source.preamble());
    let _ = writeln!(out, "#ifndef {upper}_H\n#define {upper}_H\n");
    let _ = writeln!(out, "#ifdef __cplusplus\nextern \"C\" {{\n#endif\n");
    let _ = writeln!(out, "/* Degrees of freedom: the length of q, qd, qdd and tau. */");
    let _ = writeln!(out, "#define {upper}_DOF {}\n", source.joints.len());
    for (function, _) in &source.functions {
        let mut lines: Vec<String> = function.description().lines().map(str::to_string).collect();
        if *function == Function::ForwardDynamics {
            lines.push("Returns 0, or 1 when M(q) is not positive definite.".into());
        }
        block_comment(&mut out, "", &lines);
        let _ = writeln!(out, "{};\n", prototype(source, *function));
    }
    let _ = writeln!(out, "#ifdef __cplusplus\n}}\n#endif\n\n#endif /* {upper}_H */");
    out
}

fn source_file(source: &Source<'_>) -> String {
    let name = &source.options.name;
    let scalar = source.options.scalar;
    let mut out = String::new();
    block_comment(&mut out, "", &source.preamble());
    let _ = writeln!(out, "#include <math.h>\n\n#include \"{name}.h\"");
    if uses_trigonometry(source) {
        out.push_str(&sin_cos_source(name, scalar));
    }
    for (function, lowered) in &source.functions {
        let _ = writeln!(out, "\n{}\n{{", prototype(source, *function));
        out.push_str(&body(*function, source.joints.len(), lowered, &Syntax(scalar, name)));
        let _ = writeln!(out, "}}");
    }
    out
}

/// |x| below which the C reduction's quotient fits the 16 bits of the
/// narrowest `int` C allows: |x|·2/π + ½ < 32,767.
const NARROWEST_INT_RANGE: f64 = 5e4;

/// The file's sine and cosine of n angles at once (see [`crate::trig`]),
/// a loop with no branch inside that the compiler runs in SIMD lanes (its
/// arrays `restrict` in C99, so that it needs no check that they overlap;
/// nothing for a C++ compiler, which has no `restrict`); if any angle is
/// beyond the range, infinite or NaN, all go to `<math.h>`'s instead, so
/// that every conversion to `int` is defined on any C99 target.
fn sin_cos_source(name: &str, scalar: Scalar) -> String {
    let syntax = Syntax(scalar, name);
    let real = scalar_type(scalar);
    let f = if scalar == Scalar::F32 { "f" } else { "" };
    let range = trig::Reduction::of(scalar).range.min(NARROWEST_INT_RANGE);
    let (shown, range) = (format!("{range:e}"), syntax.literal(range));
    let restrict = format!("{}_RESTRICT", name.to_ascii_uppercase());
    let two_over_pi = syntax.literal(std::f64::consts::FRAC_2_PI);
    let remainder: String =
        trig::remainder_sin_cos(scalar, &syntax).iter().map(|line| format!("        {line}\n")).collect();
    let [half, one] = [0.5, 1.0].map(|v| syntax.literal(v));
    format!(
        "
#if defined(__STDC_VERSION__) && __STDC_VERSION__ >= 199901L
#define {restrict} restrict
#else
#define {restrict}
#endif

/* sin and cos of n angles, within about an ulp for |x| < {shown} rad; beyond, <math.h>'s. */
static void {name}_sin_cos(int n, const {real} *{restrict} x, {real} *{restrict} sine, {real} *{restrict} cosine)
{{
    int i, within = 1;
    for (i = 0; i < n; ++i) {{
        within &= fabs{f}(x[i]) < {range};
    }}
    if (!within) {{
        for (i = 0; i < n; ++i) {{
            sine[i] = sin{f}(x[i]);
            cosine[i] = cos{f}(x[i]);
        }}
        return;
    }}
    for (i = 0; i < n; ++i) {{
        const {real} y = x[i];
        const {real} t = y * {two_over_pi};
        const int whole = (int)(t + copysign{f}({half}, t));
        const unsigned quarter = (unsigned)whole;
        const {real} k = ({real})whole;
{remainder}        const {real} swap = ({real})(quarter & 1u);
        const {real} keep = {one} - swap;
        sine[i] = ({one} - ({real})(quarter & 2u)) * (s * keep + c * swap);
        cosine[i] = ({one} - ({real})((quarter + 1u) & 2u)) * (c * keep + s * swap);
    }}
}}
"
    )
}

/// `NAME.h` and `NAME.c`.
pub(crate) fn files(source: &Source<'_>) -> Vec<GeneratedFile> {
    let name = &source.options.name;
    vec![
        GeneratedFile { name: format!("{name}.h"), text: header(source) },
        GeneratedFile { name: format!("{name}.c"), text: source_file(source) },
    ]
}
