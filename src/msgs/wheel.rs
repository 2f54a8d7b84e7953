//! `wheel_reconfig_msgs`: the node's own messages, field for field as in `msg/msg/*.msg`.

use super::{ros_message, Header};
use serde::{Deserialize, Serialize};

/// Wheel names in the order the node uses when none are given.
pub const DEFAULT_WHEEL_NAMES: [&str; 6] = [
    "front_left",
    "middle_left",
    "rear_left",
    "front_right",
    "middle_right",
    "rear_right",
];

/// `wheel_reconfig_msgs/msg/SoilParameters`: Bekker–Wong / Janosi parameters (4.1–4.14), SI.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct SoilParameters {
    pub header: Header,
    pub n: f64,
    pub kc: f64,
    pub kphi: f64,
    pub cohesion_pa: f64,
    pub friction_angle_deg: f64,
    pub shear_modulus_m: f64,
    pub unit_weight_n_m3: f64,
}

/// `wheel_reconfig_msgs/msg/TerrainClass`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct TerrainClass {
    pub header: Header,
    /// Soil label (`dry_sand`, …); empty or `unknown` when only parameters are known.
    pub soil: String,
    /// Label confidence, 0–1.
    pub confidence: f32,
    /// Slope along the heading (deg), positive uphill.
    pub slope_deg: f64,
    pub obstacle_height_m: f64,
    pub has_soil_parameters: bool,
    pub soil_parameters: SoilParameters,
}

/// `wheel_reconfig_msgs/msg/WheelState`: arrays have one entry per `name`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct WheelState {
    pub header: Header,
    pub name: Vec<String>,
    pub radius_m: Vec<f64>,
    pub width_m: Vec<f64>,
    pub angular_velocity_rad_s: Vec<f64>,
    pub motor_current_a: Vec<f64>,
    /// Percent, −100 to 100.
    pub duty_cycle: Vec<f64>,
    /// [`WheelState::IDLE`], [`WheelState::MOVING`] or [`WheelState::FAULT`].
    pub actuator_status: Vec<u8>,
}

impl SoilParameters {
    /// The estimate it carries, for [`crate::physics::Soil::from_estimate`].
    pub fn estimate(&self) -> crate::physics::SoilEstimate {
        crate::physics::SoilEstimate {
            n: self.n,
            kc: self.kc,
            kphi: self.kphi,
            cohesion_pa: self.cohesion_pa,
            friction_angle_deg: self.friction_angle_deg,
            shear_modulus_m: self.shear_modulus_m,
            unit_weight_n_m3: self.unit_weight_n_m3,
        }
    }
}

impl WheelState {
    pub const IDLE: u8 = 0;
    pub const MOVING: u8 = 1;
    pub const FAULT: u8 = 2;
}

/// `wheel_reconfig_msgs/msg/WheelReconfig`: the target geometry per wheel.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct WheelReconfig {
    pub header: Header,
    pub name: Vec<String>,
    pub radius_m: Vec<f64>,
    pub width_m: Vec<f64>,
    /// [`WheelReconfig::TABLE`], `SIMULATED`, `FALLBACK` or `HOLD`.
    pub source: u8,
    pub terrain_key: String,
    pub expected_slip: f64,
    pub expected_power_w: f64,
    pub expected_egp_pa: f64,
    pub reason: String,
}

impl WheelReconfig {
    pub const TABLE: u8 = 0;
    pub const SIMULATED: u8 = 1;
    pub const FALLBACK: u8 = 2;
    pub const HOLD: u8 = 3;
}

/// `wheel_reconfig_msgs/msg/PwmSetpoint`: drive duty per wheel (percent, −100 to 100).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct PwmSetpoint {
    pub header: Header,
    pub name: Vec<String>,
    pub duty_cycle: Vec<f64>,
}

ros_message!(
    SoilParameters,
    "wheel_reconfig_msgs/msg/SoilParameters",
    "../../msg/msg/SoilParameters.msg",
    [Header]
);
ros_message!(
    TerrainClass,
    "wheel_reconfig_msgs/msg/TerrainClass",
    "../../msg/msg/TerrainClass.msg",
    [Header, SoilParameters]
);
ros_message!(
    WheelState,
    "wheel_reconfig_msgs/msg/WheelState",
    "../../msg/msg/WheelState.msg",
    [Header]
);
ros_message!(
    WheelReconfig,
    "wheel_reconfig_msgs/msg/WheelReconfig",
    "../../msg/msg/WheelReconfig.msg",
    [Header]
);
ros_message!(
    PwmSetpoint,
    "wheel_reconfig_msgs/msg/PwmSetpoint",
    "../../msg/msg/PwmSetpoint.msg",
    [Header]
);
