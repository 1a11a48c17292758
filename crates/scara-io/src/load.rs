//! The loading entry points: robot files (TOML, URDF or MJCF) and motion files.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use scara_core::JointType;

use crate::build::Built;
use crate::error::{did_you_mean, name_list, quote, ErrorKind, LoadError, Result};
use crate::file::{check_length, read_text, MAX_CSV_BYTES, MAX_FILE_BYTES};
use crate::motion::{context, csv_samples, MotionToml};
use crate::motion_spec::LoadedMotion;
use crate::robot::{FrameError, LoadOptions, LoadedRobot, SourceFormat};
use crate::urdf::document::{parse, Dialect};
use crate::{mjcf, toml_robot, urdf};

/// Loads a robot file, TOML or URDF by its extension (`.urdf` or `.xml` is URDF).
///
/// # Errors
/// A [`LoadError`] of kind [`ErrorKind::Io`] when the file cannot be read
/// (missing, a directory, a device or a pipe, larger than
/// [`MAX_FILE_BYTES`], not UTF-8 text, empty), and of
/// the other kinds when its content is at fault.
///
/// # Example
/// ```
/// use std::path::Path;
/// // The seed's 3-axis SCARA: a DH table and a state, j3 the prismatic quill.
/// let loaded = scara_io::load(Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/scara.toml")))?;
/// assert_eq!((loaded.name.as_str(), loaded.robot.dof()), ("scara-3axis", 3));
/// assert_eq!(loaded.joint_names, ["j1", "j2", "j3"]);
/// assert_eq!(loaded.state.expect("the file's [state]").q, [0.0, 0.0, 0.5]);
/// // A file that is not there is an error of kind Io, naming the path.
/// let err = scara_io::load(Path::new("no/such/robot.urdf")).unwrap_err();
/// assert_eq!(err.kind, scara_io::ErrorKind::Io);
/// assert!(err.to_string().starts_with("no/such/robot.urdf"), "{err}");
/// # Ok::<(), scara_io::LoadError>(())
/// ```
pub fn load(path: &Path) -> Result<LoadedRobot> {
    load_as(path, SourceFormat::from_path(path))
}

/// Loads a robot file of `format`, whatever its extension.
///
/// # Errors
/// See [`load`].
pub fn load_as(path: &Path, format: SourceFormat) -> Result<LoadedRobot> {
    load_with(path, format, &LoadOptions::default())
}

/// Loads a robot file of `format` as `options` say (strict, another tool).
///
/// # Errors
/// See [`load`]; with `options.strict`, the first inertia that breaks the
/// triangle inequality; a `tool` that names no frame of the robot.
///
/// # Example
/// ```
/// use std::path::Path;
/// use scara_io::{load_with, LoadOptions, SourceFormat};
/// let gripper = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/gripper.urdf"));
/// // The tool at the palm, a link welded to the forearm by a fixed joint.
/// let palm = LoadOptions { tool: Some("palm".into()), ..LoadOptions::default() };
/// let loaded = load_with(gripper, SourceFormat::Urdf, &palm)?;
/// assert_eq!(loaded.robot.tool_parent(), loaded.joint_index("elbow").expect("a joint elbow"));
/// // A tool that is no frame of the robot is refused, with the names that are.
/// let wrist = LoadOptions { tool: Some("wrist".into()), ..LoadOptions::default() };
/// let err = load_with(gripper, SourceFormat::Urdf, &wrist).unwrap_err();
/// assert_eq!(err.quantity.as_deref(), Some("tool"));
/// # Ok::<(), scara_io::LoadError>(())
/// ```
pub fn load_with(path: &Path, format: SourceFormat, options: &LoadOptions) -> Result<LoadedRobot> {
    let text = read_text(path, "robot file", MAX_FILE_BYTES)?;
    load_str_with(&text, format, Some(path), options)
}

/// Loads a robot from the text of a file of `format`; `path`, if given, is
/// only used in error messages.
///
/// # Errors
/// See [`load`].
pub fn load_str(text: &str, format: SourceFormat, path: Option<&Path>) -> Result<LoadedRobot> {
    load_str_with(text, format, path, &LoadOptions::default())
}

/// [`load_str`] as `options` say; see [`load_with`].
///
/// # Errors
/// See [`load_with`].
pub fn load_str_with(
    text: &str,
    format: SourceFormat,
    path: Option<&Path>,
    options: &LoadOptions,
) -> Result<LoadedRobot> {
    let located_path = |e: LoadError| match path {
        Some(p) => e.with_path(p),
        None => e,
    };
    check_length(text, "robot file", MAX_FILE_BYTES).map_err(located_path)?;
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let text: Arc<str> = Arc::from(text);
    let located = |e: LoadError| {
        // An error in another file (a motion's samples) already says where it is.
        if e.has_source() {
            return e;
        }
        let e = e.with_source(&text);
        match path {
            Some(p) => e.with_path(p),
            None => e,
        }
    };
    if text.trim().is_empty() {
        return Err(located(LoadError::new(ErrorKind::Io, "the file is empty: expected a TOML or URDF robot file")));
    }
    let built = match format {
        SourceFormat::Toml => toml_robot::load(&text, path.and_then(Path::parent)),
        SourceFormat::Urdf | SourceFormat::Mjcf => xml(&text, format, path),
    }
    .map_err(&located)?;
    finish(built, options, located, path)
}

