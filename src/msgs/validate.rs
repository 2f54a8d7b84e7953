//! Input checks for received messages: NaN/inf/out-of-range values and array-length
//! mismatches are rejected with an error naming the field (`WheelState.radius_m[2]`).

use super::{PwmSetpoint, SoilParameters, TerrainClass, WheelReconfig, WheelState};
use crate::error::{in_range, non_negative, positive, Error, Result};

/// A message whose field values can be checked before use.
pub trait Validate {
    /// Returns the first invalid field, named `Type.field[index]`.
    fn validate(&self) -> Result<()>;
}

/// Checks that `value` is finite (any sign).
pub fn check_finite(what: impl Into<String>, value: f64) -> Result<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(Error::InvalidParameter {
            what: what.into(),
            value,
            reason: "must be a finite number".into(),
        })
    }
}

/// Checks that every per-wheel array has as many entries as `name`.
pub fn check_lengths(ty: &str, names: usize, arrays: &[(&str, usize)]) -> Result<()> {
    for (field, len) in arrays {
        if *len != names {
            return Err(Error::InvalidParameter {
                what: format!("{ty}.{field} length"),
                value: *len as f64,
                reason: format!("must equal the number of wheel names ({names})"),
            });
        }
    }
    Ok(())
}

/// Checks every value of a per-wheel array; the field name `Type.field[i]` is only built
/// for a value that fails (a valid message costs no allocation or formatting).
fn each(
    ty: &str,
    field: &str,
    values: &[f64],
    check: impl Fn(&'static str, f64) -> Result<f64>,
) -> Result<()> {
    for (i, v) in values.iter().enumerate() {
        if let Err(e) = check("", *v) {
            return Err(rename(e, format!("{ty}.{field}[{i}]")));
        }
    }
    Ok(())
}

/// The error of a check made with an empty name, with its name.
fn rename(e: Error, name: String) -> Error {
    match e {
        Error::InvalidParameter { value, reason, .. } => Error::InvalidParameter {
            what: name,
            value,
            reason,
        },
        other => other,
    }
}

fn duty(what: &'static str, v: f64) -> Result<f64> {
    in_range(what, v, -100.0, 100.0)
}

impl Validate for SoilParameters {
    fn validate(&self) -> Result<()> {
        positive("SoilParameters.n", self.n)?;
        check_finite("SoilParameters.kc", self.kc)?;
        non_negative("SoilParameters.kphi", self.kphi)?;
        non_negative("SoilParameters.cohesion_pa", self.cohesion_pa)?;
        in_range(
            "SoilParameters.friction_angle_deg",
            self.friction_angle_deg,
            0.0,
            89.0,
        )?;
        positive("SoilParameters.shear_modulus_m", self.shear_modulus_m)?;
        positive("SoilParameters.unit_weight_n_m3", self.unit_weight_n_m3)?;
        // The one rule for estimates: what the controller and the replay ground accept.
        crate::physics::Soil::from_estimate("", &self.estimate())?;
        Ok(())
    }
}

impl Validate for TerrainClass {
    fn validate(&self) -> Result<()> {
        in_range(
            "TerrainClass.confidence",
            f64::from(self.confidence),
            0.0,
            1.0,
        )?;
        in_range("TerrainClass.slope_deg", self.slope_deg, -90.0, 90.0)?;
        non_negative("TerrainClass.obstacle_height_m", self.obstacle_height_m)?;
        let unlabelled = self.soil.is_empty() || self.soil == "unknown";
        if unlabelled && !self.has_soil_parameters {
            return Err(Error::UnknownName {
                kind: "TerrainClass.soil",
                name: self.soil.clone(),
                known: "a soil label, or has_soil_parameters = true".into(),
            });
        }
        if self.has_soil_parameters {
            self.soil_parameters.validate()?;
        }
        Ok(())
    }
}

impl Validate for WheelState {
    fn validate(&self) -> Result<()> {
        let t = "WheelState";
        check_lengths(
            t,
            self.name.len(),
            &[
                ("radius_m", self.radius_m.len()),
                ("width_m", self.width_m.len()),
                ("angular_velocity_rad_s", self.angular_velocity_rad_s.len()),
                ("motor_current_a", self.motor_current_a.len()),
                ("duty_cycle", self.duty_cycle.len()),
                ("actuator_status", self.actuator_status.len()),
            ],
        )?;
        each(t, "radius_m", &self.radius_m, positive)?;
        each(t, "width_m", &self.width_m, positive)?;
        each(
            t,
            "angular_velocity_rad_s",
            &self.angular_velocity_rad_s,
            check_finite,
        )?;
        each(t, "motor_current_a", &self.motor_current_a, check_finite)?;
        each(t, "duty_cycle", &self.duty_cycle, duty)?;
        for (i, s) in self.actuator_status.iter().enumerate() {
            if *s > WheelState::FAULT {
                return Err(Error::InvalidParameter {
                    what: format!("{t}.actuator_status[{i}]"),
                    value: f64::from(*s),
                    reason: "must be IDLE (0), MOVING (1) or FAULT (2)".into(),
                });
            }
        }
        Ok(())
    }
}

impl Validate for WheelReconfig {
    fn validate(&self) -> Result<()> {
        let t = "WheelReconfig";
        check_lengths(
            t,
            self.name.len(),
            &[
                ("radius_m", self.radius_m.len()),
                ("width_m", self.width_m.len()),
            ],
        )?;
        each(t, "radius_m", &self.radius_m, positive)?;
        each(t, "width_m", &self.width_m, positive)?;
        if self.source > WheelReconfig::HOLD {
            return Err(Error::InvalidParameter {
                what: "WheelReconfig.source".into(),
                value: f64::from(self.source),
                reason: "must be TABLE (0), SIMULATED (1), FALLBACK (2) or HOLD (3)".into(),
            });
        }
        in_range("WheelReconfig.expected_slip", self.expected_slip, -1.0, 1.0)?;
        non_negative("WheelReconfig.expected_power_w", self.expected_power_w)?;
        non_negative("WheelReconfig.expected_egp_pa", self.expected_egp_pa)?;
        Ok(())
    }
}

impl Validate for PwmSetpoint {
    fn validate(&self) -> Result<()> {
        let t = "PwmSetpoint";
        check_lengths(t, self.name.len(), &[("duty_cycle", self.duty_cycle.len())])?;
        each(t, "duty_cycle", &self.duty_cycle, duty)
    }
}
