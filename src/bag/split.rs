//! A rosbag2 bag folder written as a sequence of MCAP files split by size or duration, like
//! `ros2 bag record --max-bag-size/--max-bag-duration`: `<dir>/<dir>_0.mcap`, `_1.mcap`, …
//! and a version-9 `metadata.yaml` listing them. Each file is a complete bag of its own
//! ([`BagWriter`]) holding every topic known when it was opened.

use std::path::{Path, PathBuf};

use super::metadata::{MetadataFile, MetadataTopic, Rosbag2Metadata, METADATA_VERSION};
use super::{bag_error, BagWriter, QosProfile, TopicId, WriterOptions, MESSAGE_ENCODING};
use crate::error::{Error, Result};

/// MCAP Message record bytes besides the payload (opcode, length, channel, sequence, times).
const MESSAGE_OVERHEAD: u64 = 1 + 8 + 2 + 4 + 8 + 8;

/// When a file is closed and the next one started.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, serde::Serialize)]
pub struct SplitLimits {
    /// Message data (payloads and their record headers, before chunk compression) per file;
    /// a message that would take a non-empty file past it starts the next file.
    pub max_bytes: Option<u64>,
    /// Log time a file spans at most: a message this long after the file's first starts
    /// the next file.
    pub max_duration_ns: Option<u64>,
}

/// A topic of a [`SplitWriter`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct SplitTopic(usize);

struct Topic {
    name: String,
    ros_type: String,
    schema: String,
    qos: String,
    count: u64,
    /// Its id in the open file.
    id: Option<TopicId>,
}

struct OpenFile {
    writer: BagWriter,
    name: String,
    start_ns: Option<u64>,
    end_ns: u64,
    count: u64,
    bytes: u64,
}

/// A bag folder being written.
pub struct SplitWriter {
    dir: PathBuf,
    base: String,
    options: WriterOptions,
    limits: SplitLimits,
    topics: Vec<Topic>,
    open: Option<OpenFile>,
    done: Vec<MetadataFile>,
}

impl SplitWriter {
    /// Starts bag folder `dir` (created; it must not exist or be empty).
    pub fn create(
        dir: impl AsRef<Path>,
        options: WriterOptions,
        limits: SplitLimits,
    ) -> Result<SplitWriter> {
        let dir = dir.as_ref().to_path_buf();
        if limits.max_bytes == Some(0) || limits.max_duration_ns == Some(0) {
            return Err(bag_error(&dir, "split limits must be greater than 0"));
        }
        if dir.exists() {
            let empty = std::fs::read_dir(&dir)
                .map_err(|e| Error::io(&dir, e))?
                .next()
                .is_none();
            if !dir.is_dir() || !empty {
                return Err(bag_error(
                    &dir,
                    "exists and is not an empty folder; give a new folder for the bag",
                ));
            }
        } else {
            std::fs::create_dir_all(&dir).map_err(|e| Error::io(&dir, e))?;
        }
        let base = dir
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_else(|| "bag".into());
        let mut w = SplitWriter {
            dir,
            base,
            options,
            limits,
            topics: Vec::new(),
            open: None,
            done: Vec::new(),
        };
        w.open_next()?;
        Ok(w)
    }

    fn open_next(&mut self) -> Result<()> {
        let name = format!("{}_{}.mcap", self.base, self.done.len());
        let mut writer = BagWriter::create(self.dir.join(&name), self.options.clone())?;
        for t in &mut self.topics {
            t.id = Some(writer.add_topic_raw(&t.name, &t.ros_type, &t.schema, &t.qos)?);
        }
        self.open = Some(OpenFile {
            writer,
            name,
            start_ns: None,
            end_ns: 0,
            count: 0,
            bytes: 0,
        });
        Ok(())
    }

    fn close_open(&mut self) -> Result<()> {
        if let Some(f) = self.open.take() {
            f.writer.finish()?;
            let start = f.start_ns.unwrap_or(0);
            self.done.push(MetadataFile {
                path: f.name,
                starting_time_ns: start,
                duration_ns: f.end_ns.saturating_sub(start),
                message_count: f.count,
            });
        }
        for t in &mut self.topics {
            t.id = None;
        }
        Ok(())
    }

    /// Registers `topic` with its full `ros2msg` schema and offered QoS.
    pub fn add_topic(
        &mut self,
        topic: &str,
        ros_type: &str,
        schema_text: &str,
        qos: &[QosProfile],
    ) -> Result<SplitTopic> {
        self.add_topic_raw(topic, ros_type, schema_text, &QosProfile::to_yaml(qos))
    }

