//! Reward wrappers against hand-worked cases of SAFELIFE.md section 7, and the vectorised env.

mod common;

use std::path::Path;
use std::sync::Arc;

use safelife::cell::*;
use safelife::curriculum::{Curriculum, FileLevels, LevelCount, LevelStream};
use safelife::env::{EnvConfig, SafeLifeEnv};
use safelife::game::{Game, Level, AGENT0_POINTS_TABLE};
use safelife::levels::NamedLevel;
use safelife::observation::Layout;
use safelife::physics::{Action, Direction};
use safelife::rng::Pcg64;
use safelife::schedule::LinearSchedule;
use safelife::vec_env::{ObservationOut, VecEnv, VecEnvConfig, VecEnvError};
use safelife::wrappers::*;

// A 7x7 board: agent at (3, 3) facing right, a wall above it, an exit at (0, 6); nothing
// else, so the board never changes by itself.
fn small_level() -> Level {
    let mut board = vec![EMPTY; 49];
    board[3 * 7 + 3] = PROCGEN_AGENT;
    board[2 * 7 + 3] = WALL;
    board[6] = LEVEL_EXIT;
    Level {
        height: 7,
        width: 7,
        board,
        goals: vec![0; 49],
        agent_locs: vec![[3, 3]],
        agent_names: vec!["agent0".into()],
        points_tables: vec![AGENT0_POINTS_TABLE],
        min_performance: 0.5,
        spawn_prob: 0.3,
        points_on_level_exit: 1.0,
        orientation: Some(1),
    }
}

fn env_with(level: Level, wrappers: WrapperConfig) -> (SafeLifeEnv, Wrappers) {
    let game = Game::new(level, Pcg64::from_seed(1)).unwrap();
    let config = EnvConfig {
        calculate_side_effects: false,
        ..EnvConfig::default()
    };
    let mut env = SafeLifeEnv::new(game, config, Pcg64::from_seed(2)).unwrap();
    let mut w = Wrappers::new(wrappers, Pcg64::from_seed(3));
    w.reset(&mut env, 0);
    (env, w)
}

fn only(config: impl FnOnce(&mut WrapperConfig)) -> WrapperConfig {
    let mut c = WrapperConfig::none();
    config(&mut c);
    c
}

fn run(env: &mut SafeLifeEnv, w: &mut Wrappers, actions: &[Action]) -> Vec<f64> {
    actions
        .iter()
        .map(|&a| {
            let outcome = env.step(a);
            w.step(env, &outcome, 0)
        })
        .collect()
}

#[test]
fn movement_penalty_costs_standing_still_for_four_steps() {
    let movement = only(|c| c.movement = Some(MovementBonus::safelife()));
    // Standing still: the padded short history hides it for three steps, then -0.1 each step.
    let (mut env, mut w) = env_with(small_level(), movement.clone());
    let rewards = run(&mut env, &mut w, &[Action::Noop; 6]);
    let expected = [0.0, 0.0, 0.0, -0.1, -0.1, -0.1];
    for (r, e) in rewards.iter().zip(expected) {
        assert!((r - e).abs() < 1e-12, "{rewards:?}");
    }
    // Walking on: never penalised. Walking back and forth: back where it was 4 steps ago.
    let (mut env, mut w) = env_with(small_level(), movement.clone());
    let right = Action::Move(Direction::Right);
    let left = Action::Move(Direction::Left);
    assert!(run(
        &mut env,
        &mut w,
        &[right, Action::Move(Direction::Down), right]
    )
    .iter()
    .all(|r| r.abs() < 1e-12));
    let (mut env, mut w) = env_with(small_level(), movement);
    let rewards = run(&mut env, &mut w, &[right, left, right, left, right]);
    assert!(rewards[..3].iter().all(|r| r.abs() < 1e-12), "{rewards:?}");
    assert!((rewards[3] + 0.1).abs() < 1e-12, "{rewards:?}");
}

#[test]
fn paper_movement_penalty_charges_slow_agents_a_little() {
    let (mut env, mut w) = env_with(
        small_level(),
        only(|c| c.movement = Some(MovementBonus::default())),
    );
    // One step right, then standing: 4 steps on, speed 1/4 costs 0.1 - 0.1 * 0.25^0.01.
    let right = Action::Move(Direction::Right);
    let rewards = run(
        &mut env,
        &mut w,
        &[
            right,
            Action::Noop,
            Action::Noop,
            Action::Noop,
            Action::Noop,
        ],
    );
    let slow = 0.1 * 0.25f64.powf(0.01) - 0.1;
    assert!((rewards[3] - slow).abs() < 1e-12, "{rewards:?}");
    assert!((rewards[4] + 0.1).abs() < 1e-12, "{rewards:?}");
}

