//! The burn networks that actors and the learner share, the device they run on, and their
//! weights as bytes.
//!
//! # Layout
//! - [`cbvae`]: the continuous-Bernoulli VAE of AUP's auxiliary reward.
//! - [`device`]: names (`flex`, `libtorch`, ...) to burn devices, with errors for devices not
//!   compiled in.
//! - [`dqn`]: the DQN baseline's dueling network with noisy layers.
//! - [`policy`]: SafeLife's policy and value network.
//! - [`weights`]: a network to and from burnpack bytes (what travels and what is checkpointed).

pub mod cbvae;
pub mod device;
pub mod dqn;
pub mod policy;
pub mod weights;

pub use burn::tensor::Device;
pub use cbvae::CbVae;
pub use device::{DeviceChoice, NetsError};
pub use dqn::{Centring, DqnNet, DqnNoise};
pub use policy::{PolicyNet, PolicyOutput, NUM_ACTIONS};
