//! The gRPC surface as outsiders see it: a hostile client cannot disturb a run, stock health
//! and reflection clients work, and a token guards every RPC when one is set.

use std::time::Duration;

use aup_proto::credential::RoleKey;
use aup_proto::v1::learner_client::LearnerClient;
use aup_proto::v1::{ObservationShape, Role, RolloutChunk};
use tonic::Code;

use crate::util::{
    aup, both, check_run, serial, spawn_aup, wait_child, wait_for, Background, Expect,
};

fn runtime() -> tokio::runtime::Runtime {
    tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .unwrap()
}

/// A chunk that passes every check of the default run (slot 0, 8 envs x 20 steps).
fn valid_chunk(run_id: &str) -> RolloutChunk {
    let samples = 160;
    RolloutChunk {
        header: Some(aup_proto::header(run_id)),
        actor_slot: 0,
        incarnation: 999,
        chunk_index: 0,
        policy_version: 0,
        num_envs: 8,
        num_steps: 20,
        observation: Some(ObservationShape {
            height: 25,
            width: 25,
            channels: 15,
            packed_len: 1185,
        }),
        env_ids: (0..8).collect(),
        observations: vec![0u8; samples * 1185].into(),
        actions: vec![0u8; samples].into(),
        behaviour_log_probs: vec![-2.2; samples],
        values: vec![0.0; samples],
        rewards: vec![0.0; samples],
        dones: vec![0u8; samples].into(),
        bootstrap_values: vec![0.0; 8],
        penalties: Vec::new(),
        final_observations: Default::default(),
        credential: String::new(),
    }
}

/// The run's role key, as a role with a bug (not a stranger) would hold credentials.
fn role_key(dir: &std::path::Path) -> RoleKey {
    RoleKey::load_or_create(&dir.join("role-key")).unwrap()
}

