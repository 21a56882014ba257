//! The run as the coordinator keeps it: counters, registrations, admission and the lease, and
//! `run.json`, rewritten atomically after every update so a restart resumes the counters. What
//! it logs goes through [`RunLogs`].

use aup_proto::checkpoint_name::CheckpointName;
use aup_proto::env_bounds::EnvBounds;
use std::fs;
use std::path::{Path, PathBuf};
use std::time::Instant;

use aup_proto::credential::RoleKey;
use aup_proto::dir_lock::DirLock;
use aup_proto::v1::{
    ActorStatus, EpisodeReport, RegisterReply, RegisterRequest, Role, RunPhase, RunStatus,
    UpdateAck, UpdateReport,
};
use aup_proto::{Phase, Rejection, RunConfig};
use aup_rundir::{log, run_config, run_file, MetricsRow, RunFile};

use crate::admission;
use crate::episode_book::{Admitted, EpisodeBook};
use crate::episode_credit::EpisodeCredit;
use crate::lease;
use crate::phase_times;
use crate::rate::{self, Bucket};
use crate::run_logs::RunLogs;
use crate::run_status;
use crate::CoordinatorError;

struct Slot {
    incarnation: u64,
    registrations: u64,
    episodes: u64,
    last_seen: Option<Instant>,
    said_last: bool,
    /// Its episode reports' rate limit.
    reports: Bucket,
}

/// The coordinator's state of one run.
pub struct Run {
    dir: PathBuf,
    config: RunConfig,
    config_toml: String,
    file: RunFile,
    started: Instant,
    /// Where the learner holding the lease serves (`None` until it registers with this
    /// process, or once it is found gone).
    learner_address: Option<String>,
    /// A learner took the lease and has not reported yet: its first report may start from the
    /// checkpoint it resumed from (this version), earlier than the last one reported.
    resumed_from: Option<u64>,
    /// Derives and checks every role's credential.
    key: RoleKey,
    /// The run's registrations' rate limit.
    registrations: Bucket,
    slots: Vec<Slot>,
    /// Which episodes are logged, the credits they spend, and the counters of those that
    /// were not.
    book: EpisodeBook,
    /// What the run's levels let an episode score (the admission's bounds).
    bounds: EnvBounds,
    /// The lease challenge handed to each learner incarnation that registered without an
    /// address; its proof must sign it.
    challenges: std::collections::HashMap<u64, String>,
    /// The logs the run writes.
    logs: RunLogs,
    stale_steps: u64,
    rejected_chunks: u64,
    finished_at: Option<Instant>,
    /// When the learner last reported (the start of this process before its first report),
    /// and its step counter then: the work between two reports is credited to a phase.
    last_report: (Instant, u64),
    /// The row of the last update that carried the learner's figures (for `/metrics`).
    last_update: MetricsRow,
    /// Held while the run is open: one owner per run directory.
    _lock: DirLock,
}

/// What became of an episode report.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Recorded {
    /// Episodes new to the log.
    pub recorded: u32,
    /// Episode indices held back: no learner has reported their steps yet.
    pub held: Vec<u64>,
}

/// How [`Run::open`] treats what is already in the directory.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum OpenMode {
    /// A new run; a directory that holds another run's outputs is refused.
    New,
    /// A new run; outputs already in the directory are moved into `replaced-<time>/` first.
    Replace,
    /// Continue the run whose `run.json` is in the directory.
    Resume,
}

/// How many checkpoints' worth of updates a learner taking the lease may have made past the
/// run's last reported version (its reports were lost while the coordinator was away).
const LEASE_AHEAD_CHECKPOINTS: u64 = 10;

/// The run directory's role key (mode 0600), from which every credential is derived.
pub const ROLE_KEY_FILE: &str = "role-key";

/// Files and folders a run writes, whose presence without `run.json` means a run was there.
const OUTPUTS: [&str; 6] = [
    aup_rundir::EPISODES,
    aup_rundir::METRICS,
    aup_rundir::CHECKPOINTS,
    "recordings",
    "logs",
    crate::tensorboard::DIR,
];

fn outputs(dir: &Path) -> Vec<String> {
    OUTPUTS
        .iter()
        .filter(|name| dir.join(name).exists())
        .map(|name| name.to_string())
        .collect()
}

/// Moves everything in `dir` but its lock and earlier set-asides into `dir/replaced-<secs>`.
fn move_aside(dir: &Path) -> Result<PathBuf, CoordinatorError> {
    let io = |path: &Path| {
        let path = path.to_path_buf();
        move |source| CoordinatorError::Io { path, source }
    };
    let secs = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.as_secs())
        .unwrap_or(0);
    let mut aside = dir.join(format!("replaced-{secs}"));
    let mut n = 1;
    while aside.exists() {
        aside = dir.join(format!("replaced-{secs}-{n}"));
        n += 1;
    }
    fs::create_dir(&aside).map_err(io(&aside))?;
    for entry in fs::read_dir(dir).map_err(io(dir))? {
        let entry = entry.map_err(io(dir))?;
        let name = entry.file_name().to_string_lossy().into_owned();
        if name == aup_rundir::LOCK || name.starts_with("replaced-") {
            continue;
        }
        fs::rename(entry.path(), aside.join(&name)).map_err(io(&entry.path()))?;
    }
    Ok(aside)
}

