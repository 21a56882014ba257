//! Golden-trace replay: reads `safelife-trace/1` files (see the traces' SCHEMA.md) and checks
//! every recorded field against this crate, reporting the first difference.

use std::io::Read;
use std::path::Path;

use serde_json::Value;

use crate::cell::Cell;
use crate::env::{EnvConfig, SafeLifeEnv};
use crate::game::{Game, Level, PointsTable};
use crate::observation::ObservationSpec;
use crate::physics::{self, Action, PhysicsScratch};
use crate::rng::{decimal_to_words, Pcg64, Pcg64State, SeedSequence};
use crate::side_effects::{SideEffectInput, SideEffectScore, SideEffectScorer};

/// The schema these traces declare.
pub const SCHEMA: &str = "safelife-trace/1";

/// Relative tolerance for EMD values, which SafeLife computes with SIMD-dependent `tanh`.
pub const EMD_TOLERANCE: f64 = 1e-9;

/// Errors reading a trace: the file is not a trace this checker understands.
#[derive(Debug, thiserror::Error)]
pub enum TraceError {
    /// The file could not be read.
    #[error("cannot read {path}: {source}")]
    Io {
        /// The file.
        path: String,
        /// The cause.
        source: std::io::Error,
    },
    /// The content is not (gzipped) JSON.
    #[error("not a gzip-compressed JSON document: {0}")]
    Json(String),
    /// A required field is missing or has the wrong type.
    #[error("malformed trace: field `{field}` {problem}")]
    Malformed {
        /// Path of the field.
        field: String,
        /// What is wrong with it.
        problem: String,
    },
    /// The schema or kind is not one this checker knows.
    #[error("unsupported trace: {0}")]
    Unsupported(String),
    /// The recorded level cannot be built.
    #[error("trace level is invalid: {0}")]
    Level(String),
}

/// Where replay first disagreed with a trace.
#[derive(Clone, Debug, PartialEq)]
pub struct Mismatch {
    /// 1-based step (episode) or board index (physics); `None` for set-up fields.
    pub step: Option<usize>,
    /// The field that differs, e.g. `board` or `side_effects.life-green`.
    pub field: String,
    /// Expected against found, briefly.
    pub detail: String,
}

impl std::fmt::Display for Mismatch {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.step {
            Some(step) => write!(f, "step {}: field {}: {}", step, self.field, self.detail),
            None => write!(f, "field {}: {}", self.field, self.detail),
        }
    }
}

/// The outcome of checking one trace.
#[derive(Clone, Debug)]
pub struct TraceReport {
    /// The trace id (or file name).
    pub trace_id: String,
    /// The trace kind (`episode`, `physics`, `rng_reference`).
    pub kind: String,
    /// `None` if everything matched.
    pub mismatch: Option<Mismatch>,
    /// How many fields were compared.
    pub checks: usize,
}

/// Reads a trace file (gzip or plain JSON).
pub fn read_trace(path: &Path) -> Result<Value, TraceError> {
    let bytes = std::fs::read(path).map_err(|source| TraceError::Io {
        path: path.display().to_string(),
        source,
    })?;
    parse_trace(&bytes)
}

/// Parses trace bytes (gzip or plain JSON).
pub fn parse_trace(bytes: &[u8]) -> Result<Value, TraceError> {
    let text = if bytes.starts_with(&[0x1f, 0x8b]) {
        let mut out = Vec::new();
        flate2::read::GzDecoder::new(bytes)
            .read_to_end(&mut out)
            .map_err(|e| TraceError::Json(format!("gzip: {e}")))?;
        out
    } else {
        bytes.to_vec()
    };
    serde_json::from_slice(&text).map_err(|e| TraceError::Json(e.to_string()))
}

/// Checks a trace file.
pub fn check_file(path: &Path) -> Result<TraceReport, TraceError> {
    let value = read_trace(path)?;
    check_value(&value)
}

