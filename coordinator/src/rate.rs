//! The coordinator's rate limits: episode reports per actor slot and registrations per run
//! (the bucket is [`aup_proto::rate`]'s).

pub use aup_proto::rate::{Bucket, Rate};

/// Episode reports per actor slot: an actor reports once per chunk (a few per second at
/// most), and a retry after an outage sends one more.
pub const EPISODE_REPORTS: Rate = Rate {
    per_second: 50.0,
    burst: 200.0,
};

/// New registrations of the whole run (each one rewrites `run.json`): a burst as large as the
/// most actors a run may have, so a whole cluster can start at once.
pub const REGISTRATIONS: Rate = Rate {
    per_second: 100.0,
    burst: 1024.0,
};
