//! The one error type of scara-io: what is wrong with a robot file, and
//! where; and the one sentence of a scara-core error in a robot's terms.

use std::fmt;
use std::ops::Range;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use crate::names::printable;

/// What kind of fault a [`LoadError`] reports.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum ErrorKind {
    /// The file could not be read: missing, a directory, not text.
    Io,
    /// The text is not valid TOML or XML.
    Syntax,
    /// A key, a type, a length or a value the format does not accept.
    Format,
    /// The physics is impossible: a negative mass, an inertia no body has.
    Physics,
    /// A URDF feature scara does not model (floating or planar joints, several roots).
    Unsupported,
    /// Writing a robot in another format is not possible.
    Convert,
}

impl ErrorKind {
    /// A short name for the kind, as the Python package and JSON output spell it.
    pub const fn name(self) -> &'static str {
        match self {
            ErrorKind::Io => "io",
            ErrorKind::Syntax => "syntax",
            ErrorKind::Format => "format",
            ErrorKind::Physics => "physics",
            ErrorKind::Unsupported => "unsupported",
            ErrorKind::Convert => "convert",
        }
    }
}

/// Why a robot file could not be loaded, with every piece a user needs to fix
/// it: the file, the line and column (1-based) where the text is at fault, the
/// joint and the quantity where the physics is, and what would be accepted.
///
/// `Display` gives one line, `path:line:column: joint "name": message`; the
/// pieces are also fields, and [`LoadError::report`] adds the line at fault
/// and the help.
#[derive(Clone, Debug)]
pub struct LoadError {
    /// The kind of fault.
    pub kind: ErrorKind,
    /// What is wrong, without the location.
    pub message: String,
    /// What would be accepted, if known.
    pub help: Option<String>,
    /// The file, if the robot came from one.
    pub path: Option<PathBuf>,
    /// 1-based line of the fault in the file's text.
    pub line: Option<usize>,
    /// 1-based column (in characters) of the fault.
    pub column: Option<usize>,
    /// Byte range of the fault in the file's text.
    pub span: Option<Range<usize>>,
    /// The joint the fault is about, by its name in the file.
    pub joint: Option<String>,
    /// The quantity the fault is about, as the robot file spells its key.
    pub quantity: Option<String>,
    source_text: Option<Arc<str>>,
}

impl LoadError {
    /// An error of `kind` with `message` and no location yet.
    pub fn new(kind: ErrorKind, message: impl Into<String>) -> Self {
        LoadError {
            kind,
            message: message.into(),
            help: None,
            path: None,
            line: None,
            column: None,
            span: None,
            joint: None,
            quantity: None,
            source_text: None,
        }
    }

    /// With what would be accepted.
    pub fn with_help(mut self, help: impl Into<String>) -> Self {
        self.help = Some(help.into());
        self
    }

    /// With the joint the fault is about.
    pub fn with_joint(mut self, joint: impl Into<String>) -> Self {
        self.joint = Some(joint.into());
        self
    }

    /// With the quantity the fault is about.
    pub fn with_quantity(mut self, quantity: impl Into<String>) -> Self {
        self.quantity = Some(quantity.into());
        self
    }

    /// With a byte range in the file's text (line and column follow once the text is attached).
    pub fn with_span(mut self, span: Range<usize>) -> Self {
        self.span = Some(span);
        self
    }

    /// With the file's path.
    pub fn with_path(mut self, path: &Path) -> Self {
        self.path = Some(path.to_path_buf());
        self
    }

    /// Attaches the file's text, and derives line and column from the span.
    pub(crate) fn with_source(mut self, text: &Arc<str>) -> Self {
        if let Some(span) = &self.span {
            let start = span.start.min(text.len());
            let before = &text[..floor_char_boundary(text, start)];
            self.line = Some(before.matches('\n').count() + 1);
            let line_start = before.rfind('\n').map_or(0, |i| i + 1);
            self.column = Some(before[line_start..].chars().count() + 1);
        }
        self.source_text = Some(Arc::clone(text));
        self
    }

    /// Whether the text the span points into is attached.
    pub(crate) fn has_source(&self) -> bool {
        self.source_text.is_some()
    }

    /// The line at fault as it may be shown: at most [`QUOTE_WIDTH`]
    /// characters around the column at fault (an ellipsis marks what is cut),
    /// control characters written as escapes (`\u{1b}`), a tab as a space.
    /// `None` where the line is not known.
    pub fn source_line(&self) -> Option<String> {
        self.excerpt().map(|e| e.text)
    }

