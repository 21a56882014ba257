//! `aup-entry`: the cluster image's entrypoint for the coordinator and the actors. It settles
//! what about a role's start depends on state the `aup` binary does not look at, then runs
//! `/aup`:
//!
//! - `aup-entry coordinator ARGS`: adds `--resume` when `$AUP_RUN_DIR/config.toml` exists, so a
//!   coordinator restarted by Docker (or by `deploy/cluster up` after `down`) continues its run
//!   instead of refusing the existing run directory; then `exec`s `/aup`.
//! - `aup-entry actor ARGS`: when `AUP_SLOT` is unset or `auto`, picks the actor slot: from
//!   `AUP_TASK_SLOT` (1-based, Docker Swarm's `{{.Task.Slot}}`), else by locking the first free
//!   `$AUP_SLOT_DIR/slot-N` of `0..$AUP_ACTORS` (flock); a replica that finds every slot taken
//!   waits as a spare and takes the slot of the next actor that dies. It then runs `/aup actor`
//!   as its child, holding the lock, passing SIGTERM and SIGINT on. An actor that exits 0 was
//!   told the run is over; the coordinator's status decides: a run still training (a learner
//!   that was stopped says `finished` to the chunks it gets while it shuts down) gets the actor
//!   started again in the same slot; otherwise the entry exits with the actor's status.
//! - anything else: `exec /aup ARGS` unchanged.
//!
//! Built by `deploy/build-image` with plain `rustc` (std only, no crates):
//! `rustc --edition 2021 -O deploy/entry.rs -o deploy/.build/aup-entry`.

use std::env;
use std::ffi::OsString;
use std::fs::{self, File, OpenOptions};
use std::os::unix::process::{CommandExt, ExitStatusExt};
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode, Stdio};
use std::sync::atomic::{AtomicBool, AtomicI32, Ordering};
use std::time::{Duration, Instant};

/// What it runs; `AUP_ENTRY_BIN` overrides it (to try the entry outside an image).
const AUP: &str = "/aup";
const SIGINT: i32 = 2;
const SIGTERM: i32 = 15;

/// How long an actor that exited 0 keeps asking an unreachable coordinator whether the run is
/// over before taking that for a yes (a finished coordinator exits once its actors are done).
const ASK_FOR: Duration = Duration::from_secs(10);

extern "C" {
    fn signal(signum: i32, handler: extern "C" fn(i32)) -> usize;
    fn kill(pid: i32, sig: i32) -> i32;
}

static CHILD: AtomicI32 = AtomicI32::new(0);
static STOPPING: AtomicBool = AtomicBool::new(false);

extern "C" fn pass_on(sig: i32) {
    STOPPING.store(true, Ordering::SeqCst);
    let pid = CHILD.load(Ordering::SeqCst);
    if pid > 0 {
        // SAFETY: kill(2) is async-signal-safe; the pid is our own child's.
        unsafe { kill(pid, sig) };
    }
}

fn say(message: &str) {
    eprintln!("aup-entry: {message}");
}

fn main() -> ExitCode {
    let mut args: Vec<OsString> = env::args_os().skip(1).collect();
    let aup: OsString = env::var_os("AUP_ENTRY_BIN").unwrap_or_else(|| AUP.into());
    match args.first().and_then(|a| a.to_str()) {
        Some("coordinator") => {
            if let Some(dir) = run_dir(&args) {
                if dir.join("config.toml").exists() && !args.iter().any(|a| a == "--resume") {
                    say(&format!("{} holds a run: resuming it", dir.display()));
                    args.insert(1, "--resume".into());
                }
            }
        }
        Some("actor") => return actor(&aup, &args),
        _ => {}
    }
    let error = Command::new(&aup).args(&args).exec();
    say(&format!("cannot run {}: {error}", aup.to_string_lossy()));
    ExitCode::from(127)
}

/// Runs `aup actor` in a slot until the run is over, the container is stopped, or the actor
/// fails (then Docker's restart policy decides).
fn actor(aup: &OsString, args: &[OsString]) -> ExitCode {
    // SAFETY: installs a handler that only stores to atomics and calls kill(2).
    unsafe {
        signal(SIGTERM, pass_on);
        signal(SIGINT, pass_on);
    }
    let (slot, _lock) = if slot_wanted(args) {
        match pick_slot() {
            Ok((slot, lock)) => (Some(slot), lock),
            Err(message) => {
                say(&message);
                return ExitCode::from(2);
            }
        }
    } else {
        (None, None)
    };
    if STOPPING.load(Ordering::SeqCst) {
        return ExitCode::SUCCESS;
    }
    let mut starts = 0u32;
    loop {
        let mut command = Command::new(aup);
        command.args(args);
        if let Some(slot) = slot {
            command.env("AUP_SLOT", slot.to_string());
            if starts == 0 {
                say(&format!("actor slot {slot}"));
            }
        }
        starts += 1;
        let mut child = match command.spawn() {
            Ok(child) => child,
            Err(e) => {
                say(&format!("cannot run {}: {e}", aup.to_string_lossy()));
                return ExitCode::from(127);
            }
        };
        CHILD.store(child.id() as i32, Ordering::SeqCst);
        if STOPPING.load(Ordering::SeqCst) {
            // A signal that came between spawn and the store above.
            // SAFETY: our own child.
            unsafe { kill(child.id() as i32, SIGTERM) };
        }
        let status = match child.wait() {
            Ok(status) => status,
            Err(e) => {
                say(&format!("waiting for the actor: {e}"));
                return ExitCode::from(1);
            }
        };
        CHILD.store(0, Ordering::SeqCst);
        let code = match (status.code(), status.signal()) {
            (Some(code), _) => code,
            (None, Some(sig)) => 128 + sig,
            _ => 1,
        };
        if STOPPING.load(Ordering::SeqCst) || code != 0 {
            return ExitCode::from(code.clamp(0, 255) as u8);
        }
        match run_over(aup) {
            Some(true) | None => return ExitCode::SUCCESS,
            Some(false) => {
                say("the actor was told the run is over, but the coordinator is still training: starting it again");
                std::thread::sleep(Duration::from_secs(1));
            }
        }
    }
}

