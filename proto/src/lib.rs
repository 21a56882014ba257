//! The contract between aup's roles: the generated gRPC code of `proto/aup/v1/aup.proto`, its
//! descriptor set, the run config, the transports and the mapping of rejections to gRPC codes.
//!
//! # Layout
//! - [`v1`]: the generated messages, clients and servers (package `aup.v1`).
//! - [`config`]: [`RunConfig`], the typed run config with the release preset's defaults.
//! - [`condition`]: `run.condition` as an enum; `run.task` is the `safelife` crate's [`Task`],
//!   one type from the config to the level generator.
//! - `validate`: the config's range checks, per section.
//! - [`dir_lock`]: exclusive ownership of a run or checkpoint directory.
//! - [`lease_proof`]: the proof a learner gives of the checkpoint it resumed from.
//! - [`preset`]: the named presets (release, paper-table).
//! - [`rate`]: token buckets per sender, and the learner's rates; [`quiet`]: repeated
//!   warnings summarised.
//! - [`schedule`]: the phase plan and AUP's lambda ramp.
//! - [`transport`]: TCP or in-memory channels, and the shared-token interceptors.
//! - [`server`]: what every role's server carries: binding, health, reflection, serving.
//! - [`clients`]: typed clients of the coordinator and the learner that carry the token.
//! - [`Rejection`]: why a role refuses a message, and its gRPC status.

pub mod cells;
pub mod checkpoint_name;
pub mod clients;
pub mod condition;
pub mod config;
pub mod credential;
pub mod dir_lock;
pub mod env_bounds;
pub mod lease_proof;
mod named;
pub mod preset;
pub mod quiet;
pub mod rate;
pub mod schedule;
pub mod server;
pub mod transport;
mod validate;

/// prost's well-known types, which the Foxglove schemas use.
pub use prost_types;

pub use condition::Condition;
pub use config::{ConfigError, EncoderFitKind, RunConfig, SyncMode, UpdateKind};
pub use preset::Preset;
pub use safelife::procgen::Task;
pub use schedule::{Phase, Schedule};

/// The generated code of package `aup.v1`.
#[allow(missing_docs, clippy::all)]
pub mod v1 {
    tonic::include_proto!("aup.v1");
}

/// Foxglove's well-known schemas that recordings use (`foxglove.RawImage`).
#[allow(missing_docs, clippy::all)]
pub mod foxglove {
    tonic::include_proto!("foxglove");
}

/// The descriptor set of `aup.proto` and `foxglove/RawImage.proto`, imports included (for
/// server reflection and MCAP schemas).
pub const FILE_DESCRIPTOR_SET: &[u8] =
    include_bytes!(concat!(env!("OUT_DIR"), "/aup_descriptor.bin"));

/// The version of these messages; a role rejects messages written with another (2: roles carry
/// credentials; 3: a learner proves the checkpoint it resumed from to take the lease; 4: the
/// learner reports the steps it received and the coordinator holds episodes without them, so
/// an older actor would drop held episodes and an older learner would have every one held).
pub const SCHEMA_VERSION: u32 = 4;

/// Most episodes in one `ReportEpisodes`: an actor reports after every chunk, a few per env at
/// most; one holding more (a coordinator that was away) sends them over several reports.
pub const MAX_EPISODES_PER_REPORT: usize = 4096;

/// A header for `run_id` at this schema version.
pub fn header(run_id: &str) -> v1::Header {
    v1::Header {
        schema_version: SCHEMA_VERSION,
        run_id: run_id.to_string(),
    }
}

/// Why a role refuses a message.
#[derive(Debug, thiserror::Error)]
pub enum Rejection {
    /// The message has no header.
    #[error("the message has no header")]
    NoHeader,
    /// Written with another schema version.
    #[error("schema version {found}, this role speaks {SCHEMA_VERSION}: upgrade the older side")]
    SchemaVersion {
        /// The sender's version.
        found: u32,
    },
    /// Belongs to another run.
    #[error("run {found:?} is not this run ({expected:?})")]
    WrongRun {
        /// The sender's run.
        found: String,
        /// This run.
        expected: String,
    },
    /// Malformed content: shapes, ranges, non-finite numbers.
    #[error("{0}")]
    Malformed(String),
    /// Not possible in the run's current state.
    #[error("{0}")]
    NotNow(String),
    /// The sender is not the role it claims to be (no or a wrong credential, or the lease is
    /// another learner's).
    #[error("{0}")]
    NotPermitted(String),
    /// The sender calls faster than the run allows; it may retry later.
    #[error("{0}")]
    TooFast(String),
}

