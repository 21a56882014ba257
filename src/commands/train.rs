//! `aup train`: a whole run on this machine, either every role in this process (`--embedded`,
//! in-memory gRPC) or the learner and actors as child processes over loopback, supervised:
//! a dead actor is replaced, a dead learner restarts from its newest checkpoint.

use std::io::IsTerminal;
use std::net::SocketAddr;
use std::path::{Path, PathBuf};
use std::process::{ExitCode, Stdio};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

use anyhow::{bail, Context, Result};
use aup_actor::ActorOptions;
use aup_coordinator::OpenMode;
use aup_proto::transport::{MemoryNetwork, Token, Transport};
use aup_proto::v1::RunStatus;
use aup_proto::RunConfig;
use clap::Args;
use tokio::process::{Child, Command};

use super::run_config::{read_run_config, ConfigArgs};
use crate::roles;
use aup_learner::{LearnerOptions, LearnerRole};
use aup_proto::server::Listen;

/// Options of `aup train`.
#[derive(Args, Debug, Clone)]
pub struct TrainArgs {
    #[command(flatten)]
    pub config: ConfigArgs,
    /// The run directory (config, episodes.csv, metrics.csv, checkpoints, logs).
    #[arg(long, required_unless_present = "resume")]
    pub out: Option<PathBuf>,
    /// Continue the run in this directory where it stopped.
    #[arg(long, conflicts_with = "out")]
    pub resume: Option<PathBuf>,
    /// Every role in this process (threads and in-memory gRPC) instead of child processes.
    #[arg(long)]
    pub embedded: bool,
    /// The shared token (else the env var AUP_TOKEN; without either, a distributed run draws
    /// a random one into `RUN_DIR/token`, mode 0600).
    #[arg(long)]
    pub token_file: Option<PathBuf>,
    /// Start the new run even where --out holds an earlier run's files (they are moved into
    /// `OUT/replaced-<time>/`, never deleted).
    #[arg(long, conflicts_with = "resume")]
    pub force: bool,
    /// Serve Prometheus's `/metrics` on this address (e.g. 127.0.0.1:9090; port 0 picks one,
    /// written to `RUN_DIR/metrics.addr`). Off by default.
    #[arg(long, value_name = "ADDR")]
    pub metrics_listen: Option<SocketAddr>,
}

/// A run to carry out.
#[derive(Clone, Debug)]
pub struct TrainPlan {
    /// The run directory.
    pub run_dir: PathBuf,
    /// The resolved config.
    pub config: RunConfig,
    /// Continue an existing run.
    pub resume: bool,
    /// A new run may replace what the directory holds (moved aside).
    pub force: bool,
    /// In one process.
    pub embedded: bool,
    /// The token.
    pub token: Option<Token>,
    /// Show progress (a bar in a terminal, log lines otherwise).
    pub progress: bool,
    /// Where the coordinator serves `/metrics`, if anywhere.
    pub metrics_listen: Option<SocketAddr>,
}

impl TrainPlan {
    /// How the coordinator opens the run directory.
    pub fn open_mode(&self) -> OpenMode {
        match (self.resume, self.force) {
            (true, _) => OpenMode::Resume,
            (false, true) => OpenMode::Replace,
            (false, false) => OpenMode::New,
        }
    }
}

/// How a run ended.
#[derive(Clone, Debug)]
pub struct TrainOutcome {
    /// The coordinator's final status.
    pub status: RunStatus,
    /// Seconds from start to end.
    pub wall_seconds: f64,
}

/// Runs `aup train`.
pub fn run(args: TrainArgs) -> Result<ExitCode> {
    let (run_dir, config, resume) = match &args.resume {
        Some(dir) => (
            dir.clone(),
            args.config
                .resolve(Some(aup_rundir::run_config::pin_lambda_ramp(
                    read_run_config(dir)?,
                )))?,
            true,
        ),
        None => {
            let dir = args
                .out
                .clone()
                .expect("clap requires --out without --resume");
            (dir, args.config.resolve(None)?, false)
        }
    };
    // Level files are read by every actor: a bad path or level is named here, once.
    aup_actor::level_files::file_levels(&config)?;
    // So is an aux phase taken from another run, before any role starts (the learner checks
    // it again where it runs).
    if let (Some(path), false) = (&config.aux.from_checkpoint, resume) {
        let device = aup_nets::DeviceChoice::Flex.device()?;
        aup_learner::inherit::inherit(path, &config, &device)?;
    }
    let token = roles::load_token(args.token_file.as_deref())?;
    let plan = TrainPlan {
        run_dir,
        config,
        resume,
        force: args.force,
        embedded: args.embedded,
        token,
        progress: true,
        metrics_listen: args.metrics_listen,
    };
    let outcome = train(&plan)?;
    print_summary(&plan, &outcome);
    Ok(ExitCode::SUCCESS)
}

