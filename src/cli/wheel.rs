//! `wheel-reconfig wheel`: single-wheel test rig. Solves the entry angle at which the soil
//! carries the load (rigid 4.1–4.14 or elastic 4.15–4.23) at one slip or over a slip sweep.

use anyhow::Context;
use serde::Serialize;
use std::path::PathBuf;

use super::output::{print_json, print_table};
use super::soils::SoilRow;
use crate::error::{in_range, non_negative, positive};
use crate::physics::contact::{sinkage_from_entry, static_contact_angle};
use crate::physics::elastic::elastic_contact;
use crate::physics::{Soil, Wheel, WheelModel};
use crate::plot::{panels, Panel, Series};

/// Slip range used by `--sweep` without a value and by `--plot` without `--sweep`.
pub const DEFAULT_SWEEP: &str = "-0.5:0.9:0.05";

/// Contact model of `--model`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum ModelArg {
    Rigid,
    Elastic,
}

/// Arguments of `wheel`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Built-in soil name (see `soils`) or a soil YAML file.
    #[arg(long, default_value = "dry_sand")]
    pub soil: String,
    /// Override: sinkage exponent n.
    #[arg(long, allow_hyphen_values = true)]
    pub n: Option<f64>,
    /// Override: cohesive modulus kc, N/m^(n+1).
    #[arg(long, allow_hyphen_values = true)]
    pub kc: Option<f64>,
    /// Override: frictional modulus kphi, N/m^(n+2).
    #[arg(long, allow_hyphen_values = true)]
    pub kphi: Option<f64>,
    /// Override: cohesion c, Pa.
    #[arg(long, allow_hyphen_values = true)]
    pub cohesion: Option<f64>,
    /// Override: internal friction angle phi, degrees.
    #[arg(long, allow_hyphen_values = true)]
    pub friction_angle: Option<f64>,
    /// Override: shear deformation modulus K, m.
    #[arg(long, allow_hyphen_values = true)]
    pub shear_modulus: Option<f64>,
    /// Override: unit weight gamma, N/m^3.
    #[arg(long, allow_hyphen_values = true)]
    pub unit_weight: Option<f64>,
    /// Override: a0 of theta_m = (a0 + a1 s) theta_f (4.10).
    #[arg(long, allow_hyphen_values = true)]
    pub a0: Option<f64>,
    /// Override: a1 of (4.10).
    #[arg(long, allow_hyphen_values = true)]
    pub a1: Option<f64>,
    /// Override: rear/front sinkage ratio lambda (4.8); 0 puts the exit angle at 0.
    #[arg(long, allow_hyphen_values = true)]
    pub lambda: Option<f64>,
    /// Wheel radius, m.
    #[arg(long, default_value_t = 0.15, allow_hyphen_values = true)]
    pub radius: f64,
    /// Wheel width, m.
    #[arg(long, default_value_t = 0.20, allow_hyphen_values = true)]
    pub width: f64,
    /// Vertical load on the wheel, N.
    #[arg(long, default_value_t = 100.0, allow_hyphen_values = true)]
    pub load: f64,
    /// Slip ratio (4.1), -1 to 1.
    #[arg(long, default_value_t = 0.2, allow_hyphen_values = true)]
    pub slip: f64,
    /// Sweep slip FROM:TO:STEP instead of one --slip; `default` (or no value, when --sweep
    /// comes last) is -0.5:0.9:0.05.
    #[arg(long, num_args = 0..=1, default_missing_value = DEFAULT_SWEEP, allow_hyphen_values = true)]
    pub sweep: Option<String>,
    /// Contact model.
    #[arg(long, value_enum, default_value_t = ModelArg::Rigid)]
    pub model: ModelArg,
    /// Rim stiffness k_w of the elastic model, Pa/m (per unit area).
    #[arg(long, default_value_t = 1e7, allow_hyphen_values = true)]
    pub stiffness: f64,
    /// Draw drawbar pull and torque against slip (two panels) to this SVG file.
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
}

/// One operating point.
#[derive(Debug, Clone, Serialize)]
pub struct Point {
    pub slip: f64,
    pub sinkage_m: f64,
    pub entry_angle_deg: f64,
    pub exit_angle_deg: f64,
    pub max_stress_angle_deg: f64,
    pub drawbar_pull_n: f64,
    pub vertical_n: f64,
    pub torque_nm: f64,
    /// Elastic model only: largest rim deflection r0 − r(θ) (4.17), m.
    pub max_rim_deflection_m: Option<f64>,
}

/// The report of `wheel`.
#[derive(Debug, Serialize)]
pub struct Report {
    pub soil: SoilRow,
    pub model: WheelModel,
    pub radius_m: f64,
    pub width_m: f64,
    pub load_n: f64,
    /// Static contact angle (4.5), degrees.
    pub static_contact_angle_deg: f64,
    /// Static sinkage (4.6), m.
    pub static_sinkage_m: f64,
    pub points: Vec<Point>,
    /// Points where the model is outside its range (e.g. negative elastic sinkage).
    pub warnings: Vec<String>,
}

