//! `wheel-reconfig node --check`: ROS parameter files, `--ros-args` and `ROS_DOMAIN_ID`
//! resolve as ROS 2 does; every bad parameter stops the node with its name in the error.

use assert_cmd::Command;
use serde_json::Value;

fn node() -> Command {
    let mut c = Command::cargo_bin("wheel-reconfig").unwrap();
    c.env_remove("ROS_DOMAIN_ID");
    c.args(["node", "--check", "--json"]);
    c
}

fn resolved(args: &[&str], domain: Option<&str>) -> Value {
    let mut c = node();
    if let Some(d) = domain {
        c.env("ROS_DOMAIN_ID", d);
    }
    let out = c.args(args).assert().success().get_output().stdout.clone();
    serde_json::from_slice(&out).unwrap()
}

fn warnings(v: &Value) -> Vec<String> {
    v["warnings"]
        .as_array()
        .unwrap()
        .iter()
        .map(|w| w.as_str().unwrap().to_string())
        .collect()
}

fn fails(args: &[&str], domain: Option<&str>) -> String {
    let mut c = node();
    if let Some(d) = domain {
        c.env("ROS_DOMAIN_ID", d);
    }
    let out = c.args(args).assert().failure().get_output().stderr.clone();
    String::from_utf8(out).unwrap()
}

#[test]
fn root_namespace_gives_single_slash_dds_names() {
    let v = resolved(&[], None);
    assert_eq!(v["topics"]["terrain_class"], "/terrain_class");
    assert_eq!(v["dds_topics"]["terrain_class"], "rt/terrain_class");
    assert_eq!(v["topics"]["diagnostics"], "/diagnostics");
    assert_eq!(v["domain_id"], 0);
}

#[test]
fn ros_args_namespace_node_remap_and_params() {
    let v = resolved(
        &[
            "--ros-args",
            "-r",
            "__ns:=/rover",
            "-r",
            "__node:=wr",
            "-r",
            "terrain_class:=perception/terrain",
            "-r",
            "wheel_state:=/hw/wheels",
            "-p",
            "dwell_time_s:=2.5",
            "-p",
            "wheel_names:=[a, b]",
            "-p",
            "qos.wheel_state:=sensor_data",
        ],
        Some("42"),
    );
    assert_eq!(v["node"], "wr");
    assert_eq!(v["namespace"], "/rover");
    assert_eq!(v["domain_id"], 42);
    assert_eq!(v["topics"]["terrain_class"], "/rover/perception/terrain");
    assert_eq!(v["topics"]["wheel_state"], "/hw/wheels");
    assert_eq!(v["topics"]["wheel_reconfig"], "/rover/wheel_reconfig");
    assert_eq!(v["dds_topics"]["wheel_reconfig"], "rt/rover/wheel_reconfig");
    assert_eq!(v["dwell_time_s"], 2.5);
    assert_eq!(v["wheel_names"], serde_json::json!(["a", "b"]));
    assert_eq!(v["qos"]["wheel_state"], "sensor_data");
}

#[test]
fn params_file_then_command_line_overrides() {
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("p.yaml");
    std::fs::write(
        &f,
        "/**:\n  ros__parameters:\n    dwell_time_s: 3.0\n    pi:\n      kp: 7.5\n",
    )
    .unwrap();
    let fs = f.to_str().unwrap();
    let v = resolved(&["--ros-args", "--params-file", fs], None);
    assert_eq!(v["dwell_time_s"], 3.0);
    assert_eq!(v["pi_kp"], 7.5);
    let v = resolved(
        &["--ros-args", "--params-file", fs, "-p", "dwell_time_s:=0.5"],
        None,
    );
    assert_eq!(v["dwell_time_s"], 0.5);
    // The shipped file is complete and valid.
    let shipped = concat!(env!("CARGO_MANIFEST_DIR"), "/config/node.yaml");
    let v = resolved(&["--params-file", shipped], None);
    assert_eq!(v["dwell_time_s"], 1.0);
}

#[test]
fn undeclared_name_in_a_params_file_is_a_warning_naming_file_and_line() {
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("p.yaml");
    std::fs::write(
        &f,
        "wheel_reconfig:\n  ros__parameters:\n    dwell_time_s: 1.5\n    hysterisis: 0.2\n",
    )
    .unwrap();
    let v = resolved(&["--params-file", f.to_str().unwrap()], None);
    assert_eq!(v["dwell_time_s"], 1.5);
    assert_eq!(v["hysteresis"], 0.1);
    let w = warnings(&v);
    assert!(
        w.iter()
            .any(|w| w.contains("'hysterisis' is not a parameter") && w.contains("p.yaml:4")),
        "{w:?}"
    );
}

#[test]
fn bad_values_and_domain_ids_are_errors() {
    let e = fails(&["--ros-args", "-p", "dwell_time_s:=soon"], None);
    assert!(
        e.contains("'dwell_time_s'") && e.contains("expected double"),
        "{e}"
    );
    let e = fails(&["--ros-args", "-p", "confidence_threshold:=1.5"], None);
    assert!(e.contains("confidence_threshold"), "{e}");
    let e = fails(&["--ros-args", "-p", "stale_action:=panic"], None);
    assert!(e.contains("stale_action"), "{e}");
    let e = fails(&["--ros-args", "-p", "pi.kp:=-1"], None);
    assert!(e.contains("pi.kp"), "{e}");
    let e = fails(&[], Some("300"));
    assert!(e.contains("ROS_DOMAIN_ID"), "{e}");
    let e = fails(&["--ros-args", "-r", "__ns:=/bad//ns"], None);
    assert!(e.contains("namespace"), "{e}");
    let e = fails(&["--ros-args", "--log-level", "loud"], None);
    assert!(
        e.contains("--log-level") && e.contains("unknown level"),
        "{e}"
    );
    let e = fails(&["--ros-args", "--frobnicate"], None);
    assert!(e.contains("unsupported ROS argument '--frobnicate'"), "{e}");
    // A declared name with a bad value in a file stops the node, naming file and line.
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("p.yaml");
    std::fs::write(&f, "/**:\n  ros__parameters:\n    hysteresis: 0.9\n").unwrap();
    let e = fails(&["--params-file", f.to_str().unwrap()], None);
    assert!(
        e.contains("p.yaml:3") && e.contains("hysteresis") && e.contains("from 0 to 0.5"),
        "{e}"
    );
    let e = fails(&["--ros-args", "--log-level"], None);
    assert!(e.contains("--log-level"), "{e}");
}
