//! Look-up table: one look-up (target ≤ 1 µs), one on-demand decision over all default
//! candidates on one terrain (target ≤ 100 ms on one core), building the shipped grid
//! (target ≤ 60 s on 2 cores).

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use std::path::Path;
use std::time::Duration;
use wheel_reconfig::cli::table::simulator_by_name;
use wheel_reconfig::physics::Soil;
use wheel_reconfig::table::{build, candidates, Grid, OnDemand, Query, Table, TerrainKind};

const GRID: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/config/table_grid.yaml");
const TABLE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/config/lookup_table.yaml");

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
    let mut g = c.benchmark_group("slow");
    g.sample_size(10).measurement_time(Duration::from_secs(10));
    // The headline case (a slope between grid points), a bump at the grid's largest
    // obstacle and a descent (outside the grid).
    for (label, terrain) in [
        ("slope_12.5", TerrainKind::Slope { slope_deg: 12.5 }),
        ("bump_0.2", TerrainKind::Obstacle { height_m: 0.2 }),
        ("slope_-10", TerrainKind::Slope { slope_deg: -10.0 }),
    ] {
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
}

criterion_group!(table, benches);
criterion_main!(table);
