//! The `aup` binary: clap subcommands that call the library crates.

use std::process::ExitCode;

use clap::{Parser, Subcommand};

mod commands;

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
}

fn main() -> ExitCode {
    tracing_subscriber::fmt()
        .with_env_filter(
            tracing_subscriber::EnvFilter::try_from_default_env()
                .unwrap_or_else(|_| tracing_subscriber::EnvFilter::new("info")),
        )
        .with_writer(std::io::stderr)
        .init();
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Env(cmd) => commands::env::run(cmd),
        Command::Bench(cmd) => commands::bench::run(cmd),
    };
    match result {
        Ok(code) => code,
        Err(err) => {
            eprintln!("error: {err:#}");
            ExitCode::from(2)
        }
    }
}
