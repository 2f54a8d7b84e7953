//! rosbag2 MCAP I/O against independent readers/writers (Python `mcap`, `mcap-ros2-support`,
//! `rosbags`) and the third-party bags in `../shared/bags`, plus bad input.

mod cli_support;

use assert_cmd::Command;
use std::ffi::OsStr;
use std::path::{Path, PathBuf};
use wheel_reconfig::bag::{self, BagReader, BagWriter, QosProfile, WriterOptions};
use wheel_reconfig::msgs::*;

const SHARED: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../shared/bags");
const SCRIPT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/py/bag_check.py");

fn python(args: &[&str]) -> serde_json::Value {
    let out = std::process::Command::new("python3")
        .arg(SCRIPT)
        .args(args)
        .output()
        .expect("python3 must be installed (tests/requirements.txt)");
    cli_support::json_stdout(
        &out,
        &format!("bag_check.py {args:?} (install tests/requirements.txt)"),
    )
}

fn cli_info(path: &Path) -> serde_json::Value {
    cli_support::cli_json([
        OsStr::new("bag"),
        "info".as_ref(),
        "--json".as_ref(),
        path.as_os_str(),
    ])
}

fn topic<'a>(info: &'a serde_json::Value, name: &str) -> &'a serde_json::Value {
    info["topics"]
        .as_array()
        .unwrap()
        .iter()
        .find(|t| t["name"] == name)
        .unwrap_or_else(|| panic!("topic {name} missing"))
}

/// (bag path, its .mcap file, compression, [(topic, type, count)]).
type Case = (
    &'static str,
    &'static str,
    &'static str,
    &'static [(&'static str, &'static str, u64)],
);

/// Counts, types and compression as documented in ../shared/bags/README.md.
#[test]
fn info_lists_every_shared_bag_as_documented() {
    if cli_support::shared_bags().is_none() {
        return;
    }
    let cases: &[Case] = &[
        (
            "rosbag2/talker",
            "rosbag2/talker/talker.mcap",
            "zstd",
            &[
                ("/rosout", "rcl_interfaces/msg/Log", 10),
                ("/topic", "std_msgs/msg/String", 10),
                ("/parameter_events", "rcl_interfaces/msg/ParameterEvent", 0),
            ],
        ),
        (
            "rosbag2/cdr_test/cdr_test_0.mcap",
            "rosbag2/cdr_test/cdr_test_0.mcap",
            "none",
            &[
                ("/test_topic", "test_msgs/msg/BasicTypes", 3),
                ("/array_topic", "test_msgs/msg/Arrays", 4),
            ],
        ),
        (
            "rosbag2/rewriter_a",
            "rosbag2/rewriter_a/rewriter_a_0.mcap",
            "zstd",
            &[
                ("a_empty", "test_msgs/msg/Empty", 100),
                ("b_basictypes", "test_msgs/msg/BasicTypes", 50),
            ],
        ),
    ];
    for (bag_path, file, comp, topics) in cases {
        let info = cli_info(&Path::new(SHARED).join(bag_path));
        let py = python(&["summary", &format!("{SHARED}/{file}")]);
        assert_eq!(info["compression"], serde_json::json!([comp]), "{bag_path}");
        assert_eq!(
            info["topics"].as_array().unwrap().len(),
            topics.len(),
            "{bag_path}"
        );
        let total: u64 = topics.iter().map(|t| t.2).sum();
        assert_eq!(info["message_count"], total, "{bag_path}");
        assert_eq!(py["message_count"], total, "{bag_path}: python");
        for (name, ty, count) in *topics {
            let t = topic(&info, name);
            assert_eq!(t["type"], *ty);
            assert_eq!(t["message_count"], *count, "{bag_path} {name}");
            assert_eq!(t["serialization_format"], "cdr");
            let p = &py["topics"][name];
            assert_eq!(p["count"], *count);
            assert_eq!(p["type"], *ty);
            assert_eq!(t["offered_qos_profiles"], p["qos"]);
        }
        let times = py["log_times"].as_array().unwrap();
        assert_eq!(info["start_time_ns"], times[0]);
        assert_eq!(info["end_time_ns"], *times.last().unwrap());
        assert_eq!(
            info["files"][0]["size_bytes"],
            std::fs::metadata(format!("{SHARED}/{file}")).unwrap().len()
        );
    }
    // talker: rosbag2's own metadata.yaml gives duration and start.
    let info = cli_info(&Path::new(SHARED).join("rosbag2/talker"));
    assert_eq!(info["duration_ns"], 4_531_096_768u64);
    assert_eq!(info["start_time_ns"], 1_585_866_235_112_411_371u64);
    let q = &topic(&info, "/rosout")["qos"][0];
    assert_eq!(q["reliability"], "reliable");
    assert_eq!(q["durability"], "transient_local");

    // rosbags writer bag: 94 standard types, 188 messages, no Statistics record.
    let info = cli_info(&Path::new(SHARED).join("rosbags"));
    let py = python(&["summary", &format!("{SHARED}/rosbags/test_bag_mcap.mcap")]);
    let topics = info["topics"].as_array().unwrap();
    assert_eq!(topics.len(), 94);
    assert_eq!(info["message_count"], 188);
    for t in topics {
        let name = t["name"].as_str().unwrap();
        assert_eq!(t["message_count"], py["topics"][name]["count"], "{name}");
        assert_eq!(t["type"], py["topics"][name]["type"], "{name}");
    }
}

