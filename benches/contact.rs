//! Contact model timings: one rigid force evaluation (target ≤ 2 µs), vectorised and one node
//! at a time (`rigid_forces_scalar`, the fixed unit the other benches' ratios use), one rigid equilibrium
//! solve (target ≤ 30 µs) against the previous solver (roots' Brent on θ, eps 1e-10) as a
//! same-run baseline, the elastic model, and one look-up in the tabulated contact model
//! (docs/contact_model.md) beside the force evaluation it replaces.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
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

criterion_group!(benches, bench);
criterion_main!(benches);
