//! `bag recover`: rebuilds a valid bag from a truncated or damaged MCAP file (a recording
//! killed before it could write its summary), like `mcap recover`. Records are read in file
//! order until the first one that is cut off or does not parse; chunks are decompressed and
//! their records taken until they end — for the last, open chunk (length `u64::MAX`, its
//! compressed stream cut off) as far as it decompresses. Schemas, channels and messages go
//! into a fresh bag through [`BagWriter`], which writes indexes, statistics and the summary.

use std::collections::HashMap;
use std::fs::File;
use std::io::{BufReader, Read};
use std::path::Path;

use mcap::records::{op, Record};
use serde::Serialize;

use super::{bag_error, BagWriter, TopicId, WriterOptions};
use crate::error::{Error, Result};

/// Records longer than this are taken for damage, not allocated.
const MAX_RECORD_BYTES: u64 = 1 << 30;

/// What `bag recover` found and wrote.
#[derive(Debug, Clone, Default, Serialize)]
pub struct Recovered {
    pub input: String,
    pub output: String,
    pub messages: u64,
    pub topics: usize,
    pub chunks: u64,
    /// Whether the input ended with a complete footer (nothing was cut off).
    pub input_complete: bool,
    /// Where reading stopped and why.
    pub stopped: String,
    /// Messages on channels whose schema or channel record was lost.
    pub orphan_messages: u64,
}

#[derive(Default)]
struct State {
    schemas: HashMap<u16, (String, String)>,
    /// Source channel id → (topic, schema id, offered QoS).
    channels: HashMap<u16, (String, u16, String)>,
    topics: HashMap<u16, TopicId>,
    out: Recovered,
}

impl State {
    fn record(&mut self, w: &mut BagWriter, rec: Record<'_>) -> Result<()> {
        match rec {
            Record::Schema { header, data } => {
                let text = String::from_utf8_lossy(&data).into_owned();
                self.schemas.entry(header.id).or_insert((header.name, text));
            }
            Record::Channel(c) => {
                let qos = c
                    .metadata
                    .get("offered_qos_profiles")
                    .cloned()
                    .unwrap_or_default();
                self.channels
                    .entry(c.id)
                    .or_insert((c.topic, c.schema_id, qos));
            }
            Record::Message { header, data } => {
                let Some(id) = self.topic(w, header.channel_id)? else {
                    self.out.orphan_messages += 1;
                    return Ok(());
                };
                w.write_raw_published(id, header.log_time, header.publish_time, &data)?;
                self.out.messages += 1;
            }
            _ => {}
        }
        Ok(())
    }

    /// The output topic of a source channel, registered on first use.
    fn topic(&mut self, w: &mut BagWriter, channel: u16) -> Result<Option<TopicId>> {
        if let Some(id) = self.topics.get(&channel) {
            return Ok(Some(*id));
        }
        let Some((topic, schema_id, qos)) = self.channels.get(&channel) else {
            return Ok(None);
        };
        let Some((name, text)) = self.schemas.get(schema_id) else {
            return Ok(None);
        };
        let id = w.add_topic_raw(topic, name, text, qos)?;
        self.topics.insert(channel, id);
        self.out.topics += 1;
        Ok(Some(id))
    }

    /// Records of a chunk's (decompressed) body until they end or one is cut off.
    fn chunk_records(&mut self, w: &mut BagWriter, body: &[u8]) -> Result<bool> {
        let mut pos = 0usize;
        while pos < body.len() {
            let Some(head) = body.get(pos..pos + 9) else {
                return Ok(false);
            };
            let opcode = head[0];
            let len = u64::from_le_bytes([
                head[1], head[2], head[3], head[4], head[5], head[6], head[7], head[8],
            ]);
            let end = usize::try_from(len)
                .ok()
                .and_then(|l| (pos + 9).checked_add(l))
                .filter(|e| *e <= body.len());
            let Some(end) = end else {
                return Ok(false);
            };
            let Some(rec) = body
                .get(pos + 9..end)
                .and_then(|b| mcap::parse_record(opcode, b).ok())
            else {
                return Ok(false);
            };
            self.record(w, rec)?;
            pos = end;
        }
        Ok(true)
    }
}

/// Decompresses as much of `data` as decodes (all of it for a complete chunk).
fn decompress(
    compression: &str,
    data: &[u8],
    size_hint: u64,
) -> std::result::Result<Vec<u8>, String> {
    let mut out = Vec::with_capacity(usize::try_from(size_hint.min(MAX_RECORD_BYTES)).unwrap_or(0));
    let mut read_all = |mut r: Box<dyn Read + '_>| {
        let mut buf = [0u8; 64 * 1024];
        loop {
            match r.read(&mut buf) {
                Ok(0) => return,
                Ok(n) => out.extend_from_slice(&buf[..n]),
                // A cut-off stream: keep what decoded.
                Err(_) => return,
            }
            if out.len() as u64 > MAX_RECORD_BYTES {
                return;
            }
        }
    };
    match compression {
        "" => return Ok(data.to_vec()),
        "zstd" => match zstd::stream::read::Decoder::new(data) {
            Ok(d) => read_all(Box::new(d)),
            Err(e) => return Err(format!("zstd: {e}")),
        },
        "lz4" => match lz4::Decoder::new(data) {
            Ok(d) => read_all(Box::new(d)),
            Err(e) => return Err(format!("lz4: {e}")),
        },
        other => return Err(format!("unknown chunk compression '{other}'")),
    }
    Ok(out)
}

