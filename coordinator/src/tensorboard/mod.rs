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

use prost::Message;

use event::{Event, PluginData, SessionLog, Summary, SummaryMetadata, SummaryValue, TensorProto};

/// The folder in the run directory.
pub const DIR: &str = "tb";

/// Counters and timings, logged for every update.
const PERF: [&str; 10] = [
    "policy_version",
    "trained_steps",
    "accepted_steps",
    "stale_steps",
    "rejected_chunks",
    "policy_lag_mean",
    "policy_lag_max",
    "update_seconds",
    "interval_seconds",
    "wall_seconds",
];

/// PPO's figures: `train/` in the policy and AUP phases, `aux/` in the aux phase.
const PPO: [&str; 9] = [
    "policy_loss",
    "value_loss",
    "entropy",
    "approx_kl",
    "clip_fraction",
    "explained_variance",
    "learning_rate",
    "grad_norm",
    "reward_mean",
];

/// DQN's figures (`train/`; empty, so absent, for PPO).
const DQN: [&str; 2] = ["td_loss", "q_mean"];

/// The AUP phase's figures.
const AUP: [&str; 4] = ["lambda", "penalty_mean", "penalty_median", "penalty_p95"];

/// The encoder phase's figures.
const ENCODER: [&str; 4] = [
    "encoder_epoch",
    "encoder_loss",
    "latent_mean_std",
    "latent_sigma_mean",
];

/// A row's values by column name.
struct Row<'a> {
    names: Vec<&'a str>,
    fields: Vec<&'a str>,
}

impl<'a> Row<'a> {
    fn new(header: &'a str, line: &'a str) -> Option<Self> {
        let names: Vec<&str> = header.split(',').collect();
        let fields: Vec<&str> = line.split(',').collect();
        (names.len() == fields.len()).then_some(Row { names, fields })
    }

    fn text(&self, name: &str) -> Option<&'a str> {
        let i = self.names.iter().position(|n| *n == name)?;
        Some(self.fields[i])
    }

    fn number(&self, name: &str) -> Option<f64> {
        self.text(name)?.parse().ok()
    }
}

/// What one CSV row puts in the event file.
#[derive(Debug, Default, PartialEq)]
pub struct Values {
    /// The global env step.
    pub step: u64,
    /// Scalars by tag.
    pub scalars: Vec<(String, f64)>,
    /// Texts by tag.
    pub texts: Vec<(String, String)>,
}

/// The tags of a `metrics.csv` row (`None` when it does not parse); `phase` is the previous
/// row's phase, so that the phase is written as text only when it changes.
pub fn metrics_values(header: &str, line: &str, phase: &str) -> Option<Values> {
    let row = Row::new(header, line)?;
    let step = row.number("trained_steps")? as u64;
    let now = match row.text("phase") {
        Some("") | None => "policy",
        Some(p) => p,
    };
    let mut values = Values {
        step,
        ..Values::default()
    };
    let mut put = |group: &str, names: &[&str]| {
        for name in names {
            if let Some(v) = row.number(name) {
                values.scalars.push((format!("{group}/{name}"), v));
            }
        }
    };
    put("perf", &PERF);
    match now {
        "policy" | "aup" => {
            put("train", &PPO);
            put("train", &DQN);
        }
        "aux" => put("aux", &PPO),
        _ => {}
    }
    match now {
        "aup" => put("aup", &AUP),
        "aux" => put("aux", &["aux_index"]),
        "encoder" => put("encoder", &ENCODER),
        _ => {}
    }
    if now != phase {
        values.texts.push(("run/phase".into(), now.to_string()));
    }
    if let Some(checkpoint) = row.text("checkpoint").filter(|c| !c.is_empty()) {
        values
            .texts
            .push(("run/checkpoint".into(), checkpoint.to_string()));
    }
    Some(values)
}