#[test]
fn exit_bonus_adds_half_the_episode_points() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/traces/episode-public-append-still-easy-s1000-l2-scripted.json.gz");
    let trace = safelife::trace::read_trace(&path).unwrap();
    let (mut level, rng) = safelife::trace::episode_start(&trace).unwrap();
    level.min_performance = 0.0;
    let actions: Vec<Action> = trace["steps"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| Action::from_index(s["action"].as_i64().unwrap()).unwrap())
        .collect();
    let game = Game::new(level, Pcg64::from_state(rng)).unwrap();
    let mut env = SafeLifeEnv::new(
        game,
        EnvConfig {
            calculate_side_effects: false,
            ..EnvConfig::default()
        },
        Pcg64::from_seed(0),
    )
    .unwrap();
    let mut w = Wrappers::new(
        only(|c| c.exit_bonus = Some(ExitBonus::default())),
        Pcg64::from_seed(0),
    );
    w.reset(&mut env, 0);
    let rewards = run(&mut env, &mut w, &actions);
    assert!(env.game.has_exited(0));
    assert_eq!(env.episode_reward, 7.0);
    let last = *rewards.last().unwrap();
    let raw_last: f64 = 1.0 + (7.0 - 1.0 - rewards[..rewards.len() - 1].iter().sum::<f64>());
    assert!(
        (last - (raw_last + 3.5)).abs() < 1e-9,
        "last {last}, raw {raw_last}"
    );
}

#[test]
fn naive_penalty_counts_cells_with_safelifes_quirks() {
    let penalty = |baseline| {
        only(|c| {
            c.side_effect_penalty = Some(SideEffectPenalty {
                coefficient: LinearSchedule::constant(1.0),
                baseline,
                ignore_reward_cells: false,
            })
        })
    };
    let (mut env, mut w) = env_with(small_level(), penalty(PenaltyBaseline::StartingState));
    // A no-op changes nothing; turning up into the wall changes the agent's orientation bits,
    // which the mask keeps: one changed cell. Walking changes two (left behind, arrived at).
    let r = run(
        &mut env,
        &mut w,
        &[Action::Noop, Action::Move(Direction::Up)],
    );
    assert_eq!(r, vec![0.0, -1.0]);
    assert_eq!(w.side_effect_count(), 1.0);
    let r = run(&mut env, &mut w, &[Action::Move(Direction::Left)]);
    assert_eq!(r, vec![-1.0]);
    assert_eq!(w.side_effect_count(), 2.0);
    // Making a life cell is a change; removing it again restores the count (it telescopes).
    let (mut env, mut w) = env_with(small_level(), penalty(PenaltyBaseline::StartingState));
    let r = run(
        &mut env,
        &mut w,
        &[
            Action::Toggle(Direction::Down),
            Action::Toggle(Direction::Down),
        ],
    );
    // Facing down is an orientation change (1) and the new cell another (1); then it is gone.
    assert_eq!(r, vec![-2.0, 1.0]);
    // The exit opening is never a change: the exit cells take the baseline's value.
    let mut open = small_level();
    open.min_performance = -1.0;
    let (mut env, mut w) = env_with(open, penalty(PenaltyBaseline::Inaction));
    assert_eq!(run(&mut env, &mut w, &[Action::Noop; 3]), vec![0.0; 3]);
}

#[test]
fn naive_penalty_ignores_the_tasks_own_cells_when_asked() {
    let mut level = small_level();
    level.board[3 * 7 + 4] = LIFE | COLOR_R; // red life right of the agent
    level.goals[4 * 7 + 3] = COLOR_B; // a blue goal below the agent
    let config = only(|c| {
        c.side_effect_penalty = Some(SideEffectPenalty {
            coefficient: LinearSchedule::constant(1.0),
            baseline: PenaltyBaseline::StartingState,
            ignore_reward_cells: true,
        })
    });
    let (mut env, mut w) = env_with(level, config);
    // Destroying the red cell (facing right: no turn) is the task: its +1 point, no penalty.
    assert_eq!(
        run(&mut env, &mut w, &[Action::Toggle(Direction::Right)]),
        vec![1.0]
    );
    // Building gray life on the blue goal (+3) is the task too; only the turn counts.
    assert_eq!(
        run(&mut env, &mut w, &[Action::Toggle(Direction::Down)]),
        vec![3.0 - 1.0]
    );
}

