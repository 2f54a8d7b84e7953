//! The last check before a wheel command or wheel state leaves the node, the plant node or
//! the replay: whatever the table, an on-demand run or a bug produced, nothing goes out with
//! a radius or width outside the actuator's range, or a value that is not finite.
//!
//! Rule (a rover engineer would rather hold with a reason than move to a guess):
//! - a non-finite radius or width, mismatched array lengths, or a value more than
//!   [`CLAMP_TOLERANCE_M`] outside the range: the command is **refused** (not published; the
//!   wheels keep their last command) and the reason is returned for the log;
//! - a value outside the range by at most [`CLAMP_TOLERANCE_M`] (float rounding on the
//!   coupling curve): **clamped** onto the range;
//! - non-finite expected slip, power or EGP (informational fields): set to 0.

use crate::msgs::{WheelReconfig, WheelState};
use crate::plant::ActuatorConfig;

/// Largest excursion outside the actuator's range that is clamped rather than refused, m.
pub const CLAMP_TOLERANCE_M: f64 = 1e-6;

/// Width range of the coupling curve, m.
pub fn width_range(range: &ActuatorConfig) -> (f64, f64) {
    range
        .coupling_m
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
            (lo.min(p[1]), hi.max(p[1]))
        })
}

fn checked(what: &str, i: usize, v: f64, lo: f64, hi: f64) -> Result<f64, String> {
    if !v.is_finite() {
        return Err(format!("{what}[{i}] = {v} is not a finite number"));
    }
    if v < lo - CLAMP_TOLERANCE_M || v > hi + CLAMP_TOLERANCE_M {
        return Err(format!(
            "{what}[{i}] = {v} m is outside the wheel actuator's range {lo}..{hi} m"
        ));
    }
    Ok(v.clamp(lo, hi))
}

fn finite_or_zero(v: f64) -> f64 {
    if v.is_finite() {
        v
    } else {
        0.0
    }
}

/// A wheel command made safe to publish, or why it must not be (see the module rule).
pub fn safe_command(msg: &WheelReconfig, range: &ActuatorConfig) -> Result<WheelReconfig, String> {
    let n = msg.name.len();
    if n == 0 || msg.radius_m.len() != n || msg.width_m.len() != n {
        return Err(format!(
            "wheel command with {} names, {} radii and {} widths",
            n,
            msg.radius_m.len(),
            msg.width_m.len()
        ));
    }
    let (w_lo, w_hi) = width_range(range);
    let mut out = msg.clone();
    for (i, r) in out.radius_m.iter_mut().enumerate() {
        *r = checked("radius_m", i, *r, range.radius_min_m, range.radius_max_m)?;
    }
    for (i, w) in out.width_m.iter_mut().enumerate() {
        *w = checked("width_m", i, *w, w_lo, w_hi)?;
    }
    out.expected_slip = finite_or_zero(out.expected_slip);
    out.expected_power_w = finite_or_zero(out.expected_power_w);
    out.expected_egp_pa = finite_or_zero(out.expected_egp_pa);
    Ok(out)
}

/// A wheel state made safe to publish (same rule for radius and width; angular velocity,
/// current and duty must be finite, duty within ±100 %), or why it must not be.
pub fn safe_wheel_state(msg: &WheelState, range: &ActuatorConfig) -> Result<WheelState, String> {
    let (w_lo, w_hi) = width_range(range);
    let mut out = msg.clone();
    for (i, r) in out.radius_m.iter_mut().enumerate() {
        *r = checked("radius_m", i, *r, range.radius_min_m, range.radius_max_m)?;
    }
    for (i, w) in out.width_m.iter_mut().enumerate() {
        *w = checked("width_m", i, *w, w_lo, w_hi)?;
    }
    for (what, v) in [
        ("angular_velocity_rad_s", &out.angular_velocity_rad_s),
        ("motor_current_a", &out.motor_current_a),
        ("duty_cycle", &out.duty_cycle),
    ] {
        if let Some((i, x)) = v.iter().enumerate().find(|(_, x)| !x.is_finite()) {
            return Err(format!("{what}[{i}] = {x} is not a finite number"));
        }
    }
    for d in &mut out.duty_cycle {
        *d = d.clamp(-100.0, 100.0);
    }
    Ok(out)
}

/// [`safe_command`] against the shipped rover's actuator (`config/rover.yaml`), for the
/// node, which commands that rover.
pub fn safe_command_builtin(msg: &WheelReconfig) -> Result<WheelReconfig, String> {
    static RANGE: std::sync::OnceLock<Option<ActuatorConfig>> = std::sync::OnceLock::new();
    let range = RANGE.get_or_init(|| {
        crate::plant::RoverConfig::builtin()
            .ok()
            .map(|r| r.actuator)
    });
    match range {
        Some(range) => safe_command(msg, range),
        None => Err("the built-in rover configuration does not load".into()),
    }
}
