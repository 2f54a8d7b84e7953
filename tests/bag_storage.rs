//! rosbag2 storages and folders beyond plain MCAP, against the Python `rosbags` library and
//! sqlite3 itself: `.db3` (single and split), FILE-compressed `.zstd` files, `metadata.yaml`
//! versions 4–9, and our version-9 folders read by rosbags.

mod cli_support;

use assert_cmd::Command;
use serde_json::Value;
use std::path::Path;
use wheel_reconfig::bag::{BagReader, BagWriter, QosProfile, WriterOptions};
use wheel_reconfig::msgs::*;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");
const SCRIPT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/py/storage_bags.py");

fn python(args: &[&str]) -> Value {
    let out = std::process::Command::new("python3")
        .arg(SCRIPT)
        .args(args)
        .output()
        .expect("python3 must be installed (tests/requirements.txt)");
    cli_support::json_stdout(&out, &format!("storage_bags.py {args:?}"))
}

/// A rosbags-written folder `dir/name` of `storage` (`sqlite3`/`mcap`).
fn rosbags_bag(dir: &Path, name: &str, storage: &str, extra: &[&str]) -> std::path::PathBuf {
    let out = dir.join(name);
    let mut args = vec!["write", out.to_str().unwrap(), storage];
    args.extend_from_slice(extra);
    python(&args);
    out
}

fn info(path: &Path) -> Value {
    cli_support::cli_json([
        "bag".as_ref(),
        "info".as_ref(),
        "--json".as_ref(),
        path.as_os_str(),
    ])
}

fn counts(info: &Value) -> serde_json::Map<String, Value> {
    info["topics"]
        .as_array()
        .unwrap()
        .iter()
        .map(|t| {
            (
                t["name"].as_str().unwrap().to_string(),
                t["message_count"].clone(),
            )
        })
        .collect()
}

#[test]
fn db3_counts_equal_what_sqlite_counts() {
    let dir = tempfile::tempdir().unwrap();
    let bag = rosbags_bag(dir.path(), "db", "sqlite3", &[]);
    let db3 = bag.join("db.db3");
    let sqlite = python(&["count-db3", db3.to_str().unwrap()]);
    // 12 s at 10 Hz, a note every second.
    assert_eq!(sqlite["/terrain_class"], 120, "{sqlite}");
    assert_eq!(sqlite["/note"], 12, "{sqlite}");
    for path in [&bag, &db3] {
        let i = info(path);
        assert_eq!(Value::Object(counts(&i)), sqlite, "{i}");
        assert_eq!(i["message_count"], 132);
        assert_eq!(i["storage_id"], "sqlite3");
        assert_eq!(
            i["ros_distro"], "rosbags",
            "the db3's schema table / metadata"
        );
        assert_eq!(i["duration_ns"], 11_900_000_000u64);
    }
}

#[test]
fn db3_replays_to_the_same_report_as_the_same_content_in_mcap() {
    let dir = tempfile::tempdir().unwrap();
    let db = rosbags_bag(dir.path(), "db", "sqlite3", &[]);
    let mc = rosbags_bag(dir.path(), "mc", "mcap", &[]);
    let report = |bag: &Path| -> Value {
        let out = Command::cargo_bin("wheel-reconfig")
            .unwrap()
            .current_dir(ROOT)
            .args(["replay", bag.to_str().unwrap(), "--json"])
            .output()
            .unwrap();
        let mut v: Value = cli_support::json_stdout(&out, "replay --json");
        let m = v.as_object_mut().unwrap();
        m.remove("bag");
        m.remove("output_bag");
        v
    };
    let (a, b) = (report(&db), report(&mc));
    assert_eq!(a["terrain_messages"], 120, "{a}");
    // The 20° slope after 6 s makes the controller reconfigure.
    assert!(!a["reconfigurations"].as_array().unwrap().is_empty(), "{a}");
    assert_eq!(a, b, "db3 and MCAP replays differ");
}

#[test]
fn file_compressed_bags_read_like_the_plain_ones() {
    let dir = tempfile::tempdir().unwrap();
    let plain = info(&rosbags_bag(dir.path(), "db", "sqlite3", &[]));
    for (name, storage, file) in [
        ("dbz", "sqlite3", "dbz.db3.zstd"),
        ("mcz", "mcap", "mcz.mcap.zstd"),
    ] {
        let bag = rosbags_bag(dir.path(), name, storage, &["--compress", "file"]);
        let yaml = std::fs::read_to_string(bag.join("metadata.yaml")).unwrap();
        assert!(yaml.contains("compression_mode: file"), "{yaml}");
        for path in [bag.clone(), bag.join(file)] {
            let i = info(&path);
            assert_eq!(counts(&i), counts(&plain), "{name}: {i}");
            assert_eq!(i["start_time_ns"], plain["start_time_ns"]);
            assert_eq!(i["files"][0]["file_compression"], "zstd", "{i}");
            assert_eq!(i["storage_id"], storage);
        }
    }
    // A damaged compressed file is an error naming it, not a crash or an empty bag.
    let bad = dir.path().join("bad.db3.zstd");
    let mut bytes = std::fs::read(dir.path().join("dbz/dbz.db3.zstd")).unwrap();
    bytes.truncate(bytes.len() / 2);
    std::fs::write(&bad, bytes).unwrap();
    let out = Command::cargo_bin("wheel-reconfig")
        .unwrap()
        .args(["bag", "info", bad.to_str().unwrap()])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(err.contains("bad.db3.zstd"), "{err}");
}

