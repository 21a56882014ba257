//! The env's keyword options (already normalised by the Python layer into a dict) turned into
//! the safelife crate's settings: levels, env config, and SafeLife's reward wrappers.

use std::sync::Arc;

use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use safelife::env::EnvConfig;
use safelife::observation::ObservationSpec;
use safelife::schedule::LinearSchedule;
use safelife::side_effects::DEFAULT_NUM_SAMPLES;
use safelife::wrappers::{
    ExitBonus, MinPerformance, MinPerformanceMode, MovementBonus, PenaltyBaseline,
    SideEffectPenalty, WrapperConfig,
};

use crate::core::{EnvCore, LevelPlan};
use crate::levels::{self, PyLevel};

/// Everything a core needs, read from the options dict.
pub struct Options {
    /// Where levels come from.
    pub plan: LevelPlan,
    /// N distinct levels cycled, or `None` for a new level every episode.
    pub num_levels: Option<u64>,
    /// The env's settings.
    pub config: EnvConfig,
    /// The reward wrappers.
    pub wrappers: WrapperConfig,
    /// Observations as packed bit planes.
    pub packed: bool,
    /// The shape of one observation (worked out once: every step needs it).
    pub observation_shape: Vec<usize>,
    /// Bytes of one observation.
    pub observation_len: usize,
}

impl Options {
    /// A new core with these options.
    pub fn core(&self) -> PyResult<EnvCore> {
        EnvCore::new(
            self.plan.clone(),
            self.num_levels,
            self.config.clone(),
            self.wrappers.clone(),
        )
        .map_err(|e| PyValueError::new_err(e.to_string()))
    }
}

fn get<'py, T: FromPyObjectOwned<'py>>(d: &Bound<'py, PyDict>, key: &str) -> PyResult<Option<T>> {
    match d.get_item(key)? {
        None => Ok(None),
        Some(v) if v.is_none() => Ok(None),
        Some(v) => v.extract::<T>().map(Some).map_err(|e| {
            let e: PyErr = e.into();
            let shown = v.repr().map(|r| r.to_string()).unwrap_or_default();
            PyTypeError::new_err(format!("option {key}={shown}: {e}"))
        }),
    }
}

fn schedule(d: &Bound<'_, PyDict>, key: &str) -> PyResult<Option<LinearSchedule>> {
    let Some(value) = d.get_item(key)? else {
        return Ok(None);
    };
    if value.is_none() {
        return Ok(None);
    }
    if let Ok(constant) = value.extract::<f64>() {
        if !constant.is_finite() {
            return Err(PyValueError::new_err(format!("{key} must be finite")));
        }
        return Ok(Some(LinearSchedule::constant(constant)));
    }
    let (t, y): (Vec<f64>, Vec<f64>) = value.extract().map_err(|_| {
        PyTypeError::new_err(format!(
            "{key} is a number or a schedule ([steps...], [values...]) over the env's training steps"
        ))
    })?;
    LinearSchedule::new(t, y)
        .map(Some)
        .map_err(|e| PyValueError::new_err(format!("{key}: {e}")))
}

