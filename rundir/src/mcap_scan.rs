//! A damage-tolerant walk over an MCAP file's records: the messages of every intact chunk,
//! past damaged ones (resynced on the next record, or on the next chunk that verifies), with
//! each damage named; chunk CRCs are checked, and the summary's counts catch what is missing.

use std::collections::{BTreeMap, HashMap};

use mcap::records::{op, Record};

/// The largest uncompressed chunk believed (the recorder's are one episode, well under this).
const MAX_CHUNK_BYTES: u64 = 256 << 20;

/// The largest compression ratio believed (zstd on the recorder's images stays far below).
const MAX_COMPRESSION_RATIO: u64 = 4096;

/// A record's opcode and length prefix.
const RECORD_PREFIX: usize = 9;

/// What a file held.
#[derive(Debug, Default)]
pub struct Scan {
    /// (topic, payload) of every message read, in file order.
    pub messages: Vec<(String, Vec<u8>)>,
    /// Metadata records by name.
    pub metadata: BTreeMap<String, BTreeMap<String, String>>,
    /// Each damage found.
    pub damage: Vec<Damage>,
}

/// One damaged place in a file.
#[derive(Debug, Clone)]
pub struct Damage {
    /// Messages read before it.
    pub after_messages: usize,
    /// What is wrong, with its offset.
    pub what: String,
}

impl Scan {
    fn damaged(&mut self, what: String) {
        self.damage.push(Damage {
            after_messages: self.messages.len(),
            what,
        });
    }
}

/// Walks `bytes` (a whole MCAP file, magic included).
pub fn scan(bytes: &[u8]) -> Scan {
    let mut out = Scan::default();
    let mut channels: HashMap<u16, String> = HashMap::new();
    let mut read_per_channel: BTreeMap<u16, u64> = BTreeMap::new();
    let mut expected: Option<BTreeMap<u16, u64>> = None;
    let mut pos = mcap::MAGIC.len();
    while pos < bytes.len() {
        if bytes[pos..] == mcap::MAGIC[..] {
            break;
        }
        let Some((opcode, body, end)) = record_at(bytes, pos) else {
            out.damaged(format!(
                "offset {pos}: a record runs past the end of the file (truncated, or its length is damaged)"
            ));
            match next_chunk(bytes, pos + 1) {
                Some(at) => {
                    pos = at;
                    continue;
                }
                None => break,
            }
        };
        let parsed = match opcode {
            op::CHUNK => read_chunk(body),
            op::CHANNEL | op::MESSAGE | op::METADATA | op::STATISTICS => {
                mcap::read::parse_record(opcode, body)
                    .map(|r| vec![r.into_owned()])
                    .map_err(|e| e.to_string())
            }
            op::HEADER
            | op::FOOTER
            | op::SCHEMA
            | op::MESSAGE_INDEX
            | op::CHUNK_INDEX
            | op::ATTACHMENT
            | op::ATTACHMENT_INDEX
            | op::METADATA_INDEX
            | op::SUMMARY_OFFSET
            | op::DATA_END => Ok(Vec::new()),
            // The recorder never writes other records: an unknown opcode is a damaged byte.
            other => Err(format!("unknown record opcode {other:#04x}")),
        };
        match parsed {
            Ok(records) => {
                for record in records {
                    match record {
                        Record::Channel(c) => {
                            channels.insert(c.id, c.topic);
                        }
                        Record::Message { header, data } => {
                            let topic = channels.get(&header.channel_id).cloned();
                            match topic {
                                Some(topic) => {
                                    *read_per_channel.entry(header.channel_id).or_default() += 1;
                                    out.messages.push((topic, data.into_owned()));
                                }
                                None => out.damaged(format!(
                                    "offset {pos}: a message on channel {} whose channel record is lost",
                                    header.channel_id
                                )),
                            }
                        }
                        Record::Metadata(m) => {
                            out.metadata.insert(m.name, m.metadata);
                        }
                        Record::Statistics(s) => expected = Some(s.channel_message_counts),
                        _ => {}
                    }
                }
                pos = end;
            }
            Err(why) => {
                out.damaged(format!("offset {pos}: {why}"));
                // The length prefix may be intact (a flipped byte inside the record): go on
                // at the next record if one starts there, else look for the next chunk.
                pos = if record_at(bytes, end).is_some_and(|(o, _, _)| known(o)) {
                    end
                } else {
                    match next_chunk(bytes, pos + 1) {
                        Some(at) => at,
                        None => break,
                    }
                };
            }
        }
    }
    if let Some(expected) = expected {
        for (channel, count) in expected {
            let read = read_per_channel.get(&channel).copied().unwrap_or(0);
            if read < count {
                let topic = channels.get(&channel).map_or("?", String::as_str);
                out.damaged(format!(
                    "the summary counts {count} messages on {topic}, {read} were readable"
                ));
            }
        }
    }
    out
}