/// The header fields of a chunk body: (uncompressed size, crc, compression, data start).
fn chunk_header(body: &[u8]) -> Option<(u64, u32, String, usize)> {
    let u64_at = |p: usize| -> Option<u64> {
        body.get(p..p + 8)
            .and_then(|b| b.try_into().ok())
            .map(u64::from_le_bytes)
    };
    let u32_at = |p: usize| -> Option<u32> {
        body.get(p..p + 4)
            .and_then(|b| b.try_into().ok())
            .map(u32::from_le_bytes)
    };
    let size = u64_at(16)?;
    let crc = u32_at(24)?;
    let n = usize::try_from(u32_at(28)?).ok()?;
    let name = std::str::from_utf8(body.get(32..32 + n)?).ok()?.to_string();
    // compressed_size (8) follows the name.
    Some((size, crc, name, 32 + n + 8))
}

/// Rebuilds `input` into a new bag at `output`.
pub fn recover(input: &Path, output: &Path) -> Result<Recovered> {
    crate::fsio::check_regular_input(input)?;
    let file = File::open(input).map_err(|e| Error::io(input, e))?;
    let size = file.metadata().map_err(|e| Error::io(input, e))?.len();
    let mut r = BufReader::with_capacity(1 << 20, file);
    let mut magic = [0u8; 8];
    r.read_exact(&mut magic)
        .map_err(|_| bag_error(input, "too short for an MCAP file (no magic bytes)"))?;
    if magic.as_slice() != mcap::MAGIC {
        return Err(bag_error(input, "not an MCAP file (bad magic bytes)"));
    }
    let mut w = BagWriter::create(output, WriterOptions::default())?;
    let mut st = State::default();
    st.out.input = input.display().to_string();
    st.out.output = output.display().to_string();
    let mut pos = 8u64;
    let stopped = loop {
        let mut head = [0u8; 9];
        if r.read_exact(&mut head).is_err() {
            break format!("end of file at byte {pos} (no footer: the file was cut off)");
        }
        let opcode = head[0];
        let len = u64::from_le_bytes([
            head[1], head[2], head[3], head[4], head[5], head[6], head[7], head[8],
        ]);
        let remaining = size.saturating_sub(pos + 9);
        let complete = len <= remaining && len <= MAX_RECORD_BYTES;
        if opcode == op::CHUNK {
            // A complete chunk, or the open one (length u64::MAX, cut off): what is there.
            let take = if complete {
                len
            } else {
                remaining.min(MAX_RECORD_BYTES)
            };
            let mut body = vec![0u8; usize::try_from(take).unwrap_or(0)];
            if r.read_exact(&mut body).is_err() {
                break format!("chunk at byte {pos}: cannot read");
            }
            let Some((usize_, crc, compression, start)) = chunk_header(&body) else {
                break format!("chunk at byte {pos}: its header is cut off");
            };
            let data = body.get(start..).unwrap_or_default();
            let inner = match decompress(&compression, data, usize_) {
                Ok(d) => d,
                Err(e) => break format!("chunk at byte {pos}: {e}"),
            };
            if complete
                && crc != 0
                && inner.len() as u64 == usize_
                && crc32fast::hash(&inner) != crc
            {
                break format!("chunk at byte {pos}: CRC mismatch (damaged)");
            }
            st.out.chunks += 1;
            let whole = st.chunk_records(&mut w, &inner)?;
            if !complete {
                break format!(
                    "chunk at byte {pos} was still open (cut off); its records were taken as far as they go"
                );
            }
            if !whole {
                break format!("chunk at byte {pos}: a record inside is damaged");
            }
            pos += 9 + len;
            continue;
        }
        if !complete {
            break format!("record 0x{opcode:02x} at byte {pos} is cut off");
        }
        let mut body = vec![0u8; usize::try_from(len).unwrap_or(0)];
        if r.read_exact(&mut body).is_err() {
            break format!("record at byte {pos}: cannot read");
        }
        if opcode == op::FOOTER {
            st.out.input_complete = true;
            break "footer: the input is complete".into();
        }
        if opcode == op::DATA_END {
            // The summary that follows repeats what the data section had.
            pos += 9 + len;
            continue;
        }
        match mcap::parse_record(opcode, &body) {
            Ok(rec) => st.record(&mut w, rec)?,
            Err(e) => break format!("record 0x{opcode:02x} at byte {pos}: {e}"),
        }
        pos += 9 + len;
    };
    st.out.stopped = stopped;
    w.finish()?;
    Ok(st.out)
}
