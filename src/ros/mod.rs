//! ROS 2 shells over ros2-client 0.12.1 / RustDDS: the onboard node, its parameters and QoS.
//!
//! ROS distribution: the default build targets Jazzy (`jazzy` feature). Build for Humble with
//! `cargo build --no-default-features --features humble` (features are additive, so the
//! default `jazzy` must be off). What it changes is ros2-client's wire format for ROS graph
//! information: Humble's `rmw_dds_common/Gid` is 24 bytes, Iron and later use 16 bytes, in the
//! `ros_discovery_info` topic that `ros2 node list` / `ros2 topic info` read. Topic names,
//! type names, QoS and our messages' CDR are the same for both. `ros2-client` warns at start
//! when `ROS_DISTRO` differs from the build.

pub mod clock;
pub mod dds;
pub mod interface;
pub mod names;
pub mod node;
pub mod param_services;
pub mod params;
pub mod plant_node;
pub mod qos;
pub mod raw_reader;
pub mod record;
pub mod rosout;
