//! rosbag2 `metadata.yaml` (`rosbag2_bagfile_information`), versions 4 to 9 read, 9 written.
//! Version 4 lists `relative_file_paths`, times, counts and topics (QoS as a YAML string with
//! integer enums); 5 adds `files` (per-file times and counts); 6 `custom_data`; 7
//! `type_description_hash` per topic; 8 `ros_distro`; 9 writes `offered_qos_profiles` as a
//! YAML list with string enums (`keep_last`, `reliable`, `volatile`, `automatic`).
//! Fields a version does not have are absent (`None` / empty), never guessed.

use super::bag_error;
use crate::error::{Error, Result};
use serde::Serialize;
use serde_yaml::Value;
use std::path::Path;

/// Newest `metadata.yaml` version read (and the one written).
pub const METADATA_VERSION: u64 = 9;

/// One `files` entry (version ≥ 5).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MetadataFile {
    pub path: String,
    pub starting_time_ns: u64,
    pub duration_ns: u64,
    pub message_count: u64,
}

/// One `topics_with_message_count` entry.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MetadataTopic {
    pub name: String,
    #[serde(rename = "type")]
    pub ros_type: String,
    pub serialization_format: String,
    /// The profiles as YAML list text (a version-9 list is re-emitted as text).
    pub offered_qos_profiles: String,
    pub type_description_hash: Option<String>,
    pub message_count: u64,
}

/// A parsed `metadata.yaml`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Rosbag2Metadata {
    pub version: u64,
    pub storage_identifier: String,
    pub relative_file_paths: Vec<String>,
    pub duration_ns: u64,
    pub starting_time_ns: u64,
    pub message_count: u64,
    pub topics: Vec<MetadataTopic>,
    /// `""`, or `zstd`.
    pub compression_format: String,
    /// `""`/`NONE`, `FILE` or `MESSAGE`.
    pub compression_mode: String,
    pub files: Vec<MetadataFile>,
    pub custom_data: Vec<(String, String)>,
    pub ros_distro: Option<String>,
}

fn get<'a>(v: &'a Value, key: &str) -> Option<&'a Value> {
    v.get(key).filter(|x| !x.is_null())
}

impl Rosbag2Metadata {
    /// Parses metadata text; errors name `file` and the key.
    pub fn parse(file: &Path, text: &str) -> Result<Self> {
        let doc: Value = serde_yaml::from_str(text).map_err(|e| Error::yaml_in(file, text, &e))?;
        let info = get(&doc, "rosbag2_bagfile_information").unwrap_or(&doc);
        let err = |key: &str, what: &str| bag_error(file, format!("{key}: {what}"));
        let uint = |v: Option<&Value>, key: &str| -> Result<u64> {
            match v {
                None => Ok(0),
                Some(x) => x
                    .as_u64()
                    .ok_or_else(|| err(key, "is not a non-negative integer")),
            }
        };
        let string = |v: Option<&Value>, key: &str| -> Result<String> {
            match v {
                None => Ok(String::new()),
                Some(Value::String(s)) => Ok(s.clone()),
                Some(_) => Err(err(key, "is not a string")),
            }
        };
        let version = match get(info, "version") {
            None => return Err(err("rosbag2_bagfile_information.version", "missing")),
            Some(v) => v
                .as_u64()
                .ok_or_else(|| err("rosbag2_bagfile_information.version", "is not an integer"))?,
        };
        if !(1..=METADATA_VERSION).contains(&version) {
            return Err(err(
                "rosbag2_bagfile_information.version",
                &format!("{version} is newer than {METADATA_VERSION}, the newest this build reads"),
            ));
        }
        let relative_file_paths = match get(info, "relative_file_paths") {
            Some(Value::Sequence(s)) => s
                .iter()
                .enumerate()
                .map(|(i, x)| {
                    x.as_str()
                        .map(str::to_string)
                        .ok_or_else(|| err(&format!("relative_file_paths[{i}]"), "is not a string"))
                })
                .collect::<Result<Vec<_>>>()?,
            _ => {
                return Err(err(
                    "rosbag2_bagfile_information.relative_file_paths",
                    "missing or not a list",
                ))
            }
        };
        let mut topics = Vec::new();
        if let Some(Value::Sequence(list)) = get(info, "topics_with_message_count") {
            for (i, t) in list.iter().enumerate() {
                let key = format!("topics_with_message_count[{i}]");
                let m =
                    get(t, "topic_metadata").ok_or_else(|| err(&key, "has no topic_metadata"))?;
                let qos = match get(m, "offered_qos_profiles") {
                    None => String::new(),
                    Some(Value::String(s)) => s.clone(),
                    Some(v @ Value::Sequence(_)) => serde_yaml::to_string(v)
                        .map(|s| s.trim_end().to_string())
                        .unwrap_or_default(),
                    Some(_) => {
                        return Err(err(
                            &format!("{key}.topic_metadata.offered_qos_profiles"),
                            "is neither a string nor a list",
                        ))
                    }
                };
                topics.push(MetadataTopic {
                    name: string(get(m, "name"), &format!("{key}.topic_metadata.name"))?,
                    ros_type: string(get(m, "type"), &format!("{key}.topic_metadata.type"))?,
                    serialization_format: string(
                        get(m, "serialization_format"),
                        &format!("{key}.topic_metadata.serialization_format"),
                    )?,
                    offered_qos_profiles: qos,
                    type_description_hash: match get(m, "type_description_hash") {
                        None => None,
                        Some(v) => Some(string(
                            Some(v),
                            &format!("{key}.topic_metadata.type_description_hash"),
                        )?),
                    },
                    message_count: uint(get(t, "message_count"), &format!("{key}.message_count"))?,
                });
            }
        }
        let mut files = Vec::new();
        if let Some(Value::Sequence(list)) = get(info, "files") {
            for (i, f) in list.iter().enumerate() {
                let key = format!("files[{i}]");
                files.push(MetadataFile {
                    path: string(get(f, "path"), &format!("{key}.path"))?,
                    starting_time_ns: uint(
                        get(f, "starting_time").and_then(|s| get(s, "nanoseconds_since_epoch")),
                        &format!("{key}.starting_time.nanoseconds_since_epoch"),
                    )?,
                    duration_ns: uint(
                        get(f, "duration").and_then(|s| get(s, "nanoseconds")),
                        &format!("{key}.duration.nanoseconds"),
                    )?,
                    message_count: uint(get(f, "message_count"), &format!("{key}.message_count"))?,
                });
            }
        }
        let mut custom_data = Vec::new();
        if let Some(Value::Mapping(m)) = get(info, "custom_data") {
            for (k, v) in m {
                let k = k.as_str().unwrap_or_default().to_string();
                let v = match v {
                    Value::String(s) => s.clone(),
                    other => serde_yaml::to_string(other)
                        .map(|s| s.trim_end().to_string())
                        .unwrap_or_default(),
                };
                custom_data.push((k, v));
            }
        }
        Ok(Rosbag2Metadata {
            version,
            storage_identifier: string(get(info, "storage_identifier"), "storage_identifier")?,
            relative_file_paths,
            duration_ns: uint(
                get(info, "duration").and_then(|d| get(d, "nanoseconds")),
                "duration.nanoseconds",
            )?,
            starting_time_ns: uint(
                get(info, "starting_time").and_then(|d| get(d, "nanoseconds_since_epoch")),
                "starting_time.nanoseconds_since_epoch",
            )?,
            message_count: uint(get(info, "message_count"), "message_count")?,
            topics,
            compression_format: string(get(info, "compression_format"), "compression_format")?,
            compression_mode: string(get(info, "compression_mode"), "compression_mode")?,
            files,
            custom_data,
            ros_distro: match get(info, "ros_distro") {
                None => None,
                Some(v) => Some(string(Some(v), "ros_distro")?),
            },
        })
    }

