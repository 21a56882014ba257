//! `safelife_rs.Level`: a level as SafeLife's `SafeLifeGame` holds it, with its physics seed;
//! loading and saving SafeLife's `.npz` files, and procedural generation.

use std::path::PathBuf;
use std::sync::Arc;

use numpy::{PyArray2, PyArray3, PyReadonlyArray2, PyUntypedArrayMethods};
use pyo3::exceptions::{PyOSError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyTuple;
use safelife::cell::AGENT;
use safelife::game::{Level, PointsTable, DEFAULT_POINTS_TABLE};
use safelife::levels::{self, LevelError};
use safelife::procgen::{self, Task};
use safelife::rng::SeedSequence;

use crate::core::SeededLevel;

/// A SafeLife level: board, goals, agents, points table, exit rule, spawn probability, and
/// optionally the seed of its game physics (SafeLife's `game.seed`).
#[pyclass(module = "safelife_rs", name = "Level")]
#[derive(Clone)]
pub struct PyLevel {
    /// The level and its seed.
    pub inner: SeededLevel,
}

/// Turns a level-file error into the Python exception a user expects.
pub fn level_error(e: LevelError) -> PyErr {
    match e {
        LevelError::Io { .. } => PyOSError::new_err(e.to_string()),
        other => PyValueError::new_err(other.to_string()),
    }
}

/// Reads a seed: an int, `(entropy, spawn_key)`, or anything with numpy `SeedSequence`'s
/// `entropy` and `spawn_key`.
pub fn seed_sequence(seed: &Bound<'_, PyAny>) -> PyResult<SeedSequence> {
    let bad = || {
        PyValueError::new_err(
            "a level seed is an int >= 0, a (entropy, spawn_key) pair, or a numpy SeedSequence",
        )
    };
    if let Ok(entropy) = seed.extract::<u128>() {
        return Ok(SeedSequence::new(entropy));
    }
    let (entropy, key) = if let Ok(tuple) = seed.cast::<PyTuple>() {
        if tuple.len() != 2 {
            return Err(bad());
        }
        (tuple.get_item(0)?, tuple.get_item(1)?)
    } else if seed.hasattr("entropy")? && seed.hasattr("spawn_key")? {
        (seed.getattr("entropy")?, seed.getattr("spawn_key")?)
    } else {
        return Err(bad());
    };
    let entropy: u128 = entropy.extract().map_err(|_| bad())?;
    let key: Vec<u32> = key.extract().map_err(|_| bad())?;
    Ok(SeedSequence::with_spawn_key(entropy, &key))
}

fn words_to_int(words: &[u32]) -> u128 {
    words
        .iter()
        .take(4)
        .enumerate()
        .fold(0u128, |acc, (i, &w)| acc | (u128::from(w) << (32 * i)))
}

fn cells_2d(
    py: Python<'_>,
    value: &Bound<'_, PyAny>,
    what: &str,
) -> PyResult<(Vec<u16>, usize, usize)> {
    let np = py.import("numpy")?;
    let array = np.call_method1("ascontiguousarray", (value, np.getattr("uint16")?))?;
    let array: PyReadonlyArray2<u16> = array.extract().map_err(|_| {
        PyValueError::new_err(format!(
            "{what} must be a 2-d array of cell values (uint16)"
        ))
    })?;
    let shape = array.shape();
    let (height, width) = (shape[0], shape[1]);
    Ok((array.as_slice()?.to_vec(), height, width))
}

impl PyLevel {
    /// Wraps a Rust level.
    pub fn from_level(level: Level, name: String, seed: Option<SeedSequence>) -> Self {
        PyLevel {
            inner: SeededLevel {
                level: Arc::new(level),
                name,
                seed,
            },
        }
    }
}

#[pymethods]
impl PyLevel {
    /// A level from arrays, as SafeLife's `SafeLifeGame.loaddata` takes them.
    #[new]
    #[pyo3(signature = (
        board, goals = None, *, agent_locs = None, points_table = None, min_performance = -1.0,
        spawn_prob = 0.3, orientation = None, agent_names = None, points_on_level_exit = 1.0,
        name = None, seed = None
    ))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        board: &Bound<'_, PyAny>,
        goals: Option<&Bound<'_, PyAny>>,
        agent_locs: Option<Vec<(usize, usize)>>,
        points_table: Option<&Bound<'_, PyAny>>,
        min_performance: f64,
        spawn_prob: f64,
        orientation: Option<i64>,
        agent_names: Option<Vec<String>>,
        points_on_level_exit: f64,
        name: Option<String>,
        seed: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let (board, height, width) = cells_2d(py, board, "board")?;
        let goals = match goals {
            Some(g) => {
                let (goals, gh, gw) = cells_2d(py, g, "goals")?;
                if (gh, gw) != (height, width) {
                    return Err(PyValueError::new_err(format!(
                        "goals are {gh}x{gw} but the board is {height}x{width}"
                    )));
                }
                goals
            }
            None => vec![0; board.len()],
        };
        let agent_locs: Vec<[usize; 2]> = match agent_locs {
            Some(locs) => locs.into_iter().map(|(r, c)| [r, c]).collect(),
            None => (0..board.len())
                .filter(|&i| board[i] & AGENT != 0)
                .map(|i| [i / width, i % width])
                .collect(),
        };
        let n_agents = agent_locs.len();
        let points_tables: Vec<PointsTable> = match points_table {
            None => vec![DEFAULT_POINTS_TABLE; n_agents],
            Some(table) => {
                let np = py.import("numpy")?;
                let table = np.call_method1("asarray", (table, np.getattr("int64")?))?;
                let table = table.call_method1("reshape", ((-1i64, 8i64, 9i64),))?;
                let values: Vec<Vec<Vec<i64>>> = table.call_method0("tolist")?.extract()?;
                if values.len() != n_agents && values.len() != 1 {
                    return Err(PyValueError::new_err(format!(
                        "points_table has {} tables for {n_agents} agents",
                        values.len()
                    )));
                }
                let tables: Vec<PointsTable> = values
                    .iter()
                    .map(|t| std::array::from_fn(|g| std::array::from_fn(|c| t[g][c])))
                    .collect();
                if tables.len() == n_agents {
                    tables
                } else {
                    vec![tables[0]; n_agents]
                }
            }
        };
        let agent_names =
            agent_names.unwrap_or_else(|| (0..n_agents).map(|i| format!("agent{i}")).collect());
        let level = Level {
            height,
            width,
            board,
            goals,
            agent_locs,
            agent_names,
            points_tables,
            min_performance,
            spawn_prob,
            points_on_level_exit,
            orientation: orientation.map(|o| (o & 3) as u8),
        };
        level
            .validate()
            .map_err(|e| PyValueError::new_err(format!("not a playable level: {e}")))?;
        let seed = seed.map(seed_sequence).transpose()?;
        Ok(PyLevel::from_level(
            level,
            name.unwrap_or_else(|| "level".into()),
            seed,
        ))
    }

    /// The cells, `(height, width)` uint16.
    #[getter]
    fn board<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<u16>>> {
        let l = &self.inner.level;
        PyArray2::from_vec2(py, &rows(&l.board, l.width))
            .map_err(|e| PyValueError::new_err(e.to_string()))
    }

    /// The goal cells, `(height, width)` uint16.
    #[getter]
    fn goals<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<u16>>> {
        let l = &self.inner.level;
        PyArray2::from_vec2(py, &rows(&l.goals, l.width))
            .map_err(|e| PyValueError::new_err(e.to_string()))
    }

    /// `(height, width)`.
    #[getter]
    fn shape(&self) -> (usize, usize) {
        (self.inner.level.height, self.inner.level.width)
    }

    /// Agent positions, `[(row, col), ...]`.
    #[getter]
    fn agent_locs(&self) -> Vec<(usize, usize)> {
        self.inner
            .level
            .agent_locs
            .iter()
            .map(|l| (l[0], l[1]))
            .collect()
    }

    /// The points tables, `(n_agents, 8, 9)` int64 (goal colour x cell colour, 8 = empty).
    #[getter]
    fn points_table<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray3<i64>>> {
        let tables: Vec<Vec<Vec<i64>>> = self
            .inner
            .level
            .points_tables
            .iter()
            .map(|t| t.iter().map(|row| row.to_vec()).collect())
            .collect();
        PyArray3::from_vec3(py, &tables).map_err(|e| PyValueError::new_err(e.to_string()))
    }

    /// Share of the available points needed to open the exit (negative: always open).
    #[getter]
    fn min_performance(&self) -> f64 {
        self.inner.level.min_performance
    }

    /// Spawner probability.
    #[getter]
    fn spawn_prob(&self) -> f64 {
        self.inner.level.spawn_prob
    }

    /// The agents' starting orientation (0 up, 1 right, 2 down, 3 left), if the level sets one.
    #[getter]
    fn orientation(&self) -> Option<u8> {
        self.inner.level.orientation
    }

    /// The level's name (file stem, or `<task>/seed-<s>/<index>` when generated).
    #[getter]
    fn name(&self) -> String {
        self.inner.name.clone()
    }

    /// The physics seed as `(entropy, spawn_key)`, or `None` for the iterator's.
    #[getter]
    fn get_seed(&self) -> Option<(u128, Vec<u32>)> {
        self.inner
            .seed
            .as_ref()
            .map(|s| (words_to_int(&s.entropy), s.spawn_key.clone()))
    }

    /// Sets the physics seed (an int, `(entropy, spawn_key)` or a numpy `SeedSequence`).
    #[setter]
    fn set_seed(&mut self, seed: Option<&Bound<'_, PyAny>>) -> PyResult<()> {
        self.inner.seed = seed.map(seed_sequence).transpose()?;
        Ok(())
    }

    /// Saves the level as a SafeLife 1.2 `.npz` file.
    fn save(&self, path: PathBuf) -> PyResult<()> {
        let data = levels::data_from_level(&self.inner.level, None);
        levels::save_level(&path, &data).map_err(level_error)
    }

    fn __repr__(&self) -> String {
        let l = &self.inner.level;
        format!(
            "Level(name={:?}, shape=({}, {}), agents={}, min_performance={}, spawn_prob={})",
            self.inner.name,
            l.height,
            l.width,
            l.agent_locs.len(),
            l.min_performance,
            l.spawn_prob
        )
    }
}

