//! The full rocker-bogie plant as the table's candidate simulator: each candidate drives the
//! terrain of a cell from the thesis's start (rolling at the duty's steady speed, Figs
//! 4.19–4.23) for the grid's run, and its run metrics become the cell's metrics.
//!
//! For on-demand decisions ([`PlantSimulator::for_on_demand`]) a run may end early: once
//! every wheel is on ground that stays the same for the rest of the run and the per-step
//! outputs have settled, the remaining steps would repeat the last window, so the run's
//! means are completed with that window's means instead of being simulated.

use super::build::CandidateSimulator;
use super::grid::{Candidate, RunSpec, TerrainKind};
use super::score::Metrics;
use crate::error::{Error, Result};
use crate::physics::{ContactModel, ContactTable, Soil};
use crate::plant::{
    Drive, Plant, PlantState, RoverConfig, RunSums, Setup, Start, Terrain, STUCK_SLIP,
};

/// Steps between polls of the cancel flag.
const CANCEL_POLL_STEPS: u64 = 64;

/// Length of the windows the early stop compares, s.
const SETTLE_WINDOW_S: f64 = 0.5;
/// Largest relative change of every window mean between two consecutive windows for the
/// outputs to count as settled.
const SETTLE_TOL: f64 = 2e-3;
/// Absolute floor of that comparison (slip, W, Pa near zero).
const SETTLE_FLOOR: [f64; 3] = [2e-4, 0.02, 2.0];
/// Sampling of the ground ahead when checking that it stays the same, m.
const GROUND_SAMPLE_M: f64 = 0.01;

