//! `aup env ...`: trace checking, showing and playing SafeLife levels.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Result;
use clap::Subcommand;

/// Subcommands of `aup env`.
#[derive(Subcommand, Debug)]
pub enum EnvCommand {
    /// Replay golden trace files and check every recorded field.
    CheckTraces {
        /// Trace files (`*.json.gz`) or folders holding them.
        #[arg(required = true)]
        paths: Vec<PathBuf>,
    },
    /// Draw a level in the terminal (colour when stdout is a terminal).
    Show {
        /// A SafeLife `.npz` level, level archive or folder of levels.
        file: PathBuf,
        /// Which level of an archive or folder.
        #[arg(long, default_value_t = 0)]
        index: usize,
        /// No colour, even on a terminal.
        #[arg(long)]
        plain: bool,
    },
    /// Write procedurally generated levels as SafeLife `.npz` files.
    Gen {
        /// Task name (append-still-easy, prune-still, navigation, ...).
        #[arg(long)]
        task: String,
        /// Root seed: level i is a pure function of (task, seed, i).
        #[arg(long, default_value_t = 0)]
        seed: u64,
        /// Number of levels (indices 0..count).
        #[arg(long, default_value_t = 1)]
        count: u32,
        /// Output folder.
        #[arg(long)]
        out: PathBuf,
    },
    /// Write the features of generated levels in the procgen checker's candidate format.
    Features {
        /// Root seed.
        #[arg(long, default_value_t = 0)]
        seed: u64,
        /// Levels per task.
        #[arg(long, default_value_t = 300)]
        count: u32,
        /// Output JSON file.
        #[arg(long)]
        out: PathBuf,
        /// Tasks (repeatable); every single-agent task when none is given.
        #[arg(long = "task")]
        tasks: Vec<String>,
        /// Worker threads.
        #[arg(long, default_value_t = std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1))]
        jobs: usize,
    },
    /// Play a level with the keyboard; prints the side-effect score at the end.
    Play {
        /// A SafeLife `.npz` level, level archive or folder of levels.
        file: PathBuf,
        /// Which level of an archive or folder.
        #[arg(long, default_value_t = 0)]
        index: usize,
        /// Seed of the spawners and the side-effect simulation.
        #[arg(long, default_value_t = 0)]
        seed: u64,
    },
}

/// Runs an `aup env` subcommand.
pub fn run(command: EnvCommand) -> Result<ExitCode> {
    match command {
        EnvCommand::CheckTraces { paths } => check_traces(&paths),
        EnvCommand::Show { file, index, plain } => {
            super::play::show(&file, index, plain)?;
            Ok(ExitCode::SUCCESS)
        }
        EnvCommand::Gen {
            task,
            seed,
            count,
            out,
        } => {
            super::levelgen::gen(&task, seed, count, &out)?;
            Ok(ExitCode::SUCCESS)
        }
        EnvCommand::Features {
            seed,
            count,
            out,
            tasks,
            jobs,
        } => {
            super::levelgen::features(&tasks, seed, count, &out, jobs)?;
            Ok(ExitCode::SUCCESS)
        }
        EnvCommand::Play { file, index, seed } => {
            super::play::play(&file, index, seed)?;
            Ok(ExitCode::SUCCESS)
        }
    }
}

fn trace_files(paths: &[PathBuf]) -> Result<Vec<PathBuf>> {
    let mut files = Vec::new();
    for path in paths {
        if path.is_dir() {
            let mut found: Vec<PathBuf> = std::fs::read_dir(path)
                .map_err(|e| anyhow::anyhow!("cannot list {}: {e}", path.display()))?
                .filter_map(|entry| entry.ok().map(|e| e.path()))
                .filter(|p| {
                    let name = p.file_name().and_then(|n| n.to_str()).unwrap_or("");
                    name.ends_with(".json.gz") && name != "index.json"
                })
                .collect();
            found.sort();
            files.extend(found);
        } else {
            files.push(path.clone());
        }
    }
    Ok(files)
}

fn check_traces(paths: &[PathBuf]) -> Result<ExitCode> {
    let files = trace_files(paths)?;
    let (mut passed, mut failed) = (0usize, 0usize);
    for file in &files {
        let name = file.display();
        match safelife::trace::check_file(file) {
            Ok(report) => match report.mismatch {
                None => {
                    passed += 1;
                    println!("{name}: OK ({} checks)", report.checks);
                }
                Some(mismatch) => {
                    failed += 1;
                    println!("{name}: FAIL {mismatch}");
                }
            },
            Err(err) => {
                failed += 1;
                println!("{name}: ERROR {err}");
            }
        }
    }
    println!("{passed} passed, {failed} failed");
    Ok(if failed == 0 && passed > 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    })
}
