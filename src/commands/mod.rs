//! One module per subcommand group.

pub mod bench;
pub mod env;
pub mod levelgen;
pub mod play;
