//! The replay's clock: which event is due next on the bag's log time. Plant steps every
//! `dt_s` from the plant's start, controller ticks (`tick_hz`) from the window start,
//! simulated `wheel_state` (`wheel_state_hz`) and `plant_state` (`plant_state_hz`) from the
//! plant's start; ties run in the order step, wheel_state, plant_state, tick.

use super::ReplayConfig;

/// One kind of due event.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Event {
    Step,
    WheelState,
    PlantState,
    Tick,
}

/// Next times of every event, ns of log time (`u64::MAX`: not scheduled).
#[derive(Debug, Clone)]
pub(super) struct Schedule {
    dt_ns: u64,
    tick_ns: u64,
    ws_ns: u64,
    ps_ns: u64,
    next_tick_ns: u64,
    next_ws_ns: u64,
    next_ps_ns: u64,
    plant_start_ns: u64,
    plant_steps: u64,
    plant_running: bool,
}

/// A period in whole nanoseconds, at least one.
fn ns_of_s(s: f64) -> u64 {
    (s * 1e9).round().max(1.0) as u64
}

impl Schedule {
    /// Ticks from `window_start_ns`; no plant yet.
    pub(super) fn new(cfg: &ReplayConfig, window_start_ns: u64) -> Schedule {
        Schedule {
            dt_ns: ns_of_s(cfg.dt_s),
            tick_ns: ns_of_s(1.0 / cfg.tick_hz),
            ws_ns: ns_of_s(1.0 / cfg.wheel_state_hz),
            ps_ns: ns_of_s(1.0 / cfg.plant_state_hz),
            next_tick_ns: window_start_ns,
            next_ws_ns: u64::MAX,
            next_ps_ns: u64::MAX,
            plant_start_ns: window_start_ns,
            plant_steps: 0,
            plant_running: false,
        }
    }

    fn next_step_ns(&self) -> u64 {
        if self.plant_running {
            self.plant_start_ns + (self.plant_steps + 1) * self.dt_ns
        } else {
            u64::MAX
        }
    }

    /// The earliest due event and its time (ties in the module's order).
    pub(super) fn next(&self) -> (u64, Event) {
        let step = self.next_step_ns();
        let next = step
            .min(self.next_ws_ns)
            .min(self.next_ps_ns)
            .min(self.next_tick_ns);
        let ev = if step == next {
            Event::Step
        } else if self.next_ws_ns == next {
            Event::WheelState
        } else if self.next_ps_ns == next {
            Event::PlantState
        } else {
            Event::Tick
        };
        (next, ev)
    }

    /// `ev` ran: its next time is one period on (a plant step counts once it succeeded,
    /// [`Schedule::stepped`]).
    pub(super) fn advance(&mut self, ev: Event) {
        match ev {
            Event::Step => {}
            Event::WheelState => self.next_ws_ns += self.ws_ns,
            Event::PlantState => self.next_ps_ns += self.ps_ns,
            Event::Tick => self.next_tick_ns += self.tick_ns,
        }
    }

    /// A plant step succeeded.
    pub(super) fn stepped(&mut self) {
        self.plant_steps += 1;
    }

    /// The plant started at `now_ns`: steps and its messages run from then.
    pub(super) fn plant_started(&mut self, now_ns: u64) {
        self.plant_start_ns = now_ns;
        self.plant_steps = 0;
        self.next_ws_ns = now_ns;
        self.next_ps_ns = now_ns;
        self.plant_running = true;
    }

    /// The plant stopped for good (tip-over, divergence): no more steps or plant messages.
    pub(super) fn plant_stopped(&mut self) {
        self.plant_running = false;
        self.next_ws_ns = u64::MAX;
        self.next_ps_ns = u64::MAX;
    }
}
