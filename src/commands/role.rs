//! `aup coordinator`, `aup learner`, `aup actor`: one role per process, for clusters (and for
//! `aup train`'s children); `aup status` and `aup healthcheck` ask a running role.

use std::net::SocketAddr;
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Duration;

use anyhow::{bail, Context, Result};
use aup_actor::ActorOptions;
use aup_coordinator::OpenMode;
use aup_proto::dir_lock::DirLock;
use aup_proto::transport::{AttachToken, Transport};
use aup_proto::v1::{RunPhase, StatusRequest};
use clap::Args;

use super::run_config::{read_run_config, ConfigArgs};
use crate::roles;
use aup_learner::LearnerOptions;
use aup_proto::server::Listen;

/// Options of `aup coordinator`.
#[derive(Args, Debug)]
pub struct CoordinatorArgs {
    #[command(flatten)]
    config: ConfigArgs,
    /// The run directory.
    #[arg(long, env = "AUP_RUN_DIR")]
    run_dir: PathBuf,
    /// Continue the run in --run-dir.
    #[arg(long)]
    resume: bool,
    /// Listen address; anything but loopback needs a token.
    #[arg(long, env = "AUP_LISTEN", default_value = "127.0.0.1:50051")]
    listen: SocketAddr,
    /// The shared token's file (else AUP_TOKEN).
    #[arg(long, env = "AUP_TOKEN_FILE")]
    token_file: Option<PathBuf>,
    /// Serve Prometheus's `/metrics` on this address (off by default; the compose file turns
    /// it on, published on loopback).
    #[arg(long, env = "AUP_METRICS_LISTEN", value_name = "ADDR")]
    metrics_listen: Option<SocketAddr>,
}

/// Options of `aup learner`.
#[derive(Args, Debug)]
pub struct LearnerArgs {
    /// The coordinator's address.
    #[arg(long, env = "AUP_COORDINATOR")]
    coordinator: String,
    /// Listen address (port 0 picks one).
    #[arg(long, env = "AUP_LISTEN", default_value = "127.0.0.1:0")]
    listen: SocketAddr,
    /// The address actors should use, when it is not the bound one (a service name).
    #[arg(long, env = "AUP_ADVERTISE")]
    advertise: Option<String>,
    /// The training device (overrides learner.device).
    #[arg(long, env = "AUP_DEVICE")]
    device: Option<String>,
    /// Where checkpoints go; the coordinator's run directory by default.
    #[arg(long, env = "AUP_RUN_DIR")]
    run_dir: Option<PathBuf>,
    /// Continue from the newest checkpoint.
    #[arg(long)]
    resume: bool,
    /// The shared token's file (else AUP_TOKEN).
    #[arg(long, env = "AUP_TOKEN_FILE")]
    token_file: Option<PathBuf>,
}

/// Options of `aup actor`.
#[derive(Args, Debug)]
pub struct ActorArgs {
    /// The coordinator's address.
    #[arg(long, env = "AUP_COORDINATOR")]
    coordinator: String,
    /// The actor slot to fill (0..actors.count).
    #[arg(long, env = "AUP_SLOT")]
    slot: u32,
    /// The inference device (overrides actors.device).
    #[arg(long, env = "AUP_DEVICE")]
    device: Option<String>,
    /// The shared token's file (else AUP_TOKEN).
    #[arg(long, env = "AUP_TOKEN_FILE")]
    token_file: Option<PathBuf>,
}

/// Options of `aup status`.
#[derive(Args, Debug)]
pub struct StatusArgs {
    /// The coordinator's address, or a run directory (its `coordinator.addr` is read, and its
    /// `token` when no other is given).
    target: String,
    /// One JSON object.
    #[arg(long)]
    json: bool,
    /// The shared token's file (else AUP_TOKEN).
    #[arg(long, env = "AUP_TOKEN_FILE")]
    token_file: Option<PathBuf>,
    /// Ask again every 2 seconds (in a terminal, redrawn in place) until the run finishes or
    /// Ctrl-C.
    #[arg(long)]
    watch: bool,
}

/// How often `aup status --watch` asks.
const WATCH_EVERY: Duration = Duration::from_secs(2);

