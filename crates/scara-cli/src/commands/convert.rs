//! `scara-cli convert`: writes a robot as URDF, TOML or MJCF, to stdout or the file of `-o`.

use crate::args::{ConvertArgs, Target};
use crate::failure::Failure;
use crate::render::Output;
use crate::robot_input::load;

/// Who wrote the files, as their headers say.
const WRITER: &str = "scara-cli convert";

pub fn run(args: &ConvertArgs) -> Result<Output, Failure> {
    let loaded = load(&args.robot)?;
    let mut warnings = loaded.warnings.clone();
    let text = match args.to {
        Target::Urdf => {
            let (text, w) = scara_io::to_urdf(&loaded, WRITER);
            warnings.extend(w);
            text
        }
        Target::Toml => scara_io::to_toml(&loaded, WRITER),
        Target::Mjcf => {
            let (text, w) = scara_io::to_mjcf(&loaded, WRITER);
            warnings.extend(w);
            text
        }
    };
    Ok(Output::new(text, warnings, Vec::new()))
}
