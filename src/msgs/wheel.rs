//! `wheel_reconfig_msgs`: the node's own messages, field for field as in `msg/msg/*.msg`.

use super::cdr::{DecodeInto, Reader};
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

impl TerrainClass {
    /// Makes `self` equal to `src`, reusing its strings.
    pub fn assign_from(&mut self, src: &TerrainClass) {
        let TerrainClass {
            header,
            soil,
            confidence,
            slope_deg,
            obstacle_height_m,
            has_soil_parameters,
            soil_parameters,
        } = src;
        self.header.stamp = header.stamp;
        self.header.frame_id.clone_from(&header.frame_id);
        self.soil.clone_from(soil);
        self.confidence = *confidence;
        self.slope_deg = *slope_deg;
        self.obstacle_height_m = *obstacle_height_m;
        self.has_soil_parameters = *has_soil_parameters;
        let SoilParameters {
            header: sh,
            n,
            kc,
            kphi,
            cohesion_pa,
            friction_angle_deg,
            shear_modulus_m,
            unit_weight_n_m3,
        } = soil_parameters;
        let p = &mut self.soil_parameters;
        p.header.stamp = sh.stamp;
        p.header.frame_id.clone_from(&sh.frame_id);
        p.n = *n;
        p.kc = *kc;
        p.kphi = *kphi;
        p.cohesion_pa = *cohesion_pa;
        p.friction_angle_deg = *friction_angle_deg;
        p.shear_modulus_m = *shear_modulus_m;
        p.unit_weight_n_m3 = *unit_weight_n_m3;
    }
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

    /// Makes `self` equal to `src`, reusing its strings and arrays (`clone_from` as the
    /// derived `Clone` does not give it).
    pub fn assign_from(&mut self, src: &WheelState) {
        let WheelState {
            header,
            name,
            radius_m,
            width_m,
            angular_velocity_rad_s,
            motor_current_a,
            duty_cycle,
            actuator_status,
        } = src;
        self.header.stamp = header.stamp;
        self.header.frame_id.clone_from(&header.frame_id);
        self.name.clone_from(name);
        self.radius_m.clone_from(radius_m);
        self.width_m.clone_from(width_m);
        self.angular_velocity_rad_s
            .clone_from(angular_velocity_rad_s);
        self.motor_current_a.clone_from(motor_current_a);
        self.duty_cycle.clone_from(duty_cycle);
        self.actuator_status.clone_from(actuator_status);
    }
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

/// `std_msgs/Header` fields in CDR order.
fn read_header(r: &mut Reader<'_>, h: &mut Header) -> Option<()> {
    h.stamp.sec = r.i32()?;
    h.stamp.nanosec = r.u32()?;
    r.string_into(&mut h.frame_id)
}

impl DecodeInto for WheelState {
    fn read_into(r: &mut Reader<'_>, m: &mut Self) -> Option<()> {
        read_header(r, &mut m.header)?;
        r.strings_into(&mut m.name)?;
        r.f64s_into(&mut m.radius_m)?;
        r.f64s_into(&mut m.width_m)?;
        r.f64s_into(&mut m.angular_velocity_rad_s)?;
        r.f64s_into(&mut m.motor_current_a)?;
        r.f64s_into(&mut m.duty_cycle)?;
        r.u8s_into(&mut m.actuator_status)
    }
}

impl DecodeInto for TerrainClass {
    fn read_into(r: &mut Reader<'_>, m: &mut Self) -> Option<()> {
        read_header(r, &mut m.header)?;
        r.string_into(&mut m.soil)?;
        m.confidence = r.f32()?;
        m.slope_deg = r.f64()?;
        m.obstacle_height_m = r.f64()?;
        m.has_soil_parameters = r.bool()?;
        let p = &mut m.soil_parameters;
        read_header(r, &mut p.header)?;
        p.n = r.f64()?;
        p.kc = r.f64()?;
        p.kphi = r.f64()?;
        p.cohesion_pa = r.f64()?;
        p.friction_angle_deg = r.f64()?;
        p.shear_modulus_m = r.f64()?;
        p.unit_weight_n_m3 = r.f64()?;
        Some(())
    }
}
