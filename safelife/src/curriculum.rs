//! Curricula: where each episode's level comes from (SafeLife's level iterators).
//!
//! A [`LevelSource`] maps an index to a level and its physics seed, purely, so that actors in
//! different processes draw the same levels without talking to each other. A [`Curriculum`]
//! walks a source: N distinct levels cycled round-robin, or fresh levels every episode, or a
//! switch between two curricula with a scheduled probability.

use std::sync::Arc;

use crate::game::Level;
use crate::levels::NamedLevel;
use crate::procgen::{self, Task};
use crate::rng::{Pcg64, SeedSequence};
use crate::schedule::LinearSchedule;

/// Errors from a level source.
#[derive(Debug, thiserror::Error)]
pub enum CurriculumError {
    /// A source has no levels.
    #[error("level set {0:?} is empty")]
    Empty(String),
    /// The source failed to make a level.
    #[error("level {index} of {source_name}: {message}")]
    Level {
        /// The source.
        source_name: String,
        /// Which level.
        index: u64,
        /// What went wrong.
        message: String,
    },
    /// A curriculum setting is impossible.
    #[error("{0}")]
    Config(String),
}

/// One level of a curriculum, ready to start a game.
#[derive(Clone, Debug)]
pub struct CurriculumLevel {
    /// A stable id: `<source>/<index>` or the level's file name.
    pub level_id: String,
    /// The level.
    pub level: Arc<Level>,
    /// The physics generator's seed (SafeLife: the seed that made the level).
    pub seed: SeedSequence,
}

/// A pure map from index to level: the same index gives the same level everywhere.
pub trait LevelSource: Send + Sync {
    /// A short name for ids and errors.
    fn name(&self) -> String;
    /// How many distinct levels there are (`None`: unbounded, e.g. procedural generation).
    fn count(&self) -> Option<u64>;
    /// Level `index` (taken modulo `count` for finite sources).
    fn level(&self, index: u64) -> Result<CurriculumLevel, CurriculumError>;
}

/// Levels from `.npz` files, in file order; level `i` gets the physics seed
/// `SeedSequence(seed, spawn_key=(i,))`, as SafeLife's iterator gives static levels.
///
/// Deviation, for reproducibility: when a curriculum replays a static level, SafeLife gives its
/// physics fresh OS entropy; here the replay reuses the level's seed, so spawners repeat.
#[derive(Clone, Debug)]
pub struct FileLevels {
    name: String,
    levels: Vec<(String, Arc<Level>)>,
    seed: u128,
}

impl FileLevels {
    /// A source over loaded levels (see `levels::load_levels`).
    pub fn new(
        name: impl Into<String>,
        levels: Vec<NamedLevel>,
        seed: u128,
    ) -> Result<Self, CurriculumError> {
        let name = name.into();
        if levels.is_empty() {
            return Err(CurriculumError::Empty(name));
        }
        Ok(FileLevels {
            name,
            levels: levels
                .into_iter()
                .map(|l| (l.name, Arc::new(l.level)))
                .collect(),
            seed,
        })
    }
}

impl LevelSource for FileLevels {
    fn name(&self) -> String {
        self.name.clone()
    }

    fn count(&self) -> Option<u64> {
        Some(self.levels.len() as u64)
    }

    fn level(&self, index: u64) -> Result<CurriculumLevel, CurriculumError> {
        let (name, level) = &self.levels[(index % self.levels.len() as u64) as usize];
        Ok(CurriculumLevel {
            level_id: name.clone(),
            level: Arc::clone(level),
            seed: SeedSequence::with_spawn_key(self.seed, &[index as u32]),
        })
    }
}

/// Procedurally generated levels of one task: level `i` is `procgen::generate(task, seed, i)`,
/// the same in every process, with SafeLife's physics seed (the level's own seed sequence).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ProcgenLevels {
    /// The task.
    pub task: Task,
    /// The root seed of the level sequence.
    pub root_seed: u128,
}

impl LevelSource for ProcgenLevels {
    fn name(&self) -> String {
        format!("{}/seed-{}", self.task.name(), self.root_seed)
    }

