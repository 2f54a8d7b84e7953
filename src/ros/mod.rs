//! ROS 2 shells over ros2-client/RustDDS: the onboard node, its parameters and QoS.

pub mod node;
pub mod params;
pub mod plant_node;
pub mod qos;
pub mod record;
