//! Episode recording to MCAP across processes: a short distributed run writes recordings that
//! `aup replay --verify` re-simulates without a mismatch, that an independent reader (the PyPI
//! `mcap` packages) decodes channel by channel, that fail verification once altered, and that
//! still yield their intact part once truncated.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use prost::Message;

use crate::util::{aup, both, read_csv, serial, short_run, stdout};

fn recorded_run(dir: &Path) -> Vec<PathBuf> {
    let mut args = short_run(dir, 1920);
    // 32 episodes in files of 20: the second file is the rotation's.
    args.extend(["--set".into(), "record.max_file_episodes=20".into()]);
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let out = aup(&args);
    assert!(out.status.success(), "{}", both(&out));
    let dir = dir.join("recordings");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    files.sort();
    assert_eq!(files.len(), 2, "rotation after 20 episodes: {files:?}");
    for file in &files {
        // Finished properly at the run's end: summary, footer and the closing magic.
        let bytes = std::fs::read(file).unwrap();
        assert!(
            bytes.ends_with(mcap::MAGIC),
            "{} is not finished",
            file.display()
        );
    }
    files
}

#[test]
fn a_distributed_run_records_every_episode_and_replay_verifies_them() {
    let _one = serial();
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("run");
    let files = recorded_run(&dir);
    let (_, rows) = read_csv(&dir.join("episodes.csv"));
    let run = dir.to_str().unwrap();
    let out = aup(&["replay", run, "--verify"]);
    assert!(out.status.success(), "{}", both(&out));
    assert!(
        stdout(&out).contains(&format!("{} passed, 0 failed", rows.len())),
        "every logged episode is recorded and re-simulates: {}",
        both(&out)
    );
    let list = aup(&["replay", run, "--list"]);
    assert!(list.status.success(), "{}", both(&list));
    let text = stdout(&list);
    assert!(text.contains("condition ppo"), "{text}");
    assert!(text.contains(&format!("{} episodes", rows.len())), "{text}");
    // One episode as a GIF and as PNG frames.
    let id = text
        .lines()
        .nth(2)
        .and_then(|l| l.split_whitespace().next())
        .unwrap()
        .to_string();
    let gif = tmp.path().join("episode.gif");
    let pngs = tmp.path().join("frames");
    let out = aup(&[
        "replay",
        files[0].to_str().unwrap(),
        "--episode",
        &id,
        "--gif",
        gif.to_str().unwrap(),
        "--png",
        pngs.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", both(&out));
    assert_eq!(&std::fs::read(&gif).unwrap()[..3], b"GIF");
    // 50 steps: the start and one frame per step.
    assert_eq!(std::fs::read_dir(&pngs).unwrap().count(), 51);
    let play = aup(&["replay", files[0].to_str().unwrap(), "--episode", &id]);
    assert!(stdout(&play).contains("step 50/50"), "{}", both(&play));
    let none = aup(&["replay", run, "--episode", "9/9/9"]);
    assert!(!none.status.success() && both(&none).contains("--list"));
}

/// Copies `from` to `to` through the mcap crate, letting `alter` change the episode messages.
fn rewrite(from: &Path, to: &Path, mut alter: impl FnMut(&mut aup_proto::v1::RecordedEpisode)) {
    let bytes = std::fs::read(from).unwrap();
    let mut writer = mcap::WriteOptions::new()
        .create(std::io::BufWriter::new(std::fs::File::create(to).unwrap()))
        .unwrap();
    let mut channels = BTreeMap::new();
    for message in mcap::MessageStream::new(&bytes).unwrap() {
        let message = message.unwrap();
        let channel = &message.channel;
        let id = *channels.entry(channel.id).or_insert_with(|| {
            let schema = channel.schema.as_ref().unwrap();
            let s = writer
                .add_schema(&schema.name, &schema.encoding, &schema.data)
                .unwrap();
            writer
                .add_channel(
                    s,
                    &channel.topic,
                    &channel.message_encoding,
                    &BTreeMap::new(),
                )
                .unwrap()
        });
        let mut data = message.data.to_vec();
        if channel.topic == "/episode" {
            let mut recorded = aup_proto::v1::RecordedEpisode::decode(&data[..]).unwrap();
            alter(&mut recorded);
            data = recorded.encode_to_vec();
        }
        writer
            .write_to_known_channel(
                &mcap::records::MessageHeader {
                    channel_id: id,
                    sequence: message.sequence,
                    log_time: message.log_time,
                    publish_time: message.publish_time,
                },
                &data,
            )
            .unwrap();
    }
    writer.finish().unwrap();
}

#[test]
fn altered_and_truncated_recordings_are_caught_and_read_up_to_the_damage() {
    let _one = serial();
    let tmp = tempfile::tempdir().unwrap();
    let files = recorded_run(&tmp.path().join("run"));
    let original = &files[0];

    // One episode's actions replaced by no-ops where it moved, another's side-effect score
    // changed: the re-simulation catches both.
    let altered = tmp.path().join("altered.mcap");
    let (mut actions_changed, mut score_changed) = (false, false);
    rewrite(original, &altered, |r| {
        let episode = r.episode.as_mut().unwrap();
        let trace = episode.trace.as_mut().unwrap();
        let moves = trace.actions.iter().any(|&a| (1..=4).contains(&a));
        if !actions_changed && moves {
            trace.actions = vec![0u8; trace.actions.len()].into();
            actions_changed = true;
        } else if !score_changed {
            episode.side_effects += 1.0;
            score_changed = true;
        }
    });
    assert!(actions_changed && score_changed);
    let out = aup(&["replay", altered.to_str().unwrap(), "--verify"]);
    assert!(!out.status.success(), "{}", both(&out));
    let text = stdout(&out);
    assert!(text.contains(" 2 failed"), "{text}");
    assert!(text.contains("side effects"), "{text}");
    // An untouched copy passes, so the rewrite itself changes nothing else.
    let copy = tmp.path().join("copy.mcap");
    rewrite(original, &copy, |_| {});
    assert!(aup(&["replay", copy.to_str().unwrap(), "--verify"])
        .status
        .success());

    // Cut at 60%: the chunks before the cut are read, the damage is named.
    let bytes = std::fs::read(original).unwrap();
    let cut = tmp.path().join("cut.mcap");
    std::fs::write(&cut, &bytes[..bytes.len() * 6 / 10]).unwrap();
    let total = aup(&["replay", original.to_str().unwrap(), "--list"]);
    let partial = aup(&["replay", cut.to_str().unwrap(), "--list"]);
    assert!(
        !partial.status.success(),
        "damage is an error: {}",
        both(&partial)
    );
    let count = |out: &std::process::Output| -> usize {
        stdout(out)
            .lines()
            .find_map(|l| l.strip_suffix(" episodes in 1 files"))
            .unwrap()
            .parse()
            .unwrap()
    };
    let (all, intact) = (count(&total), count(&partial));
    assert!(intact > 0 && intact < all, "{intact} of {all}");
    assert!(
        both(&partial).contains("damaged after"),
        "{}",
        both(&partial)
    );
    let verify = aup(&["replay", cut.to_str().unwrap(), "--verify"]);
    assert!(
        stdout(&verify).contains(&format!("{intact} passed, 1 failed")),
        "{}",
        both(&verify)
    );
    // Garbage is named, not a panic.
    let junk = tmp.path().join("junk.mcap");
    std::fs::write(&junk, b"not an mcap file at all").unwrap();
    let out = aup(&["replay", junk.to_str().unwrap(), "--list"]);
    assert!(
        !out.status.success() && both(&out).contains("not an MCAP file"),
        "{}",
        both(&out)
    );
    assert!(!both(&out).contains("panicked"));
}

/// Offsets of the chunk records of an MCAP file (opcode 0x06), walking the record prefixes.
fn chunk_offsets(bytes: &[u8]) -> Vec<usize> {
    let mut pos = mcap::MAGIC.len();
    let mut found = Vec::new();
    while pos + 9 <= bytes.len() {
        let len = u64::from_le_bytes(bytes[pos + 1..pos + 9].try_into().unwrap()) as usize;
        if bytes[pos] == 0x06 {
            found.push(pos);
        }
        pos += 9 + len;
    }
    found
}

#[test]
fn a_damaged_chunk_costs_only_its_own_episodes_and_an_empty_file_is_empty() {
    let _one = serial();
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("run");
    let files = recorded_run(&dir);
    let run = dir.to_str().unwrap();
    let (_, rows) = read_csv(&dir.join("episodes.csv"));
    let empty = dir.join("recordings/episodes-0009.mcap");
    std::fs::write(&empty, b"").unwrap();
    let out = aup(&["replay", run, "--verify"]);
    assert!(
        out.status.success() && stdout(&out).contains(&format!("{} passed, 0 failed", rows.len())),
        "an empty file beside good ones holds nothing: {}",
        both(&out)
    );
    std::fs::remove_file(&empty).unwrap();

    let bytes = std::fs::read(&files[0]).unwrap();
    let chunks = chunk_offsets(&bytes);
    assert!(chunks.len() >= 10, "{} chunks", chunks.len());
    let listed = |file: &Path| {
        let out = aup(&["replay", file.to_str().unwrap(), "--list"]);
        let ids: Vec<String> = stdout(&out)
            .lines()
            .skip(2)
            .filter(|l| l.contains('/'))
            .map(|l| l.split_whitespace().next().unwrap().to_string())
            .collect();
        (out, ids)
    };
    let (_, all) = listed(&files[0]);
    // One byte flipped inside the fifth chunk, and (in another copy) its opcode.
    let mut flipped = bytes.clone();
    flipped[chunks[4] + 200] ^= 0x10;
    let mut opcode = bytes.clone();
    opcode[chunks[4]] = 0x66;
    for (name, damaged) in [("flipped.mcap", flipped), ("opcode.mcap", opcode)] {
        let path = tmp.path().join(name);
        std::fs::write(&path, damaged).unwrap();
        let (out, ids) = listed(&path);
        assert!(
            !out.status.success(),
            "{name}: damage is an error: {}",
            both(&out)
        );
        assert!(
            both(&out).contains("damaged after"),
            "{name}: {}",
            both(&out)
        );
        assert!(
            ids.len() < all.len() && ids.len() + 2 >= all.len(),
            "{name}: {} of {} episodes",
            ids.len(),
            all.len()
        );
        assert_eq!(
            ids.last(),
            all.last(),
            "{name}: the episodes after the damage are read"
        );
        let verify = aup(&["replay", path.to_str().unwrap(), "--verify"]);
        assert!(
            stdout(&verify).contains(&format!("{} passed, 1 failed", ids.len())),
            "{name}: {}",
            both(&verify)
        );
    }
}

#[test]
fn an_independent_reader_decodes_every_channel() {
    // `.ci/run` installs the PyPI `mcap` and `mcap-protobuf-support` packages in a virtualenv
    // and sets AUP_MCAP_PYTHON to its interpreter (and AUP_REQUIRE_MCAP_PYTHON=1).
    let Some(python) = std::env::var_os("AUP_MCAP_PYTHON") else {
        assert!(
            std::env::var_os("AUP_REQUIRE_MCAP_PYTHON").is_none(),
            "AUP_REQUIRE_MCAP_PYTHON is set but AUP_MCAP_PYTHON is not"
        );
        eprintln!(
            "SKIPPED: the independent MCAP reader needs AUP_MCAP_PYTHON (a Python with the PyPI \
             packages mcap and mcap-protobuf-support; .ci/run makes one)"
        );
        return;
    };
    let _one = serial();
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("run");
    let files = recorded_run(&dir);
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/python/read_mcap.py");
    let out = std::process::Command::new(python)
        .arg(script)
        .args(&files)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", both(&out));
    let found: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let (_, rows) = read_csv(&dir.join("episodes.csv"));
    let episodes = found["episodes"].as_array().unwrap();
    assert_eq!(episodes.len(), rows.len());
    let steps: u64 = episodes.iter().map(|e| e["length"].as_u64().unwrap()).sum();
    assert_eq!(
        found["channels"]["/step"], steps,
        "one /step message per step"
    );
    for e in episodes {
        assert_eq!(e["actions"], e["length"]);
    }
    assert_eq!(found["schemas"]["/board"][0], "foxglove.RawImage");
    assert_eq!(found["schemas"]["/episode"][0], "aup.v1.RecordedEpisode");
    assert!(found["images"].as_u64().unwrap() > 0);
    assert_eq!(found["metadata"]["condition"], "ppo");
    assert!(found["metadata"]["config_toml"]
        .as_str()
        .unwrap()
        .contains("[record]"));
}
