//! The seed SCARA's dynamics run on microcontrollers, not only build for
//! them: the firmware in tests/firmware runs on two emulated boards, QEMU's
//! mps2-an386 (a Cortex-M4F, whose FPU is single-precision) and mps2-an500
//! (a Cortex-M7 with a double-precision FPU), and prints over semihosting
//! what it computes. Here:
//!
//! - the library's generic f64 RNEA and Euler-Lagrange equal the host's bit
//!   for bit, on both boards;
//! - every function of the code its build.rs generates from
//!   examples/scara.toml is within docs/codegen.md's bounds of the host
//!   library's f64 answer: 5·10⁻⁵ relative in f32, 10⁻¹² in f64; and each
//!   scalar's code gives the same bits on both boards (the M4F's f64 is the
//!   compiler's soft-float, the M7's its FPU: both IEEE 754, correctly rounded);
//! - the Cortex-M7 image does its f64 arithmetic on the FPU (no soft-float
//!   routine is linked into it, where the M4F's has them), and the generated
//!   f32 RNEA takes at most 1,500 instructions on the M4F.
//!
//! The instruction counts, stack depths and each ELF's flash and RAM are
//! printed (`-- --nocapture`).
//!
//! It needs qemu-system-arm and the thumbv7em-none-eabihf target, so it is
//! ignored by a plain `cargo test` (which reports it as ignored) and run by
//! scripts/test with `--ignored` once both are installed. Asked to run
//! without them, it fails naming what is missing: it never passes unchecked.

use std::collections::BTreeMap;
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use scara_core::{lagrange_into, rnea_into, robots, Friction, Robot, Workspace};

#[path = "../crates/scara-codegen/tests/common/mod.rs"]
mod codegen;

include!("firmware/src/states.rs");

const TARGET: &str = "thumbv7em-none-eabihf";
const QEMU: &str = "qemu-system-arm";
/// The firmware runs in a few seconds; a hung board fails the test instead.
const QEMU_TIMEOUT: Duration = Duration::from_secs(120);
/// docs/codegen.md's bounds of generated code against the library's f64,
/// relative to each output array's largest entry.
const F32_BOUND: f64 = 5e-5;
const F64_BOUND: f64 = 1e-12;
/// The goal for the generated f32 RNEA on the Cortex-M4F, where the generic
/// f64 path takes about 33,000 instructions.
const F32_RNEA_INSTRUCTIONS: f64 = 1_500.0;
/// The compiler's soft-float routines for f64 arithmetic: what a
/// single-precision FPU calls for each f64 operation. (Comparisons are left
/// out: `core`, built once for every thumbv7em-none-eabihf CPU, links some
/// for its float formatting, and so do f64 ↔ i64 conversions, which no
/// Cortex-M FPU has.)
const SOFT_F64: [&str; 4] = ["__aeabi_dadd", "__aeabi_dsub", "__aeabi_dmul", "__aeabi_ddiv"];

/// A board the firmware is built for and emulated on.
struct Board {
    /// What the figures call it.
    name: &'static str,
    /// QEMU's `-machine` and `-cpu`.
    machine: &'static str,
    cpu: &'static str,
    /// The firmware's cargo features and the flags for the board's CPU.
    features: &'static str,
    rustflags: &'static str,
    /// Its ELF's name under the test's target directory.
    elf: &'static str,
}

/// The firmware's build folder under the test's target directory, where
/// scripts/test's bare-metal build puts the Cortex-M4F's, so that this one is
/// fresh. Both boards build there: the build scripts and their host
/// dependencies (scara-codegen, scara-io) are built once for both.
const FIRMWARE_TARGET_DIR: &str = "firmware";

const CORTEX_M4F: Board = Board {
    name: "Cortex-M4F (mps2-an386)",
    machine: "mps2-an386",
    cpu: "cortex-m4",
    features: "",
    rustflags: "",
    elf: "scara-firmware-m4f.elf",
};

const CORTEX_M7: Board = Board {
    name: "Cortex-M7 (mps2-an500)",
    machine: "mps2-an500",
    cpu: "cortex-m7",
    features: "mps2-an500",
    rustflags: "-C target-cpu=cortex-m7",
    elf: "scara-firmware-m7.elf",
};

fn qemu_is_installed() -> bool {
    Command::new(QEMU).arg("--version").stdout(Stdio::null()).stderr(Stdio::null()).status().is_ok_and(|s| s.success())
}

