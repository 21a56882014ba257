//! The coordinator's gRPC service over the shared [`Run`].

use std::sync::{Arc, Mutex};

use aup_proto::v1::coordinator_server::Coordinator;
use aup_proto::v1::{
    EpisodeAck, EpisodeReport, RegisterReply, RegisterRequest, RunStatus, StatusRequest, UpdateAck,
    UpdateReport,
};
use aup_proto::Rejection;
use tonic::{Request, Response, Status};

use crate::run::Run;
use crate::CoordinatorError;

/// Serves one run.
#[derive(Clone)]
pub struct CoordinatorService {
    run: Arc<Mutex<Run>>,
}

impl CoordinatorService {
    /// A service over `run`.
    pub fn new(run: Arc<Mutex<Run>>) -> Self {
        CoordinatorService { run }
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
        let reply = self.lock()?.register(request.get_ref())?;
        Ok(Response::new(reply))
    }

    async fn report_episodes(
        &self,
        request: Request<EpisodeReport>,
    ) -> Result<Response<EpisodeAck>, Status> {
        let report = request.into_inner();
        let mut run = self.lock()?;
        Rejection::check_header(report.header.as_ref(), run.run_id())?;
        let recorded = run
            .record_episodes(
                report.actor_slot,
                report.incarnation,
                &report.episodes,
                report.last,
            )
            .map_err(status_of)?;
        let phase = run.status().phase;
        Ok(Response::new(EpisodeAck { recorded, phase }))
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
