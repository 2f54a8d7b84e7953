//! wheel-reconfig: picks the wheel radius and width of a rocker-bogie rover with
//! reconfigurable wheels while it drives, from the terramechanics of Kshirsagar's thesis
//! ("Design Optimization and Motion Dynamics of Mobility System for Mars Rover").
//!
//! Layers, lowest first: [`physics`] → [`design`] → plant → table → control → shells
//! (CLI, ROS 2 node, bags). Lower layers never import higher ones; physics, plant, table and
//! control are deterministic and do no I/O beyond loading their configuration.

pub mod bag;
pub mod design;
pub mod error;
pub mod fsio;
pub mod msgs;
pub mod physics;
pub mod plant;

pub use error::{Error, Result};
pub mod cli;
pub mod control;
pub mod plot;
pub mod replay;
pub mod ros;
pub mod shard;
pub mod table;
pub mod viz;
