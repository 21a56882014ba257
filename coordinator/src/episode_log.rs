//! The run's episode log (`episodes.csv`): one line per episode, flushed as it arrives, read
//! back on resume so that no episode is counted twice.

use std::collections::HashSet;
use std::fs::{self, File, OpenOptions};
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

use aup_proto::v1::Episode;

use crate::csv_row::{self, Column};
use crate::CoordinatorError;

/// One line of the log: an episode with its key and what the coordinator adds.
struct EpisodeRow<'a> {
    key: EpisodeKey,
    episode: &'a Episode,
    trained_steps: u64,
    wall_seconds: f64,
}

macro_rules! col {
    ($name:ident, $row:ident => $value:expr) => {
        Column {
            name: stringify!($name),
            value: |$row: &EpisodeRow| $value.to_string(),
        }
    };
}

/// The columns, in order; new columns go at the end so that old logs stay a prefix.
fn columns<'a>() -> [Column<EpisodeRow<'a>>; 20] {
    [
        col!(slot, r => r.key.0),
        col!(incarnation, r => r.key.1),
        col!(episode_index, r => r.key.2),
        col!(env_id, r => r.episode.env_id),
        col!(level_id, r => clean(&r.episode.level_id)),
        col!(length, r => r.episode.length),
        col!(raw_reward, r => r.episode.raw_reward),
        col!(wrapped_reward, r => r.episode.wrapped_reward),
        col!(side_effects, r => r.episode.side_effects),
        col!(side_effects_by_key, r => by_key(r.episode)),
        col!(success, r => r.episode.success as u8),
        col!(policy_version, r => r.episode.policy_version),
        col!(trained_steps, r => r.trained_steps),
        col!(actor_env_steps, r => r.episode.actor_env_steps),
        col!(wall_seconds, r => format!("{:.3}", r.wall_seconds)),
        col!(phase, r => phase_name(r.episode.phase, r.episode.aux_index)),
        col!(aux_index, r => r.episode.aux_index),
        col!(lambda, r => r.episode.lambda),
        col!(penalty_mean, r => r.episode.penalty_mean),
        col!(aux_return, r => r.episode.aux_return),
    ]
}

/// The header line of `episodes.csv`.
pub fn header() -> String {
    csv_row::header(&columns())
}

fn column(name: &str) -> usize {
    csv_row::position(&columns(), name).expect("a column of episodes.csv")
}

/// The side effects by key, `key=value` joined by `;`, keys sorted.
fn by_key(episode: &Episode) -> String {
    let mut keys: Vec<_> = episode.side_effects_by_key.iter().collect();
    keys.sort_by(|a, b| a.0.cmp(b.0));
    keys.iter()
        .map(|(k, v)| format!("{}={v}", clean(k)))
        .collect::<Vec<_>>()
        .join(";")
}

/// An episode's identity in the run.
pub type EpisodeKey = (u32, u64, u64);

/// One logged episode's numbers (what the status and the resume need).
#[derive(Clone, Debug, PartialEq)]
pub struct LoggedEpisode {
    /// (slot, incarnation, episode index).
    pub key: EpisodeKey,
    /// Steps.
    pub length: u64,
    /// Raw game reward.
    pub raw_reward: f64,
    /// Side-effect total.
    pub side_effects: f64,
}

/// Appends episodes to `episodes.csv`.
pub struct EpisodeLog {
    path: PathBuf,
    writer: BufWriter<File>,
}

impl EpisodeLog {
    /// Opens (creating with a header) the log; on an existing file a half-written last line,
    /// left by a crash, is cut off first. Returns the log and the episodes already in it.
    pub fn open(path: &Path) -> Result<(Self, Vec<LoggedEpisode>), CoordinatorError> {
        let io = |source| CoordinatorError::Io {
            path: path.to_path_buf(),
            source,
        };
        let mut existing = Vec::new();
        if path.exists() {
            let text = fs::read_to_string(path).map_err(io)?;
            let complete = match text.rfind('\n') {
                Some(end) => &text[..=end],
                None => "",
            };
            if complete.len() != text.len() {
                tracing::warn!(path = %path.display(), "cutting a half-written last line");
                fs::write(path, complete).map_err(io)?;
            }
            let complete = &upgrade(path, complete)?;
            existing = parse_log(path, complete)?;
        }
        let fresh = !path.exists() || fs::metadata(path).map_err(io)?.len() == 0;
        let file = OpenOptions::new()
            .create(true)
            .append(true)
            .open(path)
            .map_err(io)?;
        let mut log = EpisodeLog {
            path: path.to_path_buf(),
            writer: BufWriter::new(file),
        };
        if fresh {
            writeln!(log.writer, "{}", header()).map_err(io)?;
            log.writer.flush().map_err(io)?;
        }
        Ok((log, existing))
    }

