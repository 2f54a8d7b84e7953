//! Look-up table (thesis 4.6): candidates, goodness scoring, building, look-up and on-demand
//! decisions for terrain outside the table.

mod build;
mod grid;
mod lookup;
pub mod metrics_csv;
mod ondemand;
mod plant_sim;
mod score;
mod steady;

pub use build::{
    build, candidates, fingerprint, grid_soils, run_count, CandidateSimulator, MODEL_VERSION,
};
pub use grid::{Candidate, CandidateSpec, Grid, RunSpec, TerrainKind};
pub use lookup::{soil_distance, Cell, Hit, Miss, Query, Table, FORMAT};
pub use ondemand::{OnDemand, OnDemandKey};
pub use plant_sim::PlantSimulator;
pub use score::{score, winner, Goodness, Metrics, Weights};
pub use steady::{SteadyStateSimulator, WheelPoint};

use crate::error::{Error, Result};
use std::io::Write;
use std::path::Path;

/// Writes `bytes` to `path` through a temporary file in the same folder and a rename, so a
/// reader sees either the old file or the whole new one.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let dir = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let mut tmp = tempfile::NamedTempFile::new_in(dir).map_err(|e| Error::io(dir, e))?;
    tmp.write_all(bytes).map_err(|e| Error::io(path, e))?;
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        let perms = std::fs::Permissions::from_mode(0o644);
        tmp.as_file()
            .set_permissions(perms)
            .map_err(|e| Error::io(path, e))?;
    }
    tmp.as_file().sync_all().map_err(|e| Error::io(path, e))?;
    tmp.persist(path).map_err(|e| Error::io(path, e.error))?;
    Ok(())
}