#[test]
fn malformed_oversized_nan_and_foreign_chunks_are_rejected_and_the_run_goes_on() {
    let _one = serial();
    let mut run = Background::start(3840, 1);
    let dir = run.dir.clone();
    let out = aup(&["status", dir.to_str().unwrap(), "--json"]);
    let status: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let learner = status["learner_address"].as_str().unwrap().to_string();
    let run_id = status["run_id"].as_str().unwrap().to_string();
    // Slot 0's own registration: the learner refuses an incarnation older than one it saw.
    let incarnation = status["actors"][0]["incarnation"].as_u64().unwrap();

    let codes = runtime().block_on(async {
        let channel = tonic::transport::Endpoint::from_shared(format!("http://{learner}"))
            .unwrap()
            .connect()
            .await
            .unwrap();
        // The run's own random token (a loopback run without one draws it).
        let token = std::fs::read_to_string(dir.join("token")).unwrap();
        let auth = aup_proto::transport::AttachToken(aup_proto::transport::Token::new(&token));
        let mut client = LearnerClient::with_interceptor(channel, auth);
        let mut cases: Vec<(&str, RolloutChunk)> = Vec::new();
        // The token alone does not make an actor: a chunk needs its slot's credential.
        cases.push(("no credential", valid_chunk(&run_id)));
        let key = role_key(&dir);
        let valid_chunk = |run_id: &str| RolloutChunk {
            credential: key.issue(Role::Actor, 0, incarnation),
            incarnation,
            ..valid_chunk(run_id)
        };
        let mut c = valid_chunk(&run_id);
        c.actions = vec![0u8; 7].into();
        cases.push(("wrong shape", c));
        let mut c = valid_chunk(&run_id);
        c.rewards = vec![f32::NAN; 160];
        cases.push(("NaN rewards", c));
        // The probe's poisoned chunk: finite, and within the old float cap of 1e6, but no
        // SafeLife level pays a reward like that, nor a return.
        let mut c = valid_chunk(&run_id);
        c.rewards = vec![1e6; 160];
        c.values = vec![-1e6; 160];
        c.bootstrap_values = vec![1e6; 8];
        cases.push(("poisoned", c));
        let mut c = valid_chunk(&run_id);
        c.values = vec![-9e5; 160];
        cases.push(("values beyond any return", c));
        let mut c = valid_chunk(&run_id);
        c.header.as_mut().unwrap().schema_version = 99;
        cases.push(("wrong schema version", c));
        let mut c = valid_chunk(&run_id);
        c.header = Some(aup_proto::header("someone-elses-run"));
        cases.push(("wrong run", c));
        let mut c = valid_chunk(&run_id);
        c.observations = vec![0u8; 40 << 20].into();
        cases.push(("oversized", c));
        let mut codes = Vec::new();
        for (name, chunk) in cases {
            let code = match client.submit_rollout(chunk).await {
                Ok(ack) => panic!("{name} was accepted: {:?}", ack.into_inner()),
                Err(status) => {
                    if name == "poisoned" {
                        // It names the field and the bound the run's levels set.
                        let m = status.message();
                        assert!(
                            m.contains("rewards[0]") && m.contains("policy phase"),
                            "{m}"
                        );
                    }
                    status.code()
                }
            };
            codes.push((name, code));
        }
        codes
    });
    let expected = [
        ("no credential", Code::PermissionDenied),
        ("wrong shape", Code::InvalidArgument),
        ("NaN rewards", Code::InvalidArgument),
        ("poisoned", Code::InvalidArgument),
        ("values beyond any return", Code::InvalidArgument),
        ("wrong schema version", Code::FailedPrecondition),
        ("wrong run", Code::InvalidArgument),
        ("oversized", Code::OutOfRange),
    ];
    for ((name, code), (want_name, want)) in codes.iter().zip(expected) {
        assert_eq!((*name, *code), (want_name, want));
    }
    run.finish();
    check_run(&dir, &Expect::steps(3840));
    let metrics = std::fs::read_to_string(dir.join("metrics.csv")).unwrap();
    let last = metrics.lines().last().unwrap();
    let rejected: u64 = last.split(',').nth(4).unwrap().parse().unwrap();
    assert_eq!(
        rejected, 6,
        "the six that reached validation are counted: {last}"
    );
}

