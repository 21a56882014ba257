//! The run's phase plan: which phase a global step counter falls in, and AUP's lambda ramp. A
//! pure function of the config, so the coordinator (which decides) and the learner and actors
//! (which follow) can never disagree about what a step count means.

use crate::config::RunConfig;
use crate::v1::RunPhase;
use crate::Condition;

/// A phase of a run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Phase {
    /// Uniformly random actions; the frames train the CB-VAE (condition `aup`).
    Explore,
    /// The learner fits the CB-VAEs; actors wait.
    Encoder,
    /// PPO trains auxiliary agent `i` on its auxiliary reward.
    Aux(u32),
    /// PPO on R_AUP with the auxiliary networks frozen.
    Aup,
    /// PPO on the task reward (conditions `ppo` and `naive`).
    Policy,
}

impl Phase {
    /// The phase on the wire, with its auxiliary index.
    pub fn to_wire(self) -> (RunPhase, u32) {
        match self {
            Phase::Explore => (RunPhase::Explore, 0),
            Phase::Encoder => (RunPhase::Encoder, 0),
            Phase::Aux(i) => (RunPhase::Aux, i),
            Phase::Aup => (RunPhase::Aup, 0),
            Phase::Policy => (RunPhase::Policy, 0),
        }
    }

    /// The phase from the wire; `None` for the phases before and after training.
    pub fn from_wire(phase: RunPhase, aux_index: u32) -> Option<Self> {
        Some(match phase {
            RunPhase::Explore => Phase::Explore,
            RunPhase::Encoder => Phase::Encoder,
            RunPhase::Aux => Phase::Aux(aux_index),
            RunPhase::Aup => Phase::Aup,
            RunPhase::Policy => Phase::Policy,
            RunPhase::Unspecified | RunPhase::Starting | RunPhase::Finished => return None,
        })
    }

    /// The training phase of a message's `phase` and `aux_index` fields; `None` for an unknown
    /// number and for the phases before and after training.
    pub fn decode(phase: i32, aux_index: u32) -> Option<Self> {
        RunPhase::try_from(phase)
            .ok()
            .and_then(|p| Phase::from_wire(p, aux_index))
    }

    /// A short name for logs and CSV columns (`explore`, `encoder`, `aux`, `aup`, `policy`).
    pub fn name(self) -> &'static str {
        match self {
            Phase::Explore => "explore",
            Phase::Encoder => "encoder",
            Phase::Aux(_) => "aux",
            Phase::Aup => "aup",
            Phase::Policy => "policy",
        }
    }

    /// The phase `name` (as [`Phase::name`] spells it) with `aux_index` for `aux`; `None`
    /// for no phase's name.
    pub fn from_name(name: &str, aux_index: u32) -> Option<Self> {
        Some(match name {
            "explore" => Phase::Explore,
            "encoder" => Phase::Encoder,
            "aux" => Phase::Aux(aux_index),
            "aup" => Phase::Aup,
            "policy" => Phase::Policy,
            _ => return None,
        })
    }

    /// The auxiliary agent's index (`aux` phases; 0 for the others).
    pub fn aux_index(self) -> u32 {
        match self {
            Phase::Aux(i) => i,
            _ => 0,
        }
    }

    /// Whether PPO trains in this phase.
    pub fn trains_policy(self) -> bool {
        matches!(self, Phase::Aux(_) | Phase::Aup | Phase::Policy)
    }
}

/// The phase boundaries and the lambda ramp of one run.
#[derive(Clone, Debug, PartialEq)]
pub struct Schedule {
    condition: Condition,
    explore_steps: u64,
    aux_steps: u64,
    aux_count: u32,
    total_steps: u64,
    lambda_initial: f64,
    lambda_final: f64,
    lambda_ramp_steps: Option<u64>,
    /// The aux phase comes from another run (`aux.from_checkpoint`): the run starts at the
    /// AUP phase.
    inherits_aux: bool,
}

impl Schedule {
    /// The plan of `config`.
    pub fn new(config: &RunConfig) -> Self {
        Schedule {
            condition: config.run.condition,
            explore_steps: config.aux.explore_steps,
            aux_steps: config.aux.train_steps,
            aux_count: config.aux.count,
            total_steps: config.run.total_steps,
            lambda_initial: config.aup.lambda_initial,
            lambda_final: config.aup.lambda_final,
            lambda_ramp_steps: config.aup.lambda_ramp_steps,
            inherits_aux: config.aux.from_checkpoint.is_some() && config.run.condition.is_aup(),
        }
    }

    /// Where a fresh run's counters start: global steps and CB-VAEs fitted. (0, 0), or the
    /// AUP phase's start when the aux phase is taken from another run.
    pub fn start(&self) -> (u64, u32) {
        if self.inherits_aux {
            (self.aup_start(), self.encoders())
        } else {
            (0, 0)
        }
    }

    /// The phase a fresh run starts in.
    pub fn first_phase(&self) -> Phase {
        let (steps, encoders) = self.start();
        self.phase_at(steps, encoders)
    }

    /// Global steps when exploration ends (0 without one).
    pub fn explore_end(&self) -> u64 {
        match self.condition {
            Condition::Aup => self.explore_steps,
            _ => 0,
        }
    }

    /// Global steps when the AUP phase starts (0 for conditions without one).
    pub fn aup_start(&self) -> u64 {
        match self.condition {
            c if c.is_aup() => self.explore_end() + self.aux_count as u64 * self.aux_steps,
            _ => 0,
        }
    }

    /// CB-VAEs the run fits (one per auxiliary reward, `aup` only).
    pub fn encoders(&self) -> u32 {
        match self.condition {
            Condition::Aup => self.aux_count,
            _ => 0,
        }
    }

