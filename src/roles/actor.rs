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
        .spawn(move || {
            let slot = options.slot;
            let result = aup_actor::run(options, runtime, stop);
            // The thread's result is read only when the run ends: say why at once.
            if let Err(e) = &result {
                tracing::error!(slot, error = %e, "actor failed");
            }
            result.context("actor")
        })
        .context("starting an actor thread")
}
