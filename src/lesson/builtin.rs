//! The built-in lessons and the scenarios they fly, embedded in the binary; the same files
//! are in `scenarios/` and `scenarios/lessons/` for a teacher to copy and change.

/// The built-in lessons' names, in the order the lessons menu lists them.
pub const NAMES: [&str; 3] = ["chattering", "barrier", "fault-tolerance"];

/// A built-in lesson's text.
pub fn text(name: &str) -> Option<&'static str> {
    Some(match name {
        "chattering" => include_str!("../../scenarios/lessons/chattering.toml"),
        "barrier" => include_str!("../../scenarios/lessons/barrier.toml"),
        "fault-tolerance" => include_str!("../../scenarios/lessons/fault-tolerance.toml"),
        _ => return None,
    })
}

/// The scenarios a lesson may name without a path.
pub const SCENARIOS: [&str; 5] = ["hover", "lesson-hover", "paper-scenario-1", "paper-scenario-2", "single-fault"];

/// A built-in scenario's text.
pub fn scenario_text(name: &str) -> Option<&'static str> {
    Some(match name {
        "hover" => include_str!("../../scenarios/hover.toml"),
        "lesson-hover" => include_str!("../../scenarios/lesson-hover.toml"),
        "paper-scenario-1" => crate::sim::scenario::PAPER_SCENARIO_1_TOML,
        "paper-scenario-2" => include_str!("../../scenarios/paper-scenario-2.toml"),
        "single-fault" => include_str!("../../scenarios/single-fault.toml"),
        _ => return None,
    })
}
