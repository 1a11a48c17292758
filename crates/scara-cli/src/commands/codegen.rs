//! `scara-cli codegen`: code specialised to one robot (scara-codegen),
//! written into the folder of `-o`, every file whole or none of them.

use std::io::Write;
use std::path::Path;

use scara_codegen::{
    check_name, default_name, generate, near_quarter_turns, operation_counts, Function, Language, Options, Scalar,
};
use serde::Serialize;

use crate::args::{CodegenArgs, CodegenLanguage, CodegenScalar};
use crate::destination::{commit_all, not_an_input, Staged};
use crate::failure::{io_reason, printable_path, Failure};
use crate::render::{emit, Cell, Output, OutputFormat, Report, Table, Text};
use crate::robot_input::load;

/// The operations of one generated function, and of the same recursion unfolded.
#[derive(Serialize)]
struct FunctionCounts {
    function: &'static str,
    additions: usize,
    multiplications: usize,
    divisions: usize,
    negations: usize,
    sines: usize,
    cosines: usize,
    selections: usize,
    total: usize,
    /// Every operation of the recursion unrolled with nothing folded or shared.
    unfolded_total: usize,
}

#[derive(Serialize)]
struct CodegenReport {
    robot: String,
    name: String,
    language: &'static str,
    scalar: &'static str,
    friction: bool,
    /// The files written, as their paths.
    files: Vec<String>,
    /// With `--stats`.
    #[serde(skip_serializing_if = "Option::is_none")]
    operations: Option<Vec<FunctionCounts>>,
    #[serde(skip)]
    warnings: Vec<String>,
}

impl CodegenReport {
    /// The operations of each function, as a table.
    fn operations_table(&self) -> Option<Table> {
        let operations = self.operations.as_ref()?;
        let mut table = Table::new([
            "function",
            "additions",
            "multiplications",
            "divisions",
            "negations",
            "sin",
            "cos",
            "coulomb selections",
            "total",
            "unfolded",
        ]);
        for c in operations {
            let counts = [
                c.additions,
                c.multiplications,
                c.divisions,
                c.negations,
                c.sines,
                c.cosines,
                c.selections,
                c.total,
                c.unfolded_total,
            ];
            let mut row = vec![Cell::from(c.function)];
            row.extend(counts.map(|n| Cell::Text(n.to_string())));
            table.row(row);
        }
        Some(table)
    }
}

impl Report for CodegenReport {
    fn text(&self) -> Text {
        let mut text = Text::default();
        text.line(format!("wrote {}", self.files.join(", ")));
        if let Some(table) = self.operations_table() {
            text.table(table);
        }
        text
    }

    /// The operations with `--stats`, else the files written.
    fn csv(&self) -> Table {
        self.operations_table().unwrap_or_else(|| {
            let mut table = Table::new(["file"]);
            for file in &self.files {
                table.row(vec![Cell::Text(file.clone())]);
            }
            table
        })
    }

    fn warnings(&self) -> &[String] {
        &self.warnings
    }
}

/// The folder of `-o`, made if it is not there.
fn folder(to: Option<&Path>) -> Result<&Path, Failure> {
    let dir = to
        .filter(|p| !crate::destination::is_stdout(p))
        .ok_or_else(|| Failure::Usage("codegen writes files: give the folder to write them in with -o DIR".into()))?;
    if dir.exists() && !dir.is_dir() {
        return Err(Failure::Usage(format!("-o {}: is a file, not a folder", printable_path(dir))));
    }
    std::fs::create_dir_all(dir).map_err(|e| {
        Failure::Usage(format!("-o {}: cannot make the folder: {}", printable_path(dir), io_reason(&e)))
    })?;
    Ok(dir)
}

pub fn run(args: &CodegenArgs, to: Option<&Path>, format: OutputFormat) -> Result<Output, (Failure, Option<Output>)> {
    let report = write(args, to).map_err(|f| (f, None))?;
    // The files are the data; the report goes to standard output.
    let shown = emit(Ok(report), format)?;
    let _ = std::io::stdout().lock().write_all(shown.stdout.as_bytes());
    Ok(Output { streamed: true, ..shown })
}

fn write(args: &CodegenArgs, to: Option<&Path>) -> Result<CodegenReport, Failure> {
    let language = match args.lang {
        CodegenLanguage::C => Language::C,
        CodegenLanguage::Rust => Language::Rust,
    };
    let scalar = match args.scalar {
        CodegenScalar::F64 => Scalar::F64,
        CodegenScalar::F32 => Scalar::F32,
    };
    let functions = match &args.functions {
        Some(list) => Function::parse_list(list)
            .map_err(|e| Failure::Usage(format!("--functions {}: {e}", scara_io::escape_controls(list))))?,
        None => Function::ALL.to_vec(),
    };
    if let Some(name) = &args.name {
        check_name(name, language).map_err(|e| Failure::Usage(format!("--name: {e}")))?;
    }
    let dir = folder(to)?;
    let loaded = load(&args.robot)?;
    let name = args.name.clone().unwrap_or_else(|| default_name(&loaded.name));
    let options =
        Options { scalar, functions: functions.clone(), friction: !args.no_friction, ..Options::new(language, name) };
    let files = generate(&loaded, &options).map_err(|e| Failure::Usage(e.to_string()))?;
    let operations = match args.stats {
        true => Some(
            operation_counts(&loaded, &functions, options.friction)
                .map_err(|e| Failure::Usage(e.to_string()))?
                .into_iter()
                .map(|o| FunctionCounts {
                    function: o.function.name(),
                    additions: o.generated.additions,
                    multiplications: o.generated.multiplications,
                    divisions: o.generated.divisions,
                    negations: o.generated.negations,
                    sines: o.generated.sines,
                    cosines: o.generated.cosines,
                    selections: o.generated.selections,
                    total: o.generated.total(),
                    unfolded_total: o.unfolded.total(),
                })
                .collect(),
        ),
        false => None,
    };
    let inputs = [("robot file", args.robot.as_path())];
    let mut ready = Vec::with_capacity(files.len());
    let mut written = Vec::with_capacity(files.len());
    for file in &files {
        let path = dir.join(&file.name);
        not_an_input("-o", Some(&path), &inputs)?;
        let failed = |e: std::io::Error| {
            Failure::Usage(format!("cannot write the output to {}: {}", printable_path(&path), io_reason(&e)))
        };
        let (staged, mut out) = Staged::open(&path, None).map_err(failed)?;
        out.write_all(file.text.as_bytes()).map_err(failed)?;
        ready.push(staged.ready(&out).map_err(failed)?);
        written.push(printable_path(&path));
    }
    commit_all(ready)?;
    let near = near_quarter_turns(&loaded, &functions, options.friction);
    let mut warnings = loaded.warnings;
    warnings.extend(near.map(|near| near.message()));
    Ok(CodegenReport {
        robot: loaded.name.clone(),
        name: options.name,
        language: match language {
            Language::C => "c",
            Language::Rust => "rust",
        },
        scalar: match scalar {
            Scalar::F64 => "f64",
            Scalar::F32 => "f32",
        },
        friction: options.friction,
        files: written,
        operations,
        warnings,
    })
}
