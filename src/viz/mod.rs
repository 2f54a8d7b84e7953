//! Pictures of a run for people: [`scene`] turns the plant's state into the
//! `visualization_msgs/MarkerArray` and `tf2_msgs/TFMessage` Foxglove and RViz draw, and
//! [`html`] writes a replay's report as one self-contained HTML page. Pure: no I/O.

pub mod html;
pub mod scene;
