//! Between dotted field paths (`faults[1].start_s`) and places in the parsed document: where a
//! path's key is written, and which key a byte offset belongs to.

use std::ops::Range;
use toml::de::{DeTable, DeValue};

/// The channel names a `controllers.<law>.<channel>` path may carry; `all` stands in for them.
const CHANNELS: [&str; 4] = ["z", "phi", "theta", "psi"];

/// One step of a dotted path: a key, optionally indexing into an array of tables.
#[derive(Debug, PartialEq)]
struct Segment<'p> {
    key: &'p str,
    index: Option<usize>,
}

fn segments(path: &str) -> Vec<Segment<'_>> {
    path.split('.')
        .map(|s| match s.split_once('[') {
            Some((key, rest)) => Segment { key, index: rest.trim_end_matches(']').parse().ok() },
            None => Segment { key: s, index: None },
        })
        .collect()
}

/// Where `path` is written: the span of its key and whether the whole path was found. When only a
/// prefix exists, the span is that of the deepest existing key (or array element); `None` when
/// not even the first key exists.
fn span_of(root: &DeTable<'_>, path: &str) -> (Option<Range<usize>>, bool) {
    let mut table = root;
    let mut span = None;
    let segs = segments(path);
    for (i, seg) in segs.iter().enumerate() {
        let Some((k, v)) = table.iter().find(|(k, _)| k.get_ref() == seg.key) else { return (span, false) };
        span = Some(k.span());
        let mut value = v;
        if let Some(n) = seg.index {
            let Some(item) = v.get_ref().as_array().and_then(|a| a.get(n)) else { return (span, false) };
            span = Some(item.span());
            value = item;
        }
        match value.get_ref() {
            DeValue::Table(t) => table = t,
            _ if i + 1 < segs.len() => return (span, false),
            _ => {}
        }
    }
    (span, true)
}

/// The field path as the file spells it and the span to report for a violation at `path`.
///
/// A per-channel gain (`controllers.surface.phi.beta`) that the file sets only in the `all` table
/// is reported at `controllers.surface.all.beta`, the key the reader has to change; the same holds
/// inside a session file (`scenario.controllers.…`, `edit[2].gains.…`).
pub(crate) fn locate(root: &DeTable<'_>, path: &str) -> (String, Option<Range<usize>>) {
    let (span, found) = span_of(root, path);
    if found {
        return (path.to_string(), span);
    }
    // `<gains table>.<law>.<channel>.<key>`, the gains table being a scenario's `controllers`
    // (perhaps inside a session's `scenario`) or a session edit's `gains`.
    let mut parts: Vec<&str> = path.split('.').collect();
    let n = parts.len();
    if n >= 4 && ["controllers", "gains"].contains(&parts[n - 4]) && CHANNELS.contains(&parts[n - 2]) {
        parts[n - 2] = "all";
        let all = parts.join(".");
        if let (Some(s), true) = span_of(root, &all) {
            return (all, Some(s));
        }
    }
    (path.to_string(), span)
}

fn holds(span: &Range<usize>, offset: usize) -> bool {
    span.contains(&offset) || (span.is_empty() && span.start == offset)
}

/// The dotted path of the key whose name or value covers byte `offset`, if any.
pub(crate) fn path_at(table: &DeTable<'_>, offset: usize) -> Option<String> {
    for (k, v) in table.iter() {
        let key = k.get_ref().as_ref();
        if holds(&k.span(), offset) {
            return Some(key.to_string());
        }
        let inner = match v.get_ref() {
            DeValue::Table(t) => path_at(t, offset).map(|p| format!("{key}.{p}")),
            DeValue::Array(items) => items.iter().enumerate().find_map(|(i, item)| match item.get_ref() {
                DeValue::Table(t) => path_at(t, offset)
                    .map(|p| format!("{key}[{i}].{p}"))
                    .or_else(|| holds(&item.span(), offset).then(|| format!("{key}[{i}]"))),
                _ => None,
            }),
            _ => None,
        };
        if inner.is_some() {
            return inner;
        }
        if holds(&v.span(), offset) {
            return Some(key.to_string());
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    const DOC: &str = "name = \"x\"\n[controllers.surface.all]\nbeta = 3\n\n[[faults]]\nrotor = 2\n\n[[faults]]\n\
                       rotor = 3\nstart_s = 5\n[reference]\nkind = \"hover\"\nposition_m = [0, 0, 1]\n";

    fn at(path: &str) -> (String, Option<String>) {
        let doc = DeTable::parse(DOC).map_err(|e| e.to_string());
        let Ok(doc) = doc else { panic!("{doc:?}") };
        let (field, span) = locate(doc.get_ref(), path);
        (field, span.map(|s| DOC[s].to_string()))
    }

    #[test]
    fn paths_resolve_to_their_keys() {
        assert_eq!(at("name"), ("name".into(), Some("name".into())));
        assert_eq!(at("faults[1].start_s"), ("faults[1].start_s".into(), Some("start_s".into())));
        assert_eq!(at("reference.position_m"), ("reference.position_m".into(), Some("position_m".into())));
    }

    #[test]
    fn missing_keys_fall_back_to_the_enclosing_table_or_to_all() {
        assert_eq!(at("faults[0].start_s"), ("faults[0].start_s".into(), Some("[[faults]]".into())));
        assert_eq!(at("reference.yaw_rad"), ("reference.yaw_rad".into(), Some("reference".into())));
        assert_eq!(at("duration_s"), ("duration_s".into(), None));
        assert_eq!(at("controllers.surface.phi.beta"), ("controllers.surface.all.beta".into(), Some("beta".into())));
    }

    #[test]
    fn session_paths_resolve_inside_edits_and_fall_back_to_all() {
        const SESSION: &str = "[scenario.controllers.surface.all]\nbeta = 3\n\n[[edit]]\nstep = 1\n\n\
                               [[edit]]\nstep = 2\ngains = { pid = { all = { kp = -1 } } }\n";
        let Ok(doc) = DeTable::parse(SESSION) else { panic!("parse") };
        let at = |path: &str| {
            let (field, span) = locate(doc.get_ref(), path);
            (field, span.map(|s| SESSION[s].to_string()))
        };
        let beta = at("scenario.controllers.surface.phi.beta");
        assert_eq!(beta, ("scenario.controllers.surface.all.beta".into(), Some("beta".into())));
        assert_eq!(at("edit[1].gains.pid.z.kp"), ("edit[1].gains.pid.all.kp".into(), Some("kp".into())));
        assert_eq!(at("edit[1].step").1.as_deref(), Some("step"));
        // A key missing from an [[edit]] table is reported at that table.
        let offset = SESSION.rfind("[[edit]]").unwrap_or(usize::MAX);
        assert_eq!(path_at(doc.get_ref(), offset).as_deref(), Some("edit[1]"));
    }

    #[test]
    fn offsets_map_back_to_paths() {
        let Ok(doc) = DeTable::parse(DOC) else { panic!("parse") };
        let offset = |needle: &str| DOC.find(needle).unwrap_or(usize::MAX);
        assert_eq!(path_at(doc.get_ref(), offset("3\nstart_s")).as_deref(), Some("faults[1].rotor"));
        assert_eq!(path_at(doc.get_ref(), offset("beta")).as_deref(), Some("controllers.surface.all.beta"));
        assert_eq!(path_at(doc.get_ref(), offset("1]")).as_deref(), Some("reference.position_m"));
        assert_eq!(path_at(doc.get_ref(), DOC.len() + 5), None);
    }
}
