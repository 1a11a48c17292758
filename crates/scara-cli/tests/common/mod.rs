//! What the tests of the `scara-cli` binary share: running it as a user
//! does, the example files, temporary files, and the seed's figures.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use serde_json::Value;

/// The seed's figures: τ = (17/6 N·m, −1 N·m, 0.5 − 0.5·9.81 N).
pub const SEED_TAU: [f64; 3] = [17.0 / 6.0, -1.0, 0.5 - 0.5 * 9.81];

pub fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_scara-cli"))
}

/// A file of the repository's `examples`.
pub fn example(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples").join(name)
}

pub fn run(args: &[&str]) -> Output {
    bin().args(args).output().expect("the binary runs")
}

/// Starts the binary with `args`, its standard input, output and error piped.
pub fn spawn_piped(args: &[&str]) -> std::process::Child {
    use std::process::Stdio;
    bin().args(args).stdin(Stdio::piped()).stdout(Stdio::piped()).stderr(Stdio::piped()).spawn().expect("spawns")
}

/// Runs with `input` on standard input, closed once written.
pub fn run_with_stdin(args: &[&str], input: &[u8]) -> Output {
    use std::io::Write;
    let mut child = spawn_piped(args);
    child.stdin.take().expect("stdin").write_all(input).expect("input written");
    child.wait_with_output().expect("waits")
}

pub fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

/// Runs and expects exit 0, returning stdout.
pub fn ok(args: &[&str]) -> String {
    let o = run(args);
    assert_eq!(o.status.code(), Some(0), "{args:?}\nstdout: {}\nstderr: {}", text(&o.stdout), text(&o.stderr));
    text(&o.stdout)
}

/// Runs with `--format json` and expects exit 0, returning the document.
pub fn ok_json(args: &[&str]) -> Value {
    let mut all = args.to_vec();
    all.extend(["--format", "json"]);
    serde_json::from_str(&ok(&all)).expect("valid JSON")
}

pub fn floats(v: &Value) -> Vec<f64> {
    v.as_array().expect("an array").iter().map(|x| x.as_f64().expect("a number")).collect()
}

/// The test file that called: each keeps its temporary files in folders of
/// its own, so that its checks for leftovers see only its own.
#[track_caller]
fn calling_file() -> String {
    let file = Path::new(std::panic::Location::caller().file());
    file.file_stem().map_or_else(String::new, |stem| stem.to_string_lossy().into_owned())
}

/// A file in a temporary directory of this test process and the calling test file.
#[track_caller]
pub fn temp_file(name: &str, content: impl AsRef<[u8]>) -> PathBuf {
    let file = calling_file();
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("scara-cli-tests-{}-{file}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let path = dir.join(name);
    std::fs::write(&path, content).expect("write temp file");
    path
}

pub fn s(p: &Path) -> &str {
    p.to_str().expect("utf-8 path")
}

/// A fresh, empty folder `name` of this test process and the calling test file.
#[track_caller]
pub fn fresh_dir(name: &str) -> PathBuf {
    let file = calling_file();
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("scara-cli-{file}-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("a fresh folder");
    dir
}

/// The temporary files scara-cli left in `dir`: its hidden files
/// (`.scara-<pid>-<n>.tmp…`; the tests make none of their own).
pub fn leftovers(dir: &Path) -> Vec<String> {
    std::fs::read_dir(dir)
        .expect("list")
        .filter_map(|e| e.ok().map(|e| e.file_name().to_string_lossy().into_owned()))
        .filter(|n| n.starts_with('.'))
        .collect()
}
