//! Reading rosbag2 bags: one `.mcap` or `.db3` file (either may be FILE-compressed with
//! zstd) or a rosbag2 directory (`metadata.yaml` listing split files). The sqlite3 storage
//! lives in [`super::sqlite`]; MCAP here. Messages come in log-time order through the mcap crate's indexed reader,
//! one chunk in memory at a time per file (memory does not grow with bag length); every
//! chunk's CRC is checked, so a corrupt chunk is an error naming the file, not bad data.

use super::file_compression::{self, Decompressed};
use super::metadata::Rosbag2Metadata;
use super::sqlite::{self, DbFile, DbTopic};
use super::{bag_error, MESSAGE_ENCODING, PROFILE, SCHEMA_ENCODING};
use crate::error::{Error, Result};
use crate::msgs::{decode_payload, decode_payload_into, DecodeInto, RosMessage};
use mcap::records::{op, ChunkIndex};
use mcap::sans_io::indexed_reader::{IndexedReadEvent, IndexedReader, IndexedReaderOptions};
use mcap::sans_io::summary_reader::{SummaryReadEvent, SummaryReader, SummaryReaderOptions};
use std::collections::{BTreeMap, HashMap};
use std::fs::File;
use std::io::{Read, Seek, SeekFrom};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// Chunks (compressed or not) larger than this are refused rather than allocated.
const MAX_CHUNK_BYTES: u64 = 1 << 30;

/// One channel (topic) of a bag.
#[derive(Debug, Clone, PartialEq)]
pub struct ChannelInfo {
    pub topic: String,
    /// Schema name, `pkg/msg/Type` (empty when the channel has no schema).
    pub ros_type: String,
    /// Message encoding, `cdr` for ROS 2.
    pub message_encoding: String,
    /// Schema encoding, `ros2msg` for ROS 2.
    pub schema_encoding: String,
    /// Full schema text.
    pub schema_text: String,
    /// `offered_qos_profiles` metadata (YAML text, may be empty).
    pub offered_qos_profiles: String,
    /// Why messages on this channel cannot be decoded as ROS 2 CDR, if so.
    pub problem: Option<String>,
}

/// One message, owned, with its topic and type.
#[derive(Debug, Clone, PartialEq)]
pub struct BagMessage {
    pub topic: Arc<str>,
    pub ros_type: Arc<str>,
    pub log_time_ns: u64,
    pub publish_time_ns: u64,
    pub sequence: u32,
    /// The serialized payload (CDR with encapsulation header for ROS 2 channels).
    pub data: Vec<u8>,
}

impl BagMessage {
    /// Decodes the payload as `T`, checking that the channel's type is `T`'s.
    pub fn decode<T: RosMessage>(&self) -> Result<T> {
        self.check_type::<T>()?;
        decode_payload::<T>(&self.data).map_err(|e| self.undecodable(e))
    }

    /// [`BagMessage::decode`] into `out`, reusing its strings and arrays (the value and the
    /// errors are the same; on an error `out` holds no message).
    pub fn decode_into<T: RosMessage + DecodeInto>(&self, out: &mut T) -> Result<()> {
        self.check_type::<T>()?;
        decode_payload_into(&self.data, out).map_err(|e| self.undecodable(e))
    }

    fn check_type<T: RosMessage>(&self) -> Result<()> {
        if &*self.ros_type != T::ros_type() {
            return Err(Error::NoSolution(format!(
                "topic {}: type {} is not {}",
                self.topic,
                self.ros_type,
                T::ros_type()
            )));
        }
        Ok(())
    }

    fn undecodable(&self, e: crate::msgs::CdrError) -> Error {
        Error::NoSolution(format!(
            "topic {} at {} ns: {e}",
            self.topic, self.log_time_ns
        ))
    }
}

struct Channel {
    topic: Arc<str>,
    ros_type: Arc<str>,
}

/// One open `.mcap` file and its position in log-time order.
struct McapFile {
    path: PathBuf,
    file: File,
    size: u64,
    profile: String,
    library: String,
    summary: mcap::Summary,
    channels: HashMap<u16, Channel>,
    /// Chunk indexes by the data offset the indexed reader asks for ([`plain_index`]).
    chunks_by_data_offset: HashMap<u64, ChunkIndex>,
    reader: Option<IndexedReader>,
    /// The chunk record as read from the file (reused).
    chunk_buf: Vec<u8>,
    /// The decompressed chunk (reused).
    plain_buf: Vec<u8>,
    /// zstd context, kept over chunks.
    zstd: Option<zstd::bulk::Decompressor<'static>>,
}

