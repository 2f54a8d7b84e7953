//! `record --all` against a real ROS 2 middleware (Python Cyclone DDS, loopback): payloads in
//! the bag are byte for byte what the publisher serialized, each topic's QoS is what its
//! publisher offered (not the recorder's reader), and a type known only from a `--msg-dir`
//! gets a schema that mcap-ros2-support and rosbags decode.

mod common;

use std::path::Path;
use std::process::Command;
use std::time::Duration;

use common::peer::{require_cyclonedds, run_python_peer, Proc};
use serde_json::Value;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

fn python_json(script: &str, args: &[&str]) -> Value {
    let out = Command::new("python3")
        .arg(Path::new(ROOT).join("tests/py").join(script))
        .args(args)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{script}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

fn write_probe_package(dir: &Path) {
    let msg = dir.join("probe_msgs/msg");
    std::fs::create_dir_all(&msg).unwrap();
    std::fs::write(
        dir.join("probe_msgs/package.xml"),
        "<package format=\"3\"><name>probe_msgs</name></package>\n",
    )
    .unwrap();
    std::fs::write(
        msg.join("Probe.msg"),
        "# A probe for the recorder\nstd_msgs/Header header\nInner inner\nInner[] more\nfloat64 value\nstring label\n",
    )
    .unwrap();
    std::fs::write(msg.join("Inner.msg"), "int32 a\nfloat32[3] b # fixed\n").unwrap();
}

/// The one profile of a topic's `offered_qos_profiles` YAML.
fn profile(qos: &str) -> serde_yaml::Value {
    let v: serde_yaml::Value = serde_yaml::from_str(qos).unwrap();
    let list = v.as_sequence().unwrap_or_else(|| panic!("{qos}"));
    assert_eq!(list.len(), 1, "{qos}");
    list[0].clone()
}

fn dur(p: &serde_yaml::Value, key: &str) -> (i64, u64) {
    (
        p[key]["sec"].as_i64().unwrap(),
        p[key]["nsec"].as_u64().unwrap(),
    )
}

fn hex(s: &str) -> Vec<u8> {
    (0..s.len())
        .step_by(2)
        .map(|i| u8::from_str_radix(&s[i..i + 2], 16).unwrap())
        .collect()
}

/// `got` is `sent` (header + body) plus at most 3 zero bytes of RTPS padding that make the
/// body a multiple of 4.
fn as_received(sent: &[u8], got: &[u8]) -> bool {
    got.len() >= sent.len()
        && got[..sent.len()] == *sent
        && got[sent.len()..].iter().all(|b| *b == 0)
        && got.len() - sent.len() < 4
        && (got.len() - 4).is_multiple_of(4)
}

#[test]
fn record_all_stores_payloads_as_sent_with_the_publishers_qos() {
    require_cyclonedds();
    let dom = common::domain::domain();
    let dir = tempfile::tempdir().unwrap();
    write_probe_package(&dir.path().join("msgs"));
    let bag = dir.path().join("rec");
    let log = dir.path().join("record.log");
    let rec = Command::new(env!("CARGO_BIN_EXE_wheel-reconfig"))
        .args(["record", "--all", "--json", "--out"])
        .arg(&bag)
        .arg("--msg-dir")
        .arg(dir.path().join("msgs"))
        .env("ROS_DOMAIN_ID", dom.id.to_string())
        .env("RUST_LOG", "info,rustdds=off")
        .stdout(std::fs::File::create(dir.path().join("record.json")).unwrap())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let mut rec = Proc(rec, log.clone());
    // (Woken by each line the recorder logs, not by polling its file.)
    let rec_log = common::peer::StderrLog::tee(&mut rec.0, &log);
    rec_log.wait_for("recording", Duration::from_secs(20));
    let dom_s = dom.id.to_string();
    let peer = run_python_peer(
        "record_peer.py",
        &[&dom_s],
        &[],
        Duration::from_secs(40),
        |_| {},
    );
    for t in ["/rec/latched", "/rec/best_effort", "/rec/probe"] {
        assert!(peer["matched"][t].as_u64().unwrap() >= 1, "{peer}");
    }
    assert!(Command::new("kill")
        .args(["-INT", &rec.0.id().to_string()])
        .status()
        .unwrap()
        .success());
    let status = common::peer::wait_exit(&mut rec.0, Duration::from_secs(20))
        .expect("record did not stop within 20 s of SIGINT");
    assert!(
        rec_log.wait_closed(Duration::from_secs(10)),
        "record's stderr stayed open"
    );
    assert!(
        status.success(),
        "{}",
        std::fs::read_to_string(&log).unwrap_or_default()
    );

    let got = python_json("record_check.py", &[bag.to_str().unwrap()]);
    let mcap = &got["mcap"];
    // Byte for byte, encapsulation header included, as the RTPS payload arrived: Cyclone pads
    // the body to a multiple of 4 (zeros, counted in the header's option bits, which RustDDS
    // does not pass on, so they are stored as 0).
    for t in ["/rec/latched", "/rec/best_effort", "/rec/probe"] {
        let got = mcap[t]["payloads"].as_array().unwrap();
        let sent = peer["sent"][t].as_array().unwrap();
        assert!(!got.is_empty(), "{t}: nothing recorded");
        for g in got {
            let g = hex(g.as_str().unwrap());
            let s = sent
                .iter()
                .map(|s| hex(s.as_str().unwrap()))
                .find(|s| as_received(s, &g))
                .unwrap_or_else(|| panic!("{t}: {g:02x?} is none of the sent {sent:?}"));
            assert_eq!(&g[..4], &s[..4], "{t}: header");
        }
    }
    assert_eq!(
        mcap["/rec/latched"]["payloads"].as_array().unwrap().len(),
        1
    );
    assert_eq!(mcap["/rec/probe"]["payloads"].as_array().unwrap().len(), 1);
    // Offered QoS of each publisher.
    let l = profile(mcap["/rec/latched"]["qos"].as_str().unwrap());
    assert_eq!(l["reliability"], 1);
    assert_eq!(l["durability"], 1);
    assert_eq!(dur(&l, "deadline"), (2, 500_000_000));
    assert_eq!(dur(&l, "lifespan"), (7, 0));
    assert_eq!(l["liveliness"], 1);
    assert_eq!(dur(&l, "liveliness_lease_duration"), (4, 0));
    // Discovery carries no history: unknown, as rosbag2 records remote publishers.
    assert_eq!(
        (l["history"].as_u64(), l["depth"].as_u64()),
        (Some(3), Some(0))
    );
    let b = profile(mcap["/rec/best_effort"]["qos"].as_str().unwrap());
    assert_eq!(
        (b["reliability"].as_u64(), b["durability"].as_u64()),
        (Some(2), Some(2))
    );
    assert_eq!(dur(&b, "deadline"), (9_223_372_036, 854_775_807));

    // The --msg-dir type: schema text as rosbag2 writes it, decoded by both readers.
    assert_eq!(mcap["/rec/probe"]["type"], "probe_msgs/msg/Probe");
    assert_eq!(mcap["/rec/probe"]["schema_encoding"], "ros2msg");
    let d = &mcap["/rec/probe"]["decoded"][0];
    assert_eq!(d["inner"]["a"], -7);
    assert_eq!(d["inner"]["b"], serde_json::json!([1.5, 2.5, 3.5]));
    assert_eq!(d["more"][1]["b"], serde_json::json!([3.0, 4.0, 5.0]));
    assert_eq!(d["header"]["frame_id"], "probe");
    assert_eq!(
        (d["value"].as_f64(), d["label"].as_str()),
        (Some(6.25), Some("hello"))
    );
    let rb = &got["rosbags"]["/rec/probe"];
    assert_eq!(rb["count"], 1);
    assert_eq!(rb["decoded"][0]["label"], "hello");
    assert_eq!(rb["decoded"][0]["more"][0]["a"], 1);
    // metadata.yaml (version 9) carries the publishers' QoS with string enums.
    let meta = std::fs::read_to_string(bag.join("metadata.yaml")).unwrap();
    assert!(meta.contains("version: 9"), "{meta}");
    assert!(meta.contains("durability: transient_local"), "{meta}");
    assert!(meta.contains("reliability: best_effort"), "{meta}");
    let rj: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("record.json")).unwrap())
            .unwrap();
    assert_eq!(rj["messages"]["/rec/probe"], 1, "{rj}");
}
