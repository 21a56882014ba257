//! The learner role's lifecycle, as `aup_actor::run` is the actor's: bind, fetch the run's
//! config from the coordinator, build the trainer (fresh or from the newest checkpoint), serve
//! `aup.v1.Learner`, take the run's lease, train on its own thread, and stop when the run ends
//! or the caller says so.

use std::future::Future;
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Duration;

use aup_nets::DeviceChoice;
use aup_proto::clients::{self, Backoff, CoordinatorClient};
use aup_proto::credential::{CredentialError, RoleKey};
use aup_proto::dir_lock::{DirLock, LockError};
use aup_proto::server::{self, guarded, with_health_and_reflection, Listen, ServerError};
use aup_proto::transport::{Token, Transport, TransportError, MAX_MESSAGE_BYTES};
use aup_proto::v1::learner_server::LearnerServer;
use aup_proto::v1::{RegisterRequest, Role, StatusRequest};
use aup_proto::{ConfigError, RunConfig};
use tokio::sync::oneshot;
use tokio::task::JoinHandle;

use crate::{LearnerError, LearnerService, LearnerSettings, TrainSummary, Trainer};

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

/// What can stop a learner from starting or finishing.
#[derive(Debug, thiserror::Error)]
pub enum RoleError {
    /// Its address cannot be bound or served.
    #[error(transparent)]
    Server(#[from] ServerError),
    /// The coordinator's address does not parse.
    #[error(transparent)]
    Transport(#[from] TransportError),
    /// The coordinator refused to register this learner.
    #[error("the coordinator refused the learner: {0}")]
    Refused(String),
    /// The coordinator never answered the registration.
    #[error("the coordinator at {0} did not answer for a long time: is it running, and is that its address?")]
    CoordinatorAway(String),
    /// The coordinator would not say where its run directory is.
    #[error("asking the coordinator for its run directory (or pass --run-dir): {0}")]
    RunDir(tonic::Status),
    /// The config the coordinator sent does not parse.
    #[error("the coordinator's run config: {0}")]
    Config(#[from] ConfigError),
    /// `--device` or `learner.device` names no device.
    #[error(transparent)]
    Device(#[from] aup_nets::NetsError),
    /// The checkpoint directory cannot be made.
    #[error("creating the checkpoint directory {path}: {source}")]
    CheckpointDir {
        /// The directory.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// Another learner still writes the checkpoints.
    #[error(transparent)]
    CheckpointLock(#[from] LockError),
    /// The role key the coordinator granted does not parse.
    #[error(transparent)]
    Credential(#[from] CredentialError),
    /// The coordinator granted a lease that contradicts the one held.
    #[error("{0}")]
    Lease(String),
    /// Building the trainer or training failed.
    #[error(transparent)]
    Training(#[from] LearnerError),
    /// The training thread could not start, or panicked.
    #[error("the training thread {0}")]
    Thread(&'static str),
    /// A task of the role's runtime was cancelled or panicked.
    #[error("the learner's {what} task: {source}")]
    Task {
        /// Which task.
        what: &'static str,
        /// The cause.
        source: tokio::task::JoinError,
    },
}

/// How long a learner keeps serving after training ends, so that actors hear the run is over.
pub const LINGER: Duration = Duration::from_secs(2);

/// Runs a learner until the run ends, or until `shutdown` resolves (then it checkpoints and
/// stops after its current update).
pub async fn run(
    options: LearnerOptions,
    shutdown: impl Future<Output = ()>,
) -> Result<TrainSummary, RoleError> {
    let role = LearnerRole::start(options).await?;
    let stop = role.stop_handle();
    let finish = role.finish(LINGER);
    tokio::pin!(finish, shutdown);
    tokio::select! {
        summary = &mut finish => return summary,
        () = &mut shutdown => {
            tracing::warn!("told to stop: checkpointing and stopping");
            stop.store(true, Ordering::Relaxed);
        }
    }
    finish.await
}

/// A running learner.
pub struct LearnerRole {
    stop: Arc<AtomicBool>,
    training: std::thread::JoinHandle<Result<TrainSummary, LearnerError>>,
    shutdown: Option<oneshot::Sender<()>>,
    server: JoinHandle<Result<(), ServerError>>,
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

/// How many times a learner asks a coordinator that does not answer (about ten minutes at
/// the backoff's cap).
const REGISTER_ATTEMPTS: u32 = 400;

/// Registers with the coordinator, retrying while it is away: first without an address (the
/// config), then with `address`, renewing `held` and saying what it `resumed_from` (the lease).
async fn register(
    coordinator: &CoordinatorClient,
    coordinator_address: &str,
    address: &str,
    held: Option<&Registration>,
    (resumed_from, lease_proof): (&str, &str),
) -> Result<Registration, RoleError> {
    let mut backoff = Backoff::default();
    let asked = std::time::Instant::now();
    for _ in 0..REGISTER_ATTEMPTS {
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
                return Ok(Registration {
                    run_id: reply.header.map(|h| h.run_id).unwrap_or_default(),
                    config: RunConfig::from_toml(&reply.config_toml)?,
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
            Err(status) => return Err(RoleError::Refused(status.message().to_string())),
        }
    }
    Err(RoleError::CoordinatorAway(coordinator_address.to_string()))
}

/// How long a new learner waits for an old one that still holds the checkpoints (one told to
/// stop writes its last checkpoint first).
const CHECKPOINT_LOCK_WAIT: Duration = Duration::from_secs(60);

/// Makes this learner the only one writing `checkpoint_dir`.
async fn take_checkpoint_lock(checkpoint_dir: PathBuf) -> Result<DirLock, RoleError> {
    tokio::task::spawn_blocking(move || -> Result<DirLock, RoleError> {
        std::fs::create_dir_all(&checkpoint_dir).map_err(|source| RoleError::CheckpointDir {
            path: checkpoint_dir.clone(),
            source,
        })?;
        Ok(DirLock::acquire_within(
            &checkpoint_dir.join(aup_rundir::LOCK),
            CHECKPOINT_LOCK_WAIT,
        )?)
    })
    .await
    .map_err(|source| RoleError::Task {
        what: "checkpoint lock",
        source,
    })?
}

impl LearnerRole {
    /// Starts a learner and its training thread.
    pub async fn start(options: LearnerOptions) -> Result<LearnerRole, RoleError> {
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
        let first = register(&coordinator, &options.coordinator, "", None, ("", "")).await?;
        let (run_id, config) = (first.run_id.clone(), first.config.clone());
        let run_dir = match &options.run_dir {
            Some(dir) => dir.clone(),
            None => {
                let mut client = coordinator.clone();
                let status = client
                    .status(StatusRequest {})
                    .await
                    .map_err(RoleError::RunDir)?
                    .into_inner();
                PathBuf::from(status.run_dir)
            }
        };
        let device: DeviceChoice = options
            .device
            .as_deref()
            .unwrap_or(&config.learner.device)
            .parse()?;
        let checkpoint_dir = aup_rundir::checkpoint_dir(&run_dir);
        let lock = take_checkpoint_lock(checkpoint_dir.clone()).await?;
        let settings = LearnerSettings {
            config: config.clone(),
            run_id: run_id.clone(),
            checkpoint_dir,
            resume: options.resume,
        };
        let trainer = tokio::task::spawn_blocking(move || Trainer::new(settings, device))
            .await
            .map_err(|source| RoleError::Task {
                what: "set-up",
                source,
            })??;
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
        let router = server::builder().add_service(guarded(service, &options.token));
        let router = with_health_and_reflection::<LearnerServer<LearnerService>>(
            router,
            "aup.v1.Learner",
            &options.token,
        )
        .await?;
        let (tx, rx) = oneshot::channel::<()>();
        let server = tokio::spawn(server::serve(router, bound, async {
            let _ = rx.await;
        }));
        let lease = register(
            &coordinator,
            &options.coordinator,
            &address,
            Some(&first),
            (&resumed_from, &lease_proof),
        )
        .await?;
        let key = RoleKey::from_hex(&lease.role_key, "the coordinator's role key")?;
        identity
            .grant(lease.incarnation, lease.credential, key)
            .map_err(RoleError::Lease)?;
        tracing::info!(address = %address, device = %device, run_id = %run_id, incarnation = lease.incarnation, "learner serving: it holds the run's lease");
        let stop = Arc::new(AtomicBool::new(false));
        let handle = tokio::runtime::Handle::current();
        let thread_stop = Arc::clone(&stop);
        let training = std::thread::Builder::new()
            .name("trainer".into())
            .spawn(move || {
                // Held until training ends, past the last checkpoint.
                let _lock = lock;
                trainer
                    .run(coordinator, handle, thread_stop)
                    .inspect_err(|e| {
                        // The run's error: logged here too, as `aup train` may end on its own
                        // account of the learner stopping first.
                        tracing::error!(error = %e, "training stopped");
                    })
            })
            .map_err(|_| RoleError::Thread("could not start"))?;
        Ok(LearnerRole {
            stop,
            training,
            shutdown: Some(tx),
            server,
        })
    }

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

    /// Waits for training to end, serves `linger` longer so actors hear that the run is over,
    /// then stops the server.
    pub async fn finish(mut self, linger: Duration) -> Result<TrainSummary, RoleError> {
        let training = self.training;
        let summary = tokio::task::spawn_blocking(move || training.join())
            .await
            .map_err(|source| RoleError::Task {
                what: "training join",
                source,
            })?
            .map_err(|_| RoleError::Thread("panicked"))??;
        tokio::time::sleep(linger).await;
        if let Some(tx) = self.shutdown.take() {
            let _ = tx.send(());
        }
        self.server.await.map_err(|source| RoleError::Task {
            what: "server",
            source,
        })??;
        Ok(summary)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn options(listen: &str) -> LearnerOptions {
        LearnerOptions {
            coordinator: "127.0.0.1:9".into(),
            transport: Transport::Tcp,
            listen: Listen::Tcp(listen.parse().unwrap()),
            advertise: None,
            token: None,
            device: None,
            run_dir: None,
            resume: false,
        }
    }

    #[tokio::test]
    async fn a_public_address_without_a_token_is_refused_before_anything_starts() {
        let e = run(options("0.0.0.0:0"), std::future::pending())
            .await
            .unwrap_err();
        assert!(
            matches!(
                e,
                RoleError::Server(ServerError::Transport(TransportError::TokenRequired(_)))
            ),
            "{e}"
        );
        assert!(e.to_string().contains("AUP_TOKEN"), "{e}");
    }

    #[tokio::test]
    async fn a_coordinator_address_that_does_not_parse_is_named() {
        let mut options = options("127.0.0.1:0");
        options.coordinator = "not an address".into();
        let e = run(options, std::future::pending()).await.unwrap_err();
        assert!(matches!(e, RoleError::Transport(_)), "{e}");
        assert!(e.to_string().contains("not an address"), "{e}");
    }
}
