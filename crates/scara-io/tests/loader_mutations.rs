//! Structured mutation of valid (and of known-hostile) robot, motion and
//! sample files: thousands of deterministic variants, each loaded once,
//! asserting that the loader never panics, never takes long, and that what it
//! returns keeps the invariants of `common/invariants.rs` (errors carry a
//! line and print no control characters; robots give finite torques or an
//! error; a robot written as TOML loads again).
//!
//! The seeds are `examples/` and `fuzz/seeds/<target>/` (the fuzz targets'
//! hand-written regression inputs). The random number generator has a fixed
//! seed, so a failure names a case that reproduces; the shortest failing
//! input of each invariant is printed.

use crate::common;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::{mpsc, OnceLock};
use std::time::{Duration, Instant};

use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use scara_io::{LoadedRobot, SourceFormat};

use common::invariants;

/// The longest a single load may take (the harness's "no hang").
const BUDGET: Duration = Duration::from_secs(2);
/// The name of the threads that run the cases (their panics are collected, not printed).
const CASE_THREAD: &str = "loader-case";
/// Seeds larger than this are loaded as they are, but not mutated.
const MAX_MUTATED_SEED: usize = 64 << 10;

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The seeds of one target: `examples/*.<ext>`, `fuzz/seeds/<target>/*` and
/// the inputs the fuzzers found faults with, `fuzz/regressions/<target>/*`.
fn seeds(target: &str, example_ext: Option<&str>) -> Vec<(String, String)> {
    let mut dirs = vec![repo().join("fuzz/seeds").join(target), repo().join("fuzz/regressions").join(target)];
    if example_ext.is_some() {
        dirs.push(repo().join("examples"));
    }
    let mut out = Vec::new();
    for dir in dirs {
        let Ok(entries) = std::fs::read_dir(&dir) else { continue };
        let mut paths: Vec<PathBuf> = entries.filter_map(|e| e.ok().map(|e| e.path())).collect();
        paths.sort();
        for p in paths {
            let from_examples = p.parent() == Some(&repo().join("examples"));
            if from_examples && p.extension().and_then(|e| e.to_str()) != example_ext {
                continue;
            }
            if let Ok(text) = std::fs::read_to_string(&p) {
                out.push((p.file_name().unwrap().to_string_lossy().into_owned(), text));
            }
        }
    }
    out.sort();
    out.dedup_by(|a, b| a.1 == b.1);
    assert!(!out.is_empty(), "no seeds for {target}");
    out
}

/// The replacement numbers: overflow, underflow, signed zero, NaN, huge integers.
const EXTREMES: &[&str] = &[
    "nan",
    "inf",
    "-inf",
    "1e308",
    "-1e308",
    "1.7976931348623157e308",
    "1e309",
    "-0",
    "-0.0",
    "1e-320",
    "5e-324",
    "0",
    "-1",
    "99999999999999999999999999",
    "-9223372036854775808",
    "1e155",
    "0x10",
    "1_000",
    "+.5",
];

/// Control and escape characters a name or a cell might hold.
const CONTROLS: &[&str] =
    &["\u{1b}[2J", "\u{1b}]0;title\u{7}", "\u{0}", "\r", "\u{7f}", "\u{9b}31m", "\u{8}", "\u{c}", "\t"];

#[derive(Clone, Copy, PartialEq)]
enum Syntax {
    Toml,
    Xml,
    Csv,
}

fn char_floor(s: &str, mut i: usize) -> usize {
    i = i.min(s.len());
    while !s.is_char_boundary(i) {
        i -= 1;
    }
    i
}

/// Byte ranges of the numbers in `text`.
fn numbers(text: &str) -> Vec<std::ops::Range<usize>> {
    let b = text.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        let starts = b[i].is_ascii_digit() && (i == 0 || !(b[i - 1].is_ascii_alphanumeric() || b[i - 1] == b'_'));
        if starts {
            let s = if i > 0 && b[i - 1] == b'-' { i - 1 } else { i };
            let mut e = i;
            while e < b.len() && (b[e].is_ascii_digit() || matches!(b[e], b'.' | b'e' | b'E' | b'_'))
                || (e < b.len() && matches!(b[e], b'-' | b'+') && matches!(b[e - 1], b'e' | b'E'))
            {
                e += 1;
            }
            out.push(s..e);
            i = e;
        } else {
            i += 1;
        }
    }
    out
}

