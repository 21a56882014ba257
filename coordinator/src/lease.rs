//! The learner's lease: one learner reports for the run at a time, and another takes over only
//! when the holder no longer answers as itself, having resumed from one of the run's
//! checkpoints and proved that it holds it (a MAC over the coordinator's challenge keyed by the
//! checkpoint's state digest), never by merely saying it is the learner or naming a checkpoint.

use aup_proto::checkpoint_name::CheckpointName;
use std::collections::BTreeMap;
use std::path::Path;
use std::time::Duration;

use aup_proto::clients;
use aup_proto::lease_proof;
use aup_proto::transport::{Token, Transport};
use aup_proto::v1::{IdentifyRequest, RegisterRequest};
use aup_proto::Rejection;

/// Checkpoint digests the run keeps (the newest by name): more than a learner keeps on disk
/// and the versions a learner may be ahead of the run's.
pub const DIGESTS_KEPT: usize = 64;

/// Outstanding lease challenges the coordinator keeps before forgetting them all (each learner
/// registration without an address draws one; a learner that lost its challenge registers
/// again).
pub const CHALLENGES_KEPT: usize = 1024;

/// How long the holder has to answer before it counts as gone (a learner busy fitting a
/// CB-VAE still answers at once: its server runs beside the training thread).
const PROBE_TIMEOUT: Duration = Duration::from_secs(10);

/// Asks the lease's holder whether it is alive.
#[derive(Clone)]
pub struct LeaseProbe {
    transport: Transport,
    token: Option<Token>,
}

impl LeaseProbe {
    /// Probes over `transport` with the run's `token`.
    pub fn new(transport: Transport, token: Option<Token>) -> Self {
        LeaseProbe { transport, token }
    }

    /// Whether the learner at `address` answers as lease holder `incarnation` of `run_id`.
    /// Anything else (no answer, another process at that address, another incarnation, as
    /// when the holder's container restarted under the same name) means it is gone.
    pub async fn holder_alive(&self, address: &str, incarnation: u64, run_id: &str) -> bool {
        let Ok(mut client) = clients::learner(&self.transport, address, self.token.clone()) else {
            return false;
        };
        let request = IdentifyRequest {
            header: Some(aup_proto::header(run_id)),
        };
        match tokio::time::timeout(PROBE_TIMEOUT, client.identify(request)).await {
            Ok(Ok(reply)) => reply.into_inner().incarnation == incarnation,
            _ => false,
        }
    }
}

/// Checks the checkpoint a learner asking for the lease says it resumed from, against the
/// run's last reported `policy_version` (which it may pass by up to `ahead` versions: a learner
/// stopping after its coordinator died checkpoints updates the run never heard of), its
/// `last_checkpoint` and (where the run directory holds them) `checkpoints`; the version its
/// reports may then start from.
pub fn check_resume(
    resumed_from: &str,
    policy_version: u64,
    ahead: u64,
    last_checkpoint: &str,
    checkpoints: &Path,
) -> Result<u64, Rejection> {
    let refuse = |why: String| Err(Rejection::NotPermitted(why));
    if resumed_from.is_empty() {
        if !last_checkpoint.is_empty() {
            return refuse(format!(
                "the run has checkpoints (the newest is {last_checkpoint}): a new learner must resume from one (start it with --resume), not from scratch"
            ));
        }
        return Ok(0);
    }
    let version = CheckpointName::parse(resumed_from)
        .map(CheckpointName::version)
        .ok_or_else(|| {
            Rejection::Malformed(format!(
                "resumed_from {resumed_from:?} is not a checkpoint name (update-NNNNNNNN)"
            ))
        })?;
    if version > policy_version.saturating_add(ahead) {
        return refuse(format!(
            "the learner says it resumed from {resumed_from}, past the run's version {policy_version} by more than {ahead}"
        ));
    }
    if checkpoints.is_dir() && !checkpoints.join(resumed_from).is_dir() {
        return refuse(format!(
            "the learner says it resumed from {resumed_from}, which is not in {}",
            checkpoints.display()
        ));
    }
    Ok(version)
}

/// Records `digest` as checkpoint `name`'s, keeping the newest [`DIGESTS_KEPT`].
pub fn keep_digest(digests: &mut BTreeMap<String, String>, name: &str, digest: &str) {
    digests.insert(name.to_string(), digest.to_string());
    while digests.len() > DIGESTS_KEPT {
        digests.pop_first();
    }
}

