//! Bag write and read throughput (messages per second) for WheelState messages in
//! zstd chunks, and CDR encode/decode of one WheelState.

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use wheel_reconfig::bag::{BagReader, BagWriter, QosProfile, WriterOptions};
use wheel_reconfig::msgs::*;

const N: u64 = 10_000;

fn state(i: u64) -> WheelState {
    WheelState {
        header: Header::at(i * 10_000_000, "base_link"),
        name: DEFAULT_WHEEL_NAMES.iter().map(|s| s.to_string()).collect(),
        radius_m: vec![0.1 + i as f64 * 1e-6; 6],
        width_m: vec![0.08; 6],
        angular_velocity_rad_s: vec![1.5; 6],
        motor_current_a: vec![0.7; 6],
        duty_cycle: vec![40.0; 6],
        actuator_status: vec![WheelState::IDLE; 6],
    }
}

fn write_bag(path: &std::path::Path) {
    let mut w = BagWriter::create(path, WriterOptions::default()).unwrap();
    let id = w
        .add_topic_for::<WheelState>("/wheel_state", &[QosProfile::reliable(10)])
        .unwrap();
    for i in 0..N {
        w.write(id, i * 10_000_000, &state(i)).unwrap();
    }
    w.finish().unwrap();
}

fn benches(c: &mut Criterion) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("bench.mcap");
    let mut g = c.benchmark_group("bag");
    g.throughput(Throughput::Elements(N));
    g.sample_size(10);
    g.bench_function("write_10k_wheel_state_zstd", |b| {
        b.iter(|| write_bag(&path))
    });
    write_bag(&path);
    g.bench_function("read_decode_10k_wheel_state_zstd", |b| {
        b.iter(|| {
            let mut r = BagReader::open(&path).unwrap();
            let mut n = 0u64;
            while let Some(m) = r.next_message().unwrap() {
                let s: WheelState = m.decode().unwrap();
                n += s.name.len() as u64;
            }
            assert_eq!(n, 6 * N);
        })
    });
    g.finish();
    let s = state(1);
    let bytes = encode_payload(&s).unwrap();
    c.bench_function("cdr_encode_wheel_state", |b| {
        b.iter(|| encode_payload(&s).unwrap())
    });
    c.bench_function("cdr_decode_wheel_state", |b| {
        b.iter(|| decode_payload::<WheelState>(&bytes).unwrap())
    });
}

criterion_group!(bag_io, benches);
criterion_main!(bag_io);
