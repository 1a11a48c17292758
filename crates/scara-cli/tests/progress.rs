//! The progress bar of `scara-cli simulate`: drawn on stderr only when both
//! stderr and stdout are terminals (here, a pseudo-terminal), never when the
//! output is piped.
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

/// Runs a long simulation with stderr on a terminal, and stdout on it too
/// or piped; returns what reached the terminal.
fn terminal_text(stdout_on_terminal: bool) -> String {
    let (mut master, slave) = pty();
    let mut command = Command::new(env!("CARGO_BIN_EXE_scara-cli"));
    command.args(["simulate", "--duration", "6", "--dt", "0.001", "--format", "csv"]);
    command.stderr(Stdio::from(slave.try_clone().expect("dup")));
    if stdout_on_terminal {
        command.stdout(Stdio::from(slave.try_clone().expect("dup")));
    } else {
        command.stdout(Stdio::piped());
    }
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
    let mut piped = Vec::new();
    if let Some(mut out) = child.stdout.take() {
        out.read_to_end(&mut piped).expect("read stdout");
    }
    assert!(child.wait().expect("wait").success());
    let seen = reader.join().expect("reader");
    if !stdout_on_terminal {
        assert!(String::from_utf8_lossy(&piped).starts_with("t,"), "the samples go to the pipe");
    }
    String::from_utf8_lossy(&seen).into_owned()
}

#[test]
fn the_bar_shows_on_a_terminal() {
    let seen = terminal_text(true);
    assert!(seen.contains("simulating"), "no progress bar on the terminal");
}

#[test]
fn no_bar_when_stdout_is_piped() {
    let seen = terminal_text(false);
    assert!(!seen.contains("simulating"), "{seen}");
    assert!(seen.is_empty(), "{seen:?}");
}