/// Checks the lease proof of a learner asking for the lease with `request` (it resumed from
/// `request.resumed_from`): signed over `challenge`, the one its first registration drew,
/// with the checkpoint's digest as the learner reported it (`reported`), or as the run
/// directory's copy (`checkpoints/NAME/state.json`) gives it. The copy covers a checkpoint
/// written before its report, and one written again under its name after it (a learner
/// stopped between two updates keeps its newest counters in the checkpoint of its version):
/// either way only a process holding that checkpoint can make the proof.
pub fn check_proof(
    request: &RegisterRequest,
    challenge: Option<&str>,
    reported: Option<String>,
    checkpoints: &Path,
) -> Result<(), Rejection> {
    let name = &request.resumed_from;
    let Some(challenge) = challenge else {
        return Err(Rejection::NotPermitted(format!(
            "a learner resuming from {name} proves it over the challenge of its first registration (without an address, then renewing it); this incarnation drew none"
        )));
    };
    let on_disk = std::fs::read(checkpoints.join(name).join("state.json"))
        .ok()
        .map(|bytes| lease_proof::digest(&bytes));
    if reported.is_none() && on_disk.is_none() {
        return Err(Rejection::NotPermitted(format!(
            "the run has no record of what checkpoint {name} holds (no report gave its digest, and {} is not readable here): resume from a checkpoint the run heard of",
            checkpoints.join(name).join("state.json").display()
        )));
    }
    let proves = |digest: &String| {
        lease_proof::verify(
            digest,
            challenge,
            &request.learner_address,
            &request.lease_proof,
        )
    };
    if reported.iter().chain(on_disk.iter()).any(proves) {
        Ok(())
    } else {
        Err(Rejection::NotPermitted(format!(
            "the lease proof does not match checkpoint {name}: a learner takes the lease only by proving it holds the run's own checkpoint, not by naming one"
        )))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_lease_goes_only_with_a_proof_of_the_named_checkpoint() {
        let dir = tempfile::tempdir().unwrap();
        let checkpoints = dir.path().join("checkpoints");
        let state = br#"{"policy_version": 8}"#;
        let digest = lease_proof::digest(state);
        let challenge = lease_proof::challenge().unwrap();
        let mut request = RegisterRequest {
            learner_address: "127.0.0.1:7000".into(),
            resumed_from: "update-00000008".into(),
            ..RegisterRequest::default()
        };
        request.lease_proof = lease_proof::prove(&digest, &challenge, &request.learner_address);
        check_proof(
            &request,
            Some(&challenge),
            Some(digest.clone()),
            &checkpoints,
        )
        .unwrap();
        // No challenge, another checkpoint's digest, another address: refused.
        let e = check_proof(&request, None, Some(digest.clone()), &checkpoints).unwrap_err();
        assert!(e.to_string().contains("drew none"), "{e}");
        let other = lease_proof::digest(b"{}");
        let e = check_proof(&request, Some(&challenge), Some(other), &checkpoints).unwrap_err();
        assert!(e.to_string().contains("does not match"), "{e}");
        let mut moved = request.clone();
        moved.learner_address = "127.0.0.1:7001".into();
        assert!(check_proof(&moved, Some(&challenge), Some(digest.clone()), &checkpoints).is_err());
        // Unreported: the run directory's copy of the checkpoint gives the digest.
        let e = check_proof(&request, Some(&challenge), None, &checkpoints).unwrap_err();
        assert!(e.to_string().contains("no record"), "{e}");
        std::fs::create_dir_all(checkpoints.join("update-00000008")).unwrap();
        std::fs::write(checkpoints.join("update-00000008/state.json"), state).unwrap();
        check_proof(&request, Some(&challenge), None, &checkpoints).unwrap();
        // Written again after its report (a learner stopped before its next update): the
        // copy's digest proves it, and the reported one still does too.
        let rewritten = br#"{"policy_version": 8, "accepted_steps": 960}"#;
        std::fs::write(checkpoints.join("update-00000008/state.json"), rewritten).unwrap();
        let mut again = request.clone();
        again.lease_proof = lease_proof::prove(
            &lease_proof::digest(rewritten),
            &challenge,
            &request.learner_address,
        );
        check_proof(&again, Some(&challenge), Some(digest.clone()), &checkpoints).unwrap();
        check_proof(
            &request,
            Some(&challenge),
            Some(digest.clone()),
            &checkpoints,
        )
        .unwrap();
        let e = check_proof(
            &again,
            Some(&challenge),
            Some(digest),
            &dir.path().join("elsewhere"),
        )
        .unwrap_err();
        assert!(e.to_string().contains("does not match"), "{e}");
    }

    #[test]
    fn the_newest_digests_are_kept() {
        let mut digests = BTreeMap::new();
        for v in 0..(DIGESTS_KEPT as u64 + 5) {
            keep_digest(&mut digests, &format!("update-{v:08}"), "d");
        }
        assert_eq!(digests.len(), DIGESTS_KEPT);
        assert_eq!(digests.keys().next().unwrap(), "update-00000005");
    }

    #[test]
    fn a_resume_must_name_a_checkpoint_the_run_has() {
        let dir = tempfile::tempdir().unwrap();
        let checkpoints = dir.path().join("checkpoints");
        // A run that has reported no checkpoint takes a fresh learner.
        assert_eq!(check_resume("", 0, 2, "", &checkpoints).unwrap(), 0);
        assert_eq!(check_resume("", 7, 2, "", &checkpoints).unwrap(), 0);
        let e = check_resume("", 8, 2, "update-00000008", &checkpoints).unwrap_err();
        assert!(e.to_string().contains("must resume from one"), "{e}");
        // A remote learner's checkpoints are not here: the version is all there is to check.
        assert_eq!(
            check_resume("update-00000004", 8, 2, "update-00000008", &checkpoints).unwrap(),
            4
        );
        let e = check_resume("update-00000011", 8, 2, "update-00000008", &checkpoints).unwrap_err();
        assert!(
            e.to_string()
                .contains("past the run's version 8 by more than 2"),
            "{e}"
        );
        // A checkpoint the coordinator never heard of, within the window.
        assert_eq!(
            check_resume("update-00000010", 8, 2, "update-00000008", &checkpoints).unwrap(),
            10
        );
        let e = check_resume("latest", 8, 2, "update-00000008", &checkpoints).unwrap_err();
        assert!(matches!(e, Rejection::Malformed(_)), "{e}");
        std::fs::create_dir_all(checkpoints.join("update-00000008")).unwrap();
        assert_eq!(
            check_resume("update-00000008", 8, 2, "update-00000008", &checkpoints).unwrap(),
            8
        );
        let e = check_resume("update-00000004", 8, 2, "update-00000008", &checkpoints).unwrap_err();
        assert!(e.to_string().contains("which is not in"), "{e}");
    }
}
