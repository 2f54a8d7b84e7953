//! The tabulated contact model against the quadrature it tabulates (docs/contact_model.md):
//! run metrics on every shipped course and on grid cells of the shipped table grid within
//! 0.5 %, the shipped table's choices unchanged when built with the table, and the
//! on-demand path (table + early stop) choosing as the full quadrature runs do.

use std::path::{Path, PathBuf};

use wheel_reconfig::physics::{ContactModel, Soil};
use wheel_reconfig::plant::{run, Drive, Plant, RoverConfig, RunMetrics, Setup, Start, Terrain};
use wheel_reconfig::table::{
    build, candidates, CandidateSimulator, Grid, Metrics, OnDemand, PlantSimulator, Table,
    TerrainKind,
};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");
/// The accuracy bar: 0.5 % of the quadrature's value.
const BAR: f64 = 5e-3;

fn shipped_grid() -> Grid {
    Grid::from_file(&Path::new(ROOT).join("config/table_grid.yaml")).expect("shipped grid")
}

/// Every course in config/courses, by name.
fn shipped_courses() -> Vec<PathBuf> {
    let mut paths: Vec<_> = std::fs::read_dir(Path::new(ROOT).join("config/courses"))
        .expect("config/courses")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .collect();
    paths.sort();
    paths
}

/// The course runs' start: at rest, 50 % duty, 5 ms steps.
fn from_rest() -> Setup {
    Setup {
        dt_s: 0.005,
        start: Start::Rest,
        drive: Drive::Duty(50.0),
        ..Setup::default()
    }
}

fn course_run(path: &Path, model: ContactModel) -> RunMetrics {
    let terrain = Terrain::from_course_file(path).expect("course");
    let mut p = Plant::with_contact(
        RoverConfig::builtin().expect("rover"),
        terrain,
        from_rest(),
        model,
    )
    .expect("plant");
    assert_eq!(p.contact_model(), model);
    run(&mut p, 30.0, None).expect("run").metrics
}

/// |a − b| relative to b, with a floor for values near zero (a slip of 0.001 is not
/// measured to 0.5 % of itself by anything).
fn rel(a: f64, b: f64, floor: f64) -> f64 {
    (a - b).abs() / b.abs().max(floor)
}

#[test]
fn tabulated_runs_match_the_quadrature_on_every_shipped_course() {
    let paths = shipped_courses();
    assert!(paths.len() >= 8, "{paths:?}");
    for p in paths {
        let e = course_run(&p, ContactModel::Exact);
        let t = course_run(&p, ContactModel::Tabulated);
        // Distinct models: not the same numbers by accident.
        assert_ne!(e.energy_j, t.energy_j, "{p:?}");
        let name = p.display();
        assert!(e.distance_m > 1.0, "{name}: {e:?}");
        for (what, a, b, floor) in [
            ("distance", t.distance_m, e.distance_m, 1e-3),
            ("energy", t.energy_j, e.energy_j, 1e-3),
            ("mean power", t.mean_power_w, e.mean_power_w, 1e-3),
            ("mean speed", t.mean_speed_mps, e.mean_speed_mps, 1e-4),
            ("mean EGP", t.mean_egp_pa, e.mean_egp_pa, 1.0),
            ("mean slip 1", t.mean_slip[0], e.mean_slip[0], 1e-2),
            ("mean slip 2", t.mean_slip[1], e.mean_slip[1], 1e-2),
            ("mean slip 3", t.mean_slip[2], e.mean_slip[2], 1e-2),
            ("max slip 1", t.max_slip[0], e.max_slip[0], 1e-2),
            ("final pitch", t.final_pitch_deg, e.final_pitch_deg, 0.1),
        ] {
            let d = rel(a, b, floor);
            assert!(d < BAR, "{name}: {what} {a} vs {b} ({:.2} %)", 100.0 * d);
        }
        assert_eq!(t.stuck, e.stuck, "{name}");
    }
}

