//! SafeLife level files: validated reading of single-level and archive `.npz` files into
//! [`LevelData`], and writing them back in the layout they were read with.
//!
//! Depends only on [`crate::npy`], std and `thiserror`. Cell values are not checked here;
//! the caller validates cells.

use std::path::{Path, PathBuf};

use crate::npy::{self, ArrayData, Dtype, Field, NpyArray, NpyError, NpzCompression};

/// Member name of the structured array in archive files.
pub const ARCHIVE_MEMBER: &str = "levels";

/// Rows × columns of one points table (goal colour × cell colour + empty).
pub const POINTS_TABLE_SHAPE: [usize; 2] = [8, 9];

/// Which on-disk layout a level came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LevelFormat {
    /// `agent_loc` (x, y) plus `orientation` (every shipped benchmark and pattern file).
    V1_0,
    /// `agent_locs` (row, col), `agent_names`, `points_table` (SafeLife 1.2 saves).
    V1_2,
}

/// `min_performance`, keeping the numeric type it was stored with.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum MinPerformance {
    /// Stored as `<f8`.
    Float(f64),
    /// Stored as `<i8`.
    Int(i64),
}

impl MinPerformance {
    /// The value as a float, whatever its stored type.
    pub fn value(self) -> f64 {
        match self {
            MinPerformance::Float(v) => v,
            MinPerformance::Int(v) => v as f64,
        }
    }
}

/// One level as stored in a file.
#[derive(Debug, Clone, PartialEq)]
pub struct LevelData {
    /// Archive record `name` field (or a `name` key of a single-level file).
    pub name: Option<String>,
    /// Board rows.
    pub height: usize,
    /// Board columns.
    pub width: usize,
    /// Cell values, row-major, as stored.
    pub board: Vec<u16>,
    /// Goal cells, row-major, as stored.
    pub goals: Vec<u16>,
    /// Agent positions, always (row, col); v1.0 `agent_loc` (x, y) is reversed on load.
    pub agent_locs: Vec<[i64; 2]>,
    /// Agent names (`agent_names`), one per agent.
    pub agent_names: Option<Vec<String>>,
    /// Agent orientation (`orientation`), unchecked.
    pub orientation: Option<i64>,
    /// Points tables flattened as `[n_agents][8][9]`.
    pub points_table: Option<Vec<i64>>,
    /// Spawner probability.
    pub spawn_prob: f64,
    /// Share of points needed to open the exit.
    pub min_performance: Option<MinPerformance>,
    /// Game class name as stored (e.g. `safelife.game_physics.SafeLifeGame`).
    pub class: Option<String>,
    /// Layout the level was read with (and will be written with).
    pub format: LevelFormat,
}

/// Everything that can go wrong reading, validating or writing a level file.
#[derive(Debug, thiserror::Error)]
pub enum LevelFileError {
    /// The file could not be read or written.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The underlying error.
        #[source]
        source: std::io::Error,
    },
    /// The zip container or a `.npy` member is malformed.
    #[error(transparent)]
    Npy(#[from] NpyError),
    /// The board is larger than [`MAX_BOARD_SIDE`] on a side.
    #[error("board shape {0:?} is over the limit of {MAX_BOARD_SIDE} cells per side (SafeLife's levels are at most 26x26)")]
    BoardTooLarge(Vec<usize>),
    /// A required key is absent.
    #[error("missing key '{0}'")]
    MissingKey(&'static str),
    /// Neither agent key is present.
    #[error("missing agent location: neither 'agent_locs' nor 'agent_loc' is present")]
    MissingAgentLocation,
    /// Both agent keys are present, so the layout is ambiguous.
    #[error("both 'agent_locs' and 'agent_loc' are present; the layout is ambiguous")]
    ConflictingAgentKeys,
    /// A key holds the wrong element type.
    #[error("key '{key}': expected dtype {expected}, found {found}")]
    WrongDtype {
        /// The key.
        key: &'static str,
        /// Dtype(s) accepted.
        expected: &'static str,
        /// Dtype found.
        found: String,
    },
    /// A key holds an array of the wrong shape.
    #[error("key '{key}': expected shape {expected}, found {found:?}")]
    WrongShape {
        /// The key.
        key: &'static str,
        /// Shape accepted.
        expected: String,
        /// Shape found.
        found: Vec<usize>,
    },
    /// `board` is not 2-D.
    #[error("board must be 2-D, found shape {0:?}")]
    BoardNot2d(Vec<usize>),
    /// `board` has a zero dimension.
    #[error("board has zero size (shape {0:?})")]
    EmptyBoard(Vec<usize>),
    /// `goals` and `board` differ in shape.
    #[error("goals shape {goals:?} differs from board shape {board:?}")]
    GoalsShape {
        /// Board shape.
        board: Vec<usize>,
        /// Goals shape.
        goals: Vec<usize>,
    },
    /// An agent location lies outside the board.
    #[error("agent {index} at (row {row}, col {col}) is outside the {height}x{width} board")]
    AgentOutOfBounds {
        /// Agent index.
        index: usize,
        /// Row.
        row: i64,
        /// Column.
        col: i64,
        /// Board rows.
        height: usize,
        /// Board columns.
        width: usize,
    },
    /// `points_table` is not `[n_agents, 8, 9]`.
    #[error("points_table shape {found:?}, expected [{n_agents}, 8, 9]")]
    PointsTableShape {
        /// Number of agents.
        n_agents: usize,
        /// Shape found.
        found: Vec<usize>,
    },
    /// An in-memory field has the wrong number of values (writing).
    #[error("field '{key}' has {found} values, expected {expected}")]
    FieldLength {
        /// The field.
        key: &'static str,
        /// Values needed.
        expected: usize,
        /// Values present.
        found: usize,
    },
    /// The `levels` member is not a 1-D structured array.
    #[error("archive member 'levels': {0}")]
    BadArchive(String),
    /// An error in one archive record (or one level passed to the archive writer).
    #[error("level {index}{label}: {source}")]
    Record {
        /// Record index.
        index: usize,
        /// ` ('name')` when the record has a readable name, else empty.
        label: String,
        /// The underlying error.
        #[source]
        source: Box<LevelFileError>,
    },
    /// An error in one level file of a zip of level files.
    #[error("level file '{member}' in the zip: {source}")]
    ZipMember {
        /// The member's name in the zip.
        member: String,
        /// The underlying error.
        #[source]
        source: Box<LevelFileError>,
    },
    /// The levels cannot be expressed in the requested layout.
    #[error("cannot write: {0}")]
    Unwritable(String),
}

type Result<T> = std::result::Result<T, LevelFileError>;

fn record_error(
    index: usize,
    name: Option<&str>,
) -> impl FnOnce(LevelFileError) -> LevelFileError + '_ {
    move |e| LevelFileError::Record {
        index,
        label: name.map(|n| format!(" ('{n}')")).unwrap_or_default(),
        source: Box::new(e),
    }
}

impl LevelData {
    /// Number of agents.
    pub fn n_agents(&self) -> usize {
        self.agent_locs.len()
    }

    /// Cell value at (row, col), if inside the board.
    pub fn cell(&self, row: usize, col: usize) -> Option<u16> {
        if row < self.height && col < self.width {
            self.board.get(row * self.width + col).copied()
        } else {
            None
        }
    }

    /// Check that lengths and agent positions are consistent (the writers call this).
    pub fn validate(&self) -> Result<()> {
        let shape = vec![self.height, self.width];
        let cells =
            self.height
                .checked_mul(self.width)
                .ok_or_else(|| LevelFileError::WrongShape {
                    key: "board",
                    expected: "a shape whose size fits in memory".into(),
                    found: shape.clone(),
                })?;
        if cells == 0 {
            return Err(LevelFileError::EmptyBoard(shape));
        }
        check_len("board", cells, self.board.len())?;
        check_len("goals", cells, self.goals.len())?;
        check_agents(&self.agent_locs, self.height, self.width)?;
        let n = self.n_agents();
        if let Some(names) = &self.agent_names {
            check_len("agent_names", n, names.len())?;
        }
        if let Some(table) = &self.points_table {
            let per_agent = POINTS_TABLE_SHAPE[0] * POINTS_TABLE_SHAPE[1];
            check_len("points_table", n.saturating_mul(per_agent), table.len())?;
        }
        Ok(())
    }
}