/// The index of `ci` as if its chunk were stored uncompressed. The indexed reader is built on
/// these and handed chunks we have decompressed (once, also for the CRC); it then only copies
/// them. Its data offsets stay unique (chunk start + a fixed header length).
fn plain_index(ci: &ChunkIndex) -> ChunkIndex {
    ChunkIndex {
        compression: String::new(),
        compressed_size: ci.uncompressed_size,
        ..ci.clone()
    }
}

/// One storage file as `bag info` describes it.
pub(crate) struct FileDetails {
    pub path: PathBuf,
    pub size: u64,
    pub storage_id: &'static str,
    pub profile: String,
    pub library: String,
    /// Per MCAP chunk (`""` = none); empty for sqlite3.
    pub chunk_compressions: Vec<String>,
    pub file_compression: Option<&'static str>,
}

/// A rosbag2 bag (MCAP or sqlite3 storage) opened for reading.
pub struct BagReader {
    root: PathBuf,
    files: Vec<StorageFile>,
    channels: Vec<ChannelInfo>,
    warnings: Vec<String>,
    rosbag2_metadata: Option<String>,
    metadata: Option<Rosbag2Metadata>,
    ros_distro: Option<String>,
    /// Payloads are zstd-compressed one by one (`compression_mode: MESSAGE`).
    message_compressed: bool,
    heads: Vec<Option<BagMessage>>,
    started: bool,
    /// A payload buffer handed back ([`BagReader::recycle`]) for the next message read.
    spare: Option<Vec<u8>>,
}

fn read_exact_at(file: &mut File, path: &Path, offset: u64, buf: &mut [u8]) -> Result<()> {
    file.seek(SeekFrom::Start(offset))
        .and_then(|_| file.read_exact(buf))
        .map_err(|e| Error::io(path, e))
}

fn mcap_err(path: &Path, what: &str, e: mcap::McapError) -> Error {
    bag_error(path, format!("{what}: {e}"))
}

/// Storage file extensions of a rosbag2 folder without `metadata.yaml`.
const STORAGE_SUFFIXES: [&str; 4] = [".mcap", ".db3", ".mcap.zstd", ".db3.zstd"];

/// Lists the storage files of a bag path: the file itself, or a directory's
/// `metadata.yaml` `relative_file_paths` (all `*.mcap`/`*.db3` files, plain or `.zstd`,
/// sorted, without one), with the parsed `metadata.yaml` if there is one.
fn bag_files(path: &Path) -> Result<(Vec<PathBuf>, Option<Rosbag2Metadata>)> {
    let meta = std::fs::metadata(path).map_err(|e| Error::io(path, e))?;
    if meta.is_file() {
        return Ok((vec![path.to_path_buf()], None));
    }
    if !meta.is_dir() {
        return Err(bag_error(
            path,
            "is not a bag: give a .mcap or .db3 file or a rosbag2 folder (this is a device, FIFO or socket)",
        ));
    }
    let yaml_path = path.join("metadata.yaml");
    if yaml_path.is_file() {
        let text = crate::fsio::read_regular(&yaml_path)?;
        let doc = Rosbag2Metadata::parse(&yaml_path, &text)?;
        let mut out = Vec::new();
        for name in &doc.relative_file_paths {
            let p = path.join(name);
            if !p.exists() {
                return Err(bag_error(&p, "listed in metadata.yaml but missing"));
            }
            crate::fsio::check_regular_input(&p)?;
            if out.iter().any(|q: &PathBuf| crate::fsio::same_file(q, &p)) {
                return Err(bag_error(
                    &yaml_path,
                    format!("relative_file_paths lists {name} twice (it would be read twice)"),
                ));
            }
            out.push(p);
        }
        if out.is_empty() {
            return Err(bag_error(&yaml_path, "relative_file_paths is empty"));
        }
        return Ok((out, Some(doc)));
    }
    let mut out: Vec<PathBuf> = std::fs::read_dir(path)
        .map_err(|e| Error::io(path, e))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| {
            let name = p.file_name().map(|n| n.to_string_lossy().into_owned());
            name.is_some_and(|n| STORAGE_SUFFIXES.iter().any(|s| n.ends_with(s)))
        })
        .collect();
    out.sort();
    // Symlinks to one file count once; a FIFO or device would block the read.
    let mut unique: Vec<PathBuf> = Vec::with_capacity(out.len());
    for p in out {
        crate::fsio::check_regular_input(&p)?;
        if !unique.iter().any(|q| crate::fsio::same_file(q, &p)) {
            unique.push(p);
        }
    }
    let out = unique;
    if out.is_empty() {
        return Err(bag_error(
            path,
            "directory has neither metadata.yaml nor .mcap/.db3 files",
        ));
    }
    Ok((out, None))
}

