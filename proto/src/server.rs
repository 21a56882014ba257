//! What every role's server carries besides its own service: where it binds (TCP or an
//! embedded run's in-memory network), the HTTP/2 settings, the token check, health and
//! reflection, and serving until told to stop.

use std::future::Future;
use std::net::SocketAddr;

use tokio::io::DuplexStream;
use tokio_stream::wrappers::UnboundedReceiverStream;
use tonic::server::NamedService;
use tonic::service::interceptor::InterceptedService;
use tonic::transport::server::{Router, TcpIncoming};
use tonic::transport::Server;

use crate::transport::{
    check_bind, CheckToken, MemoryNetwork, Token, TransportError, MEMORY_SCHEME, WINDOW_BYTES,
};

/// Errors of setting up or running a role's server.
#[derive(Debug, thiserror::Error)]
pub enum ServerError {
    /// The address cannot be bound (taken, refused without a token, already served).
    #[error(transparent)]
    Transport(#[from] TransportError),
    /// Server reflection could not be built from the descriptor sets.
    #[error("building server reflection: {0}")]
    Reflection(#[from] tonic_reflection::server::Error),
    /// The server stopped with an error.
    #[error("serving {over}: {source}")]
    Serve {
        /// `TCP` or `in memory`.
        over: &'static str,
        /// The cause.
        source: tonic::transport::Error,
    },
}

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
    pub async fn bind(self, token: Option<&Token>) -> Result<Bound, ServerError> {
        match self {
            Listen::Tcp(address) => {
                check_bind(address, token)?;
                let bind_error = |source| TransportError::Bind {
                    address: address.to_string(),
                    source,
                };
                let listener = tokio::net::TcpListener::bind(address)
                    .await
                    .map_err(bind_error)?;
                let local = listener.local_addr().map_err(bind_error)?;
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

    /// The network a role serving here dials its peers over.
    pub fn transport(&self) -> crate::transport::Transport {
        match self {
            Listen::Tcp(_) => crate::transport::Transport::Tcp,
            Listen::Memory(network, _) => crate::transport::Transport::Memory(network.clone()),
        }
    }
}

/// A server builder with the settings every role uses.
pub fn builder() -> Server {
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
) -> Result<Router, ServerError> {
    let (reporter, health) = tonic_health::server::health_reporter();
    reporter.set_serving::<S>().await;
    let reflection_v1 = tonic_reflection::server::Builder::configure()
        .register_encoded_file_descriptor_set(crate::FILE_DESCRIPTOR_SET)
        .register_encoded_file_descriptor_set(tonic_health::pb::FILE_DESCRIPTOR_SET)
        .with_service_name(service_name)
        .with_service_name("grpc.health.v1.Health")
        .with_service_name("grpc.reflection.v1.ServerReflection")
        .build_v1()?;
    let reflection_v1alpha = tonic_reflection::server::Builder::configure()
        .register_encoded_file_descriptor_set(crate::FILE_DESCRIPTOR_SET)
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
) -> Result<(), ServerError> {
    match bound.incoming {
        Incoming::Tcp(incoming) => router
            .serve_with_incoming_shutdown(incoming, shutdown)
            .await
            .map_err(|source| ServerError::Serve {
                over: "TCP",
                source,
            }),
        Incoming::Memory(incoming) => router
            .serve_with_incoming_shutdown(incoming, shutdown)
            .await
            .map_err(|source| ServerError::Serve {
                over: "in memory",
                source,
            }),
    }
}
