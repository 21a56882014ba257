//! Wiring the roles: how a role binds (TCP or the in-memory network), what every server
//! carries besides its own service (health, reflection, the token check, message limits), and
//! the coordinator, learner and actor roles built on that. Embedded and distributed runs call
//! the same functions with different listeners.

pub mod actor;
pub mod coordinator;
pub mod learner;
pub mod metrics_http;

use std::future::Future;
use std::net::SocketAddr;

use anyhow::{Context, Result};
use aup_proto::transport::{check_bind, CheckToken, MemoryNetwork, Token, MEMORY_SCHEME};
use tokio::io::DuplexStream;
use tokio_stream::wrappers::UnboundedReceiverStream;
use tonic::server::NamedService;
use tonic::service::interceptor::InterceptedService;
use tonic::transport::server::{Router, TcpIncoming};
use tonic::transport::Server;

/// Where a role listens.
#[derive(Clone)]
pub enum Listen {
    /// A TCP address (port 0 picks a free one).
    Tcp(SocketAddr),
    /// A name on an embedded run's in-memory network.
    Memory(MemoryNetwork, String),
}

/// A bound listener and the address others use to reach it.
pub struct Bound {
    /// `host:port` or `mem://name`.
    pub address: String,
    incoming: Incoming,
}

enum Incoming {
    Tcp(TcpIncoming),
    Memory(UnboundedReceiverStream<Result<DuplexStream, std::io::Error>>),
}

impl Listen {
    /// Binds, refusing a non-loopback TCP address without a token.
    pub async fn bind(self, token: Option<&Token>) -> Result<Bound> {
        match self {
            Listen::Tcp(address) => {
                check_bind(address, token)?;
                let listener = tokio::net::TcpListener::bind(address)
                    .await
                    .with_context(|| format!("binding {address}"))?;
                let local = listener.local_addr()?;
                Ok(Bound {
                    address: local.to_string(),
                    // `Server::tcp_nodelay` only reaches sockets the server accepts itself: these
                    // need their own. With Nagle on, a reply written in two parts (a long poll's
                    // weights) waited ~40 ms for the peer's delayed ACK.
                    incoming: Incoming::Tcp(TcpIncoming::from(listener).with_nodelay(Some(true))),
                })
            }
            Listen::Memory(network, name) => {
                let incoming = network.listen(&name)?;
                Ok(Bound {
                    address: format!("{MEMORY_SCHEME}{name}"),
                    incoming: Incoming::Memory(incoming),
                })
            }
        }
    }
}

/// HTTP/2 flow-control window of every stream.
pub const WINDOW_BYTES: u32 = aup_proto::transport::WINDOW_BYTES;

/// A server builder with the settings every role uses.
pub fn server_builder() -> Server {
    // HTTP/2's default 64 KiB windows make a 190 KB chunk or 1.5 MB of weights wait for
    // window updates (tens of milliseconds each); windows that hold whole messages do not.
    Server::builder()
        .initial_stream_window_size(Some(WINDOW_BYTES))
        .initial_connection_window_size(Some(2 * WINDOW_BYTES))
        .http2_keepalive_interval(Some(std::time::Duration::from_secs(10)))
        .http2_keepalive_timeout(Some(std::time::Duration::from_secs(20)))
}

/// Wraps a service in the token check.
pub fn guarded<S>(service: S, token: &Option<Token>) -> InterceptedService<S, CheckToken> {
    InterceptedService::new(service, CheckToken(token.clone()))
}

