//! The full rocker-bogie plant as the table's candidate simulator: each candidate drives the
//! terrain of a cell from the thesis's start (rolling at the duty's steady speed, Figs
//! 4.19–4.23) for the grid's run, and its run metrics become the cell's metrics.

use super::build::CandidateSimulator;
use super::grid::{Candidate, RunSpec, TerrainKind};
use super::score::Metrics;
use crate::error::{Error, Result};
use crate::physics::Soil;
use crate::plant::{Drive, Plant, RoverConfig, Setup, Start, Terrain};

/// Steps between polls of the cancel flag.
const CANCEL_POLL_STEPS: u64 = 64;

/// Candidate simulator over [`Plant`].
#[derive(Debug, Clone)]
pub struct PlantSimulator {
    pub rover: RoverConfig,
    pub start: Start,
}

impl PlantSimulator {
    /// The shipped rover (`config/rover.yaml`, compiled in), starting in motion.
    pub fn builtin() -> Result<PlantSimulator> {
        Ok(PlantSimulator::on(RoverConfig::builtin()?))
    }

    /// `rover`, starting in motion (the table's start).
    pub fn on(rover: RoverConfig) -> PlantSimulator {
        PlantSimulator {
            rover,
            start: Start::Moving,
        }
    }

    /// The terrain spec of a cell (`flat`, `slope:DEG`, `bump:HEIGHT`), as `simulate` takes it.
    pub fn terrain_spec(terrain: TerrainKind) -> String {
        terrain.to_string()
    }
}

impl CandidateSimulator for PlantSimulator {
    fn simulate(
        &self,
        soil: &Soil,
        terrain: TerrainKind,
        candidate: Candidate,
        run: &RunSpec,
        cancel: &dyn Fn() -> bool,
    ) -> Result<Metrics> {
        let ground = Terrain::from_spec(&Self::terrain_spec(terrain), soil.clone())?;
        let setup = Setup {
            radius_m: candidate.radius_m,
            width_m: Some(candidate.width_m),
            dt_s: run.dt_s,
            start: self.start,
            drive: Drive::Duty(run.duty_pct),
        };
        let mut plant = Plant::new(self.rover.clone(), ground, setup)?;
        let steps = (run.duration_s / run.dt_s).round().max(1.0) as u64;
        for n in 0..steps {
            if n % CANCEL_POLL_STEPS == 0 && cancel() {
                return Err(Error::Cancelled(format!(
                    "{} on {terrain} with r = {} m",
                    soil.name, candidate.radius_m
                )));
            }
            match plant.step() {
                Ok(_) => {}
                // Tipping over is an outcome of the terrain: the candidate is disqualified.
                Err(Error::TippedOver { .. }) => {
                    let m = plant.metrics();
                    return Ok(Metrics {
                        slip: 1.0,
                        egp_pa: m.mean_egp_pa,
                        power_w: m.mean_power_w.max(0.0),
                        stuck: true,
                    });
                }
                Err(e) => return Err(e),
            }
        }
        let m = plant.metrics();
        Ok(Metrics {
            slip: m.mean_slip.iter().map(|s| s.abs()).sum::<f64>() / 3.0,
            egp_pa: m.mean_egp_pa,
            power_w: m.mean_power_w.max(0.0),
            stuck: m.stuck,
        })
    }

    fn name(&self) -> &'static str {
        "plant"
    }

    fn width_for(&self, radius_m: f64) -> Result<f64> {
        self.rover
            .actuator
            .check_radius("candidate radius_m", radius_m)?;
        Ok(self.rover.actuator.width_for(radius_m))
    }

    fn rover(&self) -> Option<&RoverConfig> {
        Some(&self.rover)
    }

    fn inputs(&self) -> String {
        format!(
            "plant:{:?}:{}",
            self.start,
            serde_json::to_string(&self.rover).unwrap_or_default()
        )
    }
}