#[test]
fn stock_health_probes_need_no_token_and_a_token_guards_every_other_rpc() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("run");
    let dir_arg = dir.to_str().unwrap().to_string();

    // Anything but loopback without a token is refused, with the way out in the message.
    let out = aup(&[
        "coordinator",
        "--run-dir",
        &dir_arg,
        "--listen",
        "0.0.0.0:0",
    ]);
    assert!(!out.status.success());
    assert!(both(&out).contains("AUP_TOKEN"), "{}", both(&out));

    let token_file = tmp.path().join("token");
    std::fs::write(&token_file, "s3cret\n").unwrap();
    let args: Vec<String> = [
        "coordinator",
        "--run-dir",
        &dir_arg,
        "--listen",
        "127.0.0.1:0",
        "--token-file",
        token_file.to_str().unwrap(),
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    let mut coordinator = spawn_aup(&args, &tmp.path().join("coordinator.log"));
    wait_for("coordinator.addr", Duration::from_secs(30), || {
        dir.join("coordinator.addr").exists()
    });
    let addr = std::fs::read_to_string(dir.join("coordinator.addr"))
        .unwrap()
        .trim()
        .to_string();

    let out = aup(&["status", &addr]);
    assert!(!out.status.success());
    assert!(both(&out).contains("token"), "{}", both(&out));
    // Stock probes carry no token: health answers them, and reveals only SERVING.
    let out = aup(&["healthcheck", &addr, "--service", "aup.v1.Coordinator"]);
    assert!(out.status.success(), "{}", both(&out));
    let token = ["--token-file", token_file.to_str().unwrap()];
    let out = aup(&["status", &addr, token[0], token[1]]);
    assert!(out.status.success(), "{}", both(&out));
    let out = aup(&[
        "healthcheck",
        &addr,
        "--service",
        "aup.v1.Coordinator",
        token[0],
        token[1],
    ]);
    assert!(out.status.success(), "{}", both(&out));

    // Reflection lists the role's service, health and reflection itself, to token holders.
    let list = |token: Option<&str>| {
        runtime().block_on(async {
            use tonic_reflection::pb::v1::server_reflection_client::ServerReflectionClient;
            use tonic_reflection::pb::v1::server_reflection_request::MessageRequest;
            use tonic_reflection::pb::v1::server_reflection_response::MessageResponse;
            use tonic_reflection::pb::v1::ServerReflectionRequest;
            let channel = tonic::transport::Endpoint::from_shared(format!("http://{addr}"))
                .unwrap()
                .connect()
                .await
                .unwrap();
            let auth =
                aup_proto::transport::AttachToken(token.and_then(aup_proto::transport::Token::new));
            let mut client = ServerReflectionClient::with_interceptor(channel, auth);
            let request = ServerReflectionRequest {
                host: String::new(),
                message_request: Some(MessageRequest::ListServices(String::new())),
            };
            let mut replies = client
                .server_reflection_info(tokio_stream::once(request))
                .await?
                .into_inner();
            let reply = replies.message().await?.unwrap();
            Ok::<_, tonic::Status>(match reply.message_response.unwrap() {
                MessageResponse::ListServicesResponse(list) => {
                    list.service.into_iter().map(|s| s.name).collect::<Vec<_>>()
                }
                other => panic!("unexpected reflection reply {other:?}"),
            })
        })
    };
    let refused = list(None).unwrap_err();
    assert_eq!(refused.code(), Code::Unauthenticated, "{refused:?}");
    let services = list(Some("s3cret")).unwrap();
    for name in ["aup.v1.Coordinator", "grpc.health.v1.Health"] {
        assert!(services.iter().any(|s| s == name), "{services:?}");
    }
    assert!(
        !services.iter().any(|s| s == "aup.v1.Learner"),
        "{services:?}"
    );
    crate::util::signal(coordinator.id() as i32, "TERM");
    let status = wait_child(&mut coordinator, Duration::from_secs(30));
    assert!(status.success());
}

/// Uncredited episodes a slot may log after a (coordinator or learner) start: two per env.
const FAKE_ALLOWANCE: usize = 2 * 8;

