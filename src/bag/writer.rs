//! Writing rosbag2 MCAP: profile `ros2`, schemas `pkg/msg/Type` in `ros2msg` with their
//! dependencies, `cdr` messages, `offered_qos_profiles` channel metadata, zstd chunks,
//! statistics + indexes + summary and the `rosbag2` metadata record. Output goes to a
//! temporary file that is renamed on [`BagWriter::finish`], so a bag is complete or absent
//! (a device or FIFO target is written through instead); chunks close by size and by log
//! time ([`WriterOptions::chunk_duration_ns`]), so a killed writer leaves recoverable chunks;
//! the bytes depend only on what was written (no wall clock, fixed record order).

use super::{bag_error, QosProfile, MESSAGE_ENCODING, PROFILE, ROSBAG2_METADATA, SCHEMA_ENCODING};
use crate::error::{Error, Result};
use crate::msgs::{encode_payload_into, RosMessage};
use mcap::records::{op, MessageHeader, Metadata};
use std::collections::BTreeMap;
use std::fs::File;
use std::io::{BufWriter, Read, Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};

/// Chunk compression and size of a bag being written.
#[derive(Debug, Clone)]
pub struct WriterOptions {
    /// `None` for uncompressed chunks; zstd by default.
    pub compression: Option<mcap::Compression>,
    /// Target uncompressed chunk size in bytes.
    pub chunk_size: u64,
    /// `ros_distro` recorded in the `rosbag2` metadata record and `metadata.yaml` (by
    /// default the distribution this build was compiled for, the `jazzy`/`humble` feature).
    pub ros_distro: String,
    /// A chunk is also closed once it spans this much log time, so a killed recording loses
    /// at most about this much (`bag recover` takes every closed chunk); `None`: by size only.
    pub chunk_duration_ns: Option<u64>,
}

impl Default for WriterOptions {
    fn default() -> Self {
        WriterOptions {
            compression: Some(mcap::Compression::Zstd),
            chunk_size: 768 * 1024,
            ros_distro: ros2_client::COMPILED_ROS_DISTRO.as_str().into(),
            chunk_duration_ns: Some(1_000_000_000),
        }
    }
}

/// A message that cannot be encoded, in the bag `path`.
pub(super) fn encode_error<T: RosMessage>(path: &Path, e: crate::msgs::CdrError) -> Error {
    bag_error(path, format!("cannot encode {}: {e}", T::ros_type()))
}

/// A topic registered with [`BagWriter::add_topic`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct TopicId(pub(crate) u16);

struct Topic {
    name: String,
    ros_type: String,
    qos: String,
    count: u64,
    sequence: u32,
}

/// A rosbag2 MCAP file being written.
pub struct BagWriter {
    path: PathBuf,
    temp: tempfile::TempPath,
    writer: mcap::Writer<BufWriter<File>>,
    options: WriterOptions,
    topics: BTreeMap<u16, Topic>,
    time_range: Option<(u64, u64)>,
    /// Log time of the first message of the open chunk.
    chunk_start_ns: Option<u64>,
    /// The bag folder when written by [`BagWriter::create_folder`] (gets `metadata.yaml`).
    folder: Option<PathBuf>,
    /// Reused CDR buffer of [`BagWriter::write`] (no allocation per message).
    scratch: Vec<u8>,
}

fn werr(path: &Path, e: mcap::McapError) -> Error {
    bag_error(path, format!("cannot write bag: {e}"))
}

impl BagWriter {
    /// Starts a bag that will appear at `path` (a `.mcap` file) when finished.
    pub fn create(path: impl AsRef<Path>, options: WriterOptions) -> Result<Self> {
        let path = path.as_ref().to_path_buf();
        if path.is_dir() {
            return Err(bag_error(
                &path,
                "is a directory; give the output bag a file name",
            ));
        }
        let dir = match path.parent() {
            Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
            _ => PathBuf::from("."),
        };
        let temp = tempfile::Builder::new()
            .prefix(".wheel-reconfig-bag")
            .suffix(".mcap.part")
            .tempfile_in(&dir)
            .map_err(|e| Error::io(&dir, e))?;
        let file = temp
            .as_file()
            .try_clone()
            .map_err(|e| Error::io(&path, e))?;
        let temp = temp.into_temp_path();
        crate::fsio::register_temp(&temp);
        let writer = mcap::WriteOptions::new()
            .profile(PROFILE)
            .library(concat!("wheel-reconfig ", env!("CARGO_PKG_VERSION")))
            .compression(options.compression)
            .chunk_size(Some(options.chunk_size))
            .compression_threads(0)
            .create(BufWriter::new(file))
            .map_err(|e| werr(&path, e))?;
        Ok(BagWriter {
            path,
            temp,
            writer,
            options,
            topics: BTreeMap::new(),
            time_range: None,
            chunk_start_ns: None,
            folder: None,
            scratch: Vec::new(),
        })
    }

