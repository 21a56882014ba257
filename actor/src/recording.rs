//! Episode recordings (`EpisodeTrace` on the wire): what an actor records of each episode it
//! plays (the level and generator states it started from, every action, reward and position,
//! boards every K steps), which episodes it records, and the way back from a recording to a
//! SafeLife game, so that a recorded episode can be re-simulated.

use aup_proto::cells;
use aup_proto::config::RecordConfig;
use aup_proto::v1::{BoardFrame, EpisodeTrace, LevelState, RngState};
use safelife::cell::Cell;
use safelife::game::{Game, Level};
use safelife::rng::{Pcg64, Pcg64State};
use safelife::vec_env::{FinishedEpisode, VecEnv};

/// A level for the wire.
pub fn level_state(level: &Level) -> LevelState {
    LevelState {
        height: level.height as u32,
        width: level.width as u32,
        board: cells::to_bytes(&level.board).into(),
        goals: cells::to_bytes(&level.goals).into(),
        agent_locs: level
            .agent_locs
            .iter()
            .flat_map(|l| [l[0] as u32, l[1] as u32])
            .collect(),
        agent_names: level.agent_names.clone(),
        points_tables: level
            .points_tables
            .iter()
            .flat_map(|t| t.iter().flatten().copied())
            .collect(),
        min_performance: level.min_performance,
        spawn_prob: level.spawn_prob,
        points_on_level_exit: level.points_on_level_exit,
        orientation: level.orientation.map(i32::from).unwrap_or(-1),
    }
}

/// A level back from the wire; `Err` names what does not fit.
pub fn level_from_state(state: &LevelState) -> Result<Level, String> {
    let (h, w) = (state.height as usize, state.width as usize);
    let board = cells::from_bytes(&state.board);
    let goals = cells::from_bytes(&state.goals);
    if board.len() != h * w || goals.len() != h * w {
        return Err(format!(
            "level of {h}x{w} with {} board and {} goal cells",
            board.len(),
            goals.len()
        ));
    }
    if !state.points_tables.len().is_multiple_of(72) || !state.agent_locs.len().is_multiple_of(2) {
        return Err("points tables or agent locations of the wrong length".into());
    }
    let points_tables = state
        .points_tables
        .chunks_exact(72)
        .map(|t| {
            let mut table = [[0i64; 9]; 8];
            for (i, v) in t.iter().enumerate() {
                table[i / 9][i % 9] = *v;
            }
            table
        })
        .collect();
    let level = Level {
        height: h,
        width: w,
        board,
        goals,
        agent_locs: state
            .agent_locs
            .chunks_exact(2)
            .map(|p| [p[0] as usize, p[1] as usize])
            .collect(),
        agent_names: state.agent_names.clone(),
        points_tables,
        min_performance: state.min_performance,
        spawn_prob: state.spawn_prob,
        points_on_level_exit: state.points_on_level_exit,
        orientation: u8::try_from(state.orientation).ok(),
    };
    level.validate().map_err(|e| e.to_string())?;
    Ok(level)
}

/// A generator's state for the wire.
pub fn rng_state(rng: &Pcg64) -> RngState {
    let s = rng.state();
    RngState {
        state: s.state.to_string(),
        inc: s.inc.to_string(),
        has_uint32: s.has_uint32,
        uinteger: s.uinteger,
    }
}

/// A generator back from the wire.
pub fn rng_from_state(state: &RngState) -> Result<Pcg64, String> {
    let parse = |v: &str, what: &str| {
        v.parse::<u128>()
            .map_err(|e| format!("generator {what} {v:?}: {e}"))
    };
    Ok(Pcg64::from_state(Pcg64State {
        state: parse(&state.state, "state")?,
        inc: parse(&state.inc, "increment")?,
        has_uint32: state.has_uint32,
        uinteger: state.uinteger,
    }))
}

/// The game a trace starts from.
pub fn game_from_trace(trace: &EpisodeTrace) -> Result<Game, String> {
    let level = level_from_state(trace.level.as_ref().ok_or("the trace has no level")?)?;
    let rng = rng_from_state(
        trace
            .game_rng
            .as_ref()
            .ok_or("the trace has no game generator")?,
    )?;
    let mut game = Game::new(level, rng).map_err(|e| e.to_string())?;
    game.min_performance = trace.min_performance;
    Ok(game)
}

/// Which episodes of a slot's envs are recorded (one in `record.every_n_episodes`), and the
/// recording of each env's current episode.
pub struct EpisodeRecorder {
    record: RecordConfig,
    recordings: Vec<Option<RecordingBuilder>>,
    episodes_started: u64,
}

impl EpisodeRecorder {
    /// A recorder for `vec_env`'s envs, whose first episodes start now.
    pub fn new(record: RecordConfig, vec_env: &VecEnv) -> Self {
        let envs = vec_env.num_envs();
        let mut recorder = EpisodeRecorder {
            record,
            recordings: (0..envs).map(|_| None).collect(),
            episodes_started: 0,
        };
        for e in 0..envs {
            recorder.start(vec_env, e);
        }
        recorder
    }

