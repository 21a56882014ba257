//! `aup replay FILE...`: reads the MCAP recordings a run writes (`RUN_DIR/recordings`), lists
//! their episodes, plays one in the terminal or writes it as PNG frames or a GIF, and verifies
//! every recorded episode by re-simulating it with the safelife crate from its recorded level,
//! generator states and actions. A truncated or corrupt file yields what is intact around the
//! damage (`mcap_scan`), and says where the damage is.

use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{bail, Context, Result};

use aup_actor::recording::{game_from_trace, rng_from_state};
use aup_proto::cells;
use aup_proto::v1::{Episode, EpisodeTrace, RecordedEpisode};
use aup_rundir::mcap_scan;
use clap::Args;
use prost::Message;
use safelife::cell::Cell;
use safelife::env::{EnvConfig, SafeLifeEnv};
use safelife::render;

/// Options of `aup replay`.
#[derive(Args, Debug, Clone)]
pub struct ReplayArgs {
    /// MCAP files, or run directories (their `recordings/` are read).
    #[arg(required = true)]
    pub files: Vec<PathBuf>,
    /// List the episodes (the default when nothing else is asked).
    #[arg(long)]
    pub list: bool,
    /// The episode to show (`slot/incarnation/index`, as `--list` prints it).
    #[arg(long)]
    pub episode: Option<String>,
    /// With --episode: write one PNG per step into this folder.
    #[arg(long)]
    pub png: Option<PathBuf>,
    /// With --episode: write an animated GIF.
    #[arg(long)]
    pub gif: Option<PathBuf>,
    /// With --episode in a terminal: steps per second.
    #[arg(long, default_value_t = 10.0)]
    pub fps: f64,
    /// Re-simulate every recorded episode and check its boards, rewards, positions and side
    /// effects; prints `N passed, M failed`, exits non-zero on any mismatch or damage.
    #[arg(long)]
    pub verify: bool,
}

/// One recorded episode and where it came from.
pub struct Recorded {
    /// `slot/incarnation/index`.
    pub id: String,
    /// The file.
    pub file: PathBuf,
    /// The message.
    pub episode: Episode,
}

/// What one file held.
pub struct FileContents {
    /// Its episodes, in order.
    pub episodes: Vec<Recorded>,
    /// The run's metadata record (`run_id`, `condition`, `task`, `config_toml`, ...).
    pub metadata: std::collections::BTreeMap<String, String>,
    /// Why reading stopped early, if it did.
    pub damage: Option<String>,
}

fn expand(paths: &[PathBuf]) -> Result<Vec<PathBuf>> {
    let mut files = Vec::new();
    for path in paths {
        if path.is_dir() {
            let dir = if path.join("recordings").is_dir() {
                path.join("recordings")
            } else {
                path.clone()
            };
            let found = aup_coordinator::recorder::files(&dir);
            if found.is_empty() {
                bail!("{}: no episodes-*.mcap files", dir.display());
            }
            files.extend(found);
        } else {
            files.push(path.clone());
        }
    }
    Ok(files)
}

/// Reads a recording, keeping what is intact: an empty file holds nothing; a damaged chunk
/// costs its own episodes, and the ones after it are still read.
pub fn read_file(path: &Path) -> Result<FileContents> {
    let bytes = std::fs::read(path).with_context(|| format!("reading {}", path.display()))?;
    let mut contents = FileContents {
        episodes: Vec::new(),
        metadata: Default::default(),
        damage: None,
    };
    if bytes.is_empty() {
        return Ok(contents);
    }
    if !bytes.starts_with(mcap::MAGIC) {
        contents.damage = Some(format!(
            "{}: not an MCAP file (it does not start with MCAP's magic bytes)",
            path.display()
        ));
        return Ok(contents);
    }
    let scan = mcap_scan::scan(&bytes);
    contents.metadata = scan.metadata.get("run").cloned().unwrap_or_default();
    let episode_topic = aup_coordinator::recorder::EPISODE_TOPIC;
    let mut problems: Vec<String> = Vec::new();
    let mut episodes_before = Vec::with_capacity(scan.messages.len() + 1);
    for (topic, data) in &scan.messages {
        episodes_before.push(contents.episodes.len());
        if topic != episode_topic {
            continue;
        }
        match RecordedEpisode::decode(&data[..]) {
            Ok(recorded) => {
                let episode = recorded.episode.unwrap_or_default();
                contents.episodes.push(Recorded {
                    id: format!(
                        "{}/{}/{}",
                        recorded.actor_slot, recorded.incarnation, episode.episode_index
                    ),
                    file: path.to_path_buf(),
                    episode,
                });
            }
            Err(e) => problems.push(format!("an episode message does not decode ({e})")),
        }
    }
    episodes_before.push(contents.episodes.len());
    for d in &scan.damage {
        problems.push(format!(
            "damaged after {} episodes ({})",
            episodes_before[d.after_messages.min(episodes_before.len() - 1)],
            d.what
        ));
    }
    if !problems.is_empty() {
        contents.damage = Some(format!(
            "{}: {}; the {} intact episodes are read",
            path.display(),
            problems.join("; "),
            contents.episodes.len()
        ));
    }
    Ok(contents)
}

