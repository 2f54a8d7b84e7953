//! PI trim on measured wheel speed, added to the motor-model feed-forward duty.

use super::params::PiParams;

/// One wheel's PI trim with anti-windup by conditional integration: the integral only moves
/// when doing so does not push an already saturated output (trim limit or ±100 % duty)
/// further into saturation; it is also clamped to the trim limit.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct PiTrim {
    integral_pct: f64,
}

impl PiTrim {
    /// The integral term, percent duty.
    pub fn integral_pct(&self) -> f64 {
        self.integral_pct
    }

    /// Clears the integral (new target, stop, stale input).
    pub fn reset(&mut self) {
        self.integral_pct = 0.0;
    }

    /// Total duty (percent, within ±100) for feed-forward `ff_pct`, speed error
    /// `error_rad_s` = target − measured, over `dt_s`.
    pub fn step(&mut self, p: &PiParams, ff_pct: f64, error_rad_s: f64, dt_s: f64) -> f64 {
        let limit = p.trim_limit_pct.abs();
        let prop = p.kp * error_rad_s;
        let candidate = (self.integral_pct + p.ki * error_rad_s * dt_s).clamp(-limit, limit);
        let raw_trim = prop + candidate;
        let trim = raw_trim.clamp(-limit, limit);
        let total = ff_pct + trim;
        let saturated_up = raw_trim > limit || total > 100.0;
        let saturated_down = raw_trim < -limit || total < -100.0;
        let grows_up = candidate > self.integral_pct;
        let grows_down = candidate < self.integral_pct;
        if !(saturated_up && grows_up || saturated_down && grows_down) {
            self.integral_pct = candidate;
        }
        let trim = (prop + self.integral_pct).clamp(-limit, limit);
        (ff_pct + trim).clamp(-100.0, 100.0)
    }
}
