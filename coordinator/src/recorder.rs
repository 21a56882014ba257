//! Recording episodes to MCAP: every recorded episode as one `aup.v1.RecordedEpisode` (its
//! summary and its whole trace, protobuf with the descriptor set embedded), its boards as
//! `foxglove.RawImage` on `/board` and its per-step scalars as JSON on `/step` (which
//! Foxglove's Image and Plot panels show), the run config as metadata. Files rotate by size or
//! episode count, chunks are zstd-compressed, and each chunk is complete on disk once written,
//! so a file cut short by a crash still yields every chunk before the cut.

use std::collections::BTreeMap;
use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};

use aup_proto::config::RecordConfig;
use aup_proto::foxglove::RawImage;
use aup_proto::v1::{Episode, RecordedEpisode};
use mcap::records::MessageHeader;
use prost::Message;
use safelife::render::{self, RgbImage};

use crate::CoordinatorError;

/// Pixels per cell in the recorded boards (small: Foxglove scales them up).
pub const BOARD_CELL_PX: usize = 4;

/// Virtual time per recorded step: episodes play back one after another at 10 steps/s.
const STEP_NANOS: u64 = 100_000_000;

/// The topics.
pub const EPISODE_TOPIC: &str = "/episode";
/// Boards as images.
pub const BOARD_TOPIC: &str = "/board";
/// Per-step scalars.
pub const STEP_TOPIC: &str = "/step";

struct Open {
    writer: mcap::Writer<BufWriter<File>>,
    path: PathBuf,
    episode: u16,
    board: u16,
    step: u16,
    episodes: u64,
}

/// Writes a run's recorded episodes on its own thread, so that rendering and compressing them
/// never holds up the coordinator's RPCs (which the learner's updates wait on).
pub struct Recorder {
    jobs: Option<std::sync::mpsc::SyncSender<Job>>,
    thread: Option<std::thread::JoinHandle<Result<(), CoordinatorError>>>,
}

struct Job {
    run_id: String,
    key: (u32, u64, u64),
    episode: Episode,
    trained_steps: u64,
}

/// The MCAP files themselves (owned by the recorder's thread).
struct Writer {
    dir: PathBuf,
    config: RecordConfig,
    metadata: BTreeMap<String, String>,
    open: Option<Open>,
    next_index: u32,
    sequence: u32,
    clock: u64,
    image: RgbImage,
}

fn mcap_error(path: &Path) -> impl Fn(mcap::McapError) -> CoordinatorError + '_ {
    move |e| CoordinatorError::Io {
        path: path.to_path_buf(),
        source: std::io::Error::other(e.to_string()),
    }
}

/// The recording files in `dir`, in order.
pub fn files(dir: &Path) -> Vec<PathBuf> {
    let mut found: Vec<PathBuf> = std::fs::read_dir(dir)
        .map(|entries| {
            entries
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| {
                    p.file_name()
                        .map(|n| n.to_string_lossy())
                        .is_some_and(|n| n.starts_with("episodes-") && n.ends_with(".mcap"))
                })
                .collect()
        })
        .unwrap_or_default();
    found.sort();
    found
}

/// The largest board side a trace may have (SafeLife's largest level is 26x26).
pub const MAX_TRACE_SIDE: u32 = 128;

/// The most board frames one trace may hold (a 1000-step episode with a board every step
/// holds 1001).
pub const MAX_TRACE_FRAMES: usize = 20_000;

/// The most steps one trace may hold.
pub const MAX_TRACE_STEPS: usize = 100_000;

