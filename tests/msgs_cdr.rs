//! CDR of every message type, byte for byte against the Python `rosbags` encoder built from
//! our `.msg` files (standard types from rosbags' own ROS 2 Jazzy definitions), both ways;
//! malformed payloads give errors; validation names the field.

mod cli_support;

use wheel_reconfig::msgs::*;

/// Decodes a payload and says whether it equals the sample.
type DecodeCheck = Box<dyn Fn(&[u8]) -> Result<bool, CdrError>>;

struct Entry {
    ros_type: &'static str,
    value: serde_json::Value,
    rust: Vec<u8>,
    /// Decodes a payload as this entry's type and says whether it equals the sample.
    decodes_equal: DecodeCheck,
}

fn entry<T: RosMessage + 'static>(value: T) -> Entry {
    let rust = encode_payload(&value).unwrap();
    let json = serde_json::to_value(&value).unwrap();
    Entry {
        ros_type: T::ros_type(),
        value: json,
        rust,
        decodes_equal: Box::new(move |bytes| Ok(decode_payload::<T>(bytes)? == value)),
    }
}

fn header(frame: &str) -> Header {
    Header {
        stamp: Time {
            sec: 1_700_000_123,
            nanosec: 987_654_321,
        },
        frame_id: frame.into(),
    }
}

fn soil() -> SoilParameters {
    SoilParameters {
        header: header("map"),
        n: 1.1,
        kc: 0.9e3,
        kphi: 1523.4e3,
        cohesion_pa: 1040.0,
        friction_angle_deg: 28.0,
        shear_modulus_m: 0.025,
        unit_weight_n_m3: 15696.0,
    }
}

fn names(n: usize) -> Vec<String> {
    DEFAULT_WHEEL_NAMES[..n]
        .iter()
        .map(|s| s.to_string())
        .collect()
}

fn samples() -> Vec<Entry> {
    vec![
        entry(Time {
            sec: -5,
            nanosec: 7,
        }),
        entry(header("")),
        entry(header("base_link")),
        entry(Clock {
            clock: Time {
                sec: 42,
                nanosec: 1,
            },
        }),
        entry(KeyValue {
            key: "rejected_messages".into(),
            value: "3".into(),
        }),
        entry(DiagnosticStatus {
            level: DiagnosticStatus::WARN,
            name: "wheel_reconfig: input".into(),
            message: "NaN in WheelState.radius_m[2]".into(),
            hardware_id: "rover".into(),
            values: vec![
                KeyValue {
                    key: "a".into(),
                    value: "".into(),
                },
                KeyValue {
                    key: "bc".into(),
                    value: "def".into(),
                },
            ],
        }),
        entry(DiagnosticArray {
            header: header("x"),
            status: vec![
                DiagnosticStatus::default(),
                DiagnosticStatus {
                    level: DiagnosticStatus::STALE,
                    name: "n".into(),
                    ..Default::default()
                },
            ],
        }),
        entry(soil()),
        entry(TerrainClass {
            header: header("odom"),
            soil: "dry_sand".into(),
            confidence: 0.85,
            slope_deg: -12.5,
            obstacle_height_m: 0.07,
            has_soil_parameters: true,
            soil_parameters: soil(),
        }),
        entry(TerrainClass {
            soil: "unknown".into(),
            confidence: 0.0,
            ..Default::default()
        }),
        entry(WheelState {
            header: header("base_link"),
            name: names(6),
            radius_m: vec![0.1, 0.11, 0.12, 0.13, 0.14, 0.15],
            width_m: vec![0.05, 0.06, 0.07, 0.08, 0.09, 0.1],
            angular_velocity_rad_s: vec![1.0, -1.0, 2.5, 0.0, 3.25, 1e-9],
            motor_current_a: vec![0.5; 6],
            duty_cycle: vec![50.0, -50.0, 100.0, -100.0, 0.0, 12.5],
            actuator_status: vec![0, 1, 2, 0, 1, 2],
        }),
        entry(WheelState {
            name: names(1),
            radius_m: vec![0.2],
            actuator_status: vec![WheelState::FAULT],
            ..Default::default()
        }),
        entry(WheelReconfig {
            header: header("base_link"),
            name: names(6),
            radius_m: vec![0.125; 6],
            width_m: vec![0.075; 6],
            source: WheelReconfig::SIMULATED,
            terrain_key: "dry_sand/slope=10".into(),
            expected_slip: 0.12,
            expected_power_w: 35.5,
            expected_egp_pa: 8123.0,
            reason: "table miss: simulated".into(),
        }),
        entry(WheelReconfig {
            source: WheelReconfig::HOLD,
            ..Default::default()
        }),
        entry(PwmSetpoint {
            header: header("base_link"),
            name: names(3),
            duty_cycle: vec![10.0, -20.0, 30.5],
        }),
    ]
}

fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

fn python_encode(entries: &[Entry]) -> Vec<Vec<u8>> {
    let input: Vec<serde_json::Value> = entries
        .iter()
        .map(|e| serde_json::json!({"type": e.ros_type, "value": e.value}))
        .collect();
    cli_support::rosbags_encode(&input)
}

#[test]
fn every_type_matches_rosbags_byte_for_byte_both_ways() {
    let entries = samples();
    let python = python_encode(&entries);
    assert_eq!(python.len(), entries.len());
    for (e, py) in entries.iter().zip(&python) {
        assert_eq!(hex(&e.rust), hex(py), "{}: Rust vs rosbags CDR", e.ros_type);
        assert!(
            (e.decodes_equal)(py).unwrap(),
            "{}: rosbags bytes decode",
            e.ros_type
        );
    }
    // Every message type is covered.
    let covered: std::collections::BTreeSet<_> = entries.iter().map(|e| e.ros_type).collect();
    assert_eq!(covered.len(), 11);
}

#[test]
fn payload_starts_with_cdr_le_encapsulation() {
    let bytes = encode_payload(&Time { sec: 1, nanosec: 2 }).unwrap();
    assert_eq!(bytes, [0, 1, 0, 0, 1, 0, 0, 0, 2, 0, 0, 0]);
}

#[test]
fn truncated_payloads_are_errors() {
    for e in samples() {
        for cut in 0..e.rust.len() {
            assert!(
                (e.decodes_equal)(&e.rust[..cut]).is_err(),
                "{} cut to {cut} bytes decoded",
                e.ros_type
            );
        }
    }
}

#[test]
fn huge_array_length_is_an_error() {
    let mut bytes = encode_payload(&PwmSetpoint::default()).unwrap();
    // Header: stamp (8) + frame_id "" (4 + 1, padded to 4) → name length at body offset 16.
    bytes[4 + 16..4 + 20].copy_from_slice(&u32::MAX.to_le_bytes());
    assert!(decode_payload::<PwmSetpoint>(&bytes).is_err());
    let mut bytes = encode_payload(&Header::default()).unwrap();
    bytes[4 + 8..4 + 12].copy_from_slice(&0x7fff_fff0u32.to_le_bytes());
    assert!(decode_payload::<Header>(&bytes).is_err());
}

#[test]
fn wrong_encapsulation_and_trailing_bytes_are_errors() {
    let mut bytes = encode_payload(&Time::default()).unwrap();
    bytes[1] = 7;
    let err = decode_payload::<Time>(&bytes).unwrap_err().to_string();
    assert!(err.contains("encapsulation"), "{err}");
    let mut bytes = encode_payload(&Time::default()).unwrap();
    bytes.extend_from_slice(&[0; 8]);
    assert!(decode_payload::<Time>(&bytes).is_err());
    // A payload of another type is rejected rather than misread.
    let other = encode_payload(&soil()).unwrap();
    assert!(decode_payload::<Time>(&other).is_err());
}

#[test]
fn names_match_ros_conventions() {
    assert_eq!(
        TerrainClass::ros_type(),
        "wheel_reconfig_msgs/msg/TerrainClass"
    );
    assert_eq!(
        TerrainClass::dds_type(),
        "wheel_reconfig_msgs::msg::dds_::TerrainClass_"
    );
    assert_eq!(Header::dds_type(), "std_msgs::msg::dds_::Header_");
    assert_eq!(
        WheelState::message_type_name().dds_msg_type(),
        "wheel_reconfig_msgs::msg::dds_::WheelState_"
    );
}

#[test]
fn schema_text_is_msg_file_then_dependencies() {
    let root = env!("CARGO_MANIFEST_DIR");
    let read = |p: &str| std::fs::read_to_string(format!("{root}/{p}")).unwrap();
    let sep = format!("\n{}\n", "=".repeat(80));
    let text = TerrainClass::schema_text();
    let parts: Vec<&str> = text.split(sep.as_str()).collect();
    assert_eq!(parts.len(), 4);
    assert_eq!(parts[0], read("msg/msg/TerrainClass.msg").trim_end());
    let expect = [
        ("std_msgs/Header", "src/msgs/ros/Header.msg"),
        ("builtin_interfaces/Time", "src/msgs/ros/Time.msg"),
        (
            "wheel_reconfig_msgs/SoilParameters",
            "msg/msg/SoilParameters.msg",
        ),
    ];
    for (part, (name, file)) in parts[1..].iter().zip(expect) {
        let body = part.strip_prefix(&format!("MSG: {name}\n")).unwrap();
        assert_eq!(body.trim_end(), read(file).trim_end());
    }
    assert!(text.ends_with('\n'));
    // A type without dependencies is just its file.
    assert_eq!(
        KeyValue::schema_text().trim_end(),
        read("src/msgs/ros/KeyValue.msg").trim_end()
    );
}