/// Byte ranges of the quoted strings in `text` (their content).
fn quoted(text: &str) -> Vec<std::ops::Range<usize>> {
    let mut out = Vec::new();
    let mut open = None;
    for (i, c) in text.char_indices() {
        if c == '"' {
            match open.take() {
                Some(s) => out.push(s..i),
                None => open = Some(i + 1),
            }
        } else if c == '\n' {
            open = None;
        }
    }
    out
}

/// Byte ranges of the blocks that can be duplicated: TOML tables from their
/// header to the next, XML `<joint>`/`<link>` elements.
fn blocks(text: &str, syntax: Syntax) -> Vec<std::ops::Range<usize>> {
    let mut out = Vec::new();
    match syntax {
        Syntax::Toml => {
            let starts: Vec<usize> = text
                .match_indices('\n')
                .map(|(i, _)| i + 1)
                .filter(|&i| text[i..].starts_with('['))
                .chain(std::iter::once(text.len()))
                .collect();
            out.extend(starts.windows(2).map(|w| w[0]..w[1]));
        }
        Syntax::Xml => {
            for tag in ["joint", "link"] {
                let open = format!("<{tag} ");
                for (s, _) in text.match_indices(&open) {
                    let rest = &text[s..];
                    let close = format!("</{tag}>");
                    let first_end = rest.find('>').unwrap_or(0);
                    let end = match (rest.find(&close), rest.find("/>")) {
                        (_, Some(sc)) if sc + 1 == first_end => sc + 2,
                        (Some(c), _) => c + close.len(),
                        (None, Some(sc)) => sc + 2,
                        (None, None) => continue,
                    };
                    out.push(s..s + end);
                }
            }
        }
        Syntax::Csv => {}
    }
    out
}

fn pick<'a, T>(rng: &mut StdRng, items: &'a [T]) -> Option<&'a T> {
    (!items.is_empty()).then(|| &items[rng.random_range(0..items.len())])
}