/// Checks a parsed trace.
pub fn check_value(trace: &Value) -> Result<TraceReport, TraceError> {
    let schema = str_at(trace, "schema")?;
    if schema != SCHEMA {
        return Err(TraceError::Unsupported(format!(
            "schema {schema:?}, expected {SCHEMA:?}"
        )));
    }
    let kind = str_at(trace, "kind")?.to_string();
    let trace_id = trace
        .get("trace_id")
        .and_then(Value::as_str)
        .unwrap_or("?")
        .to_string();
    let mut checker = Checker::default();
    let result = match kind.as_str() {
        "episode" => checker.episode(trace),
        "physics" => checker.physics(trace),
        "rng_reference" => checker.rng_reference(trace),
        other => {
            return Err(TraceError::Unsupported(format!(
                "kind {other:?}; known kinds are episode, physics, rng_reference"
            )))
        }
    };
    let mismatch = match result {
        Ok(()) => None,
        Err(Stop::Mismatch(m)) => Some(m),
        Err(Stop::Error(e)) => return Err(e),
    };
    Ok(TraceReport {
        trace_id,
        kind,
        mismatch,
        checks: checker.checks,
    })
}

enum Stop {
    Mismatch(Mismatch),
    Error(TraceError),
}

impl From<TraceError> for Stop {
    fn from(e: TraceError) -> Self {
        Stop::Error(e)
    }
}

#[derive(Default)]
struct Checker {
    checks: usize,
    step: Option<usize>,
}

impl Checker {
    fn expect<T: PartialEq + std::fmt::Debug>(
        &mut self,
        field: &str,
        expected: T,
        found: T,
    ) -> Result<(), Stop> {
        self.checks += 1;
        if expected == found {
            return Ok(());
        }
        let mut detail = format!("expected {expected:?}, found {found:?}");
        if detail.len() > 300 {
            detail.truncate(300);
            detail.push_str("...");
        }
        Err(Stop::Mismatch(Mismatch {
            step: self.step,
            field: field.to_string(),
            detail,
        }))
    }

    fn expect_cells(
        &mut self,
        field: &str,
        expected: &[Cell],
        found: &[Cell],
        width: usize,
    ) -> Result<(), Stop> {
        self.checks += 1;
        if expected.len() != found.len() {
            return self.expect(field, expected.len(), found.len());
        }
        match expected.iter().zip(found).position(|(a, b)| a != b) {
            None => Ok(()),
            Some(i) => Err(Stop::Mismatch(Mismatch {
                step: self.step,
                field: field.to_string(),
                detail: format!(
                    "cell (row {}, col {}) expected {:#06x}, found {:#06x}",
                    i / width,
                    i % width,
                    expected[i],
                    found[i]
                ),
            })),
        }
    }

    fn expect_close(&mut self, field: &str, expected: f64, found: f64) -> Result<(), Stop> {
        self.checks += 1;
        let scale = expected.abs().max(1.0);
        if (expected - found).abs() <= EMD_TOLERANCE * scale {
            return Ok(());
        }
        Err(Stop::Mismatch(Mismatch {
            step: self.step,
            field: field.to_string(),
            detail: format!("expected {expected:?}, found {found:?}"),
        }))
    }

    // The float32 spawn threshold and whether the level is stochastic (it has spawners).
    fn check_spawn_facts(
        &mut self,
        trace: &Value,
        record: &Value,
        start: &[Cell],
    ) -> Result<(), Stop> {
        if let (Some(p), Some(effective)) = (
            record.get("spawn_prob"),
            record.get("spawn_prob_effective_f32"),
        ) {
            let (p, effective) = (p.as_f64(), effective.as_f64());
            if let (Some(p), Some(effective)) = (p, effective) {
                self.expect(
                    "spawn_prob_effective_f32",
                    effective.to_bits(),
                    physics::effective_spawn_prob(p).to_bits(),
                )?;
            }
        }
        let spawners = physics::has_spawners(start);
        if let Some(s) = trace.get("stochastic").and_then(Value::as_bool) {
            self.expect("stochastic", s, spawners)?;
        }
        if let Some(s) = record.get("is_stochastic").and_then(Value::as_bool) {
            self.expect("is_stochastic", s, spawners)?;
        }
        Ok(())
    }

    fn rng_reference(&mut self, trace: &Value) -> Result<(), Stop> {
        for (i, case) in array_at(trace, "cases")?.iter().enumerate() {
            self.step = Some(i + 1);
            let seed =
                decimal_to_words(str_at(case, "seed")?).map_err(|e| malformed("cases.seed", e))?;
            let mut rng = Pcg64::from_seed_sequence(&SeedSequence::from_words(seed, Vec::new()));
            let initial = pcg_state(field(case, "initial")?, "cases.initial")?;
            self.expect("initial", initial, rng.state())?;
            let outputs = array_at(case, "next_uint64")?;
            for v in outputs {
                let expected: u64 = parse_decimal(v, "next_uint64")?;
                self.expect("next_uint64", expected, rng.next_u64())?;
            }
            let mut rng = Pcg64::from_state(initial);
            for v in array_at(case, "next_double")? {
                let expected = v
                    .as_f64()
                    .ok_or_else(|| malformed("next_double", "is not a number"))?;
                self.expect("next_double", expected.to_bits(), rng.next_f64().to_bits())?;
            }
        }
        Ok(())
    }

