//! The proof a learner gives to take the run's lease: that it holds the checkpoint it says it
//! resumed from. The key is the SHA-256 of that checkpoint's `state.json` (it names the
//! checksum of every file and the generator's state), which the learner that wrote the
//! checkpoint reported and which no other role ever sees; the message is a random challenge of
//! the coordinator's and the address the learner will serve at.

use sha2::{Digest, Sha256};

use crate::credential::{equal_in_constant_time, hex, hmac_sha256, random_bytes};

/// A fresh random challenge (hex).
pub fn challenge() -> std::io::Result<String> {
    random_bytes::<16>().map(|b| hex(&b))
}

/// The SHA-256 (hex) of a checkpoint's `state.json` bytes: the key of its proofs.
pub fn digest(state_json: &[u8]) -> String {
    hex(&Sha256::digest(state_json))
}

/// The proof for `challenge` and `address` by a holder of the checkpoint whose state digest
/// is `digest`.
pub fn prove(digest: &str, challenge: &str, address: &str) -> String {
    let key: [u8; 32] = Sha256::digest(digest.as_bytes()).into();
    let mut message = Vec::with_capacity(challenge.len() + address.len() + 1);
    message.extend_from_slice(challenge.as_bytes());
    message.push(0);
    message.extend_from_slice(address.as_bytes());
    hex(&hmac_sha256(&key, &message))
}

/// Whether `proof` is [`prove`]'s for these, compared in constant time.
pub fn verify(digest: &str, challenge: &str, address: &str, proof: &str) -> bool {
    equal_in_constant_time(&prove(digest, challenge, address), proof)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_proof_binds_the_checkpoint_the_challenge_and_the_address() {
        let state = digest(b"{\"policy_version\": 100}");
        let other = digest(b"{\"policy_version\": 101}");
        let challenge = challenge().unwrap();
        assert_eq!(challenge.len(), 32);
        let proof = prove(&state, &challenge, "127.0.0.1:5000");
        assert!(verify(&state, &challenge, "127.0.0.1:5000", &proof));
        assert!(!verify(&other, &challenge, "127.0.0.1:5000", &proof));
        assert!(!verify(&state, &challenge, "127.0.0.1:5001", &proof));
        let fresh = super::challenge().unwrap();
        assert_ne!(fresh, challenge);
        assert!(!verify(&state, &fresh, "127.0.0.1:5000", &proof));
        assert!(!verify(&state, &challenge, "127.0.0.1:5000", ""));
        // The name of a checkpoint proves nothing: its digest is the key.
        assert!(!verify(
            "update-00000100",
            &challenge,
            "127.0.0.1:5000",
            &proof
        ));
    }
}
