//! Typed clients of the two services, with the run's token attached to every call, and the
//! retry rule every role follows.

use tonic::service::interceptor::InterceptedService;
use tonic::transport::Channel;

use crate::transport::{AttachToken, Token, Transport, TransportError, MAX_MESSAGE_BYTES};
use crate::v1::coordinator_client::CoordinatorClient as RawCoordinatorClient;
use crate::v1::learner_client::LearnerClient as RawLearnerClient;

/// A coordinator client that sends the token.
pub type CoordinatorClient = RawCoordinatorClient<InterceptedService<Channel, AttachToken>>;
/// A learner client that sends the token.
pub type LearnerClient = RawLearnerClient<InterceptedService<Channel, AttachToken>>;

/// A lazily connecting coordinator client.
pub fn coordinator(
    transport: &Transport,
    address: &str,
    token: Option<Token>,
) -> Result<CoordinatorClient, TransportError> {
    let channel = transport.channel(address)?;
    Ok(
        RawCoordinatorClient::with_interceptor(channel, AttachToken(token))
            .max_decoding_message_size(MAX_MESSAGE_BYTES)
            .max_encoding_message_size(MAX_MESSAGE_BYTES),
    )
}

/// A lazily connecting learner client.
pub fn learner(
    transport: &Transport,
    address: &str,
    token: Option<Token>,
) -> Result<LearnerClient, TransportError> {
    let channel = transport.channel(address)?;
    Ok(
        RawLearnerClient::with_interceptor(channel, AttachToken(token))
            .max_decoding_message_size(MAX_MESSAGE_BYTES)
            .max_encoding_message_size(MAX_MESSAGE_BYTES),
    )
}

/// The one retry rule of every role: a delay that starts at `first` and doubles up to `max`.
#[derive(Clone, Debug)]
pub struct Backoff {
    next: std::time::Duration,
    max: std::time::Duration,
}

impl Default for Backoff {
    /// 50 ms doubling to 2 s: registering, reconnecting, resubmitting.
    fn default() -> Self {
        Backoff::new(
            std::time::Duration::from_millis(50),
            std::time::Duration::from_secs(2),
        )
    }
}

impl Backoff {
    /// A backoff whose first delay is `first`, doubling up to `max`.
    pub fn new(first: std::time::Duration, max: std::time::Duration) -> Self {
        Backoff { next: first, max }
    }

    /// The next delay (and doubles the one after).
    pub fn delay(&mut self) -> std::time::Duration {
        let delay = self.next.min(self.max);
        self.next = (self.next * 2).min(self.max);
        delay
    }

    /// Sleeps the thread for the next delay.
    pub fn wait(&mut self) {
        std::thread::sleep(self.delay());
    }

    /// Sleeps the task for the next delay.
    pub async fn wait_async(&mut self) {
        tokio::time::sleep(self.delay()).await;
    }
}

/// Whether a failed call may succeed if retried (the peer is away, restarting or busy), as
/// opposed to a refusal that retrying cannot change.
pub fn retryable(code: tonic::Code) -> bool {
    !matches!(
        code,
        tonic::Code::InvalidArgument
            | tonic::Code::FailedPrecondition
            | tonic::Code::Unauthenticated
            | tonic::Code::PermissionDenied
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::time::Duration;

    #[test]
    fn backoff_doubles_to_its_cap() {
        let mut b = Backoff::default();
        let delays: Vec<u64> = (0..8).map(|_| b.delay().as_millis() as u64).collect();
        assert_eq!(delays, [50, 100, 200, 400, 800, 1600, 2000, 2000]);
        let mut b = Backoff::new(Duration::from_millis(100), Duration::from_millis(1600));
        let delays: Vec<u64> = (0..5).map(|_| b.delay().as_millis() as u64).collect();
        assert_eq!(delays, [100, 200, 400, 800, 1600]);
        assert!(!retryable(tonic::Code::Unauthenticated) && retryable(tonic::Code::Unavailable));
    }
}