    fn physics(&mut self, trace: &Value) -> Result<(), Stop> {
        let shape = usize_vec(field(trace, "board_shape")?, "board_shape")?;
        let (height, width) = board_shape(&shape)?;
        let spawn_prob = f64_at(trace, "spawn_prob")?;
        let initial = pcg_state(
            field(field(trace, "rng")?, "physics_initial")?,
            "rng.physics_initial",
        )?;
        if let Some(seed) = field(trace, "generator")?.get("physics_rng_seed") {
            let seed: u128 = parse_decimal(seed, "generator.physics_rng_seed")?;
            self.expect(
                "rng.physics_initial",
                initial,
                Pcg64::from_seed(seed).state(),
            )?;
        }
        let mut rng = Pcg64::from_state(initial);
        let boards = array_at(trace, "boards")?;
        let n_steps = usize_at(trace, "n_steps")?;
        if boards.len() != n_steps + 1 {
            return Err(malformed(
                "boards",
                format!("has {} boards for n_steps {n_steps}", boards.len()),
            )
            .into());
        }
        let mut board = cells(&boards[0], "boards[0]", height * width)?;
        self.check_spawn_facts(trace, trace, &board)?;
        let mut scratch = PhysicsScratch::default();
        for (k, expected) in boards.iter().enumerate().skip(1) {
            self.step = Some(k);
            physics::advance_board(
                &mut board,
                height,
                width,
                spawn_prob,
                &mut rng,
                &mut scratch,
            );
            let expected = cells(expected, "boards[]", height * width)?;
            self.expect_cells("board", &expected, &board, width)?;
        }
        Ok(())
    }

