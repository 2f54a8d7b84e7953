//! Building a table: every candidate on every grid cell, in parallel, scored per cell.

use rayon::prelude::*;
use sha2::{Digest, Sha256};

use super::grid::{Candidate, Grid, RunSpec, TerrainKind};
use super::lookup::{Cell, Table};
use super::score::Metrics;
use crate::error::{Error, Result};
use crate::physics::Soil;
use crate::plant::RoverConfig;

/// Version of the physics + plant model; bump it when results change so old tables are
/// detected as stale.
pub const MODEL_VERSION: &str = "1";

/// What the table builder and the on-demand decision need from a plant model.
pub trait CandidateSimulator: Sync {
    /// Metrics of one candidate on one terrain; must poll `cancel` and stop early with
    /// [`Error::Cancelled`] when it returns true.
    fn simulate(
        &self,
        soil: &Soil,
        terrain: TerrainKind,
        candidate: Candidate,
        run: &RunSpec,
        cancel: &dyn Fn() -> bool,
    ) -> Result<Metrics>;
    /// Short name of the model (`plant`, `steady`), recorded in the table.
    fn name(&self) -> &'static str;
    /// Width of the wheel at `radius_m` on the actuator's coupling curve.
    fn width_for(&self, radius_m: f64) -> Result<f64>;
    /// Canonical text of everything besides the grid that determines results (rover
    /// configuration, model options), for the fingerprint.
    fn inputs(&self) -> String;
    /// The rover it simulates, when its inputs include one (the fingerprint then covers it
    /// through [`CandidateSimulator::inputs`]).
    fn rover(&self) -> Option<&RoverConfig> {
        None
    }
    /// The variant on-demand decisions run (faster model options), if it has one.
    fn for_on_demand(&self) -> Option<Box<dyn CandidateSimulator>> {
        None
    }
    /// Bytes of contact-table memory its on-demand decisions can fill (what
    /// [`super::OnDemand::reserve_memory`] makes ahead); zero when they use no tables.
    fn on_demand_table_bytes(&self) -> usize {
        0
    }
}

/// The candidates of a grid on the simulator's coupling curve.
pub fn candidates(grid: &Grid, sim: &dyn CandidateSimulator) -> Result<Vec<Candidate>> {
    grid.radii()
        .into_iter()
        .map(|r| {
            Ok(Candidate {
                radius_m: r,
                width_m: sim.width_for(r)?,
            })
        })
        .collect()
}

/// The simulator a table's `model` field names (`plant`: the shipped rover; `steady`: the
/// quasi-static model's defaults), the one `table build --model` uses.
pub fn builtin_simulator(model: &str) -> Result<Box<dyn CandidateSimulator + Send>> {
    simulator_for(model, &RoverConfig::builtin()?)
}

/// The simulator a table's `model` names, on `rover` (`plant`: the full plant of that rover;
/// `steady`: the quasi-static model's defaults, which do not depend on it).
pub fn simulator_for(
    model: &str,
    rover: &RoverConfig,
) -> Result<Box<dyn CandidateSimulator + Send>> {
    match model {
        "plant" => Ok(Box::new(super::PlantSimulator::on(rover.clone()))),
        "steady" => Ok(Box::new(super::SteadyStateSimulator::default())),
        other => Err(Error::UnknownName {
            kind: "table model",
            name: other.to_string(),
            known: "plant, steady".into(),
        }),
    }
}

/// SHA-256 over the model version, the simulator inputs, the grid and the soils, and the
/// table's rover (already part of the inputs of a simulator that has one).
pub fn fingerprint(
    grid: &Grid,
    soils: &[Soil],
    sim: &dyn CandidateSimulator,
    rover: &RoverConfig,
) -> String {
    let mut h = Sha256::new();
    h.update(MODEL_VERSION.as_bytes());
    h.update(b"\0");
    h.update(sim.inputs().as_bytes());
    if sim.rover().is_none() {
        h.update(b"\0rover:");
        h.update(serde_json::to_string(rover).unwrap_or_default().as_bytes());
    }
    h.update(b"\0");
    h.update(serde_json::to_string(grid).unwrap_or_default().as_bytes());
    h.update(b"\0");
    h.update(serde_json::to_string(soils).unwrap_or_default().as_bytes());
    h.finalize().iter().map(|b| format!("{b:02x}")).collect()
}

/// Resolves the grid's soils (built-in names or files).
pub fn grid_soils(grid: &Grid) -> Result<Vec<Soil>> {
    grid.soils.iter().map(|s| Soil::resolve(s)).collect()
}

/// What a build simulates, in table order: every soil × terrain × candidate. Run `i` is
/// soil `i / (terrains·candidates)`, terrain `(i / candidates) mod terrains`, candidate
/// `i mod candidates` — the order of the table's cells and of each cell's metrics.
#[derive(Debug, Clone)]
pub struct Plan {
    pub soils: Vec<Soil>,
    pub terrains: Vec<TerrainKind>,
    pub candidates: Vec<Candidate>,
    /// [`fingerprint`] of the build's inputs.
    pub fingerprint: String,
    /// [`CandidateSimulator::name`].
    pub model: String,
    /// [`CandidateSimulator::inputs`] (everything besides the grid that determines results).
    pub simulator_inputs: String,
}