/// Options of `aup healthcheck`.
#[derive(Args, Debug)]
pub struct HealthcheckArgs {
    /// The role's address.
    #[arg(default_value = "127.0.0.1:50051")]
    address: String,
    /// The service to ask about ("" for the server as a whole).
    #[arg(long, default_value = "")]
    service: String,
    /// The shared token's file (else AUP_TOKEN).
    #[arg(long, env = "AUP_TOKEN_FILE")]
    token_file: Option<PathBuf>,
}

fn runtime() -> Result<tokio::runtime::Runtime> {
    Ok(tokio::runtime::Builder::new_multi_thread()
        .worker_threads(2)
        .enable_all()
        .build()?)
}

/// A future that resolves on SIGTERM or Ctrl-C.
async fn terminated() {
    let mut term = tokio::signal::unix::signal(tokio::signal::unix::SignalKind::terminate())
        .expect("installing a SIGTERM handler");
    tokio::select! {
        _ = term.recv() => {}
        _ = tokio::signal::ctrl_c() => {}
    }
}

/// Runs `aup coordinator`.
pub fn coordinator(args: CoordinatorArgs) -> Result<ExitCode> {
    let base = if args.resume {
        Some(aup_rundir::run_config::pin_lambda_ramp(read_run_config(
            &args.run_dir,
        )?))
    } else {
        None
    };
    let config = args.config.resolve(base)?;
    let token = roles::load_token(args.token_file.as_deref())?;
    runtime()?.block_on(async move {
        let role = roles::coordinator::start(
            &args.run_dir,
            config,
            if args.resume {
                OpenMode::Resume
            } else {
                OpenMode::New
            },
            Listen::Tcp(args.listen),
            token,
            args.metrics_listen,
        )
        .await?;
        let stop = terminated();
        tokio::pin!(stop);
        loop {
            tokio::select! {
                _ = tokio::time::sleep(Duration::from_millis(500)) => {
                    if role.done() { break; }
                }
                _ = &mut stop => { tracing::warn!("terminated"); break; }
            }
        }
        role.stop().await?;
        Ok(ExitCode::SUCCESS)
    })
}

/// Runs `aup learner`.
pub fn learner(args: LearnerArgs) -> Result<ExitCode> {
    let token = roles::load_token(args.token_file.as_deref())?;
    runtime()?.block_on(async move {
        // The role finishes by itself when the run ends; SIGTERM makes it checkpoint and stop.
        let options = LearnerOptions {
            coordinator: args.coordinator,
            transport: Transport::Tcp,
            listen: Listen::Tcp(args.listen),
            advertise: args.advertise,
            token,
            device: args.device,
            run_dir: args.run_dir,
            resume: args.resume,
        };
        let summary = aup_learner::run(options, terminated()).await?;
        tracing::info!(
            version = summary.policy_version,
            trained_steps = summary.trained_steps,
            "learner exiting"
        );
        Ok(ExitCode::SUCCESS)
    })
}

/// Runs `aup actor`.
pub fn actor(args: ActorArgs) -> Result<ExitCode> {
    // libtorch's OpenMP threads spin while they wait: several processes with a thread per core
    // each spin against each other. An actor's batch of 8-16 needs one thread. Set before any
    // thread starts and before libtorch reads it.
    if std::env::var_os("OMP_NUM_THREADS").is_none() {
        std::env::set_var("OMP_NUM_THREADS", "1");
    }
    let token = roles::load_token(args.token_file.as_deref())?;
    let runtime = runtime()?;
    let stop = Arc::new(AtomicBool::new(false));
    let flag = Arc::clone(&stop);
    runtime.spawn(async move {
        terminated().await;
        flag.store(true, Ordering::Relaxed);
    });
    let options = ActorOptions {
        coordinator: args.coordinator,
        slot: args.slot,
        transport: Transport::Tcp,
        token,
        device: args.device,
        name: format!("actor pid {}", std::process::id()),
    };
    let summary = aup_actor::run(options, runtime.handle().clone(), stop)?;
    tracing::info!(
        env_steps = summary.env_steps,
        episodes = summary.episodes,
        "actor exiting"
    );
    Ok(ExitCode::SUCCESS)
}

