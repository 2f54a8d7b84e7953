//! `wheel-reconfig table …`: build, score, show and look up the wheel look-up table.

use anyhow::Context;
use serde::Serialize;
use std::path::PathBuf;

use super::output::{print_json, print_table};
use crate::control::{from_simulated, from_table, TableDecision};
use crate::physics::Soil;
use crate::table::{
    build, metrics_csv, run_count, score, winner, CandidateSimulator, Cell, Grid, OnDemand,
    OnDemandKey, PlantSimulator, SteadyStateSimulator, Table, Weights,
};

/// Subcommands of `table`.
#[derive(Debug, clap::Subcommand)]
pub enum Command {
    /// Simulate every candidate on every grid cell and write the table (uses all cores).
    Build(BuildArgs),
    /// Score externally measured or simulated metrics (CSV: scenario,radius_m,width_m,slip,egp_pa,power_w).
    Score(ScoreArgs),
    /// Print the table's winners as a grid (soil × terrain).
    Show(ShowArgs),
    /// Look a terrain up: the choice, where it came from, and its expected slip, power and EGP.
    Lookup(LookupArgs),
    /// Join the shard files of `table build --shard K/N` into the table one `table build`
    /// writes (byte-identical).
    Merge(MergeArgs),
}

/// Which model simulates the candidates.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Model {
    /// The full rocker-bogie plant (thesis 4.4–4.5) with the shipped rover configuration.
    Plant,
    /// Quasi-static single-wheel model (fast; equal load sharing, steady slip).
    Steady,
}

#[derive(Debug, clap::Args)]
pub struct BuildArgs {
    /// Grid file.
    #[arg(long, default_value = "config/table_grid.yaml")]
    pub grid: PathBuf,
    /// Output table file (written atomically).
    #[arg(long, default_value = "config/lookup_table.yaml")]
    pub out: PathBuf,
    /// Worker threads (default: all cores).
    #[arg(long)]
    pub jobs: Option<usize>,
    /// Model that simulates the candidates.
    #[arg(long, value_enum, default_value_t = Model::Plant)]
    pub model: Model,
    /// Rover file (geometry, masses, motor, actuator range and coupling curve, as
    /// config/rover.yaml); the table records it. Default: the shipped rover.
    #[arg(long)]
    pub rover: Option<PathBuf>,
    /// Rolling contact of the plant: exact (quadrature, the shipped table's) or tabulated
    /// (docs/contact_model.md).
    #[arg(long, default_value = "exact")]
    pub contact: crate::physics::ContactModel,
    /// Print a JSON summary instead of text.
    #[arg(long)]
    pub json: bool,
    /// Build only shard K of N (K from 1; run i of the grid belongs to shard i mod N + 1)
    /// and write it to --out as a shard file for `table merge`.
    #[arg(long, value_name = "K/N")]
    pub shard: Option<crate::shard::Shard>,
}

#[derive(Debug, clap::Args)]
pub struct ScoreArgs {
    /// Metrics CSV, one row per (scenario, candidate); optional 7th column `stuck` (true/false).
    #[arg(long)]
    pub metrics: PathBuf,
    /// Metric weights, e.g. `slip=5,egp=1,power=1` (those are the defaults).
    #[arg(long, default_value = "slip=5,egp=1,power=1")]
    pub weights: String,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    pub json: bool,
}

#[derive(Debug, clap::Args)]
pub struct ShowArgs {
    /// Table file.
    #[arg(long, default_value = "config/lookup_table.yaml")]
    pub table: PathBuf,
    #[arg(long)]
    pub json: bool,
}

#[derive(Debug, clap::Args)]
pub struct LookupArgs {
    /// Table file.
    #[arg(long, default_value = "config/lookup_table.yaml")]
    pub table: PathBuf,
    /// Soil: a soil label of the table (e.g. `sandy_loam`), or estimated parameters as a
    /// built-in soil name or soil YAML file, matched to the nearest table soil within the
    /// table's threshold as the node does.
    #[arg(long)]
    pub soil: String,
    /// Slope, degrees (positive uphill).
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub slope: f64,
    /// Obstacle height, m.
    #[arg(long, default_value_t = 0.0)]
    pub obstacle: f64,
    /// On a miss the node would simulate (terrain outside the grid, unmatched soil), run that
    /// on-demand simulation here with the table's model, run and weights, and report it.
    #[arg(long)]
    pub simulate: bool,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
}

