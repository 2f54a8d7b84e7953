//! rosbag2 bags: [`BagReader`] (a `.mcap` or sqlite3 `.db3` file, plain or FILE-compressed with
//! zstd, or a rosbag2 directory of split files with `metadata.yaml` versions 4–9; messages in
//! log-time order, bounded memory), [`BagWriter`] (profile `ros2`,
//! `ros2msg` schemas, `cdr` messages, QoS metadata, zstd chunks, summary, atomic and
//! deterministic output), [`info`] (what `wheel-reconfig bag info` prints) and
//! [`recover::recover`] (a valid bag from a truncated one).

mod background;
mod file_compression;
mod info;
pub mod metadata;
mod qos;
mod reader;
pub mod recover;
mod split;
mod sqlite;
mod writer;

pub use background::{BackgroundWriter, Job};
pub use info::{info, BagInfo, FileInfo, TopicInfo};
pub use qos::{QosDuration, QosProfile, QosSummary};
pub use reader::{BagMessage, BagReader, ChannelInfo};
pub use split::{SplitLimits, SplitTopic, SplitWriter};
pub use writer::{BagWriter, TopicId, WriterOptions};

use crate::error::Error;
use std::path::Path;

/// MCAP header profile of rosbag2 bags.
pub const PROFILE: &str = "ros2";
/// Schema encoding of ROS 2 `.msg` text.
pub const SCHEMA_ENCODING: &str = "ros2msg";
/// Message encoding of ROS 2 CDR payloads.
pub const MESSAGE_ENCODING: &str = "cdr";
/// Name of the MCAP metadata record rosbag2 writes.
pub const ROSBAG2_METADATA: &str = "rosbag2";

/// A bag error located in `file`.
pub(crate) fn bag_error(file: &Path, msg: impl Into<String>) -> Error {
    Error::Config {
        file: file.to_path_buf(),
        line: None,
        msg: msg.into(),
    }
}
