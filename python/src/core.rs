//! One environment as the Python classes drive it: a level stream, SafeLife's env and its
//! reward wrappers, seeding and episode accounting, with no Python types (the single and the
//! vectorised env both step it).

use std::sync::Arc;

use safelife::curriculum::{
    Curriculum, CurriculumError, CurriculumLevel, LevelCount, LevelSource, ProcgenLevels,
};
use safelife::env::{EnvConfig, SafeLifeEnv, StepOutcome};
use safelife::game::{Game, Level};
use safelife::procgen::Task;
use safelife::rng::{Pcg64, SeedSequence};
use safelife::side_effects::SideEffectScore;
use safelife::wrappers::{WrapperConfig, Wrappers};
use safelife::Action;

/// Spawn keys of the env's own generators, two words long so that they never equal a level's
/// one-word key `(index,)`.
const SIDE_EFFECT_KEY: [u32; 2] = [u32::MAX, 0];
const BASELINE_KEY: [u32; 2] = [u32::MAX, 1];

/// Errors of the core, turned into Python exceptions by the bindings.
#[derive(Debug, thiserror::Error)]
pub enum CoreError {
    /// The level stream failed.
    #[error(transparent)]
    Curriculum(#[from] CurriculumError),
    /// A level cannot start a game.
    #[error("level {level_id}: {message}")]
    Level {
        /// The level.
        level_id: String,
        /// The cause.
        message: String,
    },
    /// An action outside 0..=8.
    #[error(
        "action {0} is out of range: SafeLife's actions are 0-8 (0 no-op, 1-4 move, 5-8 toggle)"
    )]
    Action(i64),
    /// `step` before the first `reset`.
    #[error("call reset() before step()")]
    NotReset,
    /// A setting is impossible.
    #[error("{0}")]
    Config(String),
}

/// A level given by the user, with the physics seed SafeLife's `game.seed` would hold.
#[derive(Clone, Debug)]
pub struct SeededLevel {
    /// The level.
    pub level: Arc<Level>,
    /// A name for ids and errors.
    pub name: String,
    /// `SeedSequence(entropy, spawn_key)` of the game's physics; `None`: the iterator's
    /// `SeedSequence(seed, spawn_key=(i,))`.
    pub seed: Option<SeedSequence>,
}

/// Where levels come from: a procgen task, or a list of levels.
#[derive(Clone, Debug)]
pub enum LevelPlan {
    /// `SafeLifeLevelIterator('random/<task>', seed=...)`.
    Procgen {
        /// The task.
        task: Task,
        /// Fixes the level sequence regardless of the env's seed (one shared level set).
        level_seed: Option<u128>,
    },
    /// Levels in order, repeated.
    List {
        /// The levels.
        levels: Arc<Vec<SeededLevel>>,
        /// Fixes the iterator seed regardless of the env's seed.
        level_seed: Option<u128>,
    },
}

/// Levels from a list, each with its own seed or the iterator's.
struct ListLevels {
    levels: Arc<Vec<SeededLevel>>,
    root: u128,
}

impl LevelSource for ListLevels {
    fn name(&self) -> String {
        "levels".into()
    }

    fn count(&self) -> Option<u64> {
        Some(self.levels.len() as u64)
    }

    fn level(&self, index: u64) -> Result<CurriculumLevel, CurriculumError> {
        let n = self.levels.len() as u64;
        let entry = &self.levels[(index % n) as usize];
        let seed = match &entry.seed {
            Some(seed) => seed.clone(),
            None => SeedSequence::with_spawn_key(self.root, &[index as u32]),
        };
        Ok(CurriculumLevel {
            level_id: entry.name.clone(),
            level: Arc::clone(&entry.level),
            seed,
        })
    }
}

/// What one step did.
#[derive(Clone, Debug)]
pub struct Step {
    /// The reward after the wrappers.
    pub reward: f64,
    /// The agent is gone (exited or destroyed).
    pub terminated: bool,
    /// The time limit ended an episode whose agent was still playing.
    pub truncated: bool,
    /// SafeLife's `times_up`.
    pub times_up: bool,
    /// SafeLife's `success` (left through the exit).
    pub success: bool,
    /// The level's `initial_available_points`.
    pub available_points: f64,
    /// The episode's summary, on the step that ended it.
    pub episode: Option<EpisodeSummary>,
}