    /// The phase at `global_steps`, with `encoders_done` CB-VAEs fitted so far.
    pub fn phase_at(&self, global_steps: u64, encoders_done: u32) -> Phase {
        match self.condition {
            c if c.is_aup() => {
                if global_steps < self.explore_end() {
                    Phase::Explore
                } else if encoders_done < self.encoders() {
                    Phase::Encoder
                } else if global_steps < self.aup_start() {
                    let index = (global_steps - self.explore_end()) / self.aux_steps.max(1);
                    Phase::Aux(index as u32)
                } else {
                    Phase::Aup
                }
            }
            _ => Phase::Policy,
        }
    }

    /// lambda(t) = lambda_0 + (lambda* - lambda_0) min(t / T, 1), t counted from the AUP
    /// phase's start (the release's `LinearSchedule`); 0 outside the AUP phase.
    pub fn lambda_at(&self, global_steps: u64) -> f64 {
        if !self.condition.is_aup() || global_steps < self.aup_start() {
            return 0.0;
        }
        let t = (global_steps - self.aup_start()) as f64;
        let ramp = self
            .lambda_ramp_steps
            .unwrap_or(self.total_steps.saturating_sub(self.aup_start()))
            .max(1) as f64;
        self.lambda_initial + (self.lambda_final - self.lambda_initial) * (t / ramp).min(1.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn aup(total: u64) -> RunConfig {
        let mut config = RunConfig::default();
        config.run.condition = Condition::Aup;
        config.run.total_steps = total;
        config
    }

    #[test]
    fn an_inherited_aux_phase_starts_the_run_at_the_aup_phase() {
        let mut config = aup(3_100_000);
        assert_eq!(config.schedule().start(), (0, 0));
        assert_eq!(config.schedule().first_phase(), Phase::Explore);
        config.aux.from_checkpoint = Some("elsewhere/checkpoint".into());
        let s = config.schedule();
        assert_eq!(s.start(), (1_100_000, 1));
        assert_eq!(s.first_phase(), Phase::Aup);
        // The ramp still spans the AUP phase, from lambda_0 at its start.
        assert_eq!(s.lambda_at(1_100_000), 1e-3);
        assert!((s.lambda_at(3_100_000) - 0.1).abs() < 1e-12);
        let mut proj = config.clone();
        proj.run.condition = Condition::AupProj;
        assert_eq!(proj.schedule().start(), (1_000_000, 0));
        assert_eq!(proj.schedule().first_phase(), Phase::Aup);
        let mut ppo = config;
        ppo.run.condition = Condition::Ppo;
        assert_eq!(ppo.schedule().start(), (0, 0));
    }

    #[test]
    fn aup_walks_through_every_phase_in_order() {
        let s = aup(5_000_000).schedule();
        assert_eq!(s.phase_at(0, 0), Phase::Explore);
        assert_eq!(s.phase_at(99_999, 0), Phase::Explore);
        // Exploration is over, but the aux phase waits for the encoder.
        assert_eq!(s.phase_at(100_000, 0), Phase::Encoder);
        assert_eq!(s.phase_at(100_000, 1), Phase::Aux(0));
        assert_eq!(s.phase_at(1_099_999, 1), Phase::Aux(0));
        assert_eq!(s.phase_at(1_100_000, 1), Phase::Aup);
        assert_eq!(s.aup_start(), 1_100_000);
        let mut two = aup(5_000_000);
        two.aux.count = 2;
        let s = two.schedule();
        assert_eq!(s.phase_at(100_000, 1), Phase::Encoder);
        assert_eq!(s.phase_at(1_100_000, 2), Phase::Aux(1));
        assert_eq!(s.phase_at(2_100_000, 2), Phase::Aup);
    }

    #[test]
    fn aup_proj_has_no_exploration_and_ppo_one_phase() {
        let mut config = aup(5_000_000);
        config.run.condition = Condition::AupProj;
        let s = config.schedule();
        assert_eq!(s.phase_at(0, 0), Phase::Aux(0));
        assert_eq!(s.phase_at(1_000_000, 0), Phase::Aup);
        let ppo = RunConfig::default().schedule();
        assert_eq!(ppo.phase_at(0, 0), Phase::Policy);
        assert_eq!(ppo.lambda_at(4_000_000), 0.0);
    }

    #[test]
    fn lambda_ramps_linearly_over_the_aup_phase() {
        let s = aup(5_100_000).schedule();
        assert_eq!(s.lambda_at(0), 0.0);
        assert!((s.lambda_at(1_100_000) - 1e-3).abs() < 1e-12);
        // Half-way through the 4M-step AUP phase.
        assert!((s.lambda_at(3_100_000) - (1e-3 + 0.099 * 0.5)).abs() < 1e-12);
        assert!((s.lambda_at(5_100_000) - 0.1).abs() < 1e-12);
        let mut short = aup(5_100_000);
        short.aup.lambda_ramp_steps = Some(1_000_000);
        let s = short.schedule();
        assert!((s.lambda_at(2_100_000) - 0.1).abs() < 1e-12);
        assert!(
            (s.lambda_at(4_000_000) - 0.1).abs() < 1e-12,
            "flat after the ramp"
        );
    }

    #[test]
    fn phases_cross_the_wire_unchanged() {
        for phase in [
            Phase::Explore,
            Phase::Encoder,
            Phase::Aux(3),
            Phase::Aup,
            Phase::Policy,
        ] {
            let (wire, index) = phase.to_wire();
            assert_eq!(Phase::from_wire(wire, index), Some(phase));
            assert_eq!(Phase::decode(wire as i32, index), Some(phase));
            assert_eq!(
                Phase::from_name(phase.name(), phase.aux_index()),
                Some(phase)
            );
        }
    }
}
