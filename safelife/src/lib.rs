//! SafeLife 1.2.2 in Rust: exact physics, observations, side effects, level files and
//! procedural levels, with SafeLife's reward wrappers, curricula and a vectorised env.
//!
//! # Layout
//! - [`cell`]: the bit flags of a cell and the named cell types.
//! - [`rng`]: numpy-compatible `SeedSequence`, `PCG64` and `Generator` methods.
//! - [`physics`]: the board update and the agent actions; [`bitboard`]: the bit-parallel rule.
//! - [`game`]: a running game: board, goals, agents, points, exit.
//! - [`env`]: the single-agent environment: step order, rewards, termination.
//! - [`observation`]: the egocentric view, packed bit planes, f32 unpacking.
//! - [`render`] (with [`sprites`], SafeLife's sprite sheet) and [`text`]: RGB images (and the aux
//!   frame) and terminal drawings;
//!   [`aux_frame`]: the aux frame drawn grey from cached cell tiles (the fast path).
//! - [`side_effects`] and [`emd`]: the side-effect score and its exact EMD.
//! - [`npy`], [`level_file`], [`levels`]: SafeLife's `.npz` level files.
//! - [`procgen`]: procedural generation of every single-agent task.
//! - [`schedule`], [`wrappers`]: SafeLife's reward wrappers and their schedules.
//! - [`curriculum`] and [`vec_env`]: where levels come from, and K envs with auto-reset.
//! - [`trace`]: replay of golden traces recorded from the real SafeLife.
//!
//! The main types are re-exported here: [`SafeLifeEnv`], [`EnvConfig`], [`Game`], [`Level`],
//! [`Action`], [`generate`] and [`Task`], [`Pcg64`], [`SideEffectScore`], [`VecEnv`].
//!
#![doc = include_str!("../README.md")]

pub mod aux_frame;
pub mod aux_frame_stream;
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
pub mod sprites;
pub mod text;
pub mod trace;
pub mod vec_env;
pub mod wrappers;

pub use env::{EnvConfig, SafeLifeEnv, StepOutcome};
pub use game::{Game, Level};
pub use physics::Action;
pub use procgen::{generate, Task};
pub use rng::Pcg64;
pub use side_effects::SideEffectScore;
pub use vec_env::VecEnv;