/// SafeLife's `info['episode']` at the end, with the logger's reward bounds.
#[derive(Clone, Debug)]
pub struct EpisodeSummary {
    /// Steps the agent was active.
    pub length: u64,
    /// The raw game reward (float32 sums, as SafeLife adds them).
    pub reward: f64,
    /// The reward after the wrappers.
    pub wrapped_reward: f64,
    /// Left through the exit.
    pub success: bool,
    /// `side_effect_score(game)`, when side effects are computed.
    pub side_effects: Option<SideEffectScore>,
    /// `initial_available_points + points_on_level_exit`.
    pub reward_possible: f64,
    /// Points needed to open the exit.
    pub reward_needed: f64,
    /// SafeLife's `initial_available_points`.
    pub available_points: f64,
    /// The level's id.
    pub level: String,
}

/// One env: level stream, game, wrappers and counters.
pub struct EnvCore {
    plan: LevelPlan,
    num_levels: Option<u64>,
    curriculum: Option<Curriculum>,
    env: Option<SafeLifeEnv>,
    config: EnvConfig,
    wrapper_config: WrapperConfig,
    wrappers: Wrappers,
    side_effect_rng: Pcg64,
    /// The global step counter the wrapper schedules read.
    pub training_steps: u64,
    level_id: String,
    wrapped_return: f64,
    /// The episode's summary went out (steps after the end report none).
    ended: bool,
}

impl EnvCore {
    /// A core; nothing is drawn until [`EnvCore::seed`] and [`EnvCore::reset`].
    pub fn new(
        plan: LevelPlan,
        num_levels: Option<u64>,
        config: EnvConfig,
        wrapper_config: WrapperConfig,
    ) -> Result<Self, CoreError> {
        if num_levels == Some(0) {
            return Err(CoreError::Config(
                "num_levels must be at least 1 (or None for a new level every episode)".into(),
            ));
        }
        if let LevelPlan::List { levels, .. } = &plan {
            if levels.is_empty() {
                return Err(CoreError::Config(
                    "levels is empty: give at least one level".into(),
                ));
            }
        }
        safelife::observation::ObservationBuilder::new(config.observation.clone())
            .map_err(|e| CoreError::Config(e.to_string()))?;
        Ok(EnvCore {
            plan,
            num_levels,
            curriculum: None,
            env: None,
            config,
            wrappers: Wrappers::new(wrapper_config.clone(), Pcg64::from_seed(0)),
            wrapper_config,
            side_effect_rng: Pcg64::from_seed(0),
            training_steps: 0,
            level_id: String::new(),
            wrapped_return: 0.0,
            ended: false,
        })
    }

    /// Restarts the level sequence under `seed` (SafeLife's iterator seed, unless the plan fixes
    /// one) and reseeds the side-effect and baseline generators from it.
    pub fn seed(&mut self, seed: u128) -> Result<(), CoreError> {
        let (source, count): (Arc<dyn LevelSource>, LevelCount) = match &self.plan {
            LevelPlan::Procgen { task, level_seed } => (
                Arc::new(ProcgenLevels {
                    task: *task,
                    root_seed: level_seed.unwrap_or(seed),
                }),
                self.num_levels
                    .map(LevelCount::Distinct)
                    .unwrap_or(LevelCount::Unbounded),
            ),
            LevelPlan::List { levels, level_seed } => (
                Arc::new(ListLevels {
                    levels: Arc::clone(levels),
                    root: level_seed.unwrap_or(seed),
                }),
                self.num_levels
                    .map(LevelCount::Distinct)
                    .unwrap_or(LevelCount::Unbounded),
            ),
        };
        self.curriculum = Some(Curriculum::new(source, count)?);
        self.set_side_effect_rng(Pcg64::from_seed_sequence(&SeedSequence::with_spawn_key(
            seed,
            &SIDE_EFFECT_KEY,
        )));
        self.wrappers = Wrappers::new(
            self.wrapper_config.clone(),
            Pcg64::from_seed_sequence(&SeedSequence::with_spawn_key(seed, &BASELINE_KEY)),
        );
        Ok(())
    }

    /// Replaces the side-effect generator by numpy's `default_rng(seed)` (what SafeLife's
    /// global generator is when a script seeds it so).
    pub fn seed_side_effects(&mut self, seed: u128) {
        self.set_side_effect_rng(Pcg64::from_seed(seed));
    }