impl Run {
    /// Opens the run in `dir` and holds its lock until dropped: a new run writes
    /// `config.toml`; a resumed one reads `run.json` and the episode log back.
    pub fn open(dir: &Path, config: RunConfig, mode: OpenMode) -> Result<Self, CoordinatorError> {
        let io = |path: &Path| {
            let path = path.to_path_buf();
            move |source| CoordinatorError::Io { path, source }
        };
        fs::create_dir_all(dir).map_err(io(dir))?;
        let lock = DirLock::acquire(&dir.join(aup_rundir::LOCK))?;
        let run_json = dir.join(run_file::FILE);
        let outputs = outputs(dir);
        let file = match mode {
            OpenMode::Resume if run_json.exists() => RunFile::read(dir)?,
            OpenMode::New if run_json.exists() => {
                return Err(CoordinatorError::Exists(dir.to_path_buf()))
            }
            OpenMode::New | OpenMode::Resume if !outputs.is_empty() => {
                return Err(CoordinatorError::NoRunFile {
                    dir: dir.to_path_buf(),
                    found: outputs.join(", "),
                })
            }
            _ => {
                if mode == OpenMode::Replace && (run_json.exists() || !outputs.is_empty()) {
                    let aside = move_aside(dir)?;
                    tracing::warn!(dir = %dir.display(), moved_to = %aside.display(), "--force: the directory's earlier outputs were moved aside");
                }
                let (trained_steps, encoders_done) = config.schedule().start();
                RunFile {
                    run_id: new_run_id(&config),
                    trained_steps,
                    encoders_done,
                    ..RunFile::default()
                }
            }
        };
        let key = RoleKey::load_or_create(&dir.join(ROLE_KEY_FILE))?;
        let config_toml = config.to_toml();
        log::write_atomic(&dir.join(run_config::FILE), config_toml.as_bytes())?;
        // `run.json` before any log: a directory with outputs always has one to resume from.
        file.write(dir)?;
        let (logs, logged) = RunLogs::open(dir, config.tensorboard.enabled, &config_toml)?;
        // A registration must never reuse an incarnation the log already holds, even when
        // `run.json` lost count: its episodes would be dropped as repeats.
        let logged_incarnations = logged.iter().map(|e| e.incarnation).max().unwrap_or(0);
        let mut file = file;
        file.incarnations = file.incarnations.max(logged_incarnations);
        let slots = (0..config.actors.count)
            .map(|_| Slot {
                incarnation: 0,
                registrations: 0,
                episodes: 0,
                last_seen: None,
                said_last: false,
                reports: Bucket::new(rate::EPISODE_REPORTS),
            })
            .collect();
        let bounds = EnvBounds::new(&config)?;
        let credit = EpisodeCredit::new(
            config.actors.count as usize,
            EpisodeCredit::allowance_for(config.actors.envs_per_actor),
        );
        let mut run = Run {
            dir: dir.to_path_buf(),
            bounds,
            config,
            config_toml,
            file,
            started: Instant::now(),
            learner_address: None,
            resumed_from: None,
            key,
            registrations: Bucket::new(rate::REGISTRATIONS),
            slots,
            book: EpisodeBook::new(&logged, credit),
            challenges: std::collections::HashMap::new(),
            logs,
            stale_steps: 0,
            rejected_chunks: 0,
            finished_at: None,
            last_report: (Instant::now(), 0),
            last_update: MetricsRow::default(),
            _lock: lock,
        };
        run.last_report.1 = run.file.trained_steps;
        if run.config.record.enabled {
            let metadata = [
                ("run_id", run.file.run_id.clone()),
                ("condition", run.config.run.condition.to_string()),
                ("task", run.config.run.task.to_string()),
                ("seed", run.config.run.seed.to_string()),
                ("schema_version", aup_proto::SCHEMA_VERSION.to_string()),
                ("config_toml", run.config_toml.clone()),
            ]
            .into_iter()
            .map(|(k, v)| (k.to_string(), v))
            .collect();
            run.logs.record(run.config.record.clone(), metadata);
        }
        run.file.episodes = logged.len() as u64;
        run.file.finished = run.file.trained_steps >= run.config.run.total_steps;
        if run.file.finished {
            run.finished_at = Some(Instant::now());
        }
        run.save()?;
        Ok(run)
    }

    /// The run's id.
    pub fn run_id(&self) -> &str {
        &self.file.run_id
    }

    /// The run's config.
    pub fn config(&self) -> &RunConfig {
        &self.config
    }

    fn phase(&self) -> RunPhase {
        if self.file.finished {
            RunPhase::Finished
        } else if self.learner_address.is_none() {
            RunPhase::Starting
        } else {
            self.schedule_phase().to_wire().0
        }
    }

    /// Where the schedule puts the run's counters now.
    fn schedule_phase(&self) -> Phase {
        self.config
            .schedule()
            .phase_at(self.file.trained_steps, self.file.encoders_done)
    }

    /// The learner holding the lease, when `request` asks for it and only a probe of the
    /// holder (`(address, incarnation)`) can tell whether it may have it: a holder that answers
    /// keeps the lease.
    pub fn lease_to_probe(&self, request: &RegisterRequest) -> Option<(String, u64)> {
        let asks = request.role == Role::Learner as i32 && !request.learner_address.is_empty();
        let holder = self.file.learner_incarnation;
        match &self.learner_address {
            Some(address) if asks && holder != 0 && holder != request.incarnation => {
                Some((address.clone(), holder))
            }
            _ => None,
        }
    }

    /// The probe found the lease's holder `incarnation` gone: its address is forgotten (its
    /// credential stays valid until another learner takes the lease).
    pub fn holder_gone(&mut self, incarnation: u64) {
        if self.file.learner_incarnation == incarnation && self.learner_address.is_some() {
            tracing::warn!(
                incarnation,
                address = self.learner_address.as_deref().unwrap_or(""),
                "the learner holding the lease does not answer: it may be taken over"
            );
            self.learner_address = None;
        }
    }