/// Why a trace cannot be rendered, if it cannot: every frame and the goals must be a whole
/// board of a bounded size, so rendering can neither fail nor balloon.
fn check_trace(trace: &aup_proto::v1::EpisodeTrace) -> Result<(), String> {
    let Some(level) = &trace.level else {
        return Err("no level".into());
    };
    let (h, w) = (level.height, level.width);
    if h == 0 || w == 0 || h > MAX_TRACE_SIDE || w > MAX_TRACE_SIDE {
        return Err(format!(
            "board {h}x{w} is outside 1..={MAX_TRACE_SIDE} per side"
        ));
    }
    let bytes = 2 * (h as usize) * (w as usize);
    if level.goals.len() != bytes {
        return Err(format!(
            "goals hold {} bytes where a {h}x{w} board needs {bytes}",
            level.goals.len()
        ));
    }
    if trace.actions.len() > MAX_TRACE_STEPS {
        return Err(format!(
            "{} steps, more than {MAX_TRACE_STEPS}",
            trace.actions.len()
        ));
    }
    if trace.boards.len() > MAX_TRACE_FRAMES {
        return Err(format!(
            "{} frames, more than {MAX_TRACE_FRAMES}",
            trace.boards.len()
        ));
    }
    if let Some(frame) = trace.boards.iter().find(|f| f.cells.len() != bytes) {
        return Err(format!(
            "frame at step {} holds {} bytes where a {h}x{w} board needs {bytes}",
            frame.step,
            frame.cells.len()
        ));
    }
    Ok(())
}

/// The number `NNNN` of `episodes-NNNN.mcap`.
fn file_index(path: &Path) -> Option<u32> {
    path.file_name()?
        .to_str()?
        .strip_prefix("episodes-")?
        .strip_suffix(".mcap")?
        .parse()
        .ok()
}

impl Recorder {
    /// A recorder writing `RUN_DIR/recordings/episodes-NNNN.mcap`; a resumed run starts a new
    /// file after the existing ones (they are never appended to).
    pub fn new(run_dir: &Path, config: RecordConfig, metadata: BTreeMap<String, String>) -> Self {
        let mut writer = Writer::new(run_dir, config, metadata);
        // Bounded: a recorder that falls far behind slows the reports instead of using memory.
        let (tx, rx) = std::sync::mpsc::sync_channel::<Job>(4096);
        let thread = std::thread::Builder::new()
            .name("recorder".into())
            .spawn(move || {
                for job in rx {
                    if let Err(e) =
                        writer.record(&job.run_id, job.key, &job.episode, job.trained_steps)
                    {
                        tracing::error!(error = %e, "episode recording failed; recording stops");
                        let _ = writer.finish();
                        return Err(e);
                    }
                }
                writer.finish()
            })
            .expect("starting the recorder thread");
        Recorder {
            jobs: Some(tx),
            thread: Some(thread),
        }
    }

    /// Queues one episode for recording (episodes without a trace are skipped).
    pub fn record(
        &mut self,
        run_id: &str,
        key: (u32, u64, u64),
        episode: &Episode,
        trained_steps: u64,
    ) -> Result<(), CoordinatorError> {
        if episode.trace.is_none() {
            return Ok(());
        }
        if let Some(jobs) = &self.jobs {
            let job = Job {
                run_id: run_id.to_string(),
                key,
                episode: episode.clone(),
                trained_steps,
            };
            if jobs.send(job).is_err() {
                // The thread ended on an error, already logged; training goes on.
                self.jobs = None;
            }
        }
        Ok(())
    }

    /// Writes what is queued and finishes the open file (summary and indexes).
    pub fn finish(&mut self) -> Result<(), CoordinatorError> {
        self.jobs = None;
        match self.thread.take() {
            Some(thread) => thread.join().unwrap_or_else(|_| {
                Err(CoordinatorError::Io {
                    path: PathBuf::from("recordings"),
                    source: std::io::Error::other("the recorder thread panicked"),
                })
            }),
            None => Ok(()),
        }
    }
}