/// Asks the coordinator whether the run is finished: `Some(false)` only when it answers that
/// it is not; `None` when it cannot be asked for [`ASK_FOR`].
fn run_over(aup: &OsString) -> Option<bool> {
    let coordinator = env::var("AUP_COORDINATOR").ok()?;
    let started = Instant::now();
    while started.elapsed() < ASK_FOR && !STOPPING.load(Ordering::SeqCst) {
        let output = Command::new(aup)
            .args(["status", &coordinator, "--json"])
            .stdin(Stdio::null())
            .stderr(Stdio::null())
            .output();
        if let Ok(output) = output {
            if output.status.success() {
                let text = String::from_utf8_lossy(&output.stdout);
                return Some(text.contains("\"phase\":\"finished\""));
            }
        }
        std::thread::sleep(Duration::from_secs(1));
    }
    None
}

/// The coordinator's run directory: `--run-dir DIR`, `--run-dir=DIR` or `AUP_RUN_DIR`.
fn run_dir(args: &[OsString]) -> Option<PathBuf> {
    let mut it = args.iter();
    while let Some(arg) = it.next() {
        let text = arg.to_string_lossy();
        if text == "--run-dir" {
            return it.next().map(PathBuf::from);
        }
        if let Some(dir) = text.strip_prefix("--run-dir=") {
            return Some(PathBuf::from(dir));
        }
    }
    env::var_os("AUP_RUN_DIR").map(PathBuf::from)
}

/// Whether the actor's slot is left to us (no `--slot`, `AUP_SLOT` unset or `auto`).
fn slot_wanted(args: &[OsString]) -> bool {
    let flag = args
        .iter()
        .any(|a| a == "--slot" || a.to_string_lossy().starts_with("--slot="));
    !flag && env::var("AUP_SLOT").map_or(true, |s| s.is_empty() || s == "auto")
}

/// The slot, and the lock that holds it when it came from the slot directory.
fn pick_slot() -> Result<(u32, Option<File>), String> {
    if let Ok(task) = env::var("AUP_TASK_SLOT") {
        let n: u32 = task
            .parse()
            .map_err(|_| format!("AUP_TASK_SLOT={task:?} is not a number"))?;
        let slot = n
            .checked_sub(1)
            .ok_or("AUP_TASK_SLOT counts from 1 (Swarm's {{.Task.Slot}})")?;
        return Ok((slot, None));
    }
    let count: u32 = match env::var("AUP_ACTORS") {
        Ok(text) => text
            .parse()
            .map_err(|_| format!("AUP_ACTORS={text:?} is not a number"))?,
        Err(_) => return Err("set AUP_SLOT, AUP_TASK_SLOT or AUP_ACTORS".into()),
    };
    if count == 0 {
        return Err("AUP_ACTORS is 0".into());
    }
    let dir = PathBuf::from(env::var_os("AUP_SLOT_DIR").unwrap_or_else(|| "/slots".into()));
    fs::create_dir_all(&dir).map_err(|e| format!("creating {}: {e}", dir.display()))?;
    let started = Instant::now();
    let mut said = None::<Instant>;
    while !STOPPING.load(Ordering::SeqCst) {
        for slot in 0..count {
            if let Some(lock) = try_slot(&dir, slot)? {
                if said.is_some() {
                    let waited = started.elapsed().as_secs();
                    say(&format!("slot {slot} came free after {waited} s as a spare"));
                }
                return Ok((slot, Some(lock)));
            }
        }
        if said.is_none_or(|t| t.elapsed() >= Duration::from_secs(60)) {
            say(&format!(
                "all {count} actor slots are taken; waiting as a spare"
            ));
            said = Some(Instant::now());
        }
        std::thread::sleep(Duration::from_millis(500));
    }
    Ok((0, None))
}

/// Locks `slot-N` without waiting; `None` when another actor holds it.
fn try_slot(dir: &Path, slot: u32) -> Result<Option<File>, String> {
    let path = dir.join(format!("slot-{slot}"));
    let file = OpenOptions::new()
        .create(true)
        .truncate(false)
        .write(true)
        .open(&path)
        .map_err(|e| format!("opening {}: {e}", path.display()))?;
    match file.try_lock() {
        Ok(()) => Ok(Some(file)),
        Err(fs::TryLockError::WouldBlock) => Ok(None),
        Err(fs::TryLockError::Error(e)) => Err(format!("locking {}: {e}", path.display())),
    }
}
