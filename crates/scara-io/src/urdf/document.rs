//! The XML of a URDF file, parsed once: the limits a file must keep, the one
//! `<robot>`, and its attributes read as names and numbers, each fault
//! located at the attribute or element in the text.
//!
//! roxmltree builds the document without recursion and in linear time, so
//! neither deep nesting nor unclosed tags can exhaust the stack or the
//! clock; the node limit bounds its memory. Internal DTD entities are
//! expanded (roxmltree refuses entity loops and billion-laughs growth);
//! external entities are refused, so no other file is ever read.

use std::ops::Range;

use roxmltree::{Attribute, Document, Node, ParsingOptions};

use crate::error::{ErrorKind, LoadError, Result};
use crate::names::{name_fault, NameRole};

/// The most XML nodes (elements, texts, comments) a URDF file may hold: a
/// hundred times a humanoid's file with all its meshes named, and a bound on
/// the memory a hostile file can make the parser take (about 100 bytes a node).
pub(crate) const MAX_NODES: u32 = 1_000_000;

/// The XML formats of robots scara reads, one parse and one set of limits
/// for both: their names and roots in messages.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Dialect {
    Urdf,
    Mjcf,
}

impl Dialect {
    /// The dialect of an XML text by the name of its first element (before
    /// it is parsed, so that a parse error names the right format): MJCF
    /// for `<mujoco`, URDF otherwise. Comments, the XML declaration and a
    /// DTD before the root are passed over.
    pub(crate) fn of(text: &str) -> Dialect {
        let mut rest = text;
        loop {
            rest = rest.trim_start();
            // A DTD names the root, and may hold `>` in its declarations.
            if let Some(doctype) = rest.strip_prefix("<!DOCTYPE") {
                rest = doctype.trim_start();
                break;
            }
            let skip = if rest.starts_with("<!--") {
                rest.find("-->").map(|e| e + 3)
            } else if rest.starts_with("<?") || rest.starts_with("<!") {
                rest.find('>').map(|e| e + 1)
            } else {
                break;
            };
            let Some(skip) = skip else { break };
            rest = &rest[skip..];
        }
        let root = rest.strip_prefix('<').unwrap_or(rest);
        let name = root.split(|c: char| c.is_whitespace() || matches!(c, '>' | '/' | '[')).next().unwrap_or("");
        if name == "mujoco" {
            Dialect::Mjcf
        } else {
            Dialect::Urdf
        }
    }

    /// `URDF` or `MJCF`.
    pub(crate) const fn name(self) -> &'static str {
        match self {
            Dialect::Urdf => "URDF",
            Dialect::Mjcf => "MJCF",
        }
    }

    /// The root element's name.
    pub(crate) const fn root(self) -> &'static str {
        match self {
            Dialect::Urdf => "robot",
            Dialect::Mjcf => "mujoco",
        }
    }

    /// The help of syntax errors.
    pub(crate) const fn help(self) -> &'static str {
        match self {
            Dialect::Urdf => "a URDF file: <robot name=\"…\"> with <link> and <joint> elements",
            Dialect::Mjcf => "a MuJoCo model: <mujoco model=\"…\"> with a <worldbody> of <body> elements",
        }
    }
}

/// Messages quote at most this many characters of a value or a name.
const QUOTED: usize = 64;

/// URDF files may hold a DTD; MJCF files may not, as MuJoCo's parser
/// expands no entities (a model with them would not be the model MuJoCo reads).
fn options<'input>(dialect: Dialect) -> ParsingOptions<'input> {
    ParsingOptions { allow_dtd: dialect == Dialect::Urdf, nodes_limit: MAX_NODES, ..ParsingOptions::default() }
}

/// The most bytes a file's text may grow to when its entities are expanded.
const MAX_EXPANDED: usize = 64 << 20;

/// Parses the text as XML, once; `dialect` names the format in messages.
pub(crate) fn parse(text: &str, dialect: Dialect) -> Result<Document<'_>> {
    if dialect == Dialect::Urdf {
        check_entities(text)?;
    }
    Document::parse_with_options(text, options(dialect)).map_err(|e| xml_error(text, &e, dialect))
}

