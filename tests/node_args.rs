//! rcl's argument forms and launch-style parameter files as `wheel-reconfig node --check`
//! resolves them (what a `ros2 launch` or `ros2 run` command line gives the node), and the
//! node running from any directory on its built-in table.

use assert_cmd::Command;
use serde_json::Value;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

fn bin() -> Command {
    let mut c = Command::cargo_bin("wheel-reconfig").unwrap();
    c.env_remove("ROS_DOMAIN_ID");
    c
}

/// `node ARGS` must succeed; its JSON.
fn check(args: &[&str]) -> Value {
    let out = bin()
        .arg("node")
        .args(args)
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    serde_json::from_slice(&out).unwrap_or_else(|e| {
        panic!("{e}: {}", String::from_utf8_lossy(&out));
    })
}

fn fails(args: &[&str]) -> String {
    let out = bin()
        .arg("node")
        .args(args)
        .assert()
        .failure()
        .get_output()
        .stderr
        .clone();
    String::from_utf8(out).unwrap()
}

fn warnings(v: &Value) -> Vec<String> {
    v["warnings"]
        .as_array()
        .unwrap()
        .iter()
        .map(|w| w.as_str().unwrap().to_string())
        .collect()
}

fn file(dir: &tempfile::TempDir, name: &str, text: &str) -> String {
    let p = dir.path().join(name);
    std::fs::write(&p, text).unwrap();
    p.to_str().unwrap().to_string()
}

#[test]
fn double_dash_closes_ros_args_and_our_flags_follow() {
    // `--check --json` after `--` are the program's: the node must not start.
    let v = check(&[
        "--ros-args",
        "-p",
        "dwell_time_s:=2.5",
        "--",
        "--check",
        "--json",
    ]);
    assert_eq!(v["dwell_time_s"], 2.5);
    // Several sections; later -p wins, flags between sections are ours.
    let v = check(&[
        "--ros-args",
        "-p",
        "dwell_time_s:=2.0",
        "--",
        "--check",
        "--ros-args",
        "-p",
        "hysteresis:=0.2",
        "-p",
        "dwell_time_s:=3.0",
        "--",
        "--json",
    ]);
    assert_eq!(v["dwell_time_s"], 3.0);
    assert_eq!(v["hysteresis"], 0.2);
    let e = fails(&["--ros-args", "-p", "dwell_time_s:=1", "--", "--chek"]);
    assert!(e.contains("--chek"), "{e}");
}

#[test]
fn node_targeted_rules_apply_only_to_the_named_node() {
    let v = check(&[
        "--check",
        "--json",
        "--ros-args",
        "-r",
        "other_node:__ns:=/foo",
        "-r",
        "other_node:__node:=renamed",
        "-r",
        "other_node:terrain_class:=/elsewhere",
        "-p",
        "other_node:dwell_time_s:=9.0",
        "-r",
        "wheel_reconfig:wheel_state:=/hw/wheels",
        "-p",
        "wheel_reconfig:hysteresis:=0.3",
    ]);
    assert_eq!(v["namespace"], "/");
    assert_eq!(v["node"], "wheel_reconfig");
    assert_eq!(v["topics"]["terrain_class"], "/terrain_class");
    assert_eq!(v["topics"]["wheel_state"], "/hw/wheels");
    assert_eq!(v["dwell_time_s"], 1.0);
    assert_eq!(v["hysteresis"], 0.3);
    let v = check(&[
        "--check",
        "--json",
        "--ros-args",
        "-r",
        "wheel_reconfig:__ns:=/rover",
    ]);
    assert_eq!(v["namespace"], "/rover");
    assert_eq!(v["topics"]["terrain_class"], "/rover/terrain_class");
}

