//! Helpers shared by the integration tests.

use std::path::{Path, PathBuf};

use safelife::levels::{data_from_level, NamedLevel};

/// The folder of golden traces recorded from the real SafeLife.
pub fn traces_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/traces")
}

/// The starting levels of the given episode traces, named by file.
pub fn trace_levels(files: &[&str]) -> Vec<NamedLevel> {
    files
        .iter()
        .map(|f| {
            let trace = safelife::trace::read_trace(&traces_dir().join(f)).unwrap();
            let (level, _) = safelife::trace::episode_start(&trace).unwrap();
            NamedLevel {
                name: f.to_string(),
                data: data_from_level(&level, None),
                level,
            }
        })
        .collect()
}
