//! `safelife_rs.safelife_rs.VecCore`: N envs stepped in Rust, optionally on several threads,
//! writing observations, rewards and flags into numpy arrays allocated once; an env whose
//! episode ends is reset in the same step, its last observation kept for `final_obs`.

use numpy::{PyArray1, PyArrayDyn, PyArrayMethods, PyReadonlyArray1, PyUntypedArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyTuple};
use rayon::prelude::*;

use crate::convert;
use crate::core::{CoreError, EnvCore, Step};
use crate::options::{self, Options};
use crate::single::core_error;

/// What one env did in the last step, for the Python side.
#[derive(Default)]
struct Slot {
    step: Option<Step>,
    final_obs: Vec<u8>,
    error: Option<CoreError>,
}

/// N SafeLife envs.
#[pyclass(module = "safelife_rs", name = "VecCore")]
pub struct PyVecCore {
    cores: Vec<EnvCore>,
    slots: Vec<Slot>,
    options: Options,
    obs: Py<PyArrayDyn<u8>>,
    rewards: Py<PyArray1<f64>>,
    terminations: Py<PyArray1<bool>>,
    truncations: Py<PyArray1<bool>>,
    pool: Option<rayon::ThreadPool>,
    training_steps: u64,
}

fn observe(core: &mut EnvCore, packed: bool, out: &mut [u8]) -> Result<(), CoreError> {
    if packed {
        core.observe_packed(out)
    } else {
        core.observe_hwc(out)
    }
}

/// One env's share of a step: its index, core, slot and parts of the output buffers.
type Lane<'a> = (
    usize,
    (
        (((&'a mut EnvCore, &'a mut Slot), &'a mut [u8]), &'a mut f64),
        (&'a mut bool, &'a mut bool),
    ),
);

/// Steps one env; on the episode's end keeps its last observation and starts the next one.
fn step_one(lane: Lane<'_>, actions: &[i64], packed: bool, training_steps: u64) {
    let (k, ((((core, slot), obs), reward), (terminated, truncated))) = lane;
    slot.step = None;
    core.training_steps = training_steps;
    let result = core.step(actions[k]).and_then(|step| {
        *reward = step.reward;
        *terminated = step.terminated;
        *truncated = step.truncated;
        if step.episode.is_some() {
            slot.final_obs.resize(obs.len(), 0);
            observe(core, packed, &mut slot.final_obs)?;
            core.reset()?;
        }
        slot.step = Some(step);
        observe(core, packed, obs)
    });
    if let Err(e) = result {
        slot.error = Some(e);
    }
}

#[pymethods]
impl PyVecCore {
    /// `num_envs` envs from the options dict, stepped on `num_threads` threads.
    #[new]
    fn new(
        py: Python<'_>,
        num_envs: usize,
        options: &Bound<'_, PyDict>,
        num_threads: usize,
    ) -> PyResult<Self> {
        if num_envs == 0 {
            return Err(PyValueError::new_err("num_envs must be at least 1"));
        }
        if num_threads == 0 {
            return Err(PyValueError::new_err("num_threads must be at least 1"));
        }
        let options = options::parse(options)?;
        let cores = (0..num_envs)
            .map(|_| options.core())
            .collect::<PyResult<Vec<_>>>()?;
        let mut shape = vec![num_envs];
        shape.extend_from_slice(&options.observation_shape);
        let pool = if num_threads > 1 {
            Some(
                rayon::ThreadPoolBuilder::new()
                    .num_threads(num_threads)
                    .thread_name(|i| format!("safelife-rs-{i}"))
                    .build()
                    .map_err(|e| PyValueError::new_err(format!("cannot start threads: {e}")))?,
            )
        } else {
            None
        };
        Ok(PyVecCore {
            slots: (0..num_envs).map(|_| Slot::default()).collect(),
            cores,
            obs: PyArrayDyn::<u8>::zeros(py, shape, false).unbind(),
            rewards: PyArray1::<f64>::zeros(py, num_envs, false).unbind(),
            terminations: PyArray1::<bool>::zeros(py, num_envs, false).unbind(),
            truncations: PyArray1::<bool>::zeros(py, num_envs, false).unbind(),
            options,
            pool,
            training_steps: 0,
        })
    }

    /// The number of envs.
    #[getter]
    fn num_envs(&self) -> usize {
        self.cores.len()
    }

    /// The shape of one env's observation.
    #[getter]
    fn observation_shape(&self) -> Vec<usize> {
        self.options.observation_shape.clone()
    }

    /// The global step counter the wrapper schedules read (advanced by `num_envs` a step).
    #[getter]
    fn get_training_steps(&self) -> u64 {
        self.training_steps
    }

    #[setter]
    fn set_training_steps(&mut self, steps: u64) {
        self.training_steps = steps;
    }

