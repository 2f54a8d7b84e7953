//! `wheel-reconfig replay BAG`: regression-test the controller against recorded bags with
//! the full plant model (see `crate::bag::replay` for what is read and written).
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
use crate::bag::replay::{replay, ReplayOptions, Topics};
use crate::plant::RoverConfig;
use crate::plot::{line_chart, panels, Panel, Series};
use crate::replay::report::ReplayReport;
use crate::replay::{Plots, ReplayConfig};
use crate::table::Table;

/// Arguments of `replay`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// A bag (`.mcap` file or rosbag2 directory) or a folder of bags.
    pub bag: PathBuf,
    /// Look-up table.
    #[arg(long, default_value = "config/lookup_table.yaml")]
    pub table: PathBuf,
    /// Rover configuration (default: the built-in `config/rover.yaml`).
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
    /// Wheel radius at the start when the bag has no wheel_state, m.
    #[arg(long, default_value_t = 0.15)]
    pub initial_radius: f64,
    /// Prefix of the simulated topics in the output bag.
    #[arg(long, default_value = "/replay")]
    pub prefix: String,
    /// Longest log-time gap between messages that is replayed, s (default 600); a longer one
    /// is an error naming it (replay the parts on either side with --start/--end).
    #[arg(long)]
    pub max_gap: Option<f64>,
    /// Print the report (or the folder summary) as one JSON object.
    #[arg(long)]
    pub json: bool,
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
}

/// Runs `replay`.
pub fn run(a: &Args) -> anyhow::Result<()> {
    check_paths(a)?;
    if let Some(g) = a.max_gap {
        crate::error::in_range("--max-gap", g, 0.001, crate::bag::replay::MAX_WINDOW_S)?;
    }
    super::safe_out::install_cleanup();
    let table = Arc::new(
        Table::load(&a.table, None).with_context(|| format!("table {}", a.table.display()))?,
    );
    let rover = match &a.rover {
        Some(p) => RoverConfig::from_file(p)?,
        None => RoverConfig::builtin()?,
    };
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
            initial_radius_m: a.initial_radius,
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
    match bags_in_folder(&a.bag)? {
        None => {
            let report = one(
                &a.bag,
                &table,
                &opts,
                a.report.as_deref(),
                a.plot.as_deref(),
            )?;
            if a.json {
                print_json(&report)
            } else {
                print_report(&report);
                Ok(())
            }
        }
        Some(bags) => folder(a, &bags, &table, opts),
    }
}

/// Refuses outputs that would destroy an input or each other, and an input that is no bag.
fn check_paths(a: &Args) -> anyhow::Result<()> {
    let md = std::fs::metadata(&a.bag).map_err(|e| crate::Error::io(&a.bag, e))?;
    anyhow::ensure!(
        md.is_file() || md.is_dir(),
        "{}: is not a bag: give a .mcap file, a rosbag2 folder or a folder of bags",
        a.bag.display()
    );
    let mut inputs: Vec<(&str, &Path)> = vec![("BAG", &a.bag), ("--table", &a.table)];
    inputs.extend(a.rover.as_deref().map(|p| ("--rover", p)));
    inputs.extend(a.params_file.as_deref().map(|p| ("--params-file", p)));
    let mut outputs: Vec<(&str, &Path)> = Vec::new();
    outputs.extend(a.out.as_deref().map(|p| ("--out", p)));
    outputs.extend(a.report.as_deref().map(|p| ("--report", p)));
    outputs.extend(a.plot.as_deref().map(|p| ("--plot", p)));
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

fn one(
    bag: &Path,
    table: &Arc<Table>,
    opts: &ReplayOptions,
    report_path: Option<&Path>,
    plot_dir: Option<&Path>,
) -> anyhow::Result<ReplayReport> {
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
    Ok(finished.report)
}

fn folder(
    a: &Args,
    bags: &[PathBuf],
    table: &Arc<Table>,
    opts: ReplayOptions,
) -> anyhow::Result<()> {
    for d in [&a.out, &a.report, &a.plot].into_iter().flatten() {
        std::fs::create_dir_all(d).with_context(|| format!("cannot create {}", d.display()))?;
    }
    let mut summary = Summary {
        bags: bags.len(),
        failed: 0,
        total_energy_j: 0.0,
        total_reconfigurations: 0,
        total_stuck_events: 0,
        reports: Vec::new(),
    };
    let mut rows = Vec::new();
    for bag in bags {
        let name = bag
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| "bag".into());
        let mut o = opts.clone();
        o.out = a.out.as_ref().map(|d| d.join(format!("{name}.mcap")));
        let report = a.report.as_ref().map(|d| d.join(format!("{name}.json")));
        let plot = a.plot.as_ref().map(|d| d.join(&name));
        match one(bag, table, &o, report.as_deref(), plot.as_deref()) {
            Ok(r) => {
                summary.total_energy_j += r.energy_j;
                summary.total_reconfigurations += r.reconfiguration_count;
                summary.total_stuck_events += r.stuck_events.len();
                rows.push(vec![
                    name,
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
                summary.reports.push(serde_json::to_value(&r)?);
            }
            Err(e) => {
                summary.failed += 1;
                rows.push(vec![
                    name,
                    "-".into(),
                    "-".into(),
                    "-".into(),
                    "-".into(),
                    format!("error: {e:#}"),
                ]);
                summary
                    .reports
                    .push(serde_json::json!({"bag": bag.display().to_string(), "error": format!("{e:#}")}));
            }
        }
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
    }
    anyhow::ensure!(
        summary.failed == 0,
        "{} of {} bags failed",
        summary.failed,
        summary.bags
    );
    Ok(())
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
                    .map(|d| {
                        d.flatten()
                            .any(|e| e.path().extension().is_some_and(|x| x == "mcap"))
                    })
                    .unwrap_or(false);
            if is_bag {
                bags.push(p);
            }
        } else if p.extension().is_some_and(|x| x == "mcap") {
            loose.push(p);
        }
    }
    if bags.is_empty() {
        // Only .mcap files: one rosbag2 bag split into files.
        return Ok(None);
    }
    bags.extend(loose);
    bags.sort();
    Ok(Some(bags))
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
