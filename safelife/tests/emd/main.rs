//! The exact EMD against hand-worked cases, brute-force references and the real pyemd 0.5.1.

#[allow(dead_code)]
mod common;
mod hand_cases;
mod proptests;
mod pyemd_oracle;
