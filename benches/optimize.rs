//! `optimize` for the thesis's URC scenario (target < 1 s), plus one metric evaluation.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use wheel_reconfig::design::{self, Scenario};

fn bench(c: &mut Criterion) {
    let urc = Scenario::builtin("urc").expect("built-in scenario");
    let curiosity = Scenario::builtin("curiosity").expect("built-in scenario");
    c.bench_function("optimize urc", |b| {
        b.iter(|| design::optimize(black_box(&urc)).expect("optimum"))
    });
    c.bench_function("optimize curiosity", |b| {
        b.iter(|| design::optimize(black_box(&curiosity)).expect("optimum"))
    });
    c.bench_function("evaluate one wheel size", |b| {
        b.iter(|| design::evaluate(black_box(&urc), black_box(0.15), black_box(0.1858)))
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
