//! ROS 2 message types on the wire: our `wheel_reconfig_msgs` (from `msg/msg/*.msg`) and the
//! few standard types the node needs (`std_msgs/Header`, `builtin_interfaces/Time`,
//! `diagnostic_msgs/*`, `rosgraph_msgs/Clock`), none of which ship with ros2-client.
//!
//! Structs derive serde in `.msg` field order and use only plain fields (no `char`, `Option`
//! or enums: docs/dds_platform_notes.md), so `cdr-encoding` — the serializer RustDDS itself uses — writes exactly
//! the ROS 2 CDR layout. Each type carries its ROS and DDS names and its `ros2msg` schema text,
//! built from the `.msg` files with `include_str!` so the two cannot drift.

mod cdr;
pub mod msg_dir;
pub mod parameter;
mod plant;
mod standard;
mod validate;
pub mod visualization;
mod wheel;

pub use cdr::{
    decode, decode_payload, decode_payload_into, encode, encode_payload, encode_payload_append,
    encode_payload_into, read_payload_into, CdrError, DecodeInto, Reader, ENCAPSULATION_CDR_LE,
};
pub use plant::PlantState;
pub use standard::{Clock, DiagnosticArray, DiagnosticStatus, Header, KeyValue, Time};
pub use validate::{check_finite, check_lengths, Validate};
pub use wheel::{
    PwmSetpoint, SoilParameters, TerrainClass, WheelReconfig, WheelState, DEFAULT_WHEEL_NAMES,
};

/// The separator rosbag2 writes between a schema and each of its dependencies.
pub const SCHEMA_SEPARATOR: &str =
    "================================================================================";

/// One `.msg` definition and the definitions it refers to directly.
#[derive(Debug, Clone, Copy)]
pub struct Definition {
    /// Full ROS name, `pkg/msg/Type`.
    pub ros_type: &'static str,
    /// The `.msg` text.
    pub text: &'static str,
    /// Directly referenced message types.
    pub dependencies: &'static [fn() -> Definition],
}

impl Definition {
    /// `pkg/Type`, the form used after `MSG:` in a `ros2msg` schema.
    pub fn short_name(&self) -> String {
        short_name(self.ros_type)
    }

    /// The full `ros2msg` schema text as rosbag2 writes it: this definition, then every
    /// dependency (depth first, each once, sorted by name within a level as rosbag2 does),
    /// each after a line of 80 `=` and `MSG: pkg/Type`.
    pub fn full_text(&self) -> String {
        let mut out = self.text.trim_end().to_string();
        let mut seen = std::collections::BTreeSet::new();
        seen.insert(self.ros_type);
        append_dependencies(self, &mut seen, &mut out);
        out.push('\n');
        out
    }

    /// Every dependency in the order [`Definition::full_text`] writes them.
    pub fn all_dependencies(&self) -> Vec<Definition> {
        let mut seen = std::collections::BTreeSet::new();
        seen.insert(self.ros_type);
        let mut out = Vec::new();
        collect(self, &mut seen, &mut out);
        out
    }
}

fn sorted_deps(def: &Definition) -> Vec<Definition> {
    let mut deps: Vec<Definition> = def.dependencies.iter().map(|d| d()).collect();
    deps.sort_by_key(|d| d.ros_type);
    deps
}

fn collect(
    def: &Definition,
    seen: &mut std::collections::BTreeSet<&'static str>,
    out: &mut Vec<Definition>,
) {
    for dep in sorted_deps(def) {
        if seen.insert(dep.ros_type) {
            out.push(dep);
            collect(&dep, seen, out);
        }
    }
}

fn append_dependencies(
    def: &Definition,
    seen: &mut std::collections::BTreeSet<&'static str>,
    out: &mut String,
) {
    let mut deps = Vec::new();
    collect(def, seen, &mut deps);
    for dep in deps {
        out.push('\n');
        out.push_str(SCHEMA_SEPARATOR);
        out.push_str("\nMSG: ");
        out.push_str(&dep.short_name());
        out.push('\n');
        out.push_str(dep.text.trim_end());
    }
}

/// `pkg/msg/Type` → `pkg/Type` (unchanged if it has no `/msg/`).
pub fn short_name(ros_type: &str) -> String {
    ros_type.replacen("/msg/", "/", 1)
}

/// `pkg/msg/Type` → `pkg::msg::dds_::Type_`, the DDS type name other ROS 2 nodes match on.
pub fn dds_type_name(ros_type: &str) -> String {
    let mut parts = ros_type.split('/');
    match (parts.next(), parts.next(), parts.next(), parts.next()) {
        (Some(pkg), Some(kind), Some(name), None) => format!("{pkg}::{kind}::dds_::{name}_"),
        _ => ros_type.replace('/', "::"),
    }
}

/// A message type that can go on a ROS 2 topic or into a bag.
pub trait RosMessage:
    serde::Serialize + serde::de::DeserializeOwned + Clone + PartialEq + std::fmt::Debug
{
    /// The `.msg` definition and its dependencies.
    fn definition() -> Definition;

    /// `pkg/msg/Type`.
    fn ros_type() -> &'static str {
        Self::definition().ros_type
    }

    /// `pkg::msg::dds_::Type_`.
    fn dds_type() -> String {
        dds_type_name(Self::ros_type())
    }

    /// Full `ros2msg` schema text (see [`Definition::full_text`]).
    fn schema_text() -> String {
        Self::definition().full_text()
    }

    /// The ros2-client type name for creating topics.
    fn message_type_name() -> ros2_client::MessageTypeName {
        let ros = Self::ros_type();
        let mut parts = ros.split('/');
        let pkg = parts.next().unwrap_or_default();
        let name = parts.next_back().unwrap_or_default();
        ros2_client::MessageTypeName::new(pkg, name)
    }
}

macro_rules! ros_message {
    ($ty:ty, $ros:literal, $file:literal, [$($dep:ty),*]) => {
        impl $crate::msgs::RosMessage for $ty {
            fn definition() -> $crate::msgs::Definition {
                $crate::msgs::Definition {
                    ros_type: $ros,
                    text: include_str!($file),
                    dependencies: &[$(<$dep as $crate::msgs::RosMessage>::definition),*],
                }
            }
        }
        impl ros2_client::Message for $ty {}
    };
}
pub(crate) use ros_message;