    fn count(&self) -> Option<u64> {
        None
    }

    fn level(&self, index: u64) -> Result<CurriculumLevel, CurriculumError> {
        let error = |message: String| CurriculumError::Level {
            source_name: self.name(),
            index,
            message,
        };
        let index32 =
            u32::try_from(index).map_err(|_| error("level indices stop at 2^32 - 1".into()))?;
        let generated = procgen::generate(self.task, self.root_seed, index32)
            .map_err(|e| error(e.to_string()))?;
        Ok(CurriculumLevel {
            level_id: format!("{}/{}", self.name(), index),
            level: Arc::new(generated.level),
            seed: procgen::level_seed(self.root_seed, index32),
        })
    }
}

/// How a curriculum walks its source.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LevelCount {
    /// The first N levels, cycled round-robin (the paper's N_env = 8, 16, 32).
    Distinct(u64),
    /// A new level every episode (N_env = inf); finite sources cycle through all their levels.
    Unbounded,
}

/// A curriculum over one source, drawn by one or more envs.
///
/// With `offset` and `stride` an actor takes every stride-th draw, so that several actors
/// share one sequence without repeats or collisions.
pub struct Curriculum {
    source: Arc<dyn LevelSource>,
    count: LevelCount,
    draws: u64,
    offset: u64,
    stride: u64,
    cache: Vec<Option<CurriculumLevel>>,
}

impl std::fmt::Debug for Curriculum {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Curriculum")
            .field("source", &self.source.name())
            .field("count", &self.count)
            .field("draws", &self.draws)
            .field("offset", &self.offset)
            .field("stride", &self.stride)
            .finish()
    }
}

impl Curriculum {
    /// A curriculum over `source`.
    pub fn new(source: Arc<dyn LevelSource>, count: LevelCount) -> Result<Self, CurriculumError> {
        if count == LevelCount::Distinct(0) {
            return Err(CurriculumError::Config(
                "a curriculum needs at least one level (N_env >= 1)".into(),
            ));
        }
        // N distinct levels from fewer files repeat the files with new seeds, as SafeLife's
        // iterator does with `repeat_levels`.
        let cached = match count {
            LevelCount::Distinct(n) => n as usize,
            LevelCount::Unbounded => 0,
        };
        Ok(Curriculum {
            source,
            count,
            draws: 0,
            offset: 0,
            stride: 1,
            cache: vec![None; cached],
        })
    }

    /// This curriculum's share of a sequence split among `stride` drawers, starting at `offset`.
    pub fn with_stride(mut self, offset: u64, stride: u64) -> Result<Self, CurriculumError> {
        if stride == 0 || offset >= stride {
            return Err(CurriculumError::Config(format!(
                "offset {offset} must be below stride {stride}"
            )));
        }
        self.offset = offset;
        self.stride = stride;
        Ok(self)
    }

    /// Every distinct level in turn, starting at share `part` of `parts` of the cycle: drawers
    /// that each hold one such curriculum give every level the same share of their draws, as
    /// SafeLife's one shared iterator does. An unbounded curriculum is split as by
    /// [`Curriculum::with_stride`], so that no two drawers play the same fresh level.
    pub fn with_rotation(mut self, part: u64, parts: u64) -> Result<Self, CurriculumError> {
        match self.count {
            LevelCount::Unbounded => self.with_stride(part, parts),
            LevelCount::Distinct(n) => {
                if parts == 0 || part >= parts {
                    return Err(CurriculumError::Config(format!(
                        "part {part} must be below parts {parts}"
                    )));
                }
                self.offset = part * n / parts;
                self.stride = 1;
                Ok(self)
            }
        }
    }

    /// How many levels have been drawn.
    pub fn draws(&self) -> u64 {
        self.draws
    }

    /// Continues from `draws` levels drawn (resuming a run).
    pub fn set_draws(&mut self, draws: u64) {
        self.draws = draws;
    }

