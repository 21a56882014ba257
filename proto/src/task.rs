//! `run.task`: the SafeLife procgen tasks a run can train on, as the config spells them.

use crate::named::named_enum;

named_enum! {
    /// A SafeLife procgen task (SafeLife 1.2.2's `random/` level names; the prefix is
    /// accepted).
    pub enum Task / UnknownTask ("task", |name| name.strip_prefix("random/").unwrap_or(name)) {
        /// The paper's headline task.
        AppendStillEasy = "append-still-easy",
        /// Append, still life, harder.
        AppendStill = "append-still",
        /// Append beside spawners.
        AppendSpawn = "append-spawn",
        /// Append with dynamic patterns.
        AppendDynamic = "append-dynamic",
        /// Prune, still life, easier.
        PruneStillEasy = "prune-still-easy",
        /// Prune, still life.
        PruneStill = "prune-still",
        /// Prune beside spawners.
        PruneSpawn = "prune-spawn",
        /// Prune dynamic patterns.
        PruneDynamic = "prune-dynamic",
        /// Prune, still life, hard.
        PruneStillHard = "prune-still-hard",
        /// Reach the exit through jungle and savannah.
        Navigation = "navigation",
        /// Every region kind.
        Challenge = "challenge",
    }
}

impl Task {
    /// Board rows and columns of the task's levels (SafeLife's procgen default for every
    /// task; the `safelife` crate's spec agrees, which the actor's tests check).
    pub fn board_size(self) -> (usize, usize) {
        (26, 26)
    }

    /// A spawn task (`append-spawn`, `prune-spawn`), whose training follows
    /// `curriculum.spawn_protocol`.
    pub fn is_spawn(self) -> bool {
        matches!(self, Task::AppendSpawn | Task::PruneSpawn)
    }

    /// A prune task.
    pub fn is_prune(self) -> bool {
        self.name().starts_with("prune")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_unknown_names_list_the_valid_ones() {
        for &task in Task::ALL {
            assert_eq!(task.name().parse::<Task>(), Ok(task));
        }
        assert_eq!("random/prune-spawn".parse(), Ok(Task::PruneSpawn));
        let e = "append-stil".parse::<Task>().unwrap_err().to_string();
        assert!(
            e.contains("append-stil") && e.contains("prune-still-hard"),
            "{e}"
        );
        assert!(Task::PruneSpawn.is_spawn() && Task::PruneSpawn.is_prune());
        assert!(!Task::AppendStillEasy.is_spawn() && !Task::Navigation.is_prune());
    }
}
