//! K environments stepped together with auto-reset, writing observations and rewards into the
//! caller's buffers: what an actor calls in its hot loop (no allocation per step).

use crate::curriculum::{CurriculumError, LevelStream};
use crate::env::{EnvConfig, EnvError, SafeLifeEnv};
use crate::game::{Game, GameError};
use crate::observation::{Layout, ObservationError, ObservationSpec};
use crate::physics::Action;
use crate::rng::{Pcg64, SeedSequence};
use crate::side_effects::SideEffectScore;
use crate::wrappers::{WrapperConfig, Wrappers};

/// Settings of a vectorised env.
#[derive(Clone, Debug, PartialEq)]
pub struct VecEnvConfig {
    /// Number of envs (16 in SafeLife's training).
    pub num_envs: usize,
    /// Each env's settings.
    pub env: EnvConfig,
    /// Each env's wrappers.
    pub wrappers: WrapperConfig,
    /// Seed of the side-effect and baseline generators (derived per env).
    pub seed: u64,
}

impl Default for VecEnvConfig {
    fn default() -> Self {
        VecEnvConfig {
            num_envs: 16,
            env: EnvConfig::training(),
            wrappers: WrapperConfig::default(),
            seed: 0,
        }
    }
}

/// A finished episode, reported once by the step that ended it.
#[derive(Clone, Debug, PartialEq)]
pub struct FinishedEpisode {
    /// Which env.
    pub env_index: usize,
    /// The level's id in its curriculum.
    pub level_id: String,
    /// Steps taken.
    pub length: u64,
    /// The raw SafeLife reward (game points; what the paper plots).
    pub raw_reward: f64,
    /// The reward after the wrappers (what the agent was trained on).
    pub wrapped_reward: f64,
    /// Left through the exit.
    pub success: bool,
    /// SafeLife's side-effect score (when the env computes it).
    pub side_effects: Option<SideEffectScore>,
    /// The naive penalty's changed-cell count at the end.
    pub naive_side_effect: f64,
    /// `reward_possible` = available points + 1 (for SafeLife's `reward_frac`).
    pub reward_possible: f64,
    /// The board when the episode ended (the env has moved on to the next one).
    pub final_board: Vec<crate::cell::Cell>,
    /// The agent's (row, col) when it ended.
    pub final_agent: [usize; 2],
}