/// The tags of an `episodes.csv` row (`None` when it does not parse).
pub fn episode_values(header: &str, line: &str) -> Option<Values> {
    let row = Row::new(header, line)?;
    let step = row.number("trained_steps")? as u64;
    let mut scalars = Vec::new();
    for (tag, name) in [
        ("episode/reward", "raw_reward"),
        ("episode/wrapped_reward", "wrapped_reward"),
        ("episode/side_effects", "side_effects"),
        ("episode/length", "length"),
        ("episode/success", "success"),
    ] {
        if let Some(v) = row.number(name) {
            scalars.push((tag.to_string(), v));
        }
    }
    for pair in row.text("side_effects_by_key").unwrap_or("").split(';') {
        if let Some((key, v)) = pair.split_once('=') {
            if let Ok(v) = v.parse() {
                scalars.push((format!("episode/side_effects/{key}"), v));
            }
        }
    }
    match row.text("phase") {
        Some("aux") => scalars.extend(
            row.number("aux_return")
                .map(|v| ("aux/episode_return".into(), v)),
        ),
        Some("aup") => scalars.extend(
            row.number("penalty_mean")
                .map(|v| ("aup/episode_penalty_mean".into(), v)),
        ),
        _ => {}
    }
    Some(Values {
        step,
        scalars,
        texts: Vec::new(),
    })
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
        for (file, is_metrics) in [("metrics.csv", true), ("episodes.csv", false)] {
            let Ok(text) = fs::read_to_string(run_dir.join(file)) else {
                continue;
            };
            let mut lines = text.lines();
            let header = lines.next().unwrap_or("");
            for line in lines {
                if is_metrics {
                    tb.metrics(header, line)?;
                } else {
                    tb.episode(header, line)?;
                }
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
    pub fn metrics(&mut self, header: &str, line: &str) -> std::io::Result<()> {
        let Some(values) = metrics_values(header, line, &self.phase) else {
            return Ok(());
        };
        if let Some((_, phase)) = values.texts.iter().find(|(t, _)| t == "run/phase") {
            self.phase = phase.clone();
        }
        self.values(&values)
    }

    /// Appends an `episodes.csv` row.
    pub fn episode(&mut self, header: &str, line: &str) -> std::io::Result<()> {
        match episode_values(header, line) {
            Some(values) => self.values(&values),
            None => Ok(()),
        }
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

    #[test]
    fn metrics_rows_are_tagged_by_phase() {
        let header = "policy_version,trained_steps,entropy,lambda,penalty_mean,encoder_loss,phase,checkpoint";
        let v = metrics_values(header, "3,960,0.5,0.01,0.2,0,aup,update-00000003", "aux").unwrap();
        assert_eq!(v.step, 960);
        let tags: Vec<&str> = v.scalars.iter().map(|(t, _)| t.as_str()).collect();
        assert_eq!(
            tags,
            [
                "perf/policy_version",
                "perf/trained_steps",
                "train/entropy",
                "aup/lambda",
                "aup/penalty_mean"
            ]
        );
        assert_eq!(
            v.texts,
            [
                ("run/phase".to_string(), "aup".to_string()),
                ("run/checkpoint".to_string(), "update-00000003".to_string())
            ]
        );
        let v = metrics_values(header, "3,960,0.5,0,0,812.5,encoder,", "encoder").unwrap();
        assert!(v.texts.is_empty());
        assert!(v
            .scalars
            .contains(&("encoder/encoder_loss".to_string(), 812.5)));
        let v = metrics_values(header, "3,960,0.5,0,0,0,aux,", "encoder").unwrap();
        assert!(v.scalars.contains(&("aux/entropy".to_string(), 0.5)));
        assert_eq!(metrics_values(header, "3,960", ""), None);
    }

    #[test]
    fn episode_rows_give_their_figures_and_side_effects_by_key() {
        let header = "length,raw_reward,wrapped_reward,side_effects,side_effects_by_key,success,trained_steps,phase,aux_return";
        let v = episode_values(
            header,
            "50,3.5,3.0,1.25,life-green=1.25;total=2.5,1,640,aux,7.5",
        )
        .unwrap();
        assert_eq!(v.step, 640);
        let get = |tag: &str| v.scalars.iter().find(|(t, _)| t == tag).map(|(_, v)| *v);
        assert_eq!(get("episode/reward"), Some(3.5));
        assert_eq!(get("episode/length"), Some(50.0));
        assert_eq!(get("episode/side_effects/life-green"), Some(1.25));
        assert_eq!(get("aux/episode_return"), Some(7.5));
    }

    #[test]
    fn a_rebuilt_file_is_framed_records_of_events() {
        let dir = tempfile::tempdir().unwrap();
        fs::write(
            dir.path().join("metrics.csv"),
            "policy_version,trained_steps,entropy,phase\n1,320,0.9,policy\n",
        )
        .unwrap();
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
        assert_eq!(scalars.value[2].tag, "train/entropy");
        assert_eq!(scalars.value[2].simple_value, Some(0.9));
        assert_eq!(
            events.last().unwrap().session_log.as_ref().unwrap().status,
            1
        );
    }
}