/// Runs `aup status`.
pub fn status(args: StatusArgs) -> Result<ExitCode> {
    let path = PathBuf::from(&args.target);
    // A run directory that no process holds is a stopped run: its files say where it stopped.
    if path.is_dir()
        && !DirLock::is_held(&path.join(aup_rundir::LOCK))
            .with_context(|| format!("probing whether a process holds {}", path.display()))?
    {
        let status = aup_coordinator::run_status::stopped(&path).with_context(|| {
            format!(
                "{} is not running, and its files do not say where it stopped",
                path.display()
            )
        })?;
        show(status, args.json, false);
        return Ok(ExitCode::SUCCESS);
    }
    let address = if path.is_dir() {
        let file = path.join("coordinator.addr");
        std::fs::read_to_string(&file)
            .with_context(|| format!("reading {}", file.display()))?
            .trim()
            .to_string()
    } else {
        args.target.clone()
    };
    let mut token = roles::load_token(args.token_file.as_deref())?;
    if token.is_none() && path.is_dir() {
        token = roles::read_run_token(&path)?;
    }
    let runtime = runtime()?;
    let ask = || {
        runtime.block_on(async {
            let mut client =
                aup_proto::clients::coordinator(&Transport::Tcp, &address, token.clone())?;
            let reply =
                tokio::time::timeout(Duration::from_secs(10), client.status(StatusRequest {}))
                    .await
                    .with_context(|| format!("no answer from {address} within 10 s"))?
                    .with_context(|| format!("asking {address} for the run's status"))?;
            anyhow::Ok(reply.into_inner())
        })
    };
    if !args.watch {
        show(ask()?, args.json, true);
        return Ok(ExitCode::SUCCESS);
    }
    let redraw = !args.json && std::io::IsTerminal::is_terminal(&std::io::stdout());
    loop {
        let status = ask()?;
        let finished = status.phase == RunPhase::Finished as i32;
        if redraw {
            // Home and clear, so the table is redrawn in place.
            print!("\x1b[H\x1b[2J");
        }
        show(status, args.json, true);
        if finished {
            return Ok(ExitCode::SUCCESS);
        }
        std::thread::sleep(WATCH_EVERY);
    }
}