/// Runs a `table` subcommand.
pub fn run(command: &Command) -> anyhow::Result<()> {
    match command {
        Command::Build(a) => run_build(a),
        Command::Score(a) => run_score(a),
        Command::Show(a) => run_show(a),
        Command::Lookup(a) => run_lookup(a),
        Command::Merge(a) => run_merge(a),
    }
}

/// The simulator a table's `model` field names.
pub fn simulator_by_name(name: &str) -> anyhow::Result<Box<dyn CandidateSimulator>> {
    use clap::ValueEnum;
    let model =
        Model::from_str(name, true).map_err(|_| anyhow::anyhow!("unknown table model '{name}'"))?;
    simulator(model)
}

/// Most `--jobs` per available core.
pub const MAX_JOBS_PER_CORE: usize = 4;

/// The simulator behind `--model`.
pub fn simulator(model: Model) -> anyhow::Result<Box<dyn CandidateSimulator>> {
    Ok(match model {
        Model::Plant => Box::new(PlantSimulator::builtin()?),
        Model::Steady => Box::new(SteadyStateSimulator::default()),
    })
}

fn run_build(a: &BuildArgs) -> anyhow::Result<()> {
    let mut inputs = vec![("--grid", a.grid.as_path())];
    inputs.extend(a.rover.as_deref().map(|p| ("--rover", p)));
    crate::fsio::check_outputs(&inputs, &[("--out", &a.out)])?;
    super::safe_out::install_cleanup();
    let grid = Grid::from_file(&a.grid)?;
    let rover = match &a.rover {
        Some(p) => crate::plant::RoverConfig::from_file(p)?,
        None => crate::plant::RoverConfig::builtin()?,
    };
    anyhow::ensure!(
        a.rover.is_none() || a.model == Model::Plant,
        "--rover needs --model plant (the steady model has no rover)"
    );
    anyhow::ensure!(
        a.contact == crate::physics::ContactModel::Exact || a.model == Model::Plant,
        "--contact needs --model plant (the steady model has no plant contact)"
    );
    let sim = match a.model {
        Model::Plant => Box::new(PlantSimulator {
            contact: a.contact,
            ..PlantSimulator::on(rover.clone())
        }),
        Model::Steady => simulator(a.model)?,
    };
    let cores = std::thread::available_parallelism()
        .map(|n| n.get())
        .unwrap_or(1);
    let jobs = a.jobs.unwrap_or(cores);
    anyhow::ensure!(jobs > 0, "--jobs must be at least 1");
    let max_jobs = cores * MAX_JOBS_PER_CORE;
    anyhow::ensure!(
        jobs <= max_jobs,
        "--jobs {jobs}: at most {max_jobs} ({MAX_JOBS_PER_CORE} per core on this machine's \
         {cores}); more threads only add overhead"
    );
    if let Some(shard) = a.shard {
        return run_build_shard(a, shard, &grid, &rover, sim.as_ref(), jobs);
    }
    let runs = run_count(&grid)?;
    let bar = super::safe_out::progress_bar(runs as u64, "runs", a.json);
    let started = std::time::Instant::now();
    let table = build(&grid, &rover, sim.as_ref(), jobs, &|| bar.inc(1))?;
    bar.finish_and_clear();
    table.save(&a.out)?;
    let seconds = started.elapsed().as_secs_f64();
    let stuck_cells = table.cells.iter().filter(|c| c.winner.is_none()).count();
    if a.json {
        #[derive(Serialize)]
        struct Built {
            out: String,
            runs: usize,
            cells: usize,
            cells_all_stuck: usize,
            jobs: usize,
            wall_s: f64,
            fingerprint: String,
        }
        return print_json(&Built {
            out: a.out.display().to_string(),
            runs,
            cells: table.cells.len(),
            cells_all_stuck: stuck_cells,
            jobs,
            wall_s: seconds,
            fingerprint: table.fingerprint.clone(),
        });
    }
    println!(
        "wrote {}: {} cells, {runs} runs on {jobs} threads in {seconds:.1} s ({stuck_cells} cells where every candidate got stuck)",
        a.out.display(),
        table.cells.len()
    );
    Ok(())
}

