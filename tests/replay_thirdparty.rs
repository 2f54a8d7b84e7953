//! The real third-party bags in ../shared/bags: replay exits 0, says that no terrain topic
//! was found and passes every channel through (counts checked with the Python `mcap` reader
//! on input and output).

mod cli_support;

use assert_cmd::Command;
use serde_json::Value;

const BAGS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../shared/bags");

fn counts(mcap: &str) -> Value {
    let out = std::process::Command::new("python3")
        .arg(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/tests/py/bag_check.py"
        ))
        .args(["summary", mcap])
        .output()
        .unwrap();
    let s: Value = cli_support::json_stdout(&out, "bag_check.py summary");
    let mut c = serde_json::Map::new();
    for (t, v) in s["topics"].as_object().unwrap() {
        c.insert(t.clone(), v["count"].clone());
    }
    Value::Object(c)
}

#[test]
fn third_party_bags_report_no_terrain_and_pass_channels_through() {
    if cli_support::shared_bags().is_none() {
        return;
    }
    let cases = [
        ("rosbag2/talker", "rosbag2/talker/talker.mcap"),
        (
            "rosbag2/cdr_test/cdr_test_0.mcap",
            "rosbag2/cdr_test/cdr_test_0.mcap",
        ),
        (
            "rosbag2/rewriter_a/rewriter_a_0.mcap",
            "rosbag2/rewriter_a/rewriter_a_0.mcap",
        ),
        ("rosbags/test_bag_mcap.mcap", "rosbags/test_bag_mcap.mcap"),
    ];
    for (bag, file) in cases {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("out.mcap");
        let stdout = Command::cargo_bin("wheel-reconfig")
            .unwrap()
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .args([
                "replay",
                &format!("{BAGS}/{bag}"),
                "--json",
                "--out",
                out.to_str().unwrap(),
            ])
            .assert()
            .success()
            .get_output()
            .stdout
            .clone();
        let r: Value = serde_json::from_slice(&stdout).unwrap();
        assert_eq!(r["terrain_topic_found"], false, "{bag}");
        assert!(
            r["warnings"]
                .as_array()
                .unwrap()
                .iter()
                .any(|w| w.as_str().unwrap().contains("no terrain topic found")),
            "{bag}: {:?}",
            r["warnings"]
        );
        let input = counts(&format!("{BAGS}/{file}"));
        let output = counts(out.to_str().unwrap());
        assert_eq!(input, output, "{bag}: channel counts");
        assert!(!input.as_object().unwrap().is_empty());
        // Byte for byte: payloads, log and publish times, schemas.
        let o = std::process::Command::new("python3")
            .arg(concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/tests/py/replay_passthrough.py"
            ))
            .args([&format!("{BAGS}/{file}"), out.to_str().unwrap()])
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let p: Value = serde_json::from_slice(&o.stdout).unwrap();
        for (topic, v) in p.as_object().unwrap() {
            assert_eq!(v["identical"], true, "{bag} {topic}: {v}");
            assert_eq!(v["schema_same"], true, "{bag} {topic}: {v}");
        }
    }
}