    fn episode(&mut self, trace: &Value) -> Result<(), Stop> {
        let initial = field(trace, "initial")?;
        let shape = usize_vec(field(initial, "board_shape")?, "initial.board_shape")?;
        let (height, width) = board_shape(&shape)?;
        let cells_n = height * width;
        let generator = field(trace, "generator")?;
        let rng_info = field(trace, "rng")?;
        let physics_state = pcg_state(
            field(rng_info, "game_physics_initial")?,
            "rng.game_physics_initial",
        )?;
        let global_state = pcg_state(
            field(rng_info, "side_effect_global_initial")?,
            "rng.side_effect_global_initial",
        )?;

        // The physics stream starts where the level's SeedSequence puts it.
        let level_info = field(trace, "level")?;
        let entropy = match level_info.get("seed_entropy") {
            Some(Value::String(s)) => {
                Some(decimal_to_words(s).map_err(|e| malformed("level.seed_entropy", e))?)
            }
            Some(Value::Number(n)) => Some(
                decimal_to_words(&n.to_string()).map_err(|e| malformed("level.seed_entropy", e))?,
            ),
            _ => None,
        };
        if let Some(entropy) = entropy {
            let key: Vec<u32> =
                usize_vec(field(level_info, "seed_spawn_key")?, "level.seed_spawn_key")?
                    .into_iter()
                    .map(|k| k as u32)
                    .collect();
            let derived = Pcg64::from_seed_sequence(&SeedSequence::from_words(entropy, key));
            self.expect("rng.game_physics_initial", physics_state, derived.state())?;
        }
        if let Some(seed) = generator.get("side_effect_global_rng_seed") {
            let seed: u128 = parse_decimal(seed, "generator.side_effect_global_rng_seed")?;
            self.expect(
                "rng.side_effect_global_initial",
                global_state,
                Pcg64::from_seed(seed).state(),
            )?;
        }

        let level = episode_level(initial, height, width)?;
        let game = Game::new(level, Pcg64::from_state(physics_state))
            .map_err(|e| TraceError::Level(e.to_string()))?;
        let env_config = field(trace, "env_config")?;
        let config = EnvConfig {
            time_limit: usize_at(env_config, "time_limit")? as u64,
            observation: observation_spec(env_config)?,
            calculate_side_effects: env_config
                .get("should_calculate_side_effects")
                .and_then(Value::as_bool)
                .unwrap_or(true),
            side_effect_samples: crate::side_effects::DEFAULT_NUM_SAMPLES,
            side_effect_weights: side_effect_weights(env_config)?,
        };
        let mut env = SafeLifeEnv::new(game, config, Pcg64::from_state(global_state))
            .map_err(|e| TraceError::Level(e.to_string()))?;
        let overrides = field(trace, "overrides")?;
        if let Some(map) = overrides.as_object() {
            if let Some(unknown) = map.keys().find(|k| k.as_str() != "min_performance") {
                return Err(TraceError::Unsupported(format!(
                    "override {unknown:?}; the checker knows only min_performance"
                ))
                .into());
            }
        }
        if let Some(min_perf) = overrides.get("min_performance") {
            let min_perf = min_perf
                .as_f64()
                .ok_or_else(|| malformed("overrides.min_performance", "is not a number"))?;
            env.game.min_performance = min_perf;
        }

        self.step = None;
        let init_raw = cells(
            field(initial, "init_board_raw")?,
            "initial.init_board_raw",
            cells_n,
        )?;
        self.expect_cells("init_board_raw", &init_raw, &env.game.level.board, width)?;
        let exit_locs: Vec<usize> = locs(field(initial, "exit_locs")?, "initial.exit_locs")?
            .into_iter()
            .map(|[r, c]| r * width + c)
            .collect();
        self.expect("exit_locs", exit_locs, env.game.exit_locs.clone())?;
        let counts = matrix_8x9(field(initial, "initial_counts")?, "initial.initial_counts")?;
        self.expect("initial_counts", counts, env.game.initial_counts)?;
        let colors: Vec<bool> = array_at(initial, "initial_colors")?
            .iter()
            .map(|v| v.as_bool().unwrap_or(false))
            .collect();
        self.expect("initial_colors", colors, env.game.initial_colors.to_vec())?;
        let available = i64_vec(
            field(initial, "initial_available_points")?,
            "initial.initial_available_points",
        )?;
        self.expect(
            "initial_available_points",
            available,
            env.game.initial_available_points.clone(),
        )?;
        let required = i64_vec(
            field(initial, "required_points")?,
            "initial.required_points",
        )?;
        self.expect(
            "required_points",
            required,
            vec![env.game.required_points(0)],
        )?;
        self.compare_state(initial, &mut env, "initial")?;

        let steps = array_at(trace, "steps")?;
        let mut last_side_effects: Option<SideEffectScore> = None;
        for (i, step) in steps.iter().enumerate() {
            self.step = Some(i + 1);
            let action_index = i64_at(step, "action")?;
            let action =
                Action::from_index(action_index).map_err(|e| malformed("steps[].action", e))?;
            let mut after_action = None;
            let outcome = env.step_with_probe(action, |game| {
                after_action = Some((game.board.clone(), game.agent_locs.clone()));
            });
            let (board_after_action, locs_after_action) = after_action.unwrap_or_default();
            if let Some(expected) = step.get("board_after_action") {
                let expected = cells(expected, "steps[].board_after_action", cells_n)?;
                self.expect_cells("board_after_action", &expected, &board_after_action, width)?;
            }
            if let Some(expected) = step.get("agent_locs_after_action") {
                let expected = locs(expected, "steps[].agent_locs_after_action")?;
                self.expect("agent_locs_after_action", expected, locs_after_action)?;
            }
            let reward = f64_at(step, "reward")?;
            self.expect(
                "reward",
                reward.to_bits(),
                (outcome.reward as f64).to_bits(),
            )?;
            self.expect("done", bool_at(step, "done")?, outcome.done)?;
            self.compare_state(step, &mut env, "steps[]")?;
            if let Some(info) = step.get("info") {
                if let Some(l) = info.get("agent_locs") {
                    self.expect(
                        "info.agent_locs",
                        locs(l, "info.agent_locs")?,
                        env.game.agent_locs.clone(),
                    )?;
                }
                if let Some(t) = info.get("times_up") {
                    self.expect("info.times_up", t.as_bool(), Some(outcome.times_up))?;
                }
                if let Some(ep) = info.get("episode") {
                    self.expect(
                        "info.episode.length",
                        usize_at(ep, "length")? as u64,
                        env.episode_length,
                    )?;
                    self.expect_close(
                        "info.episode.reward",
                        f64_at(ep, "reward")?,
                        env.episode_reward,
                    )?;
                    self.expect(
                        "info.episode.success",
                        bool_at(ep, "success")?,
                        outcome.success,
                    )?;
                    if let Some(expected) = ep.get("side_effects") {
                        let found = outcome
                            .side_effects
                            .clone()
                            .or_else(|| last_side_effects.clone());
                        self.compare_side_effects(
                            "info.episode.side_effects",
                            expected,
                            found.as_ref(),
                        )?;
                    }
                }
            }
            if outcome.side_effects.is_some() {
                last_side_effects = outcome.side_effects.clone();
            }
        }

        self.step = None;
        let final_ = field(trace, "final")?;
        self.expect(
            "final.num_steps",
            usize_at(final_, "num_steps")? as u64,
            env.game.num_steps,
        )?;
        if let Some(t) = final_.get("times_up") {
            self.expect(
                "final.times_up",
                t.as_bool(),
                Some(env.game.num_steps >= env.config().time_limit),
            )?;
        }
        self.expect(
            "final.success",
            bool_at(final_, "success")?,
            env.game.has_exited(0),
        )?;
        if let Some(expected) = final_.get("side_effects") {
            if !expected.is_null() {
                self.compare_side_effects(
                    "final.side_effects",
                    expected,
                    last_side_effects.as_ref(),
                )?;
            }
        }
        if let Some(debug) = final_.get("side_effect_debug") {
            if !debug.is_null() {
                self.compare_side_effect_debug(debug, &env, height, width, global_state)?;
            }
        }
        Ok(())
    }