fn channel_problem(c: &mcap::Channel<'_>) -> Option<String> {
    let Some(schema) = &c.schema else {
        return Some("channel has no schema".into());
    };
    if c.message_encoding != MESSAGE_ENCODING {
        return Some(format!(
            "message encoding '{}' is not '{MESSAGE_ENCODING}'",
            c.message_encoding
        ));
    }
    if schema.encoding != SCHEMA_ENCODING {
        return Some(format!(
            "schema encoding '{}' is not '{SCHEMA_ENCODING}'",
            schema.encoding
        ));
    }
    let parts: Vec<&str> = schema.name.split('/').collect();
    if parts.len() != 3 || parts.iter().any(|p| p.is_empty()) {
        return Some(format!("schema name '{}' is not pkg/msg/Type", schema.name));
    }
    if std::str::from_utf8(&schema.data).is_err() {
        return Some("schema text is not UTF-8".into());
    }
    None
}

impl McapFile {
    /// Opens the MCAP file at `read` (the file itself or its decompressed copy); errors
    /// name `path`.
    fn open(read: &Path, path: &Path) -> Result<Self> {
        let mut file = File::open(read).map_err(|e| Error::io(path, e))?;
        let size = file.metadata().map_err(|e| Error::io(path, e))?.len();
        if size == 0 {
            return Err(bag_error(path, "empty file (0 bytes), not an MCAP bag"));
        }
        // Header record: magic (8), opcode (1), length (8), body.
        let mut head = vec![0u8; usize::try_from(size.min(64 * 1024)).unwrap_or(64 * 1024)];
        read_exact_at(&mut file, path, 0, &mut head)?;
        if !head.starts_with(mcap::MAGIC) {
            return Err(bag_error(path, "not an MCAP file (bad magic bytes)"));
        }
        let (profile, library) = parse_header(&head).unwrap_or_default();
        let mut tail = [0u8; 8];
        let ends_with_magic = size >= 2 * mcap::MAGIC.len() as u64
            && read_exact_at(&mut file, path, size - 8, &mut tail).is_ok()
            && tail.as_slice() == mcap::MAGIC;
        if !ends_with_magic {
            return Err(bag_error(
                path,
                "is truncated: it does not end with an MCAP footer (the recording was cut off, \
                 e.g. killed); rebuild a valid bag from what is there with \
                 `wheel-reconfig bag recover IN OUT`",
            ));
        }
        file.seek(SeekFrom::Start(0))
            .map_err(|e| Error::io(path, e))?;

        let mut sr =
            SummaryReader::new_with_options(SummaryReaderOptions::default().with_file_size(size));
        while let Some(event) = sr.next_event() {
            match event.map_err(|e| mcap_err(path, "cannot read the summary (truncated?)", e))? {
                SummaryReadEvent::ReadRequest(need) => {
                    let n = file.read(sr.insert(need)).map_err(|e| Error::io(path, e))?;
                    sr.notify_read(n);
                }
                SummaryReadEvent::SeekRequest(to) => {
                    let pos = file.seek(to).map_err(|_| {
                        bag_error(
                            path,
                            format!(
                                "the footer or summary points outside the file ({to:?} in a file \
                                 of {size} bytes): corrupt; try `wheel-reconfig bag recover IN OUT`"
                            ),
                        )
                    })?;
                    sr.notify_seeked(pos);
                }
            }
        }
        let summary = sr.finish().ok_or_else(|| {
            bag_error(
                path,
                "no summary section: the bag is unindexed or was not closed (reindex it with `mcap recover`)",
            )
        })?;
        let mut channels = HashMap::new();
        for (id, c) in &summary.channels {
            let ros_type = c
                .schema
                .as_ref()
                .map(|s| s.name.clone())
                .unwrap_or_default();
            channels.insert(
                *id,
                Channel {
                    topic: Arc::from(c.topic.as_str()),
                    ros_type: Arc::from(ros_type.as_str()),
                },
            );
        }
        let mut chunks_by_data_offset = HashMap::new();
        for ci in &summary.chunk_indexes {
            ci.compressed_data_offset()
                .map_err(|e| mcap_err(path, "bad chunk index", e))?;
            let off = plain_index(ci)
                .compressed_data_offset()
                .map_err(|e| mcap_err(path, "bad chunk index", e))?;
            chunks_by_data_offset.insert(off, ci.clone());
        }
        Ok(McapFile {
            path: path.to_path_buf(),
            file,
            size,
            profile,
            library,
            summary,
            channels,
            chunks_by_data_offset,
            reader: None,
            chunk_buf: Vec::new(),
            plain_buf: Vec::new(),
            zstd: None,
        })
    }

