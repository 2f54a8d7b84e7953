//! Replay settings and their bounds.

use crate::control::ControllerParams;
use crate::error::{in_range, Result};
use crate::physics::ContactModel;
use crate::plant::io::WheelMap;
use crate::plant::RoverConfig;

/// Bounds of the replay's step and rates (a period must be a whole number of nanoseconds
/// well above zero, and a rate above the plant step's is pointless).
pub const MIN_DT_S: f64 = 1e-5;
pub const MAX_DT_S: f64 = 0.1;
pub const MIN_RATE_HZ: f64 = 0.01;
pub const MAX_RATE_HZ: f64 = 10_000.0;

/// Replay settings.
#[derive(Debug, Clone)]
pub struct ReplayConfig {
    pub rover: RoverConfig,
    pub params: ControllerParams,
    /// Plant step, s (see the plant's step check; 5 ms passes the halving check).
    pub dt_s: f64,
    /// Controller tick (PWM setpoint) rate, Hz.
    pub tick_hz: f64,
    /// Simulated wheel_state rate, Hz.
    pub wheel_state_hz: f64,
    /// plant_state rate, Hz.
    pub plant_state_hz: f64,
    /// Feed the bag's wheel_state to the controller instead of the simulated one.
    pub use_recorded_wheel_state: bool,
    /// Wheel radius at the start when no wheel_state is recorded, m.
    pub initial_radius_m: f64,
    /// Rolling contact of the replayed plant (docs/contact_model.md).
    pub contact: ContactModel,
}

impl ReplayConfig {
    pub fn validate(&self) -> Result<()> {
        self.params.validate()?;
        self.rover.validate()?;
        WheelMap::new("wheel_names", &self.params.wheel_names)?;
        // Bounded work: a step or period that rounds to nothing would never advance.
        in_range("--dt (plant step, s)", self.dt_s, MIN_DT_S, MAX_DT_S)?;
        in_range("--tick-hz", self.tick_hz, MIN_RATE_HZ, MAX_RATE_HZ)?;
        in_range(
            "--wheel-state-hz",
            self.wheel_state_hz,
            MIN_RATE_HZ,
            MAX_RATE_HZ,
        )?;
        in_range(
            "--plant-state-hz",
            self.plant_state_hz,
            MIN_RATE_HZ,
            MAX_RATE_HZ,
        )?;
        Ok(())
    }
}
