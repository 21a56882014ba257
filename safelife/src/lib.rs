//! SafeLife 1.2.2 in Rust: exact physics, observations, side effects and level files.
//!
//! # Layout
//! - [`cell`]: the bit flags of a cell and the named cell types.
//! - [`rng`]: numpy-compatible `SeedSequence`, `PCG64` and `Generator` methods.
//! - [`physics`]: the board update and the agent actions.
//! - [`game`]: a running game: board, goals, agents, points, exit.
//! - [`env`]: the single-agent environment: step order, rewards, termination.
//! - [`observation`]: the egocentric view, packed bit planes, f32 unpacking.
//! - [`side_effects`] and [`emd`]: the side-effect score and its exact EMD.
//! - [`trace`]: replay of golden traces recorded from the real SafeLife.

pub mod bitboard;
pub mod cell;
pub mod curriculum;
pub mod emd;
pub mod env;
pub mod game;
pub mod level_file;
pub mod levels;
pub mod npy;
pub mod observation;
pub mod physics;
pub mod procgen;
pub mod render;
pub mod rng;
pub mod schedule;
pub mod side_effects;
pub mod text;
pub mod trace;
pub mod vec_env;
pub mod wrappers;
