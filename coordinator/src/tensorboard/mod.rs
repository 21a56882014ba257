//! TensorBoard event files in `RUN_DIR/tb/`: every `metrics.csv` column per update and every
//! episode's figures, at the global env step, under the tag groups users expect. The file is
//! rebuilt from the CSVs whenever the run opens, so that it always shows what they hold, and
//! appended to as rows are logged.
//!
//! Tags (`docs/architecture.md` has the table): `perf/` (counters and timings, every update),
//! `train/` (PPO's figures in the policy and AUP phases), `aux/` (the same in the aux phase, and
//! the aux return per episode), `aup/` (lambda and the penalty), `encoder/` (the CB-VAE fit),
//! `episode/` (reward, side effects, length, success), and text under `run/` (config, phase,
//! checkpoints).

pub mod event;
pub mod record;

use std::fs::{self, File};
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

use aup_proto::Phase;
use aup_rundir::metrics::figures;
use aup_rundir::{log, EpisodeRow, Figures, MetricsRow, RunDirError};
use prost::Message;

use event::{Event, PluginData, SessionLog, Summary, SummaryMetadata, SummaryValue, TensorProto};

/// The folder in the run directory.
pub const DIR: &str = "tb";

/// What one log row puts in the event file.
#[derive(Debug, Default, PartialEq)]
pub struct Values {
    /// The global env step.
    pub step: u64,
    /// Scalars by tag.
    pub scalars: Vec<(String, f64)>,
    /// Texts by tag.
    pub texts: Vec<(String, String)>,
}

/// The tags of a `metrics.csv` row; `phase` is the previous row's phase, so that the phase is
/// written as text only when it changes.
pub fn metrics_values(row: &MetricsRow, phase: &str) -> Values {
    let numbers = log::numbers(row);
    let now = row.phase().map_or("policy", Phase::name);
    let mut values = Values {
        step: row.trained_steps,
        ..Values::default()
    };
    let mut put = |group: &str, names: &mut dyn Iterator<Item = &str>| {
        for name in names {
            if let Some((_, v)) = numbers.iter().find(|(n, _)| n == name) {
                values.scalars.push((format!("{group}/{name}"), *v));
            }
        }
    };
    put("perf", &mut figures(Figures::Perf));
    match now {
        "policy" | "aup" => {
            put("train", &mut figures(Figures::Update));
            put("train", &mut figures(Figures::Dqn));
        }
        "aux" => put("aux", &mut figures(Figures::Update)),
        _ => {}
    }
    match now {
        "aup" => put("aup", &mut figures(Figures::Aup)),
        "aux" => put("aux", &mut ["aux_index"].into_iter()),
        "encoder" => put("encoder", &mut figures(Figures::Encoder)),
        _ => {}
    }
    if now != phase {
        values.texts.push(("run/phase".into(), now.to_string()));
    }
    if !row.checkpoint.is_empty() {
        values
            .texts
            .push(("run/checkpoint".into(), row.checkpoint.clone()));
    }
    values
}

/// The tags of an `episodes.csv` row.
pub fn episode_values(row: &EpisodeRow) -> Values {
    let mut scalars: Vec<(String, f64)> = [
        ("episode/reward", row.raw_reward),
        ("episode/wrapped_reward", row.wrapped_reward),
        ("episode/side_effects", row.side_effects),
        ("episode/length", row.length as f64),
        ("episode/success", f64::from(u8::from(row.success))),
    ]
    .into_iter()
    .map(|(tag, v)| (tag.to_string(), v))
    .collect();
    for (key, v) in &row.side_effects_by_key {
        scalars.push((format!("episode/side_effects/{key}"), *v));
    }
    match row.phase() {
        Some(Phase::Aux(_)) => scalars.push(("aux/episode_return".into(), row.aux_return)),
        Some(Phase::Aup) => scalars.push(("aup/episode_penalty_mean".into(), row.penalty_mean)),
        _ => {}
    }
    Values {
        step: row.trained_steps,
        scalars,
        texts: Vec::new(),
    }
}

/// The run's event file, open for appending.
pub struct TensorBoard {
    path: PathBuf,
    out: BufWriter<File>,
    /// The phase last written as text.
    phase: String,
}

fn wall_time() -> f64 {
    std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.as_secs_f64())
        .unwrap_or(0.0)
}

