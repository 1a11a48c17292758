//! The one rule for the names of robots, joints and links, which every front
//! door keeps (the TOML and URDF readers, Python's builder and unpickler)
//! and the writers write to: 1 to 256 characters, each one that prints as
//! itself, and for a joint of a robot file not the name of one of the
//! robot's frames.
//!
//! Names are printed in tables, messages and other files, so a character
//! that does not show as itself is refused where the name enters rather
//! than escaped wherever it leaves: control characters (Cc: escape
//! sequences, tabs, newlines), format characters (Cf: U+200B ZERO WIDTH
//! SPACE, U+202E RIGHT-TO-LEFT OVERRIDE and the other bidi controls, which
//! make two names print alike or reorder a table row) and the line and
//! paragraph separators (Zl, Zp).

use std::fmt;

use unicode_properties::{GeneralCategory, UnicodeGeneralCategory};

/// The most characters of a name.
pub const NAME_LENGTH: usize = 256;

/// The names of the robot's own frames: frame 0 (`parent = "base"` is the
/// world) and the tool. No joint of a robot file or a Python robot has one.
pub const FRAME_NAMES: [&str; 2] = ["base", "tool"];

/// What a name is, for the rule and its messages.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NameRole {
    /// The robot's name.
    Robot,
    /// A joint's name in a robot file or a Python robot, whose joints
    /// name their parents (`parent = "base"`).
    Joint,
    /// A URDF link's or joint's name: URDF keeps joints and links apart
    /// and names no frame `base`, so `base` and `tool` are allowed.
    Urdf,
}

/// Why a name is refused.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum NameFault {
    /// It is empty.
    Empty,
    /// It holds a character that does not print as itself.
    Unprintable(char),
    /// It has this many characters, more than [`NAME_LENGTH`].
    TooLong(usize),
    /// It is `base` or `tool`.
    Reserved,
}

impl fmt::Display for NameFault {
    /// The fault as the end of a sentence whose subject is the name.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            NameFault::Empty => write!(f, "is empty"),
            NameFault::Unprintable(c) => write!(
                f,
                "holds the {} {}: names are printed and written into other files, and it does not print as itself",
                character_kind(*c),
                c.escape_unicode()
            ),
            NameFault::TooLong(n) => write!(f, "is {n} characters long, more than {NAME_LENGTH}"),
            NameFault::Reserved => write!(f, "names one of the robot's frames (base, tool), which no joint may"),
        }
    }
}

impl NameFault {
    /// What a name that keeps the rule looks like, for an error's help.
    pub fn help(&self) -> &'static str {
        match self {
            NameFault::Reserved => "give the joint another name, e.g. \"base_joint\"",
            _ => "a name of 1 to 256 printable characters, e.g. \"elbow\"",
        }
    }
}

fn character_kind(c: char) -> &'static str {
    match c.general_category() {
        GeneralCategory::Format => "format character",
        GeneralCategory::LineSeparator | GeneralCategory::ParagraphSeparator => "separator",
        _ => "control character",
    }
}

/// Whether `c` prints as itself in a name: not a control (Cc) or format
/// (Cf) character, nor a line or paragraph separator (Zl, Zp).
pub fn printable(c: char) -> bool {
    !matches!(
        c.general_category(),
        GeneralCategory::Control
            | GeneralCategory::Format
            | GeneralCategory::LineSeparator
            | GeneralCategory::ParagraphSeparator
    )
}

/// Why `name`, as a `role`, is refused; `None` if it keeps the rule.
pub fn name_fault(name: &str, role: NameRole) -> Option<NameFault> {
    if name.is_empty() {
        return Some(NameFault::Empty);
    }
    if let Some(c) = name.chars().find(|&c| !printable(c)) {
        return Some(NameFault::Unprintable(c));
    }
    let length = name.chars().count();
    if length > NAME_LENGTH {
        return Some(NameFault::TooLong(length));
    }
    if role == NameRole::Joint && FRAME_NAMES.contains(&name) {
        return Some(NameFault::Reserved);
    }
    None
}

/// The nearest name the rule allows any role: each character that does not
/// print as itself as `_`, at most [`NAME_LENGTH`] characters (empty stays
/// empty, and `base` and `tool` stay, for the caller to settle).
pub fn writable(name: &str) -> String {
    name.chars().take(NAME_LENGTH).map(|c| if printable(c) { c } else { '_' }).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_that_do_not_print_as_themselves_are_refused() {
        for bad in
            ["a\u{200b}b", "ab\u{202e}cd", "x\u{2066}", "\u{feff}j", "a\u{2028}b", "a\u{2029}", "a\u{1b}[2J", "\u{ad}"]
        {
            assert!(matches!(name_fault(bad, NameRole::Urdf), Some(NameFault::Unprintable(_))), "{bad:?}");
            assert!(!writable(bad).chars().any(|c| !printable(c)), "{bad:?}");
        }
        for good in ["elbow", "Gelenk-ä", "関節1", "a b", "x".repeat(256).as_str()] {
            assert_eq!(name_fault(good, NameRole::Joint), None, "{good:?}");
        }
        assert_eq!(name_fault(&"x".repeat(257), NameRole::Robot), Some(NameFault::TooLong(257)));
        assert_eq!(name_fault("", NameRole::Robot), Some(NameFault::Empty));
        assert_eq!(name_fault("tool", NameRole::Joint), Some(NameFault::Reserved));
        assert_eq!(name_fault("base", NameRole::Urdf), None);
        assert!(NameFault::Unprintable('\u{202e}').to_string().contains("format character \\u{202e}"));
    }
}
