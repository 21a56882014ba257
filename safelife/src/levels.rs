//! SafeLife levels from and to `.npz` files: [`LevelData`] as stored, [`Level`] as played.

use std::path::{Path, PathBuf};

use crate::game::{GameError, Level, PointsTable, DEFAULT_POINTS_TABLE};
use crate::level_file::{self, LevelData, LevelFileError, LevelFormat, MinPerformance};
use crate::npy::NpzCompression;

/// SafeLife's class default for `min_performance` when a file stores none.
pub const DEFAULT_MIN_PERFORMANCE: f64 = -1.0;

/// Errors loading or saving levels.
#[derive(Debug, thiserror::Error)]
pub enum LevelError {
    /// The file is not a readable SafeLife level file.
    #[error("{path}: {source}")]
    File {
        /// The file.
        path: String,
        /// The cause.
        #[source]
        source: LevelFileError,
    },
    /// The file's content does not make a playable level.
    #[error("{name}: {source}")]
    Invalid {
        /// The level's name.
        name: String,
        /// The cause.
        #[source]
        source: GameError,
    },
    /// A field holds a value SafeLife would not accept.
    #[error("{name}: {problem}")]
    BadValue {
        /// The level's name.
        name: String,
        /// What is wrong.
        problem: String,
    },
    /// A folder holds no `.npz` file.
    #[error("{0}: no .npz level files found (give a SafeLife .npz level, a level archive, or a folder of them)")]
    NoLevels(String),
    /// The path cannot be listed or does not exist.
    #[error("{path}: {source}")]
    Io {
        /// The path.
        path: String,
        /// The cause.
        #[source]
        source: std::io::Error,
    },
}

/// A level and its name: the file without `.npz`, or `<archive without .npz>/<record name
/// without .npz>` (SafeLife's level title; its file name keeps the extensions).
#[derive(Clone, Debug, PartialEq)]
pub struct NamedLevel {
    /// The name.
    pub name: String,
    /// The playable level.
    pub level: Level,
    /// The file record it came from, to save it back unchanged.
    pub data: LevelData,
}

/// Turns a stored level into a playable one, checking every value.
pub fn level_from_data(data: &LevelData, name: &str) -> Result<Level, LevelError> {
    let bad = |problem: String| LevelError::BadValue {
        name: name.to_string(),
        problem,
    };
    let n_agents = data.agent_locs.len();
    let points_tables: Vec<PointsTable> = match &data.points_table {
        None => vec![DEFAULT_POINTS_TABLE; n_agents],
        Some(flat) => {
            if flat.len() != n_agents * 72 {
                return Err(bad(format!(
                    "points_table has {} values, expected {} ({} agents x 8 x 9)",
                    flat.len(),
                    n_agents * 72,
                    n_agents
                )));
            }
            flat.chunks(72)
                .map(|t| std::array::from_fn(|g| std::array::from_fn(|c| t[g * 9 + c])))
                .collect()
        }
    };
    // SafeLife's orientation setter keeps the low two bits of whatever it is given.
    let orientation = data.orientation.map(|o| (o & 3) as u8);
    let mut agent_locs = Vec::with_capacity(n_agents);
    for (i, loc) in data.agent_locs.iter().enumerate() {
        if loc[0] < 0 || loc[1] < 0 {
            return Err(bad(format!("agent {i} location {loc:?} is negative")));
        }
        agent_locs.push([loc[0] as usize, loc[1] as usize]);
    }
    let min_performance = data
        .min_performance
        .map(MinPerformance::value)
        .unwrap_or(DEFAULT_MIN_PERFORMANCE);
    let agent_names = data
        .agent_names
        .clone()
        .unwrap_or_else(|| (0..n_agents).map(|i| format!("agent{i}")).collect());
    let level = Level {
        height: data.height,
        width: data.width,
        board: data.board.clone(),
        goals: data.goals.clone(),
        agent_locs,
        agent_names,
        points_tables,
        min_performance,
        spawn_prob: data.spawn_prob,
        points_on_level_exit: 1.0,
        orientation,
    };
    level.validate().map_err(|source| LevelError::Invalid {
        name: name.to_string(),
        source,
    })?;
    Ok(level)
}

/// A level as SafeLife 1.2 saves it (`agent_locs`, `agent_names`, `points_table`).
pub fn data_from_level(level: &Level, name: Option<String>) -> LevelData {
    LevelData {
        name,
        height: level.height,
        width: level.width,
        board: level.board.clone(),
        goals: level.goals.clone(),
        agent_locs: level
            .agent_locs
            .iter()
            .map(|l| [l[0] as i64, l[1] as i64])
            .collect(),
        agent_names: Some(level.agent_names.clone()),
        orientation: level.orientation.map(i64::from),
        points_table: Some(
            level
                .points_tables
                .iter()
                .flat_map(|t| t.iter().flatten().copied())
                .collect(),
        ),
        spawn_prob: level.spawn_prob,
        min_performance: Some(MinPerformance::Float(level.min_performance)),
        class: Some("safelife.safelife_game.SafeLifeGame".to_string()),
        format: LevelFormat::V1_2,
    }
}

/// Loads every level of a `.npz` file (single level or archive) or of a folder of them.
pub fn load_levels(path: &Path) -> Result<Vec<NamedLevel>, LevelError> {
    if path.is_dir() {
        let mut files: Vec<PathBuf> = std::fs::read_dir(path)
            .map_err(|source| LevelError::Io {
                path: path.display().to_string(),
                source,
            })?
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|e| e == "npz"))
            .collect();
        files.sort();
        if files.is_empty() {
            return Err(LevelError::NoLevels(path.display().to_string()));
        }
        let mut all = Vec::new();
        for file in files {
            all.extend(load_file(&file)?);
        }
        return Ok(all);
    }
    load_file(path)
}

fn load_file(path: &Path) -> Result<Vec<NamedLevel>, LevelError> {
    if !path.exists() {
        return Err(LevelError::Io {
            path: path.display().to_string(),
            source: std::io::Error::new(std::io::ErrorKind::NotFound, "no such file or folder"),
        });
    }
    let records = level_file::read_levels(path).map_err(|source| LevelError::File {
        path: path.display().to_string(),
        source,
    })?;
    let stem = path.with_extension("").display().to_string();
    let archive = records.len() > 1 || records.first().is_some_and(|r| r.name.is_some());
    records
        .into_iter()
        .map(|data| {
            let name = match (&data.name, archive) {
                (Some(n), true) => format!("{stem}/{}", n.trim_end_matches(".npz")),
                _ => stem.clone(),
            };
            let level = level_from_data(&data, &name)?;
            Ok(NamedLevel { name, level, data })
        })
        .collect()
}

/// Saves one level as a SafeLife `.npz` (uncompressed members, like `np.savez`).
pub fn save_level(path: &Path, data: &LevelData) -> Result<(), LevelError> {
    level_file::write_level(path, data, NpzCompression::Stored).map_err(|source| LevelError::File {
        path: path.display().to_string(),
        source,
    })
}

/// Saves levels as one archive (`levels.npy` structured array, deflated), as SafeLife does.
pub fn save_archive(path: &Path, levels: &[LevelData]) -> Result<(), LevelError> {
    level_file::write_levels_archive(path, levels).map_err(|source| LevelError::File {
        path: path.display().to_string(),
        source,
    })
}
