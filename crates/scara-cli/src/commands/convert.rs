//! `scara-cli convert`: writes a robot as URDF or as TOML, to a file or to stdout.

use crate::args::{ConvertArgs, Target};
use crate::failure::Failure;
use crate::render::Output;
use crate::robot_input::load;

pub fn run(args: &ConvertArgs) -> Result<Output, Failure> {
    let loaded = load(&args.robot)?;
    let mut warnings = loaded.warnings.clone();
    let text = match args.to {
        Target::Urdf => {
            let (text, w) = scara_io::to_urdf(&loaded);
            warnings.extend(w);
            text
        }
        Target::Toml => scara_io::to_toml(&loaded),
    };
    match &args.output {
        Some(out) => {
            std::fs::write(out, &text).map_err(|e| {
                Failure::Usage(format!(
                    "cannot write the output to {}: {}",
                    crate::failure::printable_path(out),
                    crate::failure::io_reason(&e)
                ))
            })?;
            Ok(Output { stdout: String::new(), warnings, notes: Vec::new() })
        }
        None => Ok(Output { stdout: text, warnings, notes: Vec::new() }),
    }
}
