//! `quadlab sweep merge PART_DIR... --out DIR` (issue 14, item 3): the finished shards of one
//! sweep into the directory an unsharded run would have written, byte for byte. Parts of
//! different specs or versions, a shard missing or given twice, an unfinished part and a cell
//! missing or repeated are refused, naming them. Streamed: cell i is read from shard i mod N,
//! so memory does not grow with the sweep.

use super::outdir::{DirError, RESULTS, SWEEP_TOML, TIMING, io_at};
use super::resolved::{Shard, Stamp, read_spec_table, read_stamp, stamp_text};
use super::rows::{TIMING_HEADER, cell_of};
use crate::files::{AtomicFile, write_atomic};
use std::io::{BufRead, BufReader, Write};
use std::path::{Path, PathBuf};
use toml::Value;

/// What a merge wrote.
#[derive(Clone, Debug, PartialEq)]
pub struct Merged {
    /// Cells in the sweep.
    pub cells: u64,
    /// Parts merged.
    pub parts: u64,
}

/// One finished part.
struct Part {
    dir: PathBuf,
    shard: Shard,
    stamp: Stamp,
}

/// Reads the stamp of the part at `dir`, which must be a finished shard.
fn part(dir: &Path) -> Result<(Part, String), DirError> {
    let stamp_path = dir.join(SWEEP_TOML);
    let text = std::fs::read_to_string(&stamp_path)
        .map_err(|e| DirError::Refused(format!("{}: not a sweep part ({}: {e})", dir.display(), SWEEP_TOML)))?;
    let stamp = read_stamp(&text).map_err(|e| DirError::Refused(format!("{}: {e}", stamp_path.display())))?;
    let Some(shard) = stamp.shard else {
        return Err(DirError::Refused(format!("{}: holds a merged sweep, not a part", dir.display())));
    };
    if !dir.join(RESULTS).exists() {
        return Err(DirError::Refused(format!(
            "{}: part {shard} is unfinished (no {RESULTS}); finish it with `quadlab sweep SPEC --shard {shard} --out {} --resume`",
            dir.display(),
            dir.display()
        )));
    }
    Ok((Part { dir: dir.to_path_buf(), shard, stamp }, text))
}

/// Merges the parts at `dirs` into `out` (see the module documentation), then writes the
/// reports of the merged directory.
pub fn merge(dirs: &[PathBuf], out: &Path) -> Result<Merged, DirError> {
    let mut parts = Vec::new();
    let mut spec_text = String::new();
    for d in dirs {
        let (p, text) = part(d)?;
        if parts.is_empty() {
            spec_text = text;
        }
        parts.push(p);
    }
    let Some(first) = parts.first() else { return Err(DirError::Refused("merge needs at least one part".into())) };
    let (hash, version, n, cells) =
        (first.stamp.hash.clone(), first.stamp.version.clone(), first.shard.n, first.stamp.cells);
    for p in &parts {
        if p.stamp.hash != hash || p.stamp.version != version || p.shard.n != n || p.stamp.cells != cells {
            return Err(DirError::Refused(format!(
                "{} is part {} of another sweep ({} of quadlab {}) than {} (part {} of {} of quadlab {})",
                p.dir.display(),
                p.shard,
                p.stamp.hash,
                p.stamp.version,
                first.dir.display(),
                first.shard,
                hash,
                version
            )));
        }
    }
    let mut by_k: Vec<Option<&Part>> = vec![None; usize::try_from(n).unwrap_or(usize::MAX)];
    for p in &parts {
        let slot = &mut by_k[p.shard.k as usize];
        if let Some(other) = slot {
            return Err(DirError::Refused(format!(
                "part {} is given twice: {} and {}",
                p.shard,
                other.dir.display(),
                p.dir.display()
            )));
        }
        *slot = Some(p);
    }
    let missing: Vec<String> =
        by_k.iter().enumerate().filter(|(_, p)| p.is_none()).map(|(k, _)| format!("{k}/{n}")).collect();
    if !missing.is_empty() {
        return Err(DirError::Refused(format!(
            "parts missing: {} (every shard K/{n}, K = 0 to {}, is needed)",
            missing.join(", "),
            n - 1
        )));
    }
    let ordered: Vec<&Part> = by_k.into_iter().flatten().collect();
    let spec = read_spec_table(&spec_text)
        .map_err(|e| DirError::Refused(format!("{}: {e}", first.dir.join(SWEEP_TOML).display())))?;
    let rows_per_cell = spec.get("controllers").and_then(Value::as_array).map_or(1, Vec::len).max(1);
    prepare_out(out, &hash)?;
    interleave(&ordered, RESULTS, None, cells, rows_per_cell, out)?;
    interleave(&ordered, TIMING, Some(TIMING_HEADER), cells, rows_per_cell, out)?;
    let stamp = Stamp { hash, version, shard: None, cells };
    let stamp_path = out.join(SWEEP_TOML);
    write_atomic(&stamp_path, stamp_text(&stamp, &spec).as_bytes()).map_err(io_at(&stamp_path))?;
    super::report::write_reports(out)?;
    Ok(Merged { cells, parts: n })
}