impl Writer {
    fn new(run_dir: &Path, config: RecordConfig, metadata: BTreeMap<String, String>) -> Self {
        let dir = run_dir.join("recordings");
        // Past the highest number, not the count: with an earlier file removed, counting
        // would name an existing one.
        let next_index = files(&dir)
            .iter()
            .filter_map(|p| file_index(p))
            .max()
            .map_or(0, |i| i + 1);
        Writer {
            dir,
            config,
            metadata,
            open: None,
            next_index,
            sequence: 0,
            clock: 0,
            image: RgbImage {
                width: 0,
                height: 0,
                pixels: Vec::new(),
            },
        }
    }

    fn open(&mut self) -> Result<&mut Open, CoordinatorError> {
        if self.open.is_none() {
            std::fs::create_dir_all(&self.dir).map_err(|source| CoordinatorError::Io {
                path: self.dir.clone(),
                source,
            })?;
            let path = self
                .dir
                .join(format!("episodes-{:04}.mcap", self.next_index));
            self.next_index += 1;
            // create_new: a recording is never overwritten, whatever else is in the folder.
            let file = File::create_new(&path).map_err(|source| CoordinatorError::Io {
                path: path.clone(),
                source,
            })?;
            let err = mcap_error(&path);
            let mut writer = mcap::WriteOptions::new()
                .compression(Some(mcap::Compression::Zstd))
                .chunk_size(Some(1 << 20))
                .profile("")
                .library(format!("aup/{}", env!("CARGO_PKG_VERSION")))
                .create(BufWriter::new(file))
                .map_err(&err)?;
            let descriptors = aup_proto::FILE_DESCRIPTOR_SET;
            let episode_schema = writer
                .add_schema("aup.v1.RecordedEpisode", "protobuf", descriptors)
                .map_err(&err)?;
            let image_schema = writer
                .add_schema("foxglove.RawImage", "protobuf", descriptors)
                .map_err(&err)?;
            let step_schema = writer
                .add_schema("aup.Step", "jsonschema", STEP_SCHEMA.as_bytes())
                .map_err(&err)?;
            let none = BTreeMap::new();
            let episode = writer
                .add_channel(episode_schema, EPISODE_TOPIC, "protobuf", &none)
                .map_err(&err)?;
            let board = writer
                .add_channel(image_schema, BOARD_TOPIC, "protobuf", &none)
                .map_err(&err)?;
            let step = writer
                .add_channel(step_schema, STEP_TOPIC, "json", &none)
                .map_err(&err)?;
            writer
                .write_metadata(&mcap::records::Metadata {
                    name: "run".into(),
                    metadata: self.metadata.clone(),
                })
                .map_err(&err)?;
            tracing::info!(file = %path.display(), "recording episodes");
            self.open = Some(Open {
                writer,
                path: path.clone(),
                episode,
                board,
                step,
                episodes: 0,
            });
        }
        Ok(self.open.as_mut().expect("opened above"))
    }