    /// Whether storage files are compressed whole (`compression_mode: FILE`).
    pub fn file_compressed(&self) -> bool {
        self.compression_mode.eq_ignore_ascii_case("file")
    }
}

/// Version-9 `offered_qos_profiles` list value from integer-enum profile text (as our
/// writer and older rosbag2 put in channel metadata): enums become their names.
pub(crate) fn qos_v9(profiles: &[super::QosProfile]) -> Value {
    let name = |v: u8, names: &[&str]| -> Value {
        Value::String(
            names
                .get(usize::from(v))
                .copied()
                .unwrap_or("unknown")
                .to_string(),
        )
    };
    let dur = |d: &super::qos::QosDuration| {
        serde_yaml::to_value(serde_json::json!({"sec": d.sec, "nsec": d.nsec}))
            .unwrap_or(Value::Null)
    };
    let list = profiles
        .iter()
        .map(|p| {
            let mut m = serde_yaml::Mapping::new();
            let hist = ["system_default", "keep_last", "keep_all", "unknown"];
            let rel = [
                "system_default",
                "reliable",
                "best_effort",
                "unknown",
                "best_available",
            ];
            let durab = [
                "system_default",
                "transient_local",
                "volatile",
                "unknown",
                "best_available",
            ];
            let live = [
                "system_default",
                "automatic",
                "manual_by_node",
                "manual_by_topic",
                "unknown",
                "best_available",
            ];
            m.insert("history".into(), name(p.history, &hist));
            m.insert("depth".into(), Value::from(p.depth));
            m.insert("reliability".into(), name(p.reliability, &rel));
            m.insert("durability".into(), name(p.durability, &durab));
            m.insert("deadline".into(), dur(&p.deadline));
            m.insert("lifespan".into(), dur(&p.lifespan));
            m.insert("liveliness".into(), name(p.liveliness, &live));
            m.insert(
                "liveliness_lease_duration".into(),
                dur(&p.liveliness_lease_duration),
            );
            m.insert(
                "avoid_ros_namespace_conventions".into(),
                Value::Bool(p.avoid_ros_namespace_conventions),
            );
            Value::Mapping(m)
        })
        .collect();
    Value::Sequence(list)
}