    /// Like [`SplitWriter::add_topic`] with `offered_qos_profiles` YAML text.
    pub fn add_topic_raw(
        &mut self,
        topic: &str,
        ros_type: &str,
        schema_text: &str,
        offered_qos_profiles: &str,
    ) -> Result<SplitTopic> {
        let Some(f) = self.open.as_mut() else {
            return Err(bag_error(&self.dir, "bag already finished"));
        };
        let id = f
            .writer
            .add_topic_raw(topic, ros_type, schema_text, offered_qos_profiles)?;
        self.topics.push(Topic {
            name: topic.into(),
            ros_type: ros_type.into(),
            schema: schema_text.into(),
            qos: offered_qos_profiles.into(),
            count: 0,
            id: Some(id),
        });
        Ok(SplitTopic(self.topics.len() - 1))
    }

    /// Writes one serialized payload at `log_time_ns`, starting the next file first when
    /// this message would pass a limit.
    pub fn write_raw(&mut self, topic: SplitTopic, log_time_ns: u64, data: &[u8]) -> Result<()> {
        if topic.0 >= self.topics.len() {
            return Err(bag_error(
                &self.dir,
                format!("unknown topic id {}", topic.0),
            ));
        }
        let size = MESSAGE_OVERHEAD + data.len() as u64;
        let split = match &self.open {
            Some(f) if f.count > 0 => {
                let by_size = self
                    .limits
                    .max_bytes
                    .is_some_and(|max| f.bytes.saturating_add(size) > max);
                let by_time = match (self.limits.max_duration_ns, f.start_ns) {
                    (Some(max), Some(t0)) => log_time_ns.saturating_sub(t0) >= max,
                    _ => false,
                };
                by_size || by_time
            }
            Some(_) => false,
            None => return Err(bag_error(&self.dir, "bag already finished")),
        };
        if split {
            self.close_open()?;
            self.open_next()?;
        }
        let (Some(f), Some(t)) = (self.open.as_mut(), self.topics.get_mut(topic.0)) else {
            return Err(bag_error(&self.dir, "bag already finished"));
        };
        let Some(id) = t.id else {
            return Err(bag_error(
                &self.dir,
                format!("{} not in the open file", t.name),
            ));
        };
        f.writer.write_raw(id, log_time_ns, data)?;
        t.count += 1;
        f.count += 1;
        f.bytes += size;
        f.start_ns = Some(f.start_ns.map_or(log_time_ns, |s| s.min(log_time_ns)));
        f.end_ns = f.end_ns.max(log_time_ns);
        Ok(())
    }

    /// Files closed so far plus the open one.
    pub fn file_count(&self) -> usize {
        self.done.len() + usize::from(self.open.is_some())
    }

    /// Finishes the last file and writes `metadata.yaml`; returns the folder.
    pub fn finish(mut self) -> Result<PathBuf> {
        self.close_open()?;
        let with_data: Vec<&MetadataFile> =
            self.done.iter().filter(|f| f.message_count > 0).collect();
        let start = with_data
            .iter()
            .map(|f| f.starting_time_ns)
            .min()
            .unwrap_or(0);
        let end = with_data
            .iter()
            .map(|f| f.starting_time_ns + f.duration_ns)
            .max()
            .unwrap_or(0);
        let meta = Rosbag2Metadata {
            version: METADATA_VERSION,
            storage_identifier: "mcap".into(),
            relative_file_paths: self.done.iter().map(|f| f.path.clone()).collect(),
            duration_ns: end.saturating_sub(start),
            starting_time_ns: start,
            message_count: self.done.iter().map(|f| f.message_count).sum(),
            topics: self
                .topics
                .iter()
                .map(|t| MetadataTopic {
                    name: t.name.clone(),
                    ros_type: t.ros_type.clone(),
                    serialization_format: MESSAGE_ENCODING.into(),
                    offered_qos_profiles: t.qos.clone(),
                    type_description_hash: Some(String::new()),
                    message_count: t.count,
                })
                .collect(),
            compression_format: String::new(),
            compression_mode: String::new(),
            files: self.done.clone(),
            custom_data: Vec::new(),
            ros_distro: Some(self.options.ros_distro.clone()),
        };
        crate::fsio::write_output(&self.dir.join("metadata.yaml"), meta.to_yaml().as_bytes())?;
        Ok(self.dir)
    }
}