/// Bounds what the internal entities can expand to before the parser expands
/// them. roxmltree bounds their nesting, not their size: one long entity
/// referenced many times would take gigabytes. So an entity's text may not
/// hold `&` (no entity within an entity, nor a character reference that
/// becomes one), each reference then expands to at most the longest
/// entity's text, and the file's references together to at most
/// [`MAX_EXPANDED`] bytes. Every `<!ENTITY` in the text is looked at, even
/// one in a comment, so none can hide.
fn check_entities(text: &str) -> Result<()> {
    let mut longest = 0;
    for (start, _) in text.match_indices("<!ENTITY") {
        let refused = |what: &str| {
            let end = text[start..].find('>').map_or(text.len(), |e| start + e + 1);
            Err(LoadError::new(ErrorKind::Format, format!("not a valid URDF: {what}"))
                .with_help("entities with plain text, or none: a URDF needs no DTD")
                .with_span(start..end))
        };
        // <!ENTITY [%] name "value"> or 'value'; anything else declares no text (SYSTEM, PUBLIC).
        let rest = text[start + "<!ENTITY".len()..].trim_start().trim_start_matches('%').trim_start();
        let rest = rest.trim_start_matches(|c: char| !c.is_whitespace() && !matches!(c, '>' | '"' | '\'')).trim_start();
        let Some(quote) = rest.chars().next().filter(|c| *c == '"' || *c == '\'') else { continue };
        let Some(length) = rest[1..].find(quote) else { return refused("an entity whose text does not end") };
        if rest[1..1 + length].contains('&') {
            return refused("an entity whose text holds `&` (an entity within an entity)");
        }
        longest = longest.max(length);
    }
    let references = text.bytes().filter(|&b| b == b'&').count();
    if references.saturating_mul(longest).saturating_add(text.len()) > MAX_EXPANDED {
        return Err(LoadError::new(
            ErrorKind::Format,
            format!(
                "not a valid URDF: its {references} entity references could expand it past {} MiB",
                MAX_EXPANDED >> 20
            ),
        )
        .with_help("entities with plain text, or none: a URDF needs no DTD"));
    }
    Ok(())
}

/// A parser's error, at the line and column where it stopped.
fn xml_error(text: &str, e: &roxmltree::Error, dialect: Dialect) -> LoadError {
    let (format, root) = (dialect.name(), dialect.root());
    if matches!(e, roxmltree::Error::NodesLimitReached) {
        return LoadError::new(
            ErrorKind::Format,
            format!("the file holds more than {MAX_NODES} XML elements, texts and comments: too many for a robot"),
        )
        .with_help(dialect.help());
    }
    let pos = e.pos();
    let start = offset_of(text, pos.row as usize, pos.col as usize);
    let span = start..text[start..].chars().next().map_or(start, |c| start + c.len_utf8());
    // A token the parser does not expect after a complete document: what
    // follows the end of the root element.
    if matches!(e, roxmltree::Error::UnknownToken(_))
        && start > 0
        && Document::parse_with_options(&text[..start], options(dialect)).is_ok()
    {
        let message = if text[start..].starts_with(&format!("<{root}")) {
            format!(
                "a second <{root}> element: a{} {format} file holds one robot",
                if format == "MJCF" { "n" } else { "" }
            )
        } else {
            format!("content after the end of the <{root}> element")
        };
        return LoadError::new(ErrorKind::Syntax, format!("not a valid {format}: {message}"))
            .with_help(format!("one <{root}> element, with nothing but comments after it"))
            .with_span(span);
    }
    if matches!(e, roxmltree::Error::DtdDetected) {
        return LoadError::new(
            ErrorKind::Format,
            "not a valid MJCF: it has a DTD (<!DOCTYPE …>), which MuJoCo does not read: its entities would make \
             another model than MuJoCo's",
        )
        .with_help("the model without its DTD, each entity written out")
        .with_span(span);
    }
    let message = e.to_string();
    let message = message.strip_suffix(&format!(" at {pos}")).unwrap_or(&message);
    let err = LoadError::new(ErrorKind::Syntax, format!("not a valid {format}: malformed XML: {}", cut(message)))
        .with_help(dialect.help())
        .with_span(span);
    match e {
        roxmltree::Error::UnknownNamespace(..) if dialect == Dialect::Urdf => {
            err.with_help("a URDF file, not a xacro file: expand it first (`xacro robot.urdf.xacro > robot.urdf`)")
        }
        _ => err,
    }
}

