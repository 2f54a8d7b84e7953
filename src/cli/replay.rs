//! `wheel-reconfig replay BAG`: regression-test the controller against recorded bags with
//! the full plant model (see `crate::replay::run` for what is read and written).
//!
//! BAG is one bag (a `.mcap` file, or a rosbag2 directory with `metadata.yaml` or split
//! `.mcap` files) or a folder of bags (every sub-directory that is a bag, and every `.mcap`
//! file directly in it): then each is replayed, `--out`, `--report` and `--plot` name
//! directories (one `NAME.mcap`, `NAME.json`, `NAME/` per bag) and a summary is printed.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use anyhow::Context;
use serde::Serialize;

use super::output::{print_json, print_table};
use crate::plant::RoverConfig;
use crate::plot::{line_chart, panels, Panel, Series};
use crate::replay::compare::Tolerances;
use crate::replay::gate::{bag_name, Baseline, GateFailed, GateReport, Verdict};
use crate::replay::report::ReplayReport;
use crate::replay::run::{replay, ReplayOptions, Topics};
use crate::replay::{Plots, ReplayConfig};
use crate::table::Table;
use crate::viz::html::{self, InlinePlot};

/// Arguments of `replay`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// A bag (`.mcap` file or rosbag2 directory) or a folder of bags.
    pub bag: PathBuf,
    /// Look-up table (default: the built-in shipped table, `config/lookup_table.yaml`).
    #[arg(long)]
    pub table: Option<PathBuf>,
    /// Rover configuration (default: the rover the table was built for).
    #[arg(long)]
    pub rover: Option<PathBuf>,
    /// Controller parameters as the node's ROS 2 parameter file (read by the node's own
    /// loader); default `config/node.yaml` when it exists, else the built-in defaults.
    #[arg(long)]
    pub params_file: Option<PathBuf>,
    /// Topic remap FROM:=TO, e.g. `/terrain_class:=/rover/terrain_class` (repeatable).
    #[arg(long)]
    pub remap: Vec<String>,
    /// Start of the replayed window, seconds from the bag's first message.
    #[arg(long)]
    pub start: Option<f64>,
    /// End of the replayed window, seconds from the bag's first message.
    #[arg(long)]
    pub end: Option<f64>,
    /// Output bag (`.mcap`; a directory for a folder of bags).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Report JSON (a directory for a folder of bags).
    #[arg(long)]
    pub report: Option<PathBuf>,
    /// Directory for the SVG plots (terrain, slip, wheel size, power).
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Plant step, s (5 ms passes the plant's halving check; it is also checked for
    /// stability on every soil of the ground).
    #[arg(long, default_value_t = 0.005)]
    pub dt: f64,
    /// Controller tick (pwm_setpoint) rate, Hz (default: the node's `pwm_rate_hz`).
    #[arg(long)]
    pub tick_hz: Option<f64>,
    /// Simulated wheel_state rate, Hz.
    #[arg(long, default_value_t = 50.0)]
    pub wheel_state_hz: f64,
    /// plant_state rate, Hz.
    #[arg(long, default_value_t = 10.0)]
    pub plant_state_hz: f64,
    /// Feed the bag's recorded wheel_state to the controller instead of the plant's own
    /// (default: the loop closes on the simulated plant and the recorded state is only
    /// compared); divergences of the recorded state are then warnings in the report.
    #[arg(long)]
    pub recorded_wheel_state: bool,
    /// The default (kept for old command lines): the controller sees the simulated plant.
    #[arg(long, hide = true, conflicts_with = "recorded_wheel_state")]
    pub simulated_wheel_state: bool,
    /// Rolling contact of the replayed plant: tabulated (the quadrature's interpolated
    /// table, ≈ 3× faster, run metrics within 0.5 %) or exact (the quadrature itself);
    /// docs/contact_model.md.
    #[arg(long, default_value = "tabulated")]
    pub contact: crate::physics::ContactModel,
    /// Wheel radius at the start when the bag has no wheel_state, m (default: the rover's
    /// design radius, 0.15 m for the shipped rover).
    #[arg(long)]
    pub initial_radius: Option<f64>,
    /// Prefix of the simulated topics in the output bag.
    #[arg(long, default_value = "/replay")]
    pub prefix: String,
    /// Longest log-time gap between messages that is replayed, s (default 600); a longer one
    /// is an error naming it (replay the parts on either side with --start/--end).
    #[arg(long)]
    pub max_gap: Option<f64>,
    /// Print the report (or the folder summary) as one JSON object (with `--baseline`, its
    /// `gate` member carries the comparison).
    #[arg(long)]
    pub json: bool,
    /// Regression gate: compare each bag's report with a previous run's (a report `.json`,
    /// a folder summary `.json`, or a folder of `NAME.json` reports as `--report DIR`
    /// writes); exit code 3 when a metric leaves its tolerance or a bag has no baseline.
    #[arg(long)]
    pub baseline: Option<PathBuf>,
    /// Tolerances over the defaults, e.g. `energy=5%,mean_slip=0.02,reconfigurations=0`
    /// (`N%`: relative to the baseline; a plain number: absolute, in the metric's unit).
    #[arg(long)]
    pub tolerance: Option<String>,
    /// JUnit XML file: one test case per bag, its failure text the diff.
    #[arg(long)]
    pub junit: Option<PathBuf>,
    /// Self-contained HTML page: summary, reconfigurations, the diff against `--baseline`
    /// and the plots inline (a folder: one page, an index and a section per bag).
    #[arg(long)]
    pub html: Option<PathBuf>,
    /// Bags replayed at once for a folder (default: all cores); results do not depend on it.
    #[arg(long, value_parser = clap::value_parser!(u16).range(1..))]
    pub jobs: Option<u16>,
    /// Replay only shard K of N of a folder's bags (sorted; bag i belongs to shard
    /// i mod N + 1): their outputs and the summary of that slice.
    #[arg(long, value_name = "K/N")]
    pub shard: Option<crate::shard::Shard>,
}