/// A wheel that reshapes all run long (0.13 ↔ 0.17 m, a command every 2.5 s, so the
/// actuator is moving most of the time) on every shipped course: the tabulated plant blends
/// the tables of the radius grid around the reshaping wheel, and its run stays within the
/// bar of the quadrature's.
#[test]
fn reshaping_runs_match_the_quadrature_on_every_shipped_course() {
    let paths = shipped_courses();
    let reshaping = |path: &Path, model: ContactModel| -> (RunMetrics, usize) {
        let terrain = Terrain::from_course_file(path).expect("course");
        let rover = RoverConfig::builtin().expect("rover");
        let mut p = Plant::with_contact(rover, terrain, from_rest(), model).expect("plant");
        let mut moving = 0;
        for n in 0..4000 {
            if n % 500 == 0 {
                let r = if (n / 500) % 2 == 0 { 0.17 } else { 0.13 };
                p.command_wheel(r).expect("command");
            }
            let out = p.step().expect("step");
            if out.actuator == wheel_reconfig::plant::ActuatorStatus::Moving {
                moving += 1;
            }
        }
        (p.metrics(), moving)
    };
    let mut worst: f64 = 0.0;
    for path in paths {
        let (e, moving) = reshaping(&path, ContactModel::Exact);
        let (t, _) = reshaping(&path, ContactModel::Tabulated);
        let name = path.display();
        assert!(
            moving > 3000,
            "{name}: the wheel reshaped in {moving} of 4000 steps"
        );
        assert_ne!(e.energy_j, t.energy_j, "{name}");
        for (what, a, b, floor) in [
            ("distance", t.distance_m, e.distance_m, 1e-3),
            ("energy", t.energy_j, e.energy_j, 1e-3),
            ("mean EGP", t.mean_egp_pa, e.mean_egp_pa, 1.0),
            ("mean slip 1", t.mean_slip[0], e.mean_slip[0], 1e-2),
            ("mean slip 3", t.mean_slip[2], e.mean_slip[2], 1e-2),
            ("final pitch", t.final_pitch_deg, e.final_pitch_deg, 0.1),
        ] {
            let d = rel(a, b, floor);
            worst = worst.max(d);
            assert!(d < BAR, "{name}: {what} {a} vs {b} ({:.2} %)", 100.0 * d);
        }
        assert_eq!(t.stuck, e.stuck, "{name}");
    }
    println!(
        "reshaping runs: worst relative difference {:.4} %",
        100.0 * worst
    );
}

fn cell_metrics(
    sim: &PlantSimulator,
    soil: &Soil,
    terrain: TerrainKind,
    grid: &Grid,
    which: &[usize],
) -> Vec<Metrics> {
    let all = candidates(grid, sim).expect("candidates");
    which
        .iter()
        .map(|&i| {
            sim.simulate(soil, terrain, all[i], &grid.run, &|| false)
                .expect("run")
        })
        .collect()
}

fn compare_cells(soils: &[&str], terrains: &[TerrainKind], which: &[usize]) -> f64 {
    let grid = shipped_grid();
    let exact = PlantSimulator::builtin().expect("simulator");
    let tab = PlantSimulator {
        contact: ContactModel::Tabulated,
        ..exact.clone()
    };
    let mut worst: f64 = 0.0;
    for soil in soils {
        let soil = Soil::builtin(soil).expect("soil");
        for &terrain in terrains {
            let e = cell_metrics(&exact, &soil, terrain, &grid, which);
            let t = cell_metrics(&tab, &soil, terrain, &grid, which);
            for ((a, b), i) in t.iter().zip(&e).zip(which) {
                let at = format!("{} {terrain} candidate {i}", soil.name);
                for (what, x, y, floor) in [
                    ("slip", a.slip, b.slip, 1e-2),
                    ("power", a.power_w, b.power_w, 1e-2),
                    ("EGP", a.egp_pa, b.egp_pa, 1.0),
                ] {
                    let d = rel(x, y, floor);
                    worst = worst.max(d);
                    assert!(d < BAR, "{at}: {what} {x} vs {y} ({:.2} %)", 100.0 * d);
                }
                assert_eq!(a.stuck, b.stuck, "{at}");
            }
        }
    }
    worst
}