impl Plan {
    /// Checks the inputs and lists what a build of `grid` for `rover` with `sim` runs. A
    /// simulator with a rover of its own must simulate `rover`.
    pub fn new(grid: &Grid, rover: &RoverConfig, sim: &dyn CandidateSimulator) -> Result<Plan> {
        grid.validate()?;
        rover.validate()?;
        if sim.rover().is_some_and(|r| r != rover) {
            return Err(Error::NoSolution(
                "the simulator's rover is not the table's rover".into(),
            ));
        }
        let soils = grid_soils(grid)?;
        Ok(Plan {
            fingerprint: fingerprint(grid, &soils, sim, rover),
            candidates: candidates(grid, sim)?,
            terrains: grid.terrains(),
            soils,
            model: sim.name().to_string(),
            simulator_inputs: sim.inputs(),
        })
    }

    /// Number of runs (soils × terrains × candidates).
    pub fn run_count(&self) -> usize {
        self.soils.len() * self.terrains.len() * self.candidates.len()
    }

    /// Soil, terrain and candidate of run `i`.
    pub fn run(&self, i: usize) -> Option<(&Soil, TerrainKind, Candidate)> {
        let nc = self.candidates.len();
        let nt = self.terrains.len();
        if nc == 0 || nt == 0 || i >= self.run_count() {
            return None;
        }
        let soil = self.soils.get(i / (nt * nc))?;
        let terrain = *self.terrains.get((i / nc) % nt)?;
        let candidate = *self.candidates.get(i % nc)?;
        Some((soil, terrain, candidate))
    }

    /// Simulates the runs `indices` on `jobs` threads, in that order; `progress` is called
    /// once per finished run.
    pub fn simulate(
        &self,
        grid: &Grid,
        sim: &dyn CandidateSimulator,
        indices: &[usize],
        jobs: usize,
        progress: &(dyn Fn() + Sync),
    ) -> Result<Vec<Metrics>> {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(jobs.max(1))
            .build()
            .map_err(|e| Error::NoSolution(format!("cannot start {jobs} worker threads: {e}")))?;
        let never = || false;
        pool.install(|| {
            indices
                .par_iter()
                .map(|i| {
                    let (soil, t, c) = self
                        .run(*i)
                        .ok_or_else(|| Error::NoSolution(format!("run {i} is not on the grid")))?;
                    let m = sim.simulate(soil, t, c, &grid.run, &never).map_err(|e| {
                        Error::NoSolution(format!(
                            "{} on {t} with r = {} m: {e}",
                            soil.name, c.radius_m
                        ))
                    });
                    progress();
                    m
                })
                .collect()
        })
    }

    /// The table from every run's metrics, in run order.
    pub fn assemble(
        &self,
        grid: &Grid,
        rover: &RoverConfig,
        metrics: Vec<Metrics>,
    ) -> Result<Table> {
        if metrics.len() != self.run_count() {
            return Err(Error::NoSolution(format!(
                "{} run results for a grid of {} runs",
                metrics.len(),
                self.run_count()
            )));
        }
        let mut metrics = metrics.into_iter();
        let mut cells = Vec::with_capacity(self.soils.len() * self.terrains.len());
        for soil in &self.soils {
            for t in &self.terrains {
                let m: Vec<Metrics> = metrics.by_ref().take(self.candidates.len()).collect();
                cells.push(Cell::new(&soil.name, *t, m, grid, &self.candidates)?);
            }
        }
        Ok(Table::new(
            self.fingerprint.clone(),
            self.model.clone(),
            rover.clone(),
            made_by(),
            grid.clone(),
            self.soils.clone(),
            self.candidates.clone(),
            cells,
        ))
    }
}

/// The `made_by` text of tables this build writes: crate and model version.
pub fn made_by() -> String {
    format!(
        "wheel-reconfig {} (model version {MODEL_VERSION})",
        env!("CARGO_PKG_VERSION")
    )
}

/// Builds the table for `rover` on `jobs` threads; `progress` is called once per finished
/// run. A simulator with a rover of its own must simulate `rover`.
pub fn build(
    grid: &Grid,
    rover: &RoverConfig,
    sim: &dyn CandidateSimulator,
    jobs: usize,
    progress: &(dyn Fn() + Sync),
) -> Result<Table> {
    let plan = Plan::new(grid, rover, sim)?;
    let all: Vec<usize> = (0..plan.run_count()).collect();
    let metrics = plan.simulate(grid, sim, &all, jobs, progress)?;
    plan.assemble(grid, rover, metrics)
}

/// Number of simulation runs a grid needs.
pub fn run_count(grid: &Grid) -> Result<usize> {
    Ok(grid_soils(grid)?.len() * grid.terrains().len() * grid.candidates.count)
}
