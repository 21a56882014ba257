//! How roles reach each other: TCP for processes, an in-memory network for `--embedded` runs.
//! Both carry the same tonic services, so an embedded run exercises the code a cluster runs.

use std::collections::HashMap;
use std::net::SocketAddr;
use std::sync::{Arc, Mutex};
use std::time::Duration;

use hyper_util::rt::TokioIo;
use tokio::io::DuplexStream;
use tokio::sync::mpsc;
use tokio_stream::wrappers::UnboundedReceiverStream;
use tonic::metadata::MetadataValue;
use tonic::service::Interceptor;
use tonic::transport::{Channel, Endpoint};
use tonic::{Request, Status};

/// The scheme of in-memory addresses: `mem://learner`.
pub const MEMORY_SCHEME: &str = "mem://";

/// Largest message a role accepts: a rollout chunk of 64 envs x 256 steps of packed 25x25x15
/// observations is about 19 MiB, weights about 1.5 MiB.
pub const MAX_MESSAGE_BYTES: usize = 32 << 20;

/// HTTP/2 flow-control window per stream (both directions): a whole chunk or set of weights.
pub const WINDOW_BYTES: u32 = 8 << 20;

/// Errors of setting up a transport.
#[derive(Debug, thiserror::Error)]
pub enum TransportError {
    /// An address does not parse.
    #[error("address {address:?}: {why}")]
    Address {
        /// The address.
        address: String,
        /// What is wrong.
        why: String,
    },
    /// A non-loopback listener without a token.
    #[error(
        "refusing to listen on {0} without a token: set AUP_TOKEN or --token-file, or bind 127.0.0.1"
    )]
    TokenRequired(SocketAddr),
    /// A name is already served on the in-memory network.
    #[error("in-memory address {0} is already served")]
    InUse(String),
    /// No server at an in-memory address.
    #[error("in-memory address {0} has no server")]
    NoServer(String),
    /// Binding failed.
    #[error("bind {address}: {source}")]
    Bind {
        /// The address.
        address: String,
        /// The cause.
        source: std::io::Error,
    },
}

/// An in-process network: names map to the accept queues of in-memory servers.
#[derive(Clone, Default)]
pub struct MemoryNetwork {
    listeners: Arc<Mutex<HashMap<String, mpsc::UnboundedSender<DuplexStream>>>>,
}

impl MemoryNetwork {
    /// A network with no servers.
    pub fn new() -> Self {
        Self::default()
    }

    /// Serves `name`: the returned stream yields one duplex pipe per incoming connection.
    pub fn listen(
        &self,
        name: &str,
    ) -> Result<UnboundedReceiverStream<Result<DuplexStream, std::io::Error>>, TransportError> {
        let (tx, rx) = mpsc::unbounded_channel();
        let mut listeners = self.listeners.lock().expect("memory network lock");
        if listeners.get(name).is_some_and(|l| !l.is_closed()) {
            return Err(TransportError::InUse(name.to_string()));
        }
        listeners.insert(name.to_string(), tx);
        let (ok_tx, ok_rx) = mpsc::unbounded_channel();
        // Adapts the pipes to the `Result` items tonic's incoming stream wants.
        tokio::spawn(forward_ok(rx, ok_tx));
        Ok(UnboundedReceiverStream::new(ok_rx))
    }

    fn dial(&self, name: &str) -> Result<DuplexStream, std::io::Error> {
        let listeners = self.listeners.lock().expect("memory network lock");
        let listener = listeners.get(name).ok_or_else(|| {
            std::io::Error::new(
                std::io::ErrorKind::ConnectionRefused,
                format!("no server {name}"),
            )
        })?;
        // 1 MiB buffers: a rollout chunk crosses in a few writes.
        let (client, server) = tokio::io::duplex(1 << 20);
        listener.send(server).map_err(|_| {
            std::io::Error::new(
                std::io::ErrorKind::ConnectionRefused,
                format!("{name} stopped"),
            )
        })?;
        Ok(client)
    }
}

async fn forward_ok(
    mut rx: mpsc::UnboundedReceiver<DuplexStream>,
    tx: mpsc::UnboundedSender<Result<DuplexStream, std::io::Error>>,
) {
    while let Some(pipe) = rx.recv().await {
        if tx.send(Ok(pipe)).is_err() {
            break;
        }
    }
}

/// Which network a role's clients dial.
#[derive(Clone, Default)]
pub enum Transport {
    /// TCP (`host:port`).
    #[default]
    Tcp,
    /// The in-memory network of an embedded run (`mem://name`).
    Memory(MemoryNetwork),
}

