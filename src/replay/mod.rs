//! Bag replay: the recorded terrain stream (and wheel state, when recorded) drives the same
//! controller as the live node (`crate::control::Controller`), and the full rocker-bogie
//! plant runs against its commands on a fixed step, deterministically. The rooms:
//!
//! - [`run`]: the shell that reads the bag in log-time order and feeds the [`Engine`];
//!   `sink`: the output bag (pass-through channels and the simulated topics);
//! - [`engine`]: the controller and the plant stepped on bag time (no I/O);
//!   `schedule`: which event is due next; [`ground`]: the ground from the terrain stream;
//!   `recorded`: comparison of recorded messages with the replay;
//! - [`output`]: what the engine emits ([`Output`] through [`Emit`]) and the plot series;
//! - [`config`]: the settings; [`report`]: the report; [`compare`] and [`gate`]: the CI
//!   gate against a baseline; [`trace`], [`wheel_watch`]: plot decimation and the recorded
//!   wheel state's divergences.
//!
//! Time: everything runs on the bag's log time. Before each input at time T the engine runs
//! every due event up to T in time order: plant steps (`dt_s`), controller ticks
//! (`tick_hz`, giving `pwm_setpoint`), simulated `wheel_state` (`wheel_state_hz`) and
//! `plant_state` (`plant_state_hz`). On-demand simulations the controller requests run
//! synchronously at the time of the request. The plant starts at the first valid terrain
//! message (confidence at or above the controller's threshold) whose soil is known, at rest
//! in static equilibrium on that ground ([`ground`]); invalid and low-confidence messages do
//! not change the ground.
//!
//! Wheels: the controller's `wheel_names` map onto the planar plant by the rover adapter's
//! rule (`crate::plant::io`: a name says front, middle or rear; a PWM setpoint is applied
//! whole, the duties of a pair averaged, or refused), the same rule as the HIL plant node's.

pub mod compare;
pub mod config;
pub mod engine;
pub mod gate;
pub mod ground;
pub mod output;
mod recorded;
pub mod report;
pub mod run;
mod schedule;
mod sink;
pub mod trace;
pub mod wheel_watch;

pub use config::{ReplayConfig, MAX_DT_S, MAX_RATE_HZ, MIN_DT_S, MIN_RATE_HZ};
pub use engine::{Engine, Finished};
pub use ground::ground_soil;
pub use output::{Emit, Output, Plots};
