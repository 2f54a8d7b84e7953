//! `wheel-reconfig simulate`: one run of the rocker-bogie plant (thesis 4.5.2).

use anyhow::Context;
use std::io::Write;
use std::path::{Path, PathBuf};

use super::output;
use crate::plant::{self, Drive, Plant, PlantState, RoverConfig, Setup, Start, Terrain};
use crate::plot::{self, Panel, Series};

/// Arguments of `simulate`. Defaults are the thesis sample simulation (Table 4.1).
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Built-in soil name or soil YAML file (ignored with --course).
    #[arg(long, default_value = "dry_sand")]
    pub soil: String,
    /// flat | slope:DEG | bump:HEIGHT[:LENGTH] | points:x,y;x,y;…
    #[arg(long, default_value = "flat")]
    pub terrain: String,
    /// Course file (segments with their own profile and soil); overrides --terrain/--soil.
    #[arg(long)]
    pub course: Option<PathBuf>,
    /// Wheel radius, m (within the actuator range).
    #[arg(long, default_value_t = 0.15)]
    pub radius: f64,
    /// Wheel width, m (default: the actuator's coupling curve, 0.20 m at r = 0.15 m).
    #[arg(long)]
    pub width: Option<f64>,
    /// PWM duty cycle of all motors, percent.
    #[arg(long, conflicts_with = "speed", allow_negative_numbers = true)]
    pub pwm: Option<f64>,
    /// Target speed, m/s (feed-forward duty; negative drives backwards).
    #[arg(long, allow_negative_numbers = true)]
    pub speed: Option<f64>,
    /// Initial motion.
    #[arg(long, value_enum, default_value = "rest")]
    pub start: StartArg,
    /// Simulated time, s.
    #[arg(long, default_value_t = 10.0)]
    pub duration: f64,
    /// Fixed step, s.
    #[arg(long, default_value_t = 0.001)]
    pub dt: f64,
    /// Print the run metrics as one JSON object.
    #[arg(long)]
    pub json: bool,
    /// Write SVG plots into this directory.
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Write the trace (every 10 ms) as CSV.
    #[arg(long)]
    pub csv: Option<PathBuf>,
    /// Rover configuration file (default: the built-in config/rover.yaml).
    #[arg(long)]
    pub rover: Option<PathBuf>,
    /// Rolling contact: exact (quadrature of 4.12–4.14) or tabulated (its interpolated
    /// table, docs/contact_model.md).
    #[arg(long, default_value = "exact")]
    pub contact: crate::physics::ContactModel,
}

#[derive(Debug, Clone, Copy, clap::ValueEnum)]
pub enum StartArg {
    Rest,
    Moving,
}

/// Longest `--duration`, s (a day).
pub const MAX_DURATION_S: f64 = 86_400.0;
/// Most plant steps of one run.
pub const MAX_STEPS: f64 = 1e8;

/// Sampling of the trace for plots and CSV, s.
const TRACE_S: f64 = 0.01;

/// Builds the plant from the arguments (all input checked before the run).
pub fn build(args: &Args) -> anyhow::Result<Plant> {
    let config = match &args.rover {
        Some(p) => RoverConfig::from_file(p)?,
        None => RoverConfig::builtin()?,
    };
    let terrain = match &args.course {
        Some(p) => Terrain::from_course_file(p)?,
        None => Terrain::from_spec(&args.terrain, super::safe_out::soil_arg(&args.soil)?)
            .context("--terrain")?,
    };
    let drive = match (args.pwm, args.speed) {
        (_, Some(v)) => Drive::Speed(v),
        (Some(p), None) => Drive::Duty(p),
        (None, None) => Drive::Duty(50.0),
    };
    let setup = Setup {
        radius_m: args.radius,
        width_m: args.width,
        dt_s: args.dt,
        start: match args.start {
            StartArg::Rest => Start::Rest,
            StartArg::Moving => Start::Moving,
        },
        drive,
    };
    Ok(Plant::with_contact(config, terrain, setup, args.contact)?)
}