#[test]
fn text_output_names_topics_and_counts() {
    if cli_support::shared_bags().is_none() {
        return;
    }
    let out = Command::cargo_bin("wheel-reconfig")
        .unwrap()
        .args(["bag", "info"])
        .arg(Path::new(SHARED).join("rosbag2/talker"))
        .output()
        .unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    // `ros2 bag info`'s fields, in its order, then ours.
    let labels: Vec<&str> = text
        .lines()
        .filter(|l| !l.starts_with(' ') && !l.is_empty())
        .filter_map(|l| l.split(':').next())
        .collect();
    assert_eq!(
        labels,
        [
            "Files",
            "Bag size",
            "Storage id",
            "ROS Distro",
            "Duration",
            "Start",
            "End",
            "Messages",
            "Topic information",
            "Compression",
            "Exact size"
        ],
        "{text}"
    );
    assert!(
        text.contains("\nFiles:             talker.mcap\n"),
        "{text}"
    );
    assert!(text.contains("Storage id:        mcap\n"), "{text}");
    // Version 4 metadata has no ros_distro: rosbag2 prints "unknown".
    assert!(text.contains("ROS Distro:        unknown\n"), "{text}");
    // 4531096768 ns from the first to the last message (metadata.yaml's duration).
    assert!(text.contains("Duration:          4.531s\n"), "{text}");
    assert!(text.contains("Messages:          20"), "{text}");
    assert!(text.contains("Compression:       zstd"), "{text}");
    assert!(
        text.contains(
            "Topic: /rosout | Type: rcl_interfaces/msg/Log | Count: 10 | Serialization Format: cdr"
        ),
        "{text}"
    );
}

/// (topic, type, log time, JSON value) of everything written, in log-time order.
struct Written {
    expected: Vec<serde_json::Value>,
}

fn header(ns: u64) -> Header {
    Header::at(ns, "base_link")
}

fn names() -> Vec<String> {
    DEFAULT_WHEEL_NAMES.iter().map(|s| s.to_string()).collect()
}

fn soil() -> SoilParameters {
    SoilParameters {
        header: header(5),
        n: 1.1,
        kc: 900.0,
        kphi: 1_523_400.0,
        cohesion_pa: 1040.0,
        friction_angle_deg: 28.0,
        shear_modulus_m: 0.025,
        unit_weight_n_m3: 15696.0,
    }
}