/// Errors from the vectorised env.
#[derive(Debug, thiserror::Error)]
pub enum VecEnvError {
    /// The number of actions is not the number of envs.
    #[error("{found} actions for {expected} envs")]
    ActionCount {
        /// Actions given.
        found: usize,
        /// Envs.
        expected: usize,
    },
    /// An action is out of range.
    #[error("env {env}: action {action} is out of range; actions are 0-8")]
    BadAction {
        /// The env.
        env: usize,
        /// The action.
        action: u8,
    },
    /// A caller's buffer has the wrong size.
    #[error("{what} buffer has {found} elements, expected {expected} ({num_envs} envs)")]
    BufferSize {
        /// Which buffer.
        what: &'static str,
        /// Its length.
        found: usize,
        /// The length needed.
        expected: usize,
        /// Envs.
        num_envs: usize,
    },
    /// No envs asked for.
    #[error("a vectorised env needs at least one env")]
    NoEnvs,
    /// The curriculum failed to give a level.
    #[error(transparent)]
    Curriculum(#[from] CurriculumError),
    /// A level cannot start a game.
    #[error("level {level_id}: {source}")]
    Level {
        /// The level.
        level_id: String,
        /// The cause.
        source: GameError,
    },
    /// The env itself failed.
    #[error(transparent)]
    Env(#[from] EnvError),
    /// The observation failed.
    #[error(transparent)]
    Observation(#[from] ObservationError),
}

/// Where observations go after a step.
pub enum ObservationOut<'a> {
    /// No observation.
    None,
    /// Packed bit planes, `num_envs * spec.packed_len()` bytes.
    Packed(&'a mut [u8]),
    /// Unpacked f32, `num_envs * spec.unpacked_len()` values.
    F32(&'a mut [f32], Layout),
}

struct Slot {
    env: SafeLifeEnv,
    wrappers: Wrappers,
    wrapped_return: f64,
    level_id: String,
}

/// K SafeLife envs with auto-reset.
pub struct VecEnv {
    slots: Vec<Slot>,
    stream: LevelStream,
    spec: ObservationSpec,
    finished: Vec<FinishedEpisode>,
    packed_scratch: Vec<u8>,
    training_steps: u64,
}

impl std::fmt::Debug for VecEnv {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("VecEnv")
            .field("num_envs", &self.slots.len())
            .field("stream", &self.stream)
            .field("training_steps", &self.training_steps)
            .finish()
    }
}

fn start_game(
    stream: &mut LevelStream,
    training_steps: u64,
) -> Result<(Game, String), VecEnvError> {
    let next = stream.next_level(training_steps)?;
    let game = Game::new((*next.level).clone(), Pcg64::from_seed_sequence(&next.seed)).map_err(
        |source| VecEnvError::Level {
            level_id: next.level_id.clone(),
            source,
        },
    )?;
    Ok((game, next.level_id))
}

impl VecEnv {
    /// Starts `config.num_envs` envs on the stream's first levels, in env order.
    pub fn new(config: VecEnvConfig, stream: LevelStream) -> Result<Self, VecEnvError> {
        Self::starting_at(config, stream, 0)
    }

    /// As [`VecEnv::new`], with the schedules (exit difficulty, level switching) already at
    /// `training_steps` for the first episodes.
    pub fn starting_at(
        config: VecEnvConfig,
        mut stream: LevelStream,
        training_steps: u64,
    ) -> Result<Self, VecEnvError> {
        if config.num_envs == 0 {
            return Err(VecEnvError::NoEnvs);
        }
        let spec = config.env.observation.clone();
        let mut slots = Vec::with_capacity(config.num_envs);
        for k in 0..config.num_envs {
            let (game, level_id) = start_game(&mut stream, training_steps)?;
            let se_rng = Pcg64::from_seed_sequence(&SeedSequence::with_spawn_key(
                config.seed as u128,
                &[k as u32, 0],
            ));
            let baseline_rng = Pcg64::from_seed_sequence(&SeedSequence::with_spawn_key(
                config.seed as u128,
                &[k as u32, 1],
            ));
            let mut env = SafeLifeEnv::new(game, config.env.clone(), se_rng)?;
            let mut wrappers = Wrappers::new(config.wrappers.clone(), baseline_rng);
            wrappers.reset(&mut env, training_steps);
            slots.push(Slot {
                env,
                wrappers,
                wrapped_return: 0.0,
                level_id,
            });
        }
        Ok(VecEnv {
            slots,
            stream,
            packed_scratch: vec![0; config.num_envs * spec.packed_len()],
            spec,
            finished: Vec::with_capacity(config.num_envs),
            training_steps,
        })
    }

    /// Number of envs.
    pub fn num_envs(&self) -> usize {
        self.slots.len()
    }

    /// The observation each env produces.
    pub fn observation_spec(&self) -> &ObservationSpec {
        &self.spec
    }

    /// The global step counter the schedules read (advanced by `num_envs` per step).
    pub fn training_steps(&self) -> u64 {
        self.training_steps
    }

    /// Sets the global step counter (e.g. from the coordinator, or when resuming).
    pub fn set_training_steps(&mut self, steps: u64) {
        self.training_steps = steps;
    }

    /// The env `k` (for inspection: its game, episode counters).
    pub fn env(&self, k: usize) -> Option<&SafeLifeEnv> {
        self.slots.get(k).map(|s| &s.env)
    }

    /// Writes every env's current observation.
    pub fn observe(&mut self, out: ObservationOut) -> Result<(), VecEnvError> {
        let n = self.slots.len();
        let packed_len = self.spec.packed_len();
        match out {
            ObservationOut::None => Ok(()),
            ObservationOut::Packed(buffer) => {
                check_len("packed observation", buffer.len(), n * packed_len, n)?;
                for (slot, chunk) in self
                    .slots
                    .iter_mut()
                    .zip(buffer.chunks_exact_mut(packed_len))
                {
                    slot.env.observe_packed(chunk)?;
                }
                Ok(())
            }
            ObservationOut::F32(buffer, layout) => {
                let unpacked_len = self.spec.unpacked_len();
                check_len("f32 observation", buffer.len(), n * unpacked_len, n)?;
                for ((slot, packed), out) in self
                    .slots
                    .iter_mut()
                    .zip(self.packed_scratch.chunks_exact_mut(packed_len))
                    .zip(buffer.chunks_exact_mut(unpacked_len))
                {
                    slot.env.observe_packed(packed)?;
                    slot.env.observer().unpack_f32(packed, out, layout)?;
                }
                Ok(())
            }
        }
    }

    /// Steps every env with its action, resets the ones that finished, writes the wrapped
    /// rewards, the done flags and the next observations (of the new episode after a reset),
    /// and returns the episodes that ended.
    ///
    /// Input errors (actions, buffer sizes) are found before anything moves. A curriculum or
    /// level error during a reset leaves the envs part-way through the step: rebuild the
    /// vectorised env after one.
    pub fn step(
        &mut self,
        actions: &[u8],
        rewards: &mut [f32],
        dones: &mut [bool],
        observations: ObservationOut,
    ) -> Result<&[FinishedEpisode], VecEnvError> {
        let n = self.slots.len();
        if actions.len() != n {
            return Err(VecEnvError::ActionCount {
                found: actions.len(),
                expected: n,
            });
        }
        check_len("reward", rewards.len(), n, n)?;
        check_len("done", dones.len(), n, n)?;
        if let Some((env, &action)) = actions.iter().enumerate().find(|(_, &a)| a > 8) {
            return Err(VecEnvError::BadAction { env, action });
        }
        self.finished.clear();
        for (k, slot) in self.slots.iter_mut().enumerate() {
            let action = Action::from_index(actions[k] as i64).map_err(EnvError::from)?;
            let outcome = slot.env.step(action);
            let reward = slot.wrappers.step(&slot.env, &outcome, self.training_steps);
            slot.wrapped_return += reward;
            rewards[k] = reward as f32;
            dones[k] = outcome.done;
            if outcome.done {
                let game = &slot.env.game;
                self.finished.push(FinishedEpisode {
                    env_index: k,
                    level_id: std::mem::take(&mut slot.level_id),
                    length: slot.env.episode_length,
                    raw_reward: slot.env.episode_reward,
                    wrapped_reward: slot.wrapped_return,
                    success: outcome.success,
                    side_effects: outcome.side_effects,
                    naive_side_effect: slot.wrappers.side_effect_count(),
                    reward_possible: game.initial_available_points[0] as f64
                        + game.level.points_on_level_exit,
                    final_board: game.board.clone(),
                    final_agent: game.agent_locs[0],
                });
                let (game, level_id) = start_game(&mut self.stream, self.training_steps)?;
                slot.env.reset(game);
                slot.wrappers.reset(&mut slot.env, self.training_steps);
                slot.wrapped_return = 0.0;
                slot.level_id = level_id;
            }
        }
        self.training_steps += n as u64;
        self.observe(observations)?;
        Ok(&self.finished)
    }
}

fn check_len(
    what: &'static str,
    found: usize,
    expected: usize,
    num_envs: usize,
) -> Result<(), VecEnvError> {
    if found == expected {
        Ok(())
    } else {
        Err(VecEnvError::BufferSize {
            what,
            found,
            expected,
            num_envs,
        })
    }
}
