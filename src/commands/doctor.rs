//! `aup doctor`: which devices this binary carries, whether each starts on this machine (and
//! why not, with the fix), what `--device auto` picks, and the CPU's vector units.

use std::process::ExitCode;

use anyhow::Result;
use aup_nets::DeviceChoice;
use clap::Args;
use serde_json::json;

/// Options of `aup doctor`.
#[derive(Args, Debug)]
pub struct DoctorArgs {
    /// Print one JSON object.
    #[arg(long)]
    json: bool,
}

fn cpu_features() -> Vec<&'static str> {
    let mut found = Vec::new();
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx2") {
            found.push("avx2");
        }
        if std::arch::is_x86_feature_detected!("fma") {
            found.push("fma");
        }
        if std::arch::is_x86_feature_detected!("avx512f") {
            found.push("avx512f");
        }
    }
    found
}

/// Runs `aup doctor`.
pub fn run(args: &DoctorArgs) -> Result<ExitCode> {
    let reports = DeviceChoice::report();
    let (auto, why) = DeviceChoice::auto();
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    if args.json {
        let devices: Vec<serde_json::Value> = reports
            .iter()
            .map(|r| {
                json!({
                    "device": r.choice.to_string(),
                    "available": r.status.is_ok(),
                    "why_not": r.status.as_ref().err(),
                })
            })
            .collect();
        println!(
            "{}",
            json!({
                "version": env!("CARGO_PKG_VERSION"),
                "devices": devices,
                "auto": auto.to_string(),
                "auto_why": why,
                "cores": cores,
                "cpu_features": cpu_features(),
            })
        );
    } else {
        println!("aup {}", env!("CARGO_PKG_VERSION"));
        for r in &reports {
            match &r.status {
                Ok(()) => println!("  {:<9} available", r.choice.to_string()),
                Err(why) => println!("  {:<9} not available: {why}", r.choice.to_string()),
            }
        }
        println!("--device auto picks {auto} ({why})");
        println!("{cores} cores; vector units: {}", cpu_features().join(", "));
    }
    Ok(ExitCode::SUCCESS)
}
