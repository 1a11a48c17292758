//! The C99 writer: `NAME.h` with the `NAME_DOF` macro and the prototypes,
//! `NAME.c` with the functions. No heap, no globals: every value lives in
//! the call, so the functions are reentrant; only `<math.h>` is included.

use std::fmt::Write;

use crate::emit::{decimal, input_name};
use crate::options::{Function, GeneratedFile, Scalar};
use crate::source::{body, Source};

pub(crate) struct Syntax(pub Scalar);

impl crate::emit::Syntax for Syntax {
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

    fn sin_cos(&self, joint: usize, sin: Option<&str>, cos: Option<&str>) -> String {
        let (real, suffix) = (scalar_type(self.0), if self.0 == Scalar::F32 { "f" } else { "" });
        let mut lines = Vec::new();
        if let Some(s) = sin {
            lines.push(format!("const {real} {s} = sin{suffix}(q[{joint}]);"));
        }
        if let Some(c) = cos {
            lines.push(format!("const {real} {c} = cos{suffix}(q[{joint}]);"));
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
    text.replace("*/", "* /").replace("/*", "/ *").replace("??", "? ?")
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
    for (function, lowered) in &source.functions {
        let _ = writeln!(out, "\n{}\n{{", prototype(source, *function));
        out.push_str(&body(*function, source.joints.len(), lowered, &Syntax(scalar)));
        let _ = writeln!(out, "}}");
    }
    out
}

/// `NAME.h` and `NAME.c`.
pub(crate) fn files(source: &Source<'_>) -> Vec<GeneratedFile> {
    let name = &source.options.name;
    vec![
        GeneratedFile { name: format!("{name}.h"), text: header(source) },
        GeneratedFile { name: format!("{name}.c"), text: source_file(source) },
    ]
}
