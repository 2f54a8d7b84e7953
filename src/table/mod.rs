//! Look-up table (thesis 4.6): candidates, goodness scoring, building, look-up and on-demand
//! decisions for terrain outside the table.

mod build;
mod grid;
mod lookup;
pub mod metrics_csv;
mod ondemand;
mod plant_sim;
mod score;
mod shard;
mod steady;

pub use build::{
    build, builtin_simulator, candidates, fingerprint, grid_soils, made_by, run_count,
    simulator_for, CandidateSimulator, Plan, MODEL_VERSION,
};
pub use grid::{Candidate, CandidateSpec, Grid, RunSpec, TerrainKind};
pub use lookup::{soil_distance, Cell, Hit, Miss, Query, Table, FORMAT};
pub use ondemand::{OnDemand, OnDemandKey};
pub use plant_sim::PlantSimulator;
pub use score::{score, winner, Goodness, Metrics, Weights};
pub use shard::{build_shard, merge, shard_run_count, ShardRun, TableShard, SHARD_FORMAT};
pub use steady::{SteadyStateSimulator, WheelPoint};

use crate::error::Result;
use std::path::Path;

/// Writes `bytes` to `path` ([`crate::fsio::write_output`]): atomically for a regular
/// file (a reader sees either the old file or the whole new one), through for a device.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    crate::fsio::write_output(path, bytes)
}
