//! Hostile and odd URDF files: each fault a clear, located error, never a
//! panic, a hang or a silently different robot.

use crate::error::{ErrorKind, LoadError};
use crate::load::load_str;
use crate::robot::{LoadedRobot, SourceFormat};

fn load(text: &str) -> Result<LoadedRobot, LoadError> {
    load_str(text, SourceFormat::Urdf, None)
}

#[test]
fn placeholder() {
    assert!(load("<robot name=\"r\"/>").is_err());
    let _ = ErrorKind::Io;
}