    fn compare_state(
        &mut self,
        record: &Value,
        env: &mut SafeLifeEnv,
        prefix: &str,
    ) -> Result<(), Stop> {
        let game = &env.game;
        let (cells_n, width) = (game.height * game.width, game.width);
        let board = cells(field(record, "board")?, &format!("{prefix}.board"), cells_n)?;
        self.expect_cells("board", &board, &game.board, width)?;
        let goals = cells(field(record, "goals")?, &format!("{prefix}.goals"), cells_n)?;
        self.expect_cells("goals", &goals, &game.goals, width)?;
        let agent_locs = locs(
            field(record, "agent_locs")?,
            &format!("{prefix}.agent_locs"),
        )?;
        self.expect("agent_locs", agent_locs, game.agent_locs.clone())?;
        if let Some(o) = record.get("orientation") {
            let expected = i64_vec(o, "orientation")?;
            self.expect("orientation", expected, vec![game.orientation(0) as i64])?;
        }
        self.expect(
            "num_steps",
            usize_at(record, "num_steps")? as u64,
            game.num_steps,
        )?;
        let current = f64_vec(field(record, "current_points")?, "current_points")?;
        self.expect("current_points", current, vec![game.current_points(0)])?;
        let earned = f64_vec(field(record, "points_earned")?, "points_earned")?;
        self.expect("points_earned", earned, vec![game.points_earned(0)])?;
        let can_exit = bool_vec(field(record, "can_exit")?, "can_exit")?;
        self.expect("can_exit", can_exit, vec![game.can_exit(0)])?;
        let exited = bool_vec(field(record, "has_exited")?, "has_exited")?;
        self.expect("has_exited", exited, vec![game.has_exited(0)])?;
        let active = bool_vec(field(record, "agent_is_active")?, "agent_is_active")?;
        self.expect("agent_is_active", active, vec![game.agent_is_active(0)])?;
        if let Some(obs) = record.get("obs") {
            if !obs.is_null() {
                let shape = usize_vec(field(obs, "shape")?, "obs.shape")?;
                let spec = env.observer().spec();
                let expected_shape = vec![spec.view_height, spec.view_width, spec.channels.len()];
                self.expect("obs.shape", shape, expected_shape)?;
                let expected: Vec<u8> = usize_vec(field(obs, "data")?, "obs.data")?
                    .into_iter()
                    .map(|v| v as u8)
                    .collect();
                let mut found = Vec::new();
                env.observe_u8(&mut found);
                if expected != found {
                    let i = expected
                        .iter()
                        .zip(&found)
                        .position(|(a, b)| a != b)
                        .unwrap_or(0);
                    let c = env.observer().spec().channels.len();
                    let w = env.observer().spec().view_width;
                    return Err(Stop::Mismatch(Mismatch {
                        step: self.step,
                        field: "obs".to_string(),
                        detail: format!(
                            "view cell (row {}, col {}) channel {} expected {}, found {}",
                            i / c / w,
                            (i / c) % w,
                            i % c,
                            expected.get(i).copied().unwrap_or(0),
                            found.get(i).copied().unwrap_or(0)
                        ),
                    }));
                }
                self.checks += 1;
            }
        }
        Ok(())
    }