/// A robot from an XML file's text, parsed once: MJCF when its root is
/// `<mujoco>` (whether the file is `.xml` or was given as URDF), else URDF;
/// a file given as MJCF must be one.
fn xml(text: &Arc<str>, format: SourceFormat, path: Option<&Path>) -> Result<Built> {
    let dialect = if format == SourceFormat::Mjcf { Dialect::Mjcf } else { Dialect::of(text) };
    let doc = parse(text, dialect)?;
    if mjcf::is_model(&doc) && dialect != Dialect::Mjcf {
        // A DTD that names another root: parsed again as the MJCF it is.
        mjcf::load(&parse(text, Dialect::Mjcf)?, text, path)
    } else if mjcf::is_model(&doc) {
        mjcf::load(&doc, text, path)
    } else if format == SourceFormat::Mjcf {
        Err(mjcf::not_a_model(&doc))
    } else {
        urdf::load(&doc, text)
    }
}

#[cfg(feature = "urdf-rs")]
/// A robot from the [`urdf_rs::Robot`] a program already holds, as
/// [`load_str_with`] loads the URDF file it was read
/// from: fixed joints merged, the tree in Pinocchio's order, the same
/// validation, warnings and `options`.
///
/// ```
/// let urdf = urdf_rs::read_from_string(
///     r#"<robot name="pendulum">
///          <link name="base"/>
///          <link name="arm">
///            <inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.01"/></inertial>
///          </link>
///          <joint name="shoulder" type="continuous">
///            <parent link="base"/><child link="arm"/><axis xyz="0 1 0"/>
///          </joint>
///        </robot>"#,
/// )
/// .expect("a URDF urdf-rs reads");
/// let loaded = scara_io::from_urdf_rs(&urdf, &scara_io::LoadOptions::default())?;
/// assert_eq!(loaded.joint_names, ["shoulder"]);
///
/// // A value has no line to point at: the error names the joint and the quantity.
/// let mut broken = urdf.clone();
/// broken.joints[0].parent.link = "bsae".into();
/// let err = scara_io::from_urdf_rs(&broken, &scara_io::LoadOptions::default()).unwrap_err();
/// assert_eq!((err.joint.as_deref(), err.quantity.as_deref(), err.line), (Some("shoulder"), Some("parent"), None));
/// assert_eq!(err.help.as_deref(), Some("did you mean \"base\"?"));
/// # Ok::<(), scara_io::LoadError>(())
/// ```
///
/// # Errors
/// The [`LoadError`] loading the equivalent URDF text gives (a name that is
/// empty or unprintable, a number that is not finite, a negative mass or
/// limit, an inertia no body has, an undefined link, a loop, a joint type
/// scara does not model, more joints than [`CAPACITY`](crate::robot::CAPACITY)),
/// without a line, column or span: the message and the `joint` and
/// `quantity` fields say where.
#[cfg_attr(docsrs, doc(cfg(feature = "urdf-rs")))]
pub fn from_urdf_rs(robot: &urdf_rs::Robot, options: &LoadOptions) -> Result<LoadedRobot> {
    // The reader's spans stand for places in a text this robot does not have.
    let unplaced = |mut e: LoadError| {
        e.span = None;
        e
    };
    let built = urdf::from_values(robot).map_err(unplaced)?;
    finish(built, options, unplaced, None)
}

/// A built robot as `options` say: its inertias that no rigid body has
/// refused (strict) or kept as warnings, each error `located`; the tool
/// chosen, its error naming the `path`.
pub(crate) fn finish(
    built: Built,
    options: &LoadOptions,
    located: impl Fn(LoadError) -> LoadError,
    path: Option<&Path>,
) -> Result<LoadedRobot> {
    let Built { mut loaded, inconsistent, strict } = built;
    let mut inconsistent = inconsistent.into_iter().map(located);
    if strict || options.strict {
        if let Some(mut e) = inconsistent.next() {
            e.help = Some("strict loading refuses inertias no rigid body has; without it they warn".into());
            return Err(e);
        }
    }
    loaded.physical_warnings =
        inconsistent.map(|e| format!("{e}; computed as given (strict loading refuses it)")).collect();
    if let Some(tool) = &options.tool {
        choose_tool(&mut loaded, tool).map_err(|e| match path {
            Some(p) => e.with_path(p),
            None => e,
        })?;
    }
    Ok(*loaded)
}