/// Version-9 `offered_qos_profiles` list for profile text as found in channel metadata:
/// integer enums are named; text that already has names is kept; other text gives `[]`.
pub(crate) fn qos_list_v9(text: &str) -> Value {
    if let Ok(profiles) = serde_yaml::from_str::<Vec<super::QosProfile>>(text) {
        return qos_v9(&profiles);
    }
    match serde_yaml::from_str::<Value>(text) {
        Ok(v @ Value::Sequence(_)) => v,
        _ => Value::Sequence(Vec::new()),
    }
}

impl Rosbag2Metadata {
    /// The `metadata.yaml` text, written as version 9 (what Jazzy writes) whatever
    /// [`Rosbag2Metadata::version`] says, keys in rosbag2's order.
    pub fn to_yaml(&self) -> String {
        fn map(pairs: Vec<(&str, Value)>) -> Value {
            Value::Mapping(
                pairs
                    .into_iter()
                    .map(|(k, v)| (Value::from(k), v))
                    .collect(),
            )
        }
        let time = |ns: u64| map(vec![("nanoseconds_since_epoch", Value::from(ns))]);
        let dur = |ns: u64| map(vec![("nanoseconds", Value::from(ns))]);
        let topics = self
            .topics
            .iter()
            .map(|t| {
                map(vec![
                    (
                        "topic_metadata",
                        map(vec![
                            ("name", Value::from(t.name.as_str())),
                            ("type", Value::from(t.ros_type.as_str())),
                            (
                                "serialization_format",
                                Value::from(t.serialization_format.as_str()),
                            ),
                            ("offered_qos_profiles", qos_list_v9(&t.offered_qos_profiles)),
                            (
                                "type_description_hash",
                                Value::from(t.type_description_hash.clone().unwrap_or_default()),
                            ),
                        ]),
                    ),
                    ("message_count", Value::from(t.message_count)),
                ])
            })
            .collect();
        let files = self
            .files
            .iter()
            .map(|f| {
                map(vec![
                    ("path", Value::from(f.path.as_str())),
                    ("starting_time", time(f.starting_time_ns)),
                    ("duration", dur(f.duration_ns)),
                    ("message_count", Value::from(f.message_count)),
                ])
            })
            .collect();
        let custom = if self.custom_data.is_empty() {
            Value::Null
        } else {
            Value::Mapping(
                self.custom_data
                    .iter()
                    .map(|(k, v)| (Value::from(k.as_str()), Value::from(v.as_str())))
                    .collect(),
            )
        };
        let info = map(vec![
            ("version", Value::from(METADATA_VERSION)),
            (
                "storage_identifier",
                Value::from(self.storage_identifier.as_str()),
            ),
            ("duration", dur(self.duration_ns)),
            ("starting_time", time(self.starting_time_ns)),
            ("message_count", Value::from(self.message_count)),
            ("topics_with_message_count", Value::Sequence(topics)),
            (
                "compression_format",
                Value::from(self.compression_format.as_str()),
            ),
            (
                "compression_mode",
                Value::from(self.compression_mode.as_str()),
            ),
            (
                "relative_file_paths",
                Value::Sequence(
                    self.relative_file_paths
                        .iter()
                        .map(|p| Value::from(p.as_str()))
                        .collect(),
                ),
            ),
            ("files", Value::Sequence(files)),
            ("custom_data", custom),
            (
                "ros_distro",
                Value::from(self.ros_distro.clone().unwrap_or_default()),
            ),
        ]);
        serde_yaml::to_string(&map(vec![("rosbag2_bagfile_information", info)])).unwrap_or_default()
    }
}

#[cfg(test)]
mod write_tests {
    use super::*;

    #[test]
    fn written_metadata_reads_back() {
        let m = Rosbag2Metadata {
            version: 9,
            storage_identifier: "mcap".into(),
            relative_file_paths: vec!["b_0.mcap".into(), "b_1.mcap".into()],
            duration_ns: 5,
            starting_time_ns: 10,
            message_count: 3,
            topics: vec![MetadataTopic {
                name: "/t".into(),
                ros_type: "p/msg/T".into(),
                serialization_format: "cdr".into(),
                offered_qos_profiles: super::super::QosProfile::to_yaml(&[
                    super::super::QosProfile::latched(1),
                ]),
                type_description_hash: Some(String::new()),
                message_count: 3,
            }],
            compression_format: String::new(),
            compression_mode: String::new(),
            files: vec![MetadataFile {
                path: "b_0.mcap".into(),
                starting_time_ns: 10,
                duration_ns: 5,
                message_count: 3,
            }],
            custom_data: Vec::new(),
            ros_distro: Some("jazzy".into()),
        };
        let text = m.to_yaml();
        assert!(text.contains("durability: transient_local"), "{text}");
        let back = Rosbag2Metadata::parse(Path::new("metadata.yaml"), &text).unwrap();
        assert_eq!(back.files, m.files);
        assert_eq!(back.relative_file_paths, m.relative_file_paths);
        assert_eq!(
            (back.duration_ns, back.starting_time_ns, back.message_count),
            (5, 10, 3)
        );
        assert_eq!(back.topics[0].message_count, 3);
        assert_eq!(back.ros_distro.as_deref(), Some("jazzy"));
    }
}
