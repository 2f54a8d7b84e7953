//! Bag write and read throughput (messages per second) for WheelState messages in
//! zstd chunks, the same messages read from rosbag2's sqlite3 storage (`.db3`), and CDR
//! encode/decode of one WheelState.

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

/// The same messages in a `.db3` laid out as rosbag2's sqlite3 storage writes it.
fn write_db3(path: &std::path::Path) {
    let _ = std::fs::remove_file(path);
    let mut db = rusqlite::Connection::open(path).unwrap();
    db.execute_batch(
        "CREATE TABLE schema(schema_version INTEGER PRIMARY KEY, ros_distro TEXT NOT NULL);
         CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL, type TEXT NOT NULL,
           serialization_format TEXT NOT NULL, offered_qos_profiles TEXT NOT NULL,
           type_description_hash TEXT NOT NULL);
         CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL,
           timestamp INTEGER NOT NULL, data BLOB NOT NULL);
         CREATE INDEX timestamp_idx ON messages (timestamp ASC);
         INSERT INTO schema VALUES (4, 'jazzy');
         INSERT INTO topics VALUES (1, '/wheel_state', 'wheel_reconfig_msgs/msg/WheelState',
           'cdr', '', '');",
    )
    .unwrap();
    let tx = db.transaction().unwrap();
    {
        let mut st = tx
            .prepare("INSERT INTO messages (topic_id, timestamp, data) VALUES (1, ?1, ?2)")
            .unwrap();
        for i in 0..N {
            let data = encode_payload(&state(i)).unwrap();
            st.execute(rusqlite::params![(i * 10_000_000) as i64, data])
                .unwrap();
        }
    }
    tx.commit().unwrap();
}

fn read_all(path: &std::path::Path) {
    let mut r = BagReader::open(path).unwrap();
    let mut n = 0u64;
    while let Some(m) = r.next_message().unwrap() {
        let s: WheelState = m.decode().unwrap();
        n += s.name.len() as u64;
    }
    assert_eq!(n, 6 * N);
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
        b.iter(|| read_all(&path))
    });
    let db3 = dir.path().join("bench.db3");
    write_db3(&db3);
    g.bench_function("read_decode_10k_wheel_state_db3", |b| {
        b.iter(|| read_all(&db3))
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
