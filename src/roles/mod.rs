//! Wiring the roles in this process: the coordinator's server and `/metrics`, actor threads,
//! and the run's token. The learner's lifecycle is `aup_learner::role`, the actor's
//! `aup_actor::run`, and what every server carries `aup_proto::server`; embedded and
//! distributed runs call the same functions with different listeners.

pub mod actor;
pub mod coordinator;
pub mod metrics_http;

use anyhow::{Context, Result};
use aup_proto::transport::Token;

/// Reads the token from `--token-file`, else `AUP_TOKEN`.
pub fn load_token(token_file: Option<&std::path::Path>) -> Result<Option<Token>> {
    if let Some(path) = token_file {
        let text = std::fs::read_to_string(path)
            .with_context(|| format!("reading the token file {}", path.display()))?;
        let token = Token::new(&text)
            .with_context(|| format!("the token file {} is empty", path.display()))?;
        return Ok(Some(token));
    }
    Ok(std::env::var("AUP_TOKEN").ok().and_then(|t| Token::new(&t)))
}

/// `RUN_DIR/token`: the random token of a loopback run, readable by its owner only.
pub const RUN_TOKEN_FILE: &str = "token";

/// Writes a loopback run's token where `aup status RUN_DIR` finds it (mode 0600).
pub fn write_run_token(run_dir: &std::path::Path, token: &Token) -> Result<()> {
    use std::io::Write;
    use std::os::unix::fs::OpenOptionsExt;
    let path = run_dir.join(RUN_TOKEN_FILE);
    let tmp = run_dir.join(format!(".{RUN_TOKEN_FILE}.tmp"));
    let _ = std::fs::remove_file(&tmp);
    let mut file = std::fs::OpenOptions::new()
        .write(true)
        .create_new(true)
        .mode(0o600)
        .open(&tmp)
        .with_context(|| format!("writing {}", tmp.display()))?;
    writeln!(file, "{}", token.secret()).with_context(|| format!("writing {}", tmp.display()))?;
    file.sync_all()?;
    std::fs::rename(&tmp, &path).with_context(|| format!("writing {}", path.display()))?;
    Ok(())
}

/// The token of the run in `run_dir`, when it wrote one.
pub fn read_run_token(run_dir: &std::path::Path) -> Result<Option<Token>> {
    let path = run_dir.join(RUN_TOKEN_FILE);
    match std::fs::read_to_string(&path) {
        Ok(text) => Ok(Token::new(&text)),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(None),
        Err(e) => Err(e).with_context(|| format!("reading {}", path.display())),
    }
}
