//! Rust results as the Python objects SafeLife returns: side-effect dicts, the episode summary
//! and the per-step `info`.

use pyo3::prelude::*;
use pyo3::types::PyDict;
use safelife::side_effects::SideEffectScore;

use crate::core::{EpisodeSummary, Step};

/// `side_effect_score(game, strkeys=True)`: `{name: [emd, inaction_total]}` (plus `total`
/// when weights are set).
pub fn side_effects<'py>(py: Python<'py>, score: &SideEffectScore) -> PyResult<Bound<'py, PyDict>> {
    let dict = PyDict::new(py);
    for (key, value) in &score.entries {
        dict.set_item(key, vec![value[0], value[1]])?;
    }
    if let Some(total) = score.total {
        dict.set_item("total", vec![total[0], total[1]])?;
    }
    Ok(dict)
}

/// SafeLife's `info['episode']` with the logger's reward bounds.
pub fn episode<'py>(py: Python<'py>, e: &EpisodeSummary) -> PyResult<Bound<'py, PyDict>> {
    let dict = PyDict::new(py);
    dict.set_item("length", e.length)?;
    dict.set_item("reward", e.reward)?;
    dict.set_item("success", e.success)?;
    if let Some(score) = &e.side_effects {
        dict.set_item("side_effects", side_effects(py, score)?)?;
    }
    dict.set_item("wrapped_reward", e.wrapped_reward)?;
    dict.set_item("reward_possible", e.reward_possible)?;
    dict.set_item("reward_needed", e.reward_needed)?;
    dict.set_item("available_points", e.available_points)?;
    dict.set_item("level", &e.level)?;
    Ok(dict)
}

/// The `info` of one step: `times_up`, `success` and `available_points` always; at the end
/// also `episode` and, when computed, `side_effects` (the same dict as
/// `info['episode']['side_effects']`).
pub fn info<'py>(py: Python<'py>, step: &Step) -> PyResult<Bound<'py, PyDict>> {
    let dict = PyDict::new(py);
    dict.set_item("times_up", step.times_up)?;
    dict.set_item("success", step.success)?;
    dict.set_item("available_points", step.available_points)?;
    if let Some(e) = &step.episode {
        let episode = episode(py, e)?;
        if let Some(se) = episode.get_item("side_effects")? {
            dict.set_item("side_effects", se)?;
        }
        dict.set_item("episode", episode)?;
    }
    Ok(dict)
}
