//! The deterministic decision and PWM step shared by the live node and the bag replay: a pure
//! function of (time, inputs) with no clock reads, threads or I/O.

mod controller;
pub mod decide;
pub mod guard;
mod params;
mod pi;

pub use controller::{Controller, Decision, Rejection, Request, SimOutcome, Stats, Step, Target};
pub use decide::{from_simulated, from_table, TableDecision};
pub use guard::{safe_command, safe_command_builtin, safe_wheel_state};
pub use params::{ControllerParams, PiParams, StaleAction};
pub use pi::PiTrim;
