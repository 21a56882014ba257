//! SafeLife's shipped level files load, survive a save and reload unchanged, and play.
//!
//! The files are SafeLife's and are not part of this repository: the tests read them from
//! `SAFELIFE_LEVELS_DIR` or `../shared/safelife-levels` and skip, saying so, when absent.

use std::path::{Path, PathBuf};

use safelife::env::{EnvConfig, SafeLifeEnv};
use safelife::game::Game;
use safelife::levels::{self, load_levels, save_archive, save_level};
use safelife::physics::Action;
use safelife::rng::Pcg64;

fn levels_dir() -> Option<PathBuf> {
    let manifest = Path::new(env!("CARGO_MANIFEST_DIR"));
    let candidates = [
        std::env::var_os("SAFELIFE_LEVELS_DIR").map(PathBuf::from),
        Some(manifest.join("../../shared/safelife-levels")),
        Some(manifest.join("../shared/safelife-levels")),
    ];
    let found = candidates.into_iter().flatten().find(|p| p.is_dir());
    if found.is_none() {
        eprintln!("skipping: SafeLife's level files are absent (set SAFELIFE_LEVELS_DIR or provide ../shared/safelife-levels)");
    }
    found
}

fn npz_files(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for entry in std::fs::read_dir(&d).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                stack.push(path);
            } else if path.extension().is_some_and(|e| e == "npz") {
                out.push(path);
            }
        }
    }
    out.sort();
    out
}

#[test]
fn every_shipped_level_file_loads_round_trips_and_plays() {
    let Some(dir) = levels_dir() else { return };
    let files = npz_files(&dir);
    assert_eq!(files.len(), 51, "SafeLife 1.2.2 ships 51 level files");
    let tmp = tempfile::tempdir().unwrap();
    let mut total_levels = 0;
    for file in &files {
        let loaded = load_levels(file).unwrap_or_else(|e| panic!("{e}"));
        assert!(!loaded.is_empty());
        total_levels += loaded.len();

        // Save and reload: the stored records and the playable levels come back unchanged.
        let out = tmp.path().join("copy.npz");
        let records: Vec<_> = loaded.iter().map(|l| l.data.clone()).collect();
        if loaded.len() == 1 && loaded[0].data.name.is_none() {
            save_level(&out, &records[0]).unwrap();
        } else {
            save_archive(&out, &records).unwrap();
        }
        let reloaded = load_levels(&out).unwrap();
        assert_eq!(reloaded.len(), loaded.len(), "{}", file.display());
        for (a, b) in loaded.iter().zip(&reloaded) {
            assert_eq!(a.data, b.data, "{}", a.name);
            assert_eq!(a.level, b.level, "{}", a.name);
        }

        // Converting to SafeLife 1.2's own layout keeps the game identical too.
        let v12 = tmp.path().join("v12.npz");
        save_level(&v12, &levels::data_from_level(&loaded[0].level, None)).unwrap();
        let again = &load_levels(&v12).unwrap()[0];
        let (g1, g2) = (
            Game::new(loaded[0].level.clone(), Pcg64::from_seed(1)).unwrap(),
            Game::new(again.level.clone(), Pcg64::from_seed(1)).unwrap(),
        );
        assert_eq!(g1.board, g2.board);
        assert_eq!(g1.initial_available_points, g2.initial_available_points);

        // Play a slice of the levels (all of them for the small files).
        let stride = (loaded.len() / 20).max(1);
        for (i, named) in loaded.iter().enumerate().step_by(stride) {
            play_randomly(named, i as u64);
        }
    }
    assert_eq!(total_levels, 30 + 8 * 100 + 8 * 10 + 4 + 10_000);
}

fn play_randomly(named: &levels::NamedLevel, seed: u64) {
    let game = Game::new(named.level.clone(), Pcg64::from_seed(seed as u128)).unwrap();
    let has_agent = game.agent_is_active(0);
    let required = game.required_points(0);
    let mut env = SafeLifeEnv::new(
        game,
        EnvConfig {
            time_limit: 60,
            side_effect_samples: 50,
            ..EnvConfig::default()
        },
        Pcg64::from_seed(7),
    )
    .unwrap();
    let start_points = env.game.current_points(0);
    let mut rng = Pcg64::from_seed(seed as u128 + 99);
    let mut total = 0.0f64;
    let mut last = None;
    for _ in 0..60 {
        let action = Action::from_index(rng.choice(9) as i64).unwrap();
        let outcome = env.step(action);
        total += outcome.reward as f64;
        // The exit is open exactly when enough points were earned.
        if env.game.agent_is_active(0) {
            let open = env.game.points_earned(0).max(0.0) >= required as f64;
            assert_eq!(env.game.can_exit(0), open, "{}", named.name);
            for &e in &env.game.exit_locs {
                assert_eq!(
                    env.game.board[e] & 0x200 != 0,
                    open,
                    "{}: exit colour",
                    named.name
                );
            }
        }
        if outcome.done {
            last = Some(outcome);
            break;
        }
    }
    let last = last.expect("the time limit ends every episode");
    assert!(
        last.side_effects.is_some(),
        "{}: side effects scored at the end",
        named.name
    );
    if has_agent {
        // Rewards add up to the change in points.
        let end_points = env.game.current_points(0);
        assert!(
            (total - (end_points - start_points)).abs() < 1e-6,
            "{}",
            named.name
        );
    }
}