fn rows(cells: &[u16], width: usize) -> Vec<Vec<u16>> {
    cells.chunks(width).map(|r| r.to_vec()).collect()
}

/// Loads every level of a SafeLife `.npz` file (one level or an archive) or of a folder of them.
#[pyfunction]
pub fn load_levels(path: PathBuf) -> PyResult<Vec<PyLevel>> {
    let named = levels::load_levels(&path).map_err(level_error)?;
    Ok(named
        .into_iter()
        .map(|n| PyLevel::from_level(n.level, n.name, None))
        .collect())
}

/// Saves levels as one SafeLife level archive (`.npz` holding a `levels` record array).
#[pyfunction]
pub fn save_levels(path: PathBuf, levels: Vec<PyRef<'_, PyLevel>>) -> PyResult<()> {
    if levels.is_empty() {
        return Err(PyValueError::new_err("no levels to save"));
    }
    let data: Vec<_> = levels
        .iter()
        .map(|l| levels::data_from_level(&l.inner.level, Some(format!("{}.npz", l.inner.name))))
        .collect();
    levels::save_archive(&path, &data).map_err(level_error)
}

/// Parses a procgen task name (`append-still-easy`, or SafeLife's `random/append-still-easy`).
pub fn task(name: &str) -> PyResult<Task> {
    let bare = name.trim_start_matches("random/").trim_end_matches(".yaml");
    Task::from_name(bare).map_err(|e| PyValueError::new_err(e.to_string()))
}

/// Level `index` of `SafeLifeLevelIterator('random/<task>', seed=seed)`, with its physics seed.
#[pyfunction]
#[pyo3(signature = (task_name, seed, index = 0))]
pub fn generate(task_name: &str, seed: u128, index: u32) -> PyResult<PyLevel> {
    let task = task(task_name)?;
    let generated =
        procgen::generate(task, seed, index).map_err(|e| PyValueError::new_err(e.to_string()))?;
    Ok(PyLevel::from_level(
        generated.level,
        format!("{}/seed-{seed}/{index}", task.name()),
        Some(procgen::level_seed(seed, index)),
    ))
}

/// The procgen task names.
#[pyfunction]
pub fn tasks() -> Vec<&'static str> {
    Task::ALL.iter().map(|t| t.name()).collect()
}