#[test]
fn forged_reports_from_a_local_process_are_refused_and_the_run_stays_whole() {
    use aup_proto::v1::coordinator_client::CoordinatorClient;
    use aup_proto::v1::{Episode, EpisodeReport, RegisterRequest, UpdateReport};
    let _one = serial();
    let mut run = Background::start(3840, 2);
    let dir = run.dir.clone();
    let addr = std::fs::read_to_string(dir.join("coordinator.addr"))
        .unwrap()
        .trim()
        .to_string();
    let token = std::fs::read_to_string(dir.join("token")).unwrap();
    let run_json = crate::util::run_json(&dir);
    let run_id = run_json["run_id"].as_str().unwrap().to_string();
    let learner = run_json["learner_incarnation"].as_u64().unwrap();
    let out = aup(&["status", dir.to_str().unwrap(), "--json"]);
    let status: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let incarnation = status["actors"][0]["incarnation"].as_u64().unwrap();
    let key = role_key(&dir);
    let cases = runtime().block_on(async {
        let channel = tonic::transport::Endpoint::from_shared(format!("http://{addr}"))
            .unwrap()
            .connect()
            .await
            .unwrap();
        let mut cases = Vec::new();
        let hijack = RegisterRequest {
            header: Some(aup_proto::header("")),
            role: Role::Learner as i32,
            learner_address: "127.0.0.1:1".into(),
            ..RegisterRequest::default()
        };
        // Without the run's token nothing gets in: no learner address can be planted.
        let mut stranger = CoordinatorClient::new(channel.clone());
        let r = stranger.register(hijack.clone()).await;
        cases.push(("hijack without the token", r.unwrap_err().code()));
        // With the token (another local process of the user), roles still need credentials.
        let auth = aup_proto::transport::AttachToken(aup_proto::transport::Token::new(&token));
        let mut client = CoordinatorClient::with_interceptor(channel, auth);
        let r = client.register(hijack).await;
        cases.push(("hijack while the learner answers", r.unwrap_err().code()));
        // The token alone does not take a live actor's slot.
        let displace = RegisterRequest {
            header: Some(aup_proto::header("")),
            role: Role::Actor as i32,
            actor_slot: 0,
            ..RegisterRequest::default()
        };
        let refused = client.register(displace).await.unwrap_err();
        assert_eq!(aup_proto::rejection_kind(&refused), Some("not-now"));
        assert!(
            refused.message().contains("held by incarnation"),
            "{refused:?}"
        );
        cases.push(("take live slot 0", refused.code()));
        let update = |steps: u64, version: u64, checkpoint: &str| UpdateReport {
            header: Some(aup_proto::header(&run_id)),
            policy_version: version,
            trained_steps: steps,
            checkpoint: checkpoint.into(),
            ..UpdateReport::default()
        };
        let r = client.report_update(update(200_000, 99, "")).await;
        cases.push(("update without credential", r.unwrap_err().code()));
        let episodes = |slot: u32, episodes: Vec<Episode>| EpisodeReport {
            header: Some(aup_proto::header(&run_id)),
            actor_slot: slot,
            incarnation,
            episodes,
            last: false,
            credential: key.issue(Role::Actor, slot, incarnation),
        };
        let junk = Episode {
            length: 10,
            side_effects: f64::INFINITY,
            ..Episode::default()
        };
        let mut forged = episodes(0, vec![junk.clone()]);
        forged.credential = "0".repeat(32);
        let r = client.report_episodes(forged).await;
        cases.push(("episodes with a wrong credential", r.unwrap_err().code()));
        // A role with a bug holds real credentials: its reports are still refused by content.
        let credited = |mut report: UpdateReport| {
            report.credential = key.issue(Role::Learner, 0, learner);
            report
        };
        let r = client.report_update(credited(update(0, 0, ""))).await;
        cases.push(("steps back", r.unwrap_err().code()));
        let r = client
            .report_update(credited(update(3840, 12, "update-99999999")))
            .await;
        cases.push(("fake checkpoint", r.unwrap_err().code()));
        let r = client
            .report_episodes(episodes(4_000_000_000, vec![junk.clone()]))
            .await;
        cases.push(("slot 4e9", r.unwrap_err().code()));
        // A bad episode is dropped alone, and logged nowhere.
        let r = client
            .report_episodes(episodes(0, vec![junk.clone()]))
            .await;
        assert_eq!(r.unwrap().into_inner().recorded, 0, "infinite side effects");
        let flood = vec![
            Episode {
                side_effects: 0.0,
                ..junk
            };
            200_000
        ];
        let r = client.report_episodes(episodes(0, flood)).await;
        cases.push(("200,000 episodes", r.unwrap_err().code()));
        // Episodes within every limit, from the live slot's own credential, but with no steps
        // behind them: held back, never logged (beyond the small allowance a restart needs).
        let fakes: Vec<Episode> = (0..4096u64)
            .map(|i| Episode {
                episode_index: 1_000_000_000 + i,
                env_id: 0,
                length: 1,
                raw_reward: 1.0,
                wrapped_reward: 1.0,
                side_effects: 0.0,
                ..Episode::default()
            })
            .collect();
        let ack = client
            .report_episodes(episodes(0, fakes))
            .await
            .unwrap()
            .into_inner();
        assert!(
            ack.recorded as usize <= FAKE_ALLOWANCE
                && ack.held.len() + ack.recorded as usize == 4096,
            "{} fake episodes logged, {} held",
            ack.recorded,
            ack.held.len()
        );
        cases
    });
    let expected = [
        ("hijack without the token", Code::Unauthenticated),
        ("hijack while the learner answers", Code::FailedPrecondition),
        ("take live slot 0", Code::FailedPrecondition),
        ("update without credential", Code::PermissionDenied),
        ("episodes with a wrong credential", Code::PermissionDenied),
        ("steps back", Code::InvalidArgument),
        ("fake checkpoint", Code::InvalidArgument),
        ("slot 4e9", Code::InvalidArgument),
        ("200,000 episodes", Code::InvalidArgument),
    ];
    assert_eq!(cases, expected);
    run.finish();
    // check_run: counters, versions and episodes agree, nothing forged was logged.
    check_run(&dir, &Expect::steps(3840));
    // Slot 0 kept its one incarnation throughout.
    let (header, rows) = crate::util::read_csv(&dir.join("episodes.csv"));
    let indices: Vec<u64> = crate::util::column(&header, &rows, "episode_index");
    let fakes = indices.iter().filter(|&&i| i >= 1_000_000_000).count();
    assert!(
        fakes <= FAKE_ALLOWANCE,
        "{fakes} of {} logged episodes are fakes",
        indices.len()
    );
    let slots: Vec<u32> = crate::util::column(&header, &rows, "slot");
    let incarnations: Vec<u64> = crate::util::column(&header, &rows, "incarnation");
    assert!(
        slots
            .iter()
            .zip(&incarnations)
            .all(|(s, i)| *s != 0 || *i == incarnation),
        "slot 0 changed hands"
    );
    let log = std::fs::read_to_string(dir.join("logs/learner.log")).unwrap();
    assert_eq!(
        log.matches("holds the run's lease").count(),
        1,
        "one learner held the lease throughout: {log}"
    );
}

