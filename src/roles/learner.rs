//! The learner role: binds, builds the trainer (fresh or from the newest checkpoint), serves
//! `aup.v1.Learner`, registers with the coordinator, and trains on its own thread.

use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Duration;

use anyhow::{bail, Context, Result};
use aup_coordinator::run::LOCK_FILE;
use aup_learner::{LearnerService, LearnerSettings, TrainSummary, Trainer};
use aup_nets::DeviceChoice;
use aup_proto::clients::{self, Backoff, CoordinatorClient};
use aup_proto::credential::RoleKey;
use aup_proto::dir_lock::DirLock;
use aup_proto::transport::{Token, Transport, MAX_MESSAGE_BYTES};
use aup_proto::v1::learner_server::LearnerServer;
use aup_proto::v1::{RegisterRequest, Role, StatusRequest};
use aup_proto::RunConfig;
use tokio::sync::oneshot;
use tokio::task::JoinHandle;

use super::{guarded, serve, server_builder, with_health_and_reflection, Listen};

/// How to start a learner.
pub struct LearnerOptions {
    /// The coordinator's address.
    pub coordinator: String,
    /// The network the learner dials.
    pub transport: Transport,
    /// Where it listens.
    pub listen: Listen,
    /// The address to advertise instead of the bound one (a container's service name).
    pub advertise: Option<String>,
    /// The run's token.
    pub token: Option<Token>,
    /// Overrides `learner.device`.
    pub device: Option<String>,
    /// Where checkpoints go; the coordinator's run directory when absent.
    pub run_dir: Option<PathBuf>,
    /// Continue from the newest checkpoint.
    pub resume: bool,
}

/// A running learner.
pub struct LearnerRole {
    stop: Arc<AtomicBool>,
    training: std::thread::JoinHandle<Result<TrainSummary>>,
    shutdown: Option<oneshot::Sender<()>>,
    server: JoinHandle<Result<()>>,
}

/// What the coordinator handed this learner.
struct Registration {
    run_id: String,
    config: RunConfig,
    incarnation: u64,
    credential: String,
    /// Hex; only once the lease is granted.
    role_key: String,
    /// What the proof of the registration with an address signs.
    lease_challenge: String,
}

/// How long a learner keeps asking for a lease that a live learner holds (one told to stop
/// still serves a few seconds, so that actors hear the run is over).
const LEASE_WAIT: Duration = Duration::from_secs(60);

/// Registers with the coordinator, retrying while it is away: first without an address (the
/// config), then with `address`, renewing `held` and saying what it `resumed_from` (the lease).
async fn register(
    coordinator: &CoordinatorClient,
    address: &str,
    held: Option<&Registration>,
    (resumed_from, lease_proof): (&str, &str),
) -> Result<Registration> {
    let mut backoff = Backoff::default();
    let asked = std::time::Instant::now();
    for _ in 0..400 {
        let mut client = coordinator.clone();
        let request = RegisterRequest {
            header: Some(aup_proto::header(held.map_or("", |h| h.run_id.as_str()))),
            role: Role::Learner as i32,
            actor_slot: 0,
            learner_address: address.to_string(),
            name: format!("learner pid {}", std::process::id()),
            incarnation: held.map_or(0, |h| h.incarnation),
            credential: held.map(|h| h.credential.clone()).unwrap_or_default(),
            resumed_from: resumed_from.to_string(),
            lease_proof: lease_proof.to_string(),
        };
        match client.register(request).await {
            Ok(reply) => {
                let reply = reply.into_inner();
                let config = RunConfig::from_toml(&reply.config_toml)
                    .context("the coordinator's run config")?;
                return Ok(Registration {
                    run_id: reply.header.map(|h| h.run_id).unwrap_or_default(),
                    config,
                    incarnation: reply.incarnation,
                    credential: reply.credential,
                    role_key: reply.role_key,
                    lease_challenge: reply.lease_challenge,
                });
            }
            Err(status)
                if status.code() == tonic::Code::FailedPrecondition
                    && aup_proto::rejection_kind(&status) == Some("not-now")
                    && asked.elapsed() < LEASE_WAIT =>
            {
                tracing::info!(reason = %status.message(), "waiting for the run's lease");
                backoff.wait_async().await;
            }
            Err(status) if clients::retryable(status.code()) => {
                backoff.wait_async().await;
            }
            Err(status) => bail!("the coordinator refused the learner: {}", status.message()),
        }
    }
    bail!("the coordinator did not answer for a long time")
}

/// How long a new learner waits for an old one that still holds the checkpoints (one told to
/// stop writes its last checkpoint first).
const CHECKPOINT_LOCK_WAIT: Duration = Duration::from_secs(60);

/// Makes this learner the only one writing `checkpoint_dir`.
async fn take_checkpoint_lock(checkpoint_dir: PathBuf) -> Result<DirLock> {
    tokio::task::spawn_blocking(move || -> Result<DirLock> {
        std::fs::create_dir_all(&checkpoint_dir)
            .with_context(|| format!("creating {}", checkpoint_dir.display()))?;
        Ok(DirLock::acquire_within(
            &checkpoint_dir.join(LOCK_FILE),
            CHECKPOINT_LOCK_WAIT,
        )?)
    })
    .await
    .context("checkpoint lock task")?
}

