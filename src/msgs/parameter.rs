//! `rcl_interfaces`: the messages and service payloads of ROS 2 parameters (what
//! `ros2 param` and rclcpp/rclpy parameter clients send and expect).

use super::ros_message;
use super::Time;
use serde::{Deserialize, Serialize};

/// `rcl_interfaces/msg/ParameterType` constants.
pub mod parameter_type {
    pub const NOT_SET: u8 = 0;
    pub const BOOL: u8 = 1;
    pub const INTEGER: u8 = 2;
    pub const DOUBLE: u8 = 3;
    pub const STRING: u8 = 4;
    pub const BYTE_ARRAY: u8 = 5;
    pub const BOOL_ARRAY: u8 = 6;
    pub const INTEGER_ARRAY: u8 = 7;
    pub const DOUBLE_ARRAY: u8 = 8;
    pub const STRING_ARRAY: u8 = 9;
}

/// `rcl_interfaces/msg/ParameterValue`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct ParameterValue {
    #[serde(rename = "type")]
    pub kind: u8,
    pub bool_value: bool,
    pub integer_value: i64,
    pub double_value: f64,
    pub string_value: String,
    pub byte_array_value: Vec<u8>,
    pub bool_array_value: Vec<bool>,
    pub integer_array_value: Vec<i64>,
    pub double_array_value: Vec<f64>,
    pub string_array_value: Vec<String>,
}

/// `rcl_interfaces/msg/Parameter`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Parameter {
    pub name: String,
    pub value: ParameterValue,
}

/// `rcl_interfaces/msg/ParameterEvent` (published on `/parameter_events`).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct ParameterEvent {
    pub stamp: Time,
    pub node: String,
    pub new_parameters: Vec<Parameter>,
    pub changed_parameters: Vec<Parameter>,
    pub deleted_parameters: Vec<Parameter>,
}

/// `rcl_interfaces/msg/FloatingPointRange`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct FloatingPointRange {
    pub from_value: f64,
    pub to_value: f64,
    pub step: f64,
}

/// `rcl_interfaces/msg/IntegerRange`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct IntegerRange {
    pub from_value: i64,
    pub to_value: i64,
    pub step: u64,
}

/// `rcl_interfaces/msg/ParameterDescriptor` (ranges are sequences of at most one).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct ParameterDescriptor {
    pub name: String,
    #[serde(rename = "type")]
    pub kind: u8,
    pub description: String,
    pub additional_constraints: String,
    pub read_only: bool,
    pub dynamic_typing: bool,
    pub floating_point_range: Vec<FloatingPointRange>,
    pub integer_range: Vec<IntegerRange>,
}

/// `rcl_interfaces/msg/SetParametersResult`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct SetParametersResult {
    pub successful: bool,
    pub reason: String,
}

/// `rcl_interfaces/msg/ListParametersResult`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct ListParametersResult {
    pub names: Vec<String>,
    pub prefixes: Vec<String>,
}

/// `rcl_interfaces/srv/ListParameters` request (`depth` 0: recursive).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct ListParametersRequest {
    pub prefixes: Vec<String>,
    pub depth: u64,
}

/// `rcl_interfaces/srv/ListParameters` response.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct ListParametersResponse {
    pub result: ListParametersResult,
}

/// Request of `GetParameters`, `GetParameterTypes` and `DescribeParameters`: names.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct NamesRequest {
    pub names: Vec<String>,
}

/// `rcl_interfaces/srv/GetParameters` response.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct GetParametersResponse {
    pub values: Vec<ParameterValue>,
}

/// `rcl_interfaces/srv/GetParameterTypes` response.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct GetParameterTypesResponse {
    pub types: Vec<u8>,
}

/// Request of `SetParameters` and `SetParametersAtomically`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct SetParametersRequest {
    pub parameters: Vec<Parameter>,
}

/// `rcl_interfaces/srv/SetParameters` response (one result per parameter).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct SetParametersResponse {
    pub results: Vec<SetParametersResult>,
}

/// `rcl_interfaces/srv/SetParametersAtomically` response.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct SetParametersAtomicallyResponse {
    pub result: SetParametersResult,
}

/// `rcl_interfaces/srv/DescribeParameters` response.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct DescribeParametersResponse {
    pub descriptors: Vec<ParameterDescriptor>,
}

/// The six parameter services: ROS name suffix and `rcl_interfaces/srv` type.
pub const PARAMETER_SERVICES: [(&str, &str); 6] = [
    ("list_parameters", "ListParameters"),
    ("get_parameters", "GetParameters"),
    ("get_parameter_types", "GetParameterTypes"),
    ("set_parameters", "SetParameters"),
    ("set_parameters_atomically", "SetParametersAtomically"),
    ("describe_parameters", "DescribeParameters"),
];

/// DDS type names of a service's request and reply (`rcl_interfaces::srv::dds_::X_Request_`).
pub fn service_dds_types(srv_type: &str) -> (String, String) {
    (
        format!("rcl_interfaces::srv::dds_::{srv_type}_Request_"),
        format!("rcl_interfaces::srv::dds_::{srv_type}_Response_"),
    )
}

ros_message!(
    ParameterValue,
    "rcl_interfaces/msg/ParameterValue",
    "ros/ParameterValue.msg",
    []
);
ros_message!(
    Parameter,
    "rcl_interfaces/msg/Parameter",
    "ros/Parameter.msg",
    [ParameterValue]
);
ros_message!(
    ParameterEvent,
    "rcl_interfaces/msg/ParameterEvent",
    "ros/ParameterEvent.msg",
    [Time, Parameter]
);
ros_message!(
    FloatingPointRange,
    "rcl_interfaces/msg/FloatingPointRange",
    "ros/FloatingPointRange.msg",
    []
);
ros_message!(
    IntegerRange,
    "rcl_interfaces/msg/IntegerRange",
    "ros/IntegerRange.msg",
    []
);
ros_message!(
    ParameterDescriptor,
    "rcl_interfaces/msg/ParameterDescriptor",
    "ros/ParameterDescriptor.msg",
    [FloatingPointRange, IntegerRange]
);
ros_message!(
    SetParametersResult,
    "rcl_interfaces/msg/SetParametersResult",
    "ros/SetParametersResult.msg",
    []
);
ros_message!(
    ListParametersResult,
    "rcl_interfaces/msg/ListParametersResult",
    "ros/ListParametersResult.msg",
    []
);