/// The byte offset of a 1-based line and column (in characters).
fn offset_of(text: &str, line: usize, column: usize) -> usize {
    let start = text.split_inclusive('\n').take(line.saturating_sub(1)).map(str::len).sum::<usize>();
    let rest = &text[start.min(text.len())..];
    start + rest.char_indices().nth(column.saturating_sub(1)).map_or(rest.len(), |(i, _)| i)
}

/// The 1-based line of a byte offset (for messages that name a second
/// place; the error's own line comes from its span).
pub(crate) fn line_at(text: &str, offset: usize) -> usize {
    text.as_bytes()[..offset.min(text.len())].iter().filter(|&&b| b == b'\n').count() + 1
}

/// A message cut to a readable length.
fn cut(message: &str) -> String {
    const MAX: usize = 200;
    match message.char_indices().nth(MAX) {
        Some((i, _)) => format!("{}…", &message[..i]),
        None => message.to_string(),
    }
}

/// `s` in double quotes, as a message shows a name or value from the file:
/// cut to 64 characters, quotes, backslashes, control and invisible
/// characters escaped, so that no text of the file can act on a terminal.
pub(crate) fn quoted(s: &str) -> String {
    let mut out = String::from("\"");
    for (i, c) in s.chars().enumerate() {
        if i == QUOTED {
            out.push('…');
            break;
        }
        out.extend(c.escape_debug());
    }
    out.push('"');
    out
}

/// `s` in backquotes, cut and escaped as [`quoted`] does.
fn token(s: &str) -> String {
    let q = quoted(s);
    format!("`{}`", &q[1..q.len() - 1])
}

/// Whether `node` is the element `<name>` of URDF (not `<xacro:name>` nor
/// another namespace's).
pub(crate) fn is(node: Node<'_, '_>, name: &str) -> bool {
    node.is_element()
        && node.tag_name().name() == name
        && node.tag_name().namespace() == node.lookup_namespace_uri(None)
}

/// The span of an element's start: `<` and its name.
pub(crate) fn head(node: Node<'_, '_>) -> Range<usize> {
    let start = node.range().start;
    let name = node.tag_name().name().len();
    start..(start + 1 + name).min(node.range().end)
}

