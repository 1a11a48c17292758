//! Robot files for scara (completed by the CLI issue).

/// The joint capacity of robots loaded from files.
pub const CAPACITY: usize = 64;

/// A robot as loaded from a file.
pub type HostRobot = scara_core::Robot<CAPACITY>;