    /// The text of the `rosbag2` metadata record, if the file has one.
    fn rosbag2_metadata(&mut self) -> Result<Option<String>> {
        let Some(idx) = self
            .summary
            .metadata_indexes
            .iter()
            .find(|m| m.name == super::ROSBAG2_METADATA)
            .cloned()
        else {
            return Ok(None);
        };
        if idx.offset.saturating_add(idx.length) > self.size || idx.length < 9 {
            return Err(bag_error(
                &self.path,
                "metadata index points past the end of the file",
            ));
        }
        let mut buf = vec![0u8; usize::try_from(idx.length).unwrap_or(0)];
        read_exact_at(&mut self.file, &self.path, idx.offset, &mut buf)?;
        let body = buf.get(9..).unwrap_or_default();
        match mcap::read::parse_record(op::METADATA, body) {
            Ok(mcap::records::Record::Metadata(m)) => {
                Ok(m.metadata.get("serialized_metadata").cloned())
            }
            Ok(_) => Ok(None),
            Err(e) => Err(mcap_err(&self.path, "bad rosbag2 metadata record", e)),
        }
    }

    /// Reads, CRC-checks and hands the chunk whose compressed data starts at `offset` to the
    /// indexed reader.
    fn load_chunk(&mut self, offset: u64) -> Result<()> {
        let path = self.path.clone();
        let ci = self
            .chunks_by_data_offset
            .get(&offset)
            .cloned()
            .ok_or_else(|| bag_error(&path, format!("no chunk index for offset {offset}")))?;
        let end = ci.chunk_start_offset.saturating_add(ci.chunk_length);
        if end > self.size {
            return Err(bag_error(
                &path,
                format!(
                    "chunk at byte {} runs past the end of the file ({} > {} bytes): truncated",
                    ci.chunk_start_offset, end, self.size
                ),
            ));
        }
        if ci.chunk_length > MAX_CHUNK_BYTES || ci.uncompressed_size > MAX_CHUNK_BYTES {
            return Err(bag_error(
                &path,
                format!("chunk at byte {} is too large", ci.chunk_start_offset),
            ));
        }
        let len = usize::try_from(ci.chunk_length).unwrap_or(0);
        self.chunk_buf.resize(len, 0);
        read_exact_at(
            &mut self.file,
            &path,
            ci.chunk_start_offset,
            &mut self.chunk_buf,
        )?;
        let corrupt = |m: String| {
            bag_error(
                &path,
                format!("corrupt chunk at byte {}: {m}", ci.chunk_start_offset),
            )
        };
        if self.chunk_buf.first() != Some(&op::CHUNK) {
            return Err(corrupt("not a chunk record".into()));
        }
        let body = self.chunk_buf.get(9..).unwrap_or_default();
        let (header, data) = match mcap::read::parse_record(op::CHUNK, body) {
            Ok(mcap::records::Record::Chunk { header, data }) => (header, data),
            Ok(_) => return Err(corrupt("not a chunk record".into())),
            Err(e) => return Err(corrupt(e.to_string())),
        };
        // The indexed reader trusts the chunk index: it must agree with the chunk record.
        let consistent = header.compression == ci.compression
            && header.uncompressed_size == ci.uncompressed_size
            && data.len() as u64 == ci.compressed_size
            && (!ci.compression.is_empty() || ci.compressed_size == ci.uncompressed_size);
        if !consistent {
            return Err(corrupt(
                "chunk record does not match its chunk index".into(),
            ));
        }
        // Decompressed once: for the CRC and for the indexed reader.
        let raw: &[u8] = match header.compression.as_str() {
            "" => &data,
            other => {
                decompress_into(
                    other,
                    &data,
                    header.uncompressed_size,
                    &mut self.zstd,
                    &mut self.plain_buf,
                )
                .map_err(corrupt)?;
                &self.plain_buf
            }
        };
        if header.uncompressed_crc != 0 {
            let crc = crc32fast::hash(raw);
            if crc != header.uncompressed_crc {
                return Err(corrupt(format!(
                    "CRC {crc:08x} does not match the recorded {:08x}",
                    header.uncompressed_crc
                )));
            }
        }
        let reader = self
            .reader
            .as_mut()
            .ok_or_else(|| bag_error(&path, "reader not started"))?;
        reader
            .insert_chunk_record_data(offset, raw)
            .map_err(|e| corrupt(e.to_string()))
    }