/// Starts a learner and its training thread.
pub async fn start(options: LearnerOptions) -> Result<LearnerRole> {
    let coordinator = clients::coordinator(
        &options.transport,
        &options.coordinator,
        options.token.clone(),
    )?;
    let bound = options.listen.bind(options.token.as_ref()).await?;
    let address = options
        .advertise
        .clone()
        .unwrap_or_else(|| bound.address.clone());
    // A registration before the trainer exists would send actors to a learner that cannot
    // answer yet; this one only fetches the config and is repeated once serving.
    let first = register(&coordinator, "", None, ("", "")).await?;
    let (run_id, config) = (first.run_id.clone(), first.config.clone());
    let run_dir = match &options.run_dir {
        Some(dir) => dir.clone(),
        None => {
            let mut client = coordinator.clone();
            let status = client.status(StatusRequest {}).await?.into_inner();
            PathBuf::from(status.run_dir)
        }
    };
    let device_name = options
        .device
        .clone()
        .unwrap_or(config.learner.device.clone());
    let device: DeviceChoice = device_name.parse()?;
    let checkpoint_dir = super::coordinator::checkpoint_dir(&run_dir);
    let lock = take_checkpoint_lock(checkpoint_dir.clone()).await?;
    let settings = LearnerSettings {
        config: config.clone(),
        run_id: run_id.clone(),
        checkpoint_dir,
        resume: options.resume,
    };
    let trainer = tokio::task::spawn_blocking(move || Trainer::new(settings, device))
        .await
        .context("learner set-up task")??;
    let identity = Arc::clone(&trainer.identity);
    let resumed_from = trainer.resumed_from();
    let lease_proof = trainer.lease_proof(&first.lease_challenge, &address);
    let service = LearnerService::new(
        Arc::clone(&trainer.intake),
        Arc::clone(&trainer.frames),
        trainer.weights.clone(),
        Arc::clone(&identity),
    );
    let service = LearnerServer::new(service)
        .max_decoding_message_size(MAX_MESSAGE_BYTES)
        .max_encoding_message_size(MAX_MESSAGE_BYTES);
    let router = server_builder().add_service(guarded(service, &options.token));
    let router = with_health_and_reflection::<LearnerServer<LearnerService>>(
        router,
        "aup.v1.Learner",
        &options.token,
    )
    .await?;
    let (tx, rx) = oneshot::channel::<()>();
    let server = tokio::spawn(serve(router, bound, async {
        let _ = rx.await;
    }));
    let lease = register(
        &coordinator,
        &address,
        Some(&first),
        (&resumed_from, &lease_proof),
    )
    .await?;
    let key = RoleKey::from_hex(&lease.role_key, "the coordinator's role key")?;
    identity
        .grant(lease.incarnation, lease.credential, key)
        .map_err(anyhow::Error::msg)?;
    tracing::info!(address = %address, device = %device, run_id = %run_id, incarnation = lease.incarnation, "learner serving: it holds the run's lease");
    let stop = Arc::new(AtomicBool::new(false));
    let handle = tokio::runtime::Handle::current();
    let thread_stop = Arc::clone(&stop);
    let training = std::thread::Builder::new().name("trainer".into()).spawn(
        move || -> Result<TrainSummary> {
            // Held until training ends, past the last checkpoint.
            let _lock = lock;
            trainer.run(coordinator, handle, thread_stop).map_err(|e| {
                // The run's error: logged here too, as `aup train` may end on its own
                // account of the learner stopping first.
                tracing::error!(error = %e, "training stopped");
                anyhow::Error::from(e)
            })
        },
    )?;
    Ok(LearnerRole {
        stop,
        training,
        shutdown: Some(tx),
        server,
    })
}

impl LearnerRole {
    /// Asks the training thread to stop after its current update (it checkpoints first).
    pub fn request_stop(&self) {
        self.stop.store(true, Ordering::Relaxed);
    }

    /// Whether the training thread has ended (normally or not).
    pub fn training_ended(&self) -> bool {
        self.training.is_finished()
    }

    /// The flag behind [`request_stop`](Self::request_stop), for a signal handler.
    pub fn stop_handle(&self) -> Arc<AtomicBool> {
        Arc::clone(&self.stop)
    }

    /// Waits for training to end, serves a little longer so actors hear that the run is over,
    /// then stops the server.
    pub async fn finish(mut self, linger: Duration) -> Result<TrainSummary> {
        let training = self.training;
        let summary = tokio::task::spawn_blocking(move || training.join())
            .await
            .context("joining the trainer")?
            .map_err(|_| anyhow::anyhow!("the training thread panicked"))??;
        tokio::time::sleep(linger).await;
        if let Some(tx) = self.shutdown.take() {
            let _ = tx.send(());
        }
        self.server.await.context("learner server task")??;
        Ok(summary)
    }
}