/// Writes a sample bag (messages given out of log-time order) and returns what a reader
/// must see, sorted by log time.
fn write_sample(path: &Path, options: WriterOptions) -> Written {
    let mut w = BagWriter::create(path, options).unwrap();
    let qos = [QosProfile::reliable(10)];
    let tc = w
        .add_topic_for::<TerrainClass>("/terrain_class", &qos)
        .unwrap();
    let ws = w.add_topic_for::<WheelState>("/wheel_state", &qos).unwrap();
    let rc = w
        .add_topic_for::<WheelReconfig>("/wheel_reconfig", &[QosProfile::latched(1)])
        .unwrap();
    let pwm = w
        .add_topic_for::<PwmSetpoint>("/pwm_setpoint", &qos)
        .unwrap();
    let diag = w
        .add_topic_for::<DiagnosticArray>("/diagnostics", &qos)
        .unwrap();
    let clock = w.add_topic_for::<Clock>("/clock", &qos).unwrap();
    let mut expected = Vec::new();
    let mut push = |topic: &str, ty: &str, t: u64, v: serde_json::Value| {
        expected
            .push(serde_json::json!({"topic": topic, "type": ty, "log_time_ns": t, "value": v}));
    };
    let base = 1_700_000_000_000_000_000u64;
    for i in (0..40u64).rev() {
        let t = base + i * 50_000_000;
        let m = TerrainClass {
            header: header(t),
            soil: if i % 2 == 0 {
                "dry_sand".into()
            } else {
                "unknown".into()
            },
            confidence: 0.25 + (i as f32) * 0.01,
            slope_deg: i as f64 * 0.5 - 7.0,
            obstacle_height_m: 0.01 * i as f64,
            has_soil_parameters: i % 2 == 1,
            soil_parameters: soil(),
        };
        w.write(tc, t, &m).unwrap();
        push(
            "/terrain_class",
            TerrainClass::ros_type(),
            t,
            serde_json::to_value(&m).unwrap(),
        );
        let m = WheelState {
            header: header(t + 1),
            name: names(),
            radius_m: vec![0.1 + i as f64 * 1e-3; 6],
            width_m: vec![0.08; 6],
            angular_velocity_rad_s: vec![1.5, 1.5, 1.5, -1.5, -1.5, -1.5],
            motor_current_a: vec![0.25 * i as f64; 6],
            duty_cycle: vec![40.0; 6],
            actuator_status: vec![WheelState::MOVING; 6],
        };
        w.write(ws, t + 1, &m).unwrap();
        push(
            "/wheel_state",
            WheelState::ros_type(),
            t + 1,
            serde_json::to_value(&m).unwrap(),
        );
    }
    let t = base + 7;
    let m = WheelReconfig {
        header: header(t),
        name: names(),
        radius_m: vec![0.15; 6],
        width_m: vec![0.1; 6],
        source: WheelReconfig::FALLBACK,
        terrain_key: "dry_sand".into(),
        expected_slip: 0.2,
        expected_power_w: 12.5,
        expected_egp_pa: 9000.0,
        reason: "no table entry".into(),
    };
    w.write(rc, t, &m).unwrap();
    push(
        "/wheel_reconfig",
        WheelReconfig::ros_type(),
        t,
        serde_json::to_value(&m).unwrap(),
    );
    let m = PwmSetpoint {
        header: header(t + 1),
        name: names(),
        duty_cycle: vec![-10.0, 20.0, -30.0, 40.0, -50.0, 60.0],
    };
    w.write(pwm, t + 1, &m).unwrap();
    push(
        "/pwm_setpoint",
        PwmSetpoint::ros_type(),
        t + 1,
        serde_json::to_value(&m).unwrap(),
    );
    let m = DiagnosticArray {
        header: header(t + 2),
        status: vec![DiagnosticStatus {
            level: DiagnosticStatus::WARN,
            name: "wheel_reconfig".into(),
            message: "rejected 1".into(),
            hardware_id: "".into(),
            values: vec![KeyValue {
                key: "rejected".into(),
                value: "1".into(),
            }],
        }],
    };
    w.write(diag, t + 2, &m).unwrap();
    push(
        "/diagnostics",
        DiagnosticArray::ros_type(),
        t + 2,
        serde_json::to_value(&m).unwrap(),
    );
    let m = Clock {
        clock: Time::from_nanos(t + 3),
    };
    w.write(clock, t + 3, &m).unwrap();
    push(
        "/clock",
        Clock::ros_type(),
        t + 3,
        serde_json::to_value(m).unwrap(),
    );
    w.finish().unwrap();
    expected.sort_by_key(|e| e["log_time_ns"].as_u64().unwrap());
    Written { expected }
}

fn small_chunks() -> WriterOptions {
    WriterOptions {
        chunk_size: 2048,
        ..WriterOptions::default()
    }
}