/// Candidate simulator over [`Plant`].
#[derive(Debug, Clone)]
pub struct PlantSimulator {
    pub rover: RoverConfig,
    pub start: Start,
    /// Rolling-contact model of the runs.
    pub contact: ContactModel,
    /// End a run once its outputs have settled on ground that no longer changes.
    pub early_stop: bool,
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
            contact: ContactModel::Exact,
            early_stop: false,
        }
    }

    /// The same rover as on-demand decisions run it: tabulated contact and runs that end
    /// when their metrics have settled (docs/contact_model.md).
    pub fn for_on_demand(&self) -> PlantSimulator {
        PlantSimulator {
            contact: ContactModel::Tabulated,
            early_stop: true,
            ..self.clone()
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
        let mut plant = Plant::with_contact(self.rover.clone(), ground, setup, self.contact)?;
        let steps = (run.duration_s / run.dt_s).round().max(1.0) as u64;
        let window = ((SETTLE_WINDOW_S / run.dt_s).round() as u64).max(1);
        let mut settle = Settling::default();
        for n in 0..steps {
            if n % CANCEL_POLL_STEPS == 0 && cancel() {
                return Err(Error::Cancelled(format!(
                    "{} on {terrain} with r = {} m",
                    soil.name, candidate.radius_m
                )));
            }
            match plant.step() {
                Ok(out) if self.early_stop => {
                    settle.add(out);
                    if (n + 1) % window == 0 && settle.close_window(out) {
                        let remaining = steps - (n + 1);
                        if remaining > 0 && ground_stays(&plant, remaining as f64 * run.dt_s) {
                            return Ok(settle.completed(
                                &plant.sums(),
                                run.dt_s,
                                remaining,
                                plant.metrics().stuck,
                            ));
                        }
                    }
                }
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

    fn for_on_demand(&self) -> Option<Box<dyn CandidateSimulator>> {
        Some(Box::new(PlantSimulator::for_on_demand(self)))
    }

    fn on_demand_table_bytes(&self) -> usize {
        match PlantSimulator::for_on_demand(self).contact {
            ContactModel::Tabulated => ContactTable::RESERVE_BYTES,
            ContactModel::Exact => 0,
        }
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
        // The quadrature's full runs keep the text (and so the fingerprint) they always had.
        let mut options = String::new();
        if self.contact != ContactModel::Exact {
            options.push_str(&format!("contact={}:", self.contact));
        }
        if self.early_stop {
            options.push_str("early_stop:");
        }
        format!(
            "plant:{:?}:{options}{}",
            self.start,
            serde_json::to_string(&self.rover).unwrap_or_default()
        )
    }
}

/// The means of the last two windows of steps (the run's own sums are the plant's,
/// [`Plant::sums`]).
#[derive(Debug, Clone, Default)]
struct Settling {
    /// Current window: Σ slip per wheel, Σ egp, Σ power, steps, all wheels in contact.
    win: ([f64; 3], f64, f64, u64, bool),
    /// Means of the last closed window: slip per wheel, egp per wheel-step, power.
    last: Option<([f64; 3], f64, f64)>,
    /// The last two windows agreed.
    steady: Option<([f64; 3], f64, f64)>,
}

impl Settling {
    fn add(&mut self, o: &PlantState) {
        if self.win.3 == 0 {
            self.win.4 = true;
        }
        for (i, w) in o.wheels.iter().enumerate() {
            if w.in_contact {
                self.win.0[i] += w.slip;
                self.win.1 += w.egp_pa;
            } else {
                self.win.4 = false;
            }
        }
        self.win.2 += o.power_w;
        self.win.3 += 1;
    }

    /// Closes the current window; true when it agrees with the previous one, every wheel
    /// stayed in contact, no wheel is near the stuck slip and the rover moves.
    fn close_window(&mut self, o: &PlantState) -> bool {
        let (slip, egp, power, n, contact) = std::mem::take(&mut self.win);
        let k = n.max(1) as f64;
        let mean = (slip.map(|s| s / k), egp / (3.0 * k), power / k);
        let agree =
            |a: f64, b: f64, floor: f64| (a - b).abs() <= SETTLE_TOL * a.abs().max(b.abs()) + floor;
        let moving = o.wheels.iter().all(|w| w.velocity_mps[0] > 0.01);
        let calm = mean.0.iter().all(|s| s.abs() < 0.8 * STUCK_SLIP);
        self.steady = match self.last {
            Some(l)
                if contact
                    && moving
                    && calm
                    && (0..3).all(|i| agree(mean.0[i], l.0[i], SETTLE_FLOOR[0]))
                    && agree(mean.1, l.1, SETTLE_FLOOR[2])
                    && agree(mean.2, l.2, SETTLE_FLOOR[1]) =>
            {
                Some(mean)
            }
            _ => None,
        };
        self.last = Some(mean);
        self.steady.is_some()
    }

    /// The metrics of the whole run of steps `dt` whose sums so far are `sums`, the
    /// `remaining` steps taken as the last window.
    fn completed(&self, sums: &RunSums, dt: f64, remaining: u64, stuck: bool) -> Metrics {
        let (slip, egp, power) = self.steady.unwrap_or(([0.0; 3], 0.0, 0.0));
        let r = remaining as f64;
        let mean_slip: f64 = (0..3)
            .map(|i| {
                ((sums.slip_sum[i] + slip[i] * r) / (sums.slip_n[i] as f64 + r).max(1.0)).abs()
            })
            .sum::<f64>()
            / 3.0;
        let egp_pa = (sums.egp_sum + egp * 3.0 * r) / (sums.egp_n as f64 + 3.0 * r).max(1.0);
        let t = (sums.steps as f64 + r) * dt;
        let power_w = (sums.energy_j + power * r * dt) / t.max(1e-12);
        Metrics {
            slip: mean_slip,
            egp_pa,
            power_w: power_w.max(0.0),
            stuck,
        }
    }
}

/// Whether the ground under the wheels stays one straight line of one soil for the next
/// `seconds` of travel (at up to twice the current speed, at least 5 cm).
fn ground_stays(plant: &Plant, seconds: f64) -> bool {
    let o = plant.state();
    let r = o.radius_m;
    let speed = o
        .wheels
        .iter()
        .map(|w| w.velocity_mps[0].abs())
        .fold(0.0, f64::max);
    let x0 = o
        .wheels
        .iter()
        .map(|w| w.centre_m[0])
        .fold(f64::INFINITY, f64::min)
        - 1.1 * r;
    let x1 = o
        .wheels
        .iter()
        .map(|w| w.centre_m[0])
        .fold(f64::NEG_INFINITY, f64::max)
        + 1.1 * r
        + (2.0 * speed * seconds).max(0.05);
    let t = plant.terrain();
    let (slope, soil) = (t.slope_rad(x0), t.soil_index_at(x0));
    let n = ((x1 - x0) / GROUND_SAMPLE_M).ceil() as usize;
    (0..=n).all(|k| {
        let x = x0 + k as f64 * GROUND_SAMPLE_M;
        (t.slope_rad(x) - slope).abs() < 1e-9 && t.soil_index_at(x) == soil
    })
}
