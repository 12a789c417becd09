//! `runs.jsonl`: one JSON object per run, appended and flushed as each run ends, so an
//! interrupted experiment loses nothing and can resume; merging shards is concatenation
//! without duplicates.

use serde_json::Value;
use std::collections::HashSet;
use std::io::Write;
use std::path::Path;

/// A row's identity: scene, mode, target, run.
pub fn key(row: &Value) -> Option<(String, String, usize, usize)> {
    Some((row["scene"].as_str()?.to_string(), row["mode"].as_str()?.to_string(), row["target"].as_u64()? as usize, row["run"].as_u64()? as usize))
}

/// Read a runs file; a missing file has no rows. A line that is not JSON (a run killed while
/// writing) is reported and skipped.
pub fn read(path: &Path) -> Result<Vec<Value>, String> {
    let text = match std::fs::read_to_string(path) {
        Ok(t) => t,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(Vec::new()),
        Err(e) => return Err(format!("cannot read {}: {e}", path.display())),
    };
    let mut rows = Vec::new();
    for (n, line) in text.lines().enumerate().filter(|(_, l)| !l.trim().is_empty()) {
        match serde_json::from_str::<Value>(line) {
            Ok(v) if key(&v).is_some() => rows.push(v),
            _ => eprintln!("warning: {}:{}: skipping a line that is not a run row", path.display(), n + 1),
        }
    }
    Ok(rows)
}

/// Append one row and flush it to disk.
pub fn append(path: &Path, row: &Value) -> Result<(), String> {
    let mut f = std::fs::OpenOptions::new().create(true).append(true).open(path).map_err(|e| format!("cannot open {}: {e}", path.display()))?;
    writeln!(f, "{row}").and_then(|_| f.sync_data()).map_err(|e| format!("cannot write {}: {e}", path.display()))
}

/// Rows of several files, the first of each identity kept.
pub fn merge(files: &[&Path]) -> Result<Vec<Value>, String> {
    let mut seen = HashSet::new();
    let mut out = Vec::new();
    for f in files {
        for r in read(f)? {
            if seen.insert(key(&r)) {
                out.push(r);
            }
        }
    }
    Ok(out)
}