fn print_summary(plan: &TrainPlan, outcome: &TrainOutcome) {
    let s = &outcome.status;
    println!(
        "run {} finished: {} steps trained, policy version {}, {} episodes; last 100 episodes: reward {:.3}, side effects {:.3}, length {:.0}; {:.0} s ({:.0} steps/s)",
        plan.run_dir.display(),
        s.trained_steps,
        s.policy_version,
        s.episodes,
        s.recent_reward,
        s.recent_side_effects,
        s.recent_length,
        outcome.wall_seconds,
        s.trained_steps as f64 / outcome.wall_seconds.max(1e-9)
    );
}

/// Carries out a run, embedded or as processes.
pub fn train(plan: &TrainPlan) -> Result<TrainOutcome> {
    std::fs::create_dir_all(&plan.run_dir)
        .with_context(|| format!("creating {}", plan.run_dir.display()))?;
    let runtime = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(2)
        .enable_all()
        .build()?;
    let started = Instant::now();
    let status = if plan.embedded {
        runtime.block_on(embedded(plan))?
    } else {
        runtime.block_on(distributed(plan))?
    };
    Ok(TrainOutcome {
        status,
        wall_seconds: started.elapsed().as_secs_f64(),
    })
}

async fn embedded(plan: &TrainPlan) -> Result<RunStatus> {
    let network = MemoryNetwork::new();
    let coordinator = roles::coordinator::start(
        &plan.run_dir,
        plan.config.clone(),
        plan.open_mode(),
        Listen::Memory(network.clone(), "coordinator".into()),
        plan.token.clone(),
        plan.metrics_listen,
    )
    .await?;
    let learner = LearnerRole::start(LearnerOptions {
        coordinator: coordinator.address.clone(),
        transport: Transport::Memory(network.clone()),
        listen: Listen::Memory(network.clone(), "learner".into()),
        advertise: None,
        token: plan.token.clone(),
        device: None,
        run_dir: Some(plan.run_dir.clone()),
        resume: plan.resume,
    })
    .await?;
    let stop = Arc::new(AtomicBool::new(false));
    let mut actors = Vec::new();
    for slot in 0..plan.config.actors.count {
        let options = ActorOptions {
            coordinator: coordinator.address.clone(),
            slot,
            transport: Transport::Memory(network.clone()),
            token: plan.token.clone(),
            device: None,
            name: format!("embedded actor {slot}"),
        };
        actors.push(roles::actor::spawn(
            options,
            tokio::runtime::Handle::current(),
            Arc::clone(&stop),
        )?);
    }
    let mut progress = Progress::new(plan);
    let interrupted = wait_until_done(&coordinator, &mut progress, || {
        // Embedded roles share this process: one that ends early ends the run.
        let finished = coordinator.status().phase == aup_proto::v1::RunPhase::Finished as i32;
        if let Some(slot) = actors.iter().position(|a| a.is_finished()) {
            if !finished {
                bail!("actor {slot} stopped before the run finished (see the log above)");
            }
        }
        if learner.training_ended() && !finished {
            bail!("the learner stopped before the run finished (see the log above)");
        }
        Ok(())
    })
    .await?;
    if interrupted {
        learner.request_stop();
    }
    let summary = learner.finish(Duration::from_millis(200)).await?;
    stop.store(true, Ordering::Relaxed);
    for actor in actors {
        let joined = tokio::task::spawn_blocking(move || actor.join()).await?;
        match joined {
            Ok(Ok(_)) => {}
            Ok(Err(e)) => tracing::error!(error = %format!("{e:#}"), "actor failed"),
            Err(_) => tracing::error!("an actor thread panicked"),
        }
    }
    let status = coordinator.status();
    progress.finish(&status);
    coordinator.stop().await?;
    tracing::info!(
        busy_seconds = summary.busy_seconds,
        wall_seconds = summary.wall_seconds,
        "learner done"
    );
    if interrupted {
        bail!(
            "interrupted; continue with `aup train --resume {}`",
            plan.run_dir.display()
        );
    }
    Ok(status)
}

/// Waits for the run to end; calls `tick` every half second. Returns whether Ctrl-C came.
async fn wait_until_done(
    coordinator: &roles::coordinator::CoordinatorRole,
    progress: &mut Progress,
    mut tick: impl FnMut() -> Result<()>,
) -> Result<bool> {
    let mut interval = tokio::time::interval(Duration::from_millis(500));
    let ctrl_c = async {
        let mut term = tokio::signal::unix::signal(tokio::signal::unix::SignalKind::terminate())
            .expect("installing a SIGTERM handler");
        tokio::select! {
            _ = tokio::signal::ctrl_c() => {}
            _ = term.recv() => {}
        }
    };
    tokio::pin!(ctrl_c);
    loop {
        tokio::select! {
            _ = interval.tick() => {
                progress.update(&coordinator.status());
                tick()?;
                if coordinator.done() {
                    return Ok(false);
                }
            }
            _ = &mut ctrl_c => {
                tracing::warn!("interrupted: stopping after a checkpoint");
                return Ok(true);
            }
        }
    }
}

