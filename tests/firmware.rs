//! The seed SCARA's dynamics run on a microcontroller, not only build for one:
//! the firmware in tests/firmware runs RNEA and Euler-Lagrange on an emulated
//! Cortex-M4F (QEMU's mps2-an386) and prints the torques over semihosting;
//! here they must equal the host's bit for bit. Its instruction counts, stack
//! depths and the ELF's flash and RAM are printed (`-- --nocapture`).
//!
//! It needs qemu-system-arm and the thumbv7em-none-eabihf target, so it is
//! ignored by a plain `cargo test` (which reports it as ignored) and run by
//! scripts/test with `--ignored` once both are installed. Asked to run
//! without them, it fails naming what is missing: it never passes unchecked.

use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use scara_core::{lagrange_into, rnea_into, robots, Friction, Robot, Workspace};

include!("firmware/src/states.rs");

const TARGET: &str = "thumbv7em-none-eabihf";
const QEMU: &str = "qemu-system-arm";
/// The firmware runs in about a second; a hung board fails the test instead.
const QEMU_TIMEOUT: Duration = Duration::from_secs(60);

fn qemu_is_installed() -> bool {
    Command::new(QEMU).arg("--version").stdout(Stdio::null()).stderr(Stdio::null()).status().is_ok_and(|s| s.success())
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

/// Builds the firmware in its own target directory (the outer build's is
/// locked while the tests run) and returns the ELF's path.
fn build_firmware() -> PathBuf {
    let manifest_dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("firmware");
    let target_dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("firmware");
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let status = Command::new(cargo)
        .current_dir(&manifest_dir)
        .args(["build", "--release", "--target", TARGET, "--target-dir"])
        .arg(&target_dir)
        // Flags meant for the host (say -C target-cpu=native) would break the thumb build.
        .env_remove("RUSTFLAGS")
        .env_remove("CARGO_ENCODED_RUSTFLAGS")
        .status()
        .expect("cargo runs");
    assert!(status.success(), "the firmware did not build");
    target_dir.join(TARGET).join("release").join("scara-firmware")
}

/// Runs the ELF on the emulated board and returns what it printed.
fn run_on_qemu(elf: &Path) -> String {
    let mut child = Command::new(QEMU)
        .args(["-machine", "mps2-an386", "-cpu", "cortex-m4", "-nographic"])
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
            panic!("the firmware did not finish within {QEMU_TIMEOUT:?}");
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    let mut output = String::new();
    child.stdout.take().expect("stdout is piped").read_to_string(&mut output).expect("the output is UTF-8");
    assert!(status.success(), "the firmware failed ({status}):\n{output}");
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

/// Flash (what is loaded: code, constants and .data's initial values) and
/// static RAM (.data, .bss: what memory.x places at RAM's origin and above)
/// of a 32-bit little-endian ELF, from its section headers.
fn flash_and_static_ram(elf: &[u8]) -> (u64, u64) {
    const RAM_ORIGIN: u32 = 0x2000_0000;
    const SHF_ALLOC: u32 = 0x2;
    const SHT_NOBITS: u32 = 8;
    let u16_at = |at: usize| u16::from_le_bytes([elf[at], elf[at + 1]]) as usize;
    let u32_at = |at: usize| u32::from_le_bytes([elf[at], elf[at + 1], elf[at + 2], elf[at + 3]]);
    assert_eq!(&elf[..5], b"\x7fELF\x01", "a 32-bit ELF");
    let (offset, entry_size, count) = (u32_at(0x20) as usize, u16_at(0x2e), u16_at(0x30));
    let (mut flash, mut ram) = (0, 0);
    for header in (0..count).map(|i| offset + i * entry_size) {
        let (kind, flags, address) = (u32_at(header + 4), u32_at(header + 8), u32_at(header + 12));
        let size = u64::from(u32_at(header + 20));
        if flags & SHF_ALLOC == 0 {
            continue;
        }
        if kind != SHT_NOBITS {
            flash += size;
        }
        if address >= RAM_ORIGIN {
            ram += size;
        }
    }
    (flash, ram)
}

#[test]
#[ignore = "needs qemu-system-arm and the thumbv7em-none-eabihf target; scripts/test runs it"]
fn the_firmwares_torques_are_the_hosts_bit_for_bit() {
    assert!(qemu_is_installed(), "qemu-system-arm is not installed (scripts/test installs it with apt-get)");
    assert!(
        target_is_installed(),
        "the thumbv7em-none-eabihf target is not installed (rustup target add thumbv7em-none-eabihf)"
    );
    let elf = build_firmware();
    let output = run_on_qemu(&elf);

    let mut compared = 0;
    let figure = |key: &str| -> String {
        let line = output.lines().find(|l| l.starts_with(key)).unwrap_or_else(|| panic!("no `{key}` in:\n{output}"));
        line[key.len()..].trim().to_owned()
    };
    for line in output.lines().filter(|l| l.starts_with("tau ")) {
        let fields: Vec<&str> = line.split_whitespace().collect();
        let (algorithm, i) = (fields[1], fields[2].parse::<usize>().expect("a state's index"));
        let on_board: Vec<u64> =
            fields[3..6].iter().map(|h| u64::from_str_radix(h, 16).expect("f64 bits in hex")).collect();
        let on_host = host_torques(algorithm, &STATES[i]).map(f64::to_bits);
        assert_eq!(on_board, on_host, "{algorithm} at STATES[{i}]: the board's bits, then the host's");
        compared += 1;
    }
    assert_eq!(compared, 2 * STATES.len(), "every state, by both algorithms:\n{output}");
    assert!(output.lines().any(|l| l == "done"), "the firmware did not finish:\n{output}");

    let (flash, static_ram) = flash_and_static_ram(&std::fs::read(&elf).expect("the ELF is readable"));
    let stack: u64 = figure("stack run").parse().expect("bytes");
    eprintln!("the seed SCARA on an emulated Cortex-M4F (QEMU mps2-an386), equal to the host's bit for bit:");
    eprintln!("  instructions per call: RNEA {}, Euler-Lagrange {}", figure("insns rnea"), figure("insns lagrange"));
    eprintln!("  stack per call: RNEA {} B, Euler-Lagrange {} B", figure("stack rnea"), figure("stack lagrange"));
    eprintln!("  Robot<3> {} B, Workspace<3> {} B", figure("size robot"), figure("size workspace"));
    eprintln!(
        "  firmware: flash {flash} B, RAM {} B ({static_ram} B static + {stack} B peak stack)",
        static_ram + stack
    );
}