/// The folder summary.
#[derive(Debug, Serialize)]
struct Summary {
    bags: usize,
    failed: usize,
    total_energy_j: f64,
    total_reconfigurations: u64,
    total_stuck_events: usize,
    reports: Vec<serde_json::Value>,
    #[serde(skip_serializing_if = "Option::is_none")]
    gate: Option<GateReport>,
}

/// What the gate needs: the baseline (if any) and the tolerances.
struct GateArgs {
    baseline: Option<Baseline>,
    tolerances: Tolerances,
}

/// Runs `replay`.
pub fn run(a: &Args) -> anyhow::Result<()> {
    check_paths(a)?;
    if let Some(g) = a.max_gap {
        crate::error::in_range("--max-gap", g, 0.001, crate::replay::run::MAX_WINDOW_S)?;
    }
    super::safe_out::install_cleanup();
    let table = Arc::new(match &a.table {
        Some(p) => Table::load(p, None).with_context(|| format!("table {}", p.display()))?,
        None => Table::from_yaml(
            crate::ros::params::BUILTIN_TABLE,
            "built-in table (config/lookup_table.yaml)",
            None,
        )?,
    });
    let rover = match &a.rover {
        Some(p) => RoverConfig::from_file(p)?,
        None => table.rover.clone(),
    };
    let initial_radius_m = a.initial_radius.unwrap_or(rover.geometry.design_radius_m);
    // The node's own parameter loader, so replay and node read the same file the same way.
    let node_file = match &a.params_file {
        Some(p) => Some(p.clone()),
        None => Some(PathBuf::from("config/node.yaml")).filter(|p| p.exists()),
    };
    let node = crate::ros::params::load(
        &node_file.into_iter().collect::<Vec<_>>(),
        &crate::ros::params::RosArgs::default(),
        None,
    )?;
    let params = node.controller.clone();
    let tick_hz = a.tick_hz.unwrap_or(node.pwm_rate_hz);
    let mut topics = Topics::default();
    for r in &a.remap {
        topics.remap(r)?;
    }
    let opts = ReplayOptions {
        config: ReplayConfig {
            rover,
            params,
            dt_s: a.dt,
            tick_hz,
            wheel_state_hz: a.wheel_state_hz,
            plant_state_hz: a.plant_state_hz,
            use_recorded_wheel_state: a.recorded_wheel_state,
            initial_radius_m,
            contact: a.contact,
        },
        topics,
        start_s: a.start,
        end_s: a.end,
        out: a.out.clone(),
        prefix: a.prefix.clone(),
        progress: !a.json && {
            use std::io::IsTerminal;
            std::io::stderr().is_terminal() && std::io::stdout().is_terminal()
        },
        max_gap_s: a.max_gap,
    };
    opts.config.validate()?;
    let gate = GateArgs {
        baseline: a.baseline.as_deref().map(load_baseline).transpose()?,
        tolerances: Tolerances::default().with(a.tolerance.as_deref().unwrap_or(""))?,
    };
    anyhow::ensure!(
        a.tolerance.is_none() || gate.baseline.is_some(),
        "--tolerance needs --baseline (the run to compare with)"
    );
    match crate::shard::folder_shard(a.shard, &a.bag, bags_in_folder(&a.bag)?)? {
        None => single(a, &table, &opts, &gate),
        Some(bags) => folder(a, &bags, &table, opts, &gate),
    }
}