#[test]
fn our_bag_is_read_by_rosbags_and_mcap_ros2() {
    let dir = tempfile::tempdir().unwrap();
    for (name, opts) in [
        ("zstd.mcap", small_chunks()),
        (
            "lz4.mcap",
            WriterOptions {
                compression: Some(mcap::Compression::Lz4),
                ..small_chunks()
            },
        ),
        (
            "none.mcap",
            WriterOptions {
                compression: None,
                ..WriterOptions::default()
            },
        ),
    ] {
        let path = dir.path().join(name);
        let written = write_sample(&path, opts);
        let exp = dir.path().join(format!("{name}.json"));
        std::fs::write(&exp, serde_json::to_string(&written.expected).unwrap()).unwrap();
        let out = python(&["read-ours", path.to_str().unwrap(), exp.to_str().unwrap()]);
        assert_eq!(out["ok"], true);
        assert_eq!(out["profile"], "ros2");
        assert_eq!(
            out["qos_profiles"]["/wheel_reconfig"], 1,
            "{name}: QoS parsed by rosbags"
        );
        let meta = &out["metadata"]["rosbag2"]["serialized_metadata"];
        assert!(
            meta.as_str().unwrap().contains("message_count: 84"),
            "{meta}"
        );

        // Our own reader: same messages, log-time order, typed decode.
        let mut r = BagReader::open(&path).unwrap();
        assert!(r.warnings().is_empty(), "{:?}", r.warnings());
        let msgs: Vec<_> = r.messages().collect::<Result<_, _>>().unwrap();
        assert_eq!(msgs.len(), written.expected.len());
        for (m, e) in msgs.iter().zip(&written.expected) {
            assert_eq!(*m.topic, *e["topic"].as_str().unwrap());
            assert_eq!(m.log_time_ns, e["log_time_ns"].as_u64().unwrap());
        }
        let first_ws = msgs.iter().find(|m| &*m.topic == "/wheel_state").unwrap();
        let ws: WheelState = first_ws.decode().unwrap();
        assert_eq!(ws.radius_m, vec![0.1; 6]);
        assert!(first_ws.decode::<TerrainClass>().is_err());
        let py = python(&["summary", path.to_str().unwrap()]);
        let comp = match name {
            "zstd.mcap" => "zstd",
            "lz4.mcap" => "lz4",
            _ => "none",
        };
        assert_eq!(py["compression"], serde_json::json!([comp]));
        assert_eq!(py["statistics_message_count"], 84);
        assert_eq!(py["message_indexes"], true);
        let times: Vec<u64> = py["log_times"]
            .as_array()
            .unwrap()
            .iter()
            .map(|t| t.as_u64().unwrap())
            .collect();
        assert!(times.windows(2).all(|w| w[0] <= w[1]));
        if name != "none.mcap" {
            assert!(
                py["chunk_count"].as_u64().unwrap() > 1,
                "{name}: small chunks"
            );
        }
    }
}

#[test]
fn rosbags_writer_bag_is_read_by_ours() {
    let dir = tempfile::tempdir().unwrap();
    let ours = dir.path().join("ours.mcap");
    let written = write_sample(&ours, WriterOptions::default());
    let exp = dir.path().join("exp.json");
    std::fs::write(&exp, serde_json::to_string(&written.expected).unwrap()).unwrap();
    let bag_dir = dir.path().join("rosbags_bag");
    python(&[
        "write-rosbags",
        bag_dir.to_str().unwrap(),
        exp.to_str().unwrap(),
    ]);
    assert!(bag_dir.join("metadata.yaml").is_file());

    let mut r = BagReader::open(&bag_dir).unwrap();
    assert!(r.warnings().is_empty(), "{:?}", r.warnings());
    assert_eq!(
        r.channel("/terrain_class").unwrap().ros_type,
        TerrainClass::ros_type()
    );
    let mut n = 0;
    for (m, e) in r.messages().zip(&written.expected) {
        let m = m.unwrap();
        assert_eq!(*m.topic, *e["topic"].as_str().unwrap());
        assert_eq!(m.log_time_ns, e["log_time_ns"].as_u64().unwrap());
        let v = match &*m.topic {
            "/terrain_class" => serde_json::to_value(m.decode::<TerrainClass>().unwrap()),
            "/wheel_state" => serde_json::to_value(m.decode::<WheelState>().unwrap()),
            "/wheel_reconfig" => serde_json::to_value(m.decode::<WheelReconfig>().unwrap()),
            "/pwm_setpoint" => serde_json::to_value(m.decode::<PwmSetpoint>().unwrap()),
            "/diagnostics" => serde_json::to_value(m.decode::<DiagnosticArray>().unwrap()),
            "/clock" => serde_json::to_value(m.decode::<Clock>().unwrap()),
            other => panic!("unexpected topic {other}"),
        }
        .unwrap();
        assert_eq!(v, e["value"], "{}", m.topic);
        n += 1;
    }
    assert_eq!(n, written.expected.len());
}