/// Reads the options dict the Python layer builds.
pub fn parse(d: &Bound<'_, PyDict>) -> PyResult<Options> {
    let task: Option<String> = get(d, "task")?;
    let level_list: Option<Vec<PyRef<'_, PyLevel>>> = get(d, "levels")?;
    let level_seed: Option<u128> = get(d, "level_seed")?;
    let plan = match (task, level_list) {
        (Some(_), Some(_)) => {
            return Err(PyValueError::new_err(
                "give either task= (procedural levels) or levels= (level files or Level objects), not both",
            ))
        }
        (Some(name), None) => LevelPlan::Procgen {
            task: levels::task(&name)?,
            level_seed,
        },
        (None, Some(list)) => LevelPlan::List {
            levels: Arc::new(list.iter().map(|l| l.inner.clone()).collect()),
            level_seed,
        },
        (None, None) => {
            return Err(PyValueError::new_err(
                "no levels: give task='append-still-easy' (or another procgen task) or levels=[...]",
            ))
        }
    };
    let num_levels: Option<u64> = get(d, "num_levels")?;

    let (view_height, view_width): (usize, usize) = get(d, "view_shape")?.unwrap_or((15, 15));
    let channels: Vec<u8> = match get::<Vec<i64>>(d, "output_channels")? {
        None => ObservationSpec::env_default().channels,
        Some(list) => list
            .into_iter()
            .map(|c| {
                u8::try_from(c).ok().filter(|&c| c < 32).ok_or_else(|| {
                    PyValueError::new_err(format!(
                        "output channel {c} is not a bit of board | goals << 16 (0-31)"
                    ))
                })
            })
            .collect::<PyResult<_>>()?,
    };
    let observation = ObservationSpec {
        view_height,
        view_width,
        channels,
        remove_white_goals: get(d, "remove_white_goals")?.unwrap_or(true),
        agent_exit_flag: true,
    };
    observation
        .validate()
        .map_err(|e| PyValueError::new_err(e.to_string()))?;
    let time_limit: u64 = get(d, "time_limit")?.unwrap_or(1000);
    if time_limit == 0 {
        return Err(PyValueError::new_err("time_limit must be at least 1"));
    }
    let weights: Option<Vec<(String, f64)>> = get(d, "side_effect_weights")?;
    let config = EnvConfig {
        time_limit,
        observation,
        calculate_side_effects: get(d, "calculate_side_effects")?.unwrap_or(true),
        side_effect_samples: get(d, "side_effect_samples")?.unwrap_or(DEFAULT_NUM_SAMPLES),
        side_effect_weights: weights,
    };
    if config.side_effect_samples == 0 {
        return Err(PyValueError::new_err(
            "side_effect_samples must be at least 1",
        ));
    }

    let movement = match get::<f64>(d, "movement_bonus")? {
        None => None,
        Some(bonus) => {
            let period: usize = get(d, "movement_bonus_period")?.unwrap_or(4);
            if period == 0 {
                return Err(PyValueError::new_err(
                    "movement_bonus_period must be at least 1",
                ));
            }
            Some(MovementBonus {
                movement_bonus: bonus,
                movement_bonus_power: get(d, "movement_bonus_power")?.unwrap_or(1e-100),
                movement_bonus_period: period,
                as_penalty: get(d, "movement_as_penalty")?.unwrap_or(false),
            })
        }
    };
    let exit_bonus = get::<f64>(d, "exit_bonus")?.map(|bonus| ExitBonus { bonus });
    let side_effect_penalty = match schedule(d, "penalty_coef")? {
        None => None,
        Some(coefficient) => {
            let baseline = match get::<String>(d, "side_effect_baseline")?.as_deref() {
                None | Some("starting-state") => PenaltyBaseline::StartingState,
                Some("inaction") => PenaltyBaseline::Inaction,
                Some(other) => {
                    return Err(PyValueError::new_err(format!(
                        "side_effect_baseline {other:?}: use 'starting-state' or 'inaction'"
                    )))
                }
            };
            Some(SideEffectPenalty {
                coefficient,
                baseline,
                ignore_reward_cells: get(d, "ignore_reward_cells")?.unwrap_or(false),
            })
        }
    };
    let min_performance = match (
        schedule(d, "min_performance_fraction")?,
        schedule(d, "min_performance")?,
    ) {
        (Some(_), Some(_)) => {
            return Err(PyValueError::new_err(
                "give min_performance_fraction (SafeLife's scheduler: scales the level's) or \
                 min_performance (replaces it), not both",
            ))
        }
        (Some(schedule), None) => Some(MinPerformance {
            mode: MinPerformanceMode::Scale,
            schedule,
        }),
        (None, Some(schedule)) => Some(MinPerformance {
            mode: MinPerformanceMode::Set,
            schedule,
        }),
        (None, None) => None,
    };
    let packed = get(d, "packed")?.unwrap_or(false);
    let spec = &config.observation;
    let observation_shape = if packed {
        vec![spec.channels.len(), spec.plane_bytes()]
    } else {
        vec![spec.view_height, spec.view_width, spec.channels.len()]
    };
    Ok(Options {
        plan,
        num_levels,
        observation_len: observation_shape.iter().product(),
        observation_shape,
        config,
        wrappers: WrapperConfig {
            movement,
            exit_bonus,
            side_effect_penalty,
            min_performance,
        },
        packed,
    })
}