#[test]
fn message_compressed_payloads_are_the_plain_payloads() {
    let dir = tempfile::tempdir().unwrap();
    let plain = rosbags_bag(dir.path(), "db", "sqlite3", &[]);
    let packed = rosbags_bag(dir.path(), "dbm", "sqlite3", &["--compress", "message"]);
    let yaml = std::fs::read_to_string(packed.join("metadata.yaml")).unwrap();
    assert!(yaml.contains("compression_mode: message"), "{yaml}");
    let read = |p: &Path| -> Vec<(String, u64, Vec<u8>)> {
        let mut r = BagReader::open(p).unwrap();
        r.messages()
            .map(|m| m.unwrap())
            .map(|m| (m.topic.to_string(), m.log_time_ns, m.data))
            .collect()
    };
    let (a, b) = (read(&plain), read(&packed));
    assert_eq!(a.len(), 132);
    assert!(a == b, "payloads differ after decompression");
}

#[test]
fn a_split_db3_folder_reads_in_time_order_with_every_message() {
    let dir = tempfile::tempdir().unwrap();
    let a = rosbags_bag(dir.path(), "a", "sqlite3", &[]);
    let b = rosbags_bag(dir.path(), "b", "sqlite3", &["--start-s", "12"]);
    let split = dir.path().join("split");
    std::fs::create_dir(&split).unwrap();
    std::fs::copy(a.join("a.db3"), split.join("split_0.db3")).unwrap();
    std::fs::copy(b.join("b.db3"), split.join("split_1.db3")).unwrap();
    let mut r = BagReader::open(&split).unwrap();
    assert_eq!(r.files().len(), 2);
    let times: Vec<u64> = r.messages().map(|m| m.unwrap().log_time_ns).collect();
    assert_eq!(times.len(), 2 * 132);
    assert!(
        times.windows(2).all(|w| w[0] <= w[1]),
        "not in log-time order"
    );
    let i = info(&split);
    assert_eq!(counts(&i)["/terrain_class"], 240, "{i}");
    assert_eq!(i["duration_ns"], 23_900_000_000u64);
}

