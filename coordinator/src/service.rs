//! The coordinator's gRPC service over the shared [`Run`].

use std::sync::{Arc, Mutex};

use aup_proto::v1::coordinator_server::Coordinator;
use aup_proto::v1::{
    EpisodeAck, EpisodeReport, RegisterReply, RegisterRequest, RunStatus, StatusRequest, UpdateAck,
    UpdateReport,
};
use aup_proto::Rejection;
use tonic::{Request, Response, Status};

use crate::lease::LeaseProbe;
use crate::run::Run;
use crate::CoordinatorError;

/// Serves one run.
#[derive(Clone)]
pub struct CoordinatorService {
    run: Arc<Mutex<Run>>,
    probe: LeaseProbe,
}

impl CoordinatorService {
    /// A service over `run`; `probe` asks the learner holding the lease whether it is alive.
    pub fn new(run: Arc<Mutex<Run>>, probe: LeaseProbe) -> Self {
        CoordinatorService { run, probe }
    }

    /// Runs `work` on the run under its lock on tokio's blocking pool: the run appends and
    /// syncs its logs, and that must not stall the async threads serving the other calls.
    async fn with_run<T: Send + 'static>(
        &self,
        work: impl FnOnce(&mut Run) -> Result<T, Status> + Send + 'static,
    ) -> Result<T, Status> {
        let run = Arc::clone(&self.run);
        tokio::task::spawn_blocking(move || {
            let mut run = run
                .lock()
                .map_err(|_| Status::internal("the coordinator's state is poisoned"))?;
            work(&mut run)
        })
        .await
        .map_err(|e| Status::internal(format!("the coordinator's work on a call failed: {e}")))?
    }
}

#[tonic::async_trait]
impl Coordinator for CoordinatorService {
    async fn register(
        &self,
        request: Request<RegisterRequest>,
    ) -> Result<Response<RegisterReply>, Status> {
        let request = Arc::new(request.into_inner());
        // The probe is a call to the holder: made without holding the run's lock.
        let asked = Arc::clone(&request);
        let probe = self
            .with_run(move |run| {
                Ok(run
                    .lease_to_probe(&asked)
                    .map(|holder| (holder, run.run_id().to_string())))
            })
            .await?;
        if let Some(((address, incarnation), run_id)) = probe {
            if !self
                .probe
                .holder_alive(&address, incarnation, &run_id)
                .await
            {
                self.with_run(move |run| {
                    run.holder_gone(incarnation);
                    Ok(())
                })
                .await?;
            }
        }
        let reply = self
            .with_run(move |run| Ok(run.register(&request)?))
            .await?;
        Ok(Response::new(reply))
    }

    async fn report_episodes(
        &self,
        request: Request<EpisodeReport>,
    ) -> Result<Response<EpisodeAck>, Status> {
        let report = request.into_inner();
        self.with_run(move |run| {
            Rejection::check_header(report.header.as_ref(), run.run_id())?;
            let outcome = run.record_episodes(&report).map_err(status_of)?;
            Ok(Response::new(EpisodeAck {
                recorded: outcome.recorded,
                phase: run.status().phase,
                held: outcome.held,
            }))
        })
        .await
    }

    async fn report_update(
        &self,
        request: Request<UpdateReport>,
    ) -> Result<Response<UpdateAck>, Status> {
        let report = request.into_inner();
        self.with_run(move |run| {
            Rejection::check_header(report.header.as_ref(), run.run_id())?;
            Ok(Response::new(
                run.record_update(&report).map_err(status_of)?,
            ))
        })
        .await
    }

    async fn status(
        &self,
        _request: Request<StatusRequest>,
    ) -> Result<Response<RunStatus>, Status> {
        self.with_run(|run| Ok(Response::new(run.status()))).await
    }
}

/// A refusal is the rejection's status; anything else is the coordinator's own failure.
fn status_of(e: CoordinatorError) -> Status {
    match e {
        CoordinatorError::Refused(rejection) => Status::from(rejection),
        e => Status::internal(e.to_string()),
    }
}