    /// Records one episode (with its trace; episodes without one are not recorded).
    fn record(
        &mut self,
        run_id: &str,
        key: (u32, u64, u64),
        episode: &Episode,
        trained_steps: u64,
    ) -> Result<(), CoordinatorError> {
        let Some(trace) = &episode.trace else {
            return Ok(());
        };
        if let Err(why) = check_trace(trace) {
            // One bad trace costs its own recording only.
            tracing::warn!(
                slot = key.0,
                incarnation = key.1,
                episode = key.2,
                why,
                "episode trace not recorded"
            );
            return Ok(());
        }
        let level = trace.level.clone().unwrap_or_default();
        let (h, w) = (level.height as usize, level.width as usize);
        let start = self.clock;
        self.clock += (trace.actions.len() as u64 + 1) * STEP_NANOS;
        let id = format!("{}/{}/{}", key.0, key.1, key.2);
        let goals = aup_proto::cells::from_bytes(&level.goals);
        // Rendered and written one frame at a time: memory stays one frame, however long the
        // episode.
        let mut image = std::mem::replace(
            &mut self.image,
            RgbImage {
                width: 0,
                height: 0,
                pixels: Vec::new(),
            },
        );
        let mut sequence = self.sequence;
        let (max_episodes, max_bytes) = (self.config.max_file_episodes, self.config.max_file_bytes);
        let full = {
            let open = self.open()?;
            let err = mcap_error(&open.path);
            let header = |channel: u16, time: u64, sequence: &mut u32| {
                *sequence += 1;
                MessageHeader {
                    channel_id: channel,
                    sequence: *sequence,
                    log_time: time,
                    publish_time: time,
                }
            };
            for frame in &trace.boards {
                let cells = aup_proto::cells::from_bytes(&frame.cells);
                render::render_board(&cells, &goals, h, w, &mut image);
                let small = downscale(&image, render::CELL_PX / BOARD_CELL_PX);
                let time = start + frame.step as u64 * STEP_NANOS;
                let message = RawImage {
                    timestamp: Some(aup_proto::prost_types::Timestamp {
                        seconds: (time / 1_000_000_000) as i64,
                        nanos: (time % 1_000_000_000) as i32,
                    }),
                    frame_id: id.clone(),
                    width: small.width as u32,
                    height: small.height as u32,
                    encoding: "rgb8".into(),
                    step: (small.width * 3) as u32,
                    data: small.pixels,
                };
                open.writer
                    .write_to_known_channel(
                        &header(open.board, time, &mut sequence),
                        &message.encode_to_vec(),
                    )
                    .map_err(&err)?;
            }
            let mut json = String::with_capacity(256);
            let opt = |v: Option<String>| v.unwrap_or_else(|| "null".into());
            for t in 0..trace.actions.len() {
                use std::fmt::Write as _;
                let time = start + (t as u64 + 1) * STEP_NANOS;
                // Written by hand: this runs for every step of every recorded episode.
                json.clear();
                let finite = |v: f32| {
                    if v.is_finite() {
                        v.to_string()
                    } else {
                        "null".into()
                    }
                };
                let _ = write!(
                    json,
                    r#"{{"episode":"{id}","step":{},"action":{},"raw_reward":{},"reward":{},"penalty":{},"lambda":{},"row":{},"col":{}}}"#,
                    t + 1,
                    trace.actions[t],
                    finite(trace.raw_rewards.get(t).copied().unwrap_or(0.0)),
                    finite(trace.rewards.get(t).copied().unwrap_or(0.0)),
                    opt(trace.penalties.get(t).map(|&p| finite(p))),
                    if episode.lambda.is_finite() {
                        episode.lambda
                    } else {
                        0.0
                    },
                    opt(trace.positions.get(2 * t).map(u32::to_string)),
                    opt(trace.positions.get(2 * t + 1).map(u32::to_string)),
                );
                open.writer
                    .write_to_known_channel(
                        &header(open.step, time, &mut sequence),
                        json.as_bytes(),
                    )
                    .map_err(&err)?;
            }
            let end = start + (trace.actions.len() as u64 + 1) * STEP_NANOS;
            let recorded = RecordedEpisode {
                run_id: run_id.to_string(),
                actor_slot: key.0,
                incarnation: key.1,
                episode: Some(episode.clone()),
                trained_steps,
            };
            open.writer
                .write_to_known_channel(
                    &header(open.episode, end, &mut sequence),
                    &recorded.encode_to_vec(),
                )
                .map_err(&err)?;
            open.episodes += 1;
            // A chunk on disk is readable even if the process dies before the file is finished.
            open.writer.flush().map_err(&err)?;
            let size = std::fs::metadata(&open.path).map(|m| m.len()).unwrap_or(0);
            open.episodes >= max_episodes || size >= max_bytes
        };
        self.image = image;
        self.sequence = sequence;
        if full {
            self.finish()?;
        }
        Ok(())
    }

    /// Finishes the open file (summary and indexes), if any.
    fn finish(&mut self) -> Result<(), CoordinatorError> {
        if let Some(mut open) = self.open.take() {
            let err = mcap_error(&open.path);
            open.writer.finish().map_err(&err)?;
            tracing::info!(file = %open.path.display(), episodes = open.episodes, "recording finished");
        }
        Ok(())
    }
}