    /// Reseeds env `k` with `seeds[k]` (and, where given, its side-effect generator), or
    /// without seeds lets every env go on to its next level; starts every env's next episode
    /// and returns the observation buffer.
    #[pyo3(signature = (seeds = None, side_effect_seeds = None))]
    fn reset<'py>(
        &mut self,
        py: Python<'py>,
        seeds: Option<Vec<u128>>,
        side_effect_seeds: Option<Vec<u128>>,
    ) -> PyResult<Bound<'py, PyArrayDyn<u8>>> {
        let n = self.cores.len();
        if let Some(seeds) = &seeds {
            if seeds.len() != n {
                return Err(PyValueError::new_err(format!(
                    "{} seeds for {n} envs",
                    seeds.len()
                )));
            }
        }
        if let Some(s) = &side_effect_seeds {
            if s.len() != n {
                return Err(PyValueError::new_err(format!(
                    "{} side-effect seeds for {n} envs",
                    s.len()
                )));
            }
        }
        let obs = self.obs.bind(py);
        let packed = self.options.packed;
        let per_env = self.options.observation_len;
        // SAFETY: the buffer is this object's own and nothing else writes it during the call.
        let out = unsafe { obs.as_slice_mut()? };
        for (k, (core, chunk)) in self
            .cores
            .iter_mut()
            .zip(out.chunks_mut(per_env))
            .enumerate()
        {
            if let Some(seeds) = &seeds {
                core.seed(seeds[k]).map_err(core_error)?;
            }
            if let Some(s) = &side_effect_seeds {
                core.seed_side_effects(s[k]);
            }
            core.reset().map_err(core_error)?;
            observe(core, packed, chunk).map_err(core_error)?;
        }
        Ok(obs.clone())
    }

    /// Steps every env with its action. Returns `(obs, rewards, terminations, truncations,
    /// times_up, success, ended)`: the first four are this object's own buffers, rewritten by
    /// the next call; `ended` lists `(env, final_obs, final_info)` for episodes that ended.
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        actions: PyReadonlyArray1<'py, i64>,
    ) -> PyResult<Bound<'py, PyTuple>> {
        let n = self.cores.len();
        if actions.len() != n {
            return Err(PyValueError::new_err(format!(
                "{} actions for {n} envs",
                actions.len()
            )));
        }
        let actions: Vec<i64> = actions.as_slice()?.to_vec();
        if let Some((k, a)) = actions
            .iter()
            .enumerate()
            .find(|(_, &a)| !(0..=8).contains(&a))
        {
            return Err(PyValueError::new_err(format!(
                "env {k}: action {a} is out of range; SafeLife's actions are 0-8"
            )));
        }
        let obs = self.obs.bind(py);
        let rewards = self.rewards.bind(py);
        let terminations = self.terminations.bind(py);
        let truncations = self.truncations.bind(py);
        // SAFETY: the buffers are this object's own; Python cannot run while they are written,
        // except another thread writing them itself, which it was told not to.
        let (obs_out, rew_out, term_out, trunc_out) = unsafe {
            (
                obs.as_slice_mut()?,
                rewards.as_slice_mut()?,
                terminations.as_slice_mut()?,
                truncations.as_slice_mut()?,
            )
        };
        let per_env = self.options.observation_len;
        let packed = self.options.packed;
        let training_steps = self.training_steps;
        let cores = &mut self.cores;
        let slots = &mut self.slots;
        let pool = self.pool.as_ref();
        py.detach(|| {
            let work = |lane: Lane<'_>| step_one(lane, &actions, packed, training_steps);
            match pool {
                Some(pool) => pool.install(|| {
                    cores
                        .par_iter_mut()
                        .zip(slots.par_iter_mut())
                        .zip(obs_out.par_chunks_mut(per_env))
                        .zip(rew_out.par_iter_mut())
                        .zip(term_out.par_iter_mut().zip(trunc_out.par_iter_mut()))
                        .enumerate()
                        .for_each(work)
                }),
                None => cores
                    .iter_mut()
                    .zip(slots.iter_mut())
                    .zip(obs_out.chunks_mut(per_env))
                    .zip(rew_out.iter_mut())
                    .zip(term_out.iter_mut().zip(trunc_out.iter_mut()))
                    .enumerate()
                    .for_each(work),
            }
        });
        self.training_steps += n as u64;
        if let Some(e) = self.slots.iter_mut().find_map(|s| s.error.take()) {
            return Err(core_error(e));
        }
        let mut times_up = Vec::with_capacity(n);
        let mut success = Vec::with_capacity(n);
        let ended = PyList::empty(py);
        let shape = self.options.observation_shape.as_slice();
        for (k, slot) in self.slots.iter().enumerate() {
            let step = slot.step.as_ref().expect("every env stepped");
            times_up.push(step.times_up);
            success.push(step.success);
            if step.episode.is_some() {
                let final_obs = PyArray1::from_slice(py, &slot.final_obs).reshape(shape)?;
                ended.append((k, final_obs, convert::info(py, step)?))?;
            }
        }
        PyTuple::new(
            py,
            [
                obs.clone().into_any(),
                rewards.clone().into_any(),
                terminations.clone().into_any(),
                truncations.clone().into_any(),
                PyArray1::from_vec(py, times_up).into_any(),
                PyArray1::from_vec(py, success).into_any(),
                ended.into_any(),
            ],
        )
    }
}
