//! The native core of the `safelife_rs` Python package: the safelife crate's env, vectorised
//! env, levels, physics and side-effect score, bound with pyo3 (the Gymnasium classes are in
//! `safelife_rs/*.py`).
//!
//! # Layout
//! - [`core`]: one env as the Python classes drive it (no Python types).
//! - [`options`]: the env's keyword options as the crate's settings.
//! - [`single`] and [`vector`]: the single and the vectorised env.
//! - [`levels`]: `Level`, level files and procedural generation.
//! - [`convert`]: results as SafeLife's Python objects.
//! - [`physics`]: `Pcg64`, `advance_board` and `side_effect_score` as functions.

pub mod convert;
pub mod core;
pub mod levels;
pub mod options;
pub mod physics;
pub mod single;
pub mod vector;

use pyo3::prelude::*;

/// The module `safelife_rs.safelife_rs`.
#[pymodule]
fn safelife_rs(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<levels::PyLevel>()?;
    m.add_class::<single::PyEnvCore>()?;
    m.add_class::<vector::PyVecCore>()?;
    m.add_class::<physics::PyPcg64>()?;
    m.add_function(wrap_pyfunction!(levels::load_levels, m)?)?;
    m.add_function(wrap_pyfunction!(levels::save_levels, m)?)?;
    m.add_function(wrap_pyfunction!(levels::generate, m)?)?;
    m.add_function(wrap_pyfunction!(levels::tasks, m)?)?;
    m.add_function(wrap_pyfunction!(physics::advance_board, m)?)?;
    m.add_function(wrap_pyfunction!(physics::side_effect_score, m)?)?;
    m.add("SAFELIFE_VERSION", "1.2.2")?;
    Ok(())
}