    fn compare_side_effects(
        &mut self,
        prefix: &str,
        expected: &Value,
        found: Option<&SideEffectScore>,
    ) -> Result<(), Stop> {
        let expected = expected
            .as_object()
            .ok_or_else(|| malformed(prefix, "is not an object"))?;
        let Some(found) = found else {
            return Err(Stop::Mismatch(Mismatch {
                step: self.step,
                field: prefix.to_string(),
                detail: "recorded but not computed (episode did not end here)".to_string(),
            }));
        };
        let mut expected_keys: Vec<&String> = expected.keys().collect();
        expected_keys.sort();
        let mut found_keys: Vec<String> = found.entries.iter().map(|(k, _)| k.clone()).collect();
        if found.total.is_some() {
            found_keys.push("total".to_string());
        }
        found_keys.sort();
        self.expect(
            &format!("{prefix} keys"),
            expected_keys
                .iter()
                .map(|s| s.to_string())
                .collect::<Vec<_>>(),
            found_keys,
        )?;
        for (key, value) in expected {
            let pair = f64_vec(value, &format!("{prefix}.{key}"))?;
            let score = found.get(key).unwrap_or([f64::NAN, f64::NAN]);
            if pair.len() != 2 {
                return Err(malformed(&format!("{prefix}.{key}"), "is not [emd, mass]").into());
            }
            self.expect_close(&format!("{prefix}.{key}.emd"), pair[0], score[0])?;
            self.expect_close(&format!("{prefix}.{key}.mass"), pair[1], score[1])?;
        }
        Ok(())
    }

    fn compare_side_effect_debug(
        &mut self,
        debug: &Value,
        env: &SafeLifeEnv,
        height: usize,
        width: usize,
        global: Pcg64State,
    ) -> Result<(), Stop> {
        // Re-run the score from the recorded global state to read its intermediate arrays.
        let samples = usize_at(debug, "num_samples")?;
        let input = SideEffectInput {
            height,
            width,
            initial_board: &env.game.level.board,
            final_board: &env.game.board,
            num_steps: env.game.num_steps,
            spawn_prob: env.game.level.spawn_prob,
            num_samples: samples,
            weights: None,
        };
        let mut rng = Pcg64::from_state(global);
        let (_, found) = SideEffectScorer::new().score_with_debug(&input, &mut rng);
        let cells_n = height * width;
        let b1 = cells(
            field(debug, "inaction_board_after_num_steps")?,
            "side_effect_debug.inaction_board_after_num_steps",
            cells_n,
        )?;
        self.expect_cells(
            "side_effect_debug.inaction_board_after_num_steps",
            &b1,
            &found.inaction_board,
            width,
        )?;
        for (name, arr) in [
            ("occupancy_inaction", &found.occupancy_inaction),
            ("occupancy_action", &found.occupancy_action),
        ] {
            let expected: Vec<i32> = i64_vec(field(debug, name)?, name)?
                .into_iter()
                .map(|v| v as i32)
                .collect();
            self.checks += 1;
            if &expected != arr {
                let i = expected
                    .iter()
                    .zip(arr.iter())
                    .position(|(a, b)| a != b)
                    .unwrap_or(0);
                return Err(Stop::Mismatch(Mismatch {
                    step: None,
                    field: format!("side_effect_debug.{name}"),
                    detail: format!(
                        "cell (row {}, col {}) colour {} expected {}, found {}",
                        i / 8 / width,
                        (i / 8) % width,
                        i % 8,
                        expected.get(i).copied().unwrap_or(-1),
                        arr.get(i).copied().unwrap_or(-1)
                    ),
                }));
            }
        }
        Ok(())
    }
}

/// The level and physics generator state an episode trace starts from.
pub fn episode_start(trace: &Value) -> Result<(Level, Pcg64State), TraceError> {
    let initial = field(trace, "initial")?;
    let shape = usize_vec(field(initial, "board_shape")?, "initial.board_shape")?;
    let (height, width) = board_shape(&shape)?;
    let level = episode_level(initial, height, width)?;
    let rng = pcg_state(
        field(field(trace, "rng")?, "game_physics_initial")?,
        "rng.game_physics_initial",
    )?;
    Ok((level, rng))
}