/// What an element belongs to, for messages: a link or a joint, by name.
#[derive(Clone, Copy)]
pub(crate) enum Site<'a> {
    /// The `<robot>` element itself.
    Robot,
    /// A `<link>` and what it holds.
    Link(&'a str),
    /// A `<joint>` and what it holds.
    Joint(&'a str),
    /// An MJCF `<mujoco>` element and what it holds outside bodies.
    Model,
    /// An MJCF `<body>` and what it holds.
    Body(&'a str),
    /// An MJCF `<joint>`.
    MjcfJoint(&'a str),
}

impl Site<'_> {
    /// An error about something in this site: a joint's name goes in the
    /// error's joint, a link's into the message.
    pub(crate) fn error(self, kind: ErrorKind, message: impl std::fmt::Display) -> LoadError {
        let format = match self {
            Site::Robot | Site::Link(_) | Site::Joint(_) => "URDF",
            Site::Model | Site::Body(_) | Site::MjcfJoint(_) => "MJCF",
        };
        let syntax = if kind == ErrorKind::Syntax { format!("not a valid {format}: ") } else { String::new() };
        match self {
            Site::Robot | Site::Model => LoadError::new(kind, format!("{syntax}{message}")),
            Site::Link(name) => LoadError::new(kind, format!("{syntax}link {}: {message}", quoted(name))),
            Site::Body(name) => LoadError::new(kind, format!("{syntax}body {}: {message}", quoted(name))),
            Site::Joint(name) | Site::MjcfJoint(name) => {
                LoadError::new(kind, format!("{syntax}{message}")).with_joint(name)
            }
        }
    }

    /// `<link name="…">` or `<joint name="…">`, for sentences.
    pub(crate) fn element(self) -> String {
        match self {
            Site::Robot => "<robot>".to_string(),
            Site::Link(name) => format!("<link name={}>", quoted(name)),
            Site::Joint(name) | Site::MjcfJoint(name) => format!("<joint name={}>", quoted(name)),
            Site::Model => "<mujoco>".to_string(),
            Site::Body(name) => format!("<body name={}>", quoted(name)),
        }
    }
}

/// An attribute without a namespace.
pub(crate) fn attribute<'a, 'input>(node: Node<'a, 'input>, name: &str) -> Option<Attribute<'a, 'input>> {
    node.attributes().find(|a| a.name() == name && a.namespace().is_none())
}

/// The element's only child `<name>`, if it has one; a second is an error
/// (URDF readers differ on which they would take).
pub(crate) fn single<'a, 'input>(
    node: Node<'a, 'input>,
    name: &str,
    site: Site<'_>,
) -> Result<Option<Node<'a, 'input>>> {
    let mut found = node.children().filter(|c| is(*c, name));
    let first = found.next();
    if let (Some(first), Some(second)) = (first, found.next()) {
        let line = line_at(node.document().input_text(), first.range().start);
        return Err(site
            .error(ErrorKind::Format, format!("a second <{name}> in {} (the first is on line {line})", site.element()))
            .with_quantity(name)
            .with_span(head(second)));
    }
    Ok(first)
}

/// A required child `<name>`.
pub(crate) fn required<'a, 'input>(
    node: Node<'a, 'input>,
    name: &str,
    site: Site<'_>,
    help: &str,
) -> Result<Node<'a, 'input>> {
    single(node, name, site)?.ok_or_else(|| {
        site.error(ErrorKind::Format, format!("<{}> has no <{name}> element", node.tag_name().name()))
            .with_quantity(name)
            .with_help(help)
            .with_span(head(node))
    })
}

/// A name attribute, if present, as the one rule of names allows it (see [`crate::names`]).
pub(crate) fn name<'a>(node: Node<'a, '_>, attr: &str, site: Site<'_>) -> Result<Option<&'a str>> {
    let Some(a) = attribute(node, attr) else { return Ok(None) };
    let value = a.value();
    checked_name(node.tag_name().name(), attr, value, site).map(Some).map_err(|e| e.with_span(a.range_value()))
}

/// `<tag attr="value">` as a name, if the one rule of names allows it: the
/// check of every URDF name, whether read from the text or given as a value.
pub(crate) fn checked_name<'a>(tag: &str, attr: &str, value: &'a str, site: Site<'_>) -> Result<&'a str> {
    let Some(fault) = name_fault(value, NameRole::Urdf) else { return Ok(value) };
    Err(site
        .error(ErrorKind::Format, format!("<{tag} {attr}={}> {fault}", quoted(value)))
        .with_quantity(attr)
        .with_help(fault.help()))
}

/// A required name attribute.
pub(crate) fn required_name<'a>(node: Node<'a, '_>, attr: &str, site: Site<'_>) -> Result<&'a str> {
    name(node, attr, site)?.ok_or_else(|| {
        site.error(ErrorKind::Format, format!("<{}> has no {attr} attribute", node.tag_name().name()))
            .with_quantity(attr)
            .with_span(head(node))
    })
}

/// An attribute read as `K` finite numbers, if it is there.
pub(crate) fn numbers<const K: usize>(node: Node<'_, '_>, attr: &str, site: Site<'_>) -> Result<Option<[f64; K]>> {
    Ok(numbers_between::<K>(node, attr, site, K)?.map(|(v, _)| v))
}

