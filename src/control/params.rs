//! Every knob of the controller step, in one struct (the node fills it from ROS parameters).

use crate::error::{in_range, non_negative, positive, Error, Result};
use crate::msgs::DEFAULT_WHEEL_NAMES;
use crate::physics::Motor;

/// What to do when an input goes stale.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StaleAction {
    /// Zero PWM on every wheel and hold the wheel geometry.
    Stop,
    /// Keep the wheel geometry and the feed-forward duty (no PI trim without wheel state).
    Hold,
}

impl std::str::FromStr for StaleAction {
    type Err = String;
    fn from_str(s: &str) -> std::result::Result<Self, String> {
        match s {
            "stop" => Ok(StaleAction::Stop),
            "hold" => Ok(StaleAction::Hold),
            other => Err(format!("'{other}' is not 'stop' or 'hold'")),
        }
    }
}

/// PI trim gains and limits (duty percent per rad/s of speed error).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PiParams {
    pub enabled: bool,
    /// Proportional gain, %/(rad/s).
    pub kp: f64,
    /// Integral gain, %/(rad/s·s).
    pub ki: f64,
    /// |trim| never exceeds this, percent duty.
    pub trim_limit_pct: f64,
}

impl Default for PiParams {
    fn default() -> Self {
        PiParams {
            enabled: true,
            kp: 5.0,
            ki: 10.0,
            trim_limit_pct: 20.0,
        }
    }
}

/// Controller parameters.
#[derive(Debug, Clone, PartialEq)]
pub struct ControllerParams {
    /// Wheel names, in the order of every per-wheel array the controller writes.
    pub wheel_names: Vec<String>,
    /// Terrain labels below this confidence are ignored.
    pub confidence_threshold: f64,
    /// A new decision must stay the same this long before it is commanded (debounce), s.
    pub dwell_time_s: f64,
    /// Look-up hysteresis: fraction of a grid spacing ([`crate::table::Table::lookup`]).
    pub hysteresis: f64,
    /// `terrain_class` older than this is stale, s.
    pub terrain_timeout_s: f64,
    /// `wheel_state` older than this is stale, s.
    pub wheel_state_timeout_s: f64,
    pub stale_action: StaleAction,
    /// Commanded rover ground speed, m/s.
    pub target_speed_m_s: f64,
    /// Static vertical load per wheel, N (for the expected torque).
    pub wheel_load_n: f64,
    pub motor: Motor,
    pub pi: PiParams,
    /// Wheels within this of the target radius count as there, m.
    pub radius_tolerance_m: f64,
    /// An idle actuator that is not at the target gets the command again after this, s.
    pub retry_s: f64,
    /// Simulate on demand on a table miss (else fall back to the nearest entry at once).
    pub on_demand: bool,
    /// Bounded cache of on-demand results.
    pub cache_size: usize,
    /// `frame_id` of published headers.
    pub frame_id: String,
}

impl Default for ControllerParams {
    fn default() -> Self {
        ControllerParams {
            wheel_names: DEFAULT_WHEEL_NAMES.iter().map(|s| s.to_string()).collect(),
            confidence_threshold: 0.6,
            dwell_time_s: 1.0,
            hysteresis: 0.1,
            terrain_timeout_s: 2.0,
            wheel_state_timeout_s: 0.5,
            stale_action: StaleAction::Stop,
            target_speed_m_s: 0.1,
            wheel_load_n: 100.0,
            motor: Motor::default(),
            pi: PiParams::default(),
            radius_tolerance_m: 0.002,
            retry_s: 5.0,
            on_demand: true,
            cache_size: 64,
            frame_id: "base_link".into(),
        }
    }
}

impl ControllerParams {
    /// Checks every value; errors name the parameter.
    pub fn validate(&self) -> Result<()> {
        if self.wheel_names.is_empty() {
            return Err(Error::InvalidParameter {
                what: "wheel_names".into(),
                value: 0.0,
                reason: "needs at least one wheel name".into(),
            });
        }
        for (i, n) in self.wheel_names.iter().enumerate() {
            if n.is_empty() || self.wheel_names.iter().filter(|m| *m == n).count() > 1 {
                return Err(Error::InvalidParameter {
                    what: format!("wheel_names[{i}]"),
                    value: i as f64,
                    reason: format!("'{n}' must be non-empty and unique"),
                });
            }
        }
        in_range("confidence_threshold", self.confidence_threshold, 0.0, 1.0)?;
        non_negative("dwell_time_s", self.dwell_time_s)?;
        in_range("hysteresis", self.hysteresis, 0.0, 0.5)?;
        positive("terrain_timeout_s", self.terrain_timeout_s)?;
        positive("wheel_state_timeout_s", self.wheel_state_timeout_s)?;
        non_negative("target_speed_m_s", self.target_speed_m_s)?;
        positive("wheel_load_n", self.wheel_load_n)?;
        self.motor.validate()?;
        non_negative("pi.kp", self.pi.kp)?;
        non_negative("pi.ki", self.pi.ki)?;
        in_range("pi.trim_limit_pct", self.pi.trim_limit_pct, 0.0, 100.0)?;
        positive("radius_tolerance_m", self.radius_tolerance_m)?;
        positive("retry_s", self.retry_s)?;
        if self.cache_size == 0 {
            return Err(Error::InvalidParameter {
                what: "cache_size".into(),
                value: 0.0,
                reason: "must be at least 1".into(),
            });
        }
        Ok(())
    }
}
