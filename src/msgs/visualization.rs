//! The standard ROS 2 types that show a run in Foxglove and RViz: `visualization_msgs/Marker`
//! and `MarkerArray`, `tf2_msgs/TFMessage` and what they use (`geometry_msgs` Pose, Point,
//! Quaternion, Vector3, Transform(Stamped); `std_msgs/ColorRGBA`; `builtin_interfaces/Duration`;
//! `sensor_msgs/CompressedImage`; `visualization_msgs` UVCoordinate and MeshFile). The `.msg`
//! texts in `ros/` are Jazzy's, so the schemas are what rosbag2 writes for them.

use super::{ros_message, Header};
use serde::{Deserialize, Serialize};

/// `builtin_interfaces/msg/Duration`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Duration {
    pub sec: i32,
    pub nanosec: u32,
}

/// `std_msgs/msg/ColorRGBA`, components in [0, 1].
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct ColorRGBA {
    pub r: f32,
    pub g: f32,
    pub b: f32,
    pub a: f32,
}

/// `geometry_msgs/msg/Point`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Point {
    pub x: f64,
    pub y: f64,
    pub z: f64,
}

/// `geometry_msgs/msg/Vector3`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Vector3 {
    pub x: f64,
    pub y: f64,
    pub z: f64,
}

/// `geometry_msgs/msg/Quaternion`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Quaternion {
    pub x: f64,
    pub y: f64,
    pub z: f64,
    pub w: f64,
}

impl Default for Quaternion {
    /// The identity (the `.msg` default `w 1`).
    fn default() -> Self {
        Quaternion {
            x: 0.0,
            y: 0.0,
            z: 0.0,
            w: 1.0,
        }
    }
}

/// `geometry_msgs/msg/Pose`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Pose {
    pub position: Point,
    pub orientation: Quaternion,
}

/// `sensor_msgs/msg/CompressedImage` (only as Marker's unused texture).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct CompressedImage {
    pub header: Header,
    pub format: String,
    pub data: Vec<u8>,
}

/// `visualization_msgs/msg/UVCoordinate`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct UVCoordinate {
    pub u: f32,
    pub v: f32,
}

/// `visualization_msgs/msg/MeshFile`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct MeshFile {
    pub filename: String,
    pub data: Vec<u8>,
}

/// `visualization_msgs/msg/Marker`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Marker {
    pub header: Header,
    pub ns: String,
    pub id: i32,
    #[serde(rename = "type")]
    pub marker_type: i32,
    pub action: i32,
    pub pose: Pose,
    pub scale: Vector3,
    pub color: ColorRGBA,
    pub lifetime: Duration,
    pub frame_locked: bool,
    pub points: Vec<Point>,
    pub colors: Vec<ColorRGBA>,
    pub texture_resource: String,
    pub texture: CompressedImage,
    pub uv_coordinates: Vec<UVCoordinate>,
    pub text: String,
    pub mesh_resource: String,
    pub mesh_file: MeshFile,
    pub mesh_use_embedded_materials: bool,
}

impl Marker {
    pub const CYLINDER: i32 = 3;
    pub const LINE_STRIP: i32 = 4;
    pub const ADD: i32 = 0;
}

/// `visualization_msgs/msg/MarkerArray`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct MarkerArray {
    pub markers: Vec<Marker>,
}

/// `geometry_msgs/msg/Transform`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Transform {
    pub translation: Vector3,
    pub rotation: Quaternion,
}

/// `geometry_msgs/msg/TransformStamped`: `child_frame_id` in `header.frame_id`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct TransformStamped {
    pub header: Header,
    pub child_frame_id: String,
    pub transform: Transform,
}

/// `tf2_msgs/msg/TFMessage`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct TFMessage {
    pub transforms: Vec<TransformStamped>,
}

ros_message!(
    Duration,
    "builtin_interfaces/msg/Duration",
    "ros/Duration.msg",
    []
);
ros_message!(ColorRGBA, "std_msgs/msg/ColorRGBA", "ros/ColorRGBA.msg", []);
ros_message!(Point, "geometry_msgs/msg/Point", "ros/Point.msg", []);
ros_message!(Vector3, "geometry_msgs/msg/Vector3", "ros/Vector3.msg", []);
ros_message!(
    Quaternion,
    "geometry_msgs/msg/Quaternion",
    "ros/Quaternion.msg",
    []
);
ros_message!(
    Pose,
    "geometry_msgs/msg/Pose",
    "ros/Pose.msg",
    [Point, Quaternion]
);
ros_message!(
    CompressedImage,
    "sensor_msgs/msg/CompressedImage",
    "ros/CompressedImage.msg",
    [Header]
);
ros_message!(
    UVCoordinate,
    "visualization_msgs/msg/UVCoordinate",
    "ros/UVCoordinate.msg",
    []
);
ros_message!(
    MeshFile,
    "visualization_msgs/msg/MeshFile",
    "ros/MeshFile.msg",
    []
);
ros_message!(
    Marker,
    "visualization_msgs/msg/Marker",
    "ros/Marker.msg",
    [
        Header,
        Pose,
        Vector3,
        ColorRGBA,
        Duration,
        Point,
        CompressedImage,
        UVCoordinate,
        MeshFile
    ]
);
ros_message!(
    MarkerArray,
    "visualization_msgs/msg/MarkerArray",
    "ros/MarkerArray.msg",
    [Marker]
);
ros_message!(
    Transform,
    "geometry_msgs/msg/Transform",
    "ros/Transform.msg",
    [Vector3, Quaternion]
);
ros_message!(
    TransformStamped,
    "geometry_msgs/msg/TransformStamped",
    "ros/TransformStamped.msg",
    [Header, Transform]
);
ros_message!(
    TFMessage,
    "tf2_msgs/msg/TFMessage",
    "ros/TFMessage.msg",
    [TransformStamped]
);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::msgs::RosMessage;

    #[test]
    fn marker_array_schema_lists_every_dependency_once() {
        let s = MarkerArray::schema_text();
        for dep in [
            "visualization_msgs/Marker",
            "std_msgs/Header",
            "builtin_interfaces/Time",
            "geometry_msgs/Pose",
            "geometry_msgs/Point",
            "geometry_msgs/Quaternion",
            "geometry_msgs/Vector3",
            "std_msgs/ColorRGBA",
            "builtin_interfaces/Duration",
            "sensor_msgs/CompressedImage",
            "visualization_msgs/UVCoordinate",
            "visualization_msgs/MeshFile",
        ] {
            assert_eq!(s.matches(&format!("\nMSG: {dep}\n")).count(), 1, "{dep}");
        }
        assert!(TFMessage::schema_text().contains("\nMSG: geometry_msgs/Transform\n"));
    }
}
