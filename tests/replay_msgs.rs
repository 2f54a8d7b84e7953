//! PlantState (added for the replay) byte for byte against the Python `rosbags` CDR encoder
//! built from our `.msg` files (the msgbag helper's `tests/py/cdr_compare.py`), both ways.

mod cli_support;

use wheel_reconfig::msgs::*;

fn sample() -> PlantState {
    PlantState {
        header: Header::at(1_700_000_000_123_456_789, "base_link"),
        time_s: 12.5,
        pivot_b_x_m: 1.25,
        pivot_b_y_m: 0.5,
        cg_x_m: 1.0,
        cg_y_m: -0.25,
        pitch_deg: 3.5,
        bogie_deg: -1.5,
        radius_m: 0.145,
        width_m: 0.205,
        actuator_status: 1,
        power_w: 42.0,
        energy_j: 1e3,
        distance_m: 2.0,
        wheel_name: vec!["rear".into(), "middle".into(), "front".into()],
        wheel_x_m: vec![0.1, 0.6, 1.1],
        wheel_y_m: vec![0.15, 0.16, 0.17],
        ground_y_m: vec![0.0, 0.01, 0.02],
        sinkage_m: vec![0.01, 0.02, 0.03],
        slip: vec![0.1, 0.2, 0.3],
        drawbar_pull_n: vec![1.0, -2.0, 3.0],
        normal_force_n: vec![70.0, 80.0, 90.0],
        motor_torque_nm: vec![1.5, 2.5, 3.5],
        motor_power_w: vec![10.0, 12.0, 14.0],
        egp_pa: vec![3000.0, 3100.0, 3200.0],
        duty_cycle: vec![50.0, 55.0, -60.0],
    }
}

#[test]
fn plant_state_matches_rosbags_byte_for_byte() {
    let samples = [sample(), PlantState::default()];
    let input: Vec<serde_json::Value> = samples
        .iter()
        .map(|s| serde_json::json!({"type": PlantState::ros_type(), "value": s}))
        .collect();
    let payloads = cli_support::rosbags_encode(&input);
    for (s, bytes) in samples.iter().zip(payloads) {
        assert_eq!(encode_payload(s).unwrap(), bytes);
        assert_eq!(&decode_payload::<PlantState>(&bytes).unwrap(), s);
    }
    assert_eq!(PlantState::ros_type(), "wheel_reconfig_msgs/msg/PlantState");
    assert!(PlantState::schema_text().contains("MSG: std_msgs/Header"));
    let cmake = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/msg/CMakeLists.txt"))
        .unwrap();
    assert!(cmake.contains("\"msg/PlantState.msg\""));
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/msg/msg/PlantState.msg"
    ))
    .unwrap();
    let first = text
        .lines()
        .map(|l| l.split('#').next().unwrap().trim())
        .find(|l| !l.is_empty())
        .unwrap();
    assert_eq!(first, "std_msgs/Header header");
}