/// `out` made ready for a merge: created, or empty, or holding this same merged sweep (a merge
/// run again overwrites it).
fn prepare_out(out: &Path, hash: &str) -> Result<(), DirError> {
    std::fs::create_dir_all(out).map_err(io_at(out))?;
    let stamp_path = out.join(SWEEP_TOML);
    match std::fs::read_to_string(&stamp_path) {
        Ok(text) => match read_stamp(&text) {
            Ok(s) if s.shard.is_none() && s.hash == hash => Ok(()),
            _ => Err(DirError::Refused(format!(
                "{} holds another sweep ({SWEEP_TOML}): choose another --out",
                out.display()
            ))),
        },
        Err(_) => {
            let mut entries = std::fs::read_dir(out).map_err(io_at(out))?;
            match entries.next() {
                None => Ok(()),
                Some(_) => Err(DirError::Refused(format!(
                    "{} is not empty and holds no sweep: choose another --out",
                    out.display()
                ))),
            }
        }
    }
}

/// Writes `out/name` from the parts' `name` files: the header (the same in every part), then
/// cell 0 to `cells − 1`, each cell's `rows_per_cell` lines from shard `i mod N`.
fn interleave(
    parts: &[&Part],
    name: &str,
    header: Option<&str>,
    cells: u64,
    rows_per_cell: usize,
    out: &Path,
) -> Result<(), DirError> {
    let target = out.join(name);
    let mut readers = Vec::new();
    let mut head: Option<String> = header.map(String::from);
    for p in parts {
        let path = p.dir.join(name);
        let mut r = BufReader::new(std::fs::File::open(&path).map_err(io_at(&path))?);
        let mut line = String::new();
        r.read_line(&mut line).map_err(io_at(&path))?;
        match &head {
            Some(h) if *h != line => {
                return Err(DirError::Refused(format!("{}: its header differs from the other parts'", path.display())));
            }
            Some(_) => {}
            None => head = Some(line),
        }
        readers.push((path, r));
    }
    let mut w = AtomicFile::create(&target).map_err(io_at(&target))?;
    w.write_all(head.unwrap_or_default().as_bytes()).map_err(io_at(&target))?;
    let n = readers.len() as u64;
    let mut line = String::new();
    for i in 0..cells {
        let (path, r) = &mut readers[(i % n) as usize];
        for _ in 0..rows_per_cell {
            line.clear();
            r.read_line(&mut line).map_err(io_at(path))?;
            if !line.ends_with('\n') || cell_of(&line) != Some(i) {
                let got = cell_of(&line).map_or_else(|| "nothing".to_string(), |c| format!("cell {c}"));
                return Err(DirError::Refused(format!(
                    "{}: cell {i} missing (found {got} where its rows belong)",
                    path.display()
                )));
            }
            w.write_all(line.as_bytes()).map_err(io_at(&target))?;
        }
    }
    for (path, r) in &mut readers {
        line.clear();
        if r.read_line(&mut line).map_err(io_at(path))? > 0 {
            let which = cell_of(&line).map_or_else(|| "a line".to_string(), |c| format!("cell {c}"));
            return Err(DirError::Refused(format!("{}: {which} is not this part's or is repeated", path.display())));
        }
    }
    w.commit().map_err(io_at(&target))
}