    /// The line at fault as it may be shown (see [`source_line`](Self::source_line)),
    /// with where in it the fault is, for underlining.
    pub fn excerpt(&self) -> Option<Excerpt> {
        let text = self.source_text.as_deref()?;
        let line = self.line?;
        let raw = text.lines().nth(line - 1)?;
        let column = self.column.unwrap_or(1).max(1) - 1;
        let span_chars = self.span.as_ref().map_or(1, |s| {
            let start = floor_char_boundary(text, s.start.min(text.len()));
            let end = floor_char_boundary(text, s.end.min(text.len())).max(start);
            text[start..end].chars().take_while(|c| *c != '\n').count()
        });
        Some(Excerpt::of(raw, column, span_chars.max(1)))
    }
    /// The error as the CLI prints it and Python raises it, ending in a
    /// newline: the [`Display`](fmt::Display) line, then the line at fault
    /// (cut to a bounded width) with the fault underlined, then what would be
    /// accepted.
    pub fn report(&self) -> String {
        let mut out = format!("{self}\n");
        if let (Some(line), Some(excerpt)) = (self.line, self.excerpt()) {
            let number = line.to_string();
            let pad = " ".repeat(number.len());
            out.push_str(&format!("{pad} |\n{number} | {}\n", excerpt.text));
            out.push_str(&format!("{pad} | {}{}\n", " ".repeat(excerpt.caret), "^".repeat(excerpt.width)));
        }
        if let Some(help) = &self.help {
            let help = escape_controls(help);
            let mut lines = wrap(&help, HELP_WIDTH).into_iter();
            out.push_str(&format!("help: {}\n", lines.next().unwrap_or_default()));
            for more in lines {
                out.push_str(&format!("      {more}\n"));
            }
        }
        out
    }

    /// The message alone, prefixed with the joint where there is one: the
    /// line [`Display`](fmt::Display) prints after the location.
    pub fn describe(&self) -> String {
        match &self.joint {
            Some(joint) => format!("joint {}: {}", quote(joint), self.message),
            None => self.message.clone(),
        }
    }

    /// `path:line:column`, or as much of it as is known.
    pub fn location(&self) -> Option<String> {
        let path = self.path.as_ref().map(|p| p.display().to_string());
        match (path, self.line, self.column) {
            (Some(p), Some(l), Some(c)) => Some(format!("{p}:{l}:{c}")),
            (Some(p), Some(l), None) => Some(format!("{p}:{l}")),
            (Some(p), None, _) => Some(p),
            (None, Some(l), Some(c)) => Some(format!("line {l}, column {c}")),
            (None, Some(l), None) => Some(format!("line {l}")),
            (None, None, _) => None,
        }
    }
}

/// The widest line of help a report prints before it wraps.
const HELP_WIDTH: usize = 150;

/// `text` cut at spaces into lines of at most `width` characters (a longer
/// word stays whole on its own line).
fn wrap(text: &str, width: usize) -> Vec<&str> {
    let mut lines = Vec::new();
    let mut rest = text;
    while rest.chars().count() > width {
        let limit = rest.char_indices().nth(width).map_or(rest.len(), |(i, _)| i);
        let cut = rest[..limit].rfind(' ').or_else(|| rest.find(' ')).unwrap_or(rest.len());
        lines.push(&rest[..cut]);
        rest = rest[cut..].trim_start_matches(' ');
    }
    lines.push(rest);
    lines
}

fn floor_char_boundary(text: &str, mut i: usize) -> usize {
    while i > 0 && !text.is_char_boundary(i) {
        i -= 1;
    }
    i
}

impl fmt::Display for LoadError {
    /// One line: no control character of the file (nor of its path) is printed raw.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let line = match self.location() {
            Some(loc) => format!("{loc}: {}", self.describe()),
            None => self.describe(),
        };
        f.write_str(&escape_controls(&line))
    }
}

/// The most characters of a source line an error quotes.
pub const QUOTE_WIDTH: usize = 120;

/// The most characters of a name, key or cell a message quotes.
const QUOTED_WORD: usize = 60;

/// A line of a file as an error shows it: cut to at most [`QUOTE_WIDTH`]
/// characters around the fault, control characters escaped.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Excerpt {
    /// The text to show.
    pub text: String,
    /// 0-based character offset in `text` where the fault starts.
    pub caret: usize,
    /// The fault's width in characters of `text`, at least 1.
    pub width: usize,
}

