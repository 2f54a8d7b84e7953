//! Rover configuration (`config/rover.yaml`): geometry, masses, motor, contact, actuator.

use serde::{Deserialize, Serialize};
use std::path::Path;

use super::actuator::ActuatorConfig;
use super::dynamics::{ContactParams, JointLimits};
use super::geometry::{Geometry, Masses};
use super::terrain::line_of_nth;
use crate::error::{positive, Error, Result};
use crate::physics::Motor;

/// The shipped configuration (thesis Table 4.1).
pub const DEFAULT_ROVER_YAML: &str = include_str!("../../config/rover.yaml");

/// Everything the plant needs besides terrain and run options.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RoverConfig {
    pub geometry: Geometry,
    pub masses: Masses,
    /// Gravity, m/s² (the appendix uses Mars, 3.711).
    pub gravity_mps2: f64,
    /// Spin inertia of one wheel about its axle, kg·m² (held constant when it reshapes).
    pub wheel_spin_inertia_kgm2: f64,
    pub contact: ContactParams,
    /// Bogie stops (the built-in ones when absent).
    #[serde(default)]
    pub joints: JointLimits,
    pub motor: Motor,
    pub actuator: ActuatorConfig,
}

impl RoverConfig {
    /// The built-in configuration.
    pub fn builtin() -> Result<RoverConfig> {
        RoverConfig::from_yaml_str(DEFAULT_ROVER_YAML, Path::new("config/rover.yaml"))
    }

    /// Reads and validates a rover file.
    pub fn from_file(path: &Path) -> Result<RoverConfig> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        RoverConfig::from_yaml_str(&text, path)
    }

    /// Parses and validates; errors name the file, key and line.
    pub fn from_yaml_str(text: &str, origin: &Path) -> Result<RoverConfig> {
        let cfg: RoverConfig =
            serde_yaml::from_str(text).map_err(|e| Error::yaml_in(origin, text, &e))?;
        cfg.validate().map_err(|e| {
            let key = match &e {
                Error::InvalidParameter { what, .. } => {
                    what.rsplit(['.', ' ']).next().unwrap_or("").to_string()
                }
                _ => String::new(),
            };
            Error::Config {
                file: origin.to_path_buf(),
                line: if key.is_empty() {
                    None
                } else {
                    line_of_nth(text, &key, 0)
                },
                msg: e.to_string(),
            }
        })?;
        Ok(cfg)
    }

    /// Checks every section (geometry closes, masses positive, motor, actuator, contact).
    pub fn validate(&self) -> Result<()> {
        self.check_ranges()?;
        self.geometry.validate()?;
        self.geometry.mass_model(&self.masses)?;
        positive("gravity_mps2", self.gravity_mps2)?;
        positive("wheel_spin_inertia_kgm2", self.wheel_spin_inertia_kgm2)?;
        crate::error::non_negative("contact.damping_n_s_per_m", self.contact.damping_n_s_per_m)?;
        positive("contact.rest_speed_mps", self.contact.rest_speed_mps)?;
        crate::error::non_negative(
            "contact.shear_damping_n_s_per_m",
            self.contact.shear_damping_n_s_per_m,
        )?;
        let [lo, hi] = self.joints.bogie_deg;
        crate::error::in_range("joints.bogie_deg", lo, -90.0, 0.0)?;
        crate::error::in_range("joints.bogie_deg", hi, 0.0, 90.0)?;
        positive(
            "joints.stop_stiffness_nm_per_rad",
            self.joints.stop_stiffness_nm_per_rad,
        )?;
        crate::error::non_negative(
            "joints.stop_damping_nm_s_per_rad",
            self.joints.stop_damping_nm_s_per_rad,
        )?;
        self.motor.validate()?;
        self.actuator.validate()?;
        let r_max = self.actuator.radius_max_m;
        let gap = self
            .geometry
            .wheelbase_rear_m
            .min(self.geometry.wheelbase_front_m);
        if 2.0 * r_max >= gap {
            return Err(Error::InvalidParameter {
                what: "actuator.radius_max_m".into(),
                value: r_max,
                reason: format!("wheels of this radius would overlap on a {gap} m wheel base"),
            });
        }
        Ok(())
    }

    /// Plausibility ranges of every number, naming the key: values far outside them (1e308
    /// volts) are typing errors that would otherwise run and report `inf`.
    fn check_ranges(&self) -> Result<()> {
        use crate::error::in_range;
        let g = &self.geometry;
        for (k, v) in [
            ("geometry.design_radius_m", g.design_radius_m),
            ("geometry.wheelbase_rear_m", g.wheelbase_rear_m),
            ("geometry.wheelbase_front_m", g.wheelbase_front_m),
            ("geometry.bogie_pivot_m[0]", g.bogie_pivot_m[0]),
            ("geometry.bogie_pivot_m[1]", g.bogie_pivot_m[1]),
            ("geometry.rocker_pivot_m[0]", g.rocker_pivot_m[0]),
            ("geometry.rocker_pivot_m[1]", g.rocker_pivot_m[1]),
            ("geometry.chassis_cg_m[0]", g.chassis_cg_m[0]),
            ("geometry.chassis_cg_m[1]", g.chassis_cg_m[1]),
            ("geometry.chassis_gyration_m", g.chassis_gyration_m),
        ] {
            in_range(k, v, -100.0, 100.0)?;
        }
        let m = &self.masses;
        in_range(
            "masses.link_density_kg_per_m",
            m.link_density_kg_per_m,
            0.0,
            1e4,
        )?;
        in_range("masses.wheel_kg", m.wheel_kg, 0.0, 1e5)?;
        in_range("masses.motor_kg", m.motor_kg, 0.0, 1e5)?;
        in_range("masses.chassis_kg", m.chassis_kg, 0.0, 1e6)?;
        in_range("gravity_mps2", self.gravity_mps2, 0.01, 100.0)?;
        in_range(
            "wheel_spin_inertia_kgm2",
            self.wheel_spin_inertia_kgm2,
            0.0,
            1e4,
        )?;
        in_range(
            "contact.damping_n_s_per_m",
            self.contact.damping_n_s_per_m,
            0.0,
            1e9,
        )?;
        in_range(
            "contact.rest_speed_mps",
            self.contact.rest_speed_mps,
            0.0,
            10.0,
        )?;
        let mo = &self.motor;
        in_range("motor.voltage_v", mo.voltage_v, 0.0, 10_000.0)?;
        in_range("motor.stall_torque_nm", mo.stall_torque_nm, 0.0, 1e6)?;
        in_range("motor.no_load_speed_rpm", mo.no_load_speed_rpm, 0.0, 1e6)?;
        in_range("motor.stall_current_a", mo.stall_current_a, 0.0, 1e5)?;
        in_range("motor.no_load_current_a", mo.no_load_current_a, 0.0, 1e5)?;
        let a = &self.actuator;
        in_range("actuator.radius_min_m", a.radius_min_m, 0.0, 10.0)?;
        in_range("actuator.radius_max_m", a.radius_max_m, 0.0, 10.0)?;
        in_range("actuator.rate_mps", a.rate_mps, 0.0, 10.0)?;
        Ok(())
    }
}