fn single(
    a: &Args,
    table: &Arc<Table>,
    opts: &ReplayOptions,
    gate: &GateArgs,
) -> anyhow::Result<()> {
    let result = one(
        &a.bag,
        table,
        opts,
        a.report.as_deref(),
        a.plot.as_deref(),
        a.html.is_some(),
    );
    let name = bag_name(&a.bag.display().to_string());
    let value = match &result {
        Ok((r, _)) => Ok(serde_json::to_value(r)?),
        Err(e) => Err(format!("{e:#}")),
    };
    let verdicts = judge(&[(name, value.clone())], gate, true, wants_gate(a));
    let (report, plots) = match result {
        Ok(r) => r,
        Err(e) => {
            // The JUnit file still shows the failed replay.
            if let (Some(g), Some(p)) = (&verdicts, &a.junit) {
                crate::fsio::write_output(p, g.junit("wheel-reconfig replay").as_bytes())?;
            }
            return Err(e);
        }
    };
    if let Some(p) = &a.html {
        let verdict = verdicts
            .as_ref()
            .filter(|_| a.baseline.is_some())
            .and_then(|g| g.verdicts.first());
        let page = html::run_page(&html::Run {
            report: &report,
            verdict,
            plots: &plots,
        });
        crate::fsio::write_output(p, page.as_bytes())?;
    }
    if a.json {
        match &verdicts {
            Some(g) => {
                let mut v = value.unwrap_or_default();
                if let Some(o) = v.as_object_mut() {
                    o.insert("gate".into(), serde_json::to_value(g)?);
                }
                print_json(&v)?;
            }
            None => print_json(&report)?,
        }
    } else {
        print_report(&report);
        if let Some(g) = &verdicts {
            print_gate(g, a);
        }
    }
    finish_gate(a, verdicts.as_ref())
}

/// The verdicts of every bag when a baseline or a JUnit file is asked for.
fn judge(
    results: &[(String, Result<serde_json::Value, String>)],
    gate: &GateArgs,
    single_run: bool,
    wanted: bool,
) -> Option<GateReport> {
    if !wanted {
        return None;
    }
    let verdicts = results
        .iter()
        .map(|(name, r)| {
            let now = r.as_ref().map_err(String::as_str);
            match &gate.baseline {
                Some(b) => Verdict::of(name, now, b.get(name, single_run), &gate.tolerances),
                None => Verdict {
                    bag: name.clone(),
                    passed: now.is_ok(),
                    error: now.err().map(|e| format!("replay failed: {e}")),
                    metrics: Vec::new(),
                },
            }
        })
        .collect();
    Some(GateReport::new(verdicts, gate.tolerances.clone()))
}

fn print_gate(g: &GateReport, a: &Args) {
    let Some(base) = &a.baseline else {
        return;
    };
    if g.passed {
        println!(
            "gate: {} bag(s) within the tolerances of {}",
            g.bags,
            base.display()
        );
    } else {
        println!(
            "gate: {} of {} bag(s) outside the tolerances of {}:",
            g.failed,
            g.bags,
            base.display()
        );
        print_table(
            &["bag", "metric", "baseline", "now", "limit", "result"],
            &g.rows(false),
        );
    }
}