#[derive(Serialize)]
struct ScoredCandidate {
    radius_m: f64,
    width_m: f64,
    slip: f64,
    egp_pa: f64,
    power_w: f64,
    goodness_slip: f64,
    goodness_egp: f64,
    goodness_power: f64,
    /// None when the candidate is disqualified (stuck).
    total_goodness: Option<f64>,
}

#[derive(Serialize)]
struct ScoredScenario {
    scenario: String,
    candidates: Vec<ScoredCandidate>,
    winner_radius_m: Option<f64>,
    winner_width_m: Option<f64>,
}

#[derive(Serialize)]
struct ScoreReport {
    weights: Weights,
    scenarios: Vec<ScoredScenario>,
}

fn run_score(a: &ScoreArgs) -> anyhow::Result<()> {
    let weights = Weights::parse(&a.weights).context("--weights")?;
    let rows = metrics_csv::read_file(&a.metrics)?;
    let mut scenarios = Vec::new();
    for s in rows {
        let metrics: Vec<_> = s.candidates.iter().map(|c| c.metrics).collect();
        let g = score(&metrics, &weights)
            .with_context(|| format!("{}: scenario '{}'", a.metrics.display(), s.scenario))?;
        let w = winner(&g).and_then(|i| s.candidates.get(i));
        scenarios.push(ScoredScenario {
            winner_radius_m: w.map(|c| c.radius_m),
            winner_width_m: w.map(|c| c.width_m),
            candidates: s
                .candidates
                .iter()
                .zip(&g)
                .map(|(c, g)| ScoredCandidate {
                    radius_m: c.radius_m,
                    width_m: c.width_m,
                    slip: c.metrics.slip,
                    egp_pa: c.metrics.egp_pa,
                    power_w: c.metrics.power_w,
                    goodness_slip: g.slip,
                    goodness_egp: g.egp,
                    goodness_power: g.power,
                    total_goodness: g.total,
                })
                .collect(),
            scenario: s.scenario,
        });
    }
    let report = ScoreReport { weights, scenarios };
    if a.json {
        return print_json(&report);
    }
    let mut rows = Vec::new();
    for s in &report.scenarios {
        for c in &s.candidates {
            let win = s.winner_radius_m == Some(c.radius_m) && s.winner_width_m == Some(c.width_m);
            rows.push(vec![
                s.scenario.clone(),
                format!("{:.3}", c.radius_m),
                format!("{:.3}", c.width_m),
                format!("{:.1}", c.goodness_slip),
                format!("{:.1}", c.goodness_egp),
                format!("{:.1}", c.goodness_power),
                c.total_goodness
                    .map(|t| format!("{t:.0}"))
                    .unwrap_or_else(|| "stuck".into()),
                if win {
                    "<- winner".into()
                } else {
                    String::new()
                },
            ]);
        }
    }
    print_table(
        &[
            "scenario", "radius_m", "width_m", "G_slip", "G_egp", "G_power", "total", "",
        ],
        &rows,
    );
    Ok(())
}

