//! A quasi-static single-wheel model of the rover: every wheel carries an equal share of the
//! weight and of the grade resistance, and its slip is the one at which the wheel's drawbar
//! pull (4.12) equals that share. Much cheaper than the full plant, it is the fallback model
//! for on-demand decisions and a cross-check of the plant's steady states.

use serde::{Deserialize, Serialize};

use super::build::CandidateSimulator;
use super::grid::{Candidate, RunSpec, TerrainKind};
use super::score::Metrics;
use crate::error::{positive, Error, Result};
use crate::physics::contact::{rigid_equilibrium, Equilibrium};
use crate::physics::{Motor, Soil, Wheel};

/// Parameters of the quasi-static model (defaults: thesis Table 4.1, one side of the rover).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SteadyStateSimulator {
    /// Mass carried by the modelled wheels, kg (57.42 kg: one side, Table 4.1).
    pub mass_kg: f64,
    /// Gravity, m/s² (Mars: 3.711).
    pub gravity_mps2: f64,
    /// Number of wheels sharing the mass.
    pub wheels: usize,
    /// Width on the coupling curve: b = width_sum_m − r (thesis sets: b = 0.35 − r).
    pub width_sum_m: f64,
    /// Length of a sinusoidal obstacle, m (its steepest grade is π·h/length).
    pub obstacle_length_m: f64,
    pub motor: Motor,
}

impl Default for SteadyStateSimulator {
    fn default() -> Self {
        SteadyStateSimulator {
            mass_kg: 57.42,
            gravity_mps2: 3.711,
            wheels: 3,
            width_sum_m: 0.35,
            obstacle_length_m: 1.2,
            motor: Motor::default(),
        }
    }
}

/// Steady operating point of one wheel on one grade.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct WheelPoint {
    pub slip: f64,
    pub normal_load_n: f64,
    pub equilibrium: Equilibrium,
    pub omega_rad_s: f64,
    pub speed_mps: f64,
    pub power_w: f64,
}

/// Largest slip searched; beyond it the wheel counts as stuck.
const SLIP_MAX: f64 = 0.95;

impl SteadyStateSimulator {
    /// Steady point of one wheel on a grade of `grade_rad` at duty `duty_pct`, or `None` when
    /// the wheel cannot climb it (stuck: not enough drawbar pull or motor torque).
    pub fn wheel_point(
        &self,
        soil: &Soil,
        wheel: &Wheel,
        grade_rad: f64,
        duty_pct: f64,
    ) -> Result<Option<WheelPoint>> {
        let weight = self.mass_kg * self.gravity_mps2 / self.wheels.max(1) as f64;
        let normal = weight * grade_rad.cos();
        let pull_needed = weight * grade_rad.sin();
        let pull =
            |s: f64| rigid_equilibrium(soil, wheel, normal, s).map(|e| e.forces.drawbar_pull_n);
        let (lo, hi) = (0.0, SLIP_MAX);
        let (p_lo, p_hi) = (pull(lo)?, pull(hi)?);
        let slip = if p_lo >= pull_needed {
            // Even the free-rolling wheel pulls enough (downhill): no driving slip needed.
            lo
        } else if p_hi < pull_needed {
            return Ok(None);
        } else {
            let mut conv = roots::SimpleConvergency {
                eps: 1e-7,
                max_iter: 80,
            };
            roots::find_root_brent(
                lo,
                hi,
                |s| pull(s).map(|p| p - pull_needed).unwrap_or(f64::NAN),
                &mut conv,
            )
            .map_err(|e| {
                Error::NoSolution(format!(
                    "{}: steady slip on {:.1}°: {e:?}",
                    soil.name,
                    grade_rad.to_degrees()
                ))
            })?
        };
        let eq = rigid_equilibrium(soil, wheel, normal, slip)?;
        let torque = eq.forces.torque_nm;
        let Some(omega) = self.motor_speed(duty_pct, torque) else {
            return Ok(None);
        };
        let out = self.motor.output(duty_pct, omega);
        Ok(Some(WheelPoint {
            slip,
            normal_load_n: normal,
            equilibrium: eq,
            omega_rad_s: omega,
            speed_mps: wheel.radius_m * omega * (1.0 - slip),
            power_w: out.power_w.max(0.0),
        }))
    }

    /// Wheel speed at which the motor at `duty_pct` delivers `torque_nm`, if it can.
    fn motor_speed(&self, duty_pct: f64, torque_nm: f64) -> Option<f64> {
        let wn = self.motor.no_load_speed_rad_s();
        let f = |w: f64| self.motor.torque(duty_pct, w) - torque_nm;
        if f(0.0) < 0.0 {
            return None;
        }
        let mut conv = roots::SimpleConvergency {
            eps: 1e-9,
            max_iter: 80,
        };
        roots::find_root_brent(0.0, wn, f, &mut conv).ok()
    }

    /// Grades (rad) a terrain presents: one for flat and slopes, samples of a sinusoidal
    /// bump's grade over its rising half for obstacles.
    fn grades(&self, terrain: TerrainKind) -> Vec<f64> {
        match terrain {
            TerrainKind::Flat => vec![0.0],
            TerrainKind::Slope { slope_deg } => vec![slope_deg.to_radians()],
            TerrainKind::Obstacle { height_m } => {
                // y = h/2·(1 − cos(2πx/L)) ⇒ dy/dx = (πh/L)·sin(2πx/L) over the rising half.
                let k = std::f64::consts::PI * height_m / self.obstacle_length_m;
                (0..8)
                    .map(|i| (k * (std::f64::consts::PI * (i as f64 + 0.5) / 8.0).sin()).atan())
                    .collect()
            }
        }
    }
}

impl CandidateSimulator for SteadyStateSimulator {
    fn simulate(
        &self,
        soil: &Soil,
        terrain: TerrainKind,
        candidate: Candidate,
        run: &RunSpec,
        cancel: &dyn Fn() -> bool,
    ) -> Result<Metrics> {
        let wheel = Wheel::new(candidate.radius_m, candidate.width_m)?;
        let grades = self.grades(terrain);
        let (mut slip, mut egp, mut power, mut stuck) = (0.0, 0.0, 0.0, false);
        for g in &grades {
            if cancel() {
                return Err(Error::Cancelled(format!("{} on {terrain}", soil.name)));
            }
            match self.wheel_point(soil, &wheel, *g, run.duty_pct)? {
                Some(p) => {
                    slip += p.slip;
                    egp += p.normal_load_n / (wheel.radius_m * wheel.width_m);
                    power += p.power_w * self.wheels as f64;
                }
                None => {
                    stuck = true;
                    slip += 1.0;
                }
            }
        }
        let n = grades.len().max(1) as f64;
        Ok(Metrics {
            slip: slip / n,
            egp_pa: egp / n,
            power_w: power / n,
            stuck,
        })
    }

    fn name(&self) -> &'static str {
        "steady"
    }

    fn width_for(&self, radius_m: f64) -> Result<f64> {
        positive(
            "candidate width (width_sum_m − radius)",
            self.width_sum_m - radius_m,
        )
    }

    fn inputs(&self) -> String {
        format!(
            "steady-state:{}",
            serde_json::to_string(self).unwrap_or_default()
        )
    }
}