/// Whether this QEMU emulates the board (older ones lack mps2-an500).
fn qemu_has_machine(machine: &str) -> bool {
    Command::new(QEMU).args(["-machine", "help"]).output().is_ok_and(|out| {
        String::from_utf8_lossy(&out.stdout).lines().any(|l| l.split_whitespace().next() == Some(machine))
    })
}

/// Whether rustup (or the toolchain) has the standard library for `TARGET`.
fn target_is_installed() -> bool {
    let Ok(out) = Command::new("rustc").args(["--print", "target-libdir", "--target", TARGET]).output() else {
        return false;
    };
    let libdir = PathBuf::from(String::from_utf8_lossy(&out.stdout).trim());
    out.status.success()
        && std::fs::read_dir(libdir)
            .is_ok_and(|entries| entries.flatten().any(|e| e.file_name().to_string_lossy().starts_with("libcore-")))
}

/// Builds the firmware for `board` in [`FIRMWARE_TARGET_DIR`] (the outer
/// build's is locked while the tests run) and returns the path of a copy of
/// its ELF: the next board's build puts its own at the same place.
fn build_firmware(board: &Board) -> PathBuf {
    let manifest_dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("firmware");
    let tmp = Path::new(env!("CARGO_TARGET_TMPDIR"));
    let target_dir = tmp.join(FIRMWARE_TARGET_DIR);
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let status = Command::new(cargo)
        .current_dir(&manifest_dir)
        .args(["build", "--release", "--target", TARGET, "--features", board.features, "--target-dir"])
        .arg(&target_dir)
        // Flags meant for the host (say -C target-cpu=native) would break the
        // thumb build: only the board's are given, as the target's.
        .env_remove("RUSTFLAGS")
        .env_remove("CARGO_ENCODED_RUSTFLAGS")
        .env("CARGO_TARGET_THUMBV7EM_NONE_EABIHF_RUSTFLAGS", board.rustflags)
        .status()
        .expect("cargo runs");
    assert!(status.success(), "the firmware for the {} did not build", board.name);
    let elf = tmp.join(board.elf);
    std::fs::copy(target_dir.join(TARGET).join("release").join("scara-firmware"), &elf).expect("the ELF is copied");
    elf
}