    /// The bag's final path (where [`BagWriter::finish`] puts it).
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Starts a rosbag2 bag folder `dir` (created; it must not exist or be empty): one file
    /// `<dir name>_0.mcap` and, on [`BagWriter::finish`], a version-9 `metadata.yaml` (what
    /// Jazzy writes), so rosbag2 and other readers open the folder.
    pub fn create_folder(dir: impl AsRef<Path>, options: WriterOptions) -> Result<Self> {
        let dir = dir.as_ref();
        if dir.exists() {
            let empty = std::fs::read_dir(dir)
                .map_err(|e| Error::io(dir, e))?
                .next()
                .is_none();
            if !dir.is_dir() || !empty {
                return Err(bag_error(
                    dir,
                    "exists and is not an empty folder; give a new folder for the bag",
                ));
            }
        } else {
            std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
        }
        let name = dir
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_else(|| "bag".into());
        let mut w = Self::create(dir.join(format!("{name}_0.mcap")), options)?;
        w.folder = Some(dir.to_path_buf());
        Ok(w)
    }

    /// Registers `topic` of type `ros_type` (`pkg/msg/Type`) with its full `ros2msg` schema
    /// text and offered QoS.
    pub fn add_topic(
        &mut self,
        topic: &str,
        ros_type: &str,
        schema_text: &str,
        qos: &[QosProfile],
    ) -> Result<TopicId> {
        self.add_topic_raw(topic, ros_type, schema_text, &QosProfile::to_yaml(qos))
    }

    /// Like [`BagWriter::add_topic`], with `offered_qos_profiles` YAML text as found in
    /// another bag (for passing channels through unchanged).
    pub fn add_topic_raw(
        &mut self,
        topic: &str,
        ros_type: &str,
        schema_text: &str,
        offered_qos_profiles: &str,
    ) -> Result<TopicId> {
        if self.topics.values().any(|t| t.name == topic) {
            return Err(bag_error(&self.path, format!("topic {topic} added twice")));
        }
        let schema = self
            .writer
            .add_schema(ros_type, SCHEMA_ENCODING, schema_text.as_bytes())
            .map_err(|e| werr(&self.path, e))?;
        let mut meta = BTreeMap::new();
        meta.insert(
            "offered_qos_profiles".to_string(),
            offered_qos_profiles.to_string(),
        );
        let id = self
            .writer
            .add_channel(schema, topic, MESSAGE_ENCODING, &meta)
            .map_err(|e| werr(&self.path, e))?;
        self.topics.insert(
            id,
            Topic {
                name: topic.into(),
                ros_type: ros_type.into(),
                qos: offered_qos_profiles.into(),
                count: 0,
                sequence: 0,
            },
        );
        Ok(TopicId(id))
    }

    /// Registers `topic` for messages of type `T`.
    pub fn add_topic_for<T: RosMessage>(
        &mut self,
        topic: &str,
        qos: &[QosProfile],
    ) -> Result<TopicId> {
        self.add_topic(topic, T::ros_type(), &T::schema_text(), qos)
    }

    /// Writes one serialized payload (CDR with encapsulation header) at `log_time_ns`.
    pub fn write_raw(&mut self, topic: TopicId, log_time_ns: u64, data: &[u8]) -> Result<()> {
        self.write_raw_published(topic, log_time_ns, log_time_ns, data)
    }

    /// Like [`BagWriter::write_raw`], keeping a recorded publish time (for pass-through).
    pub fn write_raw_published(
        &mut self,
        topic: TopicId,
        log_time_ns: u64,
        publish_time_ns: u64,
        data: &[u8],
    ) -> Result<()> {
        let Some(t) = self.topics.get_mut(&topic.0) else {
            return Err(bag_error(
                &self.path,
                format!("unknown topic id {}", topic.0),
            ));
        };
        t.count += 1;
        t.sequence = t.sequence.wrapping_add(1);
        let header = MessageHeader {
            channel_id: topic.0,
            sequence: t.sequence,
            log_time: log_time_ns,
            publish_time: publish_time_ns,
        };
        self.time_range = Some(match self.time_range {
            None => (log_time_ns, log_time_ns),
            Some((a, b)) => (a.min(log_time_ns), b.max(log_time_ns)),
        });
        if let Some(span) = self.options.chunk_duration_ns {
            match self.chunk_start_ns {
                Some(t0) if log_time_ns.abs_diff(t0) >= span => {
                    self.writer.flush().map_err(|e| werr(&self.path, e))?;
                    self.chunk_start_ns = Some(log_time_ns);
                }
                None => self.chunk_start_ns = Some(log_time_ns),
                _ => {}
            }
        }
        self.writer
            .write_to_known_channel(&header, data)
            .map_err(|e| werr(&self.path, e))
    }