/// Runs `simulate`.
pub fn run(args: &Args) -> anyhow::Result<()> {
    if !(args.duration.is_finite() && args.duration > 0.0 && args.duration <= MAX_DURATION_S) {
        anyhow::bail!(
            "--duration {:.6e}: must be a number of seconds above zero and at most {MAX_DURATION_S:.0} (a day)",
            args.duration
        );
    }
    if args.dt.is_finite() && args.dt > 0.0 && args.duration / args.dt > MAX_STEPS {
        anyhow::bail!(
            "--duration {} s at --dt {} s is {:.3e} steps; at most {MAX_STEPS:.0e} (raise --dt or shorten the run)",
            args.duration,
            args.dt,
            args.duration / args.dt
        );
    }
    let mut inputs: Vec<(&str, &Path)> = Vec::new();
    inputs.extend(args.course.as_deref().map(|p| ("--course", p)));
    inputs.extend(args.rover.as_deref().map(|p| ("--rover", p)));
    let soil_path = Path::new(&args.soil);
    if soil_path.exists() {
        inputs.push(("--soil", soil_path));
    }
    let mut outputs: Vec<(&str, &Path)> = Vec::new();
    outputs.extend(args.csv.as_deref().map(|p| ("--csv", p)));
    outputs.extend(args.plot.as_deref().map(|p| ("--plot", p)));
    crate::fsio::check_outputs(&inputs, &outputs)?;
    super::safe_out::install_cleanup();
    let mut plant = build(args)?;
    let record = (args.plot.is_some() || args.csv.is_some()).then_some(TRACE_S);
    let bar = super::safe_out::spinner(
        &format!("simulating {} s of plant time", args.duration),
        args.json,
    );
    let result = plant::run(&mut plant, args.duration, record);
    bar.finish_and_clear();
    let result = result?;
    if let Some(path) = &args.csv {
        write_csv(path, &result.trace)?;
    }
    if let Some(dir) = &args.plot {
        write_plots(dir, &plant, &result.trace)?;
    }
    let m = &result.metrics;
    if args.json {
        output::print_json(m)?;
    } else {
        let row = |k: &str, v: String| vec![k.to_string(), v];
        let w = |a: [f64; 3]| format!("{:.4} / {:.4} / {:.4}", a[0], a[1], a[2]);
        output::print_table(
            &["metric", "value"],
            &[
                row("duration_s", format!("{:.3}", m.duration_s)),
                row("dt_s", format!("{}", m.dt_s)),
                row("duty_pct (rear/middle/front)", w(m.duty_pct)),
                row("distance_m", format!("{:.4}", m.distance_m)),
                row("mean_speed_mps", format!("{:.4}", m.mean_speed_mps)),
                row("mean_slip (rear/middle/front)", w(m.mean_slip)),
                row("max_slip (rear/middle/front)", w(m.max_slip)),
                row("energy_j", format!("{:.2}", m.energy_j)),
                row("mean_power_w", format!("{:.3}", m.mean_power_w)),
                row("mean_egp_pa", format!("{:.1}", m.mean_egp_pa)),
                row("stuck", m.stuck.to_string()),
                row("final_pitch_deg", format!("{:.3}", m.final_pitch_deg)),
            ],
        );
    }
    Ok(())
}