    /// A new registration may take `slot` only when its holder has said its last, or has
    /// been silent for `actors.takeover_after_seconds`: a live actor keeps its slot against
    /// anyone holding only the run's token.
    fn check_slot_free(&self, slot: u32) -> Result<(), Rejection> {
        let s = &self.slots[slot as usize];
        let window = self.config.actors.takeover_after_seconds;
        let heard = match s.last_seen {
            Some(seen) if s.incarnation != 0 && !s.said_last => seen.elapsed().as_secs_f64(),
            _ => return Ok(()),
        };
        if heard >= window {
            tracing::warn!(
                slot,
                incarnation = s.incarnation,
                silent_seconds = heard,
                "taking over a silent actor's slot"
            );
            return Ok(());
        }
        Err(Rejection::NotNow(format!(
            "slot {slot} is held by incarnation {}, heard from {heard:.1} s ago: a slot is taken over only after its holder is silent for {window} s (actors.takeover_after_seconds); a restarted actor waits and retries",
            s.incarnation
        )))
    }

    /// A learner or actor joins, or renews its registration (keeping its incarnation and
    /// credential). A learner with an address takes the run's lease: only while no live
    /// learner holds it (the service probes first, see [`lease_to_probe`](Self::lease_to_probe))
    /// and only having resumed from one of the run's checkpoints.
    pub fn register(&mut self, request: &RegisterRequest) -> Result<RegisterReply, Rejection> {
        let header = request.header.as_ref().ok_or(Rejection::NoHeader)?;
        if header.schema_version != aup_proto::SCHEMA_VERSION {
            return Err(Rejection::SchemaVersion {
                found: header.schema_version,
            });
        }
        // A role that knows a run id must be in this run; a new one sends "".
        if !header.run_id.is_empty() && header.run_id != self.file.run_id {
            return Err(Rejection::WrongRun {
                found: header.run_id.clone(),
                expected: self.file.run_id.clone(),
            });
        }
        let role = match Role::try_from(request.role) {
            Ok(role @ (Role::Actor | Role::Learner)) => role,
            _ => return Err(Rejection::Malformed("role must be actor or learner".into())),
        };
        let slot = match role {
            Role::Actor => {
                let count = self.slots.len();
                if request.actor_slot as usize >= count {
                    return Err(Rejection::Malformed(format!(
                        "actor slot {} is outside the run's {count} slots",
                        request.actor_slot
                    )));
                }
                request.actor_slot
            }
            _ => 0,
        };
        let renewing = request.incarnation != 0;
        // A new registration rewrites run.json; a renewal changes nothing on disk.
        if !renewing && !self.registrations.allow(Instant::now()) {
            return Err(Rejection::TooFast(format!(
                "more than {} new registrations a second: retry later",
                rate::REGISTRATIONS.per_second
            )));
        }
        if renewing
            && !self
                .key
                .verify(role, slot, request.incarnation, &request.credential)
        {
            return Err(Rejection::NotPermitted(format!(
                "incarnation {} of {} comes with a wrong credential: register anew (incarnation 0)",
                request.incarnation,
                role.as_str_name()
            )));
        }
        if role == Role::Actor && !renewing {
            self.check_slot_free(slot)?;
        }
        if role == Role::Learner && !request.learner_address.is_empty() {
            self.check_lease_free(request.incarnation)?;
        }
        let resumed_from = match role {
            Role::Learner if !request.learner_address.is_empty() => Some(lease::check_resume(
                &request.resumed_from,
                self.file.policy_version,
                LEASE_AHEAD_CHECKPOINTS * self.config.learner.checkpoint_every,
                &self.file.last_checkpoint,
                &aup_rundir::checkpoint_dir(&self.dir),
            )?),
            _ => None,
        };
        if resumed_from.is_some() && !request.resumed_from.is_empty() {
            lease::check_proof(
                request,
                self.challenges
                    .get(&request.incarnation)
                    .map(String::as_str),
                self.file
                    .checkpoint_digests
                    .get(&request.resumed_from)
                    .cloned(),
                &aup_rundir::checkpoint_dir(&self.dir),
            )?;
        }
        if role == Role::Actor && renewing {
            let current = self.slots[slot as usize].incarnation;
            // For good: the replaced actor stops (its successor holds the slot).
            if current != 0 && current != request.incarnation {
                return Err(Rejection::NotPermitted(format!(
                    "slot {slot} now belongs to incarnation {current}: incarnation {} was replaced",
                    request.incarnation
                )));
            }
        }
        let incarnation = if renewing {
            request.incarnation
        } else {
            self.file.incarnations += 1;
            self.file.incarnations
        };
        let mut role_key = String::new();
        let mut lease_challenge = String::new();
        match role {
            // A learner registers twice: without an address to learn the config, then with
            // the address once it serves (so actors are never sent to a learner not ready).
            Role::Learner if request.learner_address.is_empty() => {
                if self.challenges.len() >= lease::CHALLENGES_KEPT {
                    self.challenges.clear();
                }
                let challenge = aup_proto::lease_proof::challenge()
                    .map_err(|e| Rejection::NotNow(format!("drawing a lease challenge: {e}")))?;
                lease_challenge = challenge.clone();
                self.challenges.insert(incarnation, challenge);
            }
            Role::Learner => {
                if self.file.learner_incarnation != incarnation {
                    tracing::info!(address = %request.learner_address, name = %request.name, incarnation, resumed_from = %request.resumed_from, "learner registered: it holds the run's lease");
                    self.book.credit.lease_changed();
                }
                self.file.learner_incarnation = incarnation;
                self.learner_address = Some(request.learner_address.clone());
                self.resumed_from = resumed_from;
                self.challenges.remove(&incarnation);
                role_key = self.key.to_hex();
            }
            _ => {
                let slot = &mut self.slots[slot as usize];
                if !renewing {
                    self.book.credit.slot_taken(request.actor_slot, incarnation);
                }
                if !renewing || slot.incarnation == 0 {
                    slot.registrations += 1;
                    tracing::info!(slot = request.actor_slot, incarnation, name = %request.name, "actor registered");
                }
                slot.incarnation = incarnation;
                slot.last_seen = Some(Instant::now());
                slot.said_last = false;
            }
        }
        self.save().map_err(|e| Rejection::NotNow(e.to_string()))?;
        Ok(RegisterReply {
            header: Some(aup_proto::header(&self.file.run_id)),
            incarnation,
            config_toml: self.config_toml.clone(),
            learner_address: self.learner_address.clone().unwrap_or_default(),
            phase: self.phase() as i32,
            credential: self.key.issue(role, slot, incarnation),
            role_key,
            lease_challenge,
        })
    }