/// Adds the standard health service (reporting `S` as serving) and server reflection for
/// `service_name` to a router. Reflection is behind the token check; health is open, since
/// stock probes (the kubelet's, `grpc_health_probe`) carry no token and it reveals only
/// whether the role serves.
pub async fn with_health_and_reflection<S: NamedService>(
    router: Router,
    service_name: &str,
    token: &Option<Token>,
) -> Result<Router> {
    let (reporter, health) = tonic_health::server::health_reporter();
    reporter.set_serving::<S>().await;
    let reflection_v1 = tonic_reflection::server::Builder::configure()
        .register_encoded_file_descriptor_set(aup_proto::FILE_DESCRIPTOR_SET)
        .register_encoded_file_descriptor_set(tonic_health::pb::FILE_DESCRIPTOR_SET)
        .with_service_name(service_name)
        .with_service_name("grpc.health.v1.Health")
        .with_service_name("grpc.reflection.v1.ServerReflection")
        .build_v1()?;
    let reflection_v1alpha = tonic_reflection::server::Builder::configure()
        .register_encoded_file_descriptor_set(aup_proto::FILE_DESCRIPTOR_SET)
        .register_encoded_file_descriptor_set(tonic_health::pb::FILE_DESCRIPTOR_SET)
        .with_service_name(service_name)
        .with_service_name("grpc.health.v1.Health")
        .with_service_name("grpc.reflection.v1alpha.ServerReflection")
        .build_v1alpha()?;
    // The statuses live in the service; the reporter can go.
    drop(reporter);
    Ok(router
        .add_service(guarded(health, &None))
        .add_service(guarded(reflection_v1, token))
        .add_service(guarded(reflection_v1alpha, token)))
}

/// Serves `router` on `bound` until `shutdown` resolves.
pub async fn serve(
    router: Router,
    bound: Bound,
    shutdown: impl Future<Output = ()> + Send + 'static,
) -> Result<()> {
    match bound.incoming {
        Incoming::Tcp(incoming) => router
            .serve_with_incoming_shutdown(incoming, shutdown)
            .await
            .context("serving over TCP")?,
        Incoming::Memory(incoming) => router
            .serve_with_incoming_shutdown(incoming, shutdown)
            .await
            .context("serving in memory")?,
    }
    Ok(())
}

/// Reads the token from `--token-file`, else `AUP_TOKEN`.
pub fn load_token(token_file: Option<&std::path::Path>) -> Result<Option<Token>> {
    if let Some(path) = token_file {
        let text = std::fs::read_to_string(path)
            .with_context(|| format!("reading the token file {}", path.display()))?;
        let token = Token::new(&text)
            .with_context(|| format!("the token file {} is empty", path.display()))?;
        return Ok(Some(token));
    }
    Ok(std::env::var("AUP_TOKEN").ok().and_then(|t| Token::new(&t)))
}

/// `RUN_DIR/token`: the random token of a loopback run, readable by its owner only.
pub const RUN_TOKEN_FILE: &str = "token";

/// Writes a loopback run's token where `aup status RUN_DIR` finds it (mode 0600).
pub fn write_run_token(run_dir: &std::path::Path, token: &Token) -> Result<()> {
    use std::io::Write;
    use std::os::unix::fs::OpenOptionsExt;
    let path = run_dir.join(RUN_TOKEN_FILE);
    let tmp = run_dir.join(format!(".{RUN_TOKEN_FILE}.tmp"));
    let _ = std::fs::remove_file(&tmp);
    let mut file = std::fs::OpenOptions::new()
        .write(true)
        .create_new(true)
        .mode(0o600)
        .open(&tmp)
        .with_context(|| format!("writing {}", tmp.display()))?;
    writeln!(file, "{}", token.secret()).with_context(|| format!("writing {}", tmp.display()))?;
    file.sync_all()?;
    std::fs::rename(&tmp, &path).with_context(|| format!("writing {}", path.display()))?;
    Ok(())
}

/// The token of the run in `run_dir`, when it wrote one.
pub fn read_run_token(run_dir: &std::path::Path) -> Result<Option<Token>> {
    let path = run_dir.join(RUN_TOKEN_FILE);
    match std::fs::read_to_string(&path) {
        Ok(text) => Ok(Token::new(&text)),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(None),
        Err(e) => Err(e).with_context(|| format!("reading {}", path.display())),
    }
}
