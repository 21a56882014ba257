//! This learner's registration as the coordinator granted it: the lease's incarnation and the
//! credential its reports carry, and the role key with which it checks actors' credentials;
//! and, per actor slot, the newest incarnation it has seen, so that a replaced actor's
//! chunks are refused as the coordinator refuses its episodes.

use std::collections::HashMap;
use std::sync::{Mutex, OnceLock};

use aup_proto::credential::RoleKey;
use aup_proto::v1::Role;
use aup_proto::Rejection;

struct Granted {
    incarnation: u64,
    credential: String,
    key: RoleKey,
}

/// Empty until the coordinator grants the lease, then fixed for the process's life.
#[derive(Default)]
pub struct Identity {
    granted: OnceLock<Granted>,
    /// Per slot, the newest incarnation whose credential checked out. The coordinator hands
    /// out incarnations in increasing order and never twice, so a newer one on a slot means
    /// the older registration was replaced.
    newest: Mutex<HashMap<u32, u64>>,
}

impl Identity {
    /// An identity not yet granted.
    pub fn new() -> Self {
        Identity::default()
    }

    /// Records the lease the coordinator granted; a later grant must be the same incarnation
    /// (a renewal), or it is an error naming both.
    pub fn grant(&self, incarnation: u64, credential: String, key: RoleKey) -> Result<(), String> {
        let granted = self.granted.get_or_init(|| Granted {
            incarnation,
            credential,
            key,
        });
        if granted.incarnation == incarnation {
            Ok(())
        } else {
            Err(format!(
                "the coordinator granted incarnation {incarnation} to a learner that holds {}",
                granted.incarnation
            ))
        }
    }

    /// The lease's incarnation; 0 before the grant.
    pub fn incarnation(&self) -> u64 {
        self.granted.get().map_or(0, |g| g.incarnation)
    }

    /// The credential reports carry; empty before the grant.
    pub fn credential(&self) -> String {
        self.granted
            .get()
            .map_or_else(String::new, |g| g.credential.clone())
    }

    /// Accepts a message of actor `slot`, `incarnation` only with that registration's
    /// credential; before the grant nothing is accepted (the actors retry).
    pub fn check_actor(
        &self,
        slot: u32,
        incarnation: u64,
        credential: &str,
    ) -> Result<(), tonic::Status> {
        let Some(granted) = self.granted.get() else {
            return Err(tonic::Status::unavailable(
                "this learner does not hold the run's lease yet",
            ));
        };
        if !granted
            .key
            .verify(Role::Actor, slot, incarnation, credential)
        {
            return Err(Rejection::NotPermitted(format!(
                "a message of slot {slot}, incarnation {incarnation} without that registration's credential"
            ))
            .into());
        }
        let mut newest = self.newest.lock().unwrap_or_else(|e| e.into_inner());
        let seen = newest.entry(slot).or_insert(incarnation);
        if incarnation < *seen {
            return Err(Rejection::NotNow(format!(
                "slot {slot} is now incarnation {seen}, not {incarnation}: a replaced actor's chunks are refused"
            ))
            .into());
        }
        *seen = incarnation;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn actors_are_checked_against_the_granted_key() {
        let identity = Identity::new();
        let key = RoleKey::random().unwrap();
        let good = key.issue(Role::Actor, 2, 9);
        assert_eq!(
            identity.check_actor(2, 9, &good).unwrap_err().code(),
            tonic::Code::Unavailable
        );
        identity
            .grant(4, key.issue(Role::Learner, 0, 4), key.clone())
            .unwrap();
        assert_eq!(identity.incarnation(), 4);
        identity.check_actor(2, 9, &good).unwrap();
        assert_eq!(
            identity.check_actor(2, 10, &good).unwrap_err().code(),
            tonic::Code::PermissionDenied
        );
        assert!(identity.grant(5, String::new(), key.clone()).is_err());
    }

    #[test]
    fn a_replaced_incarnation_is_refused_once_its_successor_was_seen() {
        let identity = Identity::new();
        let key = RoleKey::random().unwrap();
        identity
            .grant(1, key.issue(Role::Learner, 0, 1), key.clone())
            .unwrap();
        let (old, new) = (key.issue(Role::Actor, 0, 3), key.issue(Role::Actor, 0, 7));
        identity.check_actor(0, 3, &old).unwrap();
        identity.check_actor(0, 7, &new).unwrap();
        let refused = identity.check_actor(0, 3, &old).unwrap_err();
        assert_eq!(refused.code(), tonic::Code::FailedPrecondition);
        assert!(
            refused.message().contains("is now incarnation 7"),
            "{refused:?}"
        );
        identity.check_actor(0, 7, &new).unwrap();
        // Other slots are their own.
        identity
            .check_actor(1, 2, &key.issue(Role::Actor, 1, 2))
            .unwrap();
        // A forged credential does not advance the slot.
        assert!(identity.check_actor(0, 9, "forged").is_err());
        identity.check_actor(0, 7, &new).unwrap();
    }
}
