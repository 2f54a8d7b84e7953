//! The ROS interface in one place: every topic's default name, message type and QoS, used by
//! the node, the plant, the recorder and `node --check`. A [`Qos`] converts to both the DDS
//! form (ros2-client/RustDDS) and the bag form (rosbag2's `offered_qos_profiles`).

use std::time::Duration;

use ros2_client::qos::{Durability, History, QosProfile, Reliability, WhenFull};

use crate::bag;

/// A topic's QoS: the parts ROS tools show and match on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Qos {
    pub reliable: bool,
    pub transient_local: bool,
    /// Keep-last depth.
    pub depth: usize,
    pub lifespan: Option<Duration>,
}

impl Qos {
    /// ROS's default: reliable, volatile, keep-last `depth`.
    pub const fn reliable(depth: usize) -> Qos {
        Qos {
            reliable: true,
            transient_local: false,
            depth,
            lifespan: None,
        }
    }

    /// ROS's sensor-data profile: best effort, volatile, keep-last 5.
    pub const fn sensor_data() -> Qos {
        Qos {
            reliable: false,
            ..Qos::reliable(5)
        }
    }

    /// A latched topic: reliable, transient-local, keep-last 1.
    pub const fn latched() -> Qos {
        Qos {
            transient_local: true,
            ..Qos::reliable(1)
        }
    }

    /// rclcpp's `/clock` subscription: best effort, keep-last 1.
    pub const fn clock() -> Qos {
        Qos {
            reliable: false,
            ..Qos::reliable(1)
        }
    }

    /// rcl's `/rosout`: reliable, transient-local, keep-last 1000, lifespan 10 s.
    pub const fn rosout() -> Qos {
        Qos {
            transient_local: true,
            lifespan: Some(Duration::from_secs(10)),
            ..Qos::reliable(1000)
        }
    }

    /// The ros2-client / RustDDS profile (ros2-client's defaults are not ROS's, so every
    /// field is set).
    pub fn to_dds(&self) -> QosProfile {
        QosProfile::subscription_default()
            .reliability(if self.reliable {
                Reliability::Reliable {
                    when_full: WhenFull::DEFAULT,
                }
            } else {
                Reliability::BestEffort
            })
            .durability(if self.transient_local {
                Durability::TransientLocal
            } else {
                Durability::Volatile
            })
            .history(History::KeepLast { depth: self.depth })
            .lifespan(self.lifespan)
    }

    /// The rosbag2 metadata profile (RMW enum values: reliability 1 reliable / 2 best
    /// effort, durability 1 transient-local / 2 volatile).
    pub fn to_bag(&self) -> bag::QosProfile {
        let mut q = bag::QosProfile::reliable(u32::try_from(self.depth).unwrap_or(u32::MAX));
        q.reliability = if self.reliable { 1 } else { 2 };
        q.durability = if self.transient_local { 1 } else { 2 };
        if let Some(l) = self.lifespan {
            q.lifespan.sec = i64::try_from(l.as_secs()).unwrap_or(i64::MAX);
            q.lifespan.nsec = u64::from(l.subsec_nanos());
        }
        q
    }
}

impl std::fmt::Display for Qos {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{}, {}, keep_last {}",
            if self.reliable {
                "reliable"
            } else {
                "best_effort"
            },
            if self.transient_local {
                "transient_local"
            } else {
                "volatile"
            },
            self.depth
        )?;
        if let Some(l) = self.lifespan {
            write!(f, ", lifespan {} s", l.as_secs_f64())?;
        }
        Ok(())
    }
}

/// A topic: its default name (relative names resolve in the node's namespace), its message
/// type, and its QoS where it is fixed (the inputs' reliability is a node parameter).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TopicSpec {
    pub name: &'static str,
    pub ros_type: &'static str,
    pub qos: Qos,
}

pub const TERRAIN_CLASS: TopicSpec = TopicSpec {
    name: "terrain_class",
    ros_type: "wheel_reconfig_msgs/msg/TerrainClass",
    qos: Qos::reliable(10),
};
pub const WHEEL_STATE: TopicSpec = TopicSpec {
    name: "wheel_state",
    ros_type: "wheel_reconfig_msgs/msg/WheelState",
    qos: Qos::reliable(10),
};
pub const WHEEL_RECONFIG: TopicSpec = TopicSpec {
    name: "wheel_reconfig",
    ros_type: "wheel_reconfig_msgs/msg/WheelReconfig",
    qos: Qos::latched(),
};
pub const PWM_SETPOINT: TopicSpec = TopicSpec {
    name: "pwm_setpoint",
    ros_type: "wheel_reconfig_msgs/msg/PwmSetpoint",
    qos: Qos::reliable(10),
};
pub const DIAGNOSTICS: TopicSpec = TopicSpec {
    name: "/diagnostics",
    ros_type: "diagnostic_msgs/msg/DiagnosticArray",
    qos: Qos::reliable(10),
};
pub const CLOCK: TopicSpec = TopicSpec {
    name: "/clock",
    ros_type: "rosgraph_msgs/msg/Clock",
    qos: Qos::clock(),
};
pub const ROSOUT: TopicSpec = TopicSpec {
    name: "/rosout",
    ros_type: "rcl_interfaces/msg/Log",
    qos: Qos::rosout(),
};

/// Every topic the node, plant and recorder use, in the recorder's default order.
pub const TOPICS: [TopicSpec; 6] = [
    TERRAIN_CLASS,
    WHEEL_STATE,
    WHEEL_RECONFIG,
    PWM_SETPOINT,
    DIAGNOSTICS,
    CLOCK,
];

#[cfg(test)]
mod tests {
    use super::*;
    use crate::msgs::{
        Clock, DiagnosticArray, PwmSetpoint, RosMessage, TerrainClass, WheelReconfig, WheelState,
    };

    #[test]
    fn declared_types_are_the_message_types() {
        let types = [
            TerrainClass::ros_type(),
            WheelState::ros_type(),
            WheelReconfig::ros_type(),
            PwmSetpoint::ros_type(),
            DiagnosticArray::ros_type(),
            Clock::ros_type(),
        ];
        for (t, want) in TOPICS.iter().zip(types) {
            assert_eq!(t.ros_type, want, "{}", t.name);
        }
    }

    #[test]
    fn one_qos_gives_matching_dds_and_bag_profiles() {
        let q = Qos::rosout();
        let d = q.to_dds();
        assert!(matches!(d.reliability, Reliability::Reliable { .. }));
        assert_eq!(d.durability, Durability::TransientLocal);
        assert_eq!(d.history, History::KeepLast { depth: 1000 });
        assert_eq!(d.lifespan, Some(Duration::from_secs(10)));
        let b = q.to_bag();
        assert_eq!((b.reliability, b.durability, b.depth), (1, 1, 1000));
        assert_eq!((b.lifespan.sec, b.lifespan.nsec), (10, 0));
        assert_eq!(Qos::latched().to_bag(), bag::QosProfile::latched(1));
        assert_eq!(Qos::reliable(10).to_bag(), bag::QosProfile::reliable(10));
        let s = Qos::sensor_data().to_bag();
        assert_eq!((s.reliability, s.durability, s.depth), (2, 2, 5));
        assert_eq!(
            Qos::latched().to_string(),
            "reliable, transient_local, keep_last 1"
        );
    }
}