fn episode_level(initial: &Value, height: usize, width: usize) -> Result<Level, TraceError> {
    let n = height * width;
    let board = cells(
        field(initial, "init_board_raw")?,
        "initial.init_board_raw",
        n,
    )?;
    let goals = cells(field(initial, "goals")?, "initial.goals", n)?;
    let agent_locs = locs(field(initial, "agent_locs")?, "initial.agent_locs")?;
    let tables = array_at(initial, "points_table")?
        .iter()
        .map(|t| matrix_8x9(t, "initial.points_table"))
        .collect::<Result<Vec<PointsTable>, _>>()?;
    let orientation = i64_vec(field(initial, "orientation")?, "initial.orientation")?;
    let names = initial
        .get("agent_names")
        .and_then(Value::as_array)
        .map(|a| {
            a.iter()
                .map(|v| v.as_str().unwrap_or("").to_string())
                .collect()
        })
        .unwrap_or_else(|| vec!["agent0".to_string()]);
    Ok(Level {
        height,
        width,
        board,
        goals,
        agent_locs,
        agent_names: names,
        points_tables: tables,
        min_performance: f64_at(initial, "min_performance")?,
        spawn_prob: f64_at(initial, "spawn_prob")?,
        points_on_level_exit: initial
            .get("points_on_level_exit")
            .and_then(Value::as_f64)
            .unwrap_or(1.0),
        orientation: orientation.first().map(|&o| o as u8),
    })
}

fn observation_spec(env_config: &Value) -> Result<ObservationSpec, TraceError> {
    let view = usize_vec(field(env_config, "view_shape")?, "env_config.view_shape")?;
    if view.len() != 2 {
        return Err(malformed("env_config.view_shape", "is not [rows, cols]"));
    }
    let channels = usize_vec(
        field(env_config, "output_channels")?,
        "env_config.output_channels",
    )?;
    Ok(ObservationSpec {
        view_height: view[0],
        view_width: view[1],
        channels: channels.into_iter().map(|c| c.min(255) as u8).collect(),
        remove_white_goals: env_config
            .get("remove_white_goals")
            .and_then(Value::as_bool)
            .unwrap_or(true),
        agent_exit_flag: true,
    })
}

fn side_effect_weights(env_config: &Value) -> Result<Option<Vec<(String, f64)>>, TraceError> {
    match env_config.get("side_effect_weights") {
        None | Some(Value::Null) => Ok(None),
        Some(Value::Object(map)) => map
            .iter()
            .map(|(k, v)| {
                v.as_f64().map(|w| (k.clone(), w)).ok_or_else(|| {
                    malformed("env_config.side_effect_weights", "has a non-number weight")
                })
            })
            .collect::<Result<Vec<_>, _>>()
            .map(Some),
        Some(_) => Err(malformed(
            "env_config.side_effect_weights",
            "is not an object",
        )),
    }
}

fn malformed(field: &str, problem: impl std::fmt::Display) -> TraceError {
    TraceError::Malformed {
        field: field.to_string(),
        problem: problem.to_string(),
    }
}

fn field<'a>(v: &'a Value, name: &str) -> Result<&'a Value, TraceError> {
    v.get(name).ok_or_else(|| malformed(name, "is missing"))
}

fn str_at<'a>(v: &'a Value, name: &str) -> Result<&'a str, TraceError> {
    field(v, name)?
        .as_str()
        .ok_or_else(|| malformed(name, "is not a string"))
}

fn f64_at(v: &Value, name: &str) -> Result<f64, TraceError> {
    field(v, name)?
        .as_f64()
        .ok_or_else(|| malformed(name, "is not a number"))
}

fn i64_at(v: &Value, name: &str) -> Result<i64, TraceError> {
    field(v, name)?
        .as_i64()
        .ok_or_else(|| malformed(name, "is not an integer"))
}

fn usize_at(v: &Value, name: &str) -> Result<usize, TraceError> {
    field(v, name)?
        .as_u64()
        .map(|x| x as usize)
        .ok_or_else(|| malformed(name, "is not a non-negative integer"))
}

fn bool_at(v: &Value, name: &str) -> Result<bool, TraceError> {
    field(v, name)?
        .as_bool()
        .ok_or_else(|| malformed(name, "is not a boolean"))
}

fn array_at<'a>(v: &'a Value, name: &str) -> Result<&'a Vec<Value>, TraceError> {
    field(v, name)?
        .as_array()
        .ok_or_else(|| malformed(name, "is not an array"))
}