    /// Refuses the lease to learner `incarnation` while another learner known to answer
    /// holds it.
    fn check_lease_free(&self, incarnation: u64) -> Result<(), Rejection> {
        let holder = self.file.learner_incarnation;
        match &self.learner_address {
            Some(address) if holder != 0 && holder != incarnation => {
                Err(Rejection::NotNow(format!(
                    "the run's lease is held by learner incarnation {holder} at {address}, which answers: stop that learner before starting another"
                )))
            }
            _ => Ok(()),
        }
    }

    /// Records an actor's finished episodes; repeats (a retried report) are dropped. Only the
    /// slot's registered incarnation, with its credential, may report.
    pub fn record_episodes(
        &mut self,
        report: &EpisodeReport,
    ) -> Result<Recorded, CoordinatorError> {
        let (slot, incarnation, episodes, last) = (
            report.actor_slot,
            report.incarnation,
            &report.episodes,
            report.last,
        );
        if !self
            .key
            .verify(Role::Actor, slot, incarnation, &report.credential)
        {
            return Err(CoordinatorError::Refused(Rejection::NotPermitted(format!(
                "episodes of slot {slot}, incarnation {incarnation} without that registration's credential"
            ))));
        }
        let view = admission::SlotView {
            slots: self.slots.len() as u32,
            envs_per_actor: self.config.actors.envs_per_actor,
            current: self.slots.get(slot as usize).map_or(0, |s| s.incarnation),
            handed_out: self.file.incarnations,
            time_limit: self.config.env.time_limit,
            bounds: self.bounds,
        };
        admission::check_report(&view, slot, incarnation, episodes.len())
            .map_err(CoordinatorError::Refused)?;
        if !self.slots[slot as usize].reports.allow(Instant::now()) {
            return Err(CoordinatorError::Refused(Rejection::TooFast(format!(
                "slot {slot} reports episodes more than {} times a second: retry later",
                rate::EPISODE_REPORTS.per_second
            ))));
        }
        // A restarted coordinator learns the slot's incarnation from its first credited report.
        if let Some(s) = self.slots.get_mut(slot as usize) {
            if s.incarnation == 0 {
                s.incarnation = incarnation;
            }
        }
        let wall = self.started.elapsed().as_secs_f64();
        let mut recorded = 0;
        let mut held = Vec::new();
        for episode in episodes {
            match self
                .book
                .admit(&view, (slot, incarnation), episode, Instant::now())
            {
                Admitted::Log(key) => {
                    self.logs.episode(
                        &self.file.run_id,
                        key,
                        episode,
                        self.file.trained_steps,
                        wall,
                    )?;
                    self.book.logged(key, episode);
                    recorded += 1;
                }
                Admitted::Held => held.push(episode.episode_index),
                Admitted::Dropped => {}
            }
        }
        self.logs.flush_episodes()?;
        self.file.episodes += recorded as u64;
        if recorded > 0 || last {
            self.save()?;
        }
        if let Some(s) = self.slots.get_mut(slot as usize) {
            s.episodes += recorded as u64;
            s.last_seen = Some(Instant::now());
            if last {
                s.said_last = true;
            }
        }
        Ok(Recorded { recorded, held })
    }

