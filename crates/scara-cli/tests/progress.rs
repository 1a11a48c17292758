//! The progress bar of `scara-cli simulate`: drawn on stderr whenever stderr
//! is a terminal (here, a pseudo-terminal), stdout on it or redirected to a
//! file or a pipe as it usually is then; never when stderr is not a terminal.
#![cfg(unix)]

use std::fs::File;
use std::io::Read;
use std::os::fd::{FromRawFd, OwnedFd};
use std::process::{Command, Stdio};

/// A pseudo-terminal: (master, slave).
fn pty() -> (File, OwnedFd) {
    let (mut master, mut slave) = (0, 0);
    // SAFETY: openpty writes two fresh descriptors, which are then owned here.
    let rc = unsafe {
        libc::openpty(&mut master, &mut slave, std::ptr::null_mut(), std::ptr::null_mut(), std::ptr::null_mut())
    };
    assert_eq!(rc, 0, "openpty");
    // SAFETY: both descriptors were just opened and nothing else owns them.
    unsafe { (File::from_raw_fd(master), OwnedFd::from_raw_fd(slave)) }
}

/// Runs a long simulation with stderr on a terminal or piped, and stdout on
/// the terminal or piped; returns what reached the terminal.
fn terminal_text(stderr_on_terminal: bool, stdout_on_terminal: bool) -> String {
    let (mut master, slave) = pty();
    let mut command = Command::new(env!("CARGO_BIN_EXE_scara-cli"));
    command.args(["simulate", "--duration", "6", "--dt", "0.001", "--format", "csv"]);
    let on_terminal = |yes: bool| if yes { Stdio::from(slave.try_clone().expect("dup")) } else { Stdio::piped() };
    command.stderr(on_terminal(stderr_on_terminal));
    command.stdout(on_terminal(stdout_on_terminal));
    let mut child = command.spawn().expect("the binary runs");
    // The child holds the terminal now: once it exits, reading the master ends.
    drop((command, slave));
    // Drain the terminal while the child writes, or a full terminal buffer would stall it.
    let reader = std::thread::spawn(move || {
        let mut seen = Vec::new();
        let mut buf = [0u8; 4096];
        // Reading ends with EIO once the child has closed its side.
        while let Ok(n) = master.read(&mut buf) {
            if n == 0 {
                break;
            }
            seen.extend_from_slice(&buf[..n]);
        }
        seen
    });
    // Drain a piped stderr too, beside stdout.
    let stderr = child.stderr.take().map(|mut err| {
        std::thread::spawn(move || {
            let mut text = Vec::new();
            let _ = err.read_to_end(&mut text);
            text
        })
    });
    let mut piped = Vec::new();
    if let Some(mut out) = child.stdout.take() {
        out.read_to_end(&mut piped).expect("read stdout");
    }
    assert!(child.wait().expect("wait").success());
    if let Some(stderr) = stderr {
        let text = stderr.join().expect("stderr reader");
        assert!(!String::from_utf8_lossy(&text).contains("simulating"), "a bar on a piped stderr");
    }
    let seen = reader.join().expect("reader");
    if !stdout_on_terminal {
        assert!(String::from_utf8_lossy(&piped).starts_with("t,"), "the samples go to the pipe");
    }
    String::from_utf8_lossy(&seen).into_owned()
}

#[test]
fn the_bar_shows_on_a_terminal() {
    let seen = terminal_text(true, true);
    assert!(seen.contains("simulating"), "no progress bar on the terminal");
}

#[test]
fn the_bar_shows_on_stderr_when_stdout_is_redirected() {
    let seen = terminal_text(true, false);
    assert!(seen.contains("simulating"), "no progress bar on the terminal: {seen:?}");
    assert!(!seen.contains("t,"), "the samples went to the pipe, not the terminal");
}

#[test]
fn no_bar_when_stderr_is_not_a_terminal() {
    let seen = terminal_text(false, true);
    assert!(!seen.contains("simulating"), "{seen}");
}