impl Excerpt {
    /// The excerpt of `line` for a fault at 0-based character `column`,
    /// `width` characters wide.
    fn of(line: &str, column: usize, width: usize) -> Excerpt {
        let chars: Vec<char> = line.chars().collect();
        let column = column.min(chars.len());
        // A window of the line's characters around the fault: some context
        // before it, the rest after.
        let budget = QUOTE_WIDTH - 2;
        let (from, to) = if chars.len() <= QUOTE_WIDTH {
            (0, chars.len())
        } else {
            let from = column.saturating_sub(budget / 3).min(chars.len().saturating_sub(budget));
            (from, (from + budget).min(chars.len()))
        };
        let mut text = String::new();
        let (mut caret, mut end) = (0, None);
        if from > 0 {
            text.push('…');
        }
        let mut shown = usize::from(from > 0);
        for (k, &c) in chars.iter().enumerate().take(to).skip(from) {
            if k == column {
                caret = shown;
            }
            if k == column + width {
                end = Some(shown);
            }
            let piece = shown_char(c);
            shown += piece.chars().count();
            text.push_str(&piece);
        }
        if column >= to {
            caret = shown;
        }
        let end = end.unwrap_or(shown);
        if to < chars.len() {
            text.push('…');
        }
        Excerpt { text, caret, width: end.saturating_sub(caret).max(1) }
    }
}

/// A character as an error prints it: a tab as a space, another that does
/// not print as itself (control and format characters, bidi controls among
/// them, and line separators; see [`crate::names`]) as an escape.
fn shown_char(c: char) -> String {
    match c {
        '\t' => " ".to_string(),
        c if !printable(c) => c.escape_unicode().to_string(),
        c => c.to_string(),
    }
}

/// `text` with every character that does not print as itself written as an
/// escape (`\u{1b}`, `\u{202e}`), so that printing it cannot move the
/// cursor, clear a terminal, set its title or reorder a line.
pub fn escape_controls(text: &str) -> std::borrow::Cow<'_, str> {
    if text.chars().all(printable) {
        return std::borrow::Cow::Borrowed(text);
    }
    std::borrow::Cow::Owned(
        text.chars().map(|c| if printable(c) { c.to_string() } else { c.escape_unicode().to_string() }).collect(),
    )
}

/// A word of the file (a name, a key, a cell) or of an argument as a message
/// quotes it: in double quotes, control characters escaped, cut to a bounded length.
pub fn quote(word: &str) -> String {
    format!("\"{}\"", shorten(&word.replace('\\', "\\\\").replace('"', "\\\"")))
}

/// A word of the file as a message shows it: control characters escaped,
/// cut to a bounded length with an ellipsis.
pub(crate) fn shorten(word: &str) -> String {
    let mut out = String::new();
    for (k, c) in word.chars().enumerate() {
        if k == QUOTED_WORD {
            out.push('…');
            break;
        }
        out.push_str(&shown_char(c));
    }
    out
}

/// A number for a message, by the core's one rule ([`scara_core::Seconds`]):
/// plainly from 10⁻³ to 10⁶ (and 0), else with an exponent, so that 1e300
/// is not three hundred digits and 1e-300 not three hundred zeros.
pub fn short_number(x: f64) -> String {
    scara_core::Seconds(x).to_string()
}

/// A list of names as a help shows it: the first few, and how many more.
pub(crate) fn name_list(names: &[String]) -> String {
    const SHOWN: usize = 12;
    let mut list: Vec<String> = names.iter().take(SHOWN).map(|n| shorten(n)).collect();
    if names.len() > SHOWN {
        list.push(format!("and {} more", names.len() - SHOWN));
    }
    list.join(", ")
}

impl std::error::Error for LoadError {}

/// Result with scara-io's [`LoadError`].
pub type Result<T, E = LoadError> = std::result::Result<T, E>;

/// A scara-core error as one sentence, the joints it names by their names
/// in `joint_names`, quoted as every message quotes a name (`joint "elbow":
/// mass is -1, …`); a joint past the names keeps its index. The core writes
/// the sentence ([`scara_core::Error::display_with`]): nothing here edits it.
///
/// The CLI and the Python package both print faults through this function,
/// so the same fault reads the same from either.
///
/// ```
/// let err = scara_core::Error::Negative { joint: 1, quantity: scara_core::Quantity::Mass, value: -1.0 };
/// let names = ["shoulder".to_string(), "elbow".to_string()];
/// let sentence = scara_io::core_error_message(&err, &names);
/// assert_eq!(sentence, "joint \"elbow\": mass is -1, but must be zero or positive");
/// ```
pub fn core_error_message(err: &scara_core::Error, joint_names: &[String]) -> String {
    err.display_with(&quoted_names(joint_names)).to_string()
}

