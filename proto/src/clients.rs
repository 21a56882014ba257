//! Typed clients of the two services, with the run's token attached to every call.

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
