//! Tables past one machine: `table build --shard K/N` simulates one slice of a build's runs
//! and writes a shard file; `table merge` joins the N shard files into the table one
//! `table build` writes, byte for byte.
//!
//! Slice: the build's runs (soil × terrain × candidate, in table order; [`super::Plan`]) are
//! dealt round robin ([`crate::shard::Shard`]): run `i` goes to shard `i mod N + 1`. Cells of
//! one terrain cost alike and neighbouring runs share a cell, so every shard gets runs of
//! every cost and the shards finish together.
//!
//! A shard file carries everything the table is made of besides the other shards' metrics:
//! the grid, rover, resolved soils, candidates, model and simulator inputs, their
//! fingerprint and the code version that made it. A merge refuses shards that disagree on any
//! of these, a shard made by another code version, a shard given twice and a missing shard,
//! each naming the file.

use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

use super::build::{made_by, CandidateSimulator, Plan};
use super::grid::{Candidate, Grid};
use super::lookup::Table;
use super::score::Metrics;
use crate::error::{Error, Result};
use crate::physics::Soil;
use crate::plant::RoverConfig;
use crate::shard::Shard;

/// File format tag of shard files.
pub const SHARD_FORMAT: &str = "wheel-reconfig-table-shard/1";

/// One run's result.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShardRun {
    /// Index of the run in the build ([`Plan::run`]).
    pub run: usize,
    pub metrics: Metrics,
}

/// A shard file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TableShard {
    pub format: String,
    /// Which slice this is.
    pub shard: Shard,
    /// Runs of the whole build.
    pub runs_total: usize,
    /// The code that made it (as a table's `made_by`); a merge needs the same.
    pub made_by: String,
    /// Fingerprint of the whole table (model version, simulator inputs, grid, soils, rover).
    pub fingerprint: String,
    pub model: String,
    pub simulator_inputs: String,
    pub rover: RoverConfig,
    pub grid: Grid,
    pub soils: Vec<Soil>,
    pub candidates: Vec<Candidate>,
    /// This shard's runs, ascending.
    pub runs: Vec<ShardRun>,
}

/// Simulates shard `shard` of the build of `grid` for `rover` on `jobs` threads;
/// `progress` is called once per finished run.
pub fn build_shard(
    grid: &Grid,
    rover: &RoverConfig,
    sim: &dyn CandidateSimulator,
    shard: Shard,
    jobs: usize,
    progress: &(dyn Fn() + Sync),
) -> Result<TableShard> {
    let plan = Plan::new(grid, rover, sim)?;
    let indices: Vec<usize> = shard.indices(plan.run_count()).collect();
    let metrics = plan.simulate(grid, sim, &indices, jobs, progress)?;
    Ok(TableShard {
        format: SHARD_FORMAT.into(),
        shard,
        runs_total: plan.run_count(),
        made_by: made_by(),
        fingerprint: plan.fingerprint,
        model: plan.model,
        simulator_inputs: plan.simulator_inputs,
        rover: rover.clone(),
        grid: grid.clone(),
        soils: plan.soils,
        candidates: plan.candidates,
        runs: indices
            .into_iter()
            .zip(metrics)
            .map(|(run, metrics)| ShardRun { run, metrics })
            .collect(),
    })
}

/// Runs in shard `shard` of a build of `runs_total` runs.
pub fn shard_run_count(shard: Shard, runs_total: usize) -> usize {
    shard.indices(runs_total).count()
}

fn refuse(path: &Path, msg: String) -> Error {
    Error::Config {
        file: path.to_path_buf(),
        line: None,
        msg,
    }
}

impl TableShard {
    /// Writes the shard file (atomically for a regular file).
    pub fn save(&self, path: &Path) -> Result<()> {
        let text = serde_yaml::to_string(self).map_err(|e| refuse(path, e.to_string()))?;
        let header =
            "# One shard of a wheel look-up table (`wheel-reconfig table build --shard`);\n\
                      # join the shards with `wheel-reconfig table merge`.\n";
        super::write_atomic(path, format!("{header}{text}").as_bytes())
    }

