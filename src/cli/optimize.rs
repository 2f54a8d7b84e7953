//! `wheel-reconfig optimize`: the chapter-3 design optimisation (thesis Tables 3.4/3.5) and
//! the sweeps of Figs 3.10–3.17.

use anyhow::Context;
use serde::Serialize;
use std::path::{Path, PathBuf};

use crate::cli::output::{print_json, print_table};
use crate::design::{self, Design, Margins, Optimum, Scenario, Weights};
use crate::plot::{self, Panel, Series};

/// Arguments of `optimize`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Built-in scenario (`urc`, `curiosity`) or a scenario YAML file.
    #[arg(long)]
    pub scenario: String,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Write the SVG sweeps of Figs 3.10–3.17 into this directory.
    #[arg(long, value_name = "DIR")]
    pub plot: Option<PathBuf>,
}

#[derive(Serialize)]
struct Report<'a> {
    scenario: &'a str,
    soil: &'a str,
    #[serde(flatten)]
    design: &'a Design,
    sinkage_m: f64,
    compaction_n: f64,
    bulldozing_n: f64,
    gravitational_n: f64,
    wheel_power_w: f64,
    power_w: f64,
    egp_pa: f64,
    objective: f64,
    margins: &'a Margins,
    iterations: u64,
    plots: Vec<String>,
}

/// Runs `optimize`.
pub fn run(args: &Args) -> anyhow::Result<()> {
    // The library errors already name the file, line and field; flatten them to one line.
    let scenario = Scenario::resolve(&args.scenario).map_err(|e| anyhow::anyhow!("{e}"))?;
    let opt = design::optimize(&scenario).map_err(|e| anyhow::anyhow!("{e}"))?;
    let plots = match &args.plot {
        Some(dir) => write_plots(dir, &scenario, &opt)?,
        None => Vec::new(),
    };
    let m = &opt.metrics;
    if args.json {
        print_json(&Report {
            scenario: &opt.scenario,
            soil: &scenario.soil.name,
            design: &opt.design,
            sinkage_m: m.sinkage_m,
            compaction_n: m.compaction_n,
            bulldozing_n: m.bulldozing_n,
            gravitational_n: m.gravitational_n,
            wheel_power_w: m.wheel_power_w,
            power_w: m.power_w,
            egp_pa: m.egp_pa,
            objective: m.objective,
            margins: &opt.margins,
            iterations: opt.iterations,
            plots,
        })
    } else {
        print_human(&scenario, &opt, &plots);
        Ok(())
    }
}

fn print_human(scenario: &Scenario, opt: &Optimum, plots: &[String]) {
    let d = &opt.design;
    let m = &opt.metrics;
    let g = &opt.margins;
    println!(
        "scenario {} on {} (Table 3.4 / 3.5 layout)",
        opt.scenario, scenario.soil.name
    );
    let f = |v: f64| format!("{v:.4}");
    print_table(
        &[
            "x1_m", "x2_m", "r_m", "xb_m", "xg_m", "b_m", "xa_m", "ya_m", "yb_m", "yg_m",
        ],
        &[vec![
            f(d.x1_m),
            f(d.x2_m),
            f(d.radius_m),
            f(d.xb_m),
            f(d.xg_m),
            f(d.width_m),
            format!("< {:.4}", d.xa_max_m),
            "> yb".into(),
            format!("> {:.4}", d.yb_min_m),
            "-".into(),
        ]],
    );
    println!();
    print_table(
        &[
            "power_w",
            "egp_pa",
            "objective",
            "sinkage_m",
            "compaction_n",
            "bulldozing_n",
        ],
        &[vec![
            format!("{:.2}", m.power_w),
            format!("{:.2}", m.egp_pa),
            format!("{:.4}", m.objective),
            format!("{:.5}", m.sinkage_m),
            format!("{:.3}", m.compaction_n),
            format!("{:.3}", m.bulldozing_n),
        ]],
    );
    println!();
    print_table(
        &["constraint margin", "m"],
        &[
            ("length (L - x1 - x2 - 2r)", g.length_m),
            ("front spacing (x1 - 2r - c)", g.front_spacing_m),
            ("rear spacing (x2 - 2r - c)", g.rear_spacing_m),
            ("obstacle width (3.3)", g.obstacle_width_m),
            ("step span (3.1)", g.step_span_m),
            ("radius above min", g.radius_low_m),
            ("radius below max", g.radius_high_m),
            ("width above min", g.width_low_m),
            ("width below max", g.width_high_m),
        ]
        .iter()
        .map(|(k, v)| vec![k.to_string(), format!("{v:.6}")])
        .collect::<Vec<_>>(),
    );
    for p in plots {
        println!("wrote {p}");
    }
}

fn linspace(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    let n = n.max(2);
    (0..n)
        .map(|i| lo + (hi - lo) * i as f64 / (n - 1) as f64)
        .collect()
}