/// Puts the robot's tool at the frame called `name`.
fn choose_tool(loaded: &mut LoadedRobot, name: &str) -> Result<()> {
    let refuse = |message: String, help: String| {
        Err(LoadError::new(ErrorKind::Format, message).with_quantity("tool").with_help(help))
    };
    let names: Vec<String> = loaded.frame_names().into_iter().map(str::to_string).collect();
    let (link, offset) = match loaded.frame(name) {
        Ok(scara_core::Frame::Tool) => return Ok(()),
        Ok(scara_core::Frame::Link(i)) => (Some(i), scara_core::nalgebra::Isometry3::identity()),
        Ok(scara_core::Frame::Fixed { link, offset }) => (link, offset),
        Err(e @ FrameError::Ambiguous { .. }) => {
            return refuse(e.to_string(), "name the tool by a name no other frame has".into());
        }
        Err(FrameError::Unknown(_)) => {
            let mut help = format!("a joint, link or frame of the robot: {}", name_list(&names));
            if let Some(close) = did_you_mean(name, names.iter().map(String::as_str)) {
                help = format!("did you mean {}? {help}", quote(close));
            }
            return refuse(format!("tool {} is not a frame of the robot", quote(name)), help);
        }
    };
    let Some(link) = link else {
        return refuse(
            format!("tool {} is fixed to the base: a tool moves with a link", quote(name)),
            "a link the joints move".into(),
        );
    };
    match loaded.robot.clone().with_tool_on(link, offset) {
        Ok(robot) => loaded.robot = robot,
        Err(e) => return refuse(loaded.describe(&e), "a tool of finite pose".into()),
    }
    Ok(())
}

/// Reads a motion file for `robot`: a CSV of samples (`.csv`), or else a TOML
/// file holding the keys of a `[motion]` table at its top level (angles in
/// rad unless the file says `angles = "deg"`).
///
/// # Errors
/// A [`LoadError`] with the file, line and column at fault.
///
/// # Example
/// ```
/// use std::path::Path;
/// let puma = scara_io::load(Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/puma560.toml")))?;
/// // A motion file holds the keys of a robot file's [motion] table.
/// let dir = std::env::temp_dir().join(format!("scara-io-doc-motion-{}", std::process::id()));
/// std::fs::create_dir_all(&dir).expect("a folder");
/// let path = dir.join("wave.toml");
/// let text = "type = \"quintic\"\nangles = \"deg\"\ntimes = [0, 2]\nq = [[0, 0, 0, 0, 0, 0], [90, 0, 0, 0, 0, 0]]\n";
/// std::fs::write(&path, text).expect("written");
/// let motion = scara_io::load_motion(&path, &puma)?;
/// assert_eq!((motion.spec.kind_name(), motion.spec.end_time()), ("quintic", Some(2.0)));
/// let (q, _, _) = motion.spec.sample_rows(&[2.0])?;
/// assert!((q[0] - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
/// # std::fs::remove_dir_all(&dir).ok();
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn load_motion(path: &Path, robot: &LoadedRobot) -> Result<LoadedMotion> {
    let csv = path.extension().and_then(|e| e.to_str()).is_some_and(|e| e.eq_ignore_ascii_case("csv"));
    let text = read_text(path, "motion file", if csv { MAX_CSV_BYTES } else { MAX_FILE_BYTES })?;
    let dir = path.parent().map(Path::to_path_buf);
    // An error in the samples file a motion names already carries that file's path.
    load_motion_str(&text, csv, robot, dir).map_err(|e| if e.path.is_some() { e } else { e.with_path(path) })
}

/// Reads a motion from text: CSV samples when `csv`, else a TOML motion
/// table at the top level; a samples `file` is relative to `dir`.
///
/// # Errors
/// A [`LoadError`] with the line and column at fault.
///
/// # Example
/// ```
/// use std::path::Path;
/// let seed = scara_io::load(Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/scara.toml")))?;
/// // Samples of the three joints, columns in the robot's order after t.
/// let csv = "t,q1,q2,q3\n0,0,0,0.5\n0.1,0.1,0.05,0.5\n0.3,0.2,0.0,0.45\n";
/// let motion = scara_io::load_motion_str(csv, true, &seed, None)?;
/// assert_eq!((motion.spec.kind_name(), motion.spec.dof()), ("samples", 3));
/// // Times that do not increase are refused at their line.
/// let err = scara_io::load_motion_str("t,q1,q2,q3\n0,0,0,0\n0,1,1,1\n", true, &seed, None).unwrap_err();
/// assert_eq!(err.line, Some(3), "{err}");
/// # Ok::<(), scara_io::LoadError>(())
/// ```
pub fn load_motion_str(text: &str, csv: bool, robot: &LoadedRobot, dir: Option<PathBuf>) -> Result<LoadedMotion> {
    let kinds: Vec<JointType> = robot.robot.joints().iter().map(|j| j.kind).collect();
    let cx = context(robot, &kinds, dir);
    check_length(text, "motion file", if csv { MAX_CSV_BYTES } else { MAX_FILE_BYTES })?;
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let source: Arc<str> = Arc::from(text);
    let result = if csv {
        csv_samples(text, &cx).map(|spec| LoadedMotion { spec, duration: None, samples_file: None })
    } else {
        match toml::from_str::<MotionToml>(text) {
            Ok(table) => table.read(0..0, &cx),
            Err(e) => Err(crate::toml_messages::parse_error(&e, text)),
        }
    };
    result.map_err(|e| if e.line.is_some() || e.has_source() { e } else { e.with_source(&source) })
}

