//! Cost of one plant step, exact and tabulated contact, against the in-run baseline of one
//! rigid-wheel force evaluation (4.12–4.14); and the real-time factor of 10 s simulated at
//! the recommended 5 ms step. On a loaded machine compare the ratios, not the times.
//!
//! Besides criterion's report, the bench prints a summary line per case: the median of
//! repeated timings of 2,000 steps (10 s at 5 ms, rolling start) divided by the median of
//! the same-run baseline. The baseline is the fixed unit of work the targets were stated in,
//! the quadrature one node at a time (`rigid_forces_scalar`); the ratio to the vectorised
//! evaluation the plant itself calls (`rigid_forces`, about half as long) is printed beside.

mod common;

use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use std::time::{Duration, Instant};
use wheel_reconfig::physics::{ContactModel, Soil};
use wheel_reconfig::plant::{run, Drive, Plant, RoverConfig, Setup, Start, Terrain};

const STEPS: u64 = 2000;
const DT: f64 = 0.005;

fn plant(terrain: &str, start: Start, dt: f64, model: ContactModel) -> Plant {
    let t = Terrain::from_spec(terrain, Soil::builtin("dry_sand").expect("soil")).expect("terrain");
    let setup = Setup {
        dt_s: dt,
        start,
        drive: Drive::Duty(50.0),
        ..Setup::default()
    };
    Plant::with_contact(RoverConfig::builtin().expect("config"), t, setup, model).expect("plant")
}

/// Median over `reps` of `f`'s time, s.
fn median(reps: usize, mut f: impl FnMut()) -> f64 {
    let mut t: Vec<f64> = (0..reps)
        .map(|_| {
            let s = Instant::now();
            f();
            s.elapsed().as_secs_f64()
        })
        .collect();
    t.sort_by(f64::total_cmp);
    t[reps / 2]
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("plant");
    g.sample_size(10)
        .measurement_time(Duration::from_secs(3))
        .warm_up_time(Duration::from_millis(500));
    let mut base = common::unit(true);
    g.bench_function("baseline_one_rigid_force_evaluation", |b| b.iter(&mut base));
    let mut vectorised = common::unit(false);
    g.bench_function("one_vectorised_rigid_force_evaluation", |b| {
        b.iter(&mut vectorised)
    });
    let cases = [
        ("flat", Start::Moving),
        ("bump:0.15", Start::Moving),
        ("slope:15", Start::Moving),
    ];
    for (terrain, start) in cases {
        for model in [ContactModel::Exact, ContactModel::Tabulated] {
            let p0 = plant(terrain, start, DT, model);
            g.bench_function(format!("10s_dt{DT}/{terrain}/{model}"), |b| {
                b.iter(|| {
                    let mut p = p0.clone();
                    run(&mut p, 10.0, None).expect("run").metrics.distance_m
                })
            });
        }
    }
    g.bench_function("plant_new_rolling_start", |b| {
        b.iter(|| plant("flat", Start::Moving, DT, ContactModel::Exact))
    });
    g.finish();

    // Same-run ratios: each repetition times the baseline right before the steps, and the
    // median of the per-repetition ratios is reported (robust to a machine whose load
    // changes between the two).
    let (mut base, mut vectorised) = (common::unit(true), common::unit(false));
    let n_base = 5_000;
    for (terrain, start) in cases {
        for model in [ContactModel::Exact, ContactModel::Tabulated] {
            let p0 = plant(terrain, start, DT, model);
            // Warm the shared contact table as a long run would have it.
            run(&mut p0.clone(), 10.0, None).expect("run");
            let (mut ratios, mut steps, mut bases, mut vec_ratios) =
                (vec![], vec![], vec![], vec![]);
            for _ in 0..15 {
                let tb = median(1, || {
                    for _ in 0..n_base {
                        black_box(base());
                    }
                }) / n_base as f64;
                let tv = median(1, || {
                    for _ in 0..n_base {
                        black_box(vectorised());
                    }
                }) / n_base as f64;
                let ts = median(1, || {
                    let mut p = p0.clone();
                    for _ in 0..STEPS {
                        black_box(p.step().expect("step"));
                    }
                }) / STEPS as f64;
                ratios.push(ts / tb);
                vec_ratios.push(ts / tv);
                steps.push(ts);
                bases.push(tb);
            }
            let m = |mut v: Vec<f64>| {
                v.sort_by(f64::total_cmp);
                v[v.len() / 2]
            };
            let (r, t, tb, rv) = (m(ratios), m(steps), m(bases), m(vec_ratios));
            println!(
                "plant step {terrain:>9} {model:>9}: {r:.2} rigid force evaluations \
                 ({rv:.2} vectorised; {:.3} µs; baseline {:.3} µs; real-time factor at \
                 {DT} s: {:.0}×)",
                t * 1e6,
                tb * 1e6,
                DT / t
            );
        }
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
