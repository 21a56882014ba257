//! `aup report RUN_DIR...`: its flags; the report itself is the `aup-report` crate.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Result;
use clap::Args;

/// Options of `aup report`.
#[derive(Args, Debug, Clone)]
pub struct ReportArgs {
    /// Run directories, or directories holding run directories (a sweep's `out`).
    #[arg(required = true)]
    pub runs: Vec<PathBuf>,
    /// Where `report.md`, `report.csv` and the PNGs go.
    #[arg(long, default_value = "report")]
    pub out: PathBuf,
    /// Episodes at the end of each run that the table averages (the paper: 100).
    #[arg(long, default_value_t = 100)]
    pub last: usize,
    /// Draw the paper's curve points (read off the release's figures, about ±5%) on the
    /// learning curves, as crosses in each condition's colour.
    #[arg(long)]
    pub paper: bool,
    /// Global steps at which to table each run too (comma-separated, e.g.
    /// 500000,1000000,2000000,3000000,5000000): the last `--last` episodes before each, beside
    /// the paper's value there; also written to `report-at.csv`.
    #[arg(long, value_delimiter = ',')]
    pub at: Vec<u64>,
}

/// Runs `aup report`.
pub fn run(args: ReportArgs) -> Result<ExitCode> {
    let options = aup_report::Options {
        runs: args.runs,
        out: args.out,
        last: args.last,
        paper: args.paper,
        at: args.at,
    };
    let md = aup_report::write(&options)?;
    print!("{md}");
    println!("wrote {}", options.out.display());
    Ok(ExitCode::SUCCESS)
}