/// Writes the JUnit file and turns a failed gate into its exit code.
fn finish_gate(a: &Args, g: Option<&GateReport>) -> anyhow::Result<()> {
    let Some(g) = g else {
        return Ok(());
    };
    if let Some(p) = &a.junit {
        crate::fsio::write_output(p, g.junit("wheel-reconfig replay").as_bytes())?;
    }
    if a.baseline.is_some() && !g.passed {
        return Err(GateFailed {
            failed: g.failed,
            bags: g.bags,
        }
        .into());
    }
    Ok(())
}

/// Reads a baseline: a report or folder summary `.json`, or a folder of `NAME.json`.
fn load_baseline(path: &Path) -> anyhow::Result<Baseline> {
    let parse = |p: &Path| -> anyhow::Result<serde_json::Value> {
        let text = crate::fsio::read_regular(p)?;
        serde_json::from_str(&text).with_context(|| format!("baseline {}: not JSON", p.display()))
    };
    let mut b = Baseline::default();
    let md = std::fs::metadata(path).map_err(|e| crate::Error::io(path, e))?;
    if md.is_dir() {
        let mut files: Vec<PathBuf> = std::fs::read_dir(path)
            .map_err(|e| crate::Error::io(path, e))?
            .flatten()
            .map(|e| e.path())
            .filter(|p| p.extension().is_some_and(|x| x == "json") && p.is_file())
            .collect();
        files.sort();
        for f in &files {
            let name = bag_name(&f.display().to_string());
            b.add(Some(&name), parse(f)?);
        }
        anyhow::ensure!(
            !b.0.is_empty(),
            "baseline {}: no report .json in the folder",
            path.display()
        );
    } else {
        b.add(None, parse(path)?);
    }
    Ok(b)
}

/// Refuses outputs that would destroy an input or each other, and an input that is no bag.
fn check_paths(a: &Args) -> anyhow::Result<()> {
    let md = std::fs::metadata(&a.bag).map_err(|e| crate::Error::io(&a.bag, e))?;
    anyhow::ensure!(
        md.is_file() || md.is_dir(),
        "{}: is not a bag: give a .mcap file, a rosbag2 folder or a folder of bags",
        a.bag.display()
    );
    let mut inputs: Vec<(&str, &Path)> = vec![("BAG", &a.bag)];
    inputs.extend(a.table.as_deref().map(|p| ("--table", p)));
    inputs.extend(a.rover.as_deref().map(|p| ("--rover", p)));
    inputs.extend(a.params_file.as_deref().map(|p| ("--params-file", p)));
    inputs.extend(a.baseline.as_deref().map(|p| ("--baseline", p)));
    let mut outputs: Vec<(&str, &Path)> = Vec::new();
    outputs.extend(a.out.as_deref().map(|p| ("--out", p)));
    outputs.extend(a.report.as_deref().map(|p| ("--report", p)));
    outputs.extend(a.plot.as_deref().map(|p| ("--plot", p)));
    outputs.extend(a.junit.as_deref().map(|p| ("--junit", p)));
    outputs.extend(a.html.as_deref().map(|p| ("--html", p)));
    crate::fsio::check_outputs(&inputs, &outputs)?;
    if md.is_dir() {
        // An output inside the bag folder would become part of the bag.
        let bag = crate::fsio::resolve(&a.bag);
        for (name, p) in &outputs {
            let r = crate::fsio::resolve(p);
            anyhow::ensure!(
                !r.starts_with(&bag),
                "{name} {} is inside the input bag folder {}; it would be read as part of it, \
                 choose a path outside",
                p.display(),
                a.bag.display()
            );
        }
    }
    Ok(())
}

