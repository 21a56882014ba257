//! The `aup` binary: clap subcommands that call the library crates.

use std::process::ExitCode;

use clap::{Parser, Subcommand};

mod commands;
mod roles;
mod terminal;

/// Attainable Utility Preservation on SafeLife.
#[derive(Parser, Debug)]
#[command(name = "aup", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// The SafeLife environment: check traces, show and play levels.
    #[command(subcommand)]
    Env(commands::env::EnvCommand),
    /// Benchmarks that print numbers.
    #[command(subcommand)]
    Bench(commands::bench::BenchCommand),
    /// Train: coordinator, learner and actors on this machine (processes, or --embedded).
    Train(commands::train::TrainArgs),
    /// The coordinator role alone (owns the run directory).
    Coordinator(commands::role::CoordinatorArgs),
    /// The learner role alone.
    Learner(commands::role::LearnerArgs),
    /// One actor.
    Actor(commands::role::ActorArgs),
    /// A running run's state (address or run directory).
    Status(commands::role::StatusArgs),
    /// Asks a role's gRPC health service; exit 0 when serving (for container health checks).
    Healthcheck(commands::role::HealthcheckArgs),
    /// A grid of runs as a queue (resumable): conditions x tasks x curricula x seeds.
    Sweep(commands::sweep::SweepArgs),
    /// Tables (Markdown, CSV) and learning-curve plots (PNG) of finished runs.
    Report(commands::report::ReportArgs),
    /// Recorded episodes (MCAP): list, play, PNG/GIF, and verify by re-simulation.
    Replay(commands::replay::ReplayArgs),
    /// Plays a run's checkpoint for N episodes on chosen levels: episodes.csv, and with
    /// --penalty-from an AUP run's penalty and latents per step.
    Eval(commands::eval::EvalArgs),
    /// Which devices this binary has, whether each starts here, and what `--device auto` picks.
    Doctor(commands::doctor::DoctorArgs),
}

fn main() -> ExitCode {
    // Like other Unix tools, end quietly when the reader of our output goes away (`| head`).
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    tracing_subscriber::fmt()
        .with_env_filter(
            tracing_subscriber::EnvFilter::try_from_default_env()
                .unwrap_or_else(|_| tracing_subscriber::EnvFilter::new("info")),
        )
        .with_writer(terminal::log_writer)
        .with_ansi(std::io::IsTerminal::is_terminal(&std::io::stderr()))
        .init();
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Env(cmd) => commands::env::run(cmd),
        Command::Bench(cmd) => commands::bench::run(cmd),
        Command::Train(args) => commands::train::run(args),
        Command::Sweep(args) => commands::sweep::run(args),
        Command::Report(args) => commands::report::run(args),
        Command::Replay(args) => commands::replay::run(args),
        Command::Eval(args) => commands::eval::run(args),
        Command::Coordinator(args) => commands::role::coordinator(args),
        Command::Learner(args) => commands::role::learner(args),
        Command::Actor(args) => commands::role::actor(args),
        Command::Status(args) => commands::role::status(args),
        Command::Healthcheck(args) => commands::role::healthcheck(args),
        Command::Doctor(args) => commands::doctor::run(&args),
    };
    match result {
        Ok(code) => code,
        Err(err) => {
            eprintln!("error: {err:#}");
            ExitCode::from(2)
        }
    }
}