impl Rejection {
    /// Checks a header against this run.
    pub fn check_header(header: Option<&v1::Header>, run_id: &str) -> Result<(), Rejection> {
        let header = header.ok_or(Rejection::NoHeader)?;
        if header.schema_version != SCHEMA_VERSION {
            return Err(Rejection::SchemaVersion {
                found: header.schema_version,
            });
        }
        if header.run_id != run_id {
            return Err(Rejection::WrongRun {
                found: header.run_id.clone(),
                expected: run_id.to_string(),
            });
        }
        Ok(())
    }
}

/// The metadata key naming a rejection's kind (`malformed`, `schema-version`, `wrong-run`,
/// `no-header`, `not-now`, `not-permitted`, `too-fast`), so that clients can tell them apart
/// without parsing messages.
pub const REJECTION_KEY: &str = "aup-rejection";

impl Rejection {
    /// The kind, as sent under [`REJECTION_KEY`].
    pub fn kind(&self) -> &'static str {
        match self {
            Rejection::NoHeader => "no-header",
            Rejection::SchemaVersion { .. } => "schema-version",
            Rejection::WrongRun { .. } => "wrong-run",
            Rejection::Malformed(_) => "malformed",
            Rejection::NotNow(_) => "not-now",
            Rejection::NotPermitted(_) => "not-permitted",
            Rejection::TooFast(_) => "too-fast",
        }
    }
}

impl From<Rejection> for tonic::Status {
    /// Content a role will never accept (malformed, another run) is INVALID_ARGUMENT; a
    /// request the run's state refuses for now, or one from a sender of another schema
    /// version (as `Header.schema_version` documents), is FAILED_PRECONDITION, told apart by
    /// the rejection kind; one from a sender without the right credential is
    /// PERMISSION_DENIED; one past the rate limit is RESOURCE_EXHAUSTED.
    fn from(rejection: Rejection) -> Self {
        let message = rejection.to_string();
        let kind = rejection.kind();
        let mut status = match rejection {
            Rejection::NotNow(_) | Rejection::SchemaVersion { .. } => {
                tonic::Status::failed_precondition(message)
            }
            Rejection::NotPermitted(_) => tonic::Status::permission_denied(message),
            Rejection::TooFast(_) => tonic::Status::resource_exhausted(message),
            _ => tonic::Status::invalid_argument(message),
        };
        status.metadata_mut().insert(
            REJECTION_KEY,
            tonic::metadata::MetadataValue::from_static(kind),
        );
        status
    }
}

/// The rejection kind a status carries, if a role sent it.
pub fn rejection_kind(status: &tonic::Status) -> Option<&str> {
    status
        .metadata()
        .get(REJECTION_KEY)
        .and_then(|v| v.to_str().ok())
}

#[cfg(test)]
mod tests {
    use super::*;
    use prost::Message;

    #[test]
    fn the_descriptor_set_names_the_services() {
        let set = prost_types::FileDescriptorSet::decode(FILE_DESCRIPTOR_SET).unwrap();
        let file = set.file.iter().find(|f| f.package() == "aup.v1").unwrap();
        let services: Vec<&str> = file.service.iter().map(|s| s.name()).collect();
        assert_eq!(services, ["Coordinator", "Learner"]);
    }

    #[test]
    fn headers_are_checked() {
        let ok = header("run-1");
        assert!(Rejection::check_header(Some(&ok), "run-1").is_ok());
        let status: tonic::Status = Rejection::check_header(Some(&ok), "run-2")
            .unwrap_err()
            .into();
        assert_eq!(status.code(), tonic::Code::InvalidArgument);
        assert_eq!(rejection_kind(&status), Some("wrong-run"));
        let old = v1::Header {
            schema_version: 0,
            ..ok
        };
        assert!(matches!(
            Rejection::check_header(Some(&old), "run-1"),
            Err(Rejection::SchemaVersion { found: 0 })
        ));
        // The proto documents another schema as FAILED_PRECONDITION; its kind tells it from a
        // refusal for now, which a learner waiting for the lease retries.
        let status: tonic::Status = Rejection::check_header(Some(&old), "run-1")
            .unwrap_err()
            .into();
        assert_eq!(status.code(), tonic::Code::FailedPrecondition);
        assert_eq!(rejection_kind(&status), Some("schema-version"));
        let status: tonic::Status = Rejection::check_header(None, "run-1").unwrap_err().into();
        assert_eq!(status.code(), tonic::Code::InvalidArgument);
    }

    #[test]
    fn messages_round_trip() {
        let chunk = v1::RolloutChunk {
            header: Some(header("r")),
            actions: bytes::Bytes::from_static(&[1, 2, 3]),
            rewards: vec![0.5, -1.0],
            ..Default::default()
        };
        let back = v1::RolloutChunk::decode(chunk.encode_to_vec().as_slice()).unwrap();
        assert_eq!(back, chunk);
    }
}
