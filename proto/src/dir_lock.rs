//! Exclusive ownership of a directory: an advisory `flock` on a lock file that names its
//! holder's pid, so a second process that would write the same run is refused by name.

use std::fs::{File, OpenOptions};
use std::io::{Read, Seek, SeekFrom, Write};
use std::os::fd::AsRawFd;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// Why a directory could not be locked.
#[derive(Debug, thiserror::Error)]
pub enum LockError {
    /// Another process holds the lock.
    #[error("{path} is held by process {pid}: another aup process owns this directory; stop it first (or wait for it to end)")]
    Held {
        /// The lock file.
        path: PathBuf,
        /// The holder's pid as it wrote it ("unknown" when unreadable).
        pid: String,
    },
    /// The lock file could not be opened or locked.
    #[error("{path}: {source}")]
    Io {
        /// The lock file.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
}

/// A held lock; dropping it (or the process ending, however it ends) releases it.
#[derive(Debug)]
pub struct DirLock {
    path: PathBuf,
    _file: File,
}

impl DirLock {
    /// Takes `path` (created if missing) at once, or says who holds it.
    pub fn acquire(path: &Path) -> Result<DirLock, LockError> {
        Self::acquire_within(path, Duration::ZERO)
    }

    /// Takes `path`, waiting up to `wait` for a holder that is shutting down.
    pub fn acquire_within(path: &Path, wait: Duration) -> Result<DirLock, LockError> {
        let io = |source| LockError::Io {
            path: path.to_path_buf(),
            source,
        };
        // The file is opened close-on-exec (Rust's default), so child processes never
        // inherit the lock.
        let mut file = OpenOptions::new()
            .read(true)
            .write(true)
            .create(true)
            .truncate(false)
            .open(path)
            .map_err(io)?;
        let started = Instant::now();
        loop {
            // SAFETY: flock on a file descriptor this function owns.
            let rc = unsafe { libc::flock(file.as_raw_fd(), libc::LOCK_EX | libc::LOCK_NB) };
            if rc == 0 {
                break;
            }
            let error = std::io::Error::last_os_error();
            let code = error.raw_os_error();
            if code == Some(libc::ENOLCK) || code == Some(libc::EOPNOTSUPP) {
                // Some network filesystems cannot lock: ownership is then the operator's.
                tracing::warn!(path = %path.display(), error = %error, "this filesystem cannot lock files; the directory is not protected against a second owner");
                break;
            }
            if code != Some(libc::EWOULDBLOCK) {
                return Err(io(error));
            }
            if started.elapsed() >= wait {
                let mut pid = String::new();
                let _ = file.read_to_string(&mut pid);
                let pid = pid.trim();
                return Err(LockError::Held {
                    path: path.to_path_buf(),
                    pid: if pid.is_empty() { "unknown" } else { pid }.to_string(),
                });
            }
            std::thread::sleep(Duration::from_millis(100));
        }
        file.set_len(0).map_err(io)?;
        file.seek(SeekFrom::Start(0)).map_err(io)?;
        writeln!(file, "{}", std::process::id()).map_err(io)?;
        file.sync_all().map_err(io)?;
        Ok(DirLock {
            path: path.to_path_buf(),
            _file: file,
        })
    }

    /// Whether some process holds `path` now, probed without taking it for longer than the
    /// probe (a missing lock file is held by nobody).
    pub fn is_held(path: &Path) -> Result<bool, LockError> {
        let file = match File::open(path) {
            Ok(file) => file,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(false),
            Err(source) => {
                return Err(LockError::Io {
                    path: path.to_path_buf(),
                    source,
                })
            }
        };
        // SAFETY: flock on a file descriptor this function owns; closing it releases a
        // shared lock taken here.
        let rc = unsafe { libc::flock(file.as_raw_fd(), libc::LOCK_SH | libc::LOCK_NB) };
        if rc == 0 {
            return Ok(false);
        }
        let error = std::io::Error::last_os_error();
        match error.raw_os_error() {
            Some(libc::EWOULDBLOCK) => Ok(true),
            // A filesystem that cannot lock cannot tell: take the run for live.
            Some(libc::ENOLCK) | Some(libc::EOPNOTSUPP) => Ok(true),
            _ => Err(LockError::Io {
                path: path.to_path_buf(),
                source: error,
            }),
        }
    }

    /// The lock file.
    pub fn path(&self) -> &Path {
        &self.path
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_second_holder_is_refused_with_the_first_ones_pid_until_it_lets_go() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("lock");
        let first = DirLock::acquire(&path).unwrap();
        let e = DirLock::acquire_within(&path, Duration::from_millis(150))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains(&std::process::id().to_string()) && e.contains("stop it first"),
            "{e}"
        );
        drop(first);
        let again = DirLock::acquire(&path).unwrap();
        assert_eq!(again.path(), path);
    }

    #[test]
    fn a_probe_tells_a_held_lock_and_leaves_a_free_one_free() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("lock");
        assert!(!DirLock::is_held(&path).unwrap(), "no lock file");
        let held = DirLock::acquire(&path).unwrap();
        assert!(DirLock::is_held(&path).unwrap());
        drop(held);
        assert!(!DirLock::is_held(&path).unwrap());
        // The probe took nothing with it.
        DirLock::acquire(&path).unwrap();
    }
}