/// Runs the ELF on the emulated board and returns what it printed.
fn run_on_qemu(board: &Board, elf: &Path) -> String {
    let mut child = Command::new(QEMU)
        .args(["-machine", board.machine, "-cpu", board.cpu, "-nographic"])
        .args(["-semihosting-config", "enable=on,target=native"])
        // One nanosecond of board time per instruction: SysTick counts instructions.
        .args(["-icount", "shift=0"])
        .arg("-kernel")
        .arg(elf)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .spawn()
        .expect("qemu-system-arm starts");
    let start = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().expect("qemu-system-arm can be waited for") {
            break status;
        }
        if start.elapsed() > QEMU_TIMEOUT {
            child.kill().expect("a hung qemu-system-arm can be killed");
            panic!("the firmware did not finish on the {} within {QEMU_TIMEOUT:?}", board.name);
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    let mut output = String::new();
    child.stdout.take().expect("stdout is piped").read_to_string(&mut output).expect("the output is UTF-8");
    assert!(status.success(), "the firmware failed on the {} ({status}):\n{output}", board.name);
    assert!(output.lines().any(|l| l == "done"), "the firmware did not finish on the {}:\n{output}", board.name);
    output
}

/// The torques the host computes at `STATES[i]`, by the algorithm the firmware names.
fn host_torques(algorithm: &str, s: &JointState<3>) -> [f64; 3] {
    let robot: Robot<3> = robots::seed_scara();
    let mut ws = Workspace::new();
    let mut tau = [0.0; 3];
    match algorithm {
        "rnea" => rnea_into(&robot, &mut ws, &s.state(), &s.qdd, Friction::Included, &mut tau),
        "lagrange" => lagrange_into(&robot, &mut ws, &s.state(), &s.qdd, Friction::Included, &mut tau),
        other => panic!("the firmware printed an unknown algorithm {other:?}"),
    }
    .expect("the states are valid");
    tau
}

/// The sections of a 32-bit little-endian ELF: (type, flags, address,
/// file offset, size, link) of each, from its section headers.
fn sections(elf: &[u8]) -> Vec<[u32; 6]> {
    assert_eq!(&elf[..5], b"\x7fELF\x01", "a 32-bit ELF");
    let (offset, entry_size, count) = (u32_at(elf, 0x20) as usize, u16_at(elf, 0x2e), u16_at(elf, 0x30));
    (0..count)
        .map(|i| offset + i * entry_size)
        .map(|h| [4, 8, 12, 16, 20, 24].map(|field| u32_at(elf, h + field)))
        .collect()
}

fn u16_at(elf: &[u8], at: usize) -> usize {
    usize::from(u16::from_le_bytes([elf[at], elf[at + 1]]))
}

fn u32_at(elf: &[u8], at: usize) -> u32 {
    u32::from_le_bytes([elf[at], elf[at + 1], elf[at + 2], elf[at + 3]])
}

/// Flash (what is loaded: code, constants and .data's initial values) and
/// static RAM (.data, .bss: what memory.x places at RAM's origin and above)
/// of the ELF.
fn flash_and_static_ram(elf: &[u8]) -> (u64, u64) {
    const RAM_ORIGIN: u32 = 0x2000_0000;
    const SHF_ALLOC: u32 = 0x2;
    const SHT_NOBITS: u32 = 8;
    let (mut flash, mut ram) = (0, 0);
    for [kind, flags, address, _, size, _] in sections(elf) {
        if flags & SHF_ALLOC == 0 {
            continue;
        }
        if kind != SHT_NOBITS {
            flash += u64::from(size);
        }
        if address >= RAM_ORIGIN {
            ram += u64::from(size);
        }
    }
    (flash, ram)
}

/// The names of the functions the ELF defines, from its symbol table.
fn functions(elf: &[u8]) -> Vec<String> {
    const SHT_SYMTAB: u32 = 2;
    const STT_FUNC: u8 = 2;
    const SYMBOL_SIZE: usize = 16;
    let all = sections(elf);
    let [_, _, _, offset, size, link] = *all.iter().find(|s| s[0] == SHT_SYMTAB).expect("the ELF keeps its symbols");
    let strings = all[link as usize][3] as usize;
    (offset as usize..(offset + size) as usize)
        .step_by(SYMBOL_SIZE)
        .filter(|&symbol| elf[symbol + 12] & 0xf == STT_FUNC && u16_at(elf, symbol + 14) != 0)
        .map(|symbol| {
            let name = &elf[strings + u32_at(elf, symbol) as usize..];
            String::from_utf8_lossy(&name[..name.iter().position(|&b| b == 0).expect("NUL-terminated")]).into_owned()
        })
        .collect()
}

/// What a board printed, parsed.
struct Run {
    output: String,
    /// `gen <scalar> <i> <output> <hex>…`: the bits of each output array, by (scalar, i, output).
    generated: BTreeMap<(String, usize, String), Vec<u64>>,
}

impl Run {
    fn parse(output: String) -> Run {
        let mut generated = BTreeMap::new();
        for line in output.lines().filter(|l| l.starts_with("gen ")) {
            let fields: Vec<&str> = line.split_whitespace().collect();
            let i = fields[2].parse::<usize>().expect("a state's index");
            let bits = fields[4..].iter().map(|h| u64::from_str_radix(h, 16).expect("bits in hex")).collect();
            generated.insert((fields[1].to_owned(), i, fields[3].to_owned()), bits);
        }
        Run { output, generated }
    }

    /// The value of the line `key value`.
    fn figure(&self, key: &str) -> &str {
        let line = self
            .output
            .lines()
            .find(|l| l.starts_with(key) && l[key.len()..].starts_with(' '))
            .unwrap_or_else(|| panic!("no `{key}` in:\n{}", self.output));
        line[key.len()..].trim()
    }

    fn instructions(&self, path: &str, function: &str) -> f64 {
        self.figure(&format!("insns {path} {function}")).parse().expect("a count")
    }

    /// The generated `output` at `STATES[i]` in `scalar`, as f64.
    fn generated(&self, scalar: &str, i: usize, output: &str) -> Vec<f64> {
        let bits = self
            .generated
            .get(&(scalar.to_owned(), i, output.to_owned()))
            .unwrap_or_else(|| panic!("no {scalar} {output} at STATES[{i}] in:\n{}", self.output));
        match scalar {
            "f32" => bits.iter().map(|&b| f64::from(f32::from_bits(u32::try_from(b).expect("f32 bits")))).collect(),
            _ => bits.iter().map(|&b| f64::from_bits(b)).collect(),
        }
    }
}

/// The generated outputs the firmware prints, by the names it prints them under.
const OUTPUTS: [&str; 8] = ["tau", "g", "M", "qdd", "dtau_dq", "dtau_dqd", "T", "J"];

fn wanted<'a>(answers: &'a codegen::Outputs, output: &str) -> &'a [f64] {
    match output {
        "tau" => &answers.tau,
        "g" => &answers.gravity,
        "M" => &answers.mass_matrix,
        "qdd" => &answers.qdd,
        "dtau_dq" => &answers.dtau_dq,
        "dtau_dqd" => &answers.dtau_dqd,
        "T" => &answers.fk,
        "J" => &answers.jacobian,
        other => panic!("no output {other:?}"),
    }
}

