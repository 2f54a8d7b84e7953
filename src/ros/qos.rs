//! QoS per topic in ros2-client's form, from the one declaration in [`super::interface`].
//! ros2-client's defaults are not ROS's (its default is best effort, depth 1), so every
//! profile is spelled out there.

use ros2_client::qos::QosProfile;

use super::interface::Qos;
use super::params::InputQos;

/// ROS's default profile: reliable, volatile, keep-last `depth`.
pub fn ros_default(depth: usize) -> QosProfile {
    Qos::reliable(depth).to_dds()
}

/// ROS's sensor-data profile: best effort, volatile, keep-last 5.
pub fn sensor_data() -> QosProfile {
    Qos::sensor_data().to_dds()
}

/// The profile of a configurable topic.
pub fn input(kind: InputQos, depth: usize) -> QosProfile {
    input_qos(kind, depth).to_dds()
}

/// The declared profile of a configurable topic.
pub fn input_qos(kind: InputQos, depth: usize) -> Qos {
    match kind {
        InputQos::Reliable => Qos::reliable(depth),
        InputQos::SensorData => Qos::sensor_data(),
    }
}

/// `wheel_reconfig`: reliable, transient-local, keep-last 1 (a latched command).
pub fn latched() -> QosProfile {
    super::interface::WHEEL_RECONFIG.qos.to_dds()
}

/// `/clock` subscription: rclcpp's clock profile (best effort, keep-last 1; it matches
/// reliable and best-effort publishers).
pub fn clock() -> QosProfile {
    super::interface::CLOCK.qos.to_dds()
}
