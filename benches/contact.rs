//! Contact model timings: one rigid force evaluation (target ≤ 2 µs), vectorised and one node
//! at a time (`rigid_forces_scalar`, the fixed unit the other benches' ratios use), one rigid equilibrium
//! solve (target ≤ 30 µs) against the previous solver (roots' Brent on θ, eps 1e-10) as a
//! same-run baseline, the elastic model, and one look-up in the tabulated contact model
//! (docs/contact_model.md) beside the force evaluation it replaces.
//!
//! After criterion's report a summary prints each figure as a ratio to the same-run baseline,
//! one `rigid_forces_scalar` at the same point (the fixed unit of the other benches), each
//! the median of 15 repetitions timed in alternation with the baseline.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use std::time::Instant;
use wheel_reconfig::physics::contact::{
    rigid_equilibrium, rigid_forces, rigid_forces_scalar, ContactAngles, Wheel, MAX_ENTRY_RAD,
};
use wheel_reconfig::physics::elastic::{elastic_equilibrium, elastic_forces};
use wheel_reconfig::physics::{ContactTable, Soil};

fn bench(c: &mut Criterion) {
    let soil = Soil::builtin("dry_sand").unwrap();
    let wheel = Wheel::new(0.15, 0.2).unwrap();
    let (load, slip) = (100.0, 0.2);
    let angles = ContactAngles::from_entry(&soil, 0.37, slip);

    c.bench_function("rigid_forces", |b| {
        b.iter(|| rigid_forces(black_box(&soil), black_box(&wheel), black_box(angles), slip))
    });
    c.bench_function("rigid_forces_scalar", |b| {
        b.iter(|| rigid_forces_scalar(black_box(&soil), black_box(&wheel), black_box(angles), slip))
    });
    // The table's nodes around the point are filled by the first call.
    let table = ContactTable::new(&soil, &wheel);
    table.forces(0.37, slip);
    c.bench_function("tabulated_forces_with_slip_derivative", |b| {
        b.iter(|| table.forces(black_box(0.37), black_box(slip)))
    });
    c.bench_function("rigid_equilibrium", |b| {
        b.iter(|| rigid_equilibrium(black_box(&soil), black_box(&wheel), black_box(load), slip))
    });
    c.bench_function("rigid_equilibrium_baseline_roots_brent", |b| {
        b.iter(|| {
            let fz = |t: f64| {
                let a = ContactAngles::from_entry(&soil, t, slip);
                rigid_forces(&soil, &wheel, a, slip).vertical_n - black_box(load)
            };
            let mut conv = roots::SimpleConvergency {
                eps: 1e-10,
                max_iter: 100,
            };
            roots::find_root_brent(1e-9, MAX_ENTRY_RAD, fz, &mut conv)
        })
    });
    c.bench_function("elastic_forces_k1e7", |b| {
        b.iter(|| {
            elastic_forces(
                black_box(&soil),
                black_box(&wheel),
                black_box(angles),
                slip,
                1e7,
            )
        })
    });
    c.bench_function("elastic_equilibrium_k1e7", |b| {
        b.iter(|| {
            elastic_equilibrium(
                black_box(&soil),
                black_box(&wheel),
                black_box(load),
                slip,
                1e7,
            )
        })
    });
}

/// Seconds per call of `f`, over `n` calls.
fn per_call(n: u32, mut f: impl FnMut()) -> f64 {
    let s = Instant::now();
    for _ in 0..n {
        f();
    }
    s.elapsed().as_secs_f64() / f64::from(n)
}

/// Ratios to the baseline timed right before each repetition (medians of 15).
fn summary(_: &mut Criterion) {
    let soil = Soil::builtin("dry_sand").expect("soil");
    let wheel = Wheel::new(0.15, 0.2).expect("wheel");
    let slip = 0.2;
    let angles = ContactAngles::from_entry(&soil, 0.37, slip);
    let table = ContactTable::new(&soil, &wheel);
    table.forces(0.37, slip);
    let unit = || {
        per_call(20_000, || {
            black_box(rigid_forces_scalar(&soil, &wheel, black_box(angles), slip));
        })
    };
    type Case<'a> = (&'a str, u32, Box<dyn Fn() + 'a>);
    let cases: [Case; 3] = [
        (
            "rigid_forces (vectorised)",
            20_000,
            Box::new(|| {
                black_box(rigid_forces(&soil, &wheel, black_box(angles), slip));
            }),
        ),
        (
            "tabulated look-up with its slip derivative",
            200_000,
            Box::new(|| {
                black_box(table.forces(black_box(0.37), black_box(slip)));
            }),
        ),
        (
            "rigid_equilibrium (entry-angle solve at 100 N)",
            2_000,
            Box::new(|| {
                let _ = black_box(rigid_equilibrium(&soil, &wheel, black_box(100.0), slip));
            }),
        ),
    ];
    println!(
        "\ncontact, same-run ratios to one rigid_forces_scalar (dry_sand, r 0.15 m, b 0.2 m):"
    );
    for (label, n, f) in &cases {
        let (mut ratio, mut abs, mut base) = (vec![], vec![], vec![]);
        for _ in 0..15 {
            let b = unit();
            let t = per_call(*n, f);
            ratio.push(t / b);
            abs.push(t);
            base.push(b);
        }
        for v in [&mut ratio, &mut abs, &mut base] {
            v.sort_by(f64::total_cmp);
        }
        println!(
            "  {label}: {:.3} evaluations ({:.1} ns; baseline {:.3} µs)",
            ratio[7],
            abs[7] * 1e9,
            base[7] * 1e6
        );
    }
}

criterion_group!(benches, bench, summary);
criterion_main!(benches);