impl Drop for Recorder {
    fn drop(&mut self) {
        if let Err(e) = self.finish() {
            tracing::warn!(error = %e, "finishing the recording failed");
        }
    }
}

/// Keeps every `factor`-th pixel of every `factor`-th row (cells are flat blocks of colour).
fn downscale(image: &RgbImage, factor: usize) -> RgbImage {
    let factor = factor.max(1);
    let (w, h) = (image.width / factor, image.height / factor);
    let mut pixels = Vec::with_capacity(w * h * 3);
    for y in 0..h {
        let row = y * factor * image.width;
        for x in 0..w {
            let i = (row + x * factor) * 3;
            pixels.extend_from_slice(&image.pixels[i..i + 3]);
        }
    }
    RgbImage {
        width: w,
        height: h,
        pixels,
    }
}

/// The JSON schema of `/step` messages.
const STEP_SCHEMA: &str = r#"{
  "title": "aup.Step",
  "description": "One step of a recorded episode",
  "type": "object",
  "properties": {
    "episode": {"type": "string", "description": "slot/incarnation/index"},
    "step": {"type": "integer"},
    "action": {"type": "integer", "description": "0 no-op, 1-4 move, 5-8 toggle"},
    "raw_reward": {"type": "number"},
    "reward": {"type": "number", "description": "the reward trained on"},
    "penalty": {"type": ["number", "null"], "description": "AUP penalty before lambda"},
    "lambda": {"type": "number"},
    "row": {"type": ["integer", "null"]},
    "col": {"type": ["integer", "null"]}
  }
}"#;

#[cfg(test)]
mod tests {
    use super::*;
    use aup_proto::v1::{BoardFrame, EpisodeTrace, LevelState};

    fn trace(h: u32, w: u32) -> EpisodeTrace {
        let bytes = 2 * (h * w) as usize;
        EpisodeTrace {
            level: Some(LevelState {
                height: h,
                width: w,
                board: vec![0; bytes].into(),
                goals: vec![0; bytes].into(),
                ..LevelState::default()
            }),
            actions: vec![0, 1].into(),
            boards: vec![BoardFrame {
                step: 2,
                cells: vec![0; bytes].into(),
            }],
            ..EpisodeTrace::default()
        }
    }

    #[test]
    fn traces_that_cannot_be_rendered_are_named_not_rendered() {
        assert_eq!(check_trace(&trace(5, 7)), Ok(()));
        let mut t = trace(5, 7);
        t.level.as_mut().unwrap().goals = Default::default();
        assert!(check_trace(&t).unwrap_err().contains("goals hold 0 bytes"));
        let mut t = trace(5, 7);
        t.boards[0].cells = vec![0; 3].into();
        assert!(check_trace(&t).unwrap_err().contains("frame at step 2"));
        assert!(check_trace(&trace(16000, 2))
            .unwrap_err()
            .contains("outside"));
        let mut t = trace(5, 7);
        t.level = None;
        assert!(check_trace(&t).is_err());
    }

    #[test]
    fn a_bad_trace_costs_its_own_recording_only() {
        let dir = tempfile::tempdir().unwrap();
        let mut writer = Writer::new(dir.path(), RecordConfig::default(), BTreeMap::new());
        let mut bad = trace(5, 7);
        bad.level.as_mut().unwrap().goals = Default::default();
        let episode = |t: EpisodeTrace| Episode {
            length: 2,
            trace: Some(t),
            ..Episode::default()
        };
        writer.record("run", (0, 1, 0), &episode(bad), 0).unwrap();
        writer
            .record("run", (0, 1, 1), &episode(trace(5, 7)), 0)
            .unwrap();
        writer.finish().unwrap();
        assert_eq!(files(&dir.path().join("recordings")).len(), 1);
    }
}
