//! QoS per topic. ros2-client's defaults are not ROS's (SPEC §9: its default is best effort,
//! depth 1), so every profile is spelled out here.

use ros2_client::qos::{Durability, History, QosProfile, Reliability, WhenFull};

use super::params::InputQos;

/// ROS's default profile: reliable, volatile, keep-last `depth`.
pub fn ros_default(depth: usize) -> QosProfile {
    QosProfile::subscription_default()
        .reliability(Reliability::Reliable {
            when_full: WhenFull::DEFAULT,
        })
        .durability(Durability::Volatile)
        .history(History::KeepLast { depth })
}

/// ROS's sensor-data profile: best effort, volatile, keep-last 5.
pub fn sensor_data() -> QosProfile {
    QosProfile::subscription_default()
        .reliability(Reliability::BestEffort)
        .durability(Durability::Volatile)
        .history(History::KeepLast { depth: 5 })
}

/// The profile of a configurable topic.
pub fn input(kind: InputQos, depth: usize) -> QosProfile {
    match kind {
        InputQos::Reliable => ros_default(depth),
        InputQos::SensorData => sensor_data(),
    }
}

/// `wheel_reconfig`: reliable, transient-local, keep-last 1 (a latched command).
pub fn latched() -> QosProfile {
    ros_default(1).durability(Durability::TransientLocal)
}

/// `/clock` subscription: rclcpp's clock profile (best effort, keep-last 1; it matches
/// reliable and best-effort publishers).
pub fn clock() -> QosProfile {
    sensor_data().history(History::KeepLast { depth: 1 })
}
