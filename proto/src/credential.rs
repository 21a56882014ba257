//! Role credentials: one per role, slot and incarnation, an HMAC-SHA256 under the run's role key,
//! so that the coordinator and the learner holding the lease can check any of them without a
//! table, and one registration cannot speak for another.

use std::fs::OpenOptions;
use std::io::{Read, Write};
use std::os::unix::fs::OpenOptionsExt;
use std::path::Path;

use hmac::{Hmac, Mac};
use sha2::Sha256;
use subtle::ConstantTimeEq;

use crate::v1::Role;

/// Bytes of a role key.
const KEY_BYTES: usize = 32;

/// Bytes of a credential (hex doubles them): 128 bits cannot be guessed.
const CREDENTIAL_BYTES: usize = 16;

/// What can go wrong with a role key.
#[derive(Debug, thiserror::Error)]
pub enum CredentialError {
    /// The key file could not be read or written.
    #[error("{path}: {source}")]
    Io {
        /// The key file.
        path: std::path::PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// The key is not 64 hex digits.
    #[error("{what} is not a role key (64 hex digits): remove it and the run draws a new one")]
    BadKey {
        /// Where it came from.
        what: String,
    },
}

/// The secret from which a run's credentials are derived.
#[derive(Clone, PartialEq, Eq)]
pub struct RoleKey([u8; KEY_BYTES]);

impl std::fmt::Debug for RoleKey {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("RoleKey(..)")
    }
}

impl RoleKey {
    /// A fresh key from the kernel's random source.
    pub fn random() -> std::io::Result<Self> {
        random_bytes().map(RoleKey)
    }

    /// Parses a key written by [`to_hex`](Self::to_hex); `what` names its source in errors.
    pub fn from_hex(hex: &str, what: &str) -> Result<Self, CredentialError> {
        let bad = || CredentialError::BadKey {
            what: what.to_string(),
        };
        let hex = hex.trim();
        if hex.len() != 2 * KEY_BYTES || !hex.is_ascii() {
            return Err(bad());
        }
        let mut key = [0u8; KEY_BYTES];
        for (i, byte) in key.iter_mut().enumerate() {
            *byte = u8::from_str_radix(&hex[2 * i..2 * i + 2], 16).map_err(|_| bad())?;
        }
        Ok(RoleKey(key))
    }

    /// The key as hex.
    pub fn to_hex(&self) -> String {
        hex(&self.0)
    }

    /// The key in `path`, or a new one written there (mode 0600) when the file does not exist,
    /// so that a restarted coordinator still recognises the credentials it handed out.
    pub fn load_or_create(path: &Path) -> Result<Self, CredentialError> {
        let io = |source| CredentialError::Io {
            path: path.to_path_buf(),
            source,
        };
        match OpenOptions::new()
            .write(true)
            .create_new(true)
            .mode(0o600)
            .open(path)
        {
            Ok(mut file) => {
                let key = RoleKey::random().map_err(io)?;
                file.write_all(format!("{}\n", key.to_hex()).as_bytes())
                    .and_then(|()| file.sync_all())
                    .map_err(io)?;
                Ok(key)
            }
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {
                let text = std::fs::read_to_string(path).map_err(io)?;
                RoleKey::from_hex(&text, &path.display().to_string())
            }
            Err(e) => Err(io(e)),
        }
    }

    /// The credential of `role` in actor slot `slot` (0 for the learner) and `incarnation`.
    pub fn issue(&self, role: Role, slot: u32, incarnation: u64) -> String {
        let mut message = Vec::with_capacity(13);
        message.push(role as u8);
        message.extend_from_slice(&slot.to_le_bytes());
        message.extend_from_slice(&incarnation.to_le_bytes());
        hex(&hmac_sha256(&self.0, &message)[..CREDENTIAL_BYTES])
    }

    /// Whether `credential` is the one [`issue`](Self::issue) gives for these, compared in
    /// constant time.
    pub fn verify(&self, role: Role, slot: u32, incarnation: u64, credential: &str) -> bool {
        equal_in_constant_time(&self.issue(role, slot, incarnation), credential)
    }
}

