//! Real-time factor of the plant: 10 s simulated on one core, at the 1 ms default step and
//! at the recommended 5 ms step (both pass the halving check). RTF = 10 s / measured time.
//! The single force evaluation is the in-run baseline: on a loaded machine report the step
//! cost as a multiple of it.

use criterion::{criterion_group, criterion_main, Criterion};
use std::time::Duration;
use wheel_reconfig::physics::contact::{self, ContactAngles, Wheel};
use wheel_reconfig::physics::Soil;
use wheel_reconfig::plant::{run, Drive, Plant, RoverConfig, Setup, Start, Terrain};

fn plant(terrain: &str, start: Start, dt: f64) -> Plant {
    let t = Terrain::from_spec(terrain, Soil::builtin("dry_sand").expect("soil")).expect("terrain");
    let setup = Setup {
        dt_s: dt,
        start,
        drive: Drive::Duty(50.0),
        ..Setup::default()
    };
    Plant::new(RoverConfig::builtin().expect("config"), t, setup).expect("plant")
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("plant_10s");
    g.sample_size(10)
        .measurement_time(Duration::from_secs(3))
        .warm_up_time(Duration::from_millis(500));
    for (terrain, start) in [("flat", Start::Rest), ("bump:0.15", Start::Moving)] {
        for dt in [0.001, 0.005] {
            let base = plant(terrain, start, dt);
            g.bench_function(format!("{terrain}/dt={dt}"), |b| {
                b.iter(|| {
                    let mut p = base.clone();
                    run(&mut p, 10.0, None).expect("run").metrics.distance_m
                })
            });
        }
    }
    // Baseline in the same run: one rigid-wheel force evaluation (4.12–4.14).
    let soil = Soil::builtin("dry_sand").expect("soil");
    let wheel = Wheel::new(0.15, 0.2).expect("wheel");
    let angles = ContactAngles::from_entry(&soil, 0.3, 0.05);
    g.bench_function("baseline_one_rigid_force_evaluation", |b| {
        b.iter(|| contact::rigid_forces(&soil, &wheel, std::hint::black_box(angles), 0.05))
    });
    g.bench_function("plant_new_static_equilibrium", |b| {
        b.iter(|| plant("flat", Start::Rest, 0.005))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