/// One bag replayed: its report, and its plots inline when `html` (for `--html`).
fn one(
    bag: &Path,
    table: &Arc<Table>,
    opts: &ReplayOptions,
    report_path: Option<&Path>,
    plot_dir: Option<&Path>,
    html: bool,
) -> anyhow::Result<(ReplayReport, Vec<InlinePlot>)> {
    let sim = super::table::simulator_by_name(&table.model)?;
    let finished = replay(bag, table.clone(), sim, opts)
        .with_context(|| format!("replay of {}", bag.display()))?;
    if let Some(p) = report_path {
        let mut text = serde_json::to_string_pretty(&finished.report)?;
        text.push('\n');
        crate::table::write_atomic(p, text.as_bytes())?;
    }
    if let Some(dir) = plot_dir {
        write_plots(dir, &finished.plots)?;
    }
    let inline = if html {
        inline_plots(&finished.plots)?
    } else {
        Vec::new()
    };
    Ok((finished.report, inline))
}

/// The plots `--plot` writes, as SVG text for the HTML page.
fn inline_plots(p: &Plots) -> anyhow::Result<Vec<InlinePlot>> {
    let dir = tempfile::tempdir().context("cannot create a temporary folder for the plots")?;
    write_plots(dir.path(), p)?;
    [
        ("Ground profile and wheel centres", "terrain.svg"),
        ("Slip", "slip.svg"),
        ("Wheel radius and width", "wheel_size.svg"),
        ("Drive power", "power.svg"),
    ]
    .into_iter()
    .map(|(title, file)| {
        let path = dir.path().join(file);
        Ok(InlinePlot {
            title: title.into(),
            svg: std::fs::read_to_string(&path)
                .with_context(|| format!("cannot read {}", path.display()))?,
        })
    })
    .collect()
}

fn folder(
    a: &Args,
    bags: &[PathBuf],
    table: &Arc<Table>,
    mut opts: ReplayOptions,
    gate: &GateArgs,
) -> anyhow::Result<()> {
    let names: Vec<String> = bags
        .iter()
        .map(|b| bag_name(&b.display().to_string()))
        .collect();
    // Per-bag outputs are named after the bag: two bags of one name would overwrite.
    for (i, n) in names.iter().enumerate() {
        if let Some(j) = names.iter().skip(i + 1).position(|m| m == n) {
            anyhow::bail!(
                "{} and {} have the same name '{n}': their outputs would overwrite each other; \
                 rename one",
                bags[i].display(),
                bags[i + 1 + j].display()
            );
        }
    }
    for d in [&a.out, &a.report, &a.plot].into_iter().flatten() {
        std::fs::create_dir_all(d).with_context(|| format!("cannot create {}", d.display()))?;
    }
    let jobs = a
        .jobs
        .map(usize::from)
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    // One progress bar per bag would interleave.
    opts.progress &= jobs == 1;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs)
        .build()
        .context("cannot start the replay threads")?;
    let results: Vec<Result<(ReplayReport, Vec<InlinePlot>), String>> = pool.install(|| {
        use rayon::prelude::*;
        bags.par_iter()
            .zip(names.par_iter())
            .map(|(bag, name)| {
                let mut o = opts.clone();
                o.out = a.out.as_ref().map(|d| d.join(format!("{name}.mcap")));
                let report = a.report.as_ref().map(|d| d.join(format!("{name}.json")));
                let plot = a.plot.as_ref().map(|d| d.join(name));
                one(
                    bag,
                    table,
                    &o,
                    report.as_deref(),
                    plot.as_deref(),
                    a.html.is_some(),
                )
                .map_err(|e| format!("{e:#}"))
            })
            .collect()
    });
    let mut summary = Summary {
        bags: bags.len(),
        failed: 0,
        total_energy_j: 0.0,
        total_reconfigurations: 0,
        total_stuck_events: 0,
        reports: Vec::new(),
        gate: None,
    };
    let mut rows = Vec::new();
    let mut judged = Vec::new();
    let mut pages: Vec<(String, ReplayReport, Vec<InlinePlot>)> = Vec::new();
    let mut failed_runs = Vec::new();
    for ((bag, name), result) in bags.iter().zip(&names).zip(results) {
        match result {
            Ok((r, plots)) => {
                summary.total_energy_j += r.energy_j;
                summary.total_reconfigurations += r.reconfiguration_count;
                summary.total_stuck_events += r.stuck_events.len();
                rows.push(vec![
                    name.clone(),
                    format!("{:.1}", r.simulated_s),
                    format!("{:.1}", r.energy_j),
                    r.reconfiguration_count.to_string(),
                    r.stuck_events.len().to_string(),
                    if r.terrain_topic_found {
                        "yes"
                    } else {
                        "no terrain topic"
                    }
                    .into(),
                ]);
                let v = serde_json::to_value(&r)?;
                judged.push((name.clone(), Ok(v.clone())));
                summary.reports.push(v);
                if a.html.is_some() {
                    pages.push((name.clone(), r, plots));
                }
            }
            Err(e) => {
                summary.failed += 1;
                rows.push(vec![
                    name.clone(),
                    "-".into(),
                    "-".into(),
                    "-".into(),
                    "-".into(),
                    format!("error: {e}"),
                ]);
                summary
                    .reports
                    .push(serde_json::json!({"bag": bag.display().to_string(), "error": e}));
                failed_runs.push((name.clone(), e.clone()));
                judged.push((name.clone(), Err(e)));
            }
        }
    }
    summary.gate = judge(&judged, gate, false, wants_gate(a));
    if let Some(p) = &a.html {
        let gated = summary.gate.as_ref().filter(|_| a.baseline.is_some());
        let runs: Vec<html::Run<'_>> = pages
            .iter()
            .map(|(name, r, plots)| html::Run {
                report: r,
                verdict: gated.and_then(|g| g.verdicts.iter().find(|v| &v.bag == name)),
                plots,
            })
            .collect();
        let title = format!("wheel-reconfig replay of {}", a.bag.display());
        let page = html::index_page(&title, &runs, &failed_runs, gated);
        crate::fsio::write_output(p, page.as_bytes())?;
    }
    if a.json {
        print_json(&summary)?;
    } else {
        print_table(
            &[
                "bag",
                "simulated_s",
                "energy_j",
                "reconfigurations",
                "stuck",
                "terrain",
            ],
            &rows,
        );
        if let Some(g) = &summary.gate {
            print_gate(g, a);
        }
    }
    let gated = finish_gate(a, summary.gate.as_ref());
    anyhow::ensure!(
        summary.failed == 0,
        "{} of {} bags failed: {}",
        summary.failed,
        summary.bags,
        failed_runs
            .iter()
            .map(|(name, e)| format!("{name}: {e}"))
            .collect::<Vec<_>>()
            .join("; ")
    );
    gated
}