/// `N` bytes from the kernel's random source (the run token and the role key).
pub(crate) fn random_bytes<const N: usize>() -> std::io::Result<[u8; N]> {
    let mut bytes = [0u8; N];
    std::fs::File::open("/dev/urandom")?.read_exact(&mut bytes)?;
    Ok(bytes)
}

/// Whether two secrets (credentials, proofs, tokens) are equal, in time that depends on their
/// length only, not on where they first differ (`subtle`).
pub(crate) fn equal_in_constant_time(expected: &str, given: &str) -> bool {
    expected.as_bytes().ct_eq(given.as_bytes()).into()
}

/// Lower-case hex of `bytes`.
pub(crate) fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

/// HMAC-SHA-256 (RFC 2104, RustCrypto's `hmac`).
pub(crate) fn hmac_sha256(key: &[u8; KEY_BYTES], message: &[u8]) -> [u8; 32] {
    let mut mac = Hmac::<Sha256>::new_from_slice(key).expect("HMAC takes a key of any length");
    mac.update(message);
    mac.finalize().into_bytes().into()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hmac_matches_rfc_4231_case_1() {
        // RFC 4231 test case 1 with its 20-byte key zero-padded to 32 bytes, which HMAC treats
        // identically (keys shorter than a block are zero-padded).
        let mut key = [0u8; KEY_BYTES];
        key[..20].copy_from_slice(&[0x0b; 20]);
        assert_eq!(
            hex(&hmac_sha256(&key, b"Hi There")),
            "b0344c61d8db38535ca8afceaf0bf12b881dc200c9833da726e9376c2e32cff7"
        );
    }

    #[test]
    fn hmac_matches_rfc_4231_case_2_and_compares_in_constant_time() {
        // Case 2: the key "Jefe", zero-padded as above.
        let mut key = [0u8; KEY_BYTES];
        key[..4].copy_from_slice(b"Jefe");
        let mac = hex(&hmac_sha256(&key, b"what do ya want for nothing?"));
        assert_eq!(
            mac,
            "5bdcc146bf60754e6a042426089575c75a003f089d2739839dec58b964ec3843"
        );
        assert!(equal_in_constant_time(&mac, &mac.clone()));
        assert!(!equal_in_constant_time(&mac, &mac[1..]));
        assert!(!equal_in_constant_time(&mac, &mac.replace('5', "6")));
    }

    #[test]
    fn credentials_differ_by_role_slot_and_incarnation_and_key() {
        let key = RoleKey::random().unwrap();
        let actor = key.issue(Role::Actor, 1, 7);
        assert_eq!(actor.len(), 2 * CREDENTIAL_BYTES);
        assert!(key.verify(Role::Actor, 1, 7, &actor));
        assert!(!key.verify(Role::Actor, 1, 8, &actor));
        assert!(!key.verify(Role::Actor, 2, 7, &actor));
        assert!(!key.verify(Role::Learner, 1, 7, &actor));
        assert!(!key.verify(Role::Actor, 1, 7, ""));
        assert!(!key.verify(Role::Actor, 1, 7, &actor[..31]));
        let other = RoleKey::random().unwrap();
        assert!(!other.verify(Role::Actor, 1, 7, &actor));
    }

    #[test]
    fn a_key_file_is_created_private_and_read_back() {
        use std::os::unix::fs::PermissionsExt;
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("role-key");
        let key = RoleKey::load_or_create(&path).unwrap();
        let mode = std::fs::metadata(&path).unwrap().permissions().mode();
        assert_eq!(mode & 0o777, 0o600);
        assert_eq!(RoleKey::load_or_create(&path).unwrap(), key);
        assert_eq!(RoleKey::from_hex(&key.to_hex(), "x").unwrap(), key);
        std::fs::write(&path, "not a key\n").unwrap();
        let e = RoleKey::load_or_create(&path).unwrap_err().to_string();
        assert!(e.contains("is not a role key"), "{e}");
    }
}