fn run_show(a: &ShowArgs) -> anyhow::Result<()> {
    let t = Table::load(&a.table, None)?;
    #[derive(Serialize)]
    struct Row {
        soil: String,
        terrain: String,
        winner_radius_m: Option<f64>,
        winner_width_m: Option<f64>,
        expected_slip: Option<f64>,
        expected_power_w: Option<f64>,
        expected_egp_pa: Option<f64>,
    }
    let rows: Vec<Row> = t
        .cells
        .iter()
        .map(|c| {
            let w = c
                .winner
                .and_then(|i| t.candidates.get(i).zip(c.metrics.get(i)));
            Row {
                soil: c.soil.clone(),
                terrain: c.terrain.to_string(),
                winner_radius_m: w.map(|(c, _)| c.radius_m),
                winner_width_m: w.map(|(c, _)| c.width_m),
                expected_slip: w.map(|(_, m)| m.slip),
                expected_power_w: w.map(|(_, m)| m.power_w),
                expected_egp_pa: w.map(|(_, m)| m.egp_pa),
            }
        })
        .collect();
    if a.json {
        #[derive(Serialize)]
        struct Show<'a> {
            table: String,
            made_by: &'a str,
            fingerprint: &'a str,
            cells: Vec<Row>,
        }
        return print_json(&Show {
            table: a.table.display().to_string(),
            made_by: &t.made_by,
            fingerprint: &t.fingerprint,
            cells: rows,
        });
    }
    println!(
        "{} — made by {}, fingerprint {}",
        a.table.display(),
        t.made_by,
        t.fingerprint.get(..12).unwrap_or("")
    );
    let mut terrains: Vec<String> = Vec::new();
    for r in &rows {
        if !terrains.contains(&r.terrain) {
            terrains.push(r.terrain.clone());
        }
    }
    let mut soils: Vec<String> = Vec::new();
    for r in &rows {
        if !soils.contains(&r.soil) {
            soils.push(r.soil.clone());
        }
    }
    let mut header = vec!["soil \\ terrain (winner r/b, mm)"];
    header.extend(terrains.iter().map(String::as_str));
    let body: Vec<Vec<String>> = soils
        .iter()
        .map(|s| {
            let mut line = vec![s.clone()];
            for t in &terrains {
                let cell = rows.iter().find(|r| &r.soil == s && &r.terrain == t);
                line.push(
                    match cell.and_then(|r| r.winner_radius_m.zip(r.winner_width_m)) {
                        Some((r, b)) => format!("{:.0}/{:.0}", r * 1000.0, b * 1000.0),
                        None if cell.is_some() => "stuck".into(),
                        None => "-".into(),
                    },
                );
            }
            line
        })
        .collect();
    print_table(&header, &body);
    Ok(())
}

/// How `--soil` was resolved when it is not a soil label of the table.
#[derive(Debug, Serialize)]
struct SoilMatch {
    /// The estimate's name (from the built-in or the file).
    estimate: String,
    /// The table soil it was matched to, if within the threshold.
    matched: Option<String>,
    /// Normalised distance to the nearest table soil, and the table's threshold.
    distance: f64,
    nearest: String,
    threshold: f64,
}

#[derive(Debug, Serialize)]
struct Answer {
    /// `table`, `simulated` (on demand) or `none`.
    source: &'static str,
    /// The soil decided with: a table soil, or the estimate (prefixed `estimated:`).
    soil: String,
    soil_match: Option<SoilMatch>,
    terrain_key: Option<String>,
    radius_m: Option<f64>,
    width_m: Option<f64>,
    expected_slip: Option<f64>,
    expected_power_w: Option<f64>,
    expected_egp_pa: Option<f64>,
    /// Wall time of the on-demand simulation, ms.
    simulated_ms: Option<f64>,
    /// Every candidate gets stuck in the cell: no choice, the node holds.
    beyond_reach: bool,
    /// The least-bad candidate of a cell beyond reach.
    least_bad_radius_m: Option<f64>,
    reason: String,
}

/// The soil `--soil` stands for, as the node resolves a terrain's soil.
fn lookup_soil(t: &Table, arg: &str) -> anyhow::Result<(Soil, Option<SoilMatch>)> {
    if let Some(s) = t.soil(arg) {
        return Ok((s.clone(), None));
    }
    let known: Vec<&str> = t.soils.iter().map(|s| s.name.as_str()).collect();
    let estimate = super::safe_out::soil_arg(arg).with_context(|| {
        format!(
            "--soil {arg}: not a soil of the table ({}), nor a built-in soil or soil file",
            known.join(", ")
        )
    })?;
    let matched = t.match_soil(&estimate);
    let (nearest, distance) = match matched.or_else(|| t.nearest_soil(&estimate)) {
        Some((s, d)) => (s.name.clone(), d),
        None => (String::new(), f64::INFINITY),
    };
    let info = SoilMatch {
        estimate: estimate.name.clone(),
        matched: matched.map(|(s, _)| s.name.clone()),
        distance,
        nearest,
        threshold: t.soil_match_threshold,
    };
    let soil = t.match_or_keep(Soil {
        name: format!("estimated:{}", estimate.name),
        ..estimate
    });
    Ok((soil, Some(info)))
}

fn answer_from(
    source: &'static str,
    soil: &Soil,
    cell: &Cell,
    t: &Table,
    candidate: usize,
    reason: String,
) -> Answer {
    let cand = t.candidates.get(candidate);
    let m = cell.metrics.get(candidate);
    Answer {
        source,
        soil: soil.name.clone(),
        soil_match: None,
        terrain_key: Some(cell.key()),
        radius_m: cand.map(|c| c.radius_m),
        width_m: cand.map(|c| c.width_m),
        expected_slip: m.map(|m| m.slip),
        expected_power_w: m.map(|m| m.power_w),
        expected_egp_pa: m.map(|m| m.egp_pa),
        simulated_ms: None,
        beyond_reach: false,
        least_bad_radius_m: None,
        reason,
    }
}

