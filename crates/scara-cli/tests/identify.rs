//! `scara-cli excite` and `scara-cli identify`: a motion file that
//! `simulate` runs, a recording of it identified back to the robot's base
//! parameters, the robot file written, and bad recordings refused (exit 2)
//! naming the file, line, column and joint.

use std::path::Path;
use std::process::{Command, Output};

fn cli(args: &[&str], dir: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_scara-cli")).args(args).current_dir(dir).output().expect("scara-cli runs")
}

fn seed_file() -> String {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/scara.toml").display().to_string()
}

fn text(o: &Output) -> (String, String) {
    (String::from_utf8_lossy(&o.stdout).into_owned(), String::from_utf8_lossy(&o.stderr).into_owned())
}

#[test]
fn excite_simulate_identify_round_trip() {
    let dir = crate::common::fresh_dir("round-trip");
    let robot = seed_file();
    let o =
        cli(&["excite", &robot, "--period", "4", "--harmonics", "3", "--evaluations", "30", "-o", "motion.toml"], &dir);
    assert!(o.status.success(), "{:?}", text(&o));
    let o = cli(&["simulate", &robot, "--motion", "motion.toml", "--dt", "0.005", "-f", "csv", "-o", "run.csv"], &dir);
    assert!(o.status.success(), "{:?}", text(&o));
    let o = cli(&["identify", &robot, "run.csv", "-f", "json"], &dir);
    assert!(o.status.success(), "{:?}", text(&o));
    let (stdout, _) = text(&o);
    assert!(stdout.contains("\"base_parameters\"") && stdout.contains("m3"), "{stdout}");
    let o = cli(&["identify", &robot, "run.csv", "-f", "csv"], &dir);
    let (stdout, _) = text(&o);
    assert!(stdout.starts_with("base_parameter,estimate,std_dev"), "{stdout}");
    let o = cli(&["identify", &robot, "run.csv", "-o", "identified.toml"], &dir);
    assert!(o.status.success(), "{:?}", text(&o));
    let (stdout, _) = text(&o);
    assert!(stdout.contains("base parameter"), "{stdout}");
    let o = cli(&["info", "identified.toml"], &dir);
    assert!(o.status.success(), "{:?}", text(&o));
    // Headed by who wrote it, and a DH robot stays a DH table.
    let written = std::fs::read_to_string(dir.join("identified.toml")).unwrap();
    assert!(written.starts_with("# written by scara-cli identify from run.csv\n"), "{written}");
    assert!(written.contains("convention = \"dh\""), "{written}");
    // Positions alone: q̇ and q̈ by filtering and differences.
    let csv = std::fs::read_to_string(dir.join("run.csv")).unwrap();
    let keep = [0, 1, 2, 3, 10, 11, 12];
    let only_q: String = csv
        .lines()
        .map(|l| {
            let cells: Vec<&str> = l.split(',').collect();
            keep.iter().map(|&k| cells[k]).collect::<Vec<_>>().join(",") + "\n"
        })
        .collect();
    std::fs::write(dir.join("q.csv"), only_q).unwrap();
    let o = cli(&["identify", &robot, "q.csv", "--cutoff", "20"], &dir);
    assert!(o.status.success(), "{:?}", text(&o));
    assert!(text(&o).1.contains("filtered at 20 Hz"));
}