    /// Encodes `msg` as CDR and writes it at `log_time_ns`.
    pub fn write<T: RosMessage>(
        &mut self,
        topic: TopicId,
        log_time_ns: u64,
        msg: &T,
    ) -> Result<()> {
        let mut data = std::mem::take(&mut self.scratch);
        let written = encode_payload_into(msg, &mut data)
            .map_err(|e| encode_error::<T>(&self.path, e))
            .and_then(|()| self.write_raw(topic, log_time_ns, &data));
        self.scratch = data;
        written
    }

    /// The rosbag2 `metadata.yaml` content (version 9: `offered_qos_profiles` as a list
    /// with string enums, `type_description_hash`, `ros_distro`) describing what was written.
    fn rosbag2_yaml(&self) -> String {
        let (start, end) = self.time_range.unwrap_or((0, 0));
        let count: u64 = self.topics.values().map(|t| t.count).sum();
        let file = self
            .path
            .file_name()
            .map(|f| f.to_string_lossy().into_owned())
            .unwrap_or_default();
        let topics: Vec<serde_yaml::Value> = self
            .topics
            .values()
            .map(|t| {
                let mut v = serde_yaml::to_value(serde_json::json!({
                    "topic_metadata": {
                        "name": t.name,
                        "type": t.ros_type,
                        "serialization_format": MESSAGE_ENCODING,
                        "offered_qos_profiles": [],
                        "type_description_hash": "",
                    },
                    "message_count": t.count,
                }))
                .unwrap_or(serde_yaml::Value::Null);
                if let Some(m) = v.get_mut("topic_metadata").and_then(|m| m.as_mapping_mut()) {
                    m.insert("offered_qos_profiles".into(), qos_list(&t.qos));
                }
                v
            })
            .collect();
        let doc = serde_json::json!({
            "version": super::metadata::METADATA_VERSION,
            "storage_identifier": "mcap",
            "duration": {"nanoseconds": end - start},
            "starting_time": {"nanoseconds_since_epoch": start},
            "message_count": count,
            "compression_format": "",
            "compression_mode": "",
            "relative_file_paths": [file],
            "files": [{
                "path": file,
                "starting_time": {"nanoseconds_since_epoch": start},
                "duration": {"nanoseconds": end - start},
                "message_count": count,
            }],
            "custom_data": null,
            "ros_distro": self.options.ros_distro,
        });
        let mut doc = serde_yaml::to_value(doc).unwrap_or(serde_yaml::Value::Null);
        if let Some(m) = doc.as_mapping_mut() {
            m.insert(
                "topics_with_message_count".into(),
                serde_yaml::Value::Sequence(topics),
            );
        }
        serde_yaml::to_string(&doc).unwrap_or_default()
    }

    /// Writes the metadata record, summary and footer, then renames the file into place.
    /// A folder bag ([`BagWriter::create_folder`]) also gets its `metadata.yaml`; the folder
    /// is returned then.
    pub fn finish(mut self) -> Result<PathBuf> {
        let yaml = self.rosbag2_yaml();
        let mut meta = BTreeMap::new();
        meta.insert("serialized_metadata".to_string(), yaml.clone());
        meta.insert("ros_distro".to_string(), self.options.ros_distro.clone());
        self.writer
            .write_metadata(&Metadata {
                name: ROSBAG2_METADATA.into(),
                metadata: meta,
            })
            .map_err(|e| werr(&self.path, e))?;
        self.writer.finish().map_err(|e| werr(&self.path, e))?;
        let file = self
            .writer
            .into_inner()
            .into_inner()
            .map_err(|e| Error::io(&self.path, e.into_error()))?;
        let mut file = file;
        sort_summary_records(&mut file).map_err(|e| Error::io(&self.path, e))?;
        // Temp files are created 0600; a bag is an ordinary readable file.
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            file.set_permissions(std::fs::Permissions::from_mode(0o644))
                .map_err(|e| Error::io(&self.path, e))?;
        }
        file.sync_all().map_err(|e| Error::io(&self.path, e))?;
        drop(file);
        crate::fsio::unregister_temp(&self.temp);
        if crate::fsio::is_special(&self.path) {
            // A device or FIFO is written through, never replaced.
            crate::fsio::copy_through(&self.temp, &self.path)?;
            return Ok(self.path);
        }
        self.temp
            .persist(&self.path)
            .map_err(|e| Error::io(&self.path, e.error))?;
        if let Some(dir) = self.folder {
            let doc = format!(
                "rosbag2_bagfile_information:\n{}",
                yaml.lines().map(|l| format!("  {l}\n")).collect::<String>()
            );
            let target = dir.join("metadata.yaml");
            crate::fsio::write_output(&target, doc.as_bytes())?;
            return Ok(dir);
        }
        Ok(self.path)
    }
}

