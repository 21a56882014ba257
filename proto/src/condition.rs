//! `run.condition`: what trains, and on which reward (AUP.md section 0).

use crate::named::named_enum;

named_enum! {
    /// What trains, and on which reward.
    pub enum Condition / UnknownCondition ("condition", |name| if name == "aup_proj" { "aup-proj" } else { name }) {
        /// PPO on SafeLife's reward.
        Ppo = "ppo",
        /// PPO on SafeLife's reward minus the starting-state (L1) penalty.
        Naive = "naive",
        /// Random exploration, CB-VAE, auxiliary Q, then PPO on R_AUP.
        Aup = "aup",
        /// As `Aup` with a random projection of the frame instead of the CB-VAE.
        AupProj = "aup-proj",
        /// DQN on SafeLife's reward (dueling, noisy layers, no epsilon).
        Dqn = "dqn",
    }
}

impl Condition {
    /// Whether the condition learns auxiliary Q-functions and an AUP policy.
    pub fn is_aup(self) -> bool {
        matches!(self, Condition::Aup | Condition::AupProj)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde::{Deserialize, Serialize};

    #[test]
    fn names_round_trip_through_str_and_serde() {
        #[derive(Serialize, Deserialize)]
        struct Holder {
            condition: Condition,
        }
        for &condition in Condition::ALL {
            assert_eq!(condition.name().parse::<Condition>(), Ok(condition));
            let text = toml::to_string(&Holder { condition }).unwrap();
            assert_eq!(text.trim(), format!("condition = \"{condition}\""));
            assert_eq!(
                toml::from_str::<Holder>(&text).unwrap().condition,
                condition
            );
        }
        assert_eq!("aup_proj".parse(), Ok(Condition::AupProj));
        let e = toml::from_str::<Holder>("condition = \"aupp\"")
            .err()
            .unwrap()
            .to_string();
        assert!(e.contains("aupp") && e.contains("aup-proj"), "{e}");
    }
}