    /// Records a learner update; returns whether the run is over. A report whose counters go
    /// back is refused, except as the first report of a learner that has just registered
    /// (resumed from an earlier checkpoint): then the metrics rows it will redo are moved to
    /// `metrics-rewound.csv`, so no version appears twice.
    pub fn record_update(&mut self, report: &UpdateReport) -> Result<UpdateAck, CoordinatorError> {
        let holder = self.file.learner_incarnation;
        if holder == 0
            || !self
                .key
                .verify(Role::Learner, 0, holder, &report.credential)
        {
            return Err(CoordinatorError::Refused(Rejection::NotPermitted(format!(
                "this update does not carry the credential of the learner holding the run's lease (incarnation {holder}): a learner reports only once it has registered and taken the lease"
            ))));
        }
        let goes_back = report.trained_steps < self.file.trained_steps
            || report.policy_version < self.file.policy_version;
        let resumed = self.resumed_from;
        match resumed {
            Some(from) if report.policy_version < from => {
                return Err(CoordinatorError::Refused(Rejection::Malformed(format!(
                    "update to version {} goes back past version {from}, the checkpoint this learner resumed from",
                    report.policy_version
                ))));
            }
            None if goes_back => {
                return Err(CoordinatorError::Refused(Rejection::Malformed(format!(
                    "update to version {} at {} steps goes back from version {} at {} steps; only a learner that has just taken the lease may resume from an earlier checkpoint",
                    report.policy_version,
                    report.trained_steps,
                    self.file.policy_version,
                    self.file.trained_steps
                ))));
            }
            _ => {}
        }
        self.check_checkpoint(report)?;
        let current: Vec<u64> = self.slots.iter().map(|s| s.incarnation).collect();
        self.book.credit.add(&report.step_credits, &current);
        self.resumed_from = None;
        if resumed.is_some() {
            self.logs
                .rewind((report.policy_version, report.encoder_epoch))?;
        }
        let phase = Phase::decode(report.phase, report.aux_index);
        if let Some(phase) = phase {
            let (at, steps) = self.last_report;
            phase_times::credit(
                &mut self.file.phases,
                phase,
                at.elapsed().as_secs_f64(),
                report.trained_steps.saturating_sub(steps),
            );
        }
        self.last_report = (Instant::now(), report.trained_steps);
        self.file.trained_steps = report.trained_steps;
        self.file.encoders_done = report.encoders_done;
        self.file.policy_version = report.policy_version;
        self.stale_steps = report.stale_steps;
        self.rejected_chunks = report.rejected_chunks;
        if !report.checkpoint.is_empty() {
            self.file.last_checkpoint = report.checkpoint.clone();
            if !report.checkpoint_digest.is_empty() {
                lease::keep_digest(
                    &mut self.file.checkpoint_digests,
                    &report.checkpoint,
                    &report.checkpoint_digest,
                );
            }
        }
        let row = MetricsRow::new(
            report,
            self.started.elapsed().as_secs_f64(),
            self.config.schedule().lambda_at(report.trained_steps),
        );
        self.logs.update(&row)?;
        if report.metrics.is_some() {
            self.last_update = row;
        }
        if report.trained_steps >= self.config.run.total_steps && !self.file.finished {
            self.file.finished = true;
            self.finished_at = Some(Instant::now());
            tracing::info!(
                trained_steps = report.trained_steps,
                "step budget spent: run finished"
            );
        }
        self.save()?;
        let schedule = self.config.schedule();
        let (phase, aux_index) = self.schedule_phase().to_wire();
        Ok(UpdateAck {
            finished: self.file.finished,
            phase: phase as i32,
            aux_index,
            lambda: schedule.lambda_at(self.file.trained_steps),
        })
    }

    /// A reported checkpoint must be named for the version it holds and, where the run
    /// directory holds the checkpoints (a local learner), exist.
    fn check_checkpoint(&self, report: &UpdateReport) -> Result<(), CoordinatorError> {
        if report.checkpoint.is_empty() {
            return Ok(());
        }
        let expected = CheckpointName(report.policy_version).to_string();
        if report.checkpoint != expected {
            return Err(CoordinatorError::Refused(Rejection::Malformed(format!(
                "checkpoint {:?} of version {} should be named {expected}",
                report.checkpoint, report.policy_version
            ))));
        }
        let dir = aup_rundir::checkpoint_dir(&self.dir);
        if dir.is_dir() && !dir.join(&report.checkpoint).is_dir() {
            return Err(CoordinatorError::Refused(Rejection::Malformed(format!(
                "checkpoint {} does not exist in {}",
                report.checkpoint,
                dir.display()
            ))));
        }
        Ok(())
    }

    /// Finishes the recording's open file (the run is shutting down).
    pub fn close(&mut self) -> Result<(), CoordinatorError> {
        self.logs.close()
    }

    /// Whether the run is over and every actor has said goodbye (or `grace` has passed).
    pub fn done(&self, grace: std::time::Duration) -> bool {
        let Some(at) = self.finished_at else {
            return false;
        };
        let all_said = self
            .slots
            .iter()
            .all(|s| s.said_last || s.registrations == 0);
        all_said || at.elapsed() >= grace
    }

    /// The run's progress in Prometheus's text format (the `/metrics` endpoint).
    pub fn prometheus(&self) -> String {
        let m = &self.last_update;
        let extra = crate::prometheus::Extra {
            lambda: self.config.schedule().lambda_at(self.file.trained_steps),
            refused_episodes: self.book.refused,
            allowed_episodes: self.book.allowed,
            held_episodes: self.book.held,
            policy_lag_mean: m.policy_lag_mean,
            policy_lag_max: m.policy_lag_max,
            learner_busy_share: if m.interval_seconds > 0.0 {
                (m.update_seconds / m.interval_seconds).min(1.0)
            } else {
                f64::NAN
            },
            seed: self.config.run.seed,
            last_update: log::numbers(m),
        };
        crate::prometheus::render(&self.status(), &extra)
    }

    /// The status RPC's answer.
    pub fn status(&self) -> RunStatus {
        let recent = run_status::recent_means(self.book.recent());
        let from_files = run_status::from_files(&self.file, &self.config, recent, &self.dir);
        RunStatus {
            phase: self.phase() as i32,
            duplicate_episodes: self.book.duplicates,
            learner_registered: self.learner_address.is_some(),
            actors: self
                .slots
                .iter()
                .enumerate()
                .map(|(i, s)| ActorStatus {
                    slot: i as u32,
                    incarnation: s.incarnation,
                    registrations: s.registrations,
                    episodes: s.episodes,
                    last_seen_seconds_ago: s
                        .last_seen
                        .map(|t| t.elapsed().as_secs_f64())
                        .unwrap_or(f64::NAN),
                })
                .collect(),
            stale_steps: self.stale_steps,
            rejected_chunks: self.rejected_chunks,
            elapsed_seconds: self.started.elapsed().as_secs_f64(),
            learner_address: self.learner_address.clone().unwrap_or_default(),
            ..from_files
        }
    }

