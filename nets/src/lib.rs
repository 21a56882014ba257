//! The burn networks that actors and the learner share, the device they run on, and their
//! weights as bytes.
//!
//! # Layout
//! - [`device`]: names (`flex`, `libtorch`, ...) to burn devices, with errors for devices not
//!   compiled in.
//! - [`policy`]: SafeLife's policy and value network.
//! - [`weights`]: a network to and from burnpack bytes (what travels and what is checkpointed).

pub mod device;
pub mod policy;
pub mod weights;

pub use burn::tensor::Device;
pub use device::{DeviceChoice, NetsError};
pub use policy::{PolicyNet, PolicyOutput, NUM_ACTIONS};