impl TensorBoard {
    /// Removes the event files aup wrote in `run_dir/tb` and writes a new one: the config as
    /// text, then every row of the run's `metrics.csv` and `episodes.csv`.
    pub fn rebuild(run_dir: &Path, config_toml: &str) -> std::io::Result<Self> {
        let dir = run_dir.join(DIR);
        fs::create_dir_all(&dir)?;
        for entry in fs::read_dir(&dir)? {
            let path = entry?.path();
            let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("");
            if name.starts_with("events.out.tfevents.") && name.ends_with(".aup") {
                fs::remove_file(&path)?;
            }
        }
        let secs = wall_time() as u64;
        let path = dir.join(format!(
            "events.out.tfevents.{secs:010}.{}.aup",
            std::process::id()
        ));
        let out = BufWriter::new(File::create_new(&path)?);
        let mut tb = TensorBoard {
            path,
            out,
            phase: String::new(),
        };
        tb.event(Event {
            wall_time: wall_time(),
            file_version: Some("brain.Event:2".into()),
            ..Event::default()
        })?;
        tb.texts(
            0,
            &[("run/config".into(), format!("```toml\n{config_toml}\n```"))],
        )?;
        let unreadable = |e: RunDirError| std::io::Error::other(e.to_string());
        let metrics = run_dir.join(aup_rundir::METRICS);
        if metrics.exists() {
            for row in log::read::<MetricsRow>(&metrics).map_err(unreadable)? {
                tb.metrics(&row)?;
            }
        }
        let episodes = run_dir.join(aup_rundir::EPISODES);
        if episodes.exists() {
            for row in log::read::<EpisodeRow>(&episodes).map_err(unreadable)? {
                tb.episode(&row)?;
            }
        }
        tb.flush()?;
        Ok(tb)
    }

    /// The event file.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Appends a `metrics.csv` row.
    pub fn metrics(&mut self, row: &MetricsRow) -> std::io::Result<()> {
        let values = metrics_values(row, &self.phase);
        if let Some((_, phase)) = values.texts.iter().find(|(t, _)| t == "run/phase") {
            self.phase = phase.clone();
        }
        self.values(&values)
    }

    /// Appends an `episodes.csv` row.
    pub fn episode(&mut self, row: &EpisodeRow) -> std::io::Result<()> {
        self.values(&episode_values(row))
    }

    /// Marks a restart at `step`: readers drop what they hold at or past it (a learner resumed
    /// from an earlier checkpoint redoes those steps).
    pub fn restart(&mut self, step: u64, why: &str) -> std::io::Result<()> {
        self.event(Event {
            wall_time: wall_time(),
            step: step as i64,
            session_log: Some(SessionLog {
                status: event::SESSION_START,
                msg: why.to_string(),
            }),
            ..Event::default()
        })
    }

    /// Pushes what was written to the OS.
    pub fn flush(&mut self) -> std::io::Result<()> {
        self.out.flush()
    }

    fn values(&mut self, values: &Values) -> std::io::Result<()> {
        if !values.scalars.is_empty() {
            let value = values
                .scalars
                .iter()
                .map(|(tag, v)| SummaryValue {
                    tag: tag.clone(),
                    simple_value: Some(*v as f32),
                    ..SummaryValue::default()
                })
                .collect();
            self.event(Event {
                wall_time: wall_time(),
                step: values.step as i64,
                summary: Some(Summary { value }),
                ..Event::default()
            })?;
        }
        if !values.texts.is_empty() {
            self.texts(values.step, &values.texts)?;
        }
        Ok(())
    }

    fn texts(&mut self, step: u64, texts: &[(String, String)]) -> std::io::Result<()> {
        let value = texts
            .iter()
            .map(|(tag, text)| SummaryValue {
                tag: tag.clone(),
                tensor: Some(TensorProto {
                    dtype: event::DT_STRING,
                    tensor_shape: Some(event::TensorShape {}),
                    string_val: vec![text.as_bytes().to_vec()],
                }),
                metadata: Some(SummaryMetadata {
                    plugin_data: Some(PluginData {
                        plugin_name: "text".into(),
                    }),
                }),
                ..SummaryValue::default()
            })
            .collect();
        self.event(Event {
            wall_time: wall_time(),
            step: step as i64,
            summary: Some(Summary { value }),
            ..Event::default()
        })
    }

