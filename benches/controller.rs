//! Controller step per message on a table hit (target ≤ 20 µs), and a tick (PWM with PI).

use std::sync::Arc;

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use wheel_reconfig::control::{Controller, ControllerParams};
use wheel_reconfig::msgs::{TerrainClass, WheelState, DEFAULT_WHEEL_NAMES};

#[path = "../tests/common/mod.rs"]
mod common;

fn bench(c: &mut Criterion) {
    let table = Arc::new(common::table());
    let mut ctl = Controller::new(ControllerParams::default(), table, 0).unwrap_or_else(|e| {
        eprintln!("{e}");
        std::process::exit(1)
    });
    let msgs: Vec<TerrainClass> = [0.0, 9.0, 11.0, 19.0]
        .iter()
        .map(|s| TerrainClass {
            soil: "dry_sand".into(),
            confidence: 0.9,
            slope_deg: *s,
            ..TerrainClass::default()
        })
        .collect();
    let ws = WheelState {
        name: DEFAULT_WHEEL_NAMES.iter().map(|s| s.to_string()).collect(),
        radius_m: vec![0.15; 6],
        width_m: vec![0.2; 6],
        angular_velocity_rad_s: vec![0.6; 6],
        motor_current_a: vec![1.0; 6],
        duty_cycle: vec![10.0; 6],
        actuator_status: vec![0; 6],
        ..WheelState::default()
    };
    let mut t: u64 = 0;
    let mut i = 0usize;
    c.bench_function("controller on_terrain (table hit)", |b| {
        b.iter(|| {
            t += 10_000_000;
            i = (i + 1) % msgs.len();
            black_box(ctl.on_terrain(t, &msgs[i]))
        })
    });
    c.bench_function("controller on_wheel_state", |b| {
        b.iter(|| {
            t += 10_000_000;
            black_box(ctl.on_wheel_state(t, &ws))
        })
    });
    c.bench_function("controller tick (PWM, PI)", |b| {
        b.iter(|| {
            t += 10_000_000;
            black_box(ctl.tick(t))
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