#[test]
fn bad_recordings_exit_2_naming_what_is_wrong() {
    let dir = crate::common::fresh_dir("bad");
    let robot = seed_file();
    let cases: [(&str, &str); 4] = [
        ("t,q_j1,q_j2,q_j3,tau_j1,tau_j2\n0,0,0,0,0,0\n", "no column tau_j3 for joint \"j3\""),
        (
            "t,q_j1,q_j2,q_j3,tau_j1,tau_j2,tau_j3\n0,0,0,0,0,0,0\n0.1,0,nan,0,0,0,0\n",
            "missing.csv:3:7: joint \"j2\": column q_j2 (joint \"j2\"): `nan` is not a finite number",
        ),
        (
            "t,q_j1,q_j2,q_j3,tau_j1,tau_j2,tau_j3\n0,0,0,0,0,0,0\n0.1,0,0,0,0\n",
            "missing.csv:3:1: this row has 5 columns",
        ),
        ("t,q_j1,q_j2,q_j3,tau_j1,tau_j2,tau_j3,qd_j1\n0,0,0,0,0,0,0,0\n", "none for joint \"j2\""),
    ];
    for (csv, message) in cases {
        std::fs::write(dir.join("missing.csv"), csv).unwrap();
        let o = cli(&["identify", &robot, "missing.csv"], &dir);
        assert_eq!(o.status.code(), Some(2), "{:?}", text(&o));
        assert!(text(&o).1.contains(message), "{:?} lacks {message}", text(&o).1);
    }
    // Too short for the base parameters.
    std::fs::write(dir.join("short.csv"), "t,q_j1,q_j2,q_j3,tau_j1,tau_j2,tau_j3\n0,0,0,0,0,0,0\n0.1,0,0,0,0,0,0\n")
        .unwrap();
    let o = cli(&["identify", &robot, "short.csv"], &dir);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o).1.contains("Nyquist") || text(&o).1.contains("fewer than"), "{:?}", text(&o));
    let o = cli(&["excite", &robot, "--period=-1"], &dir);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o).1.contains("period"), "{:?}", text(&o));
    // Not a file scara reads whole: a device, a directory, a file with NUL bytes.
    std::fs::write(dir.join("nul.csv"), "t,q_j1\0\n").unwrap();
    for (data, message) in
        [("/dev/zero", "is not a regular file"), (".", "is a directory"), ("nul.csv", "it holds NUL bytes")]
    {
        let o = cli(&["identify", &robot, data], &dir);
        assert_eq!(o.status.code(), Some(2), "{:?}", text(&o));
        assert!(text(&o).1.contains(message), "{:?} lacks {message}", text(&o).1);
    }
    // Searches and motions past their bounds, refused naming the bound.
    for (flag, message) in [("--evaluations=100000000", "fewer evaluations"), ("--step=1e-9", "waypoints")] {
        let o = cli(&["excite", &robot, flag], &dir);
        assert_eq!(o.status.code(), Some(2), "{:?}", text(&o));
        assert!(text(&o).1.contains(message), "{:?} lacks {message}", text(&o).1);
    }
}

/// A recording of the seed SCARA's exciting motion simulated in `dir` as
/// `run.csv` (and a second motion as `other.csv` when `second`).
fn recorded(dir: &Path, second: bool) {
    let robot = seed_file();
    for (seed, motion, run) in
        [("0", "motion.toml", "run.csv"), ("1", "other.toml", "other.csv")].iter().take(1 + second as usize)
    {
        let o = cli(
            &[
                "excite",
                &robot,
                "--period",
                "4",
                "--harmonics",
                "3",
                "--evaluations",
                "30",
                "--seed",
                seed,
                "-o",
                motion,
            ],
            dir,
        );
        assert!(o.status.success(), "{:?}", text(&o));
        let o = cli(&["simulate", &robot, "--motion", motion, "--dt", "0.005", "-f", "csv", "-o", run], dir);
        assert!(o.status.success(), "{:?}", text(&o));
    }
}

/// Every residual exactly zero (torques all zero, fitted by zero parameters):
/// weighted least squares falls back to equal weights, not 1/0 and NaN.
#[test]
fn zero_residuals_fit_with_weighted_least_squares() {
    let dir = crate::common::fresh_dir("zero-residuals");
    recorded(&dir, false);
    let csv = std::fs::read_to_string(dir.join("run.csv")).unwrap();
    let zeroed: String = csv
        .lines()
        .enumerate()
        .map(|(k, l)| {
            let mut cells: Vec<&str> = l.split(',').collect();
            if k > 0 {
                cells[10..].iter_mut().for_each(|c| *c = "0");
            }
            cells.join(",") + "\n"
        })
        .collect();
    std::fs::write(dir.join("zero.csv"), zeroed).unwrap();
    let o = cli(&["identify", &seed_file(), "zero.csv", "-f", "json"], &dir);
    assert!(o.status.success(), "{:?}", text(&o));
    let (stdout, _) = text(&o);
    assert!(stdout.contains("\"weight\": 1.0") && !stdout.contains("NaN") && !stdout.contains("null"), "{stdout}");
    assert!(stdout.contains("\"estimate\": 0.0"), "{stdout}");
}