/// A representative subset of the shipped grid, cheap enough for every run of the suite:
/// every soil; flat, the steepest slope and the highest obstacle (the widest ranges of
/// entry angle and slip the grid reaches, stuck runs included); the smallest, middle and
/// largest candidate. The whole grid is `every_grid_cell_matches_the_quadrature` (ignored).
#[test]
fn tabulated_cells_match_the_quadrature_on_a_grid_subset() {
    let grid = shipped_grid();
    let soils: Vec<&str> = grid.soils.iter().map(String::as_str).collect();
    let terrains = [
        TerrainKind::Flat,
        TerrainKind::Slope {
            slope_deg: *grid.slopes_deg.last().expect("slopes"),
        },
        TerrainKind::Obstacle {
            height_m: *grid.obstacles_m.last().expect("obstacles"),
        },
    ];
    let n = candidates(&grid, &PlantSimulator::builtin().expect("sim"))
        .expect("candidates")
        .len();
    compare_cells(&soils, &terrains, &[0, n / 2, n - 1]);
}

/// Every cell and candidate of the shipped grid (4 s on two cores in release, 2026-12-17):
/// `cargo test --release --test contact_model -- --ignored --nocapture`. Its last result is
/// in docs/contact_model.md.
#[test]
#[ignore]
fn every_grid_cell_matches_the_quadrature() {
    let grid = shipped_grid();
    let soils: Vec<&str> = grid.soils.iter().map(String::as_str).collect();
    let mut terrains = vec![TerrainKind::Flat];
    terrains.extend(
        grid.slopes_deg
            .iter()
            .map(|&s| TerrainKind::Slope { slope_deg: s }),
    );
    terrains.extend(
        grid.obstacles_m
            .iter()
            .map(|&h| TerrainKind::Obstacle { height_m: h }),
    );
    let n = candidates(&grid, &PlantSimulator::builtin().expect("sim"))
        .expect("candidates")
        .len();
    let all: Vec<usize> = (0..n).collect();
    let worst = compare_cells(&soils, &terrains, &all);
    println!(
        "worst relative difference over the grid: {:.3} %",
        100.0 * worst
    );
}

#[test]
fn the_shipped_table_built_with_the_contact_table_makes_the_same_choices() {
    let shipped = Table::load(&Path::new(ROOT).join("config/lookup_table.yaml"), None)
        .expect("shipped table");
    let grid = shipped_grid();
    let sim = PlantSimulator {
        contact: ContactModel::Tabulated,
        ..PlantSimulator::on(RoverConfig::builtin().expect("rover"))
    };
    // The tabulated model is its own model: its fingerprint differs from the shipped one.
    let rebuilt = build(
        &grid,
        &RoverConfig::builtin().expect("rover"),
        &sim,
        2,
        &|| {},
    )
    .expect("build");
    assert_ne!(rebuilt.fingerprint, shipped.fingerprint);
    assert_eq!(rebuilt.cells.len(), shipped.cells.len());
    for cell in &rebuilt.cells {
        let same = shipped
            .cells
            .iter()
            .find(|c| c.soil == cell.soil && c.terrain == cell.terrain)
            .expect("cell in the shipped table");
        assert_eq!(same.winner, cell.winner, "{}", cell.key());
        assert_eq!(same.beyond_reach, cell.beyond_reach, "{}", cell.key());
        assert_eq!(same.least_bad, cell.least_bad, "{}", cell.key());
    }
}