/// An attribute read as `fewest` to `K` finite numbers, if it is there: the
/// numbers given (the rest zero) and how many there are.
pub(crate) fn numbers_between<const K: usize>(
    node: Node<'_, '_>,
    attr: &str,
    site: Site<'_>,
    fewest: usize,
) -> Result<Option<([f64; K], usize)>> {
    let Some(a) = attribute(node, attr) else { return Ok(None) };
    let value = a.value();
    let tag = node.tag_name().name();
    let fail = |kind: ErrorKind, problem: String| {
        number_error::<K>(tag, attr, value, site, kind, problem).with_span(a.range_value())
    };
    let mut out = [0.0; K];
    let mut count = 0;
    for t in value.split_ascii_whitespace() {
        let Ok(v) = t.parse::<f64>() else {
            return Err(fail(ErrorKind::Syntax, format!("{} is not a number", token(t))));
        };
        if !v.is_finite() {
            return Err(fail(ErrorKind::Format, not_finite(t)));
        }
        if count < K {
            out[count] = v;
        }
        count += 1;
    }
    let count_of = |n: usize| if n == 1 { "one number".to_string() } else { format!("{n} numbers") };
    match count {
        0 => Err(fail(ErrorKind::Syntax, "is empty, but must hold numbers".to_string())),
        n if (fewest..=K).contains(&n) => Ok(Some((out, n))),
        n => {
            let expected = if fewest == K { count_of(K) } else { format!("{} to {}", count_of(fewest), count_of(K)) };
            Err(fail(ErrorKind::Format, format!("holds {n} numbers, but must hold {expected}")))
        }
    }
}

/// The fault of `<tag attr="value">`, an attribute of `K` numbers.
fn number_error<const K: usize>(
    tag: &str,
    attr: &str,
    value: &str,
    site: Site<'_>,
    kind: ErrorKind,
    problem: String,
) -> LoadError {
    let help = if K == 1 { "a finite decimal number" } else { "finite decimal numbers separated by spaces" };
    site.error(kind, format!("<{tag} {attr}={}>: {problem}", quoted(value))).with_quantity(attr).with_help(help)
}

/// Why the number written `t` is refused, `t` being infinite or NaN.
fn not_finite(t: &str) -> String {
    let why = if t.bytes().any(|b| b.is_ascii_digit()) { "is too large" } else { "is not a finite number" };
    format!("{} {why}", token(t))
}

/// `<tag attr="…">` given as `K` numbers rather than read from text: each
/// must be finite, as [`numbers`] requires of the same numbers written out
/// (as Rust writes them: `NaN`, `inf`), with the same error.
#[cfg(feature = "urdf-rs")]
pub(crate) fn finite<const K: usize>(tag: &str, attr: &str, values: [f64; K], site: Site<'_>) -> Result<[f64; K]> {
    let Some(bad) = values.iter().find(|v| !v.is_finite()) else { return Ok(values) };
    let written: Vec<String> = values.iter().map(f64::to_string).collect();
    Err(number_error::<K>(tag, attr, &written.join(" "), site, ErrorKind::Format, not_finite(&bad.to_string())))
}

/// A required attribute of `K` numbers.
pub(crate) fn required_numbers<const K: usize>(node: Node<'_, '_>, attr: &str, site: Site<'_>) -> Result<[f64; K]> {
    numbers(node, attr, site)?.ok_or_else(|| {
        site.error(ErrorKind::Format, format!("<{}> has no {attr} attribute", node.tag_name().name()))
            .with_quantity(attr)
            .with_span(head(node))
    })
}

/// The span of an attribute's value, if it is there.
pub(crate) fn value_span(node: Node<'_, '_>, attr: &str) -> Option<Range<usize>> {
    attribute(node, attr).map(|a| a.range_value())
}

/// The root element, which must be `<robot>`.
pub(crate) fn robot<'a, 'input>(doc: &'a Document<'input>) -> Result<Node<'a, 'input>> {
    let root = doc.root_element();
    if is(root, "robot") {
        return Ok(root);
    }
    Err(LoadError::new(
        ErrorKind::Format,
        format!("the root element is <{}>, not <robot> (URDF) nor <mujoco> (MJCF)", cut(root.tag_name().name())),
    )
    .with_help(Dialect::Urdf.help())
    .with_span(head(root)))
}