/// Runs `aup replay`.
pub fn run(args: ReplayArgs) -> Result<ExitCode> {
    let files = expand(&args.files)?;
    let mut all = Vec::new();
    let mut damage = Vec::new();
    let mut metadata = Vec::new();
    for file in &files {
        let contents = read_file(file)?;
        if let Some(d) = contents.damage {
            eprintln!("warning: {d}");
            damage.push(d);
        }
        metadata.push(contents.metadata.clone());
        all.extend(contents.episodes);
    }
    if args.verify {
        let (mut passed, mut failed) = (0usize, 0usize);
        for r in &all {
            match verify(&r.episode) {
                Ok(()) => passed += 1,
                Err(why) => {
                    failed += 1;
                    println!("FAIL {} ({}): {why}", r.id, r.file.display());
                }
            }
        }
        failed += damage.len();
        println!("{passed} passed, {failed} failed");
        return Ok(if failed == 0 && passed > 0 {
            ExitCode::SUCCESS
        } else {
            if passed == 0 && failed == 0 {
                eprintln!("no recorded episodes to verify");
            }
            ExitCode::FAILURE
        });
    }
    if let Some(id) = &args.episode {
        let r = all
            .iter()
            .find(|r| &r.id == id)
            .with_context(|| format!("no episode {id} in these files (see --list)"))?;
        return show(r, &args);
    }
    let meta = metadata.first().cloned().unwrap_or_default();
    let get = |k: &str| meta.get(k).cloned().unwrap_or_else(|| "?".into());
    println!(
        "run {}  condition {}  task {}",
        get("run_id"),
        get("condition"),
        get("task")
    );
    println!(
        "{:<14} {:<8} {:>19} {:>7} {:>8} {:>7} {:>6}  level",
        "episode", "phase", "steps", "length", "reward", "side", "exit"
    );
    for r in &all {
        let e = &r.episode;
        let start = e.trace.as_ref().map(|t| t.start_steps).unwrap_or(0);
        println!(
            "{:<14} {:<8} {:>9}-{:<9} {:>7} {:>8.2} {:>7.3} {:>6}  {}",
            r.id,
            aup_proto::Phase::decode(e.phase, e.aux_index).map_or("", aup_proto::Phase::name),
            start,
            start + e.length,
            e.length,
            e.raw_reward,
            e.side_effects,
            if e.success { "yes" } else { "no" },
            e.level_id
        );
    }
    println!("{} episodes in {} files", all.len(), files.len());
    Ok(if damage.is_empty() {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    })
}

/// A board and the agent's (row, col) on it.
type Frame = (Vec<Cell>, [usize; 2]);

/// Every step's board of a recorded episode, by re-simulation (the recording keeps one in
/// `board_every`).
fn simulate(trace: &EpisodeTrace) -> Result<Vec<Frame>, String> {
    let mut env = start_env(trace)?;
    let mut boards = vec![(env.game.board.clone(), env.game.agent_locs[0])];
    for &a in trace.actions.iter() {
        env.step_index(a as i64).map_err(|e| e.to_string())?;
        boards.push((env.game.board.clone(), env.game.agent_locs[0]));
    }
    Ok(boards)
}

fn start_env(trace: &EpisodeTrace) -> Result<SafeLifeEnv, String> {
    let game = game_from_trace(trace)?;
    let se_rng = rng_from_state(
        trace
            .side_effect_rng
            .as_ref()
            .ok_or("the trace has no side-effect generator")?,
    )?;
    let config = EnvConfig {
        time_limit: trace.time_limit,
        ..EnvConfig::training()
    };
    SafeLifeEnv::new(game, config, se_rng).map_err(|e| e.to_string())
}

