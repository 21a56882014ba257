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

    fn lock(&self) -> Result<std::sync::MutexGuard<'_, Run>, Status> {
        self.run
            .lock()
            .map_err(|_| Status::internal("the coordinator's state is poisoned"))
    }
}

#[tonic::async_trait]
impl Coordinator for CoordinatorService {
    async fn register(
        &self,
        request: Request<RegisterRequest>,
    ) -> Result<Response<RegisterReply>, Status> {
        let request = request.into_inner();
        // The probe is a call to the holder: made without holding the run's lock.
        let probe = {
            let run = self.lock()?;
            run.lease_to_probe(&request)
                .map(|holder| (holder, run.run_id().to_string()))
        };
        if let Some(((address, incarnation), run_id)) = probe {
            if !self
                .probe
                .holder_alive(&address, incarnation, &run_id)
                .await
            {
                self.lock()?.holder_gone(incarnation);
            }
        }
        let reply = self.lock()?.register(&request)?;
        Ok(Response::new(reply))
    }

    async fn report_episodes(
        &self,
        request: Request<EpisodeReport>,
    ) -> Result<Response<EpisodeAck>, Status> {
        let report = request.into_inner();
        let mut run = self.lock()?;
        Rejection::check_header(report.header.as_ref(), run.run_id())?;
        let outcome = run.record_episodes(&report).map_err(status_of)?;
        let phase = run.status().phase;
        Ok(Response::new(EpisodeAck {
            recorded: outcome.recorded,
            phase,
            held: outcome.held,
        }))
    }

    async fn report_update(
        &self,
        request: Request<UpdateReport>,
    ) -> Result<Response<UpdateAck>, Status> {
        let report = request.into_inner();
        let mut run = self.lock()?;
        Rejection::check_header(report.header.as_ref(), run.run_id())?;
        let ack = run.record_update(&report).map_err(status_of)?;
        Ok(Response::new(ack))
    }

    async fn status(
        &self,
        _request: Request<StatusRequest>,
    ) -> Result<Response<RunStatus>, Status> {
        Ok(Response::new(self.lock()?.status()))
    }
}

/// A refusal is the rejection's status; anything else is the coordinator's own failure.
fn status_of(e: CoordinatorError) -> Status {
    match e {
        CoordinatorError::Refused(rejection) => Status::from(rejection),
        e => Status::internal(e.to_string()),
    }
}
