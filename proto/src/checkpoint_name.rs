//! A checkpoint's directory name, `update-NNNNNNNN`: the policy version it holds, zero-padded
//! to 8 digits. Built and parsed here only, by the learner that writes checkpoints and the
//! coordinator that checks the names it is told.

use std::fmt;

/// The checkpoint of a policy version.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct CheckpointName(pub u64);

impl CheckpointName {
    /// What every checkpoint's name starts with.
    pub const PREFIX: &'static str = "update-";

    /// The checkpoint `name` names, if it is one in its one spelling (`update-` and the version
    /// zero-padded to 8 digits; more digits only past 99,999,999).
    pub fn parse(name: &str) -> Option<Self> {
        let digits = name.strip_prefix(Self::PREFIX)?;
        if !digits.bytes().all(|b| b.is_ascii_digit()) {
            return None;
        }
        let parsed = CheckpointName(digits.parse().ok()?);
        (parsed.to_string() == name).then_some(parsed)
    }

    /// The policy version the checkpoint holds.
    pub fn version(self) -> u64 {
        self.0
    }
}

impl fmt::Display for CheckpointName {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}{:08}", Self::PREFIX, self.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_in_their_one_spelling() {
        assert_eq!(CheckpointName(42).to_string(), "update-00000042");
        for v in [0, 42, 99_999_999, 100_000_000, u64::MAX] {
            let name = CheckpointName(v).to_string();
            assert_eq!(
                CheckpointName::parse(&name),
                Some(CheckpointName(v)),
                "{name}"
            );
        }
        for bad in [
            "update-42",
            "update-000000042",
            "update-0000004x",
            "update-+0000042",
            "update-",
            "latest",
            "Update-00000042",
            "update-99999999999999999999999",
        ] {
            assert_eq!(CheckpointName::parse(bad), None, "{bad}");
        }
    }
}