#[test]
fn split_bag_directory_is_merged_in_log_time_order() {
    let dir = tempfile::tempdir().unwrap();
    let bag_dir = dir.path().join("split");
    std::fs::create_dir(&bag_dir).unwrap();
    // File 0 has even, file 1 odd milliseconds: the merge must interleave them.
    for f in 0..2u64 {
        let mut w =
            BagWriter::create(bag_dir.join(format!("split_{f}.mcap")), small_chunks()).unwrap();
        let id = w
            .add_topic_for::<Clock>("/clock", &[QosProfile::reliable(10)])
            .unwrap();
        for i in 0..50u64 {
            let t = (2 * i + f) * 1_000_000;
            w.write(
                id,
                t,
                &Clock {
                    clock: Time::from_nanos(t),
                },
            )
            .unwrap();
        }
        w.finish().unwrap();
    }
    std::fs::write(
        bag_dir.join("metadata.yaml"),
        "rosbag2_bagfile_information:\n  version: 9\n  storage_identifier: mcap\n  relative_file_paths:\n  - split_0.mcap\n  - split_1.mcap\n",
    )
    .unwrap();
    let mut r = BagReader::open(&bag_dir).unwrap();
    assert_eq!(r.files().len(), 2);
    let times: Vec<u64> = r.messages().map(|m| m.unwrap().log_time_ns).collect();
    let expect: Vec<u64> = (0..100u64).map(|k| k * 1_000_000).collect();
    assert_eq!(times, expect);
    let info = bag::info(&bag_dir).unwrap();
    assert_eq!(info.message_count, 100);
    assert_eq!(info.files.len(), 2);
    assert_eq!(info.duration_ns, 99_000_000);
    // A listed file that is missing is an error naming it.
    std::fs::remove_file(bag_dir.join("split_1.mcap")).unwrap();
    let err = BagReader::open(&bag_dir).err().unwrap().to_string();
    assert!(err.contains("split_1.mcap"), "{err}");
}

#[test]
fn writer_output_is_deterministic_and_atomic() {
    let dir = tempfile::tempdir().unwrap();
    let other = tempfile::tempdir().unwrap();
    let a = dir.path().join("a.mcap");
    let b = other.path().join("a.mcap");
    write_sample(&a, small_chunks());
    write_sample(&b, small_chunks());
    let (a_bytes, b_bytes) = (std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap());
    let first = a_bytes.iter().zip(&b_bytes).position(|(x, y)| x != y);
    assert!(
        a_bytes == b_bytes,
        "same input gave different bytes (first at {first:?})"
    );
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        let mode = std::fs::metadata(&a).unwrap().permissions().mode();
        assert_eq!(mode & 0o777, 0o644);
    }
    // The summary still validates (CRC recomputed after sorting) in the Python reader.
    python(&["summary", a.to_str().unwrap()]);

    // A writer dropped before finish leaves nothing behind.
    let c = dir.path().join("c.mcap");
    {
        let mut w = BagWriter::create(&c, WriterOptions::default()).unwrap();
        let id = w.add_topic_for::<Clock>("/clock", &[]).unwrap();
        w.write(id, 1, &Clock::default()).unwrap();
    }
    assert!(!c.exists());
    let left: Vec<PathBuf> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    assert_eq!(left, vec![a.clone()], "only the finished bag remains");
}

