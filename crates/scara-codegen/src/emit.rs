//! From a function's graph to statements of C or Rust: only the nodes its
//! outputs need, in the order they were made, one named value each, but
//! that a value used once and small is written into its one use, so that
//! the text reads as arithmetic rather than as a list of temporaries.

use crate::graph::{Graph, Id, Input, Node};
use crate::options::Scalar;

/// What differs between the languages inside an expression.
pub(crate) trait Syntax {
    /// A literal of the scalar type.
    fn literal(&self, value: f64) -> String;
    /// The Coulomb selection on speed `x`.
    fn coulomb(&self, x: &str, forward: &str, back: &str) -> String;
    /// The statement that marks parameter `input` as read (it is not).
    fn unused(&self, input: &str) -> String;
    /// A comment line.
    fn comment(&self, text: &str) -> String;
    /// The statement that names `expression`.
    fn value(&self, name: &str, expression: &str) -> String;
    /// The statements that name sin and cos of each `q[joint]` listed, each if wanted.
    fn sin_cos(&self, joints: &[SinCos]) -> String;
    /// The statement that returns failure when `condition` holds.
    fn fail_if(&self, condition: &str) -> String;
    /// The statement that returns success, for a function that can fail.
    fn succeed(&self) -> &'static str;
}

/// The operands of an expression are printed with the fewest parentheses
/// that keep its order of evaluation.
fn precedence(node: &Node) -> u8 {
    match node {
        Node::Add(..) | Node::Sub(..) => 1,
        Node::Mul(..) | Node::Div(..) => 2,
        _ => 3,
    }
}

/// A statement of a generated function's body.
pub(crate) enum Statement {
    /// A comment naming the link and quantity of what follows.
    Section(String),
    /// `name = expression`.
    Value { name: String, expression: String },
    /// sin and cos of the joints' q, all at once: they depend on q alone.
    SinCos(Vec<SinCos>),
}

/// sin and cos of joint `joint`'s q, under the names given (`None`: not needed).
pub(crate) struct SinCos {
    pub joint: usize,
    pub sin: Option<String>,
    pub cos: Option<String>,
}

/// The body of a generated function, in the terms of one language.
pub(crate) struct Lowered {
    pub statements: Vec<Statement>,
    /// The expression of each output entry.
    pub outputs: Vec<String>,
    /// The expressions that must be positive (forward dynamics' pivots).
    pub positive: Vec<String>,
    /// The input arrays the function reads.
    pub reads: Vec<Input>,
}

/// The name of an input array.
pub(crate) fn input_name(input: Input) -> &'static str {
    match input {
        Input::Position => "q",
        Input::Velocity => "qd",
        Input::Acceleration => "qdd",
        Input::Torque => "tau",
    }
}