#[test]
fn not_a_rosbag2_db3_is_an_error_naming_it() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("other.db3");
    let out = std::process::Command::new("python3")
        .args([
            "-c",
            "import sqlite3,sys; c=sqlite3.connect(sys.argv[1]); c.execute('CREATE TABLE t(x)'); c.commit()",
            p.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(out.status.success());
    let err = BagReader::open(&p).err().unwrap().to_string();
    assert!(err.contains("other.db3") && err.contains("topics"), "{err}");
}

/// A bag folder with our MCAP `bag_0.mcap` and `metadata.yaml` = `fixture`.
fn folder_with_metadata(dir: &Path, fixture: &str) -> std::path::PathBuf {
    let bag = dir.join(fixture.trim_end_matches(".yaml"));
    std::fs::create_dir(&bag).unwrap();
    let mut w = BagWriter::create(bag.join("bag_0.mcap"), WriterOptions::default()).unwrap();
    let t = w
        .add_topic_for::<TerrainClass>("/terrain_class", &[QosProfile::reliable(10)])
        .unwrap();
    for i in 0..21u64 {
        let m = TerrainClass {
            soil: "dry_sand".into(),
            ..Default::default()
        };
        w.write(t, 1_700_000_000_000_000_000 + i * 100_000_000, &m)
            .unwrap();
    }
    w.finish().unwrap();
    std::fs::copy(
        Path::new(ROOT).join("tests/data/metadata").join(fixture),
        bag.join("metadata.yaml"),
    )
    .unwrap();
    bag
}

#[test]
fn metadata_yaml_versions_4_to_9_read() {
    let dir = tempfile::tempdir().unwrap();
    for v in 4..=9u64 {
        let bag = folder_with_metadata(dir.path(), &format!("v{v}.yaml"));
        let mut r = BagReader::open(&bag).unwrap();
        let m = r.metadata().unwrap().clone();
        assert_eq!(m.version, v);
        assert_eq!(m.relative_file_paths, ["bag_0.mcap"]);
        assert_eq!(m.message_count, 21);
        assert_eq!(m.duration_ns, 2_000_000_000);
        let t = &m.topics[0];
        assert_eq!(t.name, "/terrain_class");
        assert_eq!(t.ros_type, "wheel_reconfig_msgs/msg/TerrainClass");
        assert_eq!(t.message_count, 21);
        // Integer enums (v4–8) and string enums in a list (v9) say the same profile.
        let q = wheel_reconfig::bag::QosSummary::parse(&t.offered_qos_profiles);
        assert_eq!(q.len(), 1, "v{v}: {}", t.offered_qos_profiles);
        assert_eq!(q[0].short(), "reliable/volatile/keep_last(10)", "v{v}");
        assert_eq!(t.type_description_hash.is_some(), v >= 7, "v{v}");
        assert_eq!(m.files.len(), usize::from(v >= 5), "v{v}");
        if v >= 5 {
            assert_eq!(m.files[0].message_count, 21);
        }
        assert_eq!(
            m.custom_data,
            if v >= 6 {
                vec![("site".to_string(), "test_pit".to_string())]
            } else {
                vec![]
            }
        );
        let distro = match v {
            8 => Some("humble"),
            9 => Some("jazzy"),
            _ => None,
        };
        assert_eq!(m.ros_distro.as_deref(), distro, "v{v}");
        if let Some(d) = distro {
            assert_eq!(r.ros_distro(), Some(d));
        }
        assert_eq!(r.messages().count(), 21);
    }
    // A version this build does not know is refused, naming the key.
    let newer = dir.path().join("newer");
    std::fs::create_dir(&newer).unwrap();
    let bag = folder_with_metadata(&newer, "v9.yaml");
    let yaml = std::fs::read_to_string(bag.join("metadata.yaml")).unwrap();
    std::fs::write(
        bag.join("metadata.yaml"),
        yaml.replace("version: 9", "version: 10"),
    )
    .unwrap();
    let err = BagReader::open(&bag).err().unwrap().to_string();
    assert!(err.contains("version") && err.contains("10"), "{err}");
}

#[test]
fn our_version_9_folder_is_read_by_rosbags() {
    let dir = tempfile::tempdir().unwrap();
    let bag = dir.path().join("ours");
    let mut w = BagWriter::create_folder(&bag, WriterOptions::default()).unwrap();
    let tc = w
        .add_topic_for::<TerrainClass>("/terrain_class", &[QosProfile::reliable(10)])
        .unwrap();
    let rc = w
        .add_topic_for::<WheelReconfig>("/wheel_reconfig", &[QosProfile::latched(1)])
        .unwrap();
    for i in 0..30u64 {
        let t = 1_700_000_000_000_000_000 + i * 100_000_000;
        w.write(tc, t, &TerrainClass::default()).unwrap();
        if i % 10 == 0 {
            w.write(rc, t, &WheelReconfig::default()).unwrap();
        }
    }
    assert_eq!(w.finish().unwrap(), bag);
    let r = python(&["read", bag.to_str().unwrap()]);
    assert_eq!(r["version"], 9, "{r}");
    assert_eq!(
        r["ros_distro"],
        ros2_client::COMPILED_ROS_DISTRO.as_str(),
        "{r}"
    );
    assert_eq!(r["message_count"], 33);
    let tc = &r["topics"]["/terrain_class"];
    assert_eq!(tc["count"], 30);
    assert_eq!(tc["type"], "wheel_reconfig_msgs/msg/TerrainClass");
    assert_eq!(
        tc["qos"][0],
        serde_json::json!({"history": "keep_last", "depth": 10, "reliability": "reliable", "durability": "volatile"})
    );
    let rc = &r["topics"]["/wheel_reconfig"];
    assert_eq!(rc["count"], 3);
    assert_eq!(rc["qos"][0]["durability"], "transient_local");
    // And our own reader opens it as a folder with its metadata.
    let ours = BagReader::open(&bag).unwrap();
    assert_eq!(ours.metadata().unwrap().version, 9);
    assert_eq!(ours.metadata().unwrap().topics.len(), 2);
}

#[test]
fn a_folder_of_loose_db3_and_mcap_files_replays_each_as_a_bag() {
    let dir = tempfile::tempdir().unwrap();
    let db = rosbags_bag(dir.path(), "db", "sqlite3", &[]);
    let archive = dir.path().join("archive");
    std::fs::create_dir(&archive).unwrap();
    std::fs::copy(db.join("db.db3"), archive.join("run_a.db3")).unwrap();
    std::fs::copy(
        Path::new(ROOT).join("bags/dry_sand_slope.mcap"),
        archive.join("run_b.mcap"),
    )
    .unwrap();
    let out = Command::cargo_bin("wheel-reconfig")
        .unwrap()
        .current_dir(ROOT)
        .args(["replay", archive.to_str().unwrap(), "--json", "--jobs", "1"])
        .output()
        .unwrap();
    let v: Value = cli_support::json_stdout(&out, "replay DIR --json");
    assert_eq!(v["bags"], 2, "{v}");
    let reports = v["reports"].as_array().unwrap();
    // The rosbags-written sqlite3 bag's 120 terrain messages, then the sample bag's.
    assert_eq!(reports[0]["terrain_messages"], 120, "{v}");
    assert!(reports[1]["bag"].as_str().unwrap().ends_with("run_b.mcap"));
}