fn known(opcode: u8) -> bool {
    (op::HEADER..=op::DATA_END).contains(&opcode)
}

/// The record at `pos`: opcode, body and where the next record starts; None when it does not
/// fit in the file.
fn record_at(bytes: &[u8], pos: usize) -> Option<(u8, &[u8], usize)> {
    let prefix = bytes.get(pos..pos.checked_add(RECORD_PREFIX)?)?;
    let len = u64::from_le_bytes(prefix[1..9].try_into().ok()?);
    let start = pos + RECORD_PREFIX;
    let end = start.checked_add(usize::try_from(len).ok()?)?;
    Some((prefix[0], bytes.get(start..end)?, end))
}

/// A chunk's records, its CRC checked before any of them is parsed (a damaged chunk could
/// otherwise declare records of any length).
fn read_chunk(body: &[u8]) -> Result<Vec<Record<'static>>, String> {
    use std::io::Read;
    let record = mcap::read::parse_record(op::CHUNK, body).map_err(|e| e.to_string())?;
    let Record::Chunk { header, data } = record else {
        return Err("not a chunk".into());
    };
    let limit = (data.len() as u64)
        .saturating_mul(MAX_COMPRESSION_RATIO)
        .clamp(64 * 1024, MAX_CHUNK_BYTES);
    if header.uncompressed_size > limit {
        return Err(format!(
            "chunk declares {} uncompressed bytes from {} compressed, over the limit of {limit}",
            header.uncompressed_size,
            data.len()
        ));
    }
    let raw = match header.compression.as_str() {
        "" => data.into_owned(),
        "zstd" => {
            let mut out = Vec::with_capacity(header.uncompressed_size as usize);
            zstd::stream::read::Decoder::new(&data[..])
                .and_then(|d| d.take(header.uncompressed_size + 1).read_to_end(&mut out))
                .map_err(|e| format!("chunk does not decompress ({e})"))?;
            out
        }
        other => return Err(format!("chunk compression {other:?} is not one aup writes")),
    };
    if raw.len() as u64 != header.uncompressed_size {
        return Err(format!(
            "chunk decompresses to {} bytes, its header says {}",
            raw.len(),
            header.uncompressed_size
        ));
    }
    if header.uncompressed_crc != 0 && crc32fast::hash(&raw) != header.uncompressed_crc {
        return Err("chunk CRC mismatch (its bytes are damaged)".into());
    }
    let mut records = Vec::new();
    let mut pos = 0;
    while pos < raw.len() {
        let (opcode, body, end) =
            record_at(&raw, pos).ok_or("a record inside the chunk runs past the chunk's end")?;
        let record = mcap::read::parse_record(opcode, body).map_err(|e| format!("chunk: {e}"))?;
        records.push(record.into_owned());
        pos = end;
    }
    Ok(records)
}