#[cfg(test)]
mod tests {
    use scara_core::motion::Interpolation;

    use super::*;
    use crate::motion_spec::MotionSpec;
    use crate::robot::tests::seed as seed_scara;

    #[test]
    fn a_csv_of_samples_is_the_motion_of_its_numbers_fitted_once() {
        let text = "t,q1,q2,q3\n# a comment\n0,0,0,0.5\n0.1,0.1,0.05,0.5\n\n0.3,0.2,0.0,0.45\n";
        let loaded = load_motion_str(text, true, &seed_scara(), None).unwrap();
        let q = vec![0.0, 0.0, 0.5, 0.1, 0.05, 0.5, 0.2, 0.0, 0.45];
        let expected = MotionSpec::samples(3, vec![0.0, 0.1, 0.3], q.clone(), None, None).unwrap();
        assert_eq!(loaded, LoadedMotion { spec: expected, duration: None, samples_file: None });
        let core = scara_core::motion::SampledMotion::new(3, vec![0.0, 0.1, 0.3], q, None, None).unwrap();
        assert_eq!(loaded.spec.fitted(), Some(&core));
    }

    #[test]
    fn a_toml_motion_file_reads_into_the_same_description() {
        let text =
            "type = \"cubic\"\nduration = 2.0\nangles = \"deg\"\ntimes = [0, 1]\nq = [[0, 0, 0.1], [90, 0, 0.2]]\n";
        let loaded = load_motion_str(text, false, &seed_scara(), None).unwrap();
        let right = std::f64::consts::FRAC_PI_2;
        let expected = MotionSpec::waypoints(
            Interpolation::Cubic,
            3,
            vec![0.0, 1.0],
            vec![0.0, 0.0, 0.1, right, 0.0, 0.2],
            None,
            None,
        )
        .unwrap();
        assert_eq!(loaded, LoadedMotion { spec: expected, duration: Some(2.0), samples_file: None });
        let err = load_motion_str(
            "type = \"cubic\"\ntimes = [0, 0]\nq = [[0, 0, 0], [0, 0, 0]]\n",
            false,
            &seed_scara(),
            None,
        )
        .unwrap_err();
        assert_eq!((err.kind, err.line, err.quantity.as_deref()), (ErrorKind::Format, Some(2), Some("times")));
    }

    #[test]
    fn texts_past_the_size_limit_are_refused_before_they_are_parsed() {
        let big = "#".repeat(MAX_FILE_BYTES as usize + 1);
        let err = load_str(&big, SourceFormat::Toml, Some(Path::new("big.toml"))).unwrap_err();
        assert_eq!(err.kind, ErrorKind::Io);
        assert!(err.to_string().starts_with("big.toml: is too large for a robot file"), "{err}");
        let err = load_motion_str(&big, false, &seed_scara(), None).unwrap_err();
        assert!(err.message.contains("too large for a motion file"), "{err}");
        // A CSV of samples may be larger.
        let err = load_motion_str(&big, true, &seed_scara(), None).unwrap_err();
        assert!(err.message.contains("the CSV is empty"), "{err}");
        let bigger = "#".repeat(MAX_CSV_BYTES as usize + 1);
        let err = load_motion_str(&bigger, true, &seed_scara(), None).unwrap_err();
        assert!(err.message.contains("too large for a motion file: 16777217 bytes"), "{err}");
    }

    #[test]
    fn a_samples_file_without_a_folder_is_confined_to_the_current_one() {
        for file in ["/etc/passwd.csv", "../x.csv", "/etc/passwd"] {
            let text = format!("type = \"samples\"\nfile = \"{file}\"\n");
            let err = load_motion_str(&text, false, &seed_scara(), None).unwrap_err();
            assert_eq!((err.line, err.quantity.as_deref()), (Some(2), Some("file")), "{err}");
            assert!(err.message.contains("outside") || err.message.contains("not a .csv"), "{err}");
        }
    }
}