/// The same calls on a [`bag::BackgroundWriter`] (the writer on its own thread, fed in
/// batches) and on a [`BagWriter`] give the same bytes, over several batches (by count and
/// by size) and small chunks; dropped unfinished, it leaves nothing behind.
#[test]
fn background_writer_writes_the_bytes_of_a_plain_writer() {
    let (d1, d2) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
    let (a, b) = (d1.path().join("w.mcap"), d2.path().join("w.mcap"));
    let open = |p: &Path| {
        let mut w = BagWriter::create(p, small_chunks()).unwrap();
        let ws = w
            .add_topic_for::<WheelState>("/wheel_state", &[QosProfile::reliable(10)])
            .unwrap();
        let clock = w.add_topic_for::<Clock>("/clock", &[]).unwrap();
        (w, ws, clock)
    };
    let state = |i: u64| WheelState {
        header: header(i),
        name: names(),
        radius_m: vec![0.1 + (i % 7) as f64 * 1e-3; 6],
        width_m: vec![0.08; 6],
        angular_velocity_rad_s: vec![i as f64; (i % 5) as usize],
        ..WheelState::default()
    };
    // A payload over a batch's byte budget on its own.
    let big: Vec<u8> = (0..300_000u32).map(|k| (k % 251) as u8).collect();
    let (mut plain, ws, clock) = open(&a);
    let (w, ws_b, clock_b) = open(&b);
    let mut bg = bag::BackgroundWriter::start(w).unwrap();
    for i in 0..5000u64 {
        let t = 1_000 + i * 1_000_000;
        plain.write(ws, t, &state(i)).unwrap();
        bg.write(ws_b, t, &state(i)).unwrap();
        if i % 1000 == 0 {
            let mut raw = vec![0, 1, 0, 0];
            raw.extend_from_slice(&big[..(i as usize / 10).max(8)]);
            plain.write_raw_published(clock, t, t - 1, &raw).unwrap();
            bg.write_raw_published(clock_b, t, t - 1, &raw).unwrap();
        }
    }
    plain.write_raw(clock, 9_000_000_000, &big).unwrap();
    bg.write_raw_published(clock_b, 9_000_000_000, 9_000_000_000, &big)
        .unwrap();
    plain.finish().unwrap();
    assert_eq!(bg.finish().unwrap(), b);
    let (x, y) = (std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap());
    let first = x.iter().zip(&y).position(|(p, q)| p != q);
    assert!(
        x == y,
        "bytes differ (first at {first:?}; {} and {} bytes)",
        x.len(),
        y.len()
    );
    assert_eq!(read_all(&b), Ok(5006));

    let c = d1.path().join("c.mcap");
    {
        let (w, ws, _) = open(&c);
        let mut bg = bag::BackgroundWriter::start(w).unwrap();
        bg.write(ws, 1, &state(1)).unwrap();
    }
    assert!(!c.exists());
    assert_eq!(
        std::fs::read_dir(d1.path()).unwrap().count(),
        1,
        "only w.mcap remains"
    );
}

fn read_all(path: &Path) -> Result<usize, String> {
    let mut r = BagReader::open(path).map_err(|e| e.to_string())?;
    let mut n = 0;
    for m in r.messages() {
        m.map_err(|e| e.to_string())?;
        n += 1;
    }
    Ok(n)
}

fn cli_fails_naming(path: &Path) {
    let out = Command::cargo_bin("wheel-reconfig")
        .unwrap()
        .args(["bag", "info"])
        .arg(path)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    let name = path.file_name().unwrap().to_string_lossy();
    assert!(err.contains(&*name), "{err}");
}

#[test]
fn truncated_bags_are_errors_naming_the_file() {
    if cli_support::shared_bags().is_none() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    for src in [
        "rosbag2/talker/talker.mcap",
        "rosbag2/cdr_test/cdr_test_0.mcap",
    ] {
        let bytes = std::fs::read(Path::new(SHARED).join(src)).unwrap();
        for keep in [
            bytes.len() - 1,
            bytes.len() - 40,
            bytes.len() / 2,
            100,
            9,
            3,
        ] {
            let p = dir.path().join(format!("cut_{keep}.mcap"));
            std::fs::write(&p, &bytes[..keep]).unwrap();
            let err = read_all(&p).unwrap_err();
            assert!(err.contains(&format!("cut_{keep}.mcap")), "{err}");
        }
        cli_fails_naming(&dir.path().join(format!("cut_{}.mcap", bytes.len() / 2)));
    }
}