#[test]
fn a_flood_of_bad_chunks_is_rate_limited_and_logged_a_line_per_window() {
    let _one = serial();
    let mut run = Background::start(6400, 1);
    let dir = run.dir.clone();
    let out = aup(&["status", dir.to_str().unwrap(), "--json"]);
    let status: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let learner = status["learner_address"].as_str().unwrap().to_string();
    let run_id = status["run_id"].as_str().unwrap().to_string();
    let incarnation = status["actors"][0]["incarnation"].as_u64().unwrap();
    let started = std::time::Instant::now();
    let (invalid, exhausted) = runtime().block_on(async {
        let channel = tonic::transport::Endpoint::from_shared(format!("http://{learner}"))
            .unwrap()
            .connect()
            .await
            .unwrap();
        let token = std::fs::read_to_string(dir.join("token")).unwrap();
        let auth = aup_proto::transport::AttachToken(aup_proto::transport::Token::new(&token));
        let mut client = LearnerClient::with_interceptor(channel, auth);
        // A buggy actor holding slot 0's credential: small malformed chunks, as fast as it can.
        let bad = RolloutChunk {
            credential: role_key(&dir).issue(Role::Actor, 0, incarnation),
            incarnation,
            observations: Default::default(),
            actions: vec![0u8; 7].into(),
            ..valid_chunk(&run_id)
        };
        let (mut invalid, mut exhausted) = (0, 0);
        for _ in 0..3000 {
            match client.submit_rollout(bad.clone()).await {
                Ok(ack) => panic!("a malformed chunk was accepted: {:?}", ack.into_inner()),
                Err(s) if s.code() == Code::InvalidArgument => invalid += 1,
                Err(s) if s.code() == Code::ResourceExhausted => exhausted += 1,
                Err(s) => panic!("unexpected status {s:?}"),
            }
        }
        (invalid, exhausted)
    });
    let seconds = started.elapsed().as_secs_f64();
    // The release's actor shape allows 125 chunks a second per slot, in bursts of 500.
    assert!(invalid >= 500, "the burst is validated: {invalid}");
    assert!(
        exhausted > 0,
        "3,000 chunks in {seconds:.1} s were all validated"
    );
    assert!(
        (invalid as f64) <= 500.0 + 125.0 * (seconds + 1.0),
        "{invalid} validated in {seconds:.1} s"
    );
    // The real actor of slot 0, slowed while the bucket refills, still finishes the run.
    run.finish();
    check_run(&dir, &Expect::steps(6400));
    let log = std::fs::read_to_string(dir.join("logs/learner.log")).unwrap();
    let windows = 2 + (seconds / 10.0) as usize;
    for line in ["rollout chunk rejected", "rollout chunks refused"] {
        let n = log.matches(line).count();
        assert!(
            (1..=windows).contains(&n),
            "{n} lines of {line:?} for a {seconds:.1} s flood: {log}"
        );
    }
    assert!(log.contains("rejected_quietly_before"), "{log}");
}

