//! The run directory's CSV logs (`episodes.csv`, `metrics.csv`) read back by column name, for
//! the commands that summarise runs (report, benches).

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};

/// A CSV file: its header and its rows.
pub struct Table {
    path: PathBuf,
    /// Column names.
    pub header: Vec<String>,
    /// Rows with as many fields as the header (a torn last line of a live run is skipped).
    pub rows: Vec<Vec<String>>,
}

impl Table {
    /// Reads `path`.
    pub fn read(path: &Path) -> Result<Self> {
        let text =
            std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
        let mut lines = text.lines();
        let header: Vec<String> = lines
            .next()
            .with_context(|| format!("{}: empty", path.display()))?
            .split(',')
            .map(String::from)
            .collect();
        let mut rows = Vec::new();
        for (n, line) in lines.enumerate() {
            let fields: Vec<String> = line.split(',').map(String::from).collect();
            if fields.len() != header.len() {
                tracing::warn!(file = %path.display(), line = n + 2, "skipping a line with the wrong number of fields");
                continue;
            }
            rows.push(fields);
        }
        Ok(Table {
            path: path.to_path_buf(),
            header,
            rows,
        })
    }

    /// The index of column `name`.
    pub fn column(&self, name: &str) -> Result<usize> {
        self.header
            .iter()
            .position(|h| h == name)
            .with_context(|| format!("{}: no column {name:?}", self.path.display()))
    }

    /// Field `column` of `row` as a number (NaN when empty or not a number).
    pub fn num(row: &[String], column: usize) -> f64 {
        row.get(column)
            .and_then(|v| v.parse().ok())
            .unwrap_or(f64::NAN)
    }
}
