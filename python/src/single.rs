//! `safelife_rs.safelife_rs.EnvCore`: one env for `SafeLifeEnv` (the Gymnasium class in
//! Python), returning a fresh numpy observation per step.

use numpy::{PyArray2, PyArray3, PyArrayDyn, PyArrayMethods};
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use safelife::render;
use safelife::text;

use crate::convert;
use crate::core::{CoreError, EnvCore};
use crate::options::{self, Options};

/// A core error as a Python exception.
pub fn core_error(e: CoreError) -> PyErr {
    match e {
        CoreError::Action(_) | CoreError::Config(_) => PyValueError::new_err(e.to_string()),
        other => PyRuntimeError::new_err(other.to_string()),
    }
}

/// One SafeLife env.
#[pyclass(module = "safelife_rs", name = "EnvCore")]
pub struct PyEnvCore {
    core: EnvCore,
    options: Options,
}

impl PyEnvCore {
    fn observation<'py>(&mut self, py: Python<'py>) -> PyResult<Bound<'py, PyArrayDyn<u8>>> {
        // SAFETY: every element is written below before the array reaches Python.
        let array =
            unsafe { PyArrayDyn::<u8>::new(py, self.options.observation_shape.as_slice(), false) };
        let out = unsafe { array.as_slice_mut()? };
        if self.options.packed {
            self.core.observe_packed(out).map_err(core_error)?;
        } else {
            self.core.observe_hwc(out).map_err(core_error)?;
        }
        Ok(array)
    }
}

#[pymethods]
impl PyEnvCore {
    /// An env from the options dict `SafeLifeEnv` builds.
    #[new]
    fn new(options: &Bound<'_, PyDict>) -> PyResult<Self> {
        let options = options::parse(options)?;
        Ok(PyEnvCore {
            core: options.core()?,
            options,
        })
    }

    /// The shape of one observation.
    #[getter]
    fn observation_shape(&self) -> Vec<usize> {
        self.options.observation_shape.clone()
    }

    /// Restarts the level sequence and the env's generators under `seed`.
    fn seed(&mut self, seed: u128) -> PyResult<()> {
        self.core.seed(seed).map_err(core_error)
    }

    /// Seeds the side-effect simulation as numpy's `default_rng(seed)`.
    fn seed_side_effects(&mut self, seed: u128) {
        self.core.seed_side_effects(seed);
    }

    /// Starts the next episode and returns its first observation.
    fn reset<'py>(&mut self, py: Python<'py>) -> PyResult<Bound<'py, PyArrayDyn<u8>>> {
        self.core.reset().map_err(core_error)?;
        self.observation(py)
    }

    /// `(obs, reward, terminated, truncated, info)`.
    fn step<'py>(&mut self, py: Python<'py>, action: i64) -> PyResult<Bound<'py, PyTuple>> {
        let step = self.core.step(action).map_err(core_error)?;
        let obs = self.observation(py)?;
        let info = convert::info(py, &step)?;
        PyTuple::new(
            py,
            [
                obs.into_any(),
                step.reward.into_pyobject(py)?.into_any(),
                pyo3::types::PyBool::new(py, step.terminated)
                    .to_owned()
                    .into_any(),
                pyo3::types::PyBool::new(py, step.truncated)
                    .to_owned()
                    .into_any(),
                info.into_any(),
            ],
        )
    }

    /// Sets the current game's `min_performance` (call after `reset`).
    fn set_min_performance(&mut self, value: f64) -> PyResult<()> {
        self.core.set_min_performance(value).map_err(core_error)
    }

    /// The global step counter the wrapper schedules read.
    #[getter]
    fn get_training_steps(&self) -> u64 {
        self.core.training_steps
    }

    #[setter]
    fn set_training_steps(&mut self, steps: u64) {
        self.core.training_steps = steps;
    }

    /// The board now, `(height, width)` uint16 (SafeLife's `info['board']`).
    #[getter]
    fn board<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<u16>>> {
        let game = &self.core.env().map_err(core_error)?.game;
        cells(py, &game.board, game.width)
    }

    /// The goals now, `(height, width)` uint16.
    #[getter]
    fn goals<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<u16>>> {
        let game = &self.core.env().map_err(core_error)?.game;
        cells(py, &game.goals, game.width)
    }

    /// Agent positions, `[(row, col)]`.
    #[getter]
    fn agent_locs(&self) -> PyResult<Vec<(usize, usize)>> {
        let game = &self.core.env().map_err(core_error)?.game;
        Ok(game.agent_locs.iter().map(|l| (l[0], l[1])).collect())
    }

    /// Board updates this episode (`game.num_steps`).
    #[getter]
    fn num_steps(&self) -> PyResult<u64> {
        Ok(self.core.env().map_err(core_error)?.game.num_steps)
    }

    /// The current level's id.
    #[getter]
    fn level_id(&self) -> String {
        self.core.level_id().to_string()
    }

    /// `(current_points, points_earned, required_points, available_points, can_exit)`.
    #[getter]
    fn points(&self) -> PyResult<(f64, f64, i64, i64, bool)> {
        let game = &self.core.env().map_err(core_error)?.game;
        Ok((
            game.current_points(0),
            game.points_earned(0),
            game.required_points(0),
            game.initial_available_points[0],
            game.can_exit(0),
        ))
    }

    /// Scores the episode so far against the inaction counterfactual (draws from the
    /// side-effect generator, as SafeLife's call at the episode's end does).
    fn side_effect_score<'py>(&mut self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let score = self
            .core
            .env_mut()
            .map_err(core_error)?
            .score_side_effects();
        convert::side_effects(py, &score)
    }

    /// The whole board with SafeLife's sprites, `(H*14, W*14, 3)` uint8.
    fn render_rgb<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray3<u8>>> {
        let game = &self.core.env().map_err(core_error)?.game;
        let image = render::render(&game.board, &game.goals, game.height, game.width);
        let flat = numpy::PyArray1::from_vec(py, image.pixels);
        flat.reshape([image.height, image.width, 3])
    }

    /// The board as text (SafeLife's glyphs).
    fn render_text(&self) -> PyResult<String> {
        let game = &self.core.env().map_err(core_error)?.game;
        Ok(text::board_to_text(
            &game.board,
            &game.goals,
            game.height,
            game.width,
            false,
        ))
    }
}

/// A board as a `(height, width)` array.
pub fn cells<'py>(
    py: Python<'py>,
    cells: &[u16],
    width: usize,
) -> PyResult<Bound<'py, PyArray2<u16>>> {
    numpy::PyArray1::from_slice(py, cells).reshape([cells.len() / width, width])
}