/// The generic torques on the board equal the host's bit for bit, at every state.
fn check_generic(board: &Board, run: &Run) {
    let mut compared = 0;
    for line in run.output.lines().filter(|l| l.starts_with("tau ")) {
        let fields: Vec<&str> = line.split_whitespace().collect();
        let (algorithm, i) = (fields[1], fields[2].parse::<usize>().expect("a state's index"));
        let on_board: Vec<u64> =
            fields[3..6].iter().map(|h| u64::from_str_radix(h, 16).expect("f64 bits in hex")).collect();
        let on_host = host_torques(algorithm, &STATES[i]).map(f64::to_bits);
        assert_eq!(on_board, on_host, "{}: {algorithm} at STATES[{i}]: the board's bits, then the host's", board.name);
        compared += 1;
    }
    assert_eq!(compared, 2 * STATES.len(), "{}: every state, by both algorithms:\n{}", board.name, run.output);
}

/// How close one board's generated code of one scalar came to the host's f64.
struct Accuracy {
    /// The worst relative error of each output, over the states.
    worst: Vec<(&'static str, f64)>,
    /// How many entries equal the host's bits, of how many.
    equal: usize,
    entries: usize,
}

/// Every generated output in `scalar` within `bound` of the host library's
/// f64 at every state (forward dynamics' status equal).
fn check_generated(board: &Board, run: &Run, scalar: &str, bound: f64) -> Accuracy {
    let robot = scara_io::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/scara.toml"))
        .unwrap_or_else(|e| panic!("{e}"));
    let (mut worst, mut equal, mut entries) = (OUTPUTS.map(|o| (o, 0.0f64)).to_vec(), 0, 0);
    for (i, s) in STATES.iter().enumerate() {
        let answers = codegen::generic(&robot, &[s.q, s.qd, s.qdd, TORQUES[i]].map(|v| v.to_vec()), true);
        let status = run.generated(scalar, i, "status");
        assert_eq!(status, [answers.status], "{}: {scalar} forward dynamics' status at STATES[{i}]", board.name);
        for (output, worst) in &mut worst {
            let (got, want) = (run.generated(scalar, i, output), wanted(&answers, output));
            let error = codegen::relative_error(&got, want);
            assert!(
                error <= bound,
                "{}: generated {scalar} {output} at STATES[{i}]: {got:?} against the host's {want:?}, {error:e} apart",
                board.name
            );
            *worst = worst.max(error);
            equal += got.iter().zip(want).filter(|(g, w)| g.to_bits() == w.to_bits()).count();
            entries += want.len();
        }
    }
    Accuracy { worst, equal, entries }
}

/// The generated outputs of both scalars are the same bits on both boards.
fn check_same_bits(m4f: &Run, m7: &Run) {
    assert_eq!(m4f.generated.len(), 2 * STATES.len() * (OUTPUTS.len() + 1), "every output:\n{}", m4f.output);
    for (key, bits) in &m4f.generated {
        assert_eq!(Some(bits), m7.generated.get(key), "{key:?}: the Cortex-M4F's bits, then the Cortex-M7's");
    }
}

#[test]
#[ignore = "needs qemu-system-arm and the thumbv7em-none-eabihf target; scripts/test runs it"]
fn the_boards_compute_what_the_host_does() {
    assert!(qemu_is_installed(), "qemu-system-arm is not installed (scripts/test installs it with apt-get)");
    assert!(
        target_is_installed(),
        "the thumbv7em-none-eabihf target is not installed (rustup target add thumbv7em-none-eabihf)"
    );
    let boards = [CORTEX_M4F, CORTEX_M7];
    for board in &boards {
        assert!(
            qemu_has_machine(board.machine),
            "this qemu-system-arm has no {} board (`qemu-system-arm -machine help` lists those it has)",
            board.machine
        );
    }
    let elfs = boards.each_ref().map(build_firmware);
    let runs: Vec<Run> = boards.iter().zip(&elfs).map(|(board, elf)| Run::parse(run_on_qemu(board, elf))).collect();
    let images: Vec<Vec<u8>> = elfs.iter().map(|elf| std::fs::read(elf).expect("the ELF is readable")).collect();

    let mut accuracy = Vec::new();
    for (board, run) in boards.iter().zip(&runs) {
        check_generic(board, run);
        accuracy.push(check_generated(board, run, "f32", F32_BOUND));
        accuracy.push(check_generated(board, run, "f64", F64_BOUND));
    }
    check_same_bits(&runs[0], &runs[1]);

    let soft_f64 = |image: &[u8]| -> Vec<String> {
        functions(image).into_iter().filter(|f| SOFT_F64.contains(&f.as_str())).collect()
    };
    assert!(!soft_f64(&images[0]).is_empty(), "the Cortex-M4F's f64 arithmetic is the soft-float routines");
    assert_eq!(soft_f64(&images[1]), Vec::<String>::new(), "the Cortex-M7 image calls soft-float routines for f64");
    let f32_rnea = runs[0].instructions("f32", "rnea");
    assert!(
        f32_rnea <= F32_RNEA_INSTRUCTIONS,
        "the generated f32 RNEA takes {f32_rnea} instructions on the Cortex-M4F, over {F32_RNEA_INSTRUCTIONS}"
    );

    print_figures(&boards, &runs, &images, &accuracy);
}

/// The figures, side by side for the two boards.
fn print_figures(boards: &[Board; 2], runs: &[Run], images: &[Vec<u8>], accuracy: &[Accuracy]) {
    eprintln!("the seed SCARA on emulated boards (QEMU, -icount shift=0), checked against the host:");
    eprintln!("{:<34}{:>26}{:>26}", "instructions per call", boards[0].name, boards[1].name);
    let row = |label: &str, path: &str, function: &str| {
        let [a, b] = [0, 1].map(|k| runs[k].instructions(path, function));
        eprintln!("  {label:<32}{a:>26}{b:>26}");
    };
    row("generic f64 rnea", "generic", "rnea");
    row("generic f64 Euler-Lagrange", "generic", "lagrange");
    for scalar in ["f32", "f64"] {
        for function in ["rnea", "gravity", "mass_matrix", "forward_dynamics", "rnea_derivatives", "fk", "jacobian"] {
            row(&format!("generated {scalar} {function}"), scalar, function);
        }
    }
    eprintln!("{:<34}{:>26}{:>26}", "stack per call (B)", "", "");
    for (label, key) in [
        ("generic f64 rnea", "stack generic rnea"),
        ("generated f32 rnea", "stack f32 rnea"),
        ("generated f64 rnea", "stack f64 rnea"),
    ] {
        // The firmware leaves the 256 B below the caller's stack pointer
        // unpainted, for its own frame: a call within them shows as 256.
        let [a, b] = [0, 1].map(|k| match runs[k].figure(key) {
            "256" => "≤ 256".to_owned(),
            depth => depth.to_owned(),
        });
        eprintln!("  {label:<32}{a:>26}{b:>26}");
    }
    let memory = |k: usize| {
        let (flash, static_ram) = flash_and_static_ram(&images[k]);
        let stack: u64 = runs[k].figure("stack run").parse().expect("bytes");
        (flash, static_ram, stack)
    };
    let [(flash_a, ram_a, stack_a), (flash_b, ram_b, stack_b)] = [memory(0), memory(1)];
    eprintln!("  {:<32}{:>26}{:>26}", "flash (B)", flash_a, flash_b);
    eprintln!(
        "  {:<32}{:>26}{:>26}",
        "RAM: static + peak stack (B)",
        format!("{ram_a} + {stack_a}"),
        format!("{ram_b} + {stack_b}")
    );
    eprintln!("  Robot<3> {} B, Workspace<3> {} B", runs[0].figure("size robot"), runs[0].figure("size workspace"));
    for (k, Accuracy { worst, equal, entries }) in accuracy.iter().enumerate() {
        let scalar = if k % 2 == 0 { "f32" } else { "f64" };
        let worst: Vec<String> = worst.iter().map(|(output, e)| format!("{output} {e:.1e}")).collect();
        eprintln!(
            "  {} generated {scalar}, worst relative error against the host's f64: {}; {equal} of {entries} entries bit for bit",
            boards[k / 2].name,
            worst.join(", ")
        );
    }
}
