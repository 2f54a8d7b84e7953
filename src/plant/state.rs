//! What the plant reports at each step: the rover's pose and each wheel's contact, slip,
//! forces and motor (thesis 4.5.1 outputs).

use serde::Serialize;

use super::actuator::ActuatorStatus;
use crate::physics::contact::ContactAngles;
use crate::physics::motor::MotorOutput;

/// One wheel's outputs.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct WheelState {
    pub centre_m: [f64; 2],
    pub velocity_mps: [f64; 2],
    pub omega_rad_s: f64,
    pub duty_pct: f64,
    pub in_contact: bool,
    pub sinkage_m: f64,
    pub angles: ContactAngles,
    pub slip: f64,
    pub drawbar_pull_n: f64,
    pub normal_force_n: f64,
    pub soil_torque_nm: f64,
    pub force_world_n: [f64; 2],
    pub ground_slope_deg: f64,
    pub motor: MotorOutput,
    /// Effective ground pressure F_n/(r·b) (appendix), Pa.
    pub egp_pa: f64,
    /// Index of the soil under the wheel ([`Terrain::soil`](super::Terrain::soil)).
    pub soil_index: usize,
}

/// Outputs of one step.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PlantState {
    pub time_s: f64,
    pub pivot_b_m: [f64; 2],
    pub pivot_a_m: [f64; 2],
    /// Pitch of the rocker+chassis (4.37), degrees, nose up positive.
    pub pitch_deg: f64,
    /// Bogie angle relative to the rocker, degrees.
    pub bogie_deg: f64,
    pub cg_m: [f64; 2],
    pub wheels: [WheelState; 3],
    pub radius_m: f64,
    pub width_m: f64,
    pub actuator: ActuatorStatus,
    /// Electrical input of the three motors, W.
    pub power_w: f64,
}