/// One structured mutation of `text`.
fn mutate(rng: &mut StdRng, text: &str, syntax: Syntax, donors: &[(String, String)]) -> String {
    let lines: Vec<&str> = text.split_inclusive('\n').collect();
    let n = lines.len().max(1);
    let join = |v: Vec<&str>| v.concat();
    match rng.random_range(0..13) {
        // Delete, duplicate or swap lines.
        0 => {
            let mut v = lines.clone();
            if !v.is_empty() {
                v.remove(rng.random_range(0..v.len()));
            }
            join(v)
        }
        1 => {
            let mut v = lines.clone();
            if !v.is_empty() {
                let i = rng.random_range(0..v.len());
                v.insert(i, lines[i]);
            }
            join(v)
        }
        2 => {
            let mut v = lines.clone();
            let last = v.len().saturating_sub(1);
            let (i, j) = (rng.random_range(0..n).min(last), rng.random_range(0..n).min(last));
            if !v.is_empty() {
                v.swap(i, j);
            }
            join(v)
        }
        // A number replaced by an extreme one (twice as likely as the others).
        3 | 4 => match pick(rng, &numbers(text)) {
            Some(r) => format!("{}{}{}", &text[..r.start], pick(rng, EXTREMES).unwrap(), &text[r.end..]),
            None => text.to_string(),
        },
        // A control character inside a quoted string, or anywhere.
        5 => {
            let c = pick(rng, CONTROLS).unwrap();
            let at = match pick(rng, &quoted(text)) {
                Some(r) => char_floor(text, rng.random_range(r.start..=r.end)),
                None => char_floor(text, rng.random_range(0..=text.len())),
            };
            let c = if syntax == Syntax::Toml && rng.random_bool(0.5) {
                c.escape_unicode().to_string()
            } else {
                c.to_string()
            };
            let c = if syntax == Syntax::Toml {
                // TOML's own spelling of the character, \u001b, is the one that loads.
                c.replace("\\u{", "\\u00").replace('}', "")
            } else {
                c
            };
            format!("{}{}{}", &text[..at], c, &text[at..])
        }
        // Deep nesting at a line start.
        6 => {
            let depth = [10, 100, 1000, 3000][rng.random_range(0..4)];
            let nest = match syntax {
                Syntax::Toml => match rng.random_range(0..3) {
                    0 => format!("deep = {}{}\n", "[".repeat(depth), "]".repeat(depth)),
                    1 => format!("deep = {}{}\n", "{ a = ".repeat(depth.min(500)), "}".repeat(depth.min(500))),
                    _ => format!("[{}]\n", vec!["t"; depth.min(500)].join(".")),
                },
                Syntax::Xml => format!("{}{}\n", "<x>".repeat(depth), "</x>".repeat(depth)),
                Syntax::Csv => format!("{}\n", "0,".repeat(depth)),
            };
            let i = rng.random_range(0..=lines.len());
            let mut v = lines.clone();
            v.insert(i, &nest);
            join(v)
        }
        // Truncated at a random point.
        7 => text[..char_floor(text, rng.random_range(0..=text.len()))].to_string(),
        // A table or element duplicated (names and all).
        8 => match pick(rng, &blocks(text, syntax)) {
            Some(r) => {
                let at = if rng.random_bool(0.5) { r.end } else { text.len() };
                format!("{}{}{}", &text[..at], &text[r.clone()], &text[at..])
            }
            None => format!("{text}{text}"),
        },
        // A line of another seed of the same format.
        9 => {
            let donor = &pick(rng, donors).unwrap().1;
            let dl: Vec<&str> = donor.split_inclusive('\n').collect();
            let mut v = lines.clone();
            if let Some(l) = pick(rng, &dl) {
                v.insert(rng.random_range(0..=v.len()), l);
            }
            join(v)
        }
        // Trailing content.
        10 => {
            let tail = match syntax {
                Syntax::Toml => "\n}}} trailing\n",
                Syntax::Xml => "\n<robot name=\"second\"/>\ntrailing\n",
                Syntax::Csv => "\ntrailing,content\n",
            };
            format!("{text}{tail}")
        }
        // A quoted string replaced by a reserved, empty, long or clashing name.
        11 => match pick(rng, &quoted(text)) {
            Some(r) => {
                let long = "n".repeat(5000);
                let names = ["base", "tool", "world", "", "j1", "j2", " ", "../x", "a\"b", long.as_str()];
                format!("{}{}{}", &text[..r.start], pick(rng, &names).unwrap(), &text[r.end..])
            }
            None => text.to_string(),
        },
        // A random byte position gets one of the format's delimiters.
        _ => {
            let ds: &[&str] = match syntax {
                Syntax::Toml => &["[", "]", "{", "}", "=", "\"", ",", "\n", "#", "'''", "[[joints]]\n"],
                Syntax::Xml => &["<", ">", "/>", "\"", "<!--", "-->", "&", "&amp;", "<![CDATA[", "\n"],
                Syntax::Csv => &[",", "\n", "#", "\"", ",,", "\r\n"],
            };
            let at = char_floor(text, rng.random_range(0..=text.len()));
            format!("{}{}{}", &text[..at], pick(rng, ds).unwrap(), &text[at..])
        }
    }
}

/// Runs `check` on `input` on a thread of its own, within [`BUDGET`].
fn run_case(input: String, check: fn(&str) -> Result<(), String>) -> Result<(), String> {
    let (tx, rx) = mpsc::channel();
    let start = Instant::now();
    std::thread::Builder::new()
        .name(CASE_THREAD.into())
        .spawn(move || {
            let result = std::panic::catch_unwind(|| check(&input)).unwrap_or_else(|payload| {
                let msg = payload
                    .downcast_ref::<String>()
                    .cloned()
                    .or_else(|| payload.downcast_ref::<&str>().map(|s| s.to_string()))
                    .unwrap_or_default();
                Err(format!("panic: {msg}"))
            });
            let _ = tx.send(result);
        })
        .expect("a thread for the case");
    match rx.recv_timeout(BUDGET) {
        Ok(result) => {
            let took = start.elapsed();
            if took > BUDGET {
                return Err(format!("hang: took {took:?}"));
            }
            result
        }
        // The case's thread is left running: the report says which case hung.
        Err(_) => Err(format!("hang: no result within {BUDGET:?}")),
    }
}