/// The sentence of a scara-core error without the joint it starts with,
/// for a [`LoadError`] that names the joint in its own field.
pub(crate) fn core_error_detail(err: &scara_core::Error, joint_names: &[String]) -> String {
    err.display_with(&quoted_names(joint_names)).without_leading_joint().to_string()
}

fn quoted_names(joint_names: &[String]) -> Vec<String> {
    joint_names.iter().map(|n| quote(n)).collect()
}

/// The closest of `candidates` to `word`, if it is close enough to be a likely typo.
pub(crate) fn did_you_mean<'a>(word: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    // No key or name is this long: a longer word is no typo of one (and its
    // distances would cost time and memory in proportion to its length).
    if word.chars().count() > QUOTED_WORD {
        return None;
    }
    let limit = (word.chars().count() / 3).max(1) + usize::from(word.len() > 6);
    candidates
        .into_iter()
        .map(|c| (edit_distance(&word.to_lowercase(), c), c))
        .filter(|(d, _)| *d <= limit)
        .min_by_key(|(d, _)| *d)
        .map(|(_, c)| c)
}

/// Levenshtein distance, with a transposition counted as one edit.
fn edit_distance(a: &str, b: &str) -> usize {
    let a: Vec<char> = a.chars().collect();
    let b: Vec<char> = b.chars().collect();
    let mut rows = vec![vec![0usize; b.len() + 1]; a.len() + 1];
    for (i, row) in rows.iter_mut().enumerate() {
        row[0] = i;
    }
    for (j, cell) in rows[0].iter_mut().enumerate() {
        *cell = j;
    }
    for i in 1..=a.len() {
        for j in 1..=b.len() {
            let cost = usize::from(a[i - 1] != b[j - 1]);
            let mut d = (rows[i - 1][j] + 1).min(rows[i][j - 1] + 1).min(rows[i - 1][j - 1] + cost);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                d = d.min(rows[i - 2][j - 2] + 1);
            }
            rows[i][j] = d;
        }
    }
    rows[a.len()][b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(list: &[&str]) -> Vec<String> {
        list.iter().map(|n| n.to_string()).collect()
    }

    #[test]
    fn core_errors_name_the_joint_at_fault() {
        use scara_core::{Error, Quantity};
        let names = names(&["base", "shoulder", "elbow"]);
        let negative = Error::Negative { joint: 1, quantity: Quantity::Mass, value: -2.0 };
        assert_eq!(
            core_error_message(&negative, &names),
            "joint \"shoulder\": mass is -2, but must be zero or positive"
        );
        // The joint at fault first, then its parent, each by its name.
        let parent = Error::ParentOrder { joint: 2, parent: 1 };
        assert_eq!(
            core_error_message(&parent, &names),
            "joint \"elbow\": parent is joint \"shoulder\", but a parent must come before its children"
        );
        // The joint may come in the middle of the sentence.
        let singular = Error::SingularMassMatrix { joint: 0 };
        assert!(core_error_message(&singular, &names).starts_with("the mass matrix is singular at joint \"base\": "));
        let gain = Error::NonFinite { joint: Some(2), quantity: Quantity::Gain };
        assert_eq!(core_error_message(&gain, &names), "joint \"elbow\": gain is not a finite number");
    }

    #[test]
    fn core_errors_without_a_named_joint_read_as_the_core_wrote_them() {
        use scara_core::{Error, Quantity};
        let about_a_run = Error::DimensionMismatch { quantity: Quantity::Position, expected: 3, found: 2 };
        assert_eq!(core_error_message(&about_a_run, &names(&["a", "b", "c"])), about_a_run.to_string());
        let past_the_names = Error::Negative { joint: 3, quantity: Quantity::Mass, value: -1.0 };
        assert_eq!(core_error_message(&past_the_names, &names(&["a", "b", "c"])), past_the_names.to_string());
        // Joint 1 is not the start of "joint 12".
        let twelve = Error::SingularMassMatrix { joint: 12 };
        let thirteen = names(&["j0", "j1", "j2", "j3", "j4", "j5", "j6", "j7", "j8", "j9", "j10", "j11", "wrist"]);
        assert!(core_error_message(&twelve, &thirteen).contains("at joint \"wrist\": "));
    }

    #[test]
    fn every_joint_of_a_core_error_is_named_and_names_are_quoted() {
        use scara_core::{Error, ScaraMismatch};
        // The parent is a joint too: named, not left as an index.
        let parent = Error::ParentOrder { joint: 2, parent: 1 };
        assert_eq!(
            core_error_message(&parent, &names(&["a", "b", "c"])),
            "joint \"c\": parent is joint \"b\", but a parent must come before its children"
        );
        // A name that looks like the core's own words is no trap, and a
        // quote or a control character in it is escaped.
        let singular = Error::SingularMassMatrix { joint: 1 };
        let tricky = names(&["joint 1", "say \"hi\"\u{1b}[2J"]);
        assert_eq!(
            core_error_message(&singular, &tricky),
            "the mass matrix is singular at joint \"say \\\"hi\\\"\\u{1b}[2J\": it and the links it moves have no \
             mass or inertia along its axis, and it has no armature"
        );
        let quill = Error::NotScara { mismatch: ScaraMismatch::QuillOffAxis { joint: 2 } };
        assert!(core_error_message(&quill, &names(&["j1", "j2", "z"])).contains("the link of joint \"z\" must"));
        // Without its leading joint, for a file error that names it apart.
        let negative = Error::Negative { joint: 0, quantity: scara_core::Quantity::Mass, value: -1e300 };
        assert_eq!(core_error_detail(&negative, &names(&["a"])), "mass is -1e300, but must be zero or positive");
    }

    #[test]
    fn suggests_close_names_only() {
        assert_eq!(did_you_mean("masss", ["mass", "com", "inertia"]), Some("mass"));
        assert_eq!(did_you_mean("inertai", ["mass", "com", "inertia"]), Some("inertia"));
        assert_eq!(did_you_mean("zzzz", ["mass", "com", "inertia"]), None);
    }

    #[test]
    fn line_and_column_come_from_the_span() {
        let text: Arc<str> = Arc::from("a = 1\nbé = 2\n");
        let e = LoadError::new(ErrorKind::Format, "bad").with_span(10..11).with_source(&text);
        assert_eq!((e.line, e.column), (Some(2), Some(4)));
        assert_eq!(e.source_line().as_deref(), Some("bé = 2"));
    }

    #[test]
    fn quoted_lines_are_cut_around_the_fault_and_escaped() {
        let line = format!("{}X{}", "a".repeat(500), "b".repeat(500));
        let text: Arc<str> = Arc::from(format!("k = 1\n{line}\n").as_str());
        let e = LoadError::new(ErrorKind::Format, "bad").with_span(6 + 500..6 + 501).with_source(&text);
        let x = e.excerpt().expect("an excerpt");
        assert!(x.text.chars().count() <= QUOTE_WIDTH, "{}", x.text);
        assert!(x.text.starts_with('…') && x.text.ends_with('…'), "{}", x.text);
        assert_eq!(x.text.chars().nth(x.caret), Some('X'));
        assert_eq!(x.width, 1);
        // At the end of a long line, and at its start.
        for (at, expect) in [(6 + 1000, 'b'), (6, 'a')] {
            let e = LoadError::new(ErrorKind::Format, "bad").with_span(at..at + 1).with_source(&text);
            let x = e.excerpt().expect("an excerpt");
            assert!(x.text.chars().count() <= QUOTE_WIDTH, "{}", x.text);
            assert_eq!(x.text.chars().nth(x.caret), Some(expect), "{} {}", x.text, x.caret);
        }
        // Control characters are escapes, and the caret follows them.
        let text: Arc<str> = Arc::from("a\u{1b}[2J\tb = 1\r\n");
        let e = LoadError::new(ErrorKind::Format, "bad").with_span(6..7).with_source(&text);
        let x = e.excerpt().expect("an excerpt");
        assert_eq!(x.text, "a\\u{1b}[2J b = 1");
        assert_eq!(x.text.chars().nth(x.caret), Some('b'));
    }

    #[test]
    fn an_error_never_prints_a_control_character() {
        let mut e = LoadError::new(ErrorKind::Format, "bell \u{7} and \u{9b}31m").with_joint("\u{1b}]0;title\u{7}");
        e.path = Some(PathBuf::from("/tmp/\u{1b}[2J.toml"));
        e.line = Some(1);
        let shown = e.to_string();
        assert!(!shown.chars().any(char::is_control), "{shown:?}");
        assert!(shown.contains("\\u{1b}]0;title") && shown.contains("/tmp/\\u{1b}[2J.toml:1"), "{shown}");
        assert_eq!(escape_controls("plain"), "plain");
        assert_eq!(quote(&"n".repeat(100)).chars().count(), QUOTED_WORD + 3);
        assert_eq!(did_you_mean(&"m".repeat(10_000), ["mass"]), None);
    }
}
