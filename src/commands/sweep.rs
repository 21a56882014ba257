//! `aup sweep CONFIG`: its flags, the listing of what happens to each run and the summary;
//! the sweep itself is the `aup-sweep` crate.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Context, Result};
use aup_sweep::{Queue, RunState};
use clap::Args;

/// Options of `aup sweep`.
#[derive(Args, Debug, Clone)]
pub struct SweepArgs {
    /// The sweep file (TOML: `out`, `parallel`, `[base]`, `[grid]`, `[conditions.NAME]`).
    pub config: PathBuf,
    /// Runs at once (overrides the file's `parallel`).
    #[arg(long)]
    pub parallel: Option<usize>,
    /// Print the runs and what would happen to each, and start nothing.
    #[arg(long)]
    pub dry_run: bool,
}

/// Runs `aup sweep`.
pub fn run(args: SweepArgs) -> Result<ExitCode> {
    let file = aup_sweep::read(&args.config)?;
    let runs = aup_sweep::plan(&file)?;
    let states = aup_sweep::survey(&file, &runs);
    for (run, state) in runs.iter().zip(&states) {
        println!(
            "{:<12} {}",
            format!("{state:?}").to_lowercase(),
            file.out.join(&run.name).display()
        );
    }
    if args.dry_run {
        return Ok(ExitCode::SUCCESS);
    }
    let queue = Queue {
        sweep_file: &args.config,
        file: &file,
        parallel: args.parallel.unwrap_or(file.parallel),
        exe: std::env::current_exe().context("finding the aup binary")?,
    };
    let states = queue.carry_out(&runs, states)?;
    let count = |s: RunState| states.iter().filter(|&&x| x == s).count();
    println!(
        "sweep {}: {} finished, {} failed, {} busy elsewhere (of {})",
        file.out.display(),
        count(RunState::Finished),
        count(RunState::Failed),
        count(RunState::Busy),
        runs.len()
    );
    if count(RunState::Failed) > 0 || count(RunState::Busy) > 0 {
        println!(
            "run `aup sweep {}` again to resume what is not finished",
            args.config.display()
        );
        return Ok(ExitCode::FAILURE);
    }
    Ok(ExitCode::SUCCESS)
}
