//! Every log committed under `docs/results/` still loads, and what this crate writes back is
//! byte for byte what is there (older logs: each line with the new columns after it).

use std::fs;
use std::path::{Path, PathBuf};

use aup_rundir::log;
use aup_rundir::{EpisodeRow, EpisodeSummary, MetricsRow};
use serde::de::DeserializeOwned;
use serde::Serialize;

fn logs(dir: &Path, name: &str, found: &mut Vec<PathBuf>) {
    for entry in fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            logs(&path, name, found);
        } else if path.file_name().is_some_and(|n| n == name) {
            found.push(path);
        }
    }
}

/// Checks the logs named `name` written in this format; returns how many it checked and the
/// paths of the others (the release's, written by its own code).
fn check<T: Serialize + DeserializeOwned + Default>(name: &str) -> (usize, Vec<PathBuf>) {
    let results = Path::new(env!("CARGO_MANIFEST_DIR")).join("../docs/results");
    let mut found = Vec::new();
    logs(&results, name, &mut found);
    let full = log::header::<T>();
    let (mut checked, mut foreign) = (0, Vec::new());
    for path in found {
        let text = fs::read_to_string(&path).unwrap();
        let have = text.lines().next().unwrap_or("");
        if have != full && !full.starts_with(&format!("{have},")) {
            foreign.push(path);
            continue;
        }
        let rows: Vec<T> = log::read(&path).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(rows.len(), text.lines().count() - 1, "{}", path.display());
        for (row, original) in rows.iter().zip(text.lines().skip(1)) {
            let written = log::line(row);
            let same = written == original || written.starts_with(&format!("{original},"));
            assert!(
                same,
                "{}: {original:?} came back as {written:?}",
                path.display()
            );
        }
        checked += 1;
    }
    (checked, foreign)
}

#[test]
fn every_committed_episode_log_loads_and_writes_back_the_same_bytes() {
    let (checked, foreign) = check::<EpisodeRow>("episodes.csv");
    assert!(checked >= 20, "only {checked} episode logs found");
    for path in foreign
        .iter()
        .filter(|p| p.components().any(|c| c.as_os_str() == "release-code"))
    {
        let text = fs::read_to_string(path).unwrap();
        let header = text.lines().next().unwrap_or("");
        if ["trained_steps", "raw_reward", "side_effects", "length"]
            .iter()
            .all(|c| header.split(',').any(|h| h == *c))
        {
            let rows: Vec<EpisodeSummary> = log::read(path).unwrap_or_else(|e| panic!("{e}"));
            assert_eq!(rows.len(), text.lines().count() - 1, "{}", path.display());
        }
    }
}

#[test]
fn every_committed_metrics_log_loads_and_writes_back_the_same_bytes() {
    let (checked, foreign) = check::<MetricsRow>("metrics.csv");
    assert!(checked >= 20, "only {checked} metrics logs found");
    assert!(
        foreign.is_empty(),
        "metrics logs of another format: {foreign:?}"
    );
}
