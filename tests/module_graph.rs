//! The crates and their modules form no import cycles. Between crates, each
//! depends (dev-dependencies included) only on the crates below it in
//! [`LAYERS`], read from the manifests. Within each crate, no module uses an
//! item of the crate root (lib.rs or main.rs, which declares every module),
//! and no module uses, directly or through others, a module that uses it
//! back. Read from the sources: every `crate::…` path outside comments and
//! unit-test modules is an edge from the file's top-level module to the
//! module it names, or to the root when it names an item defined or
//! re-exported there.

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::{Path, PathBuf};

const ROOT: &str = "(crate root)";

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in fs::read_dir(dir).expect("a source folder") {
        let path = entry.expect("a folder entry").path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The top-level module a source file belongs to: `rnea` for src/rnea.rs,
/// `simulate` for src/simulate/mod.rs and src/simulate/integrate.rs.
fn top_module(src: &Path, file: &Path) -> String {
    let relative = file.strip_prefix(src).expect("below src");
    let first = relative.components().next().expect("a component").as_os_str().to_string_lossy().into_owned();
    match first.strip_suffix(".rs") {
        Some("lib") | Some("main") if relative.components().count() == 1 => ROOT.to_string(),
        Some(stem) => stem.to_string(),
        None => first,
    }
}

/// The code of a file without its comments (line comments, doc comments)
/// and without its unit tests (a `#[cfg(test)]` module, last in the file).
fn code(text: &str) -> String {
    let lines: Vec<&str> = text.lines().collect();
    let tests = lines
        .windows(2)
        .position(|w| w[0].trim() == "#[cfg(test)]" && w[1].trim_start().starts_with("mod "))
        .unwrap_or(lines.len());
    lines[..tests]
        .iter()
        .map(|&line| {
            let trimmed = line.trim_start();
            if trimmed.starts_with("//") {
                ""
            } else {
                line.find(" // ").map_or(line, |at| &line[..at])
            }
        })
        .collect::<Vec<_>>()
        .join("\n")
}

fn identifier(s: &str) -> &str {
    let end = s.find(|c: char| !(c.is_alphanumeric() || c == '_')).unwrap_or(s.len());
    &s[..end]
}

/// The first path segment of every `crate::…` path in `code`, including each
/// item of a `crate::{a, b::c}` group.
fn crate_references(code: &str) -> Vec<String> {
    let mut found = Vec::new();
    let mut rest = code;
    while let Some(at) = rest.find("crate::") {
        let preceded = rest[..at].chars().next_back().is_some_and(|c| c.is_alphanumeric() || c == '_');
        let after = &rest[at + "crate::".len()..];
        if !preceded {
            if let Some(group) = after.strip_prefix('{') {
                let mut depth = 0;
                let mut item_start = true;
                for (i, c) in group.char_indices() {
                    match c {
                        '{' => depth += 1,
                        '}' if depth == 0 => break,
                        '}' => depth -= 1,
                        ',' if depth == 0 => item_start = true,
                        c if item_start && !c.is_whitespace() => {
                            item_start = false;
                            found.push(identifier(&group[i..]).to_string());
                        }
                        _ => {}
                    }
                }
            } else {
                found.push(identifier(after).to_string());
            }
        }
        rest = after;
    }
    found
}

/// Edges between the top-level modules of one crate.
fn module_graph(src: &Path) -> BTreeMap<String, BTreeSet<String>> {
    let mut files = Vec::new();
    rust_files(src, &mut files);
    let modules: BTreeSet<String> = files.iter().map(|f| top_module(src, f)).collect();
    let mut graph: BTreeMap<String, BTreeSet<String>> = modules.iter().map(|m| (m.clone(), BTreeSet::new())).collect();
    for file in &files {
        let from = top_module(src, file);
        if from == ROOT {
            continue; // The root declares every module: its edges go to all of them.
        }
        let text = fs::read_to_string(file).expect("a source file");
        for first in crate_references(&code(&text)) {
            let to = if modules.contains(&first) { first } else { ROOT.to_string() };
            if to != from {
                graph.get_mut(&from).expect("a module").insert(to);
            }
        }
    }
    graph
}

/// A cycle through `graph`, if there is one, as the modules along it.
fn find_cycle(graph: &BTreeMap<String, BTreeSet<String>>) -> Option<Vec<String>> {
    fn visit(
        node: &str,
        graph: &BTreeMap<String, BTreeSet<String>>,
        path: &mut Vec<String>,
        done: &mut BTreeSet<String>,
    ) -> Option<Vec<String>> {
        if let Some(at) = path.iter().position(|n| n == node) {
            let mut cycle = path[at..].to_vec();
            cycle.push(node.to_string());
            return Some(cycle);
        }
        if done.contains(node) {
            return None;
        }
        path.push(node.to_string());
        for next in &graph[node] {
            if let Some(cycle) = visit(next, graph, path, done) {
                return Some(cycle);
            }
        }
        path.pop();
        done.insert(node.to_string());
        None
    }
    let mut done = BTreeSet::new();
    graph.keys().find_map(|start| visit(start, graph, &mut Vec::new(), &mut done))
}

fn src(krate: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../crates").join(krate).join("src")
}

/// Every crate of the workspace's `crates/` folder, read from the folder so
/// that a crate added later is covered without a list to keep in step.
fn crates() -> Vec<String> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../crates");
    let mut names: Vec<String> = fs::read_dir(&dir)
        .expect("the crates folder")
        .map(|entry| entry.expect("a folder entry").path())
        .filter(|path| path.join("Cargo.toml").is_file() && path.join("src").is_dir())
        .map(|path| path.file_name().expect("a name").to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

/// The workspace's crates, each above the ones it may depend on: the core;
/// files and formats; what the front ends run, identification, and code
/// generated per robot; the front ends.
const LAYERS: [&str; 7] =
    ["scara-core", "scara-io", "scara-run", "scara-identify", "scara-codegen", "scara-cli", "scara-py"];

/// The workspace crates a manifest names in any of its dependency tables.
fn workspace_dependencies(manifest: &str) -> BTreeSet<String> {
    let mut found = BTreeSet::new();
    let mut in_dependencies = false;
    for line in manifest.lines().map(str::trim) {
        if line.starts_with('[') {
            in_dependencies = line.trim_matches(|c| c == '[' || c == ']').ends_with("dependencies");
        } else if in_dependencies && line.starts_with("scara-") {
            found.insert(identifier_with_dashes(line).to_string());
        }
    }
    found
}

fn identifier_with_dashes(s: &str) -> &str {
    let end = s.find(|c: char| !(c.is_alphanumeric() || c == '_' || c == '-')).unwrap_or(s.len());
    &s[..end]
}

#[test]
fn every_crate_is_read() {
    let found = crates();
    for krate in LAYERS {
        assert!(found.iter().any(|c| c == krate), "{krate} is not among the crates read: {found:?}");
    }
}

#[test]
fn each_crate_depends_only_on_crates_below_it() {
    let mut faults = Vec::new();
    for krate in crates() {
        let Some(layer) = LAYERS.iter().position(|&l| l == krate) else {
            faults.push(format!("{krate} has no place in LAYERS: say which crates it may depend on"));
            continue;
        };
        let manifest = Path::new(env!("CARGO_MANIFEST_DIR")).join("../crates").join(&krate).join("Cargo.toml");
        let text = fs::read_to_string(&manifest).expect("a manifest");
        for dependency in workspace_dependencies(&text) {
            match LAYERS.iter().position(|&l| l == dependency) {
                Some(below) if below < layer => {}
                _ => faults.push(format!("{krate} depends on {dependency}, which is not below it")),
            }
        }
    }
    assert!(faults.is_empty(), "{}", faults.join("\n"));
}

#[test]
fn no_module_uses_the_crate_root() {
    let mut faults = Vec::new();
    for krate in crates() {
        for (module, uses) in module_graph(&src(&krate)) {
            if uses.contains(ROOT) {
                faults.push(format!("{krate}: module `{module}` uses an item of the crate root"));
            }
        }
    }
    assert!(faults.is_empty(), "{}", faults.join("\n"));
}

#[test]
fn no_module_imports_a_module_that_imports_it_back() {
    let faults: Vec<String> = crates()
        .iter()
        .filter_map(|krate| {
            Some(format!("{krate}: import cycle {}", find_cycle(&module_graph(&src(krate)))?.join(" -> ")))
        })
        .collect();
    assert!(faults.is_empty(), "{}", faults.join("\n"));
}

#[test]
fn the_reader_sees_every_kind_of_crate_path() {
    // The parser itself, on the forms the crates use.
    let text = "use crate::error::{Error, Result};\nuse crate::{build, model::Robot};\n// crate::comment\nlet x = crate::rnea::rnea_into(); // crate::trailing\nfoo_crate::no\n#[cfg(test)]\nmod tests {\n    use crate::load;\n}";
    let found = crate_references(&code(text));
    assert_eq!(found, ["error", "build", "model", "rnea"]);
    let graph = BTreeMap::from([
        ("a".to_string(), BTreeSet::from(["b".to_string()])),
        ("b".to_string(), BTreeSet::from(["c".to_string()])),
        ("c".to_string(), BTreeSet::from(["a".to_string()])),
    ]);
    assert_eq!(find_cycle(&graph).expect("a cycle"), ["a", "b", "c", "a"]);
    let acyclic =
        BTreeMap::from([("a".to_string(), BTreeSet::from(["b".to_string()])), ("b".to_string(), BTreeSet::new())]);
    assert_eq!(find_cycle(&acyclic), None);
    // And the manifest reader, on the forms the manifests use.
    let manifest = "[package]\nname = \"scara-x\"\n[dependencies]\nscara-core = { workspace = true }\nscara-io.workspace = true\nserde = \"1\"\n[dev-dependencies]\nscara-run = { path = \"../scara-run\" }\n[lints]\nscara-not = 1\n";
    let names: Vec<String> = workspace_dependencies(manifest).into_iter().collect();
    assert_eq!(names, ["scara-core", "scara-io", "scara-run"]);
}
