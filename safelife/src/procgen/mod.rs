//! Procedural level generation: SafeLife 1.2.2's `proc_gen.gen_game` for the single-agent tasks
//! of `levels/random/`, plus the per-level features the conformance checker compares.
//!
//! # Layout
//! - [`tasks`]: the tasks and their parameters; [`regions`]: the region recipes.
//! - [`partition`]: the region map; [`agents`]: agent and exit placement.
//! - [`populate`]: painting a region's layers, with [`fence`] and [`pattern`] (the search).
//! - [`generate`]: the pipeline, [`GeneratedLevel`].
//! - [`features`]: per-level features; [`conformance`]: compare.py's three checks;
//!   [`candidate`]: candidate files for compare.py.
//!
//! SafeLife picks partition cells from Python sets, whose iteration order cannot be matched
//! bit for bit; the port reproduces the distribution of levels, and everything else follows
//! SafeLife's draws from the shared generator in SafeLife's order.

pub mod agents;
pub mod candidate;
pub mod conformance;
pub mod error;
pub mod features;
pub mod fence;
pub mod generate;
pub mod grid;
pub mod partition;
pub mod pattern;
pub mod populate;
pub mod regions;
pub mod tasks;

#[cfg(test)]
mod tests;

pub use error::ProcgenError;
pub use features::{features, side_effect_seed};
pub use generate::{generate, level_seed, GeneratedLevel, PopulatedRegion};
pub use regions::RegionKind;
pub use tasks::Task;
