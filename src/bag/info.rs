//! `bag info`: what `ros2 bag info` shows (files, size, storage id, ROS distro, duration,
//! start/end, message count, compression, and per topic name, type, format, count and QoS). Counts and times
//! come from reading every message (which also checks every chunk), not from the summary's
//! statistics, which some writers omit.

use super::{BagReader, QosSummary};
use crate::error::Result;
use serde::Serialize;
use std::collections::BTreeMap;
use std::path::Path;

/// One storage file of a bag.
#[derive(Debug, Clone, Serialize)]
pub struct FileInfo {
    pub path: String,
    pub size_bytes: u64,
    /// `mcap` or `sqlite3`.
    pub storage_id: String,
    /// `zstd` when the whole file is compressed (rosbag2 FILE compression).
    pub file_compression: Option<String>,
    /// MCAP header profile (empty for sqlite3).
    pub profile: String,
    pub library: String,
    pub chunk_count: usize,
    /// Chunk compressions used (`none`, `zstd`, `lz4`; empty for sqlite3).
    pub compression: Vec<String>,
}

/// One topic of a bag.
#[derive(Debug, Clone, Serialize)]
pub struct TopicInfo {
    pub name: String,
    #[serde(rename = "type")]
    pub ros_type: String,
    pub serialization_format: String,
    pub message_count: u64,
    pub qos: Vec<QosSummary>,
    pub offered_qos_profiles: String,
    /// Why the topic cannot be decoded, if so.
    pub problem: Option<String>,
}

/// Summary of a bag.
#[derive(Debug, Clone, Serialize)]
pub struct BagInfo {
    pub path: String,
    pub files: Vec<FileInfo>,
    pub size_bytes: u64,
    /// `mcap`, `sqlite3` (or both, comma-separated, for a mixed folder).
    pub storage_id: String,
    /// The ROS distribution that recorded the bag, if the bag says.
    pub ros_distro: Option<String>,
    /// `metadata.yaml` version of a bag folder that has one.
    pub metadata_version: Option<u64>,
    pub message_count: u64,
    pub start_time_ns: Option<u64>,
    pub end_time_ns: Option<u64>,
    pub duration_ns: u64,
    pub duration_s: f64,
    pub compression: Vec<String>,
    pub topics: Vec<TopicInfo>,
    pub warnings: Vec<String>,
}

fn compression_name(c: &str) -> String {
    if c.is_empty() {
        "none".into()
    } else {
        c.into()
    }
}

/// Reads the whole bag at `path` (file or rosbag2 directory) and summarises it.
pub fn info(path: impl AsRef<Path>) -> Result<BagInfo> {
    let path = path.as_ref();
    let mut reader = BagReader::open(path)?;
    let mut counts: BTreeMap<String, u64> = BTreeMap::new();
    let (mut start, mut end): (Option<u64>, Option<u64>) = (None, None);
    let mut total = 0u64;
    while let Some(m) = reader.next_message()? {
        *counts.entry(m.topic.to_string()).or_default() += 1;
        total += 1;
        start = Some(start.map_or(m.log_time_ns, |s| s.min(m.log_time_ns)));
        end = Some(end.map_or(m.log_time_ns, |e| e.max(m.log_time_ns)));
    }
    let mut files = Vec::new();
    let mut all_comp = std::collections::BTreeSet::new();
    let mut storages = std::collections::BTreeSet::new();
    for d in reader.file_details() {
        let set: std::collections::BTreeSet<String> = d
            .chunk_compressions
            .iter()
            .map(|c| compression_name(c))
            .collect();
        all_comp.extend(set.iter().cloned());
        if let Some(c) = d.file_compression {
            all_comp.insert(format!("{c} (file)"));
        }
        storages.insert(d.storage_id);
        files.push(FileInfo {
            path: d.path.display().to_string(),
            size_bytes: d.size,
            storage_id: d.storage_id.into(),
            file_compression: d.file_compression.map(str::to_string),
            profile: d.profile,
            library: d.library,
            chunk_count: d.chunk_compressions.len(),
            compression: set.into_iter().collect(),
        });
    }
    let mut warnings = reader.warnings().to_vec();
    if total == 0 {
        warnings.push("the bag has no messages".into());
    }
    let topics = reader
        .channels()
        .iter()
        .map(|c| TopicInfo {
            name: c.topic.clone(),
            ros_type: c.ros_type.clone(),
            serialization_format: c.message_encoding.clone(),
            message_count: counts.get(&c.topic).copied().unwrap_or(0),
            qos: QosSummary::parse(&c.offered_qos_profiles),
            offered_qos_profiles: c.offered_qos_profiles.clone(),
            problem: c.problem.clone(),
        })
        .collect();
    let duration_ns = match (start, end) {
        (Some(s), Some(e)) => e - s,
        _ => 0,
    };
    Ok(BagInfo {
        path: path.display().to_string(),
        size_bytes: files.iter().map(|f| f.size_bytes).sum(),
        files,
        storage_id: storages.into_iter().collect::<Vec<_>>().join(","),
        ros_distro: reader.ros_distro().map(str::to_string),
        metadata_version: reader.metadata().map(|m| m.version),
        message_count: total,
        start_time_ns: start,
        end_time_ns: end,
        duration_ns,
        duration_s: duration_ns as f64 * 1e-9,
        compression: all_comp.into_iter().collect(),
        topics,
        warnings,
    })
}