#[test]
fn validation_names_the_field() {
    let mut ws = WheelState {
        name: names(3),
        radius_m: vec![0.1, f64::NAN, 0.1],
        width_m: vec![0.1; 3],
        angular_velocity_rad_s: vec![0.0; 3],
        motor_current_a: vec![0.0; 3],
        duty_cycle: vec![0.0; 3],
        actuator_status: vec![0; 3],
        ..Default::default()
    };
    let err = ws.validate().unwrap_err().to_string();
    assert!(err.contains("WheelState.radius_m[1]"), "{err}");
    ws.radius_m = vec![0.1; 3];
    ws.width_m = vec![0.1; 2];
    let err = ws.validate().unwrap_err().to_string();
    assert!(
        err.contains("WheelState.width_m length") && err.contains('3'),
        "{err}"
    );
    ws.width_m = vec![0.1; 3];
    ws.duty_cycle[2] = 150.0;
    let err = ws.validate().unwrap_err().to_string();
    assert!(err.contains("WheelState.duty_cycle[2]"), "{err}");
    ws.duty_cycle[2] = 0.0;
    assert!(ws.validate().is_ok());

    let mut tc = TerrainClass {
        soil: "dry_sand".into(),
        confidence: 0.5,
        ..Default::default()
    };
    assert!(tc.validate().is_ok());
    tc.slope_deg = f64::INFINITY;
    assert!(tc
        .validate()
        .unwrap_err()
        .to_string()
        .contains("TerrainClass.slope_deg"));
    tc.slope_deg = 0.0;
    tc.has_soil_parameters = true;
    tc.soil_parameters = SoilParameters {
        unit_weight_n_m3: -1.0,
        ..soil()
    };
    let err = tc.validate().unwrap_err().to_string();
    assert!(err.contains("SoilParameters.unit_weight_n_m3"), "{err}");
    let empty = TerrainClass {
        soil: String::new(),
        ..Default::default()
    };
    assert!(empty
        .validate()
        .unwrap_err()
        .to_string()
        .contains("TerrainClass.soil"));

    let pwm = PwmSetpoint {
        name: names(2),
        duty_cycle: vec![1.0],
        ..Default::default()
    };
    assert!(pwm
        .validate()
        .unwrap_err()
        .to_string()
        .contains("PwmSetpoint.duty_cycle length"));
    let rc = WheelReconfig {
        source: 9,
        ..Default::default()
    };
    assert!(rc
        .validate()
        .unwrap_err()
        .to_string()
        .contains("WheelReconfig.source"));
}

#[test]
fn interface_package_lists_every_msg_file() {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/msg");
    let mut files: Vec<String> = std::fs::read_dir(format!("{root}/msg"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    files.sort();
    assert_eq!(
        files,
        [
            "PlantState.msg",
            "PwmSetpoint.msg",
            "SoilParameters.msg",
            "TerrainClass.msg",
            "WheelReconfig.msg",
            "WheelState.msg"
        ]
    );
    let cmake = std::fs::read_to_string(format!("{root}/CMakeLists.txt")).unwrap();
    assert!(cmake.contains("rosidl_generate_interfaces(${PROJECT_NAME}"));
    assert!(cmake.contains("DEPENDENCIES std_msgs"));
    for f in &files {
        assert!(
            cmake.contains(&format!("\"msg/{f}\"")),
            "{f} not in CMakeLists.txt"
        );
        let text = std::fs::read_to_string(format!("{root}/msg/{f}")).unwrap();
        let first_field = text
            .lines()
            .map(|l| l.split('#').next().unwrap().trim())
            .find(|l| !l.is_empty() && !l.contains('='))
            .unwrap();
        assert_eq!(first_field, "std_msgs/Header header", "{f}");
    }
    let xml = std::fs::read_to_string(format!("{root}/package.xml")).unwrap();
    for needle in [
        "<package format=\"3\">",
        "<name>wheel_reconfig_msgs</name>",
        "<buildtool_depend>rosidl_default_generators</buildtool_depend>",
        "<depend>std_msgs</depend>",
        "<member_of_group>rosidl_interface_packages</member_of_group>",
    ] {
        assert!(xml.contains(needle), "package.xml lacks {needle}");
    }
}