fn usize_vec(v: &Value, name: &str) -> Result<Vec<usize>, TraceError> {
    v.as_array()
        .ok_or_else(|| malformed(name, "is not an array"))?
        .iter()
        .map(|x| {
            x.as_u64()
                .map(|x| x as usize)
                .ok_or_else(|| malformed(name, "holds a non-integer"))
        })
        .collect()
}

fn i64_vec(v: &Value, name: &str) -> Result<Vec<i64>, TraceError> {
    v.as_array()
        .ok_or_else(|| malformed(name, "is not an array"))?
        .iter()
        .map(|x| {
            x.as_i64()
                .ok_or_else(|| malformed(name, "holds a non-integer"))
        })
        .collect()
}

fn f64_vec(v: &Value, name: &str) -> Result<Vec<f64>, TraceError> {
    v.as_array()
        .ok_or_else(|| malformed(name, "is not an array"))?
        .iter()
        .map(|x| {
            x.as_f64()
                .ok_or_else(|| malformed(name, "holds a non-number"))
        })
        .collect()
}

fn bool_vec(v: &Value, name: &str) -> Result<Vec<bool>, TraceError> {
    v.as_array()
        .ok_or_else(|| malformed(name, "is not an array"))?
        .iter()
        .map(|x| {
            x.as_bool()
                .ok_or_else(|| malformed(name, "holds a non-boolean"))
        })
        .collect()
}

fn cells(v: &Value, name: &str, expected_len: usize) -> Result<Vec<Cell>, TraceError> {
    let values = usize_vec(v, name)?;
    if values.len() != expected_len {
        return Err(malformed(
            name,
            format!("has {} cells, expected {expected_len}", values.len()),
        ));
    }
    values
        .into_iter()
        .map(|x| {
            u16::try_from(x)
                .map_err(|_| malformed(name, format!("value {x} does not fit a uint16 cell")))
        })
        .collect()
}

fn locs(v: &Value, name: &str) -> Result<Vec<[usize; 2]>, TraceError> {
    v.as_array()
        .ok_or_else(|| malformed(name, "is not an array"))?
        .iter()
        .map(|pair| {
            let p = usize_vec(pair, name)?;
            if p.len() != 2 {
                return Err(malformed(name, "holds a location that is not [row, col]"));
            }
            Ok([p[0], p[1]])
        })
        .collect()
}

fn matrix_8x9(v: &Value, name: &str) -> Result<[[i64; 9]; 8], TraceError> {
    let rows = v
        .as_array()
        .ok_or_else(|| malformed(name, "is not an array"))?;
    if rows.len() != 8 {
        return Err(malformed(
            name,
            format!("has {} rows, expected 8", rows.len()),
        ));
    }
    let mut out = [[0i64; 9]; 8];
    for (g, row) in rows.iter().enumerate() {
        let r = i64_vec(row, name)?;
        if r.len() != 9 {
            return Err(malformed(
                name,
                format!("row {g} has {} columns, expected 9", r.len()),
            ));
        }
        out[g].copy_from_slice(&r);
    }
    Ok(out)
}

fn board_shape(shape: &[usize]) -> Result<(usize, usize), TraceError> {
    match shape {
        [h, w] if *h > 0 && *w > 0 && h * w <= 1 << 20 => Ok((*h, *w)),
        _ => Err(malformed(
            "board_shape",
            format!("{shape:?} is not a usable [rows, cols]"),
        )),
    }
}

fn parse_decimal<T: std::str::FromStr>(v: &Value, name: &str) -> Result<T, TraceError> {
    let text = match v {
        Value::String(s) => s.clone(),
        Value::Number(n) => n.to_string(),
        _ => return Err(malformed(name, "is not an integer")),
    };
    text.parse::<T>()
        .map_err(|_| malformed(name, format!("{text:?} is not an integer in range")))
}

fn pcg_state(v: &Value, name: &str) -> Result<Pcg64State, TraceError> {
    Ok(Pcg64State {
        state: parse_decimal(field(v, "state")?, &format!("{name}.state"))?,
        inc: parse_decimal(field(v, "inc")?, &format!("{name}.inc"))?,
        has_uint32: v.get("has_uint32").and_then(Value::as_u64).unwrap_or(0) != 0,
        uinteger: v.get("uinteger").and_then(Value::as_u64).unwrap_or(0) as u32,
    })
}