/// Flips bytes across the first chunk's data; with a chunk CRC every flip must be an error
/// naming the file, without one (libmcap 0.8 wrote none) it must at least not panic.
fn flip_chunk_bytes(bytes: &[u8], dir: &Path, crc_expected: bool) -> usize {
    let summary = mcap::Summary::read(bytes).unwrap().unwrap();
    let chunk = &summary.chunk_indexes[0];
    let start = chunk.compressed_data_offset().unwrap() as usize;
    let end = start + chunk.compressed_size as usize;
    let p = dir.join("flipped.mcap");
    let mut errors = 0;
    for pos in (start..end).step_by(97) {
        let mut b = bytes.to_vec();
        b[pos] ^= 0x5a;
        std::fs::write(&p, &b).unwrap();
        match read_all(&p) {
            Err(err) => {
                assert!(err.contains("flipped.mcap"), "@{pos}: {err}");
                errors += 1;
            }
            Ok(_) => assert!(!crc_expected, "flip at byte {pos} was not detected"),
        }
    }
    errors
}

#[test]
fn corrupt_chunks_are_errors() {
    if cli_support::shared_bags().is_none() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    for (src, crc) in [
        ("rosbag2/cdr_test/cdr_test_0.mcap", false),
        ("rosbag2/talker/talker.mcap", true),
        ("rosbag2/rewriter_a/rewriter_a_0.mcap", true),
    ] {
        let bytes = std::fs::read(Path::new(SHARED).join(src)).unwrap();
        let errors = flip_chunk_bytes(&bytes, dir.path(), crc);
        assert!(errors > 0, "{src}");
    }
    // (the last flipped file is rewriter_a's, which has a CRC)
    cli_fails_naming(&dir.path().join("flipped.mcap"));
    // Our writer's uncompressed and lz4 chunks carry CRCs too.
    for compression in [None, Some(mcap::Compression::Lz4)] {
        let ours = dir.path().join("ours.mcap");
        write_sample(
            &ours,
            WriterOptions {
                compression,
                ..WriterOptions::default()
            },
        );
        let bytes = std::fs::read(&ours).unwrap();
        assert!(flip_chunk_bytes(&bytes, dir.path(), true) > 10);
    }
}

#[test]
fn empty_missing_and_non_mcap_files_are_errors() {
    let dir = tempfile::tempdir().unwrap();
    let empty = dir.path().join("empty.mcap");
    std::fs::write(&empty, b"").unwrap();
    let err = read_all(&empty).unwrap_err();
    assert!(err.contains("empty.mcap") && err.contains("empty"), "{err}");
    cli_fails_naming(&empty);
    let missing = dir.path().join("missing.mcap");
    let err = read_all(&missing).unwrap_err();
    assert!(err.contains("missing.mcap"), "{err}");
    cli_fails_naming(&missing);
    let text = dir.path().join("notes.mcap");
    std::fs::write(&text, b"this is not a bag at all, just some text").unwrap();
    assert!(read_all(&text).unwrap_err().contains("notes.mcap"));
}

#[test]
fn unknown_schema_channels_are_warnings_not_fatal() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("mixed.mcap");
    {
        let f = std::io::BufWriter::new(std::fs::File::create(&p).unwrap());
        let mut w = mcap::WriteOptions::new().profile("ros2").create(f).unwrap();
        let good = w
            .add_schema(
                "builtin_interfaces/msg/Time",
                "ros2msg",
                Time::schema_text().as_bytes(),
            )
            .unwrap();
        let json = w.add_schema("Foo", "jsonschema", b"{}").unwrap();
        let meta = Default::default();
        let c_good = w.add_channel(good, "/time", "cdr", &meta).unwrap();
        let c_json = w.add_channel(json, "/json", "json", &meta).unwrap();
        let c_none = w.add_channel(0, "/raw", "cdr", &meta).unwrap();
        for (i, (c, data)) in [
            (
                c_good,
                encode_payload(&Time { sec: 3, nanosec: 4 }).unwrap(),
            ),
            (c_json, b"{}".to_vec()),
            (c_none, vec![0, 1, 0, 0, 9]),
        ]
        .into_iter()
        .enumerate()
        {
            let header = mcap::records::MessageHeader {
                channel_id: c,
                sequence: 0,
                log_time: i as u64,
                publish_time: i as u64,
            };
            w.write_to_known_channel(&header, &data).unwrap();
        }
        w.finish().unwrap();
    }
    let mut r = BagReader::open(&p).unwrap();
    let warnings = r.warnings().join("\n");
    assert!(
        warnings.contains("/json") && warnings.contains("/raw"),
        "{warnings}"
    );
    assert!(!warnings.contains("/time"), "{warnings}");
    let msgs: Vec<_> = r.messages().collect::<Result<_, _>>().unwrap();
    assert_eq!(msgs.len(), 3);
    assert_eq!(
        msgs[0].decode::<Time>().unwrap(),
        Time { sec: 3, nanosec: 4 }
    );
    assert!(msgs[2].decode::<Time>().is_err());
    let out = Command::cargo_bin("wheel-reconfig")
        .unwrap()
        .args(["bag", "info", "--json"])
        .arg(&p)
        .output()
        .unwrap();
    assert!(out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("warning: topic /json"));
    let info: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(info["message_count"], 3);
    assert!(topic(&info, "/raw")["problem"]
        .as_str()
        .unwrap()
        .contains("no schema"));
}

