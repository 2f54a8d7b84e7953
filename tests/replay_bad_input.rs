//! Bad input to `replay`: a clear error naming the file, or a per-channel warning; never a
//! panic; the output bag is complete or absent.

use assert_cmd::Command;
use serde_json::Value;
use std::path::Path;
use wheel_reconfig::bag::{BagWriter, QosProfile, WriterOptions};
use wheel_reconfig::msgs::{Header, RosMessage, TerrainClass};

fn run(bag: &Path, out: &Path) -> std::process::Output {
    Command::cargo_bin("wheel-reconfig")
        .unwrap()
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .args([
            "replay",
            bag.to_str().unwrap(),
            "--json",
            "--out",
            out.to_str().unwrap(),
        ])
        .output()
        .unwrap()
}

fn terrain_bag(path: &Path, n: u64, garbage_every: Option<u64>) {
    let mut w = BagWriter::create(path, WriterOptions::default()).unwrap();
    let t = w
        .add_topic_for::<TerrainClass>("/terrain_class", &[QosProfile::reliable(10)])
        .unwrap();
    for i in 0..n {
        let ns = 1_000_000_000 + i * 100_000_000;
        if garbage_every.is_some_and(|g| i % g == 3) {
            w.write_raw(t, ns, &[0, 1, 0, 0, 0xff, 0xff, 0xff, 0x7f])
                .unwrap();
        } else {
            let m = TerrainClass {
                header: Header::at(ns, "base_link"),
                soil: "dry_sand".into(),
                confidence: 0.9,
                ..Default::default()
            };
            w.write(t, ns, &m).unwrap();
        }
    }
    w.finish().unwrap();
}

fn assert_clean_failure(o: &std::process::Output, out: &Path, names: &str) {
    assert_eq!(o.status.code(), Some(1));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains(names), "stderr {err}");
    assert!(!err.contains("panicked"), "{err}");
    assert!(!out.exists(), "a failed replay left an output bag");
    // No temporary files left behind either.
    let left: Vec<_> = std::fs::read_dir(out.parent().unwrap())
        .unwrap()
        .flatten()
        .filter(|e| e.file_name().to_string_lossy().contains(".part"))
        .collect();
    assert!(left.is_empty());
}

#[test]
fn missing_file_is_an_error_naming_it() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("o").join("out.mcap");
    std::fs::create_dir_all(out.parent().unwrap()).unwrap();
    let o = run(&dir.path().join("nope.mcap"), &out);
    assert_clean_failure(&o, &out, "nope.mcap");
}

#[test]
fn truncated_and_corrupt_bags_fail_without_output() {
    let dir = tempfile::tempdir().unwrap();
    let good = dir.path().join("good.mcap");
    terrain_bag(&good, 200, None);
    let bytes = std::fs::read(&good).unwrap();
    let outdir = dir.path().join("o");
    std::fs::create_dir_all(&outdir).unwrap();
    let out = outdir.join("out.mcap");

    let cut = dir.path().join("truncated.mcap");
    std::fs::write(&cut, &bytes[..bytes.len() / 2]).unwrap();
    assert_clean_failure(&run(&cut, &out), &out, "truncated.mcap");

    // Flip bytes inside the first chunk's compressed records: the chunk CRC catches it.
    let mut bad = bytes.clone();
    for b in &mut bad[200..260] {
        *b ^= 0x5a;
    }
    let corrupt = dir.path().join("corrupt.mcap");
    std::fs::write(&corrupt, &bad).unwrap();
    assert_clean_failure(&run(&corrupt, &out), &out, "corrupt.mcap");

    let empty = dir.path().join("zero.mcap");
    std::fs::write(&empty, b"").unwrap();
    assert_clean_failure(&run(&empty, &out), &out, "zero.mcap");
}