fn no_answer(soil: &Soil, terrain_key: Option<String>, reason: String) -> Answer {
    Answer {
        source: "none",
        soil: soil.name.clone(),
        soil_match: None,
        terrain_key,
        radius_m: None,
        width_m: None,
        expected_slip: None,
        expected_power_w: None,
        expected_egp_pa: None,
        simulated_ms: None,
        beyond_reach: false,
        least_bad_radius_m: None,
        reason,
    }
}

fn run_lookup(a: &LookupArgs) -> anyhow::Result<()> {
    if !(a.slope.is_finite() && a.slope.abs() <= 90.0) {
        anyhow::bail!("--slope {}: must be a finite angle within ±90°", a.slope);
    }
    if !(a.obstacle.is_finite() && a.obstacle >= 0.0) {
        anyhow::bail!(
            "--obstacle {}: must be a finite height of at least 0 m",
            a.obstacle
        );
    }
    let t = Table::load(&a.table, None)?;
    let (soil, soil_match) = lookup_soil(&t, &a.soil)?;
    let beyond = |cell: &Cell, reason: String| Answer {
        beyond_reach: true,
        least_bad_radius_m: cell.least_bad_radius_m,
        ..no_answer(&soil, Some(cell.key()), reason)
    };
    let mut answer = match from_table(&t, &soil.name, a.slope, a.obstacle, None, 0.0) {
        TableDecision::Choose {
            cell, candidate, ..
        } => match t.cells.get(cell) {
            Some(c) => {
                let reason = format!("table cell {} (nearest grid point)", c.key());
                answer_from("table", &soil, c, &t, candidate, reason)
            }
            None => anyhow::bail!("{}: look-up named a missing cell", a.table.display()),
        },
        TableDecision::Hold { key, reason } => match t.cells.iter().find(|c| c.key() == key) {
            Some(c) => beyond(c, reason),
            None => no_answer(&soil, Some(key), reason),
        },
        TableDecision::Miss(miss) if !a.simulate => no_answer(
            &soil,
            None,
            format!(
                "{miss}: the node would simulate the candidates on demand (--simulate runs it)"
            ),
        ),
        TableDecision::Miss(miss) => {
            let terrain =
                OnDemandKey::new(&soil, t.on_demand_terrain(a.slope, a.obstacle)).terrain();
            let sim = t.simulator()?;
            // As the node does at start: the decision's tables fill reserved memory.
            OnDemand::reserve_memory(sim.as_ref());
            let started = std::time::Instant::now();
            let cell = OnDemand::decide(
                sim.as_ref(),
                &t.grid,
                &t.candidates,
                &soil,
                terrain,
                &|| false,
            )
            .with_context(|| format!("on-demand simulation of {} on {terrain}", soil.name))?;
            let ms = started.elapsed().as_secs_f64() * 1e3;
            let mut ans = match from_simulated(&cell, &t) {
                Ok(w) => answer_from(
                    "simulated",
                    &soil,
                    &cell,
                    &t,
                    w,
                    format!("simulated on demand ({miss}) with model '{}'", t.model),
                ),
                Err(reason) => beyond(&cell, reason),
            };
            ans.simulated_ms = Some(ms);
            ans
        }
    };
    answer.soil_match = soil_match;
    if a.json {
        return print_json(&answer);
    }
    if let Some(m) = &answer.soil_match {
        match &m.matched {
            Some(s) => println!(
                "soil {} matched to table soil {s} (distance {:.3} ≤ {:.3})",
                m.estimate, m.distance, m.threshold
            ),
            None => println!(
                "soil {} matches no table soil (nearest {} at distance {:.3} > {:.3})",
                m.estimate, m.nearest, m.distance, m.threshold
            ),
        }
    }
    match (answer.radius_m, answer.width_m) {
        (Some(r), Some(b)) => {
            println!("radius {r:.3} m, width {b:.3} m — {}", answer.reason);
            println!(
                "expected slip {:.3}, power {:.2} W, EGP {:.0} Pa",
                answer.expected_slip.unwrap_or(f64::NAN),
                answer.expected_power_w.unwrap_or(f64::NAN),
                answer.expected_egp_pa.unwrap_or(f64::NAN)
            );
        }
        _ => println!("no choice — {}", answer.reason),
    }
    if let Some(ms) = answer.simulated_ms {
        println!(
            "simulated {} candidates × {} s in {ms:.0} ms",
            t.candidates.len(),
            t.grid.run.duration_s
        );
    }
    Ok(())
}