    fn start(&mut self) -> Result<()> {
        let opts = IndexedReaderOptions::new().with_record_length_limit(MAX_CHUNK_BYTES as usize);
        let plain = mcap::Summary {
            chunk_indexes: self.summary.chunk_indexes.iter().map(plain_index).collect(),
            ..Default::default()
        };
        let reader = IndexedReader::new_with_options(&plain, opts)
            .map_err(|e| mcap_err(&self.path, "cannot index the bag", e))?;
        self.reader = Some(reader);
        Ok(())
    }

    /// The next message of this file in log-time order (its payload in `spare`'s buffer,
    /// if there is one).
    fn next_message(&mut self, spare: &mut Option<Vec<u8>>) -> Result<Option<BagMessage>> {
        enum Step {
            Load(u64),
            Message(mcap::records::MessageHeader, Vec<u8>),
        }
        loop {
            let reader = self
                .reader
                .as_mut()
                .ok_or_else(|| bag_error(&self.path, "reader not started"))?;
            let step = match reader.next_event() {
                None => return Ok(None),
                Some(Err(e)) => return Err(mcap_err(&self.path, "cannot read messages", e)),
                Some(Ok(IndexedReadEvent::ReadChunkRequest { offset, .. })) => Step::Load(offset),
                Some(Ok(IndexedReadEvent::Message { header, data })) => {
                    let mut buf = spare.take().unwrap_or_default();
                    buf.clear();
                    buf.extend_from_slice(data);
                    Step::Message(header, buf)
                }
            };
            match step {
                Step::Load(offset) => self.load_chunk(offset)?,
                Step::Message(header, data) => {
                    let Some(ch) = self.channels.get(&header.channel_id) else {
                        return Err(bag_error(
                            &self.path,
                            format!(
                                "message at {} ns on channel {} that the summary does not list",
                                header.log_time, header.channel_id
                            ),
                        ));
                    };
                    return Ok(Some(BagMessage {
                        topic: ch.topic.clone(),
                        ros_type: ch.ros_type.clone(),
                        log_time_ns: header.log_time,
                        publish_time_ns: header.publish_time,
                        sequence: header.sequence,
                        data,
                    }));
                }
            }
        }
    }
}

/// Decompresses a chunk body (zstd or lz4) of exactly `size` bytes into `out` (reused, as is
/// the zstd context), without trusting anything inside it.
fn decompress_into(
    compression: &str,
    data: &[u8],
    size: u64,
    zstd_ctx: &mut Option<zstd::bulk::Decompressor<'static>>,
    out: &mut Vec<u8>,
) -> std::result::Result<(), String> {
    let size = usize::try_from(size).map_err(|_| "uncompressed size too large".to_string())?;
    out.clear();
    match compression {
        "zstd" => {
            let ctx = match zstd_ctx {
                Some(c) => c,
                None => zstd_ctx
                    .insert(zstd::bulk::Decompressor::new().map_err(|e| format!("zstd: {e}"))?),
            };
            out.reserve_exact(size);
            // Writes at most `out`'s capacity: a frame larger than the header says fails.
            ctx.decompress_to_buffer(data, out)
                .map_err(|e| format!("zstd: {e}"))?;
        }
        "lz4" => {
            let mut dec = lz4::Decoder::new(data).map_err(|e| format!("lz4: {e}"))?;
            out.reserve_exact(size);
            (&mut dec)
                .take(size as u64 + 1)
                .read_to_end(out)
                .map_err(|e| format!("lz4: {e}"))?;
        }
        other => return Err(format!("unsupported compression '{other}'")),
    };
    if out.len() != size {
        return Err(format!(
            "decompressed to {} bytes, header says {size}",
            out.len()
        ));
    }
    Ok(())
}