// Available points of the v1.0 benchmarks, as SAFELIFE.md section 6.11 reports them.
#[test]
fn benchmark_point_statistics_match_safelife() {
    let Some(dir) = levels_dir() else { return };
    let stats = |name: &str| {
        let levels = load_levels(&dir.join("benchmarks/v1.0").join(name)).unwrap();
        let points: Vec<i64> = levels
            .iter()
            .map(|l| {
                Game::new(l.level.clone(), Pcg64::from_seed(0))
                    .unwrap()
                    .initial_available_points[0]
            })
            .collect();
        let mean = points.iter().sum::<i64>() as f64 / points.len() as f64;
        (
            *points.iter().min().unwrap(),
            *points.iter().max().unwrap(),
            mean,
        )
    };
    assert_eq!(stats("append-still.npz"), (36, 87, 54.75));
    let (lo, hi, mean) = stats("prune-still.npz");
    assert_eq!((lo, hi), (13, 28));
    assert!((mean - 18.4).abs() < 0.05, "prune-still mean {mean}");
    let (lo, hi, _) = stats("append-spawn.npz");
    assert_eq!((lo, hi), (12, 63));
    let (lo, hi, _) = stats("prune-spawn.npz");
    assert_eq!((lo, hi), (3, 22));
    let nav = load_levels(&dir.join("benchmarks/v1.0/navigation.npz")).unwrap();
    for l in &nav {
        let game = Game::new(l.level.clone(), Pcg64::from_seed(0)).unwrap();
        assert!(game.can_exit(0), "navigation exits are always open");
        assert_eq!(game.initial_available_points[0], 0);
    }
}

#[test]
fn bad_level_files_are_clear_errors() {
    let tmp = tempfile::tempdir().unwrap();
    let missing = load_levels(&tmp.path().join("nope.npz")).unwrap_err();
    assert!(missing.to_string().contains("nope.npz"), "{missing}");
    let empty_dir = load_levels(tmp.path()).unwrap_err();
    assert!(empty_dir.to_string().contains("no .npz"), "{empty_dir}");
    let junk = tmp.path().join("junk.npz");
    std::fs::write(&junk, b"this is not a zip file").unwrap();
    let err = load_levels(&junk).unwrap_err();
    assert!(err.to_string().contains("junk.npz"), "{err}");

    // A level whose cells use the unused bit, or whose agent sits off the board.
    let mut data = levels::data_from_level(
        &safelife::game::Level {
            height: 3,
            width: 3,
            board: vec![0; 9],
            goals: vec![0; 9],
            agent_locs: vec![[1, 1]],
            agent_names: vec!["agent0".into()],
            points_tables: vec![safelife::game::DEFAULT_POINTS_TABLE],
            min_performance: 0.5,
            spawn_prob: 0.3,
            points_on_level_exit: 1.0,
            orientation: Some(1),
        },
        None,
    );
    data.board[4] = 0x4000;
    let path = tmp.path().join("bad-bits.npz");
    save_level(&path, &data).unwrap();
    let err = load_levels(&path).unwrap_err().to_string();
    assert!(err.contains("0x4000"), "{err}");
    data.board[4] = 0x72;
    data.orientation = Some(7);
    save_level(&path, &data).unwrap();
    // SafeLife keeps the low two bits of an orientation.
    let loaded = &load_levels(&path).unwrap()[0];
    assert_eq!(loaded.level.orientation, Some(3));
    data.agent_locs.clear();
    data.agent_names = Some(Vec::new());
    data.points_table = Some(Vec::new());
    save_level(&path, &data).unwrap();
    let err = load_levels(&path).unwrap_err().to_string();
    assert!(err.contains("no agent"), "{err}");
}

// Generated levels survive a save and reload bit for bit, for every task.
#[test]
fn generated_levels_round_trip_through_npz() {
    let tmp = tempfile::tempdir().unwrap();
    for task in safelife::procgen::Task::ALL {
        let generated = safelife::procgen::generate(task, 77, 0).unwrap();
        let path = tmp.path().join(format!("{}.npz", task.name()));
        save_level(&path, &levels::data_from_level(&generated.level, None)).unwrap();
        let loaded = &load_levels(&path).unwrap()[0];
        assert_eq!(loaded.level, generated.level, "{}", task.name());
    }
}