/// Prints a status as text or one JSON object; `running` is false for a stopped run's status
/// read from its files.
fn show(status: aup_proto::v1::RunStatus, json: bool, running: bool) {
    let phase = RunPhase::try_from(status.phase)
        .map(|p| {
            p.as_str_name()
                .trim_start_matches("RUN_PHASE_")
                .to_lowercase()
        })
        .unwrap_or_else(|_| "unknown".into());
    if json {
        let actors: Vec<serde_json::Value> = status
            .actors
            .iter()
            .map(|a| {
                serde_json::json!({
                    "slot": a.slot, "incarnation": a.incarnation, "registrations": a.registrations,
                    "episodes": a.episodes, "last_seen_seconds_ago": finite(a.last_seen_seconds_ago),
                })
            })
            .collect();
        let run_id = status
            .header
            .as_ref()
            .map(|h| h.run_id.clone())
            .unwrap_or_default();
        let object = serde_json::json!({
            "run_id": run_id, "running": running, "phase": phase, "task": status.task, "condition": status.condition,
            "total_steps": status.total_steps, "trained_steps": status.trained_steps,
            "policy_version": status.policy_version, "episodes": status.episodes,
            "duplicate_episodes": status.duplicate_episodes,
            "recent_reward": finite(status.recent_reward),
            "recent_side_effects": finite(status.recent_side_effects),
            "recent_length": finite(status.recent_length),
            "learner_registered": status.learner_registered, "actors": actors,
            "stale_steps": status.stale_steps, "rejected_chunks": status.rejected_chunks,
            "elapsed_seconds": status.elapsed_seconds, "last_checkpoint": status.last_checkpoint,
            "run_dir": status.run_dir, "learner_address": status.learner_address,
            "phases": status.phases.iter().map(|t| serde_json::json!({
                "phase": t.phase, "aux_index": t.aux_index, "wall_seconds": t.wall_seconds,
                "env_steps": t.env_steps, "reports": t.reports,
                "env_steps_per_sec": finite(t.env_steps as f64 / t.wall_seconds),
            })).collect::<Vec<_>>(),
            "estimated_seconds_left": finite(status.estimated_seconds_left),
        });
        println!("{object}");
    } else {
        println!(
            "run        {}",
            status.header.map(|h| h.run_id).unwrap_or_default()
        );
        if running || phase == "finished" {
            println!("phase      {phase}");
        } else {
            println!("phase      stopped in {phase} (no process holds the run; read from its files; `aup train --resume` goes on)");
        }
        println!("task       {} ({})", status.task, status.condition);
        println!(
            "steps      {} / {} ({:.1}%), policy version {}",
            status.trained_steps,
            status.total_steps,
            100.0 * status.trained_steps as f64 / status.total_steps.max(1) as f64,
            status.policy_version
        );
        println!(
            "episodes   {} (last 100: reward {}, side effects {}, length {})",
            status.episodes,
            crate::terminal::figure(status.recent_reward, 3),
            crate::terminal::figure(status.recent_side_effects, 3),
            crate::terminal::figure(status.recent_length, 0)
        );
        println!(
            "learner    {}; stale steps {}, rejected chunks {}",
            if status.learner_registered {
                "registered"
            } else {
                "not registered"
            },
            status.stale_steps,
            status.rejected_chunks
        );
        for a in &status.actors {
            println!(
                "actor {:<4} incarnation {}, {} registrations, {} episodes, seen {:.1} s ago",
                a.slot, a.incarnation, a.registrations, a.episodes, a.last_seen_seconds_ago
            );
        }
        for t in &status.phases {
            let name = if t.phase == "aux" {
                format!("aux {}", t.aux_index)
            } else {
                t.phase.clone()
            };
            let rate = if t.env_steps > 0 && t.wall_seconds > 0.0 {
                format!(", {:.0} env steps/s", t.env_steps as f64 / t.wall_seconds)
            } else {
                String::new()
            };
            println!(
                "time in    {name:<8} {} ({} env steps, {} reports{rate})",
                hours_minutes(t.wall_seconds),
                t.env_steps,
                t.reports
            );
        }
        let left = status.estimated_seconds_left;
        println!(
            "time left  {}",
            if left.is_finite() {
                format!("about {} at the rates so far", hours_minutes(left))
            } else {
                "not known yet (a phase still to come has no measured rate)".to_string()
            }
        );
        println!("checkpoint {}", status.last_checkpoint);
        println!("run dir    {}", status.run_dir);
    }
}

/// `1 h 05 min`, `4 min 10 s`, `12 s`.
fn hours_minutes(seconds: f64) -> String {
    let s = seconds.max(0.0).round() as u64;
    match s {
        0..60 => format!("{s} s"),
        60..3600 => format!("{} min {:02} s", s / 60, s % 60),
        _ => format!("{} h {:02} min", s / 3600, s % 3600 / 60),
    }
}

fn finite(x: f64) -> serde_json::Value {
    if x.is_finite() {
        serde_json::json!(x)
    } else {
        serde_json::Value::Null
    }
}

/// Runs `aup healthcheck`: exit 0 when the role answers SERVING.
pub fn healthcheck(args: HealthcheckArgs) -> Result<ExitCode> {
    let token = roles::load_token(args.token_file.as_deref())?;
    let serving = runtime()?.block_on(async {
        let channel = Transport::Tcp.channel(&args.address)?;
        let mut client = tonic_health::pb::health_client::HealthClient::with_interceptor(
            channel,
            AttachToken(token),
        );
        let request = tonic_health::pb::HealthCheckRequest {
            service: args.service.clone(),
        };
        let reply = tokio::time::timeout(Duration::from_secs(5), client.check(request))
            .await
            .with_context(|| format!("no answer from {} within 5 s", args.address))??;
        anyhow::Ok(reply.into_inner().status)
    })?;
    if serving == tonic_health::pb::health_check_response::ServingStatus::Serving as i32 {
        println!("serving");
        Ok(ExitCode::SUCCESS)
    } else {
        bail!("{} is not serving (status {serving})", args.address)
    }
}