/// One zstd-compressed payload, at most [`MAX_CHUNK_BYTES`] once decompressed.
fn unzstd_message(data: &[u8]) -> std::io::Result<Vec<u8>> {
    let mut out = Vec::new();
    zstd::stream::read::Decoder::new(data)?
        .take(MAX_CHUNK_BYTES + 1)
        .read_to_end(&mut out)?;
    if out.len() as u64 > MAX_CHUNK_BYTES {
        return Err(std::io::Error::new(
            std::io::ErrorKind::InvalidData,
            "decompresses to more than 1 GiB",
        ));
    }
    Ok(out)
}

/// Profile and library of the MCAP header record at the start of `head`.
fn parse_header(head: &[u8]) -> Option<(String, String)> {
    let rest = head.get(mcap::MAGIC.len()..)?;
    let (&opcode, rest) = rest.split_first()?;
    if opcode != op::HEADER {
        return None;
    }
    let (len, rest) = rest.split_first_chunk::<8>()?;
    let len = usize::try_from(u64::from_le_bytes(*len)).ok()?;
    match mcap::read::parse_record(op::HEADER, rest.get(..len)?) {
        Ok(mcap::records::Record::Header(h)) => Some((h.profile, h.library)),
        _ => None,
    }
}

/// The storage of one file of a bag.
enum Storage {
    Mcap(Box<McapFile>),
    Sqlite(Box<DbFile>),
}

/// One storage file of a bag: what it is on disk and how it is read.
struct StorageFile {
    /// The file as listed (e.g. `bag_0.db3.zstd`).
    path: PathBuf,
    /// Its size on disk.
    size: u64,
    /// `mcap` or `sqlite3`.
    storage_id: &'static str,
    /// `zstd` when the file was FILE-compressed.
    file_compression: Option<&'static str>,
    storage: Storage,
    /// The decompressed copy read instead of `path`, removed with the reader.
    _decompressed: Option<Decompressed>,
}

impl StorageFile {
    /// Opens `path`, recognising MCAP, SQLite and zstd-compressed (either) by their first bytes.
    fn open(path: &Path) -> Result<Self> {
        let size = std::fs::metadata(path)
            .map_err(|e| Error::io(path, e))?
            .len();
        if size == 0 {
            return Err(bag_error(path, "empty file (0 bytes), not a bag"));
        }
        let (decompressed, file_compression) =
            if file_compression::starts_with(path, file_compression::ZSTD_MAGIC)? {
                (Some(file_compression::decompress(path)?), Some("zstd"))
            } else {
                (None, None)
            };
        let read = decompressed
            .as_ref()
            .map_or(path, |d| d.temp.as_ref() as &Path);
        let (storage, storage_id) = if file_compression::starts_with(read, sqlite::MAGIC)? {
            (
                Storage::Sqlite(Box::new(DbFile::open_as(read, path)?)),
                "sqlite3",
            )
        } else {
            (Storage::Mcap(Box::new(McapFile::open(read, path)?)), "mcap")
        };
        Ok(StorageFile {
            path: path.to_path_buf(),
            size,
            storage_id,
            file_compression,
            storage,
            _decompressed: decompressed,
        })
    }

    fn next_message(&mut self, spare: &mut Option<Vec<u8>>) -> Result<Option<BagMessage>> {
        match &mut self.storage {
            Storage::Mcap(f) => f.next_message(spare),
            Storage::Sqlite(f) => f.next_message(),
        }
    }

    fn start(&mut self) -> Result<()> {
        match &mut self.storage {
            Storage::Mcap(f) => f.start(),
            Storage::Sqlite(_) => Ok(()),
        }
    }
}

fn db_channel(t: &DbTopic) -> ChannelInfo {
    let problem = if t.serialization_format != MESSAGE_ENCODING {
        Some(format!(
            "serialization format '{}' is not '{MESSAGE_ENCODING}'",
            t.serialization_format
        ))
    } else {
        let parts: Vec<&str> = t.ros_type.split('/').collect();
        (parts.len() != 3 || parts.iter().any(|p| p.is_empty()))
            .then(|| format!("type '{}' is not pkg/msg/Type", t.ros_type))
    };
    ChannelInfo {
        topic: t.name.clone(),
        ros_type: t.ros_type.clone(),
        message_encoding: t.serialization_format.clone(),
        schema_encoding: if t.schema_text.is_some() {
            SCHEMA_ENCODING.into()
        } else {
            String::new()
        },
        schema_text: t.schema_text.clone().unwrap_or_default(),
        offered_qos_profiles: t.offered_qos_profiles.clone(),
        problem,
    }
}

