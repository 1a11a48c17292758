//! The last resort: a bug of scara (a panic) is told in one line and ends
//! the process with its own exit code, never with Rust's panic message and
//! backtrace.

use std::io::Write;
use std::panic::PanicHookInfo;

/// The exit code of an internal error (EX_SOFTWARE of sysexits.h).
pub const INTERNAL_ERROR: i32 = 70;

/// The one line that tells a panic: what and where, and where to report it.
pub fn panic_line(info: &PanicHookInfo<'_>) -> String {
    let payload = info.payload();
    let what = payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "a panic".into());
    // One line, whatever the message holds.
    let what: String = what.chars().map(|c| if c.is_control() { ' ' } else { c }).collect();
    let location = info.location().map(|l| format!(" at {}:{}", l.file(), l.line())).unwrap_or_default();
    format!(
        "scara-cli: internal error: {what}{location}; this is a bug of scara, please report it at {}/issues",
        env!("CARGO_PKG_REPOSITORY")
    )
}

/// Installs the hook: the line on stderr, then exit [`INTERNAL_ERROR`].
pub fn install_panic_hook() {
    std::panic::set_hook(Box::new(|info| {
        let _ = writeln!(std::io::stderr(), "{}", panic_line(info));
        std::process::exit(INTERNAL_ERROR);
    }));
}

#[cfg(test)]
mod tests {
    use std::sync::{Arc, Mutex};

    use super::panic_line;

    #[test]
    fn a_panic_is_told_in_one_line_with_where_to_report_it() {
        let seen = Arc::new(Mutex::new(Vec::new()));
        let sink = Arc::clone(&seen);
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| sink.lock().expect("lock").push(panic_line(info))));
        let _ = std::panic::catch_unwind(|| panic!("index out of bounds:\nthe len is 3"));
        let _ = std::panic::catch_unwind(|| std::panic::panic_any(7_u8));
        std::panic::set_hook(previous);
        let lines = seen.lock().expect("lock").clone();
        assert_eq!(lines.len(), 2);
        assert!(
            lines[0].starts_with("scara-cli: internal error: index out of bounds: the len is 3 at "),
            "{}",
            lines[0]
        );
        assert!(lines[0].contains("internal.rs:") && lines[0].ends_with("/issues"), "{}", lines[0]);
        assert!(lines.iter().all(|l| !l.contains('\n') && !l.contains("backtrace")));
        assert!(lines[1].starts_with("scara-cli: internal error: a panic at "), "{}", lines[1]);
    }
}
