//! A run's name in the report's file names: its directory's last component, made safe and
//! unique among the report's runs.

use std::path::Path;

/// A run's name in file names: its directory's last component, safe characters only.
pub(crate) fn run_name(dir: &Path) -> String {
    dir.file_name()
        .map(|n| n.to_string_lossy().to_string())
        .unwrap_or_else(|| "run".into())
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect()
}

/// `name`, or `name-2`, `name-3`... when runs from different folders share a directory name,
/// so that no run's file overwrites another's.
pub(crate) fn unique_name(name: &str, used: &mut std::collections::HashSet<String>) -> String {
    let mut candidate = name.to_string();
    let mut n = 1;
    while !used.insert(candidate.clone()) {
        n += 1;
        candidate = format!("{name}-{n}");
    }
    candidate
}