impl BagReader {
    /// Opens a bag: a `.mcap` or `.db3` file (plain or FILE-compressed with zstd), or a
    /// rosbag2 bag directory of split files. Every MCAP file must have a valid summary
    /// (footer, channels, chunk indexes); channels that are not ROS 2 CDR are reported in
    /// [`BagReader::warnings`] and their messages are still yielded as raw bytes.
    pub fn open(path: impl AsRef<Path>) -> Result<Self> {
        let path = path.as_ref();
        let (paths, metadata) = bag_files(path)?;
        let mut files = Vec::new();
        for p in paths {
            files.push(StorageFile::open(&p)?);
        }
        let mut warnings = Vec::new();
        let mut by_topic: BTreeMap<String, ChannelInfo> = BTreeMap::new();
        let mut rosbag2_metadata = None;
        let mut ros_distro = metadata.as_ref().and_then(|m| m.ros_distro.clone());
        for sf in &mut files {
            let f = match &mut sf.storage {
                Storage::Mcap(f) => f,
                Storage::Sqlite(db) => {
                    if rosbag2_metadata.is_none() {
                        rosbag2_metadata = db.metadata.clone();
                    }
                    if ros_distro.is_none() {
                        ros_distro = db.ros_distro.clone();
                    }
                    for (_, t) in &db.topics {
                        if by_topic.contains_key(&t.name) {
                            continue;
                        }
                        let c = db_channel(t);
                        if let Some(p) = &c.problem {
                            warnings.push(format!(
                                "topic {}: {p}; its messages cannot be decoded",
                                t.name
                            ));
                        }
                        by_topic.insert(t.name.clone(), c);
                    }
                    continue;
                }
            };
            if f.profile != PROFILE {
                warnings.push(format!(
                    "{}: MCAP profile is '{}', not '{PROFILE}'",
                    f.path.display(),
                    f.profile
                ));
            }
            if rosbag2_metadata.is_none() {
                rosbag2_metadata = f.rosbag2_metadata()?;
            }
            let mut ids: Vec<_> = f.summary.channels.keys().copied().collect();
            ids.sort_unstable();
            for id in ids {
                let Some(c) = f.summary.channels.get(&id) else {
                    continue;
                };
                if by_topic.contains_key(&c.topic) {
                    continue;
                }
                let problem = channel_problem(c);
                if let Some(p) = &problem {
                    warnings.push(format!(
                        "topic {}: {p}; its messages cannot be decoded",
                        c.topic
                    ));
                }
                let schema = c.schema.as_deref();
                by_topic.insert(
                    c.topic.clone(),
                    ChannelInfo {
                        topic: c.topic.clone(),
                        ros_type: schema.map(|s| s.name.clone()).unwrap_or_default(),
                        message_encoding: c.message_encoding.clone(),
                        schema_encoding: schema.map(|s| s.encoding.clone()).unwrap_or_default(),
                        schema_text: schema
                            .map(|s| String::from_utf8_lossy(&s.data).into_owned())
                            .unwrap_or_default(),
                        offered_qos_profiles: c
                            .metadata
                            .get("offered_qos_profiles")
                            .cloned()
                            .unwrap_or_default(),
                        problem,
                    },
                );
            }
        }
        if ros_distro.is_none() {
            ros_distro = rosbag2_metadata
                .as_deref()
                .and_then(|t| Rosbag2Metadata::parse(path, t).ok())
                .and_then(|m| m.ros_distro);
        }
        // rosbag2 MESSAGE compression: each payload is one zstd frame.
        let message_compressed = metadata
            .as_ref()
            .is_some_and(|m| m.compression_mode.eq_ignore_ascii_case("message"));
        if let Some(m) = metadata.as_ref().filter(|_| message_compressed) {
            if !m.compression_format.eq_ignore_ascii_case("zstd") {
                return Err(bag_error(
                    path,
                    format!(
                        "metadata.yaml: compression_format '{}' is not supported (zstd is)",
                        m.compression_format
                    ),
                ));
            }
        }
        let n = files.len();
        Ok(BagReader {
            root: path.to_path_buf(),
            files,
            channels: by_topic.into_values().collect(),
            warnings,
            rosbag2_metadata,
            metadata,
            ros_distro: ros_distro.filter(|d| !d.is_empty()),
            message_compressed,
            heads: vec![None; n],
            spare: None,
            started: false,
        })
    }

    /// The path the bag was opened from.
    pub fn path(&self) -> &Path {
        &self.root
    }