/// The soil of `--soil` with the overrides applied; each override is checked under its
/// option name before the whole soil is validated.
pub fn soil_from_args(args: &Args) -> anyhow::Result<Soil> {
    let mut soil = super::safe_out::soil_arg(&args.soil)?;
    let set = |slot: &mut f64, v: Option<f64>, check: crate::Result<f64>| -> anyhow::Result<()> {
        if let Some(v) = v {
            check?;
            *slot = v;
        }
        Ok(())
    };
    let opt = |v: Option<f64>| v.unwrap_or(1.0);
    set(&mut soil.n, args.n, in_range("--n", opt(args.n), 0.05, 2.5))?;
    set(&mut soil.kc, args.kc, non_negative("--kc", opt(args.kc)))?;
    set(
        &mut soil.kphi,
        args.kphi,
        non_negative("--kphi", opt(args.kphi)),
    )?;
    set(
        &mut soil.cohesion_pa,
        args.cohesion,
        non_negative("--cohesion", opt(args.cohesion)),
    )?;
    set(
        &mut soil.friction_angle_deg,
        args.friction_angle,
        in_range("--friction-angle", opt(args.friction_angle), 0.0, 60.0),
    )?;
    set(
        &mut soil.shear_modulus_m,
        args.shear_modulus,
        positive("--shear-modulus", opt(args.shear_modulus)),
    )?;
    set(
        &mut soil.unit_weight_n_m3,
        args.unit_weight,
        non_negative("--unit-weight", opt(args.unit_weight)),
    )?;
    set(
        &mut soil.a0,
        args.a0,
        in_range("--a0", opt(args.a0), 0.0, 1.0),
    )?;
    set(
        &mut soil.a1,
        args.a1,
        in_range("--a1", opt(args.a1), -1.0, 1.0),
    )?;
    set(
        &mut soil.lambda,
        args.lambda,
        in_range("--lambda", opt(args.lambda), 0.0, 2.0),
    )?;
    soil.validate()
        .with_context(|| format!("soil '{}' after the command-line overrides", args.soil))?;
    Ok(soil)
}

/// Slips of `FROM:TO:STEP`.
pub fn parse_sweep(text: &str) -> anyhow::Result<Vec<f64>> {
    if text == "default" {
        return parse_sweep(DEFAULT_SWEEP);
    }
    if text.starts_with("--") {
        anyhow::bail!(
            "--sweep '{text}': expected FROM:TO:STEP (e.g. {DEFAULT_SWEEP}); for the default \
             range write `--sweep default` or put --sweep last"
        );
    }
    let parts: Vec<&str> = text.split(':').collect();
    let [from, to, step] = parts.as_slice() else {
        anyhow::bail!("--sweep '{text}': expected FROM:TO:STEP, e.g. {DEFAULT_SWEEP}");
    };
    let num = |what: &str, s: &str| -> anyhow::Result<f64> {
        s.trim()
            .parse::<f64>()
            .with_context(|| format!("--sweep '{text}': {what} '{s}' is not a number"))
    };
    let (from, to, step) = (num("FROM", from)?, num("TO", to)?, num("STEP", step)?);
    in_range("--sweep FROM", from, -1.0, 1.0)?;
    in_range("--sweep TO", to, -1.0, 1.0)?;
    positive("--sweep STEP", step)?;
    if to < from {
        anyhow::bail!("--sweep '{text}': TO must not be below FROM");
    }
    let points = ((to - from) / step + 1e-9).floor() + 1.0;
    if points.is_nan() || points > 10_000.0 {
        anyhow::bail!(
            "--sweep '{text}': {:.3e} points; at most 10000 (use a larger STEP)",
            points
        );
    }
    let count = points as usize;
    Ok((0..count)
        .map(|i| (from + i as f64 * step).min(to))
        .collect())
}