    fn event(&mut self, event: Event) -> std::io::Result<()> {
        record::write(&mut self.out, &event.encode_to_vec())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    use aup_proto::v1::RunPhase;

    fn metrics_row(phase: RunPhase, entropy: f64, checkpoint: &str) -> MetricsRow {
        MetricsRow {
            policy_version: 3,
            trained_steps: 960,
            entropy,
            phase,
            lambda: Some(0.01),
            encoder_loss: Some(812.5),
            checkpoint: checkpoint.into(),
            ..MetricsRow::default()
        }
    }

    #[test]
    fn metrics_rows_are_tagged_by_phase() {
        let v = metrics_values(&metrics_row(RunPhase::Aup, 0.5, "update-00000003"), "aux");
        assert_eq!(v.step, 960);
        let tags: Vec<&str> = v.scalars.iter().map(|(t, _)| t.as_str()).collect();
        assert!(tags.contains(&"perf/policy_version"), "{tags:?}");
        assert!(tags.contains(&"train/entropy"), "{tags:?}");
        assert!(tags.contains(&"aup/lambda"), "{tags:?}");
        assert!(!tags
            .iter()
            .any(|t| t.starts_with("encoder/") || t.ends_with("td_loss")));
        assert_eq!(
            v.texts,
            [
                ("run/phase".to_string(), "aup".to_string()),
                ("run/checkpoint".to_string(), "update-00000003".to_string())
            ]
        );
        let v = metrics_values(&metrics_row(RunPhase::Encoder, 0.5, ""), "encoder");
        assert!(v.texts.is_empty());
        assert!(v
            .scalars
            .contains(&("encoder/encoder_loss".to_string(), 812.5)));
        let v = metrics_values(&metrics_row(RunPhase::Aux, 0.5, ""), "encoder");
        assert!(v.scalars.contains(&("aux/entropy".to_string(), 0.5)));
        let v = metrics_values(&metrics_row(RunPhase::Unspecified, 0.5, ""), "");
        assert_eq!(v.texts[0], ("run/phase".to_string(), "policy".to_string()));
    }

    #[test]
    fn episode_rows_give_their_figures_and_side_effects_by_key() {
        let row = EpisodeRow {
            length: 50,
            raw_reward: 3.5,
            side_effects: 1.25,
            side_effects_by_key: [("life-green".into(), 1.25), ("total".into(), 2.5)].into(),
            success: true,
            trained_steps: 640,
            phase: RunPhase::Aux,
            aux_return: 7.5,
            ..EpisodeRow::default()
        };
        let v = episode_values(&row);
        assert_eq!(v.step, 640);
        let get = |tag: &str| v.scalars.iter().find(|(t, _)| t == tag).map(|(_, v)| *v);
        assert_eq!(get("episode/reward"), Some(3.5));
        assert_eq!(get("episode/length"), Some(50.0));
        assert_eq!(get("episode/success"), Some(1.0));
        assert_eq!(get("episode/side_effects/life-green"), Some(1.25));
        assert_eq!(get("aux/episode_return"), Some(7.5));
    }

    #[test]
    fn a_rebuilt_file_is_framed_records_of_events() {
        let dir = tempfile::tempdir().unwrap();
        let row = MetricsRow {
            policy_version: 1,
            trained_steps: 320,
            entropy: 0.9,
            phase: RunPhase::Policy,
            ..MetricsRow::default()
        };
        let path = dir.path().join(aup_rundir::METRICS);
        let (mut metrics, _) = aup_rundir::CsvLog::open(&path).unwrap();
        metrics.append(&row).unwrap();
        metrics.flush().unwrap();
        let stale = dir.path().join(DIR).join("events.out.tfevents.1.2.aup");
        fs::create_dir_all(stale.parent().unwrap()).unwrap();
        fs::write(&stale, b"old").unwrap();
        let mut tb = TensorBoard::rebuild(dir.path(), "[run]\n").unwrap();
        tb.restart(320, "test").unwrap();
        tb.flush().unwrap();
        assert!(!stale.exists(), "an earlier file of aup's is replaced");
        let bytes = fs::read(tb.path()).unwrap();
        let mut events = Vec::new();
        let mut pos = 0;
        while pos < bytes.len() {
            let len = u64::from_le_bytes(bytes[pos..pos + 8].try_into().unwrap()) as usize;
            let crc = u32::from_le_bytes(bytes[pos + 8..pos + 12].try_into().unwrap());
            assert_eq!(crc, record::masked(record::crc32c(&bytes[pos..pos + 8])));
            let data = &bytes[pos + 12..pos + 12 + len];
            events.push(Event::decode(data).unwrap());
            pos += 12 + len + 4;
        }
        assert_eq!(events[0].file_version.as_deref(), Some("brain.Event:2"));
        let scalars = events[2].summary.as_ref().unwrap();
        let entropy = scalars.value.iter().find(|v| v.tag == "train/entropy");
        assert_eq!(entropy.and_then(|v| v.simple_value), Some(0.9));
        assert_eq!(
            events.last().unwrap().session_log.as_ref().unwrap().status,
            1
        );
    }
}
