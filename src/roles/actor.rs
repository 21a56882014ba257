//! The actor role: runs `aup_actor::run` on its own thread next to the process's runtime.

use std::sync::atomic::AtomicBool;
use std::sync::Arc;

use anyhow::{Context, Result};
use aup_actor::{ActorOptions, ActorSummary};

/// Starts one actor thread.
pub fn spawn(
    options: ActorOptions,
    runtime: tokio::runtime::Handle,
    stop: Arc<AtomicBool>,
) -> Result<std::thread::JoinHandle<Result<ActorSummary>>> {
    let name = format!("actor-{}", options.slot);
    std::thread::Builder::new()
        .name(name)
        .spawn(move || aup_actor::run(options, runtime, stop).context("actor"))
        .context("starting an actor thread")
}
