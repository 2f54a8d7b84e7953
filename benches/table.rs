//! Look-up table: one look-up (target ≤ 1 µs), one on-demand decision over all default
//! candidates on one terrain (target ≤ 30 ms: all cores, tabulated contact, runs that stop
//! once settled) next to the full single-thread quadrature runs it replaces, and building
//! the shipped grid (2 threads).
//!
//! The summary printed after criterion's report gives every on-demand figure with the
//! same-run baseline of one rigid-wheel force evaluation (4.12–4.14) beside it, the fixed
//! unit of work the targets were stated in (`rigid_forces_scalar`, the quadrature one node at
//! a time; the contact tables fill with the vectorised `rigid_forces`): "warm" is a
//! decision on a soil whose contact tables earlier decisions filled, "cold" one on a soil
//! never seen (its tables fill during the decision). Before anything else the bench makes
//! the tables' memory ready as the node does at start and times the process's first cold
//! decision, so every figure after it is the node's.

mod common;

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use std::path::Path;
use std::time::{Duration, Instant};
use wheel_reconfig::cli::table::simulator_by_name;
use wheel_reconfig::physics::Soil;
use wheel_reconfig::table::{build, candidates, Grid, OnDemand, Query, Table, TerrainKind};

const GRID: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/config/table_grid.yaml");
const TABLE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/config/lookup_table.yaml");

const CASES: [(&str, TerrainKind); 4] = [
    ("slope_12.5", TerrainKind::Slope { slope_deg: 12.5 }),
    ("bump_0.2", TerrainKind::Obstacle { height_m: 0.2 }),
    ("slope_-10", TerrainKind::Slope { slope_deg: -10.0 }),
    ("slope_35", TerrainKind::Slope { slope_deg: 35.0 }),
];

fn median(mut t: Vec<f64>) -> f64 {
    t.sort_by(f64::total_cmp);
    t[t.len() / 2]
}

fn benches(c: &mut Criterion) {
    let table = Table::load(Path::new(TABLE), None).expect("shipped table");
    let grid = Grid::from_file(Path::new(GRID)).expect("shipped grid");
    let sim = simulator_by_name(&table.model).expect("table model");
    let q = Query {
        soil: "sandy_loam",
        slope_deg: 12.3,
        obstacle_m: 0.0,
    };
    c.bench_function("table_lookup", |b| {
        b.iter(|| black_box(table.lookup(black_box(&q), Some(3), 0.1)))
    });

    let cands = candidates(&grid, sim.as_ref()).expect("candidates");
    let soil = Soil::builtin("dry_sand").expect("soil");
    let baseline = || common::unit_s(1, 20_000);

    // As the node starts: the contact tables' memory made ready, then the first decision of
    // the process on a soil never seen (the 35° slope: the most table memory).
    let s = Instant::now();
    let reserved = OnDemand::reserve_memory(sim.as_ref());
    let reserve_s = s.elapsed().as_secs_f64();
    let first_base = baseline();
    let mut first_soil = soil.clone();
    first_soil.kphi *= 1.0 + 1e-6;
    let s = Instant::now();
    OnDemand::decide(
        sim.as_ref(),
        &grid,
        &cands,
        &first_soil,
        CASES[3].1,
        &|| false,
    )
    .expect("decide");
    let first_s = s.elapsed().as_secs_f64();
    let mut g = c.benchmark_group("slow");
    g.sample_size(10).measurement_time(Duration::from_secs(5));
    let mut unit = common::unit(true);
    g.bench_function("baseline_one_rigid_force_evaluation", |b| b.iter(&mut unit));
    // The headline case (a slope between grid points), a bump at the grid's largest
    // obstacle, a descent (outside the grid) and a slope beyond the rover's reach (every
    // candidate slides back or tips over: the widest sweep of slip the tables see).
    for (label, terrain) in CASES {
        g.bench_function(
            format!("on_demand_decision_{}_9_candidates_{label}", table.model),
            |b| b.iter(|| OnDemand::decide(sim.as_ref(), &grid, &cands, &soil, terrain, &|| false)),
        );
    }
    g.bench_function(
        format!("build_shipped_table_{}_2_threads", table.model),
        |b| b.iter(|| build(&grid, &table.rover, sim.as_ref(), 2, &|| {})),
    );
    g.finish();

    // Same-run summary: each repetition times the baseline right before the decision.
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    println!(
        "\nfirst decision of the process, cold, slope_35, after making {:.0} MB of table memory \
         ready in {:.1} ms (as the node does at start): {:.1} ms ({:.0} evaluations); baseline \
         {:.3} µs",
        reserved as f64 / f64::from(1 << 20),
        reserve_s * 1e3,
        first_s * 1e3,
        first_s / first_base,
        first_base * 1e6
    );
    println!("\non-demand decisions, 9 candidates, {cores} cores, dry_sand:");
    let mut fresh = 0u32;
    for (label, terrain) in CASES {
        let (mut base, mut warm, mut cold, mut full) = (vec![], vec![], vec![], vec![]);
        for _ in 0..7 {
            base.push(baseline());
            // Warm: the same soil decided just before (its tables filled and kept).
            OnDemand::decide(sim.as_ref(), &grid, &cands, &soil, terrain, &|| false)
                .expect("decide");
            let s = Instant::now();
            OnDemand::decide(sim.as_ref(), &grid, &cands, &soil, terrain, &|| false)
                .expect("decide");
            warm.push(s.elapsed().as_secs_f64());
            // A soil no decision has seen: its contact tables start empty.
            fresh += 1;
            let mut other = soil.clone();
            other.kphi *= 1.0 + 1e-9 * f64::from(fresh);
            let s = Instant::now();
            OnDemand::decide(sim.as_ref(), &grid, &cands, &other, terrain, &|| false)
                .expect("decide");
            cold.push(s.elapsed().as_secs_f64());
        }
        for _ in 0..3 {
            let s = Instant::now();
            OnDemand::decide_with(sim.as_ref(), &grid, &cands, &soil, terrain, &|| false)
                .expect("decide");
            full.push(s.elapsed().as_secs_f64());
        }
        let b = median(base);
        let (w, c, f) = (median(warm), median(cold), median(full));
        println!(
            "  {label:>10}: warm {:.1} ms ({:.0} evaluations), cold {:.1} ms ({:.0}), \
             full quadrature runs on one core {:.1} ms ({:.0}); baseline {:.3} µs",
            w * 1e3,
            w / b,
            c * 1e3,
            c / b,
            f * 1e3,
            f / b,
            b * 1e6
        );
    }
}

criterion_group!(table, benches);
criterion_main!(table);