#[derive(Debug, clap::Args)]
pub struct MergeArgs {
    /// Shard files of one `table build --shard K/N` (all N of them, any order).
    #[arg(required = true, value_name = "SHARD")]
    pub shards: Vec<PathBuf>,
    /// Output table file (written atomically).
    #[arg(long, default_value = "config/lookup_table.yaml")]
    pub out: PathBuf,
    /// Print a JSON summary instead of text.
    #[arg(long)]
    pub json: bool,
}

/// The default `--out` of `table build`, which a shard must not overwrite.
const DEFAULT_TABLE: &str = "config/lookup_table.yaml";

/// `table build --shard K/N`: simulates the slice and writes the shard file.
fn run_build_shard(
    a: &BuildArgs,
    shard: crate::shard::Shard,
    grid: &Grid,
    rover: &crate::plant::RoverConfig,
    sim: &dyn CandidateSimulator,
    jobs: usize,
) -> anyhow::Result<()> {
    anyhow::ensure!(
        a.out != std::path::Path::new(DEFAULT_TABLE),
        "--shard {shard} writes a shard file, not a table: give --out FILE (e.g. \
         shard-{}-of-{}.yaml) and join the shards with `table merge`",
        shard.index,
        shard.count
    );
    let runs = crate::table::shard_run_count(shard, run_count(grid)?);
    let bar = super::safe_out::progress_bar(runs as u64, "runs", a.json);
    let started = std::time::Instant::now();
    let part = crate::table::build_shard(grid, rover, sim, shard, jobs, &|| bar.inc(1))?;
    bar.finish_and_clear();
    part.save(&a.out)?;
    let seconds = started.elapsed().as_secs_f64();
    if a.json {
        #[derive(Serialize)]
        struct BuiltShard {
            out: String,
            shard: String,
            runs: usize,
            runs_total: usize,
            jobs: usize,
            wall_s: f64,
            fingerprint: String,
        }
        return print_json(&BuiltShard {
            out: a.out.display().to_string(),
            shard: shard.to_string(),
            runs,
            runs_total: part.runs_total,
            jobs,
            wall_s: seconds,
            fingerprint: part.fingerprint,
        });
    }
    println!(
        "wrote {}: shard {shard}, {runs} of {} runs on {jobs} threads in {seconds:.1} s",
        a.out.display(),
        part.runs_total
    );
    Ok(())
}

fn run_merge(a: &MergeArgs) -> anyhow::Result<()> {
    let inputs: Vec<(&str, &std::path::Path)> =
        a.shards.iter().map(|p| ("SHARD", p.as_path())).collect();
    crate::fsio::check_outputs(&inputs, &[("--out", &a.out)])?;
    super::safe_out::install_cleanup();
    let shards = a
        .shards
        .iter()
        .map(|p| Ok((p.clone(), crate::table::TableShard::load(p)?)))
        .collect::<anyhow::Result<Vec<_>>>()?;
    let table = crate::table::merge(&shards)?;
    // The merged table passes the loader's full check before it is written.
    let text = serde_yaml::to_string(&table)?;
    Table::from_yaml(&text, &a.out.display().to_string(), None)
        .context("the merged table does not pass the table check")?;
    table.save(&a.out)?;
    if a.json {
        #[derive(Serialize)]
        struct Merged {
            out: String,
            shards: usize,
            cells: usize,
            fingerprint: String,
        }
        return print_json(&Merged {
            out: a.out.display().to_string(),
            shards: shards.len(),
            cells: table.cells.len(),
            fingerprint: table.fingerprint.clone(),
        });
    }
    println!(
        "wrote {}: {} cells from {} shards",
        a.out.display(),
        table.cells.len(),
        shards.len()
    );
    Ok(())
}
