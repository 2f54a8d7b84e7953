//! `offered_qos_profiles` channel metadata: the YAML list rosbag2 writes per topic.

use serde::{Deserialize, Serialize};

/// A `{sec, nsec}` duration as rosbag2 writes it (0/0 = the RMW default).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct QosDuration {
    pub sec: i64,
    pub nsec: u64,
}

/// One offered QoS profile, with the RMW enum values rosbag2 (Humble format) writes:
/// history 1 keep-last / 2 keep-all, reliability 1 reliable / 2 best-effort,
/// durability 1 transient-local / 2 volatile, liveliness 1 automatic.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct QosProfile {
    pub history: u8,
    pub depth: u32,
    pub reliability: u8,
    pub durability: u8,
    pub deadline: QosDuration,
    pub lifespan: QosDuration,
    pub liveliness: u8,
    pub liveliness_lease_duration: QosDuration,
    pub avoid_ros_namespace_conventions: bool,
}

impl QosProfile {
    /// ROS's default for topics: reliable, volatile, keep last `depth`.
    pub fn reliable(depth: u32) -> Self {
        QosProfile {
            history: 1,
            depth,
            reliability: 1,
            durability: 2,
            deadline: QosDuration::default(),
            lifespan: QosDuration::default(),
            liveliness: 1,
            liveliness_lease_duration: QosDuration::default(),
            avoid_ros_namespace_conventions: false,
        }
    }

    /// Reliable, transient local (late joiners get the last `depth` samples).
    pub fn latched(depth: u32) -> Self {
        QosProfile {
            durability: 1,
            ..Self::reliable(depth)
        }
    }

    /// The metadata text for a list of profiles, byte for byte as rosbag2 writes it.
    pub fn to_yaml(profiles: &[QosProfile]) -> String {
        let dur = |name: &str, d: &QosDuration| {
            format!("  {name}:\n    sec: {}\n    nsec: {}\n", d.sec, d.nsec)
        };
        let mut out = String::new();
        for p in profiles {
            out.push_str(&format!(
                "- history: {}\n  depth: {}\n  reliability: {}\n  durability: {}\n",
                p.history, p.depth, p.reliability, p.durability
            ));
            out.push_str(&dur("deadline", &p.deadline));
            out.push_str(&dur("lifespan", &p.lifespan));
            out.push_str(&format!("  liveliness: {}\n", p.liveliness));
            out.push_str(&dur(
                "liveliness_lease_duration",
                &p.liveliness_lease_duration,
            ));
            out.push_str(&format!(
                "  avoid_ros_namespace_conventions: {}\n",
                p.avoid_ros_namespace_conventions
            ));
        }
        out.trim_end().to_string()
    }
}

/// A readable view of one profile from any rosbag2 version (integer or string enums).
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct QosSummary {
    pub history: String,
    pub depth: Option<u64>,
    pub reliability: String,
    pub durability: String,
}

fn enum_name(v: Option<&serde_yaml::Value>, names: &[(u64, &str)]) -> String {
    match v {
        Some(serde_yaml::Value::Number(n)) => n
            .as_u64()
            .and_then(|n| {
                names
                    .iter()
                    .find(|(k, _)| *k == n)
                    .map(|(_, s)| s.to_string())
            })
            .unwrap_or_else(|| format!("unknown({n})")),
        Some(serde_yaml::Value::String(s)) => s.clone(),
        _ => "unknown".into(),
    }
}

impl QosSummary {
    /// Parses `offered_qos_profiles` text; empty or unparsable text gives an empty list.
    pub fn parse(yaml: &str) -> Vec<QosSummary> {
        let Ok(serde_yaml::Value::Sequence(items)) =
            serde_yaml::from_str::<serde_yaml::Value>(yaml)
        else {
            return Vec::new();
        };
        items
            .iter()
            .map(|p| QosSummary {
                history: enum_name(
                    p.get("history"),
                    &[
                        (0, "system_default"),
                        (1, "keep_last"),
                        (2, "keep_all"),
                        (3, "unknown"),
                    ],
                ),
                depth: p.get("depth").and_then(|d| d.as_u64()),
                reliability: enum_name(
                    p.get("reliability"),
                    &[
                        (0, "system_default"),
                        (1, "reliable"),
                        (2, "best_effort"),
                        (3, "unknown"),
                        (4, "best_available"),
                    ],
                ),
                durability: enum_name(
                    p.get("durability"),
                    &[
                        (0, "system_default"),
                        (1, "transient_local"),
                        (2, "volatile"),
                        (3, "unknown"),
                        (4, "best_available"),
                    ],
                ),
            })
            .collect()
    }

    /// `reliable/volatile/keep_last(10)`.
    pub fn short(&self) -> String {
        match (self.history.as_str(), self.depth) {
            ("keep_last", Some(d)) => {
                format!("{}/{}/keep_last({d})", self.reliability, self.durability)
            }
            (h, _) => format!("{}/{}/{h}", self.reliability, self.durability),
        }
    }
}