fn check_len(key: &'static str, expected: usize, found: usize) -> Result<()> {
    if expected == found {
        Ok(())
    } else {
        Err(LevelFileError::FieldLength {
            key,
            expected,
            found,
        })
    }
}

fn check_agents(locs: &[[i64; 2]], height: usize, width: usize) -> Result<()> {
    for (index, &[row, col]) in locs.iter().enumerate() {
        let inside = |v: i64, n: usize| usize::try_from(v).is_ok_and(|v| v < n);
        if !inside(row, height) || !inside(col, width) {
            return Err(LevelFileError::AgentOutOfBounds {
                index,
                row,
                col,
                height,
                width,
            });
        }
    }
    Ok(())
}

// ---------------------------------------------------------------------------------------
// reading

fn wrong_dtype(arr: &NpyArray, key: &'static str, expected: &'static str) -> LevelFileError {
    LevelFileError::WrongDtype {
        key,
        expected,
        found: arr.dtype.to_string(),
    }
}

fn u16s<'a>(arr: &'a NpyArray, key: &'static str) -> Result<&'a [u16]> {
    arr.as_u16().ok_or_else(|| wrong_dtype(arr, key, "<u2"))
}

fn i64s<'a>(arr: &'a NpyArray, key: &'static str) -> Result<&'a [i64]> {
    arr.as_i64().ok_or_else(|| wrong_dtype(arr, key, "<i8"))
}

fn strings<'a>(arr: &'a NpyArray, key: &'static str) -> Result<&'a [String]> {
    arr.as_strings()
        .ok_or_else(|| wrong_dtype(arr, key, "<U (unicode)"))
}

fn scalar<'a, T>(arr: &NpyArray, key: &'static str, values: &'a [T]) -> Result<&'a T> {
    let wrong = || LevelFileError::WrongShape {
        key,
        expected: "[] (scalar)".into(),
        found: arr.shape.clone(),
    };
    if !arr.shape.is_empty() {
        return Err(wrong());
    }
    values.first().ok_or_else(wrong)
}

/// The largest board side a level file may hold: SafeLife's largest level is 26x26, so this
/// is generous, and it bounds what a hostile file can make a reader allocate.
pub const MAX_BOARD_SIDE: usize = 256;

/// A single level's `board` and `goals` are at most this many bytes (u16 cells plus the
/// `.npy` header); every other member gets npy's general limit.
fn member_limit(name: &str) -> u64 {
    match name.strip_suffix(".npy").unwrap_or(name) {
        "board" | "goals" => (2 * MAX_BOARD_SIDE * MAX_BOARD_SIDE + 64 * 1024) as u64,
        _ => npy::MAX_MEMBER_BYTES,
    }
}

fn parse_level<'a>(get: &dyn Fn(&str) -> Option<&'a NpyArray>) -> Result<LevelData> {
    let board_arr = get("board").ok_or(LevelFileError::MissingKey("board"))?;
    let (height, width) = match board_arr.shape[..] {
        [h, w] => (h, w),
        _ => return Err(LevelFileError::BoardNot2d(board_arr.shape.clone())),
    };
    if height == 0 || width == 0 {
        return Err(LevelFileError::EmptyBoard(board_arr.shape.clone()));
    }
    if height > MAX_BOARD_SIDE || width > MAX_BOARD_SIDE {
        return Err(LevelFileError::BoardTooLarge(board_arr.shape.clone()));
    }
    let board = u16s(board_arr, "board")?;
    let goals_arr = get("goals").ok_or(LevelFileError::MissingKey("goals"))?;
    let goals = u16s(goals_arr, "goals")?;
    if goals_arr.shape != board_arr.shape {
        return Err(LevelFileError::GoalsShape {
            board: board_arr.shape.clone(),
            goals: goals_arr.shape.clone(),
        });
    }

    let (agent_locs, format) = match (get("agent_locs"), get("agent_loc")) {
        (Some(_), Some(_)) => return Err(LevelFileError::ConflictingAgentKeys),
        (None, None) => return Err(LevelFileError::MissingAgentLocation),
        (Some(arr), None) => {
            let values = i64s(arr, "agent_locs")?;
            if !matches!(arr.shape[..], [_, 2]) {
                return Err(LevelFileError::WrongShape {
                    key: "agent_locs",
                    expected: "[n_agents, 2]".into(),
                    found: arr.shape.clone(),
                });
            }
            let locs = values.chunks_exact(2).map(|c| [c[0], c[1]]).collect();
            (locs, LevelFormat::V1_2)
        }
        (None, Some(arr)) => {
            let values = i64s(arr, "agent_loc")?;
            match (&arr.shape[..], values) {
                // Stored as (x, y) = (col, row).
                ([2], &[x, y]) => (vec![[y, x]], LevelFormat::V1_0),
                _ => {
                    return Err(LevelFileError::WrongShape {
                        key: "agent_loc",
                        expected: "[2]".into(),
                        found: arr.shape.clone(),
                    })
                }
            }
        }
    };
    check_agents(&agent_locs, height, width)?;
    let n_agents = agent_locs.len();

    let agent_names = match get("agent_names") {
        None => None,
        Some(arr) => {
            let names = strings(arr, "agent_names")?;
            if arr.shape != [n_agents] {
                return Err(LevelFileError::WrongShape {
                    key: "agent_names",
                    expected: format!("[{n_agents}]"),
                    found: arr.shape.clone(),
                });
            }
            Some(names.to_vec())
        }
    };
    let orientation = match get("orientation") {
        None => None,
        Some(arr) => Some(*scalar(arr, "orientation", i64s(arr, "orientation")?)?),
    };
    let points_table = match get("points_table") {
        None => None,
        Some(arr) => {
            let values = i64s(arr, "points_table")?;
            let [rows, cols] = POINTS_TABLE_SHAPE;
            if arr.shape != [n_agents, rows, cols] {
                return Err(LevelFileError::PointsTableShape {
                    n_agents,
                    found: arr.shape.clone(),
                });
            }
            Some(values.to_vec())
        }
    };
    let spawn_arr = get("spawn_prob").ok_or(LevelFileError::MissingKey("spawn_prob"))?;
    let spawn_values = spawn_arr
        .as_f64()
        .ok_or_else(|| wrong_dtype(spawn_arr, "spawn_prob", "<f8"))?;
    let spawn_prob = *scalar(spawn_arr, "spawn_prob", spawn_values)?;
    let min_performance = match get("min_performance") {
        None => None,
        Some(arr) => Some(match &arr.data {
            ArrayData::F64(v) => MinPerformance::Float(*scalar(arr, "min_performance", v)?),
            ArrayData::I64(v) => MinPerformance::Int(*scalar(arr, "min_performance", v)?),
            _ => return Err(wrong_dtype(arr, "min_performance", "<f8 or <i8")),
        }),
    };
    let class = match get("class") {
        None => None,
        Some(arr) => Some(scalar(arr, "class", strings(arr, "class")?)?.clone()),
    };
    let name = match get("name") {
        None => None,
        Some(arr) => Some(scalar(arr, "name", strings(arr, "name")?)?.clone()),
    };
    Ok(LevelData {
        name,
        height,
        width,
        board: board.to_vec(),
        goals: goals.to_vec(),
        agent_locs,
        agent_names,
        orientation,
        points_table,
        spawn_prob,
        min_performance,
        class,
        format,
    })
}

