//! Reconfigurable wheel actuator (thesis 4.6.1): radius and width move together along a
//! coupling curve (the thesis sets lie on b = 0.35 − r), within a range and at a rate.
//! Wheel mass and spin inertia are held constant while the shape changes.

use serde::{Deserialize, Serialize};

use crate::error::{positive, Error, Result};

/// Actuator parameters (config `actuator:`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ActuatorConfig {
    pub radius_min_m: f64,
    pub radius_max_m: f64,
    /// Radius rate of change, m/s.
    pub rate_mps: f64,
    /// Coupling curve as (radius_m, width_m) points, radius increasing; linear between them.
    pub coupling_m: Vec<[f64; 2]>,
}

impl Default for ActuatorConfig {
    fn default() -> Self {
        ActuatorConfig {
            radius_min_m: 0.13,
            radius_max_m: 0.17,
            rate_mps: 0.01,
            coupling_m: vec![[0.13, 0.22], [0.17, 0.18]],
        }
    }
}

/// What the actuator is doing.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ActuatorStatus {
    Idle,
    Moving,
    Fault,
}

impl ActuatorConfig {
    /// Checks range, rate and that the coupling curve covers the range with positive widths.
    pub fn validate(&self) -> Result<()> {
        positive("actuator.radius_min_m", self.radius_min_m)?;
        positive("actuator.radius_max_m", self.radius_max_m)?;
        positive("actuator.rate_mps", self.rate_mps)?;
        if self.radius_max_m < self.radius_min_m {
            return Err(Error::InvalidParameter {
                what: "actuator.radius_max_m".into(),
                value: self.radius_max_m,
                reason: format!("must be at least radius_min_m ({})", self.radius_min_m),
            });
        }
        let c = &self.coupling_m;
        let ok = c.len() >= 2
            && c.windows(2).all(|w| w[1][0] > w[0][0])
            && c.iter()
                .all(|p| p[0].is_finite() && p[1].is_finite() && p[1] > 0.0);
        let covers = matches!((c.first(), c.last()), (Some(a), Some(b))
            if a[0] <= self.radius_min_m + 1e-12 && b[0] >= self.radius_max_m - 1e-12);
        if !(ok && covers) {
            return Err(Error::InvalidParameter {
                what: "actuator.coupling_m".into(),
                value: c.len() as f64,
                reason: "needs at least two [radius_m, width_m] points with increasing radius \
                         and positive width, covering radius_min_m..radius_max_m"
                    .into(),
            });
        }
        Ok(())
    }

    /// Width on the coupling curve at `radius_m` (linear interpolation, clamped at the ends).
    pub fn width_for(&self, radius_m: f64) -> f64 {
        let c = &self.coupling_m;
        let i = c.partition_point(|p| p[0] <= radius_m);
        match (i.checked_sub(1).and_then(|k| c.get(k)), c.get(i)) {
            (Some(a), Some(b)) => a[1] + (b[1] - a[1]) * (radius_m - a[0]) / (b[0] - a[0]),
            (Some(a), None) => a[1],
            (None, Some(b)) => b[1],
            (None, None) => 0.0,
        }
    }

    /// Checks a commanded radius against the range (error names the field).
    pub fn check_radius(&self, what: &str, radius_m: f64) -> Result<f64> {
        if radius_m.is_finite()
            && radius_m >= self.radius_min_m - 1e-12
            && radius_m <= self.radius_max_m + 1e-12
        {
            Ok(radius_m)
        } else {
            Err(Error::InvalidParameter {
                what: what.into(),
                value: radius_m,
                reason: format!(
                    "outside the wheel actuator's range {}..{} m",
                    self.radius_min_m, self.radius_max_m
                ),
            })
        }
    }
}

/// The actuator's state: one shared radius for all three wheels of the side.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Actuator {
    #[serde(skip)]
    config: ActuatorConfig,
    radius_m: f64,
    target_m: f64,
    faulted: bool,
}

impl Actuator {
    /// An idle actuator at `radius_m` (must be in range).
    pub fn new(config: ActuatorConfig, radius_m: f64) -> Result<Actuator> {
        config.validate()?;
        let r = config.check_radius("wheel radius_m", radius_m)?;
        Ok(Actuator {
            config,
            radius_m: r,
            target_m: r,
            faulted: false,
        })
    }

    /// Commands a new radius; out-of-range targets are rejected and leave the target as is.
    pub fn command(&mut self, radius_m: f64) -> Result<()> {
        self.target_m = self
            .config
            .check_radius("commanded wheel radius_m", radius_m)?;
        Ok(())
    }

    /// Marks the actuator faulted (it then holds its shape) or clears the fault.
    pub fn set_fault(&mut self, faulted: bool) {
        self.faulted = faulted;
    }

    /// Moves towards the target by at most rate·dt.
    pub fn step(&mut self, dt: f64) {
        if self.faulted {
            return;
        }
        let max = self.config.rate_mps * dt;
        let d = (self.target_m - self.radius_m).clamp(-max, max);
        self.radius_m += d;
    }

    pub fn status(&self) -> ActuatorStatus {
        if self.faulted {
            ActuatorStatus::Fault
        } else if (self.target_m - self.radius_m).abs() > 1e-12 {
            ActuatorStatus::Moving
        } else {
            ActuatorStatus::Idle
        }
    }

    pub fn radius_m(&self) -> f64 {
        self.radius_m
    }

    pub fn target_m(&self) -> f64 {
        self.target_m
    }

    pub fn width_m(&self) -> f64 {
        self.config.width_for(self.radius_m)
    }

    pub fn config(&self) -> &ActuatorConfig {
        &self.config
    }
}
