//! Bag write and read throughput (messages per second) for WheelState messages in
//! zstd chunks, the same messages read from rosbag2's sqlite3 storage (`.db3`), and CDR
//! encode/decode of one WheelState.
//!
//! Read throughput of the 1-hour replay bag (terrain_class 10 Hz + wheel_state 50 Hz, zstd
//! chunks; as `benches/replay.rs` generates it), in bytes of the file per second, with
//! same-run baselines beside: a plain copy of the file's bytes, and the mcap crate's own
//! `MessageStream` over the bytes in memory. `cargo bench --bench bag_io -- bag_read_1h`.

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

const T0: u64 = 1_700_000_000_000_000_000;

/// The 1-hour replay bag of `benches/replay.rs`: terrain_class at 10 Hz, wheel_state at 50 Hz.
fn write_hour_bag(path: &std::path::Path) {
    let mut w = BagWriter::create(path, WriterOptions::default()).unwrap();
    let tc = w
        .add_topic_for::<TerrainClass>("/terrain_class", &[QosProfile::reliable(10)])
        .unwrap();
    let ws = w
        .add_topic_for::<WheelState>("/wheel_state", &[QosProfile::reliable(10)])
        .unwrap();
    let soils = ["dry_sand", "mars_simulant", "sandy_loam", "mars_simulant"];
    for i in 0..=60 * 60 * 50u64 {
        let ns = T0 + i * 20_000_000;
        if i % 5 == 0 {
            let m = TerrainClass {
                header: Header::at(ns, "base_link"),
                soil: soils[((i / 3000) % 4) as usize].into(),
                confidence: 0.9,
                slope_deg: 5.0,
                ..Default::default()
            };
            w.write(tc, ns, &m).unwrap();
        }
        let mut m = state(i);
        m.header = Header::at(ns, "base_link");
        w.write(ws, ns, &m).unwrap();
    }
    w.finish().unwrap();
}

/// Every message of the bag, decoded and validated as the replay does; returns the count.
fn read_decode_validate(path: &std::path::Path) -> u64 {
    let mut r = BagReader::open(path).unwrap();
    let mut n = 0u64;
    while let Some(m) = r.next_message().unwrap() {
        if &*m.topic == "/terrain_class" {
            m.decode::<TerrainClass>().unwrap().validate().unwrap();
        } else {
            m.decode::<WheelState>().unwrap().validate().unwrap();
        }
        n += 1;
    }
    n
}

fn read_raw(path: &std::path::Path) -> u64 {
    let mut r = BagReader::open(path).unwrap();
    let mut n = 0u64;
    while let Some(m) = r.next_message().unwrap() {
        n += m.data.len() as u64;
    }
    n
}

fn hour_bag(c: &mut Criterion) {
    let dir = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/bench-bag-io");
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("hour.mcap");
    if !path.exists() {
        write_hour_bag(&path);
    }
    let bytes = std::fs::read(&path).unwrap();
    let messages = read_decode_validate(&path);
    println!(
        "1-hour bag: {} bytes, {messages} messages (divide by the times below for messages/s)",
        bytes.len()
    );
    let mut g = c.benchmark_group("bag_read_1h");
    g.throughput(Throughput::Bytes(bytes.len() as u64));
    g.sample_size(10);
    g.measurement_time(std::time::Duration::from_secs(8));
    g.bench_function("baseline_memcpy", |b| {
        b.iter(|| criterion::black_box(bytes.clone()))
    });
    g.bench_function("baseline_mcap_message_stream", |b| {
        b.iter(|| {
            let mut n = 0u64;
            for m in mcap::MessageStream::new(&bytes).unwrap() {
                n += m.unwrap().data.len() as u64;
            }
            n
        })
    });
    g.bench_function("bag_reader", |b| b.iter(|| read_raw(&path)));
    g.bench_function("bag_reader_decode_validate", |b| {
        b.iter(|| read_decode_validate(&path))
    });
    g.finish();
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
    let mut buf = Vec::new();
    c.bench_function("cdr_encode_wheel_state_into_reused_buffer", |b| {
        b.iter(|| {
            encode_payload_into(&s, &mut buf).unwrap();
            buf.len()
        })
    });
    c.bench_function("cdr_decode_wheel_state", |b| {
        b.iter(|| decode_payload::<WheelState>(&bytes).unwrap())
    });
    c.bench_function("validate_wheel_state_valid", |b| {
        b.iter(|| criterion::black_box(&s).validate().unwrap())
    });
}

criterion_group!(bag_io, benches, hour_bag);
criterion_main!(bag_io);