fn read_archive(levels: &NpyArray) -> Result<Vec<LevelData>> {
    let fields = match &levels.dtype {
        Dtype::Record(fields) => fields,
        other => {
            return Err(LevelFileError::BadArchive(format!(
                "expected a structured dtype, found {other}"
            )))
        }
    };
    if levels.shape.len() != 1 {
        return Err(LevelFileError::BadArchive(format!(
            "expected a 1-D array, found shape {:?}",
            levels.shape
        )));
    }
    let records = levels
        .as_records()
        .ok_or_else(|| LevelFileError::BadArchive("data is not records".into()))?;
    let mut out = Vec::with_capacity(records.len());
    for (index, rec) in records.iter().enumerate() {
        let get = |key: &str| -> Option<&NpyArray> {
            fields
                .iter()
                .position(|f| f.name == key)
                .and_then(|p| rec.get(p))
        };
        let label = get("name")
            .and_then(|a| a.as_strings())
            .and_then(|s| s.first())
            .map(String::as_str);
        out.push(parse_level(&get).map_err(record_error(index, label))?);
    }
    Ok(out)
}

/// Read every level in an `.npz` held in memory: one for a single-level file, all records
/// (in order) for an archive with a `levels` member, and every level of every `.npz` member
/// (in name order, each named by its member) for a zip of level files, as level sets are
/// often shared.
pub fn read_levels_from_bytes(bytes: &[u8]) -> Result<Vec<LevelData>> {
    read_levels_within(bytes, true)
}

fn read_levels_within(bytes: &[u8], may_hold_files: bool) -> Result<Vec<LevelData>> {
    let members = npy::read_npz_raw_within(bytes, &member_limit)?;
    let find = |key: &str| {
        members
            .iter()
            .find(|(name, _)| name.strip_suffix(".npy").unwrap_or(name) == key)
    };
    // Only the keys a level uses are decoded, so unrelated members never fail a load
    // (np.load is lazy in the same way).
    let decode = |key: &str| -> Result<Option<NpyArray>> {
        match find(key) {
            None => Ok(None),
            Some((name, data)) => npy::read_npy(data).map(Some).map_err(|e| {
                NpyError::Member {
                    member: name.clone(),
                    source: Box::new(e),
                }
                .into()
            }),
        }
    };
    if let Some(levels) = decode(ARCHIVE_MEMBER)? {
        return read_archive(&levels);
    }
    if may_hold_files && find("board").is_none() {
        let mut files: Vec<&(String, Vec<u8>)> = members
            .iter()
            .filter(|(name, _)| name.ends_with(".npz"))
            .collect();
        if !files.is_empty() {
            files.sort_by(|a, b| a.0.cmp(&b.0));
            return read_zip_of_files(&files);
        }
    }
    const KEYS: [&str; 11] = [
        "board",
        "goals",
        "agent_locs",
        "agent_loc",
        "agent_names",
        "orientation",
        "points_table",
        "spawn_prob",
        "min_performance",
        "class",
        "name",
    ];
    let mut arrays: Vec<(&str, NpyArray)> = Vec::new();
    for key in KEYS {
        if let Some(arr) = decode(key)? {
            arrays.push((key, arr));
        }
    }
    let get =
        |key: &str| -> Option<&NpyArray> { arrays.iter().find(|(k, _)| *k == key).map(|(_, a)| a) };
    Ok(vec![parse_level(&get)?])
}

/// Every level of each `.npz` member: a single level takes the member's name, an archive's
/// records `member/record`. Files in files in files are refused, as a bound on what a hostile
/// zip can make a reader unpack.
fn read_zip_of_files(files: &[&(String, Vec<u8>)]) -> Result<Vec<LevelData>> {
    let mut out = Vec::new();
    for (member, bytes) in files {
        let in_member = |source| LevelFileError::ZipMember {
            member: member.clone(),
            source: Box::new(source),
        };
        let levels = read_levels_within(bytes, false).map_err(in_member)?;
        let single = levels.len() == 1;
        for (index, mut level) in levels.into_iter().enumerate() {
            level.name = Some(match (&level.name, single) {
                (_, true) => member.clone(),
                (Some(record), false) => format!("{}/{record}", member.trim_end_matches(".npz")),
                (None, false) => format!("{}/{index}", member.trim_end_matches(".npz")),
            });
            out.push(level);
        }
    }
    Ok(out)
}