#[test]
fn undecodable_messages_are_a_channel_warning() {
    let dir = tempfile::tempdir().unwrap();
    let bag = dir.path().join("garbage.mcap");
    terrain_bag(&bag, 50, Some(10));
    let out = dir.path().join("out.mcap");
    let o = run(&bag, &out);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let r: Value = serde_json::from_slice(&o.stdout).unwrap();
    let ch = r["channels"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["topic"] == "/terrain_class")
        .unwrap();
    // i % 10 == 3 for i in 0..50: 5 garbage messages, all passed through raw.
    assert_eq!(ch["undecodable"].as_u64(), Some(5));
    assert_eq!(ch["messages"].as_u64(), Some(50));
    assert_eq!(r["terrain_messages"].as_u64(), Some(45));
    assert!(
        ch["warning"].as_str().unwrap().contains("TerrainClass"),
        "{ch}"
    );
    assert!(out.exists());
}

#[test]
fn empty_bag_and_foreign_schema_are_warnings() {
    let dir = tempfile::tempdir().unwrap();
    let bag = dir.path().join("empty.mcap");
    let mut w = BagWriter::create(&bag, WriterOptions::default()).unwrap();
    // A terrain topic carrying another type: not used, warned about.
    w.add_topic("/terrain_class", "other_pkg/msg/Thing", "int32 x\n", &[])
        .unwrap();
    w.finish().unwrap();
    let out = dir.path().join("out.mcap");
    let o = run(&bag, &out);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let r: Value = serde_json::from_slice(&o.stdout).unwrap();
    let warnings: Vec<String> = serde_json::from_value(r["warnings"].clone()).unwrap();
    assert!(
        warnings.iter().any(|w| w.contains("no messages")),
        "{warnings:?}"
    );
    assert!(
        warnings
            .iter()
            .any(|w| w.contains(TerrainClass::ros_type()) && w.contains("other_pkg/msg/Thing")),
        "{warnings:?}"
    );
    assert_eq!(r["terrain_topic_found"], false);
}

/// A non-ROS channel (JSON, no schema) next to a good terrain channel: warned about and
/// skipped, while the terrain channel is replayed and passed through.
#[test]
fn non_ros_channel_is_skipped_with_a_warning() {
    use std::collections::BTreeMap;
    let dir = tempfile::tempdir().unwrap();
    let bag = dir.path().join("mixed.mcap");
    let mut w = mcap::WriteOptions::new()
        .profile("ros2")
        .create(std::io::BufWriter::new(
            std::fs::File::create(&bag).unwrap(),
        ))
        .unwrap();
    let json = w
        .add_channel(0, "/json_log", "json", &BTreeMap::new())
        .unwrap();
    let schema = w
        .add_schema(
            TerrainClass::ros_type(),
            "ros2msg",
            TerrainClass::schema_text().as_bytes(),
        )
        .unwrap();
    let tc = w
        .add_channel(schema, "/terrain_class", "cdr", &BTreeMap::new())
        .unwrap();
    for i in 0..30u64 {
        let ns = 1_000_000_000 + i * 100_000_000;
        let header = |ch: u16| mcap::records::MessageHeader {
            channel_id: ch,
            sequence: i as u32,
            log_time: ns,
            publish_time: ns,
        };
        w.write_to_known_channel(&header(json), br#"{"a":1}"#)
            .unwrap();
        let m = TerrainClass {
            header: Header::at(ns, "base_link"),
            soil: "dry_sand".into(),
            confidence: 0.9,
            ..Default::default()
        };
        let data = wheel_reconfig::msgs::encode_payload(&m).unwrap();
        w.write_to_known_channel(&header(tc), &data).unwrap();
    }
    w.finish().unwrap();
    drop(w);
    let out = dir.path().join("out.mcap");
    let o = run(&bag, &out);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let r: Value = serde_json::from_slice(&o.stdout).unwrap();
    let ch = |t: &str| {
        r["channels"]
            .as_array()
            .unwrap()
            .iter()
            .find(|c| c["topic"] == t)
            .unwrap()
            .clone()
    };
    let j = ch("/json_log");
    assert_eq!(j["passed_through"], false);
    assert_eq!(j["messages"].as_u64(), Some(30));
    assert!(j["warning"].as_str().unwrap().contains("skipped"), "{j}");
    assert_eq!(ch("/terrain_class")["passed_through"], true);
    assert_eq!(r["terrain_messages"].as_u64(), Some(30));
    assert_eq!(r["reconfiguration_count"].as_u64(), Some(1));
}