/// The first offset at or after `from` where a chunk starts that reads whole.
fn next_chunk(bytes: &[u8], from: usize) -> Option<usize> {
    (from..bytes.len()).find(|&at| {
        bytes[at] == op::CHUNK
            && record_at(bytes, at).is_some_and(|(_, body, _)| read_chunk(body).is_ok())
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A file of `n` chunks, one message each on topic /t (payload = its index).
    fn file(n: u8) -> Vec<u8> {
        let mut out = std::io::Cursor::new(Vec::new());
        {
            let mut w = mcap::WriteOptions::new()
                .compression(Some(mcap::Compression::Zstd))
                .create(&mut out)
                .unwrap();
            let channel = w.add_channel(0, "/t", "raw", &BTreeMap::new()).unwrap();
            for i in 0..n {
                w.write_to_known_channel(
                    &mcap::records::MessageHeader {
                        channel_id: channel,
                        sequence: i as u32,
                        log_time: i as u64,
                        publish_time: i as u64,
                    },
                    &[i; 100],
                )
                .unwrap();
                w.flush().unwrap();
            }
            w.finish().unwrap();
        }
        out.into_inner()
    }

    fn payloads(scan: &Scan) -> Vec<u8> {
        scan.messages.iter().map(|(_, d)| d[0]).collect()
    }

    fn chunk_offsets(bytes: &[u8]) -> Vec<usize> {
        let mut pos = mcap::MAGIC.len();
        let mut found = Vec::new();
        while let Some((opcode, _, end)) = record_at(bytes, pos) {
            if opcode == op::CHUNK {
                found.push(pos);
            }
            pos = end;
        }
        found
    }

    #[test]
    fn an_intact_file_reads_whole_without_damage() {
        let scan = scan(&file(5));
        assert_eq!(payloads(&scan), [0, 1, 2, 3, 4]);
        assert!(scan.damage.is_empty(), "{:?}", scan.damage);
    }

    #[test]
    fn a_damaged_chunk_costs_its_own_messages_only_and_is_named() {
        let bytes = file(5);
        let chunks = chunk_offsets(&bytes);
        assert_eq!(chunks.len(), 5);
        // A flipped byte in the second chunk's compressed data.
        let mut flipped = bytes.clone();
        let (_, body, _) = record_at(&bytes, chunks[1]).unwrap();
        flipped[chunks[1] + RECORD_PREFIX + body.len() - 3] ^= 0x40;
        let s = scan(&flipped);
        assert_eq!(payloads(&s), [0, 2, 3, 4]);
        assert!(!s.damage.is_empty());
        assert!(
            s.damage.iter().any(|d| d.what.contains("summary counts 5")),
            "{:?}",
            s.damage
        );
        // A flipped opcode: the chunk would be skipped as an unknown record.
        let mut opcode = bytes.clone();
        opcode[chunks[2]] = 0x66;
        let s = scan(&opcode);
        assert_eq!(payloads(&s), [0, 1, 3, 4]);
        assert!(
            s.damage
                .iter()
                .any(|d| d.what.contains("unknown record opcode")),
            "{:?}",
            s.damage
        );
        // A broken length prefix: resynced on the next chunk that verifies.
        let mut length = bytes.clone();
        length[chunks[1] + 8] = 0x7f;
        let s = scan(&length);
        assert_eq!(payloads(&s), [0, 2, 3, 4]);
    }

    #[test]
    fn arbitrary_damage_never_panics_and_never_invents_messages() {
        let bytes = file(4);
        let mut rng = safelife::rng::Pcg64::from_seed(11);
        for _ in 0..300 {
            let mut damaged = bytes.clone();
            for _ in 0..1 + rng.next_u32() % 4 {
                let at = rng.next_u32() as usize % damaged.len();
                damaged[at] = rng.next_u32() as u8;
            }
            let cut = rng.next_u32() as usize % (damaged.len() + 1);
            if rng.next_u32().is_multiple_of(3) {
                damaged.truncate(cut.max(mcap::MAGIC.len()));
            }
            let s = scan(&damaged);
            for (topic, data) in &s.messages {
                assert_eq!(topic, "/t");
                assert!(data.len() == 100 && data.iter().all(|&b| b == data[0]) && data[0] < 4);
            }
        }
    }
}