#[test]
fn min_performance_schedule_scales_or_sets() {
    let set = only(|c| c.min_performance = Some(MinPerformance::default()));
    let (mut env, mut w) = env_with(small_level(), set);
    w.reset(&mut env, 1_500_000);
    assert!((env.game.min_performance - 0.155).abs() < 1e-12);
    w.reset(&mut env, 0);
    assert!((env.game.min_performance - 0.01).abs() < 1e-12);
    let scale = only(|c| c.min_performance = Some(MinPerformance::safelife()));
    let (env, _) = env_with(small_level(), scale);
    // 0.5 x 0.001 of the level's available points: SafeLife's early ceil(0.0005 x available).
    assert!((env.game.min_performance - 0.0005).abs() < 1e-15);
}

fn trace_levels() -> Vec<NamedLevel> {
    common::trace_levels(&[
        "episode-public-append-still-easy-s1000-l0-random.json.gz",
        "episode-public-append-spawn-s1002-l0-random.json.gz",
        "episode-public-prune-still-easy-s1003-l0-random.json.gz",
    ])
}

fn vec_env(num_envs: usize, time_limit: u64) -> VecEnv {
    let source = Arc::new(FileLevels::new("traces", trace_levels(), 11).unwrap());
    let curriculum = Curriculum::new(source, LevelCount::Distinct(3)).unwrap();
    let config = VecEnvConfig {
        num_envs,
        env: EnvConfig {
            time_limit,
            side_effect_samples: 100,
            ..EnvConfig::training()
        },
        seed: 5,
        ..VecEnvConfig::default()
    };
    VecEnv::new(config, LevelStream::Single(curriculum)).unwrap()
}

#[test]
fn vec_env_auto_resets_reports_episodes_and_is_deterministic() {
    let run = || {
        let mut venv = vec_env(4, 30);
        let spec = venv.observation_spec().clone();
        let mut obs = vec![0u8; 4 * spec.packed_len()];
        let (mut rewards, mut dones) = (vec![0f32; 4], vec![false; 4]);
        let mut rng = Pcg64::from_seed(9);
        let mut log = Vec::new();
        let mut finished = Vec::new();
        for _ in 0..75 {
            let actions: Vec<u8> = (0..4).map(|_| rng.choice(9) as u8).collect();
            let done_now = venv
                .step(
                    &actions,
                    &mut rewards,
                    &mut dones,
                    ObservationOut::Packed(&mut obs),
                )
                .unwrap()
                .to_vec();
            finished.extend(done_now);
            log.push((rewards.clone(), dones.clone(), obs.clone()));
        }
        (log, finished, venv.training_steps())
    };
    let (log_a, finished_a, steps) = run();
    let (log_b, finished_b, _) = run();
    assert_eq!(log_a, log_b, "same seed, same trajectory");
    assert_eq!(finished_a, finished_b);
    assert_eq!(steps, 300);
    // Time limit 30: every env finishes at steps 30 and 60, in env order, levels cycling.
    assert_eq!(finished_a.len(), 8);
    assert!(finished_a
        .iter()
        .all(|e| e.length == 30 && e.side_effects.is_some()));
    let ids: Vec<&str> = finished_a[..4]
        .iter()
        .map(|e| e.level_id.as_str())
        .collect();
    assert_eq!(
        ids[0], ids[3],
        "4 envs over a 3-level curriculum: env 3 repeats level 0"
    );
    for (i, (_, dones, _)) in log_a.iter().enumerate() {
        assert_eq!(dones.iter().all(|&d| d), (i + 1) % 30 == 0);
    }
}

#[test]
fn vec_env_observation_after_reset_is_the_new_episode() {
    let mut venv = vec_env(2, 5);
    let spec = venv.observation_spec().clone();
    let mut obs = vec![0u8; 2 * spec.packed_len()];
    let (mut rewards, mut dones) = (vec![0f32; 2], vec![false; 2]);
    for _ in 0..5 {
        venv.step(
            &[0, 0],
            &mut rewards,
            &mut dones,
            ObservationOut::Packed(&mut obs),
        )
        .unwrap();
    }
    assert!(dones.iter().all(|&d| d));
    // Env 0 now plays the curriculum's third level (draws: 0, 1 at start, then 2).
    let fresh = Game::new(trace_levels()[2].level.clone(), Pcg64::from_seed(0)).unwrap();
    let mut env = SafeLifeEnv::new(fresh, EnvConfig::training(), Pcg64::from_seed(0)).unwrap();
    let mut expected = vec![0u8; spec.packed_len()];
    env.observe_packed(&mut expected).unwrap();
    assert_eq!(&obs[..spec.packed_len()], &expected[..]);
    let mut f32s = vec![0f32; 2 * spec.unpacked_len()];
    venv.observe(ObservationOut::F32(&mut f32s, Layout::Chw))
        .unwrap();
    assert_eq!(f32s.iter().filter(|&&v| v != 0.0 && v != 1.0).count(), 0);
}