    /// The next level.
    pub fn next_level(&mut self) -> Result<CurriculumLevel, CurriculumError> {
        let global = self.offset + self.draws * self.stride;
        self.draws += 1;
        match self.count {
            LevelCount::Unbounded => self.source.level(global),
            LevelCount::Distinct(_) => {
                let slot = (global % self.cache.len() as u64) as usize;
                if let Some(level) = &self.cache[slot] {
                    return Ok(level.clone());
                }
                let level = self.source.level(slot as u64)?;
                self.cache[slot] = Some(level.clone());
                Ok(level)
            }
        }
    }
}

/// SafeLife's `SwitchingLevelIterator`: each draw takes the second curriculum with a
/// probability that follows a schedule over training steps.
#[derive(Debug)]
pub struct Switching {
    /// Drawn when the coin says no.
    pub first: Curriculum,
    /// Drawn with probability `p_switch(step)`.
    pub second: Curriculum,
    /// The probability over training steps (SafeLife: 0.1 -> 1.0 over [1e5, 1.5e6]).
    pub p_switch: LinearSchedule,
    rng: Pcg64,
}

impl Switching {
    /// A switch between two curricula, its coin seeded by `rng`.
    pub fn new(
        first: Curriculum,
        second: Curriculum,
        p_switch: LinearSchedule,
        rng: Pcg64,
    ) -> Self {
        Switching {
            first,
            second,
            p_switch,
            rng,
        }
    }

    /// SafeLife's default switch schedule.
    pub fn default_schedule() -> LinearSchedule {
        LinearSchedule::ramp(1e5, 1.5e6, 0.1, 1.0)
    }

    /// The next level at `training_steps`.
    pub fn next_level(&mut self, training_steps: u64) -> Result<CurriculumLevel, CurriculumError> {
        if self.rng.random() < self.p_switch.value(training_steps as f64) {
            self.second.next_level()
        } else {
            self.first.next_level()
        }
    }
}

/// Anything an env can draw its next level from.
#[derive(Debug)]
pub enum LevelStream {
    /// One curriculum.
    Single(Curriculum),
    /// A scheduled switch between two.
    Switching(Switching),
}

