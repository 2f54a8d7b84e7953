//! What the replay produces besides its report: the simulated messages on their way to the
//! output bag ([`Output`], through an [`Emit`] sink; the bag side is `sink.rs`) and the plot
//! series ([`Plots`]). A new simulated output (e.g. markers or tf) is a variant of [`Output`]
//! emitted by the engine and given a topic in `sink.rs`.

use super::trace::Trace;
use crate::error::Result;
use crate::msgs::{PlantState as PlantStateMsg, PwmSetpoint, WheelReconfig, WheelState};

/// Points kept per plot series.
const PLOT_POINTS: usize = 4000;

/// A simulated message on its way to the output bag (borrowed: the sink encodes it, the
/// engine keeps its buffers).
#[derive(Debug, Clone, Copy)]
pub enum Output<'a> {
    WheelState(&'a WheelState),
    WheelReconfig(&'a WheelReconfig),
    PwmSetpoint(&'a PwmSetpoint),
    PlantState(&'a PlantStateMsg),
}

/// Where simulated messages go (the output bag).
pub trait Emit {
    fn emit(&mut self, log_time_ns: u64, out: Output<'_>) -> Result<()>;

    /// Whether emitted messages go anywhere; when not, the engine need not build the
    /// messages only the sink reads (`plant_state`).
    fn wants_messages(&self) -> bool {
        true
    }
}

/// Series for the plots, each decimated to a fixed size.
#[derive(Debug, Clone)]
pub struct Plots {
    /// Ground height under the front wheel against x.
    pub ground: Trace,
    /// Wheel centres (rear, middle, front) against x.
    pub wheel_centres: [Trace; 3],
    /// Slip per wheel against time.
    pub slip: [Trace; 3],
    pub radius: Trace,
    pub width: Trace,
    pub power: Trace,
}

impl Plots {
    /// Empty series (nothing simulated).
    pub fn empty() -> Plots {
        Plots::new()
    }

    pub(super) fn new() -> Plots {
        let t = || Trace::new(PLOT_POINTS);
        Plots {
            ground: t(),
            wheel_centres: [t(), t(), t()],
            slip: [t(), t(), t()],
            radius: t(),
            width: t(),
            power: t(),
        }
    }
}