/// Solves the rig for the arguments.
pub fn report(args: &Args) -> anyhow::Result<Report> {
    let soil = soil_from_args(args)?;
    positive("--radius", args.radius)?;
    in_range("--radius", args.radius, 0.0, 10.0)?;
    positive("--width", args.width)?;
    in_range("--width", args.width, 0.0, 10.0)?;
    positive("--load", args.load)?;
    in_range("--slip", args.slip, -1.0, 1.0)?;
    let model = match args.model {
        ModelArg::Rigid => WheelModel::Rigid,
        ModelArg::Elastic => {
            positive("--stiffness", args.stiffness)?;
            WheelModel::elastic(args.stiffness)?
        }
    };
    let wheel = Wheel::new(args.radius, args.width)?;
    let slips = match (&args.sweep, &args.plot) {
        (Some(s), _) => parse_sweep(s)?,
        (None, Some(_)) => parse_sweep(DEFAULT_SWEEP)?,
        (None, None) => vec![args.slip],
    };
    let theta_s = static_contact_angle(&soil, &wheel, args.load)?;
    let points = slips
        .iter()
        .map(|&slip| {
            let eq = model
                .equilibrium(&soil, &wheel, args.load, slip)
                .with_context(|| format!("at slip {slip}"))?;
            let max_rim_deflection_m = match model {
                WheelModel::Rigid => None,
                WheelModel::Elastic { stiffness_pa_per_m } => Some(
                    elastic_contact(&soil, &wheel, eq.angles, slip, stiffness_pa_per_m)
                        .with_context(|| format!("at slip {slip}"))?
                        .max_deflection_m,
                ),
            };
            Ok(Point {
                slip,
                sinkage_m: eq.sinkage_m,
                entry_angle_deg: eq.angles.entry_rad.to_degrees(),
                exit_angle_deg: eq.angles.exit_rad.to_degrees(),
                max_stress_angle_deg: eq.angles.max_stress_rad.to_degrees(),
                drawbar_pull_n: eq.forces.drawbar_pull_n,
                vertical_n: eq.forces.vertical_n,
                torque_nm: eq.forces.torque_nm,
                max_rim_deflection_m,
            })
        })
        .collect::<anyhow::Result<Vec<_>>>()?;
    let warnings = points
        .iter()
        .filter(|p| p.sinkage_m < 0.0)
        .map(|p| {
            format!(
                "slip {}: the rim deflects more under the axle than the soil sinks ((4.18) gives \
                 {:.2} mm); the elastic model is outside its range, raise --stiffness",
                p.slip,
                p.sinkage_m * 1e3
            )
        })
        .collect();
    Ok(Report {
        warnings,
        static_contact_angle_deg: theta_s.to_degrees(),
        static_sinkage_m: sinkage_from_entry(wheel.radius_m, theta_s),
        soil: SoilRow::from(&soil),
        model,
        radius_m: wheel.radius_m,
        width_m: wheel.width_m,
        load_n: args.load,
        points,
    })
}

/// Runs `wheel`.
pub fn run(args: &Args) -> anyhow::Result<()> {
    let rep = report(args)?;
    if let Some(path) = &args.plot {
        let label = match rep.model {
            WheelModel::Rigid => "rigid".to_string(),
            WheelModel::Elastic { stiffness_pa_per_m } => {
                format!("elastic, k_w = {stiffness_pa_per_m:e} Pa/m")
            }
        };
        let series = |f: fn(&Point) -> f64| {
            vec![Series::new(
                label.clone(),
                rep.points.iter().map(|p| (p.slip, f(p))).collect(),
            )]
        };
        let title = format!(
            "{} — r = {} m, b = {} m, W = {} N",
            rep.soil.name, rep.radius_m, rep.width_m, rep.load_n
        );
        panels(
            path,
            &[
                Panel::new(
                    &format!("Drawbar pull, {title}"),
                    "slip",
                    "Fx [N]",
                    series(|p| p.drawbar_pull_n),
                ),
                Panel::new(
                    "Resistive torque",
                    "slip",
                    "T [N·m]",
                    series(|p| p.torque_nm),
                ),
            ],
        )?;
    }
    if args.json {
        return print_json(&rep);
    }
    println!(
        "soil {} · {} · r = {} m · b = {} m · load {} N",
        rep.soil.name,
        match rep.model {
            WheelModel::Rigid => "rigid wheel".to_string(),
            WheelModel::Elastic { stiffness_pa_per_m } =>
                format!("elastic wheel k_w = {stiffness_pa_per_m:e} Pa/m"),
        },
        rep.radius_m,
        rep.width_m,
        rep.load_n
    );
    println!(
        "static contact angle {:.3}° · static sinkage {:.2} mm",
        rep.static_contact_angle_deg,
        rep.static_sinkage_m * 1e3
    );
    let header = [
        "slip",
        "sinkage [mm]",
        "entry [deg]",
        "exit [deg]",
        "max stress [deg]",
        "drawbar pull [N]",
        "vertical [N]",
        "torque [N·m]",
    ];
    let rows: Vec<Vec<String>> = rep
        .points
        .iter()
        .map(|p| {
            vec![
                format!("{:.3}", p.slip),
                format!("{:.3}", p.sinkage_m * 1e3),
                format!("{:.3}", p.entry_angle_deg),
                format!("{:.3}", p.exit_angle_deg),
                format!("{:.3}", p.max_stress_angle_deg),
                format!("{:.3}", p.drawbar_pull_n),
                format!("{:.3}", p.vertical_n),
                format!("{:.4}", p.torque_nm),
            ]
        })
        .collect();
    print_table(&header, &rows);
    for w in &rep.warnings {
        println!("note: {w}");
    }
    Ok(())
}