#[test]
fn qos_yaml_matches_rosbag2_text() {
    // The exact text rosbag2 (Humble) wrote for /topic in the talker bag's metadata.yaml,
    // with history keep-last (1) instead of unknown (3) and depth 10.
    let expect = "- history: 1\n  depth: 10\n  reliability: 1\n  durability: 2\n  deadline:\n    sec: 0\n    nsec: 0\n  lifespan:\n    sec: 0\n    nsec: 0\n  liveliness: 1\n  liveliness_lease_duration:\n    sec: 0\n    nsec: 0\n  avoid_ros_namespace_conventions: false";
    assert_eq!(QosProfile::to_yaml(&[QosProfile::reliable(10)]), expect);
}

#[test]
fn byte_flips_anywhere_are_errors_naming_the_file_or_readable() {
    if cli_support::shared_bags().is_none() {
        return;
    }
    // Every 7th byte of the talker bag (header, chunk, summary, footer) flipped: reading
    // either fails with an error naming the file or still yields messages; never a panic.
    // (An exhaustive run over all bytes of the three rosbag2 bags found no panic either.)
    let bytes = std::fs::read(Path::new(SHARED).join("rosbag2/talker/talker.mcap")).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("talker_flipped.mcap");
    let (mut ok, mut err) = (0, 0);
    for pos in (0..bytes.len()).step_by(7) {
        let mut b = bytes.clone();
        b[pos] ^= 0xff;
        std::fs::write(&p, &b).unwrap();
        match read_all(&p) {
            Ok(n) => {
                assert!(n <= 20, "@{pos}: {n} messages");
                ok += 1;
            }
            Err(e) => {
                assert!(e.contains("talker_flipped.mcap"), "@{pos}: {e}");
                err += 1;
            }
        }
    }
    assert!(ok > 0 && err > 0, "ok {ok} err {err}");
}

#[test]
fn third_party_channels_pass_through_unchanged() {
    if cli_support::shared_bags().is_none() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("copy.mcap");
    let mut r = BagReader::open(Path::new(SHARED).join("rosbag2/talker")).unwrap();
    let mut w = BagWriter::create(&out, WriterOptions::default()).unwrap();
    let mut ids = std::collections::HashMap::new();
    for c in r.channels().to_vec() {
        let id = w
            .add_topic_raw(
                &c.topic,
                &c.ros_type,
                &c.schema_text,
                &c.offered_qos_profiles,
            )
            .unwrap();
        ids.insert(c.topic.clone(), id);
    }
    let originals: Vec<_> = r.messages().collect::<Result<_, _>>().unwrap();
    for m in &originals {
        w.write_raw_published(ids[&*m.topic], m.log_time_ns, m.publish_time_ns, &m.data)
            .unwrap();
    }
    w.finish().unwrap();
    let py_in = python(&["summary", &format!("{SHARED}/rosbag2/talker/talker.mcap")]);
    let py_out = python(&["summary", out.to_str().unwrap()]);
    assert_eq!(py_in["topics"], py_out["topics"]);
    assert_eq!(py_in["log_times"], py_out["log_times"]);
    let copied: Vec<_> = BagReader::open(&out)
        .unwrap()
        .messages()
        .collect::<Result<_, _>>()
        .unwrap();
    assert_eq!(copied.len(), 20);
    for (a, b) in originals.iter().zip(&copied) {
        assert_eq!(
            (&a.topic, a.log_time_ns, a.publish_time_ns),
            (&b.topic, b.log_time_ns, b.publish_time_ns)
        );
        assert_eq!(a.data, b.data);
    }
}
