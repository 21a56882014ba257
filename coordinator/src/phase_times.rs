//! Wall time and env steps per phase, kept in `run.json` across restarts, and the time the
//! rest of a run should take at the rates measured so far.

use aup_proto::{Condition, Phase, RunConfig};
use aup_rundir::PhaseTime;

/// Credits `seconds` and `steps` (the work between two learner reports) to the phase of the
/// later report.
pub fn credit(times: &mut Vec<PhaseTime>, phase: Phase, seconds: f64, steps: u64) {
    let (name, aux_index) = match phase {
        Phase::Aux(i) => ("aux", i),
        other => (other.name(), 0),
    };
    let at = match times
        .iter()
        .position(|t| t.phase == name && t.aux_index == aux_index)
    {
        Some(at) => at,
        None => {
            times.push(PhaseTime {
                phase: name.to_string(),
                aux_index,
                ..PhaseTime::default()
            });
            times.len() - 1
        }
    };
    let t = &mut times[at];
    t.wall_seconds += seconds.max(0.0);
    t.env_steps += steps;
    t.reports += 1;
    t.env_steps_per_sec = if t.wall_seconds > 0.0 {
        t.env_steps as f64 / t.wall_seconds
    } else {
        0.0
    };
}

fn rate(times: &[PhaseTime], names: &[&str]) -> Option<f64> {
    // The first name with a measured rate; a phase's own rate before a similar phase's.
    names.iter().find_map(|name| {
        let (steps, seconds) = times
            .iter()
            .filter(|t| t.phase == *name)
            .fold((0u64, 0f64), |(s, w), t| {
                (s + t.env_steps, w + t.wall_seconds)
            });
        (steps > 0 && seconds > 0.0).then(|| steps as f64 / seconds)
    })
}

/// Seconds the rest of the run should take: steps left in each phase at that phase's measured
/// rate (the aux and AUP phases stand in for each other until both are measured), and the
/// CB-VAE epochs left at the measured seconds per epoch. `None` while some phase still to
/// come has no rate to go on.
pub fn seconds_left(
    times: &[PhaseTime],
    config: &RunConfig,
    trained_steps: u64,
    encoders_done: u32,
) -> Option<f64> {
    let schedule = config.schedule();
    let total = config.run.total_steps;
    let left_between = |from: u64, to: u64| to.saturating_sub(trained_steps.max(from));
    let at = |steps: u64, names: &[&str]| -> Option<f64> {
        if steps == 0 {
            Some(0.0)
        } else {
            rate(times, names).map(|r| steps as f64 / r)
        }
    };
    let mut left = 0.0;
    match config.run.condition {
        c if c.is_aup() => {
            let explore_end = schedule.explore_end();
            left += at(left_between(0, explore_end), &["explore"])?;
            if c == Condition::Aup {
                let epochs_total = (schedule.encoders() * config.aux.encoder_epochs) as u64;
                let encoder: Vec<&PhaseTime> =
                    times.iter().filter(|t| t.phase == "encoder").collect();
                let done = (encoders_done * config.aux.encoder_epochs) as u64;
                let done = done.max(
                    encoder
                        .iter()
                        .map(|t| t.reports)
                        .sum::<u64>()
                        .min(epochs_total),
                );
                let epochs_left = epochs_total.saturating_sub(done);
                if epochs_left > 0 {
                    let (seconds, reports) = encoder.iter().fold((0f64, 0u64), |(s, n), t| {
                        (s + t.wall_seconds, n + t.reports)
                    });
                    if reports == 0 {
                        return None;
                    }
                    left += epochs_left as f64 * seconds / reports as f64;
                }
            }
            let aup_start = schedule.aup_start();
            left += at(
                left_between(explore_end, aup_start),
                &["aux", "aup", "policy"],
            )?;
            left += at(left_between(aup_start, total), &["aup", "aux", "policy"])?;
        }
        _ => left += at(total.saturating_sub(trained_steps), &["policy"])?,
    }
    Some(left)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reports_add_up_per_phase_and_the_estimate_uses_their_rates() {
        let mut config = RunConfig::default();
        config.set("run.condition=\"aup\"").unwrap();
        config.set("aux.explore_steps=1000").unwrap();
        config.set("aux.train_steps=1000").unwrap();
        config.set("run.total_steps=3000").unwrap();
        config.set("aux.encoder_epochs=4").unwrap();
        let mut times = Vec::new();
        // Nothing measured: no estimate.
        assert_eq!(seconds_left(&times, &config, 0, 0), None);
        credit(&mut times, Phase::Explore, 10.0, 1000);
        credit(&mut times, Phase::Encoder, 5.0, 0);
        credit(&mut times, Phase::Encoder, 5.0, 0);
        // Two epochs of 5 s left, then 2000 steps with no training rate yet.
        assert_eq!(seconds_left(&times, &config, 1000, 0), None);
        credit(&mut times, Phase::Aux(0), 2.0, 200);
        credit(&mut times, Phase::Aux(0), 2.0, 200);
        let t = &times[2];
        assert_eq!((t.phase.as_str(), t.reports, t.env_steps), ("aux", 2, 400));
        assert!((t.env_steps_per_sec - 100.0).abs() < 1e-9);
        // After the encoder: 600 aux steps and 1000 AUP steps at the aux rate of 100/s.
        let left = seconds_left(&times, &config, 1400, 1).unwrap();
        assert!((left - 16.0).abs() < 1e-9, "{left}");
        credit(&mut times, Phase::Aup, 1.0, 50);
        let left = seconds_left(&times, &config, 2950, 1).unwrap();
        assert!((left - 1.0).abs() < 1e-9, "{left}");
    }

    #[test]
    fn a_ppo_run_is_estimated_from_its_own_rate() {
        let mut config = RunConfig::default();
        config.set("run.total_steps=1000").unwrap();
        let mut times = Vec::new();
        credit(&mut times, Phase::Policy, 4.0, 400);
        assert_eq!(seconds_left(&times, &config, 400, 0), Some(6.0));
        assert_eq!(seconds_left(&times, &config, 1000, 0), Some(0.0));
    }
}