/// The inputs of one target: every seed as it is, then `cases` mutations of
/// 1 to 3 steps of the seeds (deterministic: a fixed seed per target).
fn inputs(target: &str, syntax: Syntax, example_ext: Option<&str>, cases: usize) -> Vec<(String, String)> {
    let seeds = seeds(target, example_ext);
    let mutable: Vec<(String, String)> = seeds.iter().filter(|s| s.1.len() <= MAX_MUTATED_SEED).cloned().collect();
    let mut rng = StdRng::seed_from_u64(0x5ca7_af02 ^ target.len() as u64);
    let mut out: Vec<(String, String)> =
        seeds.iter().map(|(name, text)| (format!("seed {name}"), text.clone())).collect();
    for k in 0..cases {
        let (name, text) = &mutable[k % mutable.len()];
        let mut input = text.clone();
        for _ in 0..rng.random_range(1..=3) {
            input = mutate(&mut rng, &input, syntax, &mutable);
        }
        out.push((format!("mutation {k} of {name}"), input));
    }
    out
}

/// The environment variable that makes this test binary run the cases of a
/// target from a given index, as a child of the test that reports them.
const CHILD: &str = "LOADER_MUTATIONS_CHILD";

/// Runs the cases from index `from` here, printing `RUN i` before each and
/// `FAIL i violation` after each failing one (the protocol of [`harness`]).
fn run_cases_here(cases: &[(String, String)], from: usize, check: fn(&str) -> Result<(), String>) -> ! {
    // Panics are collected and reported by the parent: not printed here.
    std::panic::set_hook(Box::new(|_| {}));
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    for (i, (_, input)) in cases.iter().enumerate().skip(from) {
        let _ = writeln!(out, "RUN {i}");
        let _ = out.flush();
        if let Err(what) = run_case(input.clone(), check) {
            let _ = writeln!(out, "FAIL {i} {}", what.escape_debug());
            let _ = out.flush();
        }
    }
    // Exit at once: a case that hung is still running on its thread.
    std::process::exit(0)
}

/// Runs the cases of `target` in a child process (this test binary again),
/// so that a crash no catch can stop (a stack overflow) is one failure of
/// one case, not the end of the run: the child starts again after it. Fails
/// with every violated invariant, each with its shortest failing input.
fn harness(
    test: &str,
    target: &str,
    syntax: Syntax,
    example_ext: Option<&str>,
    cases: usize,
    check: fn(&str) -> Result<(), String>,
) {
    let all = inputs(target, syntax, example_ext, cases);
    if let Ok(from) = std::env::var(CHILD) {
        run_cases_here(&all, from.parse().unwrap_or(0), check);
    }
    let started = Instant::now();
    let mut failures: Vec<(usize, String)> = Vec::new();
    let mut from = 0;
    while from < all.len() {
        // The test's full name in the binary: this module's path without the crate's name.
        let name = format!("{}::{test}", module_path!().split_once("::").map_or("", |(_, m)| m));
        let out = std::process::Command::new(std::env::current_exe().expect("the test binary"))
            .args([name.as_str(), "--exact", "--nocapture", "--test-threads=1"])
            .env(CHILD, from.to_string())
            .stderr(std::process::Stdio::null())
            .output()
            .expect("the test binary runs");
        let mut last = None;
        for line in String::from_utf8_lossy(&out.stdout).lines() {
            if let Some(i) = line.strip_prefix("RUN ") {
                last = i.parse::<usize>().ok();
            } else if let Some(rest) = line.strip_prefix("FAIL ") {
                if let Some((i, what)) = rest.split_once(' ') {
                    failures.push((i.parse().unwrap_or(0), what.to_string()));
                }
            }
        }
        match last {
            Some(i) if !out.status.success() => {
                failures.push((i, format!("crash: the process died ({}) loading it", out.status)));
                from = i + 1;
            }
            Some(_) => break,
            None => panic!("the child run of {target} printed nothing ({})", out.status),
        }
    }
    let elapsed = started.elapsed();
    eprintln!("{target}: {} cases in {elapsed:?}, {} failing", all.len(), failures.len());
    let mut by_kind: BTreeMap<String, Vec<usize>> = BTreeMap::new();
    for (i, what) in &failures {
        let kind = what.split(':').next().unwrap_or("").to_string();
        by_kind.entry(kind).or_default().push(*i);
    }
    let mut report = String::new();
    for (kind, cases) in &by_kind {
        let shortest = *cases.iter().min_by_key(|&&i| all[i].1.len()).unwrap();
        let what = &failures.iter().find(|f| f.0 == shortest).unwrap().1;
        report.push_str(&format!(
            "\n== {kind}: {} cases; shortest, {} ({} bytes): {}\n---- input ----\n{}\n---------------\n",
            cases.len(),
            all[shortest].0,
            all[shortest].1.len(),
            what.chars().take(600).collect::<String>(),
            all[shortest].1.chars().take(1500).collect::<String>().escape_debug()
        ));
        // The distinct messages of the kind, numbers and paths aside: often more than one fault.
        let mut distinct: Vec<String> = cases
            .iter()
            .filter_map(|&i| failures.iter().find(|f| f.0 == i))
            .map(|(_, what)| {
                let what = what.rsplit(".toml:").next().unwrap_or(what);
                let what = what.rsplit(".urdf:").next().unwrap_or(what);
                let what = what.rsplit(".xml:").next().unwrap_or(what);
                what.chars().filter(|c| !c.is_ascii_digit()).take(90).collect()
            })
            .collect();
        distinct.sort();
        distinct.dedup();
        for d in distinct.iter().take(12) {
            report.push_str(&format!("   - {d}\n"));
        }
    }
    assert!(failures.is_empty(), "{target}: {} of {} cases break an invariant:{report}", failures.len(), all.len());
}