#[test]
fn launch_style_params_file_with_other_nodes_and_sim_time() {
    let dir = tempfile::tempdir().unwrap();
    // What a launch file shares between nodes: a /** section with another node's
    // parameters and use_sim_time, an exact section, a nested-namespace section, another
    // node's section and one for this node's name in another namespace.
    let f = file(
        &dir,
        "launch.yaml",
        "/**:\n  ros__parameters:\n    use_sim_time: true\n    camera_rate: 30\n    dwell_time_s: 2.0\n\
         /**/wheel_reconfig:\n  ros__parameters:\n    hysteresis: 0.25\n\
         rover:\n  wheel_reconfig:\n    ros__parameters:\n      pi:\n        kp: 6.5\n\
         /rover/wheel_plant:\n  ros__parameters:\n    rate: 5.0\n\
         wheel_reconfig:\n  ros__parameters:\n    dwell_time_s: 99.0\n",
    );
    let v = check(&[
        "--check",
        "--json",
        "--ros-args",
        "-r",
        "__ns:=/rover",
        "--params-file",
        &f,
    ]);
    assert_eq!(v["use_sim_time"], true);
    assert_eq!(v["parameters"]["use_sim_time"], true);
    assert_eq!(
        v["dwell_time_s"], 2.0,
        "the root-namespace section must not apply"
    );
    assert_eq!(v["hysteresis"], 0.25);
    assert_eq!(v["pi_kp"], 6.5);
    let w = warnings(&v);
    assert!(
        w.iter()
            .any(|w| w.contains("'camera_rate' is not a parameter")),
        "{w:?}"
    );
    assert!(
        w.iter()
            .any(|w| w.contains("'/rover/wheel_plant' is for another node")),
        "{w:?}"
    );
    assert!(
        w.iter()
            .any(|w| w.contains("'/wheel_reconfig' is for another node")
                && w.contains("/rover/wheel_reconfig")),
        "{w:?}"
    );
    // A file with no section for this node is not an error.
    let g = file(
        &dir,
        "other.yaml",
        "camera:\n  ros__parameters:\n    rate: 30\n",
    );
    let v = check(&["--check", "--json", "--params-file", &g]);
    assert!(warnings(&v)
        .iter()
        .any(|w| w.contains("no section for this node")));
}

#[test]
fn sim_time_enclave_and_logging_arguments_are_accepted() {
    let v = check(&[
        "--check",
        "--json",
        "--ros-args",
        "-p",
        "use_sim_time:=true",
        "-e",
        "/rover/enclave",
        "--log-level",
        "DEBUG",
        "--log-level",
        "rcl:=warn",
        "--disable-rosout-logs",
        "--disable-stdout-logs",
    ]);
    assert_eq!(v["use_sim_time"], true);
    assert_eq!(v["enclave"], "/rover/enclave");
    assert_eq!(
        v["log_levels"],
        serde_json::json!([[null, "debug"], ["rcl", "warn"]])
    );
    assert_eq!(v["disable_rosout"], true);
    assert_eq!(v["disable_stdout"], true);
    assert!(warnings(&v)
        .iter()
        .any(|w| w.contains("/rover/enclave") && w.contains("security")));
    let e = fails(&["--check", "--ros-args", "-p", "use_sim_time:=maybe"]);
    assert!(
        e.contains("use_sim_time") && e.contains("expected bool"),
        "{e}"
    );
}

#[test]
fn runs_from_any_directory_on_the_built_in_table() {
    let dir = tempfile::tempdir().unwrap();
    let shipped: serde_yaml::Value = serde_yaml::from_str(
        &std::fs::read_to_string(format!("{ROOT}/config/lookup_table.yaml")).unwrap(),
    )
    .unwrap();
    let fp = shipped["fingerprint"].as_str().unwrap().to_string();
    let out = bin()
        .current_dir(dir.path())
        .args(["node", "--check", "--json", "--ros-args", "-p"])
        .arg(format!("table_fingerprint:={fp}"))
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let v: Value = serde_json::from_slice(&out).unwrap();
    assert_eq!(v["table"]["fingerprint"], fp.as_str());
    assert_eq!(v["table"]["origin"], "built-in config/lookup_table.yaml");
    assert_eq!(
        v["table"]["cells"].as_u64().unwrap() as usize,
        shipped["cells"].as_sequence().unwrap().len()
    );
}

#[test]
fn check_fails_where_the_node_would() {
    let e = fails(&["--check", "--ros-args", "-p", "table_fingerprint:=0123abcd"]);
    assert!(e.contains("fingerprint"), "{e}");
    let e = fails(&[
        "--check",
        "--ros-args",
        "-p",
        "table_file:=/nonexistent/table.yaml",
    ]);
    assert!(e.contains("/nonexistent/table.yaml"), "{e}");
    // The live node fails the same way before touching DDS.
    let e = fails(&["--ros-args", "-p", "table_file:=/nonexistent/table.yaml"]);
    assert!(e.contains("/nonexistent/table.yaml"), "{e}");
}
