//! The replay report (`--report REPORT.json`, `--json`): SI units in every field name.

use serde::Serialize;

/// One committed reconfiguration of the replayed controller.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Reconfiguration {
    /// Seconds from the bag start.
    pub time_s: f64,
    pub from_radius_m: Option<f64>,
    pub to_radius_m: f64,
    pub from_width_m: Option<f64>,
    pub to_width_m: f64,
    /// `table`, `simulated` or `fallback`.
    pub source: String,
    pub terrain_key: String,
    pub reason: String,
}

/// Time the wheels spent at one size (the actuator idle at it).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ConfigurationTime {
    pub radius_m: f64,
    pub width_m: f64,
    pub time_s: f64,
}

/// A period in which the rover was stuck (the plant's rule, `plant::StuckDetector`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StuckEvent {
    pub start_s: f64,
    pub end_s: f64,
    pub duration_s: f64,
    pub reason: String,
}

/// A recorded decision the replay did not reproduce.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DecisionDifference {
    pub time_s: f64,
    pub recorded_radius_m: Option<f64>,
    pub recorded_source: String,
    pub replay_radius_m: Option<f64>,
    pub replay_source: Option<String>,
}

/// Recorded `wheel_reconfig` against the replay's decisions at the same time.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct ReconfigComparison {
    pub topic: String,
    pub recorded_messages: u64,
    /// Recorded non-HOLD decisions whose radius differs (by more than 0.1 mm) from the
    /// replay's commanded radius at that time.
    pub decisions_differing: u64,
    /// The first differences (at most 100).
    pub differences: Vec<DecisionDifference>,
}

/// Recorded `pwm_setpoint` against the replay's latest setpoint, wheel by wheel (by name).
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct PwmComparison {
    pub topic: String,
    pub recorded_messages: u64,
    pub compared_values: u64,
    pub max_abs_duty_difference_pct: f64,
    pub rms_duty_difference_pct: f64,
}

/// Recorded `wheel_state` against the simulated plant at the same time, wheel by wheel.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct WheelStateComparison {
    pub topic: String,
    pub recorded_messages: u64,
    pub compared_values: u64,
    pub rms_angular_velocity_difference_rad_s: f64,
    pub max_abs_angular_velocity_difference_rad_s: f64,
    pub rms_radius_difference_m: f64,
    pub max_abs_radius_difference_m: f64,
    /// When the largest differences were recorded, seconds from the bag start.
    pub max_abs_angular_velocity_difference_at_s: Option<f64>,
    pub max_abs_radius_difference_at_s: Option<f64>,
    /// Periods with the recorded radius more than 1 mm from the simulated one (at most 100).
    pub radius_apart: Vec<ApartPeriod>,
    /// Periods with a recorded wheel speed more than 0.5 rad/s from the simulated one.
    pub angular_velocity_apart: Vec<ApartPeriod>,
    /// With `--recorded-wheel-state` only: where the recorded state fed to the controller
    /// did not follow the replay (each is also a warning).
    pub divergences: Vec<Divergence>,
}

/// A period in which a recorded value stood apart from the simulated one.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct ApartPeriod {
    pub start_s: f64,
    pub end_s: f64,
    pub max_abs_difference: f64,
}

/// The recorded wheel state diverging from what the replay commanded or simulated.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct Divergence {
    /// `radius_not_following` (the recorded radius did not reach a command within the time
    /// the actuator needs) or `speeds_apart` (recorded wheel speeds apart from the plant's
    /// for over 1 s).
    pub kind: String,
    pub start_s: f64,
    pub end_s: f64,
    pub detail: String,
}

/// Comparisons against what the bag recorded (present only for recorded topics).
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct RecordedComparison {
    pub wheel_reconfig: Option<ReconfigComparison>,
    pub pwm_setpoint: Option<PwmComparison>,
    pub wheel_state: Option<WheelStateComparison>,
}

/// One input channel and what the replay did with it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ChannelReport {
    pub topic: String,
    #[serde(rename = "type")]
    pub ros_type: String,
    /// Messages inside the replayed window.
    pub messages: u64,
    /// Copied to the output bag byte for byte.
    pub passed_through: bool,
    /// `terrain_class`, `wheel_state`, `recorded wheel_reconfig`, … or `none`.
    pub used_as: String,
    /// Messages that could not be decoded.
    pub undecodable: u64,
    /// Why the channel was skipped or the first decoding error.
    pub warning: Option<String>,
}

/// Controller counters over the replay.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct ControllerReport {
    pub terrain_accepted: u64,
    pub terrain_rejected: u64,
    pub terrain_low_confidence: u64,
    pub wheel_state_accepted: u64,
    pub wheel_state_rejected: u64,
    pub simulations_requested: u64,
    pub simulations_done: u64,
    pub simulations_failed: u64,
    pub fallbacks: u64,
    /// The first rejection reasons (at most 20).
    pub rejections: Vec<String>,
}

/// The whole report.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ReplayReport {
    pub bag: String,
    pub output_bag: Option<String>,
    pub terrain_topic: String,
    pub terrain_topic_found: bool,
    pub terrain_messages: u64,
    /// `recorded` (the bag's wheel_state fed the controller), `simulated` or `none`.
    pub wheel_state_source: String,
    /// Replayed window, seconds from the bag's first message.
    pub start_s: f64,
    pub end_s: f64,
    /// Simulated plant time, s (0 when nothing was simulated).
    pub simulated_s: f64,
    pub plant_dt_s: f64,
    pub energy_j: f64,
    pub mean_power_w: f64,
    pub mean_slip: f64,
    pub max_slip: f64,
    pub mean_egp_pa: f64,
    pub distance_m: f64,
    /// Rise of the rover's centre of gravity, m.
    pub cg_height_gain_m: f64,
    /// Mass of the simulated (one-side) rover model, kg.
    pub rover_mass_kg: f64,
    /// m·g·Δh of the centre of gravity, J.
    pub gravity_work_j: f64,
    pub reconfiguration_count: u64,
    /// The reconfigurations (at most 10 000; the count is exact).
    pub reconfigurations: Vec<Reconfiguration>,
    pub time_per_configuration: Vec<ConfigurationTime>,
    /// Time the actuator spent moving, s.
    pub actuator_moving_s: f64,
    /// When the plant could not go on (tip-over, divergence), seconds from the bag start;
    /// the controller and the pass-through continue without it.
    pub plant_stopped_at_s: Option<f64>,
    pub plant_stopped_reason: Option<String>,
    /// Stuck periods, and the plant stopping (zero-length event).
    pub stuck_events: Vec<StuckEvent>,
    pub controller: ControllerReport,
    pub recorded: RecordedComparison,
    pub channels: Vec<ChannelReport>,
    pub messages_read: u64,
    pub messages_written: u64,
    pub warnings: Vec<String>,
}
