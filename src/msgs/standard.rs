//! Standard ROS 2 types the node publishes or reads; none ship with ros2-client.

use super::ros_message;
use serde::{Deserialize, Serialize};

/// `builtin_interfaces/msg/Time`: `int32 sec, uint32 nanosec` on the wire.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
pub struct Time {
    pub sec: i32,
    pub nanosec: u32,
}

impl Time {
    /// From nanoseconds since the epoch (saturating at the `int32` seconds range).
    pub fn from_nanos(ns: u64) -> Self {
        let sec = i32::try_from(ns / 1_000_000_000).unwrap_or(i32::MAX);
        // The remainder is below 1e9, so it always fits in u32.
        let nanosec = u32::try_from(ns % 1_000_000_000).unwrap_or(0);
        Time { sec, nanosec }
    }

    /// Nanoseconds since the epoch; negative times give 0.
    pub fn as_nanos(&self) -> u64 {
        let sec = u64::try_from(self.sec).unwrap_or(0);
        sec * 1_000_000_000 + u64::from(self.nanosec)
    }

    /// Seconds as `f64`.
    pub fn as_secs_f64(&self) -> f64 {
        f64::from(self.sec) + f64::from(self.nanosec) * 1e-9
    }
}

/// `std_msgs/msg/Header`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Header {
    pub stamp: Time,
    pub frame_id: String,
}

impl Header {
    /// A header stamped at `ns` nanoseconds with the given frame.
    pub fn at(ns: u64, frame_id: impl Into<String>) -> Self {
        Header {
            stamp: Time::from_nanos(ns),
            frame_id: frame_id.into(),
        }
    }
}

/// `diagnostic_msgs/msg/KeyValue`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct KeyValue {
    pub key: String,
    pub value: String,
}

/// `diagnostic_msgs/msg/DiagnosticStatus`; `level` is one of the `byte` constants.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct DiagnosticStatus {
    pub level: u8,
    pub name: String,
    pub message: String,
    pub hardware_id: String,
    pub values: Vec<KeyValue>,
}

impl DiagnosticStatus {
    pub const OK: u8 = 0;
    pub const WARN: u8 = 1;
    pub const ERROR: u8 = 2;
    pub const STALE: u8 = 3;
}

/// `diagnostic_msgs/msg/DiagnosticArray`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct DiagnosticArray {
    pub header: Header,
    pub status: Vec<DiagnosticStatus>,
}

/// `rosgraph_msgs/msg/Clock` (what ROS publishes on `/clock`).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Clock {
    pub clock: Time,
}

ros_message!(Time, "builtin_interfaces/msg/Time", "ros/Time.msg", []);
ros_message!(Header, "std_msgs/msg/Header", "ros/Header.msg", [Time]);
ros_message!(
    KeyValue,
    "diagnostic_msgs/msg/KeyValue",
    "ros/KeyValue.msg",
    []
);
ros_message!(
    DiagnosticStatus,
    "diagnostic_msgs/msg/DiagnosticStatus",
    "ros/DiagnosticStatus.msg",
    [KeyValue]
);
ros_message!(
    DiagnosticArray,
    "diagnostic_msgs/msg/DiagnosticArray",
    "ros/DiagnosticArray.msg",
    [Header, DiagnosticStatus]
);
ros_message!(Clock, "rosgraph_msgs/msg/Clock", "ros/Clock.msg", [Time]);