/// A supervised child process of one role.
struct Supervised {
    role: String,
    args: Vec<String>,
    child: Child,
    restarts: u32,
}

/// Most restarts of one role before the run gives up.
const MAX_RESTARTS: u32 = 20;

async fn distributed(plan: &TrainPlan) -> Result<RunStatus> {
    let loopback: SocketAddr = "127.0.0.1:0".parse().expect("a loopback address");
    // Loopback is not private to this user: without a token of their own, the roles share a
    // fresh random one, so no other local process can speak for them.
    let (token, generated) = match &plan.token {
        Some(token) => (token.clone(), false),
        None => (
            Token::random().context("drawing a run token from /dev/urandom")?,
            true,
        ),
    };
    let coordinator = roles::coordinator::start(
        &plan.run_dir,
        plan.config.clone(),
        plan.open_mode(),
        Listen::Tcp(loopback),
        Some(token.clone()),
        plan.metrics_listen,
    )
    .await?;
    // Written once the run is opened (its lock held), never over another owner's.
    if generated {
        roles::write_run_token(&plan.run_dir, &token)?;
    }
    let token = Some(token);
    let logs = plan.run_dir.join("logs");
    std::fs::create_dir_all(&logs)?;
    let mut learner_args = vec![
        "learner".to_string(),
        "--coordinator".into(),
        coordinator.address.clone(),
        "--listen".into(),
        "127.0.0.1:0".into(),
        "--run-dir".into(),
        plan.run_dir.display().to_string(),
    ];
    if plan.resume {
        learner_args.push("--resume".into());
    }
    let mut children = vec![Supervised {
        role: "learner".into(),
        child: spawn_role(&learner_args, &logs.join("learner.log"), &token)?,
        args: learner_args,
        restarts: 0,
    }];
    for slot in 0..plan.config.actors.count {
        let args = vec![
            "actor".to_string(),
            "--coordinator".into(),
            coordinator.address.clone(),
            "--slot".into(),
            slot.to_string(),
        ];
        let log = logs.join(format!("actor-{slot}.log"));
        children.push(Supervised {
            role: format!("actor-{slot}"),
            child: spawn_role(&args, &log, &token)?,
            args,
            restarts: 0,
        });
    }
    write_processes(&plan.run_dir, &children)?;
    let mut progress = Progress::new(plan);
    let run_dir = plan.run_dir.clone();
    let children = std::sync::Mutex::new(children);
    let interrupted = wait_until_done(&coordinator, &mut progress, || {
        let finished = coordinator.status().phase == aup_proto::v1::RunPhase::Finished as i32;
        let mut children = children.lock().expect("children lock");
        supervise(&mut children, finished, &logs, &token)?;
        write_processes(&run_dir, &children)
    })
    .await?;
    let mut children = children.into_inner().expect("children lock");
    if interrupted {
        for c in &children {
            if let Some(pid) = c.child.id() {
                // SIGTERM: the learner checkpoints, actors send their last episodes.
                unsafe { libc::kill(pid as i32, libc::SIGTERM) };
            }
        }
    }
    for c in &mut children {
        match tokio::time::timeout(Duration::from_secs(30), c.child.wait()).await {
            Ok(Ok(status)) if !status.success() && !interrupted => {
                tracing::warn!(role = %c.role, status = %status, "role exited with an error");
            }
            Ok(_) => {}
            Err(_) => {
                tracing::warn!(role = %c.role, "role did not exit; killing it");
                let _ = c.child.kill().await;
            }
        }
    }
    let status = coordinator.status();
    progress.finish(&status);
    coordinator.stop().await?;
    if interrupted {
        bail!(
            "interrupted; continue with `aup train --resume {}`",
            plan.run_dir.display()
        );
    }
    Ok(status)
}

/// Restarts roles that died while the run goes on: a learner with `--resume` (from its newest
/// checkpoint), an actor as a fresh process in the same slot.
fn supervise(
    children: &mut [Supervised],
    finished: bool,
    logs: &Path,
    token: &Option<Token>,
) -> Result<()> {
    for c in children.iter_mut() {
        let Some(status) = c.child.try_wait()? else {
            continue;
        };
        if finished {
            continue;
        }
        if status.success() {
            // An actor that ended cleanly before the run did (it was told to stop).
            continue;
        }
        if c.restarts >= MAX_RESTARTS {
            bail!(
                "{} died {} times; see {}",
                c.role,
                c.restarts + 1,
                logs.display()
            );
        }
        c.restarts += 1;
        tracing::warn!(role = %c.role, status = %status, restarts = c.restarts, "role died; restarting it");
        if c.role == "learner" && !c.args.iter().any(|a| a == "--resume") {
            c.args.push("--resume".into());
        }
        let log = logs.join(format!("{}.log", c.role));
        c.child = spawn_role(&c.args, &log, token)?;
    }
    Ok(())
}