fn wants_gate(a: &Args) -> bool {
    a.baseline.is_some() || a.junit.is_some()
}

/// `Some(bags)` when `path` is a folder of bags rather than one bag.
fn bags_in_folder(path: &Path) -> anyhow::Result<Option<Vec<PathBuf>>> {
    if !path.is_dir() || path.join("metadata.yaml").exists() {
        return Ok(None);
    }
    let mut bags = Vec::new();
    let mut loose = Vec::new();
    let root = crate::fsio::resolve(path);
    let mut seen = vec![root.clone()];
    for entry in
        std::fs::read_dir(path).with_context(|| format!("cannot read {}", path.display()))?
    {
        let p = entry?.path();
        // A symlink to the folder itself or to a bag already listed is not another bag.
        let canonical = crate::fsio::resolve(&p);
        if seen.contains(&canonical) {
            continue;
        }
        seen.push(canonical);
        if p.is_dir() {
            let is_bag = p.join("metadata.yaml").exists()
                || std::fs::read_dir(&p)
                    .map(|d| d.flatten().any(|e| bag_file_stem(&e.path()).is_some()))
                    .unwrap_or(false);
            if is_bag {
                bags.push(p);
            }
        } else if bag_file_stem(&p).is_some() {
            loose.push(p);
        }
    }
    if bags.is_empty() && is_split_without_metadata(path, &loose) {
        // Only `<folder>_<N>.mcap` files: one rosbag2 bag split into files whose
        // metadata.yaml is missing (e.g. a killed recorder).
        return Ok(None);
    }
    bags.extend(loose);
    bags.sort();
    Ok(Some(bags))
}

/// The name of a bag file without its storage suffix (`.mcap`, `.db3`, either with
/// `.zstd`); `None` for any other file.
fn bag_file_stem(path: &Path) -> Option<&str> {
    let name = path.file_name()?.to_str()?;
    let name = name.strip_suffix(".zstd").unwrap_or(name);
    name.strip_suffix(".mcap")
        .or_else(|| name.strip_suffix(".db3"))
}

