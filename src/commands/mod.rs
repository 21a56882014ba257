//! One module per subcommand group.

pub mod bench;
pub mod bench_encoder;
pub mod bench_phases;
pub mod bench_rollout;
pub mod bench_train;
pub mod bench_update;
pub mod doctor;
pub mod env;
pub mod eval;
pub mod levelgen;
pub mod play;
pub mod replay;
pub mod report;
pub mod role;
pub mod run_config;
pub mod sweep;
pub mod train;