fn spawn_role(args: &[String], log: &Path, token: &Option<Token>) -> Result<Child> {
    let exe = std::env::current_exe().context("finding the aup binary")?;
    let file = std::fs::OpenOptions::new()
        .create(true)
        .append(true)
        .open(log)
        .with_context(|| format!("opening {}", log.display()))?;
    let mut command = Command::new(exe);
    command
        .args(args)
        .stdin(Stdio::null())
        .stdout(file.try_clone()?)
        .stderr(file)
        .kill_on_drop(true);
    if let Some(token) = token {
        command.env("AUP_TOKEN", token.secret());
    }
    // libtorch's OpenMP threads spin while they wait: several processes with a thread per
    // core each would spin against each other. An actor's batch of 8-16 needs one thread.
    if args.first().map(String::as_str) == Some("actor")
        && std::env::var_os("OMP_NUM_THREADS").is_none()
    {
        command.env("OMP_NUM_THREADS", "1");
    }
    die_with_parent(&mut command);
    command
        .spawn()
        .with_context(|| format!("starting `aup {}`", args.join(" ")))
}

/// A role started by `aup train` gets SIGTERM when `aup train` dies, however it dies (kill -9
/// included), so no orphan keeps training into the run directory. Linux ties the signal to
/// the thread that forks: roles are spawned from the runtime's `block_on` thread, the main
/// one, which lives as long as the process.
fn die_with_parent(command: &mut Command) {
    let parent = std::process::id() as libc::pid_t;
    // SAFETY: prctl, getppid and raise are async-signal-safe, as a pre_exec hook needs.
    unsafe {
        command.pre_exec(move || {
            if libc::prctl(libc::PR_SET_PDEATHSIG, libc::SIGTERM) != 0 {
                return Err(std::io::Error::last_os_error());
            }
            // The parent may have died between fork and prctl.
            if libc::getppid() != parent {
                libc::raise(libc::SIGTERM);
            }
            Ok(())
        });
    }
}

/// `RUN_DIR/processes.json`: the roles' pids, for operators and fault tests.
fn write_processes(run_dir: &Path, children: &[Supervised]) -> Result<()> {
    let entries: serde_json::Map<String, serde_json::Value> = children
        .iter()
        .map(|c| {
            (
                c.role.clone(),
                serde_json::json!({"pid": c.child.id(), "restarts": c.restarts}),
            )
        })
        .collect();
    let text = serde_json::to_vec_pretty(&serde_json::Value::Object(entries))?;
    aup_rundir::log::write_atomic(&run_dir.join("processes.json"), &text)?;
    Ok(())
}

/// A progress bar in a terminal, a log line every 10 s otherwise.
struct Progress {
    /// Whether to draw a bar (stderr is a terminal); it is made at the first status, which
    /// says where a resumed run starts.
    terminal: bool,
    bar: Option<indicatif::ProgressBar>,
    enabled: bool,
    last_line: Instant,
}

impl Progress {
    fn new(plan: &TrainPlan) -> Self {
        Progress {
            terminal: plan.progress && std::io::stderr().is_terminal(),
            bar: None,
            enabled: plan.progress,
            last_line: Instant::now(),
        }
    }

    fn update(&mut self, status: &RunStatus) {
        if !self.enabled {
            return;
        }
        if self.terminal && self.bar.is_none() {
            self.bar = Some(crate::terminal::step_bar(
                status.total_steps,
                status.trained_steps,
            ));
        }
        match &self.bar {
            Some(bar) => {
                bar.set_position(status.trained_steps);
                bar.set_message(format!(
                    "episodes {} reward {} side effects {}",
                    status.episodes,
                    crate::terminal::figure(status.recent_reward, 2),
                    crate::terminal::figure(status.recent_side_effects, 2)
                ));
            }
            None if self.last_line.elapsed() >= Duration::from_secs(10) => {
                self.last_line = Instant::now();
                tracing::info!(
                    trained_steps = status.trained_steps,
                    total_steps = status.total_steps,
                    episodes = status.episodes,
                    recent_reward = status.recent_reward,
                    recent_side_effects = status.recent_side_effects,
                    "progress"
                );
            }
            None => {}
        }
    }

    /// The last status; the bar stays where the run got to (full only if it finished).
    fn finish(&mut self, status: &RunStatus) {
        self.update(status);
        if let Some(bar) = self.bar.take() {
            let done = status.trained_steps >= status.total_steps;
            crate::terminal::end_bar(&bar, done);
        }
    }
}