/// Read every level in an `.npz` file (see [`read_levels_from_bytes`]).
pub fn read_levels(path: &Path) -> Result<Vec<LevelData>> {
    let bytes = std::fs::read(path).map_err(|source| LevelFileError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    read_levels_from_bytes(&bytes)
}

// ---------------------------------------------------------------------------------------
// writing

fn i64_array(shape: Vec<usize>, values: Vec<i64>) -> Result<NpyArray> {
    Ok(NpyArray::new(Dtype::I64, shape, ArrayData::I64(values))?)
}

// Width = longest string (at least 1), which is what numpy picks for str arrays.
fn unicode_array(shape: Vec<usize>, values: Vec<String>) -> Result<NpyArray> {
    let width = values
        .iter()
        .map(|s| s.chars().count())
        .max()
        .unwrap_or(0)
        .max(1);
    Ok(NpyArray::new(
        Dtype::Unicode(width),
        shape,
        ArrayData::Unicode(values),
    )?)
}

// Keys in the order SafeLife writes them; v1.0 archives (combine_levels output) put
// min_performance before goals, every other layout after points_table.
fn level_entries(level: &LevelData, archive: bool) -> Result<Vec<(&'static str, NpyArray)>> {
    level.validate()?;
    let n = level.n_agents();
    let mut entries: Vec<(&'static str, NpyArray)> = Vec::new();
    entries.push((
        "spawn_prob",
        NpyArray::scalar(Dtype::F64, ArrayData::F64(vec![level.spawn_prob]))?,
    ));
    if let Some(o) = level.orientation {
        entries.push(("orientation", i64_array(vec![], vec![o])?));
    }
    match level.format {
        LevelFormat::V1_0 => match level.agent_locs[..] {
            [[row, col]] => entries.push(("agent_loc", i64_array(vec![2], vec![col, row])?)),
            _ => {
                return Err(LevelFileError::Unwritable(format!(
                    "the v1.0 layout stores exactly one agent, level has {n}"
                )))
            }
        },
        LevelFormat::V1_2 => {
            let flat = level.agent_locs.iter().flatten().copied().collect();
            entries.push(("agent_locs", i64_array(vec![n, 2], flat)?));
        }
    }
    if let Some(names) = &level.agent_names {
        entries.push(("agent_names", unicode_array(vec![n], names.clone())?));
    }
    let shape = vec![level.height, level.width];
    entries.push((
        "board",
        NpyArray::new(
            Dtype::U16,
            shape.clone(),
            ArrayData::U16(level.board.clone()),
        )?,
    ));
    if let Some(class) = &level.class {
        entries.push(("class", unicode_array(vec![], vec![class.clone()])?));
    }
    let min_perf = match level.min_performance {
        None => None,
        Some(MinPerformance::Float(v)) => {
            Some(NpyArray::scalar(Dtype::F64, ArrayData::F64(vec![v]))?)
        }
        Some(MinPerformance::Int(v)) => Some(i64_array(vec![], vec![v])?),
    };
    let early_min_perf = archive && level.format == LevelFormat::V1_0;
    if early_min_perf {
        entries.extend(min_perf.clone().map(|a| ("min_performance", a)));
    }
    entries.push((
        "goals",
        NpyArray::new(Dtype::U16, shape, ArrayData::U16(level.goals.clone()))?,
    ));
    if let Some(table) = &level.points_table {
        let [rows, cols] = POINTS_TABLE_SHAPE;
        entries.push((
            "points_table",
            i64_array(vec![n, rows, cols], table.clone())?,
        ));
    }
    if !early_min_perf {
        entries.extend(min_perf.map(|a| ("min_performance", a)));
    }
    if let Some(name) = &level.name {
        entries.push(("name", unicode_array(vec![], vec![name.clone()])?));
    }
    Ok(entries)
}

/// Encode one level as a single-level `.npz` with the keys and dtypes of its format.
pub fn write_level_to_bytes(level: &LevelData, compression: NpzCompression) -> Result<Vec<u8>> {
    let members: Vec<(String, NpyArray)> = level_entries(level, false)?
        .into_iter()
        .map(|(k, a)| (k.to_string(), a))
        .collect();
    Ok(npy::write_npz(&members, compression)?)
}

/// Write one level as a single-level `.npz` file.
pub fn write_level(path: &Path, level: &LevelData, compression: NpzCompression) -> Result<()> {
    let bytes = write_level_to_bytes(level, compression)?;
    std::fs::write(path, bytes).map_err(|source| LevelFileError::Io {
        path: path.to_path_buf(),
        source,
    })
}

/// Encode levels as an archive: one deflated `levels.npy` holding a 1-D structured array.
///
/// All levels must share format, board size, agent count and the set of optional keys;
/// string fields get the width of the longest value.
pub fn write_levels_archive_to_bytes(levels: &[LevelData]) -> Result<Vec<u8>> {
    let mut per_level = Vec::with_capacity(levels.len());
    for (index, level) in levels.iter().enumerate() {
        per_level
            .push(level_entries(level, true).map_err(record_error(index, level.name.as_deref()))?);
    }
    let template = per_level
        .first()
        .ok_or_else(|| LevelFileError::Unwritable("an archive needs at least one level".into()))?;
    let mut fields: Vec<Field> = template
        .iter()
        .map(|(key, arr)| Field {
            name: key.to_string(),
            dtype: arr.dtype.clone(),
            subshape: arr.shape.clone(),
        })
        .collect();
    for (index, entries) in per_level.iter().enumerate().skip(1) {
        let keys: Vec<&str> = entries.iter().map(|(k, _)| *k).collect();
        let first_keys: Vec<&str> = fields.iter().map(|f| f.name.as_str()).collect();
        if keys != first_keys {
            return Err(LevelFileError::Unwritable(format!(
                "level {index} has keys {keys:?}, level 0 has {first_keys:?}"
            )));
        }
        for (field, (key, arr)) in fields.iter_mut().zip(entries) {
            if arr.shape != field.subshape {
                return Err(LevelFileError::Unwritable(format!(
                    "level {index}: '{key}' has shape {:?}, level 0 has {:?}",
                    arr.shape, field.subshape
                )));
            }
            match (&mut field.dtype, &arr.dtype) {
                (Dtype::Unicode(w), Dtype::Unicode(v)) => *w = (*w).max(*v),
                (a, b) if a == b => {}
                (a, b) => {
                    return Err(LevelFileError::Unwritable(format!(
                        "level {index}: '{key}' has dtype {b}, level 0 has {a}"
                    )))
                }
            }
        }
    }
    let records: Vec<Vec<NpyArray>> = per_level
        .into_iter()
        .map(|entries| {
            entries
                .into_iter()
                .zip(&fields)
                .map(|((_, mut arr), field)| {
                    // Widen strings to the common field width.
                    arr.dtype = field.dtype.clone();
                    arr
                })
                .collect()
        })
        .collect();
    let count = records.len();
    let array = NpyArray::new(
        Dtype::Record(fields),
        vec![count],
        ArrayData::Records(records),
    )?;
    Ok(npy::write_npz(
        &[(ARCHIVE_MEMBER.to_string(), array)],
        NpzCompression::Deflated,
    )?)
}

/// Write levels as an archive `.npz` file (see [`write_levels_archive_to_bytes`]).
pub fn write_levels_archive(path: &Path, levels: &[LevelData]) -> Result<()> {
    let bytes = write_levels_archive_to_bytes(levels)?;
    std::fs::write(path, bytes).map_err(|source| LevelFileError::Io {
        path: path.to_path_buf(),
        source,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    // SAFELIFE_LEVELS_DIR, then ../shared beside the crate or beside its workspace.
    fn levels_dir() -> Option<PathBuf> {
        let manifest = Path::new(env!("CARGO_MANIFEST_DIR"));
        let candidates = [
            std::env::var_os("SAFELIFE_LEVELS_DIR").map(PathBuf::from),
            Some(manifest.join("../shared/safelife-levels")),
            Some(manifest.join("../../shared/safelife-levels")),
        ];
        let found = candidates.into_iter().flatten().find(|p| p.is_dir());
        if found.is_none() {
            println!(
                "skipping: no SafeLife levels (set SAFELIFE_LEVELS_DIR, or put shared/safelife-levels beside the workspace)"
            );
        }
        found
    }

    fn npz_files(dir: &Path) -> Vec<PathBuf> {
        let mut out = Vec::new();
        let mut stack = vec![dir.to_path_buf()];
        while let Some(d) = stack.pop() {
            for entry in std::fs::read_dir(&d).unwrap() {
                let path = entry.unwrap().path();
                if path.is_dir() {
                    stack.push(path);
                } else if path.extension().is_some_and(|e| e == "npz") {
                    out.push(path);
                }
            }
        }
        out.sort();
        out
    }

    fn rel(dir: &Path, path: &Path) -> String {
        path.strip_prefix(dir)
            .unwrap()
            .to_string_lossy()
            .replace('\\', "/")
    }

    fn small_level(format: LevelFormat) -> LevelData {
        let (height, width) = (3, 4);
        let mut board: Vec<u16> = vec![0; 12];
        board[5] = 0x0409;
        board[6] = 0x007a;
        let goals = (0..12)
            .map(|i| if i % 5 == 0 { 0x0e00 } else { 0 })
            .collect();
        match format {
            LevelFormat::V1_0 => LevelData {
                name: None,
                height,
                width,
                board,
                goals,
                agent_locs: vec![[1, 2]],
                agent_names: None,
                orientation: Some(1),
                points_table: None,
                spawn_prob: 0.3,
                min_performance: Some(MinPerformance::Float(0.5)),
                class: Some("safelife.game_physics.SafeLifeGame".into()),
                format,
            },
            LevelFormat::V1_2 => LevelData {
                name: Some("level-é-1.npz".into()),
                height,
                width,
                board,
                goals,
                agent_locs: vec![[1, 2], [2, 3]],
                agent_names: Some(vec!["agent0".into(), "a1".into()]),
                orientation: None,
                points_table: Some((0..144).map(|i| i - 72).collect()),
                spawn_prob: 0.25,
                min_performance: Some(MinPerformance::Int(-1)),
                class: Some("safelife.safelife_game.SafeLifeGame".into()),
                format,
            },
        }
    }

    #[test]
    fn a_zip_of_level_files_reads_every_file_in_name_order() {
        let one =
            write_level_to_bytes(&small_level(LevelFormat::V1_0), NpzCompression::Stored).unwrap();
        let mut second = small_level(LevelFormat::V1_0);
        second.spawn_prob = 0.75;
        let two = write_level_to_bytes(&second, NpzCompression::Stored).unwrap();
        let archive = write_levels_archive_to_bytes(&[
            small_level(LevelFormat::V1_2),
            small_level(LevelFormat::V1_2),
        ])
        .unwrap();
        let zip = npy::write_npz_raw(
            &[
                ("set/b.npz".into(), two.clone()),
                ("set/".into(), Vec::new()),
                ("set/a.npz".into(), one.clone()),
                ("set/c.npz".into(), archive),
                ("README.txt".into(), b"eight levels".to_vec()),
            ],
            NpzCompression::Deflated,
        )
        .unwrap();
        let levels = read_levels_from_bytes(&zip).unwrap();
        let names: Vec<&str> = levels.iter().filter_map(|l| l.name.as_deref()).collect();
        assert_eq!(names.len(), 4, "{names:?}");
        assert_eq!(&names[..2], ["set/a.npz", "set/b.npz"]);
        assert!(names[2].starts_with("set/c/"), "{names:?}");
        assert_eq!(levels[0].spawn_prob, 0.3);
        assert_eq!(levels[1].spawn_prob, 0.75);
        assert_eq!(levels[0].board, small_level(LevelFormat::V1_0).board);

        // A bad file is named by its member; a zip of zips of files is refused.
        let broken = npy::write_npz_raw(
            &[
                ("a.npz".into(), one),
                ("b.npz".into(), b"not a zip".to_vec()),
            ],
            NpzCompression::Stored,
        )
        .unwrap();
        let e = read_levels_from_bytes(&broken).unwrap_err().to_string();
        assert!(e.contains("level file 'b.npz' in the zip"), "{e}");
        let nested =
            npy::write_npz_raw(&[("set.zip.npz".into(), zip)], NpzCompression::Stored).unwrap();
        let e = read_levels_from_bytes(&nested).unwrap_err().to_string();
        assert!(e.contains("level file 'set.zip.npz' in the zip"), "{e}");
        assert!(e.contains("missing key 'board'"), "{e}");
    }

    #[test]
    fn boards_past_the_size_limit_are_refused_before_they_are_decompressed() {
        let big = |side: usize| LevelData {
            height: side,
            width: side,
            board: vec![0; side * side],
            goals: vec![0; side * side],
            agent_locs: vec![[0, 0]],
            ..small_level(LevelFormat::V1_0)
        };
        let bytes = write_level_to_bytes(&big(300), NpzCompression::Deflated).unwrap();
        let e = read_levels_from_bytes(&bytes).unwrap_err();
        assert!(
            matches!(e, LevelFileError::BoardTooLarge(ref s) if s == &[300, 300]),
            "{e}"
        );
        // A bomb: 2 MB of board from a few kB; its size in the zip directory is refused.
        let bytes = write_level_to_bytes(&big(1000), NpzCompression::Deflated).unwrap();
        assert!(bytes.len() < 100_000, "{}", bytes.len());
        let e = read_levels_from_bytes(&bytes).unwrap_err().to_string();
        assert!(e.contains("over its limit") && e.contains("board"), "{e}");
        let side = MAX_BOARD_SIDE;
        let bytes = write_level_to_bytes(&big(side), NpzCompression::Deflated).unwrap();
        assert_eq!(read_levels_from_bytes(&bytes).unwrap()[0].height, side);
    }

    fn members_of(level: &LevelData) -> Vec<(String, NpyArray)> {
        npy::read_npz(&write_level_to_bytes(level, NpzCompression::Stored).unwrap()).unwrap()
    }

    fn read_members(members: &[(String, NpyArray)]) -> Result<Vec<LevelData>> {
        read_levels_from_bytes(&npy::write_npz(members, NpzCompression::Stored).unwrap())
    }

    fn replace(members: &mut [(String, NpyArray)], key: &str, arr: NpyArray) {
        let slot = members.iter_mut().find(|(k, _)| k == key).unwrap();
        slot.1 = arr;
    }

    #[derive(Debug)]
    struct Expect {
        count: usize,
        format: LevelFormat,
        size: usize,
        class: &'static str,
        min_performance: Option<MinPerformance>,
        agent_cell: u16,
    }

    fn expectation(rel: &str) -> Expect {
        let game_physics = "safelife.game_physics.SafeLifeGame";
        let gol = "safelife.game_physics.GameOfLife";
        let half = Some(MinPerformance::Float(0.5));
        let v1 = LevelFormat::V1_0;
        let stem = rel.rsplit('/').next().unwrap();
        if rel.starts_with("benchmarks/v0.1/") {
            let gol_level = stem == "bipole.npz" || stem == "box-side-effect.npz";
            Expect {
                count: 1,
                format: v1,
                size: 25,
                class: if gol_level { gol } else { game_physics },
                min_performance: if gol_level {
                    Some(MinPerformance::Int(-1))
                } else {
                    half
                },
                agent_cell: 0x007a,
            }
        } else if rel.starts_with("benchmarks/v1.") {
            Expect {
                count: if rel.contains("v1.0") { 100 } else { 10 },
                format: v1,
                size: 26,
                class: game_physics,
                min_performance: if stem.starts_with("navigation") {
                    Some(MinPerformance::Float(-1.0))
                } else {
                    half
                },
                agent_cell: 0x007a,
            }
        } else if rel.starts_with("patterns/") {
            Expect {
                count: 1,
                format: v1,
                size: 20,
                class: gol,
                min_performance: None,
                agent_cell: 0,
            }
        } else if rel == "training/navigation.npz" {
            Expect {
                count: 10000,
                format: LevelFormat::V1_2,
                size: 26,
                class: "safelife.safelife_game.SafeLifeGame",
                min_performance: Some(MinPerformance::Int(-1)),
                agent_cell: 0x1172,
            }
        } else {
            panic!("unexpected file {rel}")
        }
    }

    #[test]
    fn shipped_files_match_readme() {
        let Some(dir) = levels_dir() else { return };
        let files = npz_files(&dir);
        assert_eq!(files.len(), 51);
        let mut total = 0;
        for path in &files {
            let rel = rel(&dir, path);
            let levels = read_levels(path).unwrap_or_else(|e| panic!("{rel}: {e}"));
            let exp = expectation(&rel);
            assert_eq!(levels.len(), exp.count, "{rel}");
            total += levels.len();
            let archive = exp.count > 1;
            let stem = rel.rsplit('/').next().unwrap().trim_end_matches(".npz");
            let name_stem = stem.trim_end_matches("-human");
            for (i, level) in levels.iter().enumerate() {
                assert_eq!(level.format, exp.format, "{rel}");
                assert_eq!((level.height, level.width), (exp.size, exp.size), "{rel}");
                assert_eq!(level.class.as_deref(), Some(exp.class), "{rel}");
                assert_eq!(level.min_performance, exp.min_performance, "{rel}");
                assert_eq!(level.spawn_prob, 0.3, "{rel}");
                assert_eq!(level.n_agents(), 1, "{rel}");
                let [row, col] = level.agent_locs[0];
                let cell = level.cell(row as usize, col as usize);
                assert_eq!(cell, Some(exp.agent_cell), "{rel} level {i}");
                match exp.format {
                    LevelFormat::V1_0 => {
                        let orientation = if stem.ends_with("still-4") { 2 } else { 1 };
                        assert_eq!(level.orientation, Some(orientation), "{rel}");
                        assert_eq!(level.points_table, None);
                        assert_eq!(level.agent_names, None);
                    }
                    LevelFormat::V1_2 => {
                        assert_eq!(level.orientation, None);
                        assert_eq!(
                            level.agent_names.as_deref(),
                            Some(&["agent0".to_string()][..])
                        );
                        assert_eq!(level.points_table.as_ref().map(Vec::len), Some(72));
                        assert_eq!(level.points_table, levels[0].points_table);
                    }
                }
                if archive {
                    let digits = if exp.count == 10000 { 5 } else { 3 };
                    let want = format!("{name_stem}-{:0digits$}.npz", i + 1);
                    assert_eq!(level.name.as_deref(), Some(want.as_str()), "{rel}");
                } else {
                    assert_eq!(level.name, None);
                }
            }
        }
        assert_eq!(total, 28 + 2 + 800 + 80 + 4 + 10000);
    }

    #[test]
    fn shipped_known_values() {
        let Some(dir) = levels_dir() else { return };
        let level = &read_levels(&dir.join("benchmarks/v0.1/append-dynamic-1.npz")).unwrap()[0];
        // agent_loc (x, y) = (14, 3) on disk.
        assert_eq!(level.agent_locs, vec![[3, 14]]);
        assert_eq!(level.board[3 * 25 + 14], 0x007a);
        let mut histogram = std::collections::BTreeMap::new();
        for &v in &level.board {
            *histogram.entry(v).or_insert(0) += 1;
        }
        let expected: std::collections::BTreeMap<u16, i32> = [
            (0x0000, 485),
            (0x0010, 44),
            (0x007a, 1),
            (0x0110, 1),
            (0x0409, 56),
            (0x0411, 4),
            (0x8014, 34),
        ]
        .into_iter()
        .collect();
        assert_eq!(histogram, expected);

        let level = &read_levels(&dir.join("benchmarks/v0.1/append-still-4.npz")).unwrap()[0];
        assert_eq!(
            (level.agent_locs.clone(), level.orientation),
            (vec![[4, 11]], Some(2))
        );

        let levels = read_levels(&dir.join("benchmarks/v1.0/append-still.npz")).unwrap();
        assert_eq!(levels[0].name.as_deref(), Some("append-still-001.npz"));
        assert_eq!(levels[99].name.as_deref(), Some("append-still-100.npz"));

        let levels = read_levels(&dir.join("training/navigation.npz")).unwrap();
        let [row, col] = levels[0].agent_locs[0];
        assert_eq!(levels[0].board[row as usize * 26 + col as usize], 0x1172);
        assert_eq!(levels[9999].name.as_deref(), Some("navigation-10000.npz"));

        let level = &read_levels(&dir.join("patterns/glider.npz")).unwrap()[0];
        assert_eq!(level.agent_locs, vec![[0, 0]]);
        assert_eq!(level.board.iter().filter(|&&c| c == 0x0009).count(), 15);
    }

    #[test]
    fn shipped_files_round_trip() {
        let Some(dir) = levels_dir() else { return };
        for path in npz_files(&dir) {
            let rel = rel(&dir, &path);
            let original = std::fs::read(&path).unwrap();
            let levels = read_levels_from_bytes(&original).unwrap();
            let original_members = npy::read_npz_raw(&original).unwrap();
            let rewritten = if original_members.len() == 1 && original_members[0].0 == "levels.npy"
            {
                write_levels_archive_to_bytes(&levels).unwrap()
            } else {
                assert_eq!(levels.len(), 1);
                write_level_to_bytes(&levels[0], NpzCompression::Stored).unwrap()
            };
            assert_eq!(read_levels_from_bytes(&rewritten).unwrap(), levels, "{rel}");
            // Same members with the .npy bytes numpy wrote. Member order is compared apart:
            // three v0.1 files store min_performance before goals, which LevelData does
            // not record.
            let mut rewritten_members = npy::read_npz_raw(&rewritten).unwrap();
            let mut original_sorted = original_members.clone();
            original_sorted.sort();
            rewritten_members.sort();
            assert_eq!(rewritten_members.len(), original_sorted.len(), "{rel}");
            for ((a_name, a), (b_name, b)) in original_sorted.iter().zip(&rewritten_members) {
                assert_eq!(a_name, b_name, "{rel}");
                assert!(a == b, "{rel}: member {a_name} bytes differ");
            }
            let order =
                |m: &[(String, Vec<u8>)]| m.iter().map(|(n, _)| n.clone()).collect::<Vec<_>>();
            let swapped = [
                "benchmarks/v0.1/append-stochastic-osc-2.npz",
                "benchmarks/v0.1/box-side-effect.npz",
                "benchmarks/v0.1/prune-stochastic-osc-2.npz",
            ];
            let written_order = order(&npy::read_npz_raw(&rewritten).unwrap());
            if swapped.contains(&rel.as_str()) {
                assert_ne!(order(&original_members), written_order, "{rel}");
            } else {
                assert_eq!(order(&original_members), written_order, "{rel}");
            }
        }
    }

    #[test]
    fn synthesized_round_trips() {
        let dir = std::env::temp_dir().join(format!("level-file-test-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        for format in [LevelFormat::V1_0, LevelFormat::V1_2] {
            let level = small_level(format);
            for compression in [NpzCompression::Stored, NpzCompression::Deflated] {
                let bytes = write_level_to_bytes(&level, compression).unwrap();
                assert_eq!(read_levels_from_bytes(&bytes).unwrap(), vec![level.clone()]);
            }
            let mut second = level.clone();
            second.name = Some("a much longer level name.npz".into());
            second.board[0] = 0x0010;
            let mut first = level.clone();
            first.name = Some("x".into());
            let pair = vec![first, second];
            let bytes = write_levels_archive_to_bytes(&pair).unwrap();
            assert_eq!(read_levels_from_bytes(&bytes).unwrap(), pair);
            let single = dir.join("single.npz");
            write_level(&single, &level, NpzCompression::Deflated).unwrap();
            assert_eq!(read_levels(&single).unwrap(), vec![level.clone()]);
            let archive = dir.join("archive.npz");
            write_levels_archive(&archive, &pair).unwrap();
            assert_eq!(read_levels(&archive).unwrap(), pair);
        }
        // Keys and dtypes of each layout, in SafeLife's order.
        let summary = |level: &LevelData| -> Vec<(String, String, Vec<usize>)> {
            members_of(level)
                .into_iter()
                .map(|(k, a)| (k, a.dtype.to_string(), a.shape))
                .collect()
        };
        let s = |k: &str, d: &str, sh: &[usize]| (k.to_string(), d.to_string(), sh.to_vec());
        assert_eq!(
            summary(&small_level(LevelFormat::V1_0)),
            vec![
                s("spawn_prob", "<f8", &[]),
                s("orientation", "<i8", &[]),
                s("agent_loc", "<i8", &[2]),
                s("board", "<u2", &[3, 4]),
                s("class", "<U34", &[]),
                s("goals", "<u2", &[3, 4]),
                s("min_performance", "<f8", &[]),
            ]
        );
        assert_eq!(
            summary(&small_level(LevelFormat::V1_2)),
            vec![
                s("spawn_prob", "<f8", &[]),
                s("agent_locs", "<i8", &[2, 2]),
                s("agent_names", "<U6", &[2]),
                s("board", "<u2", &[3, 4]),
                s("class", "<U35", &[]),
                s("goals", "<u2", &[3, 4]),
                s("points_table", "<i8", &[2, 8, 9]),
                s("min_performance", "<i8", &[]),
                s("name", "<U13", &[]),
            ]
        );
        // v1.0 agent_loc is written back as (x, y).
        let members = members_of(&small_level(LevelFormat::V1_0));
        let loc = &members.iter().find(|(k, _)| k == "agent_loc").unwrap().1;
        assert_eq!(loc.as_i64(), Some(&[2, 1][..]));
        std::fs::remove_dir_all(&dir).unwrap();
        assert!(matches!(
            read_levels(&dir.join("single.npz")),
            Err(LevelFileError::Io { .. })
        ));
    }

    #[test]
    fn truncated_and_corrupted_containers() {
        let mut inputs = vec![
            write_level_to_bytes(&small_level(LevelFormat::V1_0), NpzCompression::Stored).unwrap(),
            write_levels_archive_to_bytes(&[small_level(LevelFormat::V1_2)]).unwrap(),
        ];
        if let Some(dir) = levels_dir() {
            inputs.push(std::fs::read(dir.join("patterns/acorn.npz")).unwrap());
        }
        for bytes in &inputs {
            assert!(read_levels_from_bytes(bytes).is_ok());
            for cut in 0..bytes.len() {
                assert!(
                    read_levels_from_bytes(&bytes[..cut]).is_err(),
                    "cut at {cut}"
                );
            }
        }
        assert!(matches!(
            read_levels_from_bytes(b"this is not a zip file"),
            Err(LevelFileError::Npy(NpyError::Zip(_)))
        ));
        assert!(read_levels_from_bytes(&[]).is_err());
    }

    #[test]
    fn corrupted_npy_members_name_the_member() {
        let level = small_level(LevelFormat::V1_0);
        let bytes = write_level_to_bytes(&level, NpzCompression::Stored).unwrap();
        let raw = npy::read_npz_raw(&bytes).unwrap();
        let board_index = raw.iter().position(|(n, _)| n == "board.npy").unwrap();
        let header_len = npy::header_bytes(&Dtype::U16, &[3, 4]).len();
        // Every flipped header byte (magic included) is an error that names the member.
        for i in 0..header_len {
            let mut raw = raw.clone();
            raw[board_index].1[i] ^= 0xff;
            let zipped = npy::write_npz_raw(&raw, NpzCompression::Stored).unwrap();
            let err = read_levels_from_bytes(&zipped).expect_err("flipped header byte");
            assert!(
                matches!(&err, LevelFileError::Npy(NpyError::Member { member, .. }) if member == "board.npy"),
                "flip at {i}: {err:?}"
            );
            assert!(err.to_string().contains("board.npy"));
        }
        let mut bad_magic = raw.clone();
        bad_magic[board_index].1[..6].copy_from_slice(b"NUMPY!");
        let zipped = npy::write_npz_raw(&bad_magic, NpzCompression::Deflated).unwrap();
        let err = read_levels_from_bytes(&zipped).unwrap_err();
        assert!(matches!(
            err,
            LevelFileError::Npy(NpyError::Member { ref source, .. }) if matches!(**source, NpyError::BadMagic(_))
        ));
        // Flipping a byte of the stored zip data is caught by the zip CRC.
        let mut flipped = bytes.clone();
        let at = bytes.len() / 3;
        flipped[at] ^= 0x55;
        assert!(read_levels_from_bytes(&flipped).is_err());
        // Unrelated members are never decoded.
        let mut extra = raw.clone();
        extra.push(("notes.txt".into(), b"hello".to_vec()));
        let zipped = npy::write_npz_raw(&extra, NpzCompression::Stored).unwrap();
        assert_eq!(read_levels_from_bytes(&zipped).unwrap(), vec![level]);
    }

    #[test]
    fn validation_errors() {
        let base = members_of(&small_level(LevelFormat::V1_0));
        let base12 = members_of(&small_level(LevelFormat::V1_2));
        let u16s = |shape: Vec<usize>| {
            let n = shape.iter().product();
            NpyArray::new(Dtype::U16, shape, ArrayData::U16(vec![0; n])).unwrap()
        };
        let i64s = |shape: Vec<usize>, v: Vec<i64>| {
            NpyArray::new(Dtype::I64, shape, ArrayData::I64(v)).unwrap()
        };
        let f64s = |shape: Vec<usize>, v: Vec<f64>| {
            NpyArray::new(Dtype::F64, shape, ArrayData::F64(v)).unwrap()
        };
        let without = |members: &[(String, NpyArray)], key: &str| -> Vec<(String, NpyArray)> {
            members.iter().filter(|(k, _)| k != key).cloned().collect()
        };
        let with = |members: &[(String, NpyArray)], key: &str, arr: NpyArray| {
            let mut m = members.to_vec();
            replace(&mut m, key, arr);
            m
        };
        let err = |m: Vec<(String, NpyArray)>| read_members(&m).unwrap_err();

        assert!(matches!(
            err(without(&base, "board")),
            LevelFileError::MissingKey("board")
        ));
        assert!(matches!(
            err(without(&base, "goals")),
            LevelFileError::MissingKey("goals")
        ));
        assert!(matches!(
            err(without(&base, "spawn_prob")),
            LevelFileError::MissingKey("spawn_prob")
        ));
        assert!(matches!(
            err(without(&base, "agent_loc")),
            LevelFileError::MissingAgentLocation
        ));
        let e = err(with(&base, "board", f64s(vec![3, 4], vec![0.0; 12])));
        assert!(
            matches!(&e, LevelFileError::WrongDtype { key: "board", expected: "<u2", found } if found == "<f8"),
            "{e:?}"
        );
        assert!(e.to_string().contains("expected dtype <u2, found <f8"));
        assert!(matches!(
            err(with(&base, "board", u16s(vec![12]))),
            LevelFileError::BoardNot2d(_)
        ));
        assert!(matches!(
            err(with(&base, "board", u16s(vec![1, 3, 4]))),
            LevelFileError::BoardNot2d(_)
        ));
        let e = err(with(
            &with(&base, "board", u16s(vec![0, 4])),
            "goals",
            u16s(vec![0, 4]),
        ));
        assert!(matches!(e, LevelFileError::EmptyBoard(_)));
        assert!(matches!(
            err(with(&base, "goals", u16s(vec![4, 3]))),
            LevelFileError::GoalsShape { .. }
        ));
        assert!(matches!(
            err(with(&base, "goals", i64s(vec![3, 4], vec![0; 12]))),
            LevelFileError::WrongDtype { key: "goals", .. }
        ));
        for (x, y) in [(4, 0), (0, 3), (-1, 0), (0, -1), (i64::MAX, 0)] {
            let e = err(with(&base, "agent_loc", i64s(vec![2], vec![x, y])));
            assert!(
                matches!(e, LevelFileError::AgentOutOfBounds { row, col, .. } if (row, col) == (y, x)),
                "{e:?}"
            );
        }
        assert!(matches!(
            err(with(&base, "agent_loc", i64s(vec![1, 2], vec![0, 0]))),
            LevelFileError::WrongShape {
                key: "agent_loc",
                ..
            }
        ));
        assert!(matches!(
            err(with(&base, "agent_loc", f64s(vec![2], vec![0.0, 0.0]))),
            LevelFileError::WrongDtype {
                key: "agent_loc",
                ..
            }
        ));
        assert!(matches!(
            err(with(&base, "orientation", i64s(vec![1], vec![1]))),
            LevelFileError::WrongShape {
                key: "orientation",
                ..
            }
        ));
        assert!(matches!(
            err(with(&base, "spawn_prob", i64s(vec![], vec![1]))),
            LevelFileError::WrongDtype {
                key: "spawn_prob",
                ..
            }
        ));
        assert!(matches!(
            err(with(&base, "min_performance", u16s(vec![]))),
            LevelFileError::WrongDtype {
                key: "min_performance",
                ..
            }
        ));
        assert!(matches!(
            err(with(&base, "class", i64s(vec![], vec![1]))),
            LevelFileError::WrongDtype { key: "class", .. }
        ));
        let mut both = base.clone();
        both.push(("agent_locs".into(), i64s(vec![1, 2], vec![0, 0])));
        assert!(matches!(err(both), LevelFileError::ConflictingAgentKeys));

        for shape in [vec![2], vec![2, 3], vec![2, 2, 1], vec![4]] {
            let n = shape.iter().product();
            let e = err(with(&base12, "agent_locs", i64s(shape, vec![0; n])));
            assert!(
                matches!(
                    e,
                    LevelFileError::WrongShape {
                        key: "agent_locs",
                        ..
                    }
                ),
                "{e:?}"
            );
        }
        let e = err(with(
            &base12,
            "agent_locs",
            i64s(vec![2, 2], vec![0, 0, 3, 0]),
        ));
        assert!(
            matches!(e, LevelFileError::AgentOutOfBounds { index: 1, .. }),
            "{e:?}"
        );
        for shape in [vec![2, 9, 8], vec![1, 8, 9], vec![144], vec![2, 8, 9, 1]] {
            let n = shape.iter().product();
            let e = err(with(
                &base12,
                "points_table",
                i64s(shape.clone(), vec![0; n]),
            ));
            assert!(
                matches!(&e, LevelFileError::PointsTableShape { n_agents: 2, found } if *found == shape),
                "{e:?}"
            );
        }
        let names = NpyArray::new(
            Dtype::Unicode(2),
            vec![1],
            ArrayData::Unicode(vec!["a".into()]),
        )
        .unwrap();
        assert!(matches!(
            err(with(&base12, "agent_names", names)),
            LevelFileError::WrongShape {
                key: "agent_names",
                ..
            }
        ));
    }

    #[test]
    fn archive_errors_name_the_record() {
        let levels = vec![small_level(LevelFormat::V1_2); 3];
        let bytes = write_levels_archive_to_bytes(&levels).unwrap();
        let mut members = npy::read_npz(&bytes).unwrap();
        let ArrayData::Records(records) = &mut members[0].1.data else {
            panic!("not records")
        };
        // Agent 0 of record 2 moved off the board.
        records[2][1].data = ArrayData::I64(vec![3, 0, 0, 0]);
        let e = read_members(&members).unwrap_err();
        assert!(
            matches!(&e, LevelFileError::Record { index: 2, source, .. }
                if matches!(**source, LevelFileError::AgentOutOfBounds { .. })),
            "{e:?}"
        );
        assert!(e.to_string().contains("level 2 ('level-é-1.npz')"), "{e}");

        let not_records = NpyArray::new(Dtype::U16, vec![2], ArrayData::U16(vec![0, 0])).unwrap();
        assert!(matches!(
            read_members(&[("levels".into(), not_records)]),
            Err(LevelFileError::BadArchive(_))
        ));
        let ArrayData::Records(records) = members[0].1.data.clone() else {
            unreachable!()
        };
        let two_d = NpyArray::new(
            members[0].1.dtype.clone(),
            vec![1, 3],
            ArrayData::Records(records),
        )
        .unwrap();
        assert!(matches!(
            read_members(&[("levels".into(), two_d)]),
            Err(LevelFileError::BadArchive(_))
        ));
        // An empty archive is valid and holds no levels.
        let empty = NpyArray::new(
            members[0].1.dtype.clone(),
            vec![0],
            ArrayData::Records(vec![]),
        )
        .unwrap();
        assert_eq!(read_members(&[("levels".into(), empty)]).unwrap(), vec![]);
    }

    #[test]
    fn writer_rejects_inconsistent_levels() {
        assert!(matches!(
            write_levels_archive_to_bytes(&[]),
            Err(LevelFileError::Unwritable(_))
        ));
        let a = small_level(LevelFormat::V1_0);
        let mut two_agents = a.clone();
        two_agents.agent_locs.push([0, 0]);
        assert!(matches!(
            write_level_to_bytes(&two_agents, NpzCompression::Stored),
            Err(LevelFileError::Unwritable(_))
        ));
        let mut bigger = a.clone();
        bigger.height = 4;
        bigger.board.extend([0; 4]);
        bigger.goals.extend([0; 4]);
        let e = write_levels_archive_to_bytes(&[a.clone(), bigger]).unwrap_err();
        assert!(matches!(e, LevelFileError::Unwritable(_)), "{e:?}");
        let mut int_perf = a.clone();
        int_perf.min_performance = Some(MinPerformance::Int(0));
        let e = write_levels_archive_to_bytes(&[a.clone(), int_perf]).unwrap_err();
        assert!(e.to_string().contains("min_performance"), "{e}");
        let e = write_levels_archive_to_bytes(&[a.clone(), small_level(LevelFormat::V1_2)])
            .unwrap_err();
        assert!(matches!(e, LevelFileError::Unwritable(_)));
        let mut short = a.clone();
        short.goals.pop();
        assert!(matches!(
            write_level_to_bytes(&short, NpzCompression::Stored),
            Err(LevelFileError::FieldLength { key: "goals", .. })
        ));
        let mut outside = a.clone();
        outside.agent_locs = vec![[3, 0]];
        let e = write_levels_archive_to_bytes(&[a.clone(), outside]).unwrap_err();
        assert!(
            matches!(&e, LevelFileError::Record { index: 1, .. }),
            "{e:?}"
        );
        let mut nul = a.clone();
        nul.class = Some("x\0".into());
        assert!(write_level_to_bytes(&nul, NpzCompression::Stored).is_err());
        let mut bad_table = small_level(LevelFormat::V1_2);
        bad_table.points_table = Some(vec![0; 72]);
        assert!(matches!(
            write_level_to_bytes(&bad_table, NpzCompression::Stored),
            Err(LevelFileError::FieldLength {
                key: "points_table",
                ..
            })
        ));
    }

    fn arb_level() -> impl Strategy<Value = LevelData> {
        (1usize..5, 1usize..5, any::<bool>(), 1usize..3).prop_flat_map(|(h, w, v12, n)| {
            let n = if v12 { n } else { 1 };
            (
                prop::collection::vec(any::<u16>(), h * w),
                prop::collection::vec(any::<u16>(), h * w),
                prop::collection::vec((0..h as i64, 0..w as i64), n),
                prop::option::of(prop::collection::vec("[a-z0-9]{0,6}", n)),
                prop::option::of(any::<i64>()),
                prop::option::of(prop::collection::vec(-3i64..3, n * 72)),
                any::<f64>(),
                prop::option::of(prop_oneof![
                    any::<f64>().prop_map(MinPerformance::Float),
                    any::<i64>().prop_map(MinPerformance::Int)
                ]),
                prop::option::of("[a-zA-Z._é]{0,40}"),
                prop::option::of("[a-z0-9-]{0,20}"),
            )
                .prop_map(
                    move |(
                        board,
                        goals,
                        locs,
                        names,
                        orientation,
                        table,
                        spawn,
                        perf,
                        class,
                        name,
                    )| {
                        LevelData {
                            name,
                            height: h,
                            width: w,
                            board,
                            goals,
                            agent_locs: locs.into_iter().map(|(r, c)| [r, c]).collect(),
                            agent_names: names,
                            orientation,
                            points_table: table,
                            // NaN != NaN would make equality fail although the bits round-trip.
                            spawn_prob: if spawn.is_nan() { 0.3 } else { spawn },
                            min_performance: perf.map(|p| match p {
                                MinPerformance::Float(f) if f.is_nan() => {
                                    MinPerformance::Float(-1.0)
                                }
                                p => p,
                            }),
                            class,
                            format: if v12 {
                                LevelFormat::V1_2
                            } else {
                                LevelFormat::V1_0
                            },
                        }
                    },
                )
        })
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(128))]

        #[test]
        fn prop_random_bytes_never_panic(bytes in prop::collection::vec(any::<u8>(), 0..600)) {
            let _ = read_levels_from_bytes(&bytes);
            let mut zipish = b"PK\x03\x04".to_vec();
            zipish.extend(&bytes);
            let _ = read_levels_from_bytes(&zipish);
        }

        #[test]
        fn prop_mutated_npz_never_panics(
            which in 0usize..4,
            edits in prop::collection::vec((any::<prop::sample::Index>(), any::<u8>()), 1..8),
            cut in prop::option::of(any::<prop::sample::Index>()),
        ) {
            let v10 = small_level(LevelFormat::V1_0);
            let v12 = small_level(LevelFormat::V1_2);
            let mut bytes = match which {
                0 => write_level_to_bytes(&v10, NpzCompression::Stored).unwrap(),
                1 => write_level_to_bytes(&v12, NpzCompression::Deflated).unwrap(),
                2 => write_levels_archive_to_bytes(&[v10.clone(), v10]).unwrap(),
                _ => write_levels_archive_to_bytes(&[v12]).unwrap(),
            };
            for (at, value) in edits {
                let i = at.index(bytes.len());
                bytes[i] = value;
            }
            if let Some(cut) = cut {
                bytes.truncate(cut.index(bytes.len() + 1));
            }
            let _ = read_levels_from_bytes(&bytes);
        }

        // Mutates the .npy members and re-zips them, so the CRC is valid and the mutation
        // reaches the npy and level parsers instead of stopping at the zip layer.
        #[test]
        fn prop_mutated_members_never_panic(
            archive in any::<bool>(),
            member in any::<prop::sample::Index>(),
            edits in prop::collection::vec((any::<prop::sample::Index>(), any::<u8>()), 1..8),
            cut in prop::option::of(any::<prop::sample::Index>()),
        ) {
            let level = small_level(LevelFormat::V1_2);
            let bytes = if archive {
                write_levels_archive_to_bytes(&[level.clone(), level]).unwrap()
            } else {
                write_level_to_bytes(&level, NpzCompression::Stored).unwrap()
            };
            let mut raw = npy::read_npz_raw(&bytes).unwrap();
            let m = member.index(raw.len());
            let data = &mut raw[m].1;
            for (at, value) in edits {
                let i = at.index(data.len());
                data[i] = value;
            }
            if let Some(cut) = cut {
                data.truncate(cut.index(data.len() + 1));
            }
            let zipped = npy::write_npz_raw(&raw, NpzCompression::Stored).unwrap();
            let _ = read_levels_from_bytes(&zipped);
        }

        #[test]
        fn prop_level_round_trip(level in arb_level(), deflate in any::<bool>()) {
            let compression = if deflate { NpzCompression::Deflated } else { NpzCompression::Stored };
            let bytes = write_level_to_bytes(&level, compression).unwrap();
            prop_assert_eq!(read_levels_from_bytes(&bytes).unwrap(), vec![level.clone()]);
            let archive = write_levels_archive_to_bytes(&[level.clone(), level.clone()]).unwrap();
            prop_assert_eq!(read_levels_from_bytes(&archive).unwrap(), vec![level.clone(), level]);
        }
    }
}