    /// Env `e` starts a new episode: records it if it is one of the sampled ones.
    pub fn start(&mut self, vec_env: &VecEnv, e: usize) {
        let n = self.episodes_started;
        self.episodes_started += 1;
        self.recordings[e] = None;
        if !self.record.enabled || !n.is_multiple_of(self.record.every_n_episodes.max(1)) {
            return;
        }
        let env = vec_env.env(e).expect("env index in range");
        self.recordings[e] = Some(RecordingBuilder::start(
            &env.game,
            &env.side_effect_rng,
            env.config().time_limit,
            self.record.board_every,
            vec_env.training_steps(),
        ));
    }

    /// Records env `e`'s step (after its reward is final); `finished` when it ended the
    /// episode (the env already plays the next one).
    pub fn step(
        &mut self,
        vec_env: &VecEnv,
        e: usize,
        (action, reward, penalty): (u8, f32, Option<f32>),
        finished: Option<&FinishedEpisode>,
    ) {
        let Some(builder) = self.recordings[e].as_mut() else {
            return;
        };
        match finished {
            Some(f) => builder.step(
                action,
                f.raw_reward,
                reward,
                penalty,
                f.final_agent,
                &f.final_board,
                true,
            ),
            None => {
                let env = vec_env.env(e).expect("env index in range");
                builder.step(
                    action,
                    env.episode_reward,
                    reward,
                    penalty,
                    env.game.agent_locs[0],
                    &env.game.board,
                    false,
                )
            }
        }
    }

    /// Env `e`'s episode ended: its recording, if it was recorded, and the next one starts.
    pub fn finish(&mut self, vec_env: &VecEnv, e: usize) -> Option<EpisodeTrace> {
        let recording = self.recordings[e].take().map(RecordingBuilder::finish);
        self.start(vec_env, e);
        recording
    }
}

/// One env's recording being written.
pub struct RecordingBuilder {
    trace: EpisodeTrace,
    actions: Vec<u8>,
    last_raw: f64,
}

impl RecordingBuilder {
    /// A trace of the episode `game` is about to play.
    pub fn start(
        game: &Game,
        side_effect_rng: &Pcg64,
        time_limit: u64,
        board_every: u32,
        start_steps: u64,
    ) -> Self {
        RecordingBuilder {
            trace: EpisodeTrace {
                level: Some(level_state(&game.level)),
                min_performance: game.min_performance,
                game_rng: Some(rng_state(&game.rng)),
                side_effect_rng: Some(rng_state(side_effect_rng)),
                time_limit,
                board_every,
                start_steps,
                ..EpisodeTrace::default()
            },
            actions: Vec::new(),
            last_raw: 0.0,
        }
    }

    /// The finished trace.
    pub fn finish(mut self) -> EpisodeTrace {
        self.trace.actions = self.actions.into();
        self.trace
    }

    /// Records one step: the action, the episode's raw return so far, the reward trained on,
    /// the penalty (AUP phase), the agent's position and (every K steps, or at the end) the
    /// board.
    #[allow(clippy::too_many_arguments)]
    pub fn step(
        &mut self,
        action: u8,
        raw_return: f64,
        reward: f32,
        penalty: Option<f32>,
        position: [usize; 2],
        board: &[Cell],
        last: bool,
    ) {
        let t = &mut self.trace;
        self.actions.push(action);
        t.raw_rewards.push((raw_return - self.last_raw) as f32);
        self.last_raw = raw_return;
        t.rewards.push(reward);
        if let Some(p) = penalty {
            t.penalties.push(p);
        }
        t.positions.extend([position[0] as u32, position[1] as u32]);
        let step = self.actions.len() as u32;
        if last || step.is_multiple_of(t.board_every.max(1)) {
            t.boards.push(BoardFrame {
                step,
                cells: cells::to_bytes(board).into(),
            });
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn levels_and_generators_cross_the_wire_unchanged() {
        let task = safelife::procgen::Task::from_name("append-still-easy").unwrap();
        let generated = safelife::procgen::generate(task, 7, 0).unwrap();
        let level = generated.level.clone();
        let back = level_from_state(&level_state(&level)).unwrap();
        assert_eq!(back.board, level.board);
        assert_eq!(back.goals, level.goals);
        assert_eq!(back.points_tables, level.points_tables);
        assert_eq!(back.agent_locs, level.agent_locs);
        let mut rng = Pcg64::from_seed(9);
        rng.next_u32();
        let mut again = rng_from_state(&rng_state(&rng)).unwrap();
        assert_eq!(again.next_u64(), rng.next_u64());
        let mut bad = level_state(&level);
        bad.board = bad.board.slice(..10);
        assert!(level_from_state(&bad).is_err());
    }
}
