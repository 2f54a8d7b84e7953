//! The picture messages (visualization_msgs/MarkerArray, tf2_msgs/TFMessage) as the scene
//! builds them: CDR byte for byte against the Python `rosbags` encoder with its own ROS 2
//! Jazzy definitions, and a bag of them decoded by `mcap-ros2-support` and `rosbags` from the
//! schemas we write.

use std::io::Write;
use std::path::Path;
use std::process::{Command, Stdio};

use serde_json::Value;
use wheel_reconfig::bag::{BagWriter, QosProfile, WriterOptions};
use wheel_reconfig::msgs::visualization::{MarkerArray, TFMessage};
use wheel_reconfig::msgs::{encode_payload, PlantState, RosMessage};
use wheel_reconfig::viz::scene::{markers, transforms, SceneConfig};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

fn state() -> PlantState {
    PlantState {
        pivot_b_x_m: 0.52,
        pivot_b_y_m: 0.41,
        cg_x_m: 0.66,
        cg_y_m: 0.58,
        pitch_deg: -4.0,
        radius_m: 0.145,
        width_m: 0.205,
        wheel_name: vec!["rear".into(), "middle".into(), "front".into()],
        wheel_x_m: vec![0.15, 0.85, 1.4],
        wheel_y_m: vec![0.145, 0.145, 0.2],
        slip: vec![0.05, 0.1, 0.3],
        ..PlantState::default()
    }
}

fn scene() -> (MarkerArray, TFMessage) {
    let cfg = SceneConfig::default();
    let ground = [[0.0, 0.0], [1.0, 0.0], [1.2, 0.06], [2.0, 0.06]];
    (
        markers(
            &state(),
            &ground,
            Some([0.9, 0.62]),
            1_700_000_000_123_456_789,
            &cfg,
        ),
        transforms(&state(), 1_700_000_000_123_456_789, &cfg),
    )
}

#[test]
fn scene_messages_encode_like_rosbags_jazzy() {
    let (m, tf) = scene();
    let input = serde_json::json!([
        {"type": MarkerArray::ros_type(), "value": serde_json::to_value(&m).unwrap()},
        {"type": TFMessage::ros_type(), "value": serde_json::to_value(&tf).unwrap()},
    ]);
    let mut child = Command::new("python3")
        .arg(Path::new(ROOT).join("tests/py/cdr_compare.py"))
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    child
        .stdin
        .take()
        .unwrap()
        .write_all(input.to_string().as_bytes())
        .unwrap();
    let out = child.wait_with_output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let got: Vec<Value> = serde_json::from_slice(&out.stdout).unwrap();
    let hex = |b: Vec<u8>| b.iter().map(|x| format!("{x:02x}")).collect::<String>();
    assert_eq!(
        got[0]["hex"],
        hex(encode_payload(&m).unwrap()),
        "MarkerArray"
    );
    assert_eq!(
        got[1]["hex"],
        hex(encode_payload(&tf).unwrap()),
        "TFMessage"
    );
}

#[test]
fn a_bag_of_them_decodes_with_mcap_ros2_and_rosbags() {
    let (m, tf) = scene();
    let dir = tempfile::tempdir().unwrap();
    let folder = dir.path().join("viz");
    let mut w = BagWriter::create_folder(&folder, WriterOptions::default()).unwrap();
    let q = [QosProfile::reliable(10)];
    let mid = w
        .add_topic_for::<MarkerArray>("/replay/markers", &q)
        .unwrap();
    let tid = w.add_topic_for::<TFMessage>("/tf", &q).unwrap();
    w.write(mid, 10, &m).unwrap();
    w.write(tid, 10, &tf).unwrap();
    w.finish().unwrap();
    let out = Command::new("python3")
        .arg(Path::new(ROOT).join("tests/py/record_check.py"))
        .arg(&folder)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let got: Value = serde_json::from_slice(&out.stdout).unwrap();
    for reader in ["mcap", "rosbags"] {
        let ms = &got[reader]["/replay/markers"]["decoded"][0]["markers"];
        let wheels: Vec<&Value> = ms
            .as_array()
            .unwrap()
            .iter()
            .filter(|x| x["ns"] == "wheels")
            .collect();
        assert_eq!(wheels.len(), 6, "{reader}");
        for w in wheels {
            assert_eq!(w["type"], 3);
            assert!((w["scale"]["x"].as_f64().unwrap() - 0.29).abs() < 1e-12);
            assert!((w["scale"]["z"].as_f64().unwrap() - 0.205).abs() < 1e-12);
        }
        let t = &got[reader]["/tf"]["decoded"][0]["transforms"];
        assert_eq!(t[0]["child_frame_id"], "base_link", "{reader}");
        assert_eq!(t[0]["header"]["frame_id"], "odom");
        assert_eq!(t.as_array().unwrap().len(), 7);
    }
    assert_eq!(
        got["mcap"]["/replay/markers"]["type"],
        "visualization_msgs/msg/MarkerArray"
    );
}