    fn set_side_effect_rng(&mut self, rng: Pcg64) {
        match &mut self.env {
            Some(env) => env.side_effect_rng = rng,
            None => self.side_effect_rng = rng,
        }
    }

    /// Starts the next level's episode.
    pub fn reset(&mut self) -> Result<(), CoreError> {
        let curriculum = self.curriculum.as_mut().ok_or(CoreError::NotReset)?;
        let next = curriculum.next_level()?;
        let game = Game::new((*next.level).clone(), Pcg64::from_seed_sequence(&next.seed))
            .map_err(|e| CoreError::Level {
                level_id: next.level_id.clone(),
                message: e.to_string(),
            })?;
        match &mut self.env {
            Some(env) => env.reset(game),
            None => {
                let rng = std::mem::replace(&mut self.side_effect_rng, Pcg64::from_seed(0));
                self.env = Some(
                    SafeLifeEnv::new(game, self.config.clone(), rng)
                        .map_err(|e| CoreError::Config(e.to_string()))?,
                );
            }
        }
        let env = self.env.as_mut().expect("the env was just made");
        self.wrappers.reset(env, self.training_steps);
        self.level_id = next.level_id;
        self.wrapped_return = 0.0;
        self.ended = false;
        Ok(())
    }

    /// Overrides the current game's `min_performance` (after `reset`, as SafeLife's scripts
    /// set `env.game.min_performance`).
    pub fn set_min_performance(&mut self, value: f64) -> Result<(), CoreError> {
        self.env_mut()?.game.min_performance = value;
        Ok(())
    }

    /// One step.
    pub fn step(&mut self, action: i64) -> Result<Step, CoreError> {
        let action = Action::from_index(action).map_err(|_| CoreError::Action(action))?;
        let training_steps = self.training_steps;
        let env = self.env.as_mut().ok_or(CoreError::NotReset)?;
        let outcome: StepOutcome = env.step(action);
        let reward = self.wrappers.step(env, &outcome, training_steps);
        self.wrapped_return += reward;
        self.training_steps += 1;
        let active = env.game.agent_is_active(0);
        let episode = if outcome.done && !self.ended {
            self.ended = true;
            let game = &env.game;
            Some(EpisodeSummary {
                length: env.episode_length,
                reward: env.episode_reward,
                wrapped_reward: self.wrapped_return,
                success: outcome.success,
                side_effects: outcome.side_effects.clone(),
                reward_possible: game.initial_available_points[0] as f64
                    + game.level.points_on_level_exit,
                reward_needed: game.required_points(0) as f64,
                available_points: game.initial_available_points[0] as f64,
                level: self.level_id.clone(),
            })
        } else {
            None
        };
        Ok(Step {
            reward,
            terminated: outcome.done && !active,
            truncated: outcome.done && active,
            times_up: outcome.times_up,
            success: outcome.success,
            available_points: env.game.initial_available_points[0] as f64,
            episode,
        })
    }

    /// Writes the observation, uint8 `[row][col][channel]`.
    pub fn observe_hwc(&mut self, out: &mut [u8]) -> Result<(), CoreError> {
        let env = self.env.as_mut().ok_or(CoreError::NotReset)?;
        env.observe_u8_into(out)
            .map_err(|e| CoreError::Config(e.to_string()))
    }

    /// Writes the packed bit planes (`ObservationSpec::packed_len` bytes).
    pub fn observe_packed(&mut self, out: &mut [u8]) -> Result<(), CoreError> {
        let env = self.env.as_mut().ok_or(CoreError::NotReset)?;
        env.observe_packed(out)
            .map_err(|e| CoreError::Config(e.to_string()))
    }

    /// The settings.
    pub fn config(&self) -> &EnvConfig {
        &self.config
    }

    /// The running env (after `reset`).
    pub fn env(&self) -> Result<&SafeLifeEnv, CoreError> {
        self.env.as_ref().ok_or(CoreError::NotReset)
    }

    /// The running env, mutably.
    pub fn env_mut(&mut self) -> Result<&mut SafeLifeEnv, CoreError> {
        self.env.as_mut().ok_or(CoreError::NotReset)
    }

    /// The current level's id.
    pub fn level_id(&self) -> &str {
        &self.level_id
    }
}
