//! The node's `motor.*` parameters default to the motor of the table's rover (the table
//! embeds its rover), not to the small built-in rover's: `node --check` with the Curiosity-scale
//! table reports that rover's motor, read here straight from its rover file; `-p` and a
//! parameter file still override, one parameter at a time.

use assert_cmd::Command;
use serde_json::Value;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");
const MOTOR: [&str; 5] = [
    "voltage_v",
    "stall_torque_nm",
    "no_load_speed_rpm",
    "stall_current_a",
    "no_load_current_a",
];

fn check(args: &[&str]) -> Value {
    let out = Command::cargo_bin("wheel-reconfig")
        .unwrap()
        .env_remove("ROS_DOMAIN_ID")
        .current_dir(ROOT)
        .args(["node", "--check", "--json"])
        .args(args)
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    serde_json::from_slice(&out).unwrap()
}

/// The `motor:` section of a rover file, by serde_yaml (not through the rover code).
fn rover_motor(file: &str) -> serde_yaml::Value {
    let text = std::fs::read_to_string(format!("{ROOT}/{file}")).unwrap();
    let doc: serde_yaml::Value = serde_yaml::from_str(&text).unwrap();
    doc["motor"].clone()
}

fn param(v: &Value, name: &str) -> f64 {
    v["parameters"][format!("motor.{name}")]
        .as_f64()
        .unwrap_or_else(|| panic!("motor.{name} in {v}"))
}

const CURIOSITY_TABLE: &str = "table_file:=config/rovers/curiosity_scale_table.yaml";

#[test]
fn motor_parameters_come_from_the_tables_rover() {
    let v = check(&["--ros-args", "-p", CURIOSITY_TABLE]);
    let m = rover_motor("config/rovers/curiosity_scale.yaml");
    for n in MOTOR {
        assert_eq!(param(&v, n), m[n].as_f64().unwrap(), "motor.{n}");
    }
    assert_eq!(v["parameters"]["motor.law"], m["law"].as_str().unwrap());
    // Not the built-in rover's: the test tells the two apart.
    assert_eq!(param(&v, "stall_torque_nm"), 1172.0);
    assert_eq!(v["motor_stall_torque_nm"], 1172.0);
    // The shipped table's rover is the built-in one.
    let d = check(&[]);
    let b = rover_motor("config/rover.yaml");
    for n in MOTOR {
        assert_eq!(param(&d, n), b[n].as_f64().unwrap_or(0.0), "motor.{n}");
    }
}

#[test]
fn p_and_parameter_files_override_one_motor_parameter_each() {
    let v = check(&[
        "--ros-args",
        "-p",
        CURIOSITY_TABLE,
        "-p",
        "motor.stall_torque_nm:=900.0",
    ]);
    let m = rover_motor("config/rovers/curiosity_scale.yaml");
    assert_eq!(param(&v, "stall_torque_nm"), 900.0);
    assert_eq!(
        param(&v, "stall_current_a"),
        m["stall_current_a"].as_f64().unwrap()
    );
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("params.yaml");
    std::fs::write(
        &f,
        "wheel_reconfig:\n  ros__parameters:\n    motor.voltage_v: 48.0\n",
    )
    .unwrap();
    let v = check(&[
        "--params-file",
        f.to_str().unwrap(),
        "--ros-args",
        "-p",
        CURIOSITY_TABLE,
    ]);
    assert_eq!(param(&v, "voltage_v"), 48.0);
    assert_eq!(param(&v, "stall_torque_nm"), 1172.0);
}
