//! `rcl_interfaces` messages (what the parameter services and `/parameter_events` carry):
//! CDR byte for byte against the Python `rosbags` encoder with its own ROS 2 Jazzy
//! definitions, both ways.

mod cli_support;

use wheel_reconfig::msgs::parameter::*;
use wheel_reconfig::msgs::{decode_payload, encode_payload, RosMessage, Time};

type Check = Box<dyn Fn(&[u8]) -> bool>;

fn entry<T: RosMessage + 'static>(v: T) -> (serde_json::Value, Vec<u8>, Check) {
    let json =
        serde_json::json!({"type": T::ros_type(), "value": serde_json::to_value(&v).unwrap()});
    let bytes = encode_payload(&v).unwrap();
    (
        json,
        bytes,
        Box::new(move |b| decode_payload::<T>(b).ok().as_ref() == Some(&v)),
    )
}

fn value() -> ParameterValue {
    ParameterValue {
        kind: parameter_type::STRING_ARRAY,
        bool_value: true,
        integer_value: -7,
        double_value: 2.5,
        string_value: "stop".into(),
        byte_array_value: vec![1, 2, 3],
        bool_array_value: vec![true, false],
        integer_array_value: vec![1, -2],
        double_array_value: vec![0.5],
        string_array_value: vec!["front_left".into(), "rear_right".into()],
    }
}

#[test]
fn rcl_interfaces_types_match_rosbags_byte_for_byte_both_ways() {
    let p = Parameter {
        name: "dwell_time_s".into(),
        value: value(),
    };
    let entries = [
        entry(value()),
        entry(p.clone()),
        entry(ParameterEvent {
            stamp: Time {
                sec: 1_700_000_000,
                nanosec: 5,
            },
            node: "/rover/wheel_reconfig".into(),
            new_parameters: vec![p.clone()],
            changed_parameters: vec![p.clone(), p],
            deleted_parameters: vec![],
        }),
        entry(ParameterDescriptor {
            name: "cache_size".into(),
            kind: parameter_type::INTEGER,
            description: "on-demand results kept".into(),
            additional_constraints: "read-only".into(),
            read_only: true,
            dynamic_typing: false,
            floating_point_range: vec![FloatingPointRange {
                from_value: 0.0,
                to_value: 3600.0,
                step: 0.0,
            }],
            integer_range: vec![IntegerRange {
                from_value: 1,
                to_value: 100_000,
                step: 1,
            }],
        }),
        entry(SetParametersResult {
            successful: false,
            reason: "out of range".into(),
        }),
        entry(ListParametersResult {
            names: vec!["pi.kp".into(), "dwell_time_s".into()],
            prefixes: vec!["pi".into()],
        }),
    ];
    let input: Vec<_> = entries.iter().map(|e| e.0.clone()).collect();
    let payloads = cli_support::rosbags_encode(&input);
    for ((json, rust, decodes), bytes) in entries.iter().zip(&payloads) {
        assert_eq!(rust, bytes, "{}: Rust vs rosbags CDR", json["type"]);
        assert!(decodes(bytes), "{}: rosbags bytes decode", json["type"]);
    }
}

#[test]
fn service_type_names_follow_ros_dds_mangling() {
    assert_eq!(
        service_dds_types("ListParameters"),
        (
            "rcl_interfaces::srv::dds_::ListParameters_Request_".to_string(),
            "rcl_interfaces::srv::dds_::ListParameters_Response_".to_string()
        )
    );
    assert_eq!(
        ParameterEvent::dds_type(),
        "rcl_interfaces::msg::dds_::ParameterEvent_"
    );
}
