//! HIL plant loop without DDS: 10 s of plant time at the plant node's default 2 ms step with
//! its messages (wheel_state at 50 Hz, terrain_class at 10 Hz, both CDR-encoded as they go on
//! the wire), on the closed-loop course at a 15 % duty. Real-time factor = 10 s / time; the
//! bare plant stepping over the same 10 s is the in-run baseline.

use criterion::{criterion_group, criterion_main, Criterion};
use std::path::Path;
use std::time::Duration;
use wheel_reconfig::msgs::{encode_payload, PwmSetpoint, DEFAULT_WHEEL_NAMES};
use wheel_reconfig::ros::params::RosArgs;
use wheel_reconfig::ros::plant_node::{HilPlant, PlantNodeConfig};

fn hil() -> HilPlant {
    let course =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("config/courses/soil_and_slope_change.yaml");
    let mut cfg = PlantNodeConfig::new(course, &RosArgs::default(), None).expect("config");
    cfg.label_noise = 0.1;
    let mut h = HilPlant::new(cfg, 0).expect("plant");
    h.on_pwm(&PwmSetpoint {
        name: DEFAULT_WHEEL_NAMES.iter().map(|s| s.to_string()).collect(),
        duty_cycle: vec![15.0; 6],
        ..Default::default()
    });
    h
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("hil_10s");
    g.sample_size(10)
        .measurement_time(Duration::from_secs(3))
        .warm_up_time(Duration::from_millis(500));
    g.bench_function("plant_with_messages", |b| {
        b.iter_batched(
            hil,
            |mut h| {
                let mut bytes = 0;
                for i in 0..5000u32 {
                    h.step().expect("step");
                    if i % 10 == 9 {
                        bytes += encode_payload(&h.wheel_state()).expect("cdr").len();
                    }
                    if i % 50 == 49 {
                        bytes += encode_payload(&h.terrain_class()).expect("cdr").len();
                    }
                }
                bytes
            },
            criterion::BatchSize::LargeInput,
        )
    });
    g.bench_function("baseline_plant_steps_only", |b| {
        b.iter_batched(
            hil,
            |mut h| {
                for _ in 0..5000 {
                    h.step().expect("step");
                }
                h.plant().time_s()
            },
            criterion::BatchSize::LargeInput,
        )
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
