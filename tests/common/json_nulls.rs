//! Where the run JSON (`simulate --json`, `compare --json`) may hold `null`: only at the figures
//! it documents as "or null". Included by the tests that check it (`#[path]`).

use serde_json::Value;

/// The JSON paths of one run where `null` is promised: the optional figures.
fn may_be_null(path: &str) -> bool {
    ["t_fail", "reason", "t_fault"].contains(&path)
        || ["t_bar.", "max_gain.", "final_gain."].iter().any(|p| path.starts_with(p))
}

/// The first `null` in the run JSON `v` (at `path`) where a number is promised, if any.
pub fn misplaced_null(v: &Value, path: &str) -> Option<String> {
    match v {
        Value::Null if !may_be_null(path) => Some(path.to_string()),
        Value::Object(m) => m
            .iter()
            .find_map(|(k, v)| misplaced_null(v, &if path.is_empty() { k.clone() } else { format!("{path}.{k}") })),
        Value::Array(a) => a.iter().enumerate().find_map(|(i, v)| misplaced_null(v, &format!("{path}[{i}]"))),
        _ => None,
    }
}