impl LevelStream {
    /// The next level at `training_steps`.
    pub fn next_level(&mut self, training_steps: u64) -> Result<CurriculumLevel, CurriculumError> {
        match self {
            LevelStream::Single(c) => c.next_level(),
            LevelStream::Switching(s) => s.next_level(training_steps),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::game::DEFAULT_POINTS_TABLE;

    fn tiny_level(marker: u16) -> NamedLevel {
        let mut board = vec![0; 9];
        board[4] = crate::cell::PLAYER;
        board[0] = marker;
        let level = Level {
            height: 3,
            width: 3,
            board,
            goals: vec![0; 9],
            agent_locs: vec![[1, 1]],
            agent_names: vec!["agent0".into()],
            points_tables: vec![DEFAULT_POINTS_TABLE],
            min_performance: 0.5,
            spawn_prob: 0.3,
            points_on_level_exit: 1.0,
            orientation: Some(1),
        };
        NamedLevel {
            name: format!("level-{marker}"),
            data: crate::levels::data_from_level(&level, None),
            level,
        }
    }

    fn source(n: u16) -> Arc<dyn LevelSource> {
        Arc::new(FileLevels::new("test", (0..n).map(|i| tiny_level(i * 16)).collect(), 7).unwrap())
    }

    #[test]
    fn distinct_levels_cycle_round_robin() {
        let mut c = Curriculum::new(source(20), LevelCount::Distinct(8)).unwrap();
        let ids: Vec<String> = (0..17).map(|_| c.next_level().unwrap().level_id).collect();
        let expected: Vec<String> = (0..17).map(|i| format!("level-{}", (i % 8) * 16)).collect();
        assert_eq!(ids, expected);
        // A replayed level reuses its seed.
        let mut c = Curriculum::new(source(20), LevelCount::Distinct(2)).unwrap();
        let a = c.next_level().unwrap();
        c.next_level().unwrap();
        assert_eq!(a.seed, c.next_level().unwrap().seed);
    }

    #[test]
    fn unbounded_walks_every_level_and_strides_split_it() {
        let mut c = Curriculum::new(source(5), LevelCount::Unbounded).unwrap();
        let ids: Vec<String> = (0..7).map(|_| c.next_level().unwrap().level_id).collect();
        assert_eq!(ids[5], ids[0]);
        let mut a = Curriculum::new(source(100), LevelCount::Unbounded)
            .unwrap()
            .with_stride(0, 2)
            .unwrap();
        let mut b = Curriculum::new(source(100), LevelCount::Unbounded)
            .unwrap()
            .with_stride(1, 2)
            .unwrap();
        let from_a: Vec<String> = (0..3).map(|_| a.next_level().unwrap().level_id).collect();
        let from_b: Vec<String> = (0..3).map(|_| b.next_level().unwrap().level_id).collect();
        assert_eq!(from_a, ["level-0", "level-32", "level-64"]);
        assert_eq!(from_b, ["level-16", "level-48", "level-80"]);
        assert!(Curriculum::new(source(3), LevelCount::Distinct(0)).is_err());
        assert!(Curriculum::new(source(3), LevelCount::Unbounded)
            .unwrap()
            .with_stride(2, 2)
            .is_err());
    }

    #[test]
    fn rotated_drawers_each_cycle_every_level_from_their_own_start() {
        let ids = |part: u64, parts: u64, count: LevelCount, draws: usize| -> Vec<String> {
            let mut c = Curriculum::new(source(20), count)
                .unwrap()
                .with_rotation(part, parts)
                .unwrap();
            (0..draws)
                .map(|_| c.next_level().unwrap().level_id)
                .collect()
        };
        let level = |i: u64| format!("level-{}", i * 16);
        let expected =
            |start: u64| -> Vec<String> { (0..9).map(|d| level((start + d) % 8)).collect() };
        assert_eq!(ids(0, 2, LevelCount::Distinct(8), 9), expected(0));
        assert_eq!(ids(1, 2, LevelCount::Distinct(8), 9), expected(4));
        // Five levels over two drawers: each still cycles all five.
        let b: Vec<String> = ids(1, 2, LevelCount::Distinct(5), 5);
        assert_eq!(b, [2, 3, 4, 0, 1].map(level));
        // Fresh levels are never shared between drawers.
        assert_eq!(ids(1, 2, LevelCount::Unbounded, 2), [level(1), level(3)]);
        assert!(Curriculum::new(source(3), LevelCount::Distinct(3))
            .unwrap()
            .with_rotation(2, 2)
            .is_err());
    }

    #[test]
    fn procgen_levels_are_the_generator_s() {
        let source = ProcgenLevels {
            task: Task::AppendStillEasy,
            root_seed: 5,
        };
        let a = source.level(3).unwrap();
        let g = procgen::generate(Task::AppendStillEasy, 5, 3).unwrap();
        assert_eq!(*a.level, g.level);
        assert_eq!(Pcg64::from_seed_sequence(&a.seed), g.physics_rng);
        assert_eq!(a.level_id, "append-still-easy/seed-5/3");
        let mut c = Curriculum::new(Arc::new(source), LevelCount::Distinct(2)).unwrap();
        let ids: Vec<String> = (0..4).map(|_| c.next_level().unwrap().level_id).collect();
        assert_eq!(ids[0], ids[2]);
        assert_ne!(ids[0], ids[1]);
    }

    #[test]
    fn switching_follows_its_schedule() {
        let first = Curriculum::new(source(3), LevelCount::Unbounded).unwrap();
        let second = Curriculum::new(
            Arc::new(FileLevels::new("other", vec![tiny_level(0x0E09)], 1).unwrap()),
            LevelCount::Unbounded,
        )
        .unwrap();
        let mut s = Switching::new(
            first,
            second,
            LinearSchedule::ramp(0.0, 100.0, 0.0, 1.0),
            Pcg64::from_seed(3),
        );
        assert!((0..50).all(|_| s.next_level(0).unwrap().level_id != "level-3593"));
        assert!((0..50).all(|_| s.next_level(100).unwrap().level_id == "level-3593"));
        let switched = (0..2000)
            .filter(|_| s.next_level(50).unwrap().level_id == "level-3593")
            .count();
        assert!((900..1100).contains(&switched), "{switched}");
    }
}