/// `-o` writes the format its extension names, headed as identified from the
/// recording; an extension identify does not write is refused before work,
/// and no file is left.
#[test]
fn the_identified_robot_file_is_written_in_the_format_its_name_says() {
    let dir = crate::common::fresh_dir("formats");
    recorded(&dir, false);
    let robot = seed_file();
    let o = cli(&["identify", &robot, "run.csv", "-o", "identified.urdf"], &dir);
    assert!(o.status.success(), "{:?}", text(&o));
    let urdf = std::fs::read_to_string(dir.join("identified.urdf")).unwrap();
    assert!(urdf.starts_with("<?xml") && urdf.contains("<robot name="), "{urdf}");
    assert!(urdf.contains("written by scara-cli identify from run.csv") && !urdf.contains("convert"), "{urdf}");
    let o = cli(&["info", "identified.urdf"], &dir);
    assert!(o.status.success(), "{:?}", text(&o));
    let o = cli(&["identify", &robot, "run.csv", "-o", "identified.toml"], &dir);
    assert!(o.status.success(), "{:?}", text(&o));
    let toml = std::fs::read_to_string(dir.join("identified.toml")).unwrap();
    assert!(toml.starts_with("# written by scara-cli identify from run.csv\n"), "{toml}");
    for name in ["identified.txt", "identified", "identified.xml"] {
        let o = cli(&["identify", &robot, "run.csv", "-o", name], &dir);
        assert_eq!(o.status.code(), Some(2), "{name}: {:?}", text(&o));
        assert!(text(&o).1.contains(".toml or .urdf"), "{name}: {:?}", text(&o));
        assert!(!dir.join(name).exists(), "{name} was written");
    }
}

/// `--validate OTHER.csv` predicts a second recording: the RMS error per
/// joint in the table and the JSON; the standard parameters the torques do
/// not determine are listed and warned of.
#[test]
fn a_second_recording_validates_the_fit() {
    let dir = crate::common::fresh_dir("validate");
    recorded(&dir, true);
    let robot = seed_file();
    let o = cli(&["identify", &robot, "run.csv", "--validate", "other.csv", "-f", "json"], &dir);
    assert!(o.status.success(), "{:?}", text(&o));
    let (stdout, stderr) = text(&o);
    let rms: Vec<f64> = stdout
        .lines()
        .filter_map(|l| l.trim().strip_prefix("\"validation_rms\": "))
        .map(|v| v.trim_end_matches(',').parse().unwrap())
        .collect();
    assert_eq!(rms.len(), 3, "{stdout}");
    assert!(rms.iter().all(|r| *r < 1e-6), "{rms:?}");
    assert!(stdout.contains("\"data\": \"other.csv\""), "{stdout}");
    assert!(stdout.contains("\"undetermined_parameters\": [") && stdout.contains("\"Izz2\""), "{stdout}");
    assert!(stderr.contains("not determined by joint torques") && stderr.contains("Izz2"), "{stderr}");
    let o = cli(&["identify", &robot, "run.csv", "--validate", "other.csv"], &dir);
    assert!(text(&o).0.contains("validation RMS"), "{:?}", text(&o));
    // A bad second recording is refused naming it.
    std::fs::write(dir.join("bad.csv"), "t,q_j1\n0,0\n").unwrap();
    let o = cli(&["identify", &robot, "run.csv", "--validate", "bad.csv"], &dir);
    assert_eq!(o.status.code(), Some(2), "{:?}", text(&o));
    assert!(text(&o).1.contains("bad.csv"), "{:?}", text(&o));
}
