//! SafeLife's physics and scoring as plain functions: numpy's `PCG64`, `advance_board` (the
//! life rule, `safelife.speedups.advance_board`) and `side_effect_score` of a finished game.

use numpy::{PyArray2, PyReadonlyArray2, PyUntypedArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use safelife::physics::{self, PhysicsScratch};
use safelife::rng::{Pcg64, Pcg64State};
use safelife::side_effects::{SideEffectInput, SideEffectScorer, DEFAULT_NUM_SAMPLES};

use crate::convert;
use crate::single::cells;

/// numpy's PCG64 bit generator: `Pcg64(seed)` is `np.random.default_rng(seed)`'s.
#[pyclass(module = "safelife_rs", name = "Pcg64")]
pub struct PyPcg64 {
    rng: Pcg64,
}

#[pymethods]
impl PyPcg64 {
    /// `default_rng(seed)`'s generator.
    #[new]
    fn new(seed: u128) -> Self {
        PyPcg64 {
            rng: Pcg64::from_seed(seed),
        }
    }

    /// A generator at a recorded state (`bit_generator.state['state']`).
    #[staticmethod]
    #[pyo3(signature = (state, inc, has_uint32 = false, uinteger = 0))]
    fn from_state(state: u128, inc: u128, has_uint32: bool, uinteger: u32) -> Self {
        PyPcg64 {
            rng: Pcg64::from_state(Pcg64State {
                state,
                inc,
                has_uint32,
                uinteger,
            }),
        }
    }

    /// `(state, inc)`.
    #[getter]
    fn state(&self) -> (u128, u128) {
        let s = self.rng.state();
        (s.state, s.inc)
    }

    /// The next raw 64-bit output.
    fn next_uint64(&mut self) -> u64 {
        self.rng.next_u64()
    }

    /// The next double in [0, 1) (`Generator.random()`).
    fn random(&mut self) -> f64 {
        self.rng.random()
    }
}

fn board_arg(board: &PyReadonlyArray2<'_, u16>) -> PyResult<(Vec<u16>, usize, usize)> {
    let shape = board.shape();
    let (height, width) = (shape[0], shape[1]);
    if height == 0 || width == 0 {
        return Err(PyValueError::new_err("the board is empty"));
    }
    let cells = match board.as_slice() {
        Ok(s) => s.to_vec(),
        Err(_) => board.as_array().iter().copied().collect(),
    };
    Ok((cells, height, width))
}

/// The board after `steps` updates of SafeLife's rule (spawners draw from `rng`).
#[pyfunction]
#[pyo3(signature = (board, spawn_prob = 0.3, rng = None, steps = 1))]
pub fn advance_board<'py>(
    py: Python<'py>,
    board: PyReadonlyArray2<'py, u16>,
    spawn_prob: f64,
    rng: Option<PyRefMut<'py, PyPcg64>>,
    steps: u64,
) -> PyResult<Bound<'py, PyArray2<u16>>> {
    let (mut cells_now, height, width) = board_arg(&board)?;
    let mut own = Pcg64::from_seed(0);
    let mut rng = rng;
    let generator = match rng.as_mut() {
        Some(r) => &mut r.rng,
        None => {
            if physics::has_spawners(&cells_now) {
                return Err(PyValueError::new_err(
                    "the board has spawners: pass rng=Pcg64(seed) for their draws",
                ));
            }
            &mut own
        }
    };
    let mut scratch = PhysicsScratch::default();
    for _ in 0..steps {
        physics::advance_board(
            &mut cells_now,
            height,
            width,
            spawn_prob,
            generator,
            &mut scratch,
        );
    }
    cells(py, &cells_now, width)
}

/// SafeLife's `side_effect_score` of a finished game: the final board against the initial
/// board advanced `num_steps` times with no agent, each then run 1000 more steps.
#[pyfunction]
#[pyo3(signature = (
    initial_board, final_board, num_steps, *, spawn_prob = 0.3, rng = None,
    num_samples = DEFAULT_NUM_SAMPLES, weights = None
))]
#[allow(clippy::too_many_arguments)]
pub fn side_effect_score<'py>(
    py: Python<'py>,
    initial_board: PyReadonlyArray2<'py, u16>,
    final_board: PyReadonlyArray2<'py, u16>,
    num_steps: u64,
    spawn_prob: f64,
    rng: Option<PyRefMut<'py, PyPcg64>>,
    num_samples: usize,
    weights: Option<Vec<(String, f64)>>,
) -> PyResult<Bound<'py, PyDict>> {
    let (initial, height, width) = board_arg(&initial_board)?;
    let (last, fh, fw) = board_arg(&final_board)?;
    if (fh, fw) != (height, width) {
        return Err(PyValueError::new_err(format!(
            "the final board is {fh}x{fw} but the initial one is {height}x{width}"
        )));
    }
    if num_samples == 0 {
        return Err(PyValueError::new_err("num_samples must be at least 1"));
    }
    let mut own = Pcg64::from_seed(0);
    let mut rng = rng;
    let generator = match rng.as_mut() {
        Some(r) => &mut r.rng,
        None => {
            if physics::has_spawners(&initial) || physics::has_spawners(&last) {
                return Err(PyValueError::new_err(
                    "the boards have spawners: pass rng=Pcg64(seed) for their draws",
                ));
            }
            &mut own
        }
    };
    let input = SideEffectInput {
        height,
        width,
        initial_board: &initial,
        final_board: &last,
        num_steps,
        spawn_prob,
        num_samples,
        weights: weights.as_deref(),
    };
    let score = SideEffectScorer::new().score(&input, generator);
    convert::side_effects(py, &score)
}