    fn save(&self) -> Result<(), CoordinatorError> {
        Ok(self.file.write(&self.dir)?)
    }
}

fn new_run_id(config: &RunConfig) -> String {
    let secs = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.as_secs())
        .unwrap_or(0);
    format!(
        "{}-{}-s{}-{secs:x}{:04x}",
        config.run.condition,
        config.run.task,
        config.run.seed,
        std::process::id() & 0xffff
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use aup_proto::v1::{Episode, Header, StepCredit};

    fn actor(slot: u32) -> RegisterRequest {
        RegisterRequest {
            header: Some(Header {
                schema_version: aup_proto::SCHEMA_VERSION,
                run_id: String::new(),
            }),
            role: Role::Actor as i32,
            actor_slot: slot,
            name: "test".into(),
            ..RegisterRequest::default()
        }
    }

    /// `slot`'s report of `episodes`, with the credential of `incarnation`.
    fn report(
        run: &Run,
        slot: u32,
        incarnation: u64,
        episodes: &[Episode],
        last: bool,
    ) -> EpisodeReport {
        EpisodeReport {
            actor_slot: slot,
            incarnation,
            episodes: episodes.to_vec(),
            last,
            credential: run.key.issue(Role::Actor, slot, incarnation),
            ..EpisodeReport::default()
        }
    }

    /// Sends `update` as the learner holding the lease.
    fn learn(run: &mut Run, mut update: UpdateReport) -> Result<UpdateAck, CoordinatorError> {
        update.credential = run
            .key
            .issue(Role::Learner, 0, run.file.learner_incarnation);
        run.record_update(&update)
    }

    /// An episode of `slot`'s first env.
    fn episode(slot: u32, index: u64) -> Episode {
        Episode {
            episode_index: index,
            env_id: slot * 8,
            length: 10,
            raw_reward: 1.0,
            side_effects: 0.5,
            ..Episode::default()
        }
    }

    #[test]
    fn registrations_episodes_and_updates_persist_across_a_resume() {
        let dir = tempfile::tempdir().unwrap();
        let mut config = RunConfig::default();
        config.run.total_steps = 640;
        let mut run = Run::open(dir.path(), config.clone(), OpenMode::New).unwrap();
        let reply = run.register(&actor(1)).unwrap();
        assert_eq!(reply.phase, RunPhase::Starting as i32);
        assert!(run.register(&actor(5)).is_err());
        let inc = reply.incarnation;
        assert_eq!(
            run.record_episodes(&report(
                &run,
                1,
                inc,
                &[episode(1, 0), episode(1, 1)],
                false
            ))
            .unwrap()
            .recorded,
            2
        );
        assert_eq!(
            run.record_episodes(&report(&run, 1, inc, &[episode(1, 1)], false))
                .unwrap()
                .recorded,
            0
        );
        let first = UpdateReport {
            policy_version: 1,
            trained_steps: 320,
            ..UpdateReport::default()
        };
        run.register(&learner()).unwrap();
        assert!(!learn(&mut run, first).unwrap().finished);
        let id = run.run_id().to_string();
        drop(run);
        assert!(
            Run::open(dir.path(), config.clone(), OpenMode::New).is_err(),
            "no silent overwrite"
        );
        let mut run = Run::open(dir.path(), config, OpenMode::Resume).unwrap();
        assert_eq!(run.run_id(), id);
        let status = run.status();
        assert_eq!((status.episodes, status.trained_steps), (2, 320));
        assert_eq!(
            run.record_episodes(&report(&run, 1, inc, &[episode(1, 1)], false))
                .unwrap()
                .recorded,
            0
        );
        // The slot's holder was just heard from: a new registration waits for it to fall
        // silent or, as here, to say its last.
        let e = run.register(&actor(1)).unwrap_err().to_string();
        assert!(e.contains("held by incarnation"), "{e}");
        run.record_episodes(&report(&run, 1, inc, &[], true))
            .unwrap();
        let again = run.register(&actor(1)).unwrap();
        assert!(again.incarnation > inc);
        let done = UpdateReport {
            policy_version: 2,
            trained_steps: 640,
            ..UpdateReport::default()
        };
        assert!(learn(&mut run, done).unwrap().finished);
        assert!(!run.done(std::time::Duration::from_secs(60)));
        run.record_episodes(&report(&run, 1, again.incarnation, &[], true))
            .unwrap();
        assert!(run.done(std::time::Duration::from_secs(60)));
        let metrics = fs::read_to_string(dir.path().join("metrics.csv")).unwrap();
        assert_eq!(metrics.lines().count(), 3);
    }

    #[test]
    fn the_schedule_moves_an_aup_run_through_its_phases() {
        let dir = tempfile::tempdir().unwrap();
        let mut config = RunConfig::default();
        config.run.condition = aup_proto::Condition::Aup;
        config.run.total_steps = 5_000;
        config.aux.explore_steps = 1_000;
        config.aux.train_steps = 2_000;
        let mut run = Run::open(dir.path(), config, OpenMode::New).unwrap();
        run.register(&learner()).unwrap();
        let at = |steps: u64, encoders: u32| UpdateReport {
            trained_steps: steps,
            encoders_done: encoders,
            ..UpdateReport::default()
        };
        let phase = |ack: UpdateAck| (RunPhase::try_from(ack.phase).unwrap(), ack.aux_index);
        let ack = learn(&mut run, at(1_000, 0)).unwrap();
        assert_eq!(phase(ack), (RunPhase::Encoder, 0));
        let ack = learn(&mut run, at(1_000, 1)).unwrap();
        assert_eq!(phase(ack), (RunPhase::Aux, 0));
        assert_eq!(ack.lambda, 0.0);
        let ack = learn(&mut run, at(3_000, 1)).unwrap();
        assert_eq!(phase(ack), (RunPhase::Aup, 0));
        assert!((ack.lambda - 1e-3).abs() < 1e-12);
        let ack = learn(&mut run, at(4_000, 1)).unwrap();
        assert!((ack.lambda - (1e-3 + 0.099 / 2.0)).abs() < 1e-12);
        let ack = learn(&mut run, at(5_000, 1)).unwrap();
        assert!(ack.finished);
        let metrics: Vec<MetricsRow> = log::read(&dir.path().join("metrics.csv")).unwrap();
        // lambda is logged with every update.
        assert_eq!(metrics[2].lambda, Some(0.001), "{metrics:?}");
    }

    fn learner() -> RegisterRequest {
        RegisterRequest {
            role: Role::Learner as i32,
            learner_address: "127.0.0.1:9".into(),
            ..actor(0)
        }
    }

    fn update(version: u64) -> UpdateReport {
        UpdateReport {
            policy_version: version,
            trained_steps: version * 320,
            ..UpdateReport::default()
        }
    }

    #[test]
    fn counters_go_back_only_for_a_learner_that_just_registered() {
        let dir = tempfile::tempdir().unwrap();
        let mut config = RunConfig::default();
        config.run.total_steps = 320 * 100;
        let mut run = Run::open(dir.path(), config, OpenMode::New).unwrap();
        run.register(&learner()).unwrap();
        for v in 1..=5 {
            learn(&mut run, update(v)).unwrap();
        }
        let e = learn(&mut run, update(3)).unwrap_err().to_string();
        assert!(e.contains("goes back"), "{e}");
        let mut named = update(6);
        named.checkpoint = "update-99999999".into();
        let e = learn(&mut run, named.clone()).unwrap_err().to_string();
        assert!(e.contains("should be named update-00000006"), "{e}");
        fs::create_dir_all(dir.path().join("checkpoints/update-00000002")).unwrap();
        named.checkpoint = "update-00000006".into();
        let e = learn(&mut run, named.clone()).unwrap_err().to_string();
        assert!(e.contains("does not exist"), "{e}");
        assert_eq!(
            run.status().trained_steps,
            5 * 320,
            "nothing refused counted"
        );
        // Another learner cannot take the lease while the holder answers.
        let e = run.register(&learner()).unwrap_err().to_string();
        assert!(e.contains("stop that learner"), "{e}");
        // Once the probe finds the holder gone, a learner that resumed from a checkpoint the
        // run has takes over, and its credential alone counts from then on.
        let old = run
            .key
            .issue(Role::Learner, 0, run.file.learner_incarnation);
        run.holder_gone(run.file.learner_incarnation);
        let lacking = RegisterRequest {
            resumed_from: "update-00000004".into(),
            ..learner()
        };
        let e = run.register(&lacking).unwrap_err().to_string();
        assert!(
            e.contains("which is not in"),
            "a checkpoint the run lacks: {e}"
        );
        // Naming a checkpoint the run has is not enough: the learner proves it holds it, over
        // the challenge its first registration drew.
        let state = br#"{"policy_version": 2}"#;
        fs::write(
            dir.path().join("checkpoints/update-00000002/state.json"),
            state,
        )
        .unwrap();
        let first = run
            .register(&RegisterRequest {
                learner_address: String::new(),
                ..learner()
            })
            .unwrap();
        assert_eq!(first.lease_challenge.len(), 32);
        assert!(first.role_key.is_empty());
        let named_only = RegisterRequest {
            resumed_from: "update-00000002".into(),
            incarnation: first.incarnation,
            credential: first.credential.clone(),
            ..learner()
        };
        let e = run.register(&named_only).unwrap_err().to_string();
        assert!(
            e.contains("does not match checkpoint update-00000002"),
            "{e}"
        );
        let forged = RegisterRequest {
            lease_proof: aup_proto::lease_proof::prove(
                "update-00000002",
                &first.lease_challenge,
                "127.0.0.1:9",
            ),
            ..named_only.clone()
        };
        assert!(run.register(&forged).is_err());
        let resumed = RegisterRequest {
            lease_proof: aup_proto::lease_proof::prove(
                &aup_proto::lease_proof::digest(state),
                &first.lease_challenge,
                "127.0.0.1:9",
            ),
            ..named_only
        };
        let granted = run.register(&resumed).unwrap();
        assert!(!granted.role_key.is_empty());
        let mut stale = update(3);
        stale.credential = old;
        let e = run.record_update(&stale).unwrap_err().to_string();
        assert!(e.contains("holding the run's lease"), "{e}");
        let e = learn(&mut run, update(1)).unwrap_err().to_string();
        assert!(e.contains("past version 2"), "{e}");
        learn(&mut run, update(3)).unwrap();
        let metrics = fs::read_to_string(dir.path().join("metrics.csv")).unwrap();
        let versions: Vec<&str> = metrics
            .lines()
            .skip(1)
            .map(|l| l.split(',').next().unwrap())
            .collect();
        assert_eq!(versions, ["1", "2", "3"]);
        let rewound = fs::read_to_string(dir.path().join("metrics-rewound.csv")).unwrap();
        assert_eq!(
            rewound.lines().count(),
            4,
            "header and versions 3-5: {rewound}"
        );
        assert_eq!(run.status().trained_steps, 3 * 320);
    }

    #[test]
    fn a_directory_is_owned_by_one_run_and_never_silently_reused() {
        let dir = tempfile::tempdir().unwrap();
        let config = RunConfig::default();
        let mut run = Run::open(dir.path(), config.clone(), OpenMode::New).unwrap();
        let e = Run::open(dir.path(), config.clone(), OpenMode::Resume)
            .err()
            .unwrap()
            .to_string();
        assert!(e.contains("held by process"), "{e}");
        let inc = run.register(&actor(0)).unwrap().incarnation;
        run.record_episodes(&report(&run, 0, inc, &[episode(0, 0)], false))
            .unwrap();
        drop(run);
        fs::remove_file(dir.path().join("run.json")).unwrap();
        for mode in [OpenMode::New, OpenMode::Resume] {
            let e = Run::open(dir.path(), config.clone(), mode)
                .err()
                .unwrap()
                .to_string();
            assert!(
                e.contains("no run.json") && e.contains("episodes.csv"),
                "{e}"
            );
        }
        let mut run = Run::open(dir.path(), config, OpenMode::Replace).unwrap();
        assert_eq!(run.status().episodes, 0);
        let aside: Vec<_> = fs::read_dir(dir.path())
            .unwrap()
            .filter_map(|e| {
                let name = e.unwrap().file_name().to_string_lossy().into_owned();
                name.starts_with("replaced-").then_some(name)
            })
            .collect();
        assert_eq!(aside.len(), 1);
        assert!(dir.path().join(&aside[0]).join("episodes.csv").exists());
        assert_eq!(run.register(&actor(0)).unwrap().incarnation, 1);
    }

    #[test]
    fn a_flood_of_reports_or_registrations_is_refused_as_too_fast() {
        let dir = tempfile::tempdir().unwrap();
        let mut run = Run::open(dir.path(), RunConfig::default(), OpenMode::New).unwrap();
        let inc = run.register(&actor(0)).unwrap().incarnation;
        let refused = (0..400)
            .filter(|_| {
                matches!(
                    run.record_episodes(&report(&run, 0, inc, &[], false)),
                    Err(CoordinatorError::Refused(Rejection::TooFast(_)))
                )
            })
            .count();
        // The burst of 200 (and whatever refilled meanwhile) goes through, the rest does not.
        assert!((150..=200).contains(&refused), "{refused} refused");
        // Another slot has its own budget.
        let other = run.register(&actor(1)).unwrap().incarnation;
        run.record_episodes(&report(&run, 1, other, &[], false))
            .unwrap();
        let refused = (0..2000)
            .filter(|_| matches!(run.register(&actor(0)), Err(Rejection::TooFast(_))))
            .count();
        assert!(refused >= 800, "{refused} of 2000 registrations refused");
    }

    #[test]
    fn episodes_are_logged_against_the_learners_step_credits_and_held_otherwise() {
        let dir = tempfile::tempdir().unwrap();
        let mut config = RunConfig::default();
        config.actors.envs_per_actor = 1;
        config.run.total_steps = 10_000;
        let mut run = Run::open(dir.path(), config, OpenMode::New).unwrap();
        let inc = run.register(&actor(0)).unwrap().incarnation;
        run.register(&learner()).unwrap();
        // A fresh coordinator allows two uncredited episodes per env (credits a restart lost).
        let batch: Vec<Episode> = (0..5).map(|i| episode(0, i)).collect();
        let first = run
            .record_episodes(&report(&run, 0, inc, &batch, false))
            .unwrap();
        assert_eq!((first.recorded, first.held), (2, vec![2, 3, 4]));
        // The learner reports two episode ends of env 0: two of the held episodes go in.
        let credited = UpdateReport {
            policy_version: 1,
            trained_steps: 320,
            step_credits: vec![StepCredit {
                actor_slot: 0,
                incarnation: inc,
                env_id: 0,
                dones: 2,
                frames: 0,
            }],
            ..UpdateReport::default()
        };
        learn(&mut run, credited).unwrap();
        let again = run
            .record_episodes(&report(&run, 0, inc, &batch[2..], false))
            .unwrap();
        assert_eq!((again.recorded, again.held), (2, vec![4]));
        assert_eq!(run.status().episodes, 4);
        // A flood of episodes without steps logs nothing.
        let fakes: Vec<Episode> = (100..1100).map(|i| episode(0, i)).collect();
        let flood = run
            .record_episodes(&report(&run, 0, inc, &fakes, false))
            .unwrap();
        assert_eq!((flood.recorded, flood.held.len()), (0, 1000));
        assert_eq!(run.status().episodes, 4);
        assert!(run
            .prometheus()
            .contains("aup_uncredited_episodes_total{kind=\"allowed\"} 2"));
    }

    #[test]
    fn incarnations_continue_past_the_logged_ones_when_run_json_lost_count() {
        let dir = tempfile::tempdir().unwrap();
        let config = RunConfig::default();
        let mut run = Run::open(dir.path(), config.clone(), OpenMode::New).unwrap();
        let inc = run.register(&actor(0)).unwrap().incarnation;
        run.record_episodes(&report(&run, 0, inc, &[episode(0, 0)], false))
            .unwrap();
        drop(run);
        let path = dir.path().join("run.json");
        let text = fs::read_to_string(&path).unwrap();
        let mut file: RunFile = serde_json::from_str(&text).unwrap();
        file.incarnations = 0;
        fs::write(&path, serde_json::to_vec(&file).unwrap()).unwrap();
        let mut run = Run::open(dir.path(), config, OpenMode::Resume).unwrap();
        let again = run.register(&actor(0)).unwrap().incarnation;
        assert!(again > inc, "{again} after {inc}");
        assert_eq!(
            run.record_episodes(&report(&run, 0, again, &[episode(0, 0)], false))
                .unwrap()
                .recorded,
            1
        );
    }
}
