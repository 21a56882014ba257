//! The coordinator role: opens the run directory, serves `aup.v1.Coordinator`, and says when
//! the run is done.

use std::net::SocketAddr;
use std::path::Path;
use std::sync::{Arc, Mutex};
use std::time::Duration;

use anyhow::{Context, Result};
use aup_coordinator::lease::LeaseProbe;
use aup_coordinator::{CoordinatorService, OpenMode, Run};
use aup_proto::transport::{Token, MAX_MESSAGE_BYTES};
use aup_proto::v1::coordinator_server::CoordinatorServer;
use aup_proto::v1::RunStatus;
use aup_proto::RunConfig;
use tokio::sync::oneshot;
use tokio::task::JoinHandle;

use super::metrics_http::{self, MetricsServer};
use aup_proto::server::{self, guarded, with_health_and_reflection, Listen};

/// How long after the step budget is spent the coordinator waits for actors' last reports.
pub const FINISH_GRACE: Duration = Duration::from_secs(15);

/// A running coordinator.
pub struct CoordinatorRole {
    /// Where the other roles reach it.
    pub address: String,
    run: Arc<Mutex<Run>>,
    shutdown: Option<oneshot::Sender<()>>,
    server: JoinHandle<Result<(), server::ServerError>>,
    metrics: Option<MetricsServer>,
}

/// Opens (or resumes) the run in `run_dir` and serves it on `listen`; a TCP address is also
/// written to `RUN_DIR/coordinator.addr`. With `metrics`, Prometheus's `/metrics` is served
/// there too (its address in `RUN_DIR/metrics.addr`).
pub async fn start(
    run_dir: &Path,
    config: RunConfig,
    mode: OpenMode,
    listen: Listen,
    token: Option<Token>,
    metrics: Option<SocketAddr>,
) -> Result<CoordinatorRole> {
    // Bind first: a refused address must leave no run directory behind.
    let tcp = matches!(listen, Listen::Tcp(_));
    // The learner is dialled over the network the coordinator serves on.
    let transport = listen.transport();
    let probe = LeaseProbe::new(transport, token.clone());
    let bound = listen.bind(token.as_ref()).await?;
    let run = Run::open(run_dir, config, mode)
        .with_context(|| format!("opening the run in {}", run_dir.display()))?;
    let run = Arc::new(Mutex::new(run));
    let address = bound.address.clone();
    if tcp {
        aup_rundir::log::write_atomic(
            &run_dir.join("coordinator.addr"),
            format!("{address}\n").as_bytes(),
        )?;
    }
    let service = CoordinatorServer::new(CoordinatorService::new(Arc::clone(&run), probe))
        .max_decoding_message_size(MAX_MESSAGE_BYTES)
        .max_encoding_message_size(MAX_MESSAGE_BYTES);
    let router = server::builder().add_service(guarded(service, &token));
    let router = with_health_and_reflection::<CoordinatorServer<CoordinatorService>>(
        router,
        "aup.v1.Coordinator",
        &token,
    )
    .await?;
    let (tx, rx) = oneshot::channel::<()>();
    let server = tokio::spawn(server::serve(router, bound, async {
        let _ = rx.await;
    }));
    tracing::info!(address = %address, run_dir = %run_dir.display(), "coordinator serving");
    let metrics = match metrics {
        Some(listen) => {
            let shared = Arc::clone(&run);
            let server = metrics_http::start(listen, move || match shared.lock() {
                Ok(run) => run.prometheus(),
                Err(_) => String::new(),
            })
            .await?;
            aup_rundir::log::write_atomic(
                &run_dir.join("metrics.addr"),
                format!("{}\n", server.address).as_bytes(),
            )?;
            Some(server)
        }
        None => None,
    };
    Ok(CoordinatorRole {
        address,
        run,
        shutdown: Some(tx),
        server,
        metrics,
    })
}

impl CoordinatorRole {
    /// The run's state.
    pub fn status(&self) -> RunStatus {
        self.run.lock().expect("run lock").status()
    }

    /// Whether the run is over and the actors are done reporting.
    pub fn done(&self) -> bool {
        self.run.lock().expect("run lock").done(FINISH_GRACE)
    }

    /// Stops serving and waits for the server to end.
    pub async fn stop(mut self) -> Result<()> {
        if let Some(tx) = self.shutdown.take() {
            let _ = tx.send(());
        }
        self.server.await.context("coordinator server task")??;
        if let Some(metrics) = self.metrics.take() {
            metrics.stop().await;
        }
        // Finish the MCAP file properly (summary and indexes) once nothing more can arrive.
        self.run
            .lock()
            .expect("run lock")
            .close()
            .context("finishing the episode recording")
    }
}