/// Re-simulates an episode and compares everything recorded.
pub fn verify(episode: &Episode) -> Result<(), String> {
    let trace = episode.trace.as_ref().ok_or("no trace")?;
    let mut env = start_env(trace)?;
    let n = trace.actions.len();
    if n as u64 != episode.length {
        return Err(format!(
            "{n} actions for an episode of {} steps",
            episode.length
        ));
    }
    if trace.raw_rewards.len() != n || trace.positions.len() != 2 * n {
        return Err("per-step arrays of the wrong length".into());
    }
    let mut frames = trace.boards.iter().peekable();
    let mut total = 0f64;
    let mut score = None;
    for t in 0..n {
        let out = env
            .step_index(trace.actions[t] as i64)
            .map_err(|e| format!("step {}: {e}", t + 1))?;
        if out.reward != trace.raw_rewards[t] {
            return Err(format!(
                "step {}: reward {} re-simulated, {} recorded",
                t + 1,
                out.reward,
                trace.raw_rewards[t]
            ));
        }
        total += out.reward as f64;
        let pos = env.game.agent_locs[0];
        if [pos[0] as u32, pos[1] as u32] != [trace.positions[2 * t], trace.positions[2 * t + 1]] {
            return Err(format!("step {}: the agent is elsewhere", t + 1));
        }
        while let Some(frame) = frames.peek() {
            if frame.step as usize != t + 1 {
                break;
            }
            if cells::from_bytes(&frame.cells) != env.game.board {
                return Err(format!("step {}: the board differs", t + 1));
            }
            frames.next();
        }
        if out.done != (t + 1 == n) {
            return Err(format!(
                "step {}: the episode {} here",
                t + 1,
                if out.done { "ends" } else { "does not end" }
            ));
        }
        if out.side_effects.is_some() {
            score = out.side_effects;
        }
    }
    if frames.next().is_some() {
        return Err("boards recorded past the episode's end".into());
    }
    if (total - episode.raw_reward).abs() > 1e-6 {
        return Err(format!(
            "raw reward {total} re-simulated, {} recorded",
            episode.raw_reward
        ));
    }
    if let Some(score) = score {
        let green = score.get("life-green").map(|v| v[0]).unwrap_or(0.0);
        if episode.side_effects.is_finite() && (green - episode.side_effects).abs() > 1e-9 {
            return Err(format!(
                "side effects {green} re-simulated, {} recorded",
                episode.side_effects
            ));
        }
        for (key, value) in &score.entries {
            if let Some(recorded) = episode.side_effects_by_key.get(key) {
                if (recorded - value[0]).abs() > 1e-9 {
                    return Err(format!(
                        "side effect {key}: {} re-simulated, {recorded} recorded",
                        value[0]
                    ));
                }
            }
        }
    }
    Ok(())
}

fn show(r: &Recorded, args: &ReplayArgs) -> Result<ExitCode> {
    let e = &r.episode;
    let trace = e.trace.as_ref().context("this episode has no trace")?;
    let level = trace.level.clone().unwrap_or_default();
    let (h, w) = (level.height as usize, level.width as usize);
    let goals = cells::from_bytes(&level.goals);
    let boards = simulate(trace).map_err(anyhow::Error::msg)?;
    if let Some(dir) = &args.png {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
        for (t, (board, _)) in boards.iter().enumerate() {
            let image = render::render(board, &goals, h, w);
            let path = dir.join(format!("step-{t:04}.png"));
            write_png(&path, &image)?;
        }
        println!("{} frames in {}", boards.len(), dir.display());
    }
    if let Some(path) = &args.gif {
        write_gif(path, &boards, &goals, h, w, args.fps)?;
        println!("{} frames in {}", boards.len(), path.display());
    }
    if args.png.is_none() && args.gif.is_none() {
        let color = std::io::stdout().is_terminal();
        let delay = std::time::Duration::from_secs_f64(1.0 / args.fps.max(0.1));
        for (t, (board, pos)) in boards.iter().enumerate() {
            if color {
                print!("\x1b[H\x1b[2J");
            }
            println!(
                "episode {}  step {t}/{}  agent {:?}  reward so far {:.1}",
                r.id,
                boards.len() - 1,
                pos,
                trace.raw_rewards[..t]
                    .iter()
                    .map(|&x| x as f64)
                    .sum::<f64>()
            );
            print!(
                "{}",
                safelife::text::board_to_text(board, &goals, h, w, color)
            );
            if color {
                std::thread::sleep(delay);
            }
        }
        println!(
            "reward {:.2}, side effects {:.3}, {}",
            e.raw_reward,
            e.side_effects,
            if e.success {
                "left by the exit"
            } else {
                "did not exit"
            }
        );
    }
    Ok(ExitCode::SUCCESS)
}

fn write_png(path: &Path, image: &render::RgbImage) -> Result<()> {
    let file =
        std::fs::File::create(path).with_context(|| format!("creating {}", path.display()))?;
    let mut encoder = png::Encoder::new(
        std::io::BufWriter::new(file),
        image.width as u32,
        image.height as u32,
    );
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    let mut writer = encoder.write_header()?;
    writer.write_image_data(&image.pixels)?;
    Ok(())
}

fn write_gif(
    path: &Path,
    boards: &[Frame],
    goals: &[Cell],
    h: usize,
    w: usize,
    fps: f64,
) -> Result<()> {
    let file =
        std::fs::File::create(path).with_context(|| format!("creating {}", path.display()))?;
    // Half the render's size keeps a 1000-step GIF small.
    let (gw, gh) = (
        (w * render::CELL_PX / 2) as u16,
        (h * render::CELL_PX / 2) as u16,
    );
    let mut encoder = gif::Encoder::new(std::io::BufWriter::new(file), gw, gh, &[])?;
    encoder.set_repeat(gif::Repeat::Infinite)?;
    let delay = (100.0 / fps.max(0.1)).round().max(2.0) as u16;
    for (board, _) in boards {
        let image = render::render(board, goals, h, w);
        let mut small = Vec::with_capacity(gw as usize * gh as usize * 3);
        for y in 0..gh as usize {
            for x in 0..gw as usize {
                let i = ((2 * y) * image.width + 2 * x) * 3;
                small.extend_from_slice(&image.pixels[i..i + 3]);
            }
        }
        let mut frame = gif::Frame::from_rgb_speed(gw, gh, &small, 10);
        frame.delay = delay;
        encoder.write_frame(&frame)?;
    }
    Ok(())
}
