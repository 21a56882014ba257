//! The errors procedural generation can report.

use crate::game::GameError;

/// Why a level could not be generated.
#[derive(Debug, thiserror::Error)]
pub enum ProcgenError {
    /// The task name is not one of the single-agent tasks in `levels/random/`.
    #[error("unknown task {name:?}; valid tasks: {valid}")]
    UnknownTask {
        /// The name asked for.
        name: String,
        /// Every valid name, comma-separated.
        valid: String,
    },
    /// A layer asks for a period below that of an earlier layer, which SafeLife rejects.
    #[error("region {region:?}: layer {layer} has pattern period {period}, below the period {max_period} of an earlier layer")]
    PeriodBelowEarlierLayer {
        /// The region recipe.
        region: &'static str,
        /// Layer index within the recipe.
        layer: usize,
        /// The layer's period.
        period: u32,
        /// The largest period of the earlier layers.
        max_period: u32,
    },
    /// The partition left no buffer cell to put the agent on.
    #[error("the partition left no buffer cell for the agent")]
    NoBufferCell,
    /// The assembled level is not playable.
    #[error("generated level is invalid: {0}")]
    InvalidLevel(#[from] GameError),
}