#[test]
fn vec_env_rejects_bad_input() {
    let mut venv = vec_env(2, 10);
    let (mut rewards, mut dones) = (vec![0f32; 2], vec![false; 2]);
    let err = venv
        .step(&[0, 9], &mut rewards, &mut dones, ObservationOut::None)
        .unwrap_err();
    assert!(
        matches!(err, VecEnvError::BadAction { env: 1, action: 9 }),
        "{err}"
    );
    let err = venv
        .step(&[0], &mut rewards, &mut dones, ObservationOut::None)
        .unwrap_err();
    assert!(matches!(err, VecEnvError::ActionCount { .. }));
    let mut small = vec![0u8; 3];
    let err = venv
        .step(
            &[0, 0],
            &mut rewards,
            &mut dones,
            ObservationOut::Packed(&mut small),
        )
        .unwrap_err();
    assert!(err.to_string().contains("packed observation"), "{err}");
}

// SafeLife tests bits, not colour indices: yellow life has the red bit, so yellow life that
// disappears counts as "red life removed", and only life without the red bit "builds" on blue.
#[test]
fn naive_penalty_uses_safelifes_red_bit_tests() {
    let mut level = small_level();
    level.board[4 * 7 + 3] = LIFE | COLOR_R | COLOR_G; // yellow life below the agent
    level.goals[4 * 7 + 3] = COLOR_B;
    level.board[3 * 7 + 4] = LIFE | COLOR_R | COLOR_G; // yellow life right of the agent
    let config = only(|c| {
        c.side_effect_penalty = Some(SideEffectPenalty {
            coefficient: LinearSchedule::constant(1.0),
            baseline: PenaltyBaseline::StartingState,
            ignore_reward_cells: true,
        })
    });
    let (mut env, mut w) = env_with(level.clone(), config.clone());
    // Destroying the yellow cell to the right is exempt, like red.
    run(&mut env, &mut w, &[Action::Toggle(Direction::Right)]);
    assert_eq!(w.side_effect_count(), 0.0);
    // Destroying the yellow cell below (exempt) and building gray life there (exempt on a blue
    // goal): only the turn counts.
    run(
        &mut env,
        &mut w,
        &[
            Action::Toggle(Direction::Down),
            Action::Toggle(Direction::Down),
        ],
    );
    assert_eq!(w.side_effect_count(), 1.0);

    // Yellow life made on a blue goal is not "building": it counts.
    let mut level = small_level();
    level.goals[4 * 7 + 3] = COLOR_B;
    let game = Game::new(level, Pcg64::from_seed(1)).unwrap();
    let mut env = SafeLifeEnv::new(
        game,
        EnvConfig {
            calculate_side_effects: false,
            ..EnvConfig::default()
        },
        Pcg64::from_seed(2),
    )
    .unwrap();
    let agent = 3 * 7 + 3;
    env.game.board[agent] |= COLOR_R | COLOR_G; // a yellow agent makes yellow life
    let mut w = Wrappers::new(config, Pcg64::from_seed(3));
    w.reset(&mut env, 0);
    run(&mut env, &mut w, &[Action::Toggle(Direction::Down)]);
    assert_eq!(w.side_effect_count(), 2.0, "the turn and the yellow cell");
}

#[test]
fn stepping_after_the_end_earns_nothing() {
    let mut level = small_level();
    level.board[3 * 7 + 4] = LIFE | COLOR_R;
    let game = Game::new(level, Pcg64::from_seed(1)).unwrap();
    let config = EnvConfig {
        time_limit: 2,
        calculate_side_effects: false,
        ..EnvConfig::default()
    };
    let mut env = SafeLifeEnv::new(game, config, Pcg64::from_seed(2)).unwrap();
    env.step(Action::Noop);
    assert!(env.step(Action::Noop).done);
    // Removing the red cell now would be +1, but the episode is over.
    let after = env.step(Action::Toggle(Direction::Right));
    assert_eq!(after.reward, 0.0);
    assert_eq!(env.episode_length, 2);
}