/// Lowers the part of `g` that `outputs` and `positive` need.
pub(crate) fn lower(g: &Graph, outputs: &[Id], positive: &[Id], syntax: &dyn Syntax) -> Lowered {
    let live = g.live(outputs.iter().chain(positive).copied());
    let mut uses = vec![0usize; g.len()];
    for (at, _) in live.iter().enumerate().filter(|(_, &l)| l) {
        for operand in g.node(Id(at as u32)).operands() {
            uses[operand.0 as usize] += 1;
        }
    }
    // A value checked positive is also used after the check: never written in place.
    for id in outputs.iter().chain(positive).chain(positive) {
        uses[id.0 as usize] += 1;
    }
    // The text of each node as an operand, and its size in operations when written in place.
    let mut text: Vec<String> = vec![String::new(); g.len()];
    let mut inline_size = vec![0usize; g.len()];
    let mut inlined = vec![false; g.len()];
    let mut statements = Vec::new();
    let mut reads = Vec::new();
    let mut section = 0;
    let mut counter = 0;
    for at in 0..g.len() {
        if !live[at] {
            continue;
        }
        let id = Id(at as u32);
        let node = g.node(id);
        let operand = |o: Id, right: bool| -> String {
            let child = g.node(o);
            let t = &text[o.0 as usize];
            if !inlined[o.0 as usize] {
                return t.clone();
            }
            let (p, c) = (precedence(&node), precedence(&child));
            if c < p || (c == p && right) || matches!(child, Node::Neg(_)) {
                format!("({t})")
            } else {
                t.clone()
            }
        };
        let expression = match node {
            Node::Constant(bits) => {
                let value = f64::from_bits(bits);
                let literal = syntax.literal(value);
                text[at] = if value < 0.0 { format!("({literal})") } else { literal };
                continue;
            }
            Node::Input(input, index) => {
                if !reads.contains(&input) {
                    reads.push(input);
                }
                text[at] = format!("{}[{index}]", input_name(input));
                continue;
            }
            Node::Sin(joint) | Node::Cos(joint) => {
                text[at] = format!("{}{joint}", if matches!(node, Node::Sin(_)) { "s" } else { "c" });
                if !reads.contains(&Input::Position) {
                    reads.push(Input::Position);
                }
                // Every joint's pair made at once, where the first of them is needed.
                let (sin, cos) = (g.find(Node::Sin(joint)), g.find(Node::Cos(joint)));
                let first = [sin, cos].into_iter().flatten().filter(|s| live[s.0 as usize]).min();
                if first == Some(id) {
                    let name = |n: Option<Id>, prefix: &str| {
                        n.filter(|s| live[s.0 as usize]).map(|_| format!("{prefix}{joint}"))
                    };
                    let pair = SinCos { joint, sin: name(sin, "s"), cos: name(cos, "c") };
                    match statements.iter_mut().find_map(|s| match s {
                        Statement::SinCos(pairs) => Some(pairs),
                        _ => None,
                    }) {
                        Some(pairs) => pairs.push(pair),
                        None => {
                            mark_section(g, id, &mut section, &mut statements);
                            statements.push(Statement::SinCos(vec![pair]));
                        }
                    }
                }
                continue;
            }
            Node::Add(a, b) => format!("{} + {}", operand(a, false), operand(b, true)),
            Node::Sub(a, b) => format!("{} - {}", operand(a, false), operand(b, true)),
            Node::Mul(a, b) => format!("{} * {}", operand(a, false), operand(b, true)),
            Node::Div(a, b) => format!("{} / {}", operand(a, false), operand(b, true)),
            Node::Neg(a) => format!("-{}", operand(a, true)),
            Node::Coulomb(x, forward, back) => syntax.coulomb(
                &operand(x, false),
                &syntax.literal(f64::from_bits(forward)),
                &syntax.literal(f64::from_bits(back)),
            ),
        };
        let size = 1 + node
            .operands()
            .map(|o| if inlined[o.0 as usize] { inline_size[o.0 as usize] } else { 0 })
            .sum::<usize>();
        // Small and used once: written into its use. A Coulomb term keeps a
        // line of its own, its selection being the one branch of the code.
        if uses[at] == 1 && size <= 4 && !matches!(node, Node::Coulomb(..)) {
            inlined[at] = true;
            inline_size[at] = size;
            text[at] = expression;
            continue;
        }
        mark_section(g, id, &mut section, &mut statements);
        let name = format!("t{counter}");
        counter += 1;
        statements.push(Statement::Value { name: name.clone(), expression });
        text[at] = name;
    }
    let outputs = outputs.iter().map(|o| text[o.0 as usize].clone()).collect();
    let positive = positive.iter().filter(|p| g.constant_value(**p).is_none_or(|v| v.is_nan() || v <= 0.0));
    let positive = positive.map(|p| text[p.0 as usize].clone()).collect();
    Lowered { statements, outputs, positive, reads }
}

/// A section comment before `id` when it opens a section not yet shown.
fn mark_section(g: &Graph, id: Id, section: &mut u32, statements: &mut Vec<Statement>) {
    let number = g.section_number(id);
    if number != *section {
        *section = number;
        if let Some(title) = g.section_title(id) {
            statements.push(Statement::Section(title.to_string()));
        }
    }
}

/// A literal of `scalar` that reads back as `value` rounded to it: the
/// shortest decimal that does, with a point or an exponent; `None` for an
/// infinity or NaN, which each language names in its own way.
pub(crate) fn decimal(value: f64, scalar: Scalar) -> Option<String> {
    let (text, finite) = match scalar {
        Scalar::F64 => (format!("{value:?}"), value.is_finite()),
        Scalar::F32 => (format!("{:?}", value as f32), (value as f32).is_finite()),
    };
    if !finite {
        return None;
    }
    Some(if text.contains(['.', 'e', 'E']) { text } else { format!("{text}.0") })
}