/// The on-demand path (all cores, tabulated contact, runs that stop once settled) picks
/// what the full quadrature runs pick, one candidate after the other, on every shipped cell
/// kind and the off-grid cases the node meets (a slope between grid points, a descent).
#[test]
fn on_demand_early_stop_and_table_keep_the_choice() {
    let grid = shipped_grid();
    let exact = PlantSimulator::builtin().expect("simulator");
    let cands = candidates(&grid, &exact).expect("candidates");
    let cases = [
        ("dry_sand", TerrainKind::Flat),
        ("sandy_loam", TerrainKind::Slope { slope_deg: 12.5 }),
        ("clayey_soil", TerrainKind::Slope { slope_deg: -10.0 }),
        ("mars_simulant", TerrainKind::Obstacle { height_m: 0.1 }),
        ("dry_sand", TerrainKind::Slope { slope_deg: 30.0 }),
    ];
    for (soil, terrain) in cases {
        let soil = Soil::builtin(soil).expect("soil");
        let full = OnDemand::decide_with(&exact, &grid, &cands, &soil, terrain, &|| false)
            .expect("full runs");
        let fast =
            OnDemand::decide(&exact, &grid, &cands, &soil, terrain, &|| false).expect("on-demand");
        let at = format!("{} {terrain}", soil.name);
        assert_eq!(fast.winner, full.winner, "{at}");
        assert_eq!(fast.beyond_reach, full.beyond_reach, "{at}");
        for (a, b) in fast.metrics.iter().zip(&full.metrics) {
            assert!(rel(a.slip, b.slip, 1e-2) < 2e-2, "{at}: {a:?} vs {b:?}");
            assert!(
                rel(a.power_w, b.power_w, 1e-2) < 2e-2,
                "{at}: {a:?} vs {b:?}"
            );
            assert_eq!(a.stuck, b.stuck, "{at}");
        }
    }
}

#[test]
fn simulate_takes_the_contact_model_and_refuses_an_unknown_one() {
    let metrics = |model: &str| -> serde_json::Value {
        let out = assert_cmd::Command::cargo_bin("wheel-reconfig")
            .expect("binary")
            .args([
                "simulate",
                "--terrain",
                "slope:10",
                "--duration",
                "5",
                "--dt",
                "0.005",
            ])
            .args(["--start", "moving", "--json", "--contact", model])
            .output()
            .expect("run");
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        serde_json::from_slice(&out.stdout).expect("JSON metrics")
    };
    let (e, t) = (metrics("exact"), metrics("tabulated"));
    let energy = |v: &serde_json::Value| v["energy_j"].as_f64().expect("energy_j");
    assert_ne!(energy(&e), energy(&t));
    assert!(rel(energy(&t), energy(&e), 1e-3) < BAR, "{e} vs {t}");
    let out = assert_cmd::Command::cargo_bin("wheel-reconfig")
        .expect("binary")
        .args(["simulate", "--contact", "quadrature"])
        .output()
        .expect("run");
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("--contact") && err.contains("exact or tabulated"),
        "{err}"
    );
}

/// Every cell of the shipped table decided on demand (all cores, tabulated contact, runs
/// that stop once settled) picks the shipped table's winner, or holds where it holds.
#[test]
fn on_demand_decisions_reproduce_every_shipped_choice() {
    let shipped = Table::load(&Path::new(ROOT).join("config/lookup_table.yaml"), None)
        .expect("shipped table");
    let sim = PlantSimulator::on(shipped.rover.clone());
    for cell in &shipped.cells {
        let soil = shipped
            .soils
            .iter()
            .find(|s| s.name == cell.soil)
            .expect("cell soil");
        let got = OnDemand::decide(
            &sim,
            &shipped.grid,
            &shipped.candidates,
            soil,
            cell.terrain,
            &|| false,
        )
        .expect("on-demand");
        assert_eq!(got.winner, cell.winner, "{}", cell.key());
        assert_eq!(got.beyond_reach, cell.beyond_reach, "{}", cell.key());
        assert_eq!(got.least_bad, cell.least_bad, "{}", cell.key());
    }
}