/// One metric over a grid; points whose evaluation fails are left out.
fn sweep(xs: &[f64], f: impl Fn(f64) -> Option<f64>) -> Vec<(f64, f64)> {
    xs.iter().filter_map(|&x| f(x).map(|y| (x, y))).collect()
}

fn write_plots(dir: &Path, scenario: &Scenario, opt: &Optimum) -> anyhow::Result<Vec<String>> {
    std::fs::create_dir_all(dir)
        .with_context(|| format!("{}: cannot create the plot directory", dir.display()))?;
    let s = &scenario.spec;
    let (r_opt, b_opt) = (opt.design.radius_m, opt.design.width_m);
    let [rlo, rhi] = s.bounds.radius_m;
    let [blo, bhi] = s.bounds.width_m;
    let radii = linspace(rlo, rhi, 120);
    let widths = linspace(blo, bhi, 120);
    let eval = |r: f64, b: f64| design::evaluate(scenario, r, b).ok();
    let name = &s.name;
    let mut out = Vec::new();
    let mut save = |file: &str, panel: Panel| -> anyhow::Result<()> {
        let path = dir.join(file);
        plot::line_chart(&path, &panel)?;
        out.push(path.display().to_string());
        Ok(())
    };
    let family_b = linspace(blo, bhi, 5);
    let family_r = linspace(rlo, rhi, 5);
    let lbl_b = |b: f64| format!("b = {b:.3} m");
    let lbl_r = |r: f64| format!("r = {r:.3} m");
    save(
        "fig3_10_power_vs_radius.svg",
        Panel::new(
            &format!("Fig 3.10 ({name}): drive power vs wheel radius"),
            "wheel radius r (m)",
            "driving power (W)",
            vec![Series::new(
                lbl_b(b_opt),
                sweep(&radii, |r| eval(r, b_opt).map(|m| m.power_w)),
            )],
        ),
    )?;
    save(
        "fig3_11_power_vs_width.svg",
        Panel::new(
            &format!("Fig 3.11 ({name}): drive power vs wheel width"),
            "wheel width b (m)",
            "driving power (W)",
            vec![Series::new(
                lbl_r(r_opt),
                sweep(&widths, |b| eval(r_opt, b).map(|m| m.power_w)),
            )],
        ),
    )?;
    save(
        "fig3_12_power_vs_dimensions.svg",
        Panel::new(
            &format!("Fig 3.12 ({name}): drive power vs wheel dimensions"),
            "wheel radius r (m)",
            "driving power (W)",
            family_b
                .iter()
                .map(|&b| Series::new(lbl_b(b), sweep(&radii, |r| eval(r, b).map(|m| m.power_w))))
                .collect(),
        ),
    )?;
    save(
        "fig3_13_egp_vs_radius.svg",
        Panel::new(
            &format!("Fig 3.13 ({name}): effective ground pressure vs wheel radius"),
            "wheel radius r (m)",
            "EGP (Pa)",
            vec![Series::new(
                lbl_b(b_opt),
                sweep(&radii, |r| eval(r, b_opt).map(|m| m.egp_pa)),
            )],
        ),
    )?;
    save(
        "fig3_14_egp_vs_width.svg",
        Panel::new(
            &format!("Fig 3.14 ({name}): effective ground pressure vs wheel width"),
            "wheel width b (m)",
            "EGP (Pa)",
            vec![Series::new(
                lbl_r(r_opt),
                sweep(&widths, |b| eval(r_opt, b).map(|m| m.egp_pa)),
            )],
        ),
    )?;
    save(
        "fig3_15_egp_vs_dimensions.svg",
        Panel::new(
            &format!("Fig 3.15 ({name}): effective ground pressure vs wheel dimensions"),
            "wheel width b (m)",
            "EGP (Pa)",
            family_r
                .iter()
                .map(|&r| Series::new(lbl_r(r), sweep(&widths, |b| eval(r, b).map(|m| m.egp_pa))))
                .collect(),
        ),
    )?;
    let diameters = linspace(2.0 * rlo, 2.0 * rhi, 120);
    save(
        "fig3_17_objective_vs_diameter.svg",
        Panel::new(
            &format!("Fig 3.17 ({name}): objective (3.19) vs wheel diameter, b = {b_opt:.3} m"),
            "wheel diameter D (m)",
            "objective",
            [0.1, 0.3, 0.5, 0.7, 0.9]
                .iter()
                .map(|&w1| {
                    let w = Weights {
                        w1,
                        ..s.weights.clone()
                    };
                    Series::new(
                        format!("w1 = {w1}"),
                        sweep(&diameters, |d| {
                            design::evaluate_with(scenario, &w, d / 2.0, b_opt)
                                .ok()
                                .map(|m| m.objective)
                        }),
                    )
                })
                .collect(),
        ),
    )?;
    Ok(out)
}