/// The version-9 `offered_qos_profiles` list for profile text as stored in channel
/// metadata: integer enums are named; text that already has names is kept; other text
/// gives an empty list.
fn qos_list(text: &str) -> serde_yaml::Value {
    if let Ok(profiles) = serde_yaml::from_str::<Vec<QosProfile>>(text) {
        return super::metadata::qos_v9(&profiles);
    }
    match serde_yaml::from_str::<serde_yaml::Value>(text) {
        Ok(v @ serde_yaml::Value::Sequence(_)) => v,
        _ => serde_yaml::Value::Sequence(Vec::new()),
    }
}

/// The mcap crate writes summary Schema and Channel records in hash-map order; this sorts
/// each run of them by id (same bytes, permuted within their group, so offsets hold) and
/// recomputes the summary CRC, making the file deterministic.
fn sort_summary_records(file: &mut File) -> std::io::Result<()> {
    let bad = |m: &str| std::io::Error::new(std::io::ErrorKind::InvalidData, m.to_string());
    let size = file.seek(SeekFrom::End(0))?;
    let magic = mcap::MAGIC.len() as u64;
    let footer_start = size
        .checked_sub(magic + 29)
        .ok_or_else(|| bad("file too short for a footer"))?;
    let mut footer = [0u8; 29];
    file.seek(SeekFrom::Start(footer_start))?;
    file.read_exact(&mut footer)?;
    let summary_start = footer
        .get(9..17)
        .and_then(|b| b.try_into().ok())
        .map(u64::from_le_bytes)
        .ok_or_else(|| bad("bad footer"))?;
    if footer.first() != Some(&op::FOOTER) || summary_start == 0 || summary_start > footer_start {
        return Err(bad("no summary section"));
    }
    let len =
        usize::try_from(footer_start - summary_start).map_err(|_| bad("summary too large"))?;
    let mut summary = vec![0u8; len];
    file.seek(SeekFrom::Start(summary_start))?;
    file.read_exact(&mut summary)?;

    // Records: (opcode, start, end) in file order.
    let mut records = Vec::new();
    let mut pos = 0usize;
    while pos < summary.len() {
        let opcode = *summary.get(pos).ok_or_else(|| bad("truncated record"))?;
        let l = summary
            .get(pos + 1..pos + 9)
            .and_then(|b| b.try_into().ok())
            .map(u64::from_le_bytes)
            .ok_or_else(|| bad("truncated record"))?;
        let end = usize::try_from(l)
            .ok()
            .and_then(|l| (pos + 9).checked_add(l))
            .filter(|e| *e <= summary.len())
            .ok_or_else(|| bad("record runs past the summary"))?;
        records.push((opcode, pos, end));
        pos = end;
    }
    let mut sorted = summary.clone();
    let mut i = 0;
    while i < records.len() {
        let (opcode, start, _) = records[i];
        let mut j = i;
        while j < records.len() && records[j].0 == opcode {
            j += 1;
        }
        if opcode == op::SCHEMA || opcode == op::CHANNEL {
            let mut run: Vec<&[u8]> = records[i..j]
                .iter()
                .filter_map(|(_, s, e)| summary.get(*s..*e))
                .collect();
            // The id is the first u16 of each record body.
            run.sort_by_key(|r| r.get(9..11).map(|b| u16::from_le_bytes([b[0], b[1]])));
            let bytes: Vec<u8> = run.concat();
            if let Some(dst) = sorted.get_mut(start..start + bytes.len()) {
                dst.copy_from_slice(&bytes);
            }
        }
        i = j;
    }
    if sorted == summary {
        return Ok(());
    }
    file.seek(SeekFrom::Start(summary_start))?;
    file.write_all(&sorted)?;
    let stored_crc = footer
        .get(25..29)
        .and_then(|b| b.try_into().ok())
        .map(u32::from_le_bytes);
    if stored_crc != Some(0) {
        let mut h = crc32fast::Hasher::new();
        h.update(&sorted);
        h.update(footer.get(..25).unwrap_or_default());
        file.seek(SeekFrom::Start(footer_start + 25))?;
        file.write_all(&h.finalize().to_le_bytes())?;
    }
    Ok(())
}
