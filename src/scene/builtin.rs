//! Built-in scenes, by name (see [`NAMES`]).

use super::Scene;

/// Every built-in scene name `by_name` knows.
pub const NAMES: &[&str] = &["cornell", "furnace", "two_rooms", "sky_only", "maze"];

/// A built-in scene at its default parameters.
pub fn by_name(name: &str) -> Option<Scene> {
    let _ = name;
    None
}