    /// Reads a shard file and checks it on its own: format, code version, the runs its
    /// slice has. Errors name the file.
    pub fn load(path: &Path) -> Result<TableShard> {
        let text = crate::fsio::read_regular(path)?;
        // The format tag first, so a table or another file says what it is.
        #[derive(Deserialize)]
        struct Tag {
            format: Option<String>,
        }
        let tag: Tag = serde_yaml::from_str(&text).map_err(|e| Error::yaml_in(path, &text, &e))?;
        let format = tag.format.unwrap_or_default();
        if format != SHARD_FORMAT {
            let what = if format == super::FORMAT {
                " (this is a whole table, not a shard)"
            } else {
                ""
            };
            return Err(refuse(
                path,
                format!("format '{format}' is not '{SHARD_FORMAT}'{what}"),
            ));
        }
        let s: TableShard =
            serde_yaml::from_str(&text).map_err(|e| Error::yaml_in(path, &text, &e))?;
        Shard::new(s.shard.index, s.shard.count).map_err(|e| refuse(path, e.to_string()))?;
        s.grid.validate().map_err(|e| refuse(path, e.to_string()))?;
        if s.made_by != made_by() {
            return Err(refuse(
                path,
                format!(
                    "made by {}, but this is {}: build every shard and merge with one version",
                    s.made_by,
                    made_by()
                ),
            ));
        }
        let expected = s.shard.indices(s.runs_total);
        if !s.runs.iter().map(|r| r.run).eq(expected) {
            return Err(refuse(
                path,
                format!(
                    "its runs are not shard {}'s slice of {} runs (run i belongs to shard \
                     i mod N + 1); was the file edited?",
                    s.shard, s.runs_total
                ),
            ));
        }
        for r in &s.runs {
            r.metrics
                .validate(&format!("run {}", r.run))
                .map_err(|e| refuse(path, e.to_string()))?;
        }
        Ok(s)
    }

    /// The first input on which `self` and `other` differ, if any.
    fn differs_from(&self, other: &TableShard) -> Option<&'static str> {
        [
            ("shard count N", self.shard.count == other.shard.count),
            ("runs_total", self.runs_total == other.runs_total),
            ("grid", self.grid == other.grid),
            ("rover", self.rover == other.rover),
            ("soil set", self.soils == other.soils),
            ("model", self.model == other.model),
            (
                "simulator_inputs",
                self.simulator_inputs == other.simulator_inputs,
            ),
            ("candidates", self.candidates == other.candidates),
            ("fingerprint", self.fingerprint == other.fingerprint),
        ]
        .into_iter()
        .find(|(_, same)| !same)
        .map(|(what, _)| what)
    }
}

/// Joins shard files (read with [`TableShard::load`]) into the table one `table build` of
/// the same inputs writes. Refuses shards that disagree, a shard given twice and a missing
/// shard, naming the files.
pub fn merge(shards: &[(PathBuf, TableShard)]) -> Result<Table> {
    let Some((first_path, first)) = shards.first() else {
        return Err(Error::NoSolution(
            "table merge: no shard files given".into(),
        ));
    };
    let n = first.shard.count;
    let mut by_index: Vec<Option<&Path>> = vec![None; n];
    for (path, s) in shards {
        if let Some(what) = first.differs_from(s) {
            return Err(refuse(
                path,
                format!(
                    "its {what} differs from that of {} (shard {}): shards of one table \
                     must come from one build command",
                    first_path.display(),
                    first.shard
                ),
            ));
        }
        let slot = s
            .shard
            .index
            .checked_sub(1)
            .and_then(|i| by_index.get_mut(i))
            .ok_or_else(|| refuse(path, format!("shard {} is out of range", s.shard)))?;
        if let Some(other) = slot {
            return Err(refuse(
                path,
                format!(
                    "shard {} is given twice (also {})",
                    s.shard,
                    other.display()
                ),
            ));
        }
        *slot = Some(path);
    }
    let missing: Vec<String> = by_index
        .iter()
        .enumerate()
        .filter(|(_, p)| p.is_none())
        .map(|(i, _)| format!("{}/{n}", i + 1))
        .collect();
    if !missing.is_empty() {
        return Err(Error::NoSolution(format!(
            "table merge: shard(s) {} missing ({} of {n} given, the first {})",
            missing.join(", "),
            shards.len(),
            first_path.display()
        )));
    }
    let plan = Plan {
        soils: first.soils.clone(),
        terrains: first.grid.terrains(),
        candidates: first.candidates.clone(),
        fingerprint: first.fingerprint.clone(),
        model: first.model.clone(),
        simulator_inputs: first.simulator_inputs.clone(),
    };
    if plan.run_count() != first.runs_total {
        return Err(refuse(
            first_path,
            format!(
                "runs_total {} is not the grid's {} (soils × terrains × candidates)",
                first.runs_total,
                plan.run_count()
            ),
        ));
    }
    let mut metrics: Vec<Option<Metrics>> = vec![None; plan.run_count()];
    for (_, s) in shards {
        for r in &s.runs {
            if let Some(slot) = metrics.get_mut(r.run) {
                *slot = Some(r.metrics);
            }
        }
    }
    let metrics: Vec<Metrics> = metrics
        .into_iter()
        .enumerate()
        .map(|(i, m)| m.ok_or_else(|| Error::NoSolution(format!("table merge: run {i} missing"))))
        .collect::<Result<_>>()?;
    plan.assemble(&first.grid, &first.rover, metrics)
}
