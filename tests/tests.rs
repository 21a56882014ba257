//! aup's whole-flow tests: one test binary, so that it links once.

// The binary as a user runs it: traces, levels, benchmarks, bad input.
mod cli;
// Training runs across processes and in one: the run directory's consistency, determinism,
// resume.
mod train;
// Every condition through its phases; sweeps and reports.
mod conditions;
// `aup eval` on a trained AUP run (called from the conditions' AUP test, on its run).
mod eval;
// `aux.from_checkpoint`: an AUP phase on another run's aux phase (called from the same test).
mod inherit;
// Episode recordings: MCAP written, verified, read independently, damaged.
mod recording;
// Faults: killed actors and learners, interrupted runs.
mod faults;
// Run directory ownership, refused directories, damaged checkpoints and recordings.
mod ownership;
// The gRPC surface: malformed and hostile clients, health, reflection, tokens.
mod rpc;
// Watching a run: TensorBoard event files and the Prometheus endpoint, read by their own tools.
mod observe;
// Shared helpers.
mod util;