fn check_toml(text: &str) -> Result<(), String> {
    invariants::robot(text, SourceFormat::Toml)
}

fn check_urdf(text: &str) -> Result<(), String> {
    invariants::robot(text, SourceFormat::Urdf)
}

fn check_mjcf(text: &str) -> Result<(), String> {
    invariants::robot(text, SourceFormat::Mjcf)
}

/// The robots motion files are read for, loaded once: the examples' 3-axis
/// SCARA (a prismatic joint among revolute ones) and Puma 560 (six joints).
fn scara() -> &'static LoadedRobot {
    static ROBOT: OnceLock<LoadedRobot> = OnceLock::new();
    ROBOT.get_or_init(|| scara_io::load(&repo().join("examples/scara.toml")).expect("the example loads"))
}

fn puma() -> &'static LoadedRobot {
    static ROBOT: OnceLock<LoadedRobot> = OnceLock::new();
    ROBOT.get_or_init(|| scara_io::load(&repo().join("examples/puma560.toml")).expect("the example loads"))
}

fn check_motion_toml(text: &str) -> Result<(), String> {
    invariants::motion(text, false, scara())?;
    invariants::motion(text, false, puma())
}

fn check_motion_csv(text: &str) -> Result<(), String> {
    invariants::motion(text, true, scara())
}

#[test]
fn mutated_toml_robot_files_keep_the_loader_invariants() {
    harness(
        "mutated_toml_robot_files_keep_the_loader_invariants",
        "toml_robot",
        Syntax::Toml,
        Some("toml"),
        1500,
        check_toml,
    );
}

#[test]
fn mutated_urdf_files_keep_the_loader_invariants() {
    harness("mutated_urdf_files_keep_the_loader_invariants", "urdf_robot", Syntax::Xml, Some("urdf"), 1000, check_urdf);
}

#[test]
fn mutated_mjcf_files_keep_the_loader_invariants() {
    harness("mutated_mjcf_files_keep_the_loader_invariants", "mjcf_robot", Syntax::Xml, Some("xml"), 1000, check_mjcf);
}

#[test]
fn mutated_motion_files_keep_the_loader_invariants() {
    harness(
        "mutated_motion_files_keep_the_loader_invariants",
        "motion_toml",
        Syntax::Toml,
        None,
        800,
        check_motion_toml,
    );
}

#[test]
fn mutated_sample_csv_files_keep_the_loader_invariants() {
    harness(
        "mutated_sample_csv_files_keep_the_loader_invariants",
        "motion_csv",
        Syntax::Csv,
        None,
        800,
        check_motion_csv,
    );
}