    /// Appends one episode (not yet flushed); returns its line.
    pub fn append(
        &mut self,
        key: EpisodeKey,
        episode: &Episode,
        trained_steps: u64,
        wall_seconds: f64,
    ) -> Result<String, CoordinatorError> {
        let row = EpisodeRow {
            key,
            episode,
            trained_steps,
            wall_seconds,
        };
        let line = csv_row::row(&columns(), &row);
        writeln!(self.writer, "{line}").map_err(|source| CoordinatorError::Io {
            path: self.path.clone(),
            source,
        })?;
        Ok(line)
    }

    /// Flushes to the OS (after each report, so a crash loses nothing acknowledged).
    pub fn flush(&mut self) -> Result<(), CoordinatorError> {
        self.writer.flush().map_err(|source| CoordinatorError::Io {
            path: self.path.clone(),
            source,
        })
    }
}

/// The `phase` column: the phase's short name ("" for none).
pub fn phase_name(phase: i32, aux_index: u32) -> &'static str {
    aup_proto::Phase::decode(phase, aux_index)
        .map(aup_proto::Phase::name)
        .unwrap_or("")
}

/// The episodes of a log's complete lines, read only: what a stopped run's status shows. An
/// older log is read as [`EpisodeLog::open`] would upgrade it, without rewriting it.
pub fn read(path: &Path) -> Result<Vec<LoggedEpisode>, CoordinatorError> {
    let text = fs::read_to_string(path).map_err(|source| CoordinatorError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    let complete = match text.rfind('\n') {
        Some(end) => &text[..=end],
        None => "",
    };
    parse_log(path, upgraded(complete).as_deref().unwrap_or(complete))
}

fn parse_log(path: &Path, text: &str) -> Result<Vec<LoggedEpisode>, CoordinatorError> {
    text.lines()
        .enumerate()
        .skip(1)
        .map(|(number, line)| {
            parse_line(line).ok_or_else(|| CoordinatorError::Corrupt {
                path: path.to_path_buf(),
                why: format!("line {} does not parse: {line:?}", number + 1),
            })
        })
        .collect()
}

/// A log written before the phase columns existed (its header a prefix of [`header`]) gets
/// them, empty, so that old and new rows have the same columns; written atomically.
fn upgrade(path: &Path, text: &str) -> Result<String, CoordinatorError> {
    let Some(out) = upgraded(text) else {
        return Ok(text.to_string());
    };
    let missing = columns().len() - text.lines().next().unwrap_or("").split(',').count();
    let tmp = path.with_extension("csv.tmp");
    let io = |source| CoordinatorError::Io {
        path: path.to_path_buf(),
        source,
    };
    fs::write(&tmp, &out).map_err(io)?;
    fs::rename(&tmp, path).map_err(io)?;
    tracing::info!(path = %path.display(), columns = missing, "added the phase columns to an older episode log");
    Ok(out)
}

/// `text` with the phase columns added, when its header lacks them.
fn upgraded(text: &str) -> Option<String> {
    let (header, full) = (text.lines().next().unwrap_or(""), self::header());
    if header == full || header.is_empty() || !full.starts_with(&format!("{header},")) {
        return None;
    }
    let have = header.split(',').count();
    // Empty phase, and 0 for the numbers (aux index, lambda, penalty, aux return).
    let pad: String = columns()
        .iter()
        .skip(have)
        .map(|column| {
            if column.name == "phase" {
                ",".to_string()
            } else {
                ",0".to_string()
            }
        })
        .collect();
    let mut out = format!("{full}\n");
    for line in text.lines().skip(1) {
        out.push_str(line);
        out.push_str(&pad);
        out.push('\n');
    }
    Some(out)
}

/// Keeps a field free of the separators.
fn clean(text: &str) -> String {
    text.replace([',', ';', '\n', '\r', '='], "_")
}

fn parse_line(line: &str) -> Option<LoggedEpisode> {
    let fields: Vec<&str> = line.split(',').collect();
    if fields.len() != columns().len() {
        return None;
    }
    let field = |name: &str| fields[column(name)];
    Some(LoggedEpisode {
        key: (
            field("slot").parse().ok()?,
            field("incarnation").parse().ok()?,
            field("episode_index").parse().ok()?,
        ),
        length: field("length").parse().ok()?,
        raw_reward: field("raw_reward").parse().ok()?,
        side_effects: field("side_effects").parse().ok()?,
    })
}

/// The keys of logged episodes, for deduplication.
pub fn keys(episodes: &[LoggedEpisode]) -> HashSet<EpisodeKey> {
    episodes.iter().map(|e| e.key).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn episode(index: u64) -> Episode {
        Episode {
            episode_index: index,
            env_id: 3,
            level_id: "append-still-easy/seed-0/1".into(),
            length: 1000,
            raw_reward: 2.5,
            wrapped_reward: 1.5,
            side_effects: 0.25,
            side_effects_by_key: [("life-green".to_string(), 0.25)].into(),
            success: true,
            policy_version: 4,
            actor_env_steps: 8000,
            phase: aup_proto::v1::RunPhase::Aup as i32,
            lambda: 0.05,
            penalty_mean: 0.125,
            ..Episode::default()
        }
    }

    #[test]
    fn an_older_log_gets_the_new_columns_and_keeps_its_episodes() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("episodes.csv");
        let full = header();
        let old_header = full.split(",phase,").next().unwrap();
        fs::write(
            &path,
            format!(
                "{old_header}\n1,5,0,13,lvl,904,4,-33.3,2.5,life-green=2.5,0,7,320,8000,1.000\n"
            ),
        )
        .unwrap();
        let (mut log, existing) = EpisodeLog::open(&path).unwrap();
        assert_eq!(existing.len(), 1);
        assert_eq!(existing[0].key, (1, 5, 0));
        log.append((1, 5, 1), &episode(1), 640, 2.0).unwrap();
        log.flush().unwrap();
        let text = fs::read_to_string(&path).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines[0], full);
        let columns = columns().len();
        assert!(
            lines.iter().all(|l| l.split(',').count() == columns),
            "{text}"
        );
        assert!(lines[1].ends_with(",1.000,,0,0,0,0"), "{text}");
    }

    #[test]
    fn episodes_survive_a_reopen_and_a_torn_last_line_is_cut() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("episodes.csv");
        let (mut log, existing) = EpisodeLog::open(&path).unwrap();
        assert!(existing.is_empty());
        log.append((1, 2, 0), &episode(0), 320, 1.0).unwrap();
        log.append((1, 2, 1), &episode(1), 320, 1.0).unwrap();
        log.flush().unwrap();
        drop(log);
        let mut text = fs::read_to_string(&path).unwrap();
        assert!(text.lines().nth(1).unwrap().contains("life-green=0.25"));
        assert!(
            text.lines()
                .nth(1)
                .unwrap()
                .ends_with(",aup,0,0.05,0.125,0"),
            "{text}"
        );
        text.push_str("1,2,2,3,lev");
        fs::write(&path, &text).unwrap();
        let (_, existing) = EpisodeLog::open(&path).unwrap();
        assert_eq!(existing.len(), 2);
        assert_eq!(existing[1].key, (1, 2, 1));
        assert_eq!(existing[1].raw_reward, 2.5);
        assert!(fs::read_to_string(&path).unwrap().ends_with('\n'));
    }

    #[test]
    fn a_corrupt_line_is_named() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("episodes.csv");
        fs::write(&path, format!("{}\nnot,a,line\n", header())).unwrap();
        let e = EpisodeLog::open(&path).err().unwrap().to_string();
        assert!(e.contains("line 2"), "{e}");
    }
}