fn write_csv(path: &Path, trace: &[PlantState]) -> anyhow::Result<()> {
    let mut w: Vec<u8> = Vec::new();
    let mut head = vec![
        "time_s",
        "pivot_b_x_m",
        "pivot_b_y_m",
        "pivot_a_x_m",
        "pivot_a_y_m",
        "pitch_deg",
        "bogie_deg",
        "radius_m",
        "width_m",
        "power_w",
    ]
    .into_iter()
    .map(String::from)
    .collect::<Vec<_>>();
    for i in 1..=3 {
        for k in [
            "x_m",
            "y_m",
            "sinkage_m",
            "slip",
            "normal_force_n",
            "drawbar_pull_n",
            "soil_torque_nm",
            "motor_torque_nm",
            "current_a",
            "power_w",
            "egp_pa",
        ] {
            head.push(format!("wheel{i}_{k}"));
        }
    }
    writeln!(w, "{}", head.join(","))?;
    for s in trace {
        let mut row = vec![
            s.time_s,
            s.pivot_b_m[0],
            s.pivot_b_m[1],
            s.pivot_a_m[0],
            s.pivot_a_m[1],
            s.pitch_deg,
            s.bogie_deg,
            s.radius_m,
            s.width_m,
            s.power_w,
        ];
        for ws in &s.wheels {
            row.extend([
                ws.centre_m[0],
                ws.centre_m[1],
                ws.sinkage_m,
                ws.slip,
                ws.normal_force_n,
                ws.drawbar_pull_n,
                ws.soil_torque_nm,
                ws.motor.torque_nm,
                ws.motor.current_a,
                ws.motor.power_w,
                ws.egp_pa,
            ]);
        }
        let text: Vec<String> = row.iter().map(|v| format!("{v:.6}")).collect();
        writeln!(w, "{}", text.join(","))?;
    }
    crate::fsio::write_output(path, &w).with_context(|| format!("--csv {}", path.display()))?;
    Ok(())
}

fn write_plots(dir: &Path, plant: &Plant, trace: &[PlantState]) -> anyhow::Result<()> {
    std::fs::create_dir_all(dir).with_context(|| format!("--plot {}", dir.display()))?;
    let series = |name: &str, f: &dyn Fn(&PlantState) -> (f64, f64)| {
        Series::new(name, trace.iter().map(f).collect())
    };
    let names = ["rear (1)", "middle (2)", "front (3)"];
    let x_lo = trace.first().map_or(0.0, |s| s.wheels[0].centre_m[0]) - 0.3;
    let x_hi = trace.last().map_or(2.0, |s| s.wheels[2].centre_m[0]) + 0.3;
    let ground: Vec<(f64, f64)> = {
        let n = 400;
        (0..=n)
            .map(|i| {
                let x = x_lo + (x_hi - x_lo) * i as f64 / n as f64;
                (x, plant.terrain().height(x))
            })
            .collect()
    };
    let mut paths = vec![Series::new("ground", ground)];
    for (i, name) in names.iter().enumerate() {
        paths.push(series(&format!("wheel {name}"), &|s| {
            (s.wheels[i].centre_m[0], s.wheels[i].centre_m[1])
        }));
    }
    paths.push(series("pivot B", &|s| (s.pivot_b_m[0], s.pivot_b_m[1])));
    paths.push(series("pivot A", &|s| (s.pivot_a_m[0], s.pivot_a_m[1])));
    plot::line_chart(
        &dir.join("trajectory.svg"),
        &Panel::new(
            "Ground profile, wheel centres and pivots (Figs 4.17/4.20/4.22)",
            "x (m)",
            "y (m)",
            paths,
        ),
    )?;
    let per_wheel = |f: &dyn Fn(&PlantState, usize) -> f64| -> Vec<Series> {
        (0..3)
            .map(|i| series(names[i], &|s| (s.time_s, f(s, i))))
            .collect()
    };
    plot::line_chart(
        &dir.join("slip.svg"),
        &Panel::new(
            "Slip ratio (Figs 4.18/4.19/4.21/4.23)",
            "time (s)",
            "slip",
            per_wheel(&|s, i| s.wheels[i].slip),
        ),
    )?;
    plot::panels(
        &dir.join("state.svg"),
        &[
            Panel::new(
                "Pitch",
                "time (s)",
                "pitch (deg)",
                vec![
                    series("rocker+chassis", &|s| (s.time_s, s.pitch_deg)),
                    series("bogie (relative)", &|s| (s.time_s, s.bogie_deg)),
                ],
            ),
            Panel::new(
                "Wheel loads",
                "time (s)",
                "normal force (N)",
                per_wheel(&|s, i| s.wheels[i].normal_force_n),
            ),
            Panel::new(
                "Motor current",
                "time (s)",
                "current (A)",
                per_wheel(&|s, i| s.wheels[i].motor.current_a),
            ),
            Panel::new(
                "Motor power",
                "time (s)",
                "power (W)",
                per_wheel(&|s, i| s.wheels[i].motor.power_w),
            ),
        ],
    )?;
    Ok(())
}