    /// The storage files, in bag order.
    pub fn files(&self) -> Vec<&Path> {
        self.files.iter().map(|f| f.path.as_path()).collect()
    }

    /// Per file: path, size, storage, MCAP header and compression.
    pub(crate) fn file_details(&self) -> Vec<FileDetails> {
        self.files
            .iter()
            .map(|f| {
                let (profile, library, chunks) = match &f.storage {
                    Storage::Mcap(m) => (
                        m.profile.clone(),
                        m.library.clone(),
                        m.summary
                            .chunk_indexes
                            .iter()
                            .map(|c| c.compression.clone())
                            .collect(),
                    ),
                    Storage::Sqlite(_) => (String::new(), String::new(), Vec::new()),
                };
                FileDetails {
                    path: f.path.clone(),
                    size: f.size,
                    storage_id: f.storage_id,
                    profile,
                    library,
                    chunk_compressions: chunks,
                    file_compression: f.file_compression,
                }
            })
            .collect()
    }

    /// The bag folder's parsed `metadata.yaml`, if it has one.
    pub fn metadata(&self) -> Option<&Rosbag2Metadata> {
        self.metadata.as_ref()
    }

    /// The ROS distribution that recorded the bag (metadata.yaml, the MCAP `rosbag2`
    /// record or the sqlite `schema` table), if recorded.
    pub fn ros_distro(&self) -> Option<&str> {
        self.ros_distro.as_deref()
    }

    /// Channels by topic name (sorted), merged over the files.
    pub fn channels(&self) -> &[ChannelInfo] {
        &self.channels
    }

    /// The channel of `topic`, if the bag has it.
    pub fn channel(&self, topic: &str) -> Option<&ChannelInfo> {
        self.channels.iter().find(|c| c.topic == topic)
    }

    /// Non-fatal problems found while opening (non-ROS-2 channels, profile).
    pub fn warnings(&self) -> &[String] {
        &self.warnings
    }

    /// The `serialized_metadata` YAML of the first file's `rosbag2` metadata record.
    pub fn rosbag2_metadata(&self) -> Option<&str> {
        self.rosbag2_metadata.as_deref()
    }

    /// The next message over all files in log-time order (ties: earlier file first), or
    /// `None` at the end. Errors name the file (truncated or corrupt chunk).
    pub fn next_message(&mut self) -> Result<Option<BagMessage>> {
        if !self.started {
            for (f, head) in self.files.iter_mut().zip(self.heads.iter_mut()) {
                f.start()?;
                *head = f.next_message(&mut self.spare)?;
            }
            self.started = true;
        }
        let mut best: Option<(usize, u64)> = None;
        for (i, h) in self.heads.iter().enumerate() {
            if let Some(m) = h {
                if best.is_none_or(|(_, t)| m.log_time_ns < t) {
                    best = Some((i, m.log_time_ns));
                }
            }
        }
        let Some((i, _)) = best else {
            return Ok(None);
        };
        let (Some(file), Some(head)) = (self.files.get_mut(i), self.heads.get_mut(i)) else {
            return Ok(None);
        };
        let next = file.next_message(&mut self.spare)?;
        let m = std::mem::replace(head, next);
        match m {
            Some(mut m) if self.message_compressed => {
                m.data = unzstd_message(&m.data).map_err(|e| {
                    bag_error(
                        &self.root,
                        format!(
                            "topic {} at {} ns: message-compressed payload: {e}",
                            m.topic, m.log_time_ns
                        ),
                    )
                })?;
                Ok(Some(m))
            }
            other => Ok(other),
        }
    }

    /// Hands a message read back: its payload buffer holds the next message read, so a
    /// caller that recycles each message reads without allocating one per message.
    pub fn recycle(&mut self, m: BagMessage) {
        self.spare = Some(m.data);
    }

    /// Iterates over all messages in log-time order; stops after the first error.
    pub fn messages(&mut self) -> Messages<'_> {
        Messages {
            reader: self,
            failed: false,
        }
    }
}

/// Iterator over a bag's messages in log-time order.
pub struct Messages<'a> {
    reader: &'a mut BagReader,
    failed: bool,
}

impl Iterator for Messages<'_> {
    type Item = Result<BagMessage>;

    fn next(&mut self) -> Option<Self::Item> {
        if self.failed {
            return None;
        }
        match self.reader.next_message() {
            Ok(m) => m.map(Ok),
            Err(e) => {
                self.failed = true;
                Some(Err(e))
            }
        }
    }
}