impl Transport {
    /// A lazily connecting channel to `address`; it reconnects by itself after failures.
    pub fn channel(&self, address: &str) -> Result<Channel, TransportError> {
        match self {
            Transport::Tcp => {
                let uri = if address.contains("://") {
                    address.to_string()
                } else {
                    format!("http://{address}")
                };
                let endpoint = Endpoint::from_shared(uri).map_err(|e| TransportError::Address {
                    address: address.to_string(),
                    why: e.to_string(),
                })?;
                Ok(tune(endpoint).connect_lazy())
            }
            Transport::Memory(network) => {
                let name = address
                    .strip_prefix(MEMORY_SCHEME)
                    .ok_or_else(|| TransportError::Address {
                        address: address.to_string(),
                        why: format!("an embedded run's addresses start with {MEMORY_SCHEME}"),
                    })?
                    .to_string();
                let endpoint = Endpoint::from_shared(format!("http://{name}")).map_err(|e| {
                    TransportError::Address {
                        address: address.to_string(),
                        why: e.to_string(),
                    }
                })?;
                let network = network.clone();
                let connector = tower::service_fn(move |_| {
                    let pipe = network.dial(&name);
                    async move { pipe.map(TokioIo::new) }
                });
                Ok(tune(endpoint).connect_with_connector_lazy(connector))
            }
        }
    }
}

fn tune(endpoint: Endpoint) -> Endpoint {
    endpoint
        .initial_stream_window_size(Some(WINDOW_BYTES))
        .initial_connection_window_size(Some(2 * WINDOW_BYTES))
        .connect_timeout(Duration::from_secs(5))
        .tcp_nodelay(true)
        .http2_keep_alive_interval(Duration::from_secs(10))
        .keep_alive_timeout(Duration::from_secs(20))
        .keep_alive_while_idle(true)
}

/// Whether `address` may be served without a token (loopback only).
pub fn check_bind(address: SocketAddr, token: Option<&Token>) -> Result<(), TransportError> {
    if address.ip().is_loopback() || token.is_some() {
        Ok(())
    } else {
        Err(TransportError::TokenRequired(address))
    }
}

/// The run's shared secret, sent as `authorization: Bearer <token>` on every RPC.
#[derive(Clone)]
pub struct Token(Arc<str>);

impl Token {
    /// Wraps a secret; surrounding whitespace (a file's newline) is dropped.
    pub fn new(secret: &str) -> Option<Self> {
        let secret = secret.trim();
        (!secret.is_empty()).then(|| Token(Arc::from(secret)))
    }

    /// A fresh random secret (32 bytes from the kernel, hex).
    pub fn random() -> std::io::Result<Self> {
        let bytes: [u8; 32] = crate::credential::random_bytes()?;
        Ok(Token(Arc::from(crate::credential::hex(&bytes).as_str())))
    }

    /// The secret itself (to hand to a child process).
    pub fn secret(&self) -> &str {
        &self.0
    }

    fn header(&self) -> String {
        format!("Bearer {}", self.0)
    }
}

impl std::fmt::Debug for Token {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("Token(..)")
    }
}

/// Server side: rejects RPCs without the token (UNAUTHENTICATED); passes all when none is set.
#[derive(Clone, Debug, Default)]
pub struct CheckToken(pub Option<Token>);

impl Interceptor for CheckToken {
    fn call(&mut self, request: Request<()>) -> Result<Request<()>, Status> {
        let Some(token) = &self.0 else {
            return Ok(request);
        };
        let given = request
            .metadata()
            .get("authorization")
            .and_then(|v| v.to_str().ok());
        match given {
            Some(value) if crate::credential::equal_in_constant_time(&token.header(), value) => {
                Ok(request)
            }
            Some(_) => Err(Status::unauthenticated("wrong token")),
            None => Err(Status::unauthenticated(
                "this server requires a token: send `authorization: Bearer <token>`",
            )),
        }
    }
}

/// Client side: attaches the token, when there is one.
#[derive(Clone, Debug, Default)]
pub struct AttachToken(pub Option<Token>);

impl Interceptor for AttachToken {
    fn call(&mut self, mut request: Request<()>) -> Result<Request<()>, Status> {
        if let Some(token) = &self.0 {
            let value = MetadataValue::try_from(token.header()).map_err(|_| {
                Status::invalid_argument("the token has characters a header cannot hold")
            })?;
            request.metadata_mut().insert("authorization", value);
        }
        Ok(request)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn loopback_needs_no_token_and_other_addresses_do() {
        assert!(check_bind("127.0.0.1:0".parse().unwrap(), None).is_ok());
        assert!(check_bind("[::1]:0".parse().unwrap(), None).is_ok());
        let open: SocketAddr = "0.0.0.0:50051".parse().unwrap();
        assert!(check_bind(open, None).is_err());
        assert!(check_bind(open, Token::new("s3cret").as_ref()).is_ok());
        assert!(Token::new(" \n").is_none());
    }

    #[test]
    fn the_token_interceptor_checks_the_header() {
        let token = Token::new("abc").unwrap();
        let mut check = CheckToken(Some(token.clone()));
        let mut attach = AttachToken(Some(token));
        assert!(check.call(attach.call(Request::new(())).unwrap()).is_ok());
        let err = check.call(Request::new(())).unwrap_err();
        assert_eq!(err.code(), tonic::Code::Unauthenticated);
        let mut wrong = AttachToken(Token::new("abd"));
        let err = check
            .call(wrong.call(Request::new(())).unwrap())
            .unwrap_err();
        assert_eq!(err.code(), tonic::Code::Unauthenticated);
        assert!(CheckToken(None).call(Request::new(())).is_ok());
    }
}
