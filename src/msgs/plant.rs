//! `wheel_reconfig_msgs/msg/PlantState`: the simulated plant's ground truth (bag replay).

use super::{ros_message, Header};
use serde::{Deserialize, Serialize};

/// `wheel_reconfig_msgs/msg/PlantState`, field for field as in `msg/msg/PlantState.msg`;
/// per-wheel arrays are ordered rear, middle, front.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct PlantState {
    pub header: Header,
    pub time_s: f64,
    pub pivot_b_x_m: f64,
    pub pivot_b_y_m: f64,
    pub cg_x_m: f64,
    pub cg_y_m: f64,
    pub pitch_deg: f64,
    pub bogie_deg: f64,
    pub radius_m: f64,
    pub width_m: f64,
    /// 0 idle, 1 moving, 2 fault (as [`super::WheelState`]).
    pub actuator_status: u8,
    pub power_w: f64,
    pub energy_j: f64,
    pub distance_m: f64,
    pub wheel_name: Vec<String>,
    pub wheel_x_m: Vec<f64>,
    pub wheel_y_m: Vec<f64>,
    pub ground_y_m: Vec<f64>,
    pub sinkage_m: Vec<f64>,
    pub slip: Vec<f64>,
    pub drawbar_pull_n: Vec<f64>,
    pub normal_force_n: Vec<f64>,
    pub motor_torque_nm: Vec<f64>,
    pub motor_power_w: Vec<f64>,
    pub egp_pa: Vec<f64>,
    pub duty_cycle: Vec<f64>,
}

ros_message!(
    PlantState,
    "wheel_reconfig_msgs/msg/PlantState",
    "../../msg/msg/PlantState.msg",
    [Header]
);