/// Whether `files` are the pieces of one split rosbag2 bag named after `folder`
/// (`<folder>_0.mcap`, `<folder>_1.mcap`, …, as rosbag2 names them); any other set of
/// loose `.mcap` files is a folder of separate bags.
fn is_split_without_metadata(folder: &Path, files: &[PathBuf]) -> bool {
    let Some(stem) = crate::fsio::resolve(folder)
        .file_name()
        .and_then(|n| n.to_str())
        .map(|n| format!("{n}_"))
    else {
        return false;
    };
    files.len() <= 1
        || files.iter().all(|f| {
            bag_file_stem(f)
                .and_then(|s| s.strip_prefix(stem.as_str()))
                .is_some_and(|n| !n.is_empty() && n.bytes().all(|b| b.is_ascii_digit()))
        })
}

fn print_report(r: &ReplayReport) {
    println!("bag: {}", r.bag);
    if !r.terrain_topic_found {
        println!(
            "no terrain topic found ({}): nothing simulated",
            r.terrain_topic
        );
    }
    println!(
        "window {:.3}–{:.3} s, simulated {:.3} s at dt {} s",
        r.start_s, r.end_s, r.simulated_s, r.plant_dt_s
    );
    println!(
        "energy {:.2} J, mean power {:.2} W, slip mean {:.3} max {:.3}, mean EGP {:.0} Pa, distance {:.2} m",
        r.energy_j, r.mean_power_w, r.mean_slip, r.max_slip, r.mean_egp_pa, r.distance_m
    );
    println!("reconfigurations: {}", r.reconfiguration_count);
    let rows: Vec<Vec<String>> = r
        .reconfigurations
        .iter()
        .map(|c| {
            vec![
                format!("{:.3}", c.time_s),
                c.from_radius_m.map_or("-".into(), |v| format!("{v:.4}")),
                format!("{:.4}", c.to_radius_m),
                c.source.clone(),
                c.reason.clone(),
            ]
        })
        .collect();
    if !rows.is_empty() {
        print_table(
            &["time_s", "from_radius_m", "to_radius_m", "source", "reason"],
            &rows,
        );
    }
    println!("stuck events: {}", r.stuck_events.len());
    for w in &r.warnings {
        println!("warning: {w}");
    }
    if let Some(o) = &r.output_bag {
        println!("wrote {o}");
    }
}

fn write_plots(dir: &Path, p: &Plots) -> anyhow::Result<()> {
    std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    let names = ["rear", "middle", "front"];
    let mut terrain = vec![Series::new(
        "ground (under front wheel)",
        p.ground.points().to_vec(),
    )];
    for (n, t) in names.iter().zip(&p.wheel_centres) {
        terrain.push(Series::new(
            format!("{n} wheel centre"),
            t.points().to_vec(),
        ));
    }
    line_chart(
        &dir.join("terrain.svg"),
        &Panel::new(
            "Ground profile and wheel centres",
            "x (m)",
            "y (m)",
            terrain,
        ),
    )?;
    let slip = names
        .iter()
        .zip(&p.slip)
        .map(|(n, t)| Series::new(format!("{n} wheel"), t.points().to_vec()))
        .collect();
    line_chart(
        &dir.join("slip.svg"),
        &Panel::new("Slip", "time (s)", "slip (-)", slip),
    )?;
    panels(
        &dir.join("wheel_size.svg"),
        &[
            Panel::new(
                "Wheel radius",
                "time (s)",
                "radius (m)",
                vec![Series::new("radius", p.radius.points().to_vec())],
            ),
            Panel::new(
                "Wheel width",
                "time (s)",
                "width (m)",
                vec![Series::new("width", p.width.points().to_vec())],
            ),
        ],
    )?;
    line_chart(
        &dir.join("power.svg"),
        &Panel::new(
            "Drive power (three motors)",
            "time (s)",
            "power (W)",
            vec![Series::new("power", p.power.points().to_vec())],
        ),
    )?;
    Ok(())
}