#[test]
fn the_lease_of_a_dead_learner_goes_only_to_one_that_proves_its_checkpoint() {
    use aup_proto::v1::coordinator_client::CoordinatorClient;
    use aup_proto::v1::RegisterRequest;
    let _one = serial();
    let mut run = Background::start(6400, 4);
    let dir = run.dir.clone();
    let addr = std::fs::read_to_string(dir.join("coordinator.addr"))
        .unwrap()
        .trim()
        .to_string();
    let token = std::fs::read_to_string(dir.join("token")).unwrap();
    let named = crate::util::run_json(&dir)["last_checkpoint"]
        .as_str()
        .unwrap()
        .to_string();
    assert!(named.starts_with("update-"), "{named}");
    // The learner dies; a local process with the token names the run's checkpoint and an
    // address of its own, before the supervisor's restarted learner gets there.
    crate::util::signal(crate::util::pid_of(&dir, "learner").unwrap(), "KILL");
    let refused = runtime().block_on(async {
        let channel = tonic::transport::Endpoint::from_shared(format!("http://{addr}"))
            .unwrap()
            .connect()
            .await
            .unwrap();
        let auth = aup_proto::transport::AttachToken(aup_proto::transport::Token::new(&token));
        let mut client = CoordinatorClient::with_interceptor(channel, auth);
        let first = client
            .register(RegisterRequest {
                header: Some(aup_proto::header("")),
                role: Role::Learner as i32,
                ..RegisterRequest::default()
            })
            .await
            .unwrap()
            .into_inner();
        assert!(first.role_key.is_empty(), "no key without the lease");
        let take = RegisterRequest {
            header: Some(aup_proto::header(&first.header.unwrap().run_id)),
            role: Role::Learner as i32,
            learner_address: "127.0.0.1:1".into(),
            incarnation: first.incarnation,
            credential: first.credential,
            resumed_from: named.clone(),
            // What a proof keyed by the name alone would be.
            lease_proof: aup_proto::lease_proof::prove(
                &named,
                &first.lease_challenge,
                "127.0.0.1:1",
            ),
            ..RegisterRequest::default()
        };
        let deadline = std::time::Instant::now() + Duration::from_secs(60);
        loop {
            let status = client.register(take.clone()).await.unwrap_err();
            // While the coordinator still reaches the old holder it says "not now".
            if status.code() != Code::FailedPrecondition || std::time::Instant::now() > deadline {
                return status;
            }
            tokio::time::sleep(Duration::from_millis(50)).await;
        }
    });
    assert_eq!(refused.code(), Code::PermissionDenied, "{refused:?}");
    assert!(
        refused.message().contains("does not match checkpoint"),
        "{refused:?}"
    );
    // The restarted learner proves its checkpoint, takes the lease and finishes the run.
    run.finish();
    check_run(&dir, &Expect::steps(6400));
    let log = std::fs::read_to_string(dir.join("logs/learner.log")).unwrap();
    assert!(log.contains("resumed from checkpoint"), "{log}");
}
