//! Rocker-bogie plant (thesis 4.4–4.5): geometry and mass model, terrain and courses, wheel
//! actuator, forward dynamics and the stepping API that the table builder, the node, the HIL
//! plant and the bag replay drive; [`io`] is the one adapter between the rover's messages and
//! the plant.

mod actuator;
mod config;
mod dynamics;
pub mod geometry;
pub mod io;
mod metrics;
mod sim;
mod state;
mod table_set;
pub mod terrain;

pub use actuator::{Actuator, ActuatorConfig, ActuatorStatus};
pub use config::{RoverConfig, DEFAULT_ROVER_YAML};
pub use dynamics::{
    ContactParams, DynState, Dynamics, WheelContact, BOGIE, ROCKER_CHASSIS, WHEEL_BODY,
};
pub use geometry::{Geometry, MassModel, Masses, StaticLoads};
pub use metrics::{StuckDetector, STUCK_PROGRESS_M, STUCK_SLIP, STUCK_WINDOW_S};
pub use sim::{run, Drive, Plant, RunMetrics, RunResult, RunSums, Setup, Start};
pub use state::{PlantState, WheelState};
pub use terrain::Terrain;
