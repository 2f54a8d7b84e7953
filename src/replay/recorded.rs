//! Comparison of the bag's recorded messages with the replay: recorded `wheel_state`,
//! `wheel_reconfig` and `pwm_setpoint` wait until every replay event at their time has run,
//! then are compared with the replay's state then (RMS and largest differences, decisions
//! differing, and the recorded wheel state's divergences, [`RecordedWatch`]).

use std::collections::VecDeque;
use std::sync::Arc;

use super::report::{
    DecisionDifference, PwmComparison, ReconfigComparison, RecordedComparison, WheelStateComparison,
};
use super::wheel_watch::RecordedWatch;
use crate::msgs::{PwmSetpoint, WheelReconfig, WheelState};
use crate::plant::io::WheelMap;
use crate::plant::PlantState;

/// Recorded messages kept for reuse (more are waiting only after a long gap in the events).
const SPARE_MESSAGES: usize = 8;

#[derive(Debug, Default, Clone)]
struct Rms {
    n: u64,
    sum_sq: f64,
    max: f64,
}

impl Rms {
    fn add(&mut self, d: f64) {
        if d.is_finite() {
            self.n += 1;
            self.sum_sq += d * d;
            self.max = self.max.max(d.abs());
        }
    }
    fn rms(&self) -> f64 {
        if self.n == 0 {
            0.0
        } else {
            (self.sum_sq / self.n as f64).sqrt()
        }
    }
}

/// A recorded message to compare with the replay.
pub(super) enum Recorded {
    WheelState(Box<WheelState>),
    Reconfig(Box<WheelReconfig>),
    Pwm(Box<PwmSetpoint>),
}

/// The simulated plant's wheels as its `wheel_state` reports them
/// ([`WheelMap::wheel_state`]), read without building the message.
pub(super) struct Simulated<'a> {
    pub wheels: &'a WheelMap,
    pub state: &'a PlantState,
}

/// The name of a `WheelReconfig.source` code.
pub(super) fn source_name(source: u8) -> String {
    match source {
        WheelReconfig::TABLE => "table",
        WheelReconfig::SIMULATED => "simulated",
        WheelReconfig::FALLBACK => "fallback",
        WheelReconfig::HOLD => "hold",
        _ => "unknown",
    }
    .into()
}

/// The recorded messages waiting and the comparisons so far.
pub(super) struct Comparisons {
    pending: VecDeque<(u64, Recorded, Arc<str>)>,
    /// Topic names seen (each kept once).
    topics: Vec<Arc<str>>,
    /// Compared wheel_state messages, for reuse of their buffers (boxed as the queue holds
    /// them, so one moves back into the queue without a new allocation).
    #[allow(clippy::vec_box)]
    spare: Vec<Box<WheelState>>,
    reconfig: Option<ReconfigComparison>,
    pwm: Option<(PwmComparison, Rms)>,
    ws: Option<(WheelStateComparison, Rms, Rms)>,
    /// Recorded wheel state against the commands (when it is fed to the controller).
    pub(super) watch: RecordedWatch,
}

impl Comparisons {
    pub(super) fn new(watch: RecordedWatch) -> Comparisons {
        Comparisons {
            pending: VecDeque::new(),
            topics: Vec::new(),
            spare: Vec::new(),
            reconfig: None,
            pwm: None,
            ws: None,
            watch,
        }
    }

    fn topic(&mut self, topic: &str) -> Arc<str> {
        if let Some(t) = self.topics.iter().find(|t| ***t == *topic) {
            return t.clone();
        }
        let t: Arc<str> = Arc::from(topic);
        self.topics.push(t.clone());
        t
    }

    /// Queues a recorded message logged at `t_ns` on `topic`.
    pub(super) fn push(&mut self, t_ns: u64, m: Recorded, topic: &str) {
        let topic = self.topic(topic);
        self.pending.push_back((t_ns, m, topic));
    }

    /// Queues a copy of a recorded wheel_state (in the buffers of one compared before).
    pub(super) fn push_wheel_state(&mut self, t_ns: u64, msg: &WheelState, topic: &str) {
        let mut m = self.spare.pop().unwrap_or_default();
        m.assign_from(msg);
        self.push(t_ns, Recorded::WheelState(m), topic);
    }

    /// A compared wheel_state whose buffers the next one may use.
    pub(super) fn recycle(&mut self, m: Box<WheelState>) {
        if self.spare.len() < SPARE_MESSAGES {
            self.spare.push(m);
        }
    }

    /// The oldest queued message logged before `before_ns`, and its topic.
    pub(super) fn pop_before(&mut self, before_ns: u64) -> Option<(u64, Recorded, Arc<str>)> {
        if self.pending.front().is_some_and(|p| p.0 < before_ns) {
            self.pending.pop_front()
        } else {
            None
        }
    }

    /// A recorded wheel_state at `t` s against the simulated one then (`sim`), by name.
    pub(super) fn wheel_state(
        &mut self,
        t: f64,
        msg: &WheelState,
        topic: &str,
        sim: Option<&Simulated<'_>>,
    ) {
        let (mut worst_r, mut worst_w) = (None::<f64>, None::<f64>);
        let (cmp, om, rad) = self.ws.get_or_insert_with(|| {
            (
                WheelStateComparison {
                    topic: topic.to_string(),
                    ..Default::default()
                },
                Rms::default(),
                Rms::default(),
            )
        });
        cmp.recorded_messages += 1;
        if let Some(sim) = sim {
            for (i, n) in msg.name.iter().enumerate() {
                let Some((omega, radius)) = sim.wheels.simulated(sim.state, i, n) else {
                    continue;
                };
                if let Some(a) = msg.angular_velocity_rad_s.get(i) {
                    let b = omega;
                    om.add(a - b);
                    cmp.compared_values += 1;
                    worst_w = Some(worst_w.unwrap_or(0.0).max((a - b).abs()));
                }
                if let Some(a) = msg.radius_m.get(i) {
                    let b = radius;
                    rad.add(a - b);
                    worst_r = Some(worst_r.unwrap_or(0.0).max((a - b).abs()));
                }
            }
        }
        let first_r = msg.radius_m.first().copied();
        self.watch.recorded(t, first_r, worst_r, worst_w);
    }

    /// A recorded wheel_reconfig at `t` s against the replay's commanded decision then
    /// (radius, width, source).
    pub(super) fn reconfig(
        &mut self,
        t: f64,
        msg: &WheelReconfig,
        topic: &str,
        commanded: Option<(f64, f64, u8)>,
    ) {
        let cmp = self.reconfig.get_or_insert_with(|| ReconfigComparison {
            topic: topic.to_string(),
            ..Default::default()
        });
        cmp.recorded_messages += 1;
        if msg.source == WheelReconfig::HOLD {
            return;
        }
        let rec = msg.radius_m.first().copied();
        let same = matches!((rec, commanded), (Some(a), Some((b, _, _))) if (a - b).abs() <= 1e-4);
        if !same {
            cmp.decisions_differing += 1;
            if cmp.differences.len() < 100 {
                cmp.differences.push(DecisionDifference {
                    time_s: t,
                    recorded_radius_m: rec,
                    recorded_source: source_name(msg.source),
                    replay_radius_m: commanded.map(|c| c.0),
                    replay_source: commanded.map(|c| source_name(c.2)),
                });
            }
        }
    }

    /// A recorded pwm_setpoint against the replay's latest one, wheel by wheel.
    pub(super) fn pwm(&mut self, msg: &PwmSetpoint, topic: &str, last: Option<&PwmSetpoint>) {
        let (cmp, rms) = self.pwm.get_or_insert_with(|| {
            (
                PwmComparison {
                    topic: topic.to_string(),
                    ..Default::default()
                },
                Rms::default(),
            )
        });
        cmp.recorded_messages += 1;
        let Some(last) = last else {
            return;
        };
        for (n, d) in msg.name.iter().zip(&msg.duty_cycle) {
            if let Some(k) = last.name.iter().position(|m| m == n) {
                if let Some(e) = last.duty_cycle.get(k) {
                    rms.add(d - e);
                    cmp.compared_values += 1;
                }
            }
        }
    }

    /// The comparisons for the report, and the warnings of the recorded wheel state's
    /// divergences.
    pub(super) fn finish(self) -> (RecordedComparison, Vec<String>) {
        let watched = self.watch.finish();
        let warnings = watched.divergences.iter().map(|d| d.warning()).collect();
        let recorded = RecordedComparison {
            wheel_reconfig: self.reconfig,
            pwm_setpoint: self.pwm.map(|(mut c, r)| {
                c.max_abs_duty_difference_pct = r.max;
                c.rms_duty_difference_pct = r.rms();
                c
            }),
            wheel_state: self.ws.map(|(mut c, om, rad)| {
                c.rms_angular_velocity_difference_rad_s = om.rms();
                c.max_abs_angular_velocity_difference_rad_s = om.max;
                c.rms_radius_difference_m = rad.rms();
                c.max_abs_radius_difference_m = rad.max;
                c.max_abs_radius_difference_at_s = watched.max_abs_radius_difference_at_s;
                c.max_abs_angular_velocity_difference_at_s =
                    watched.max_abs_angular_velocity_difference_at_s;
                c.radius_apart = watched.radius_apart;
                c.angular_velocity_apart = watched.angular_velocity_apart;
                c.divergences = watched.divergences;
                c
            }),
        };
        (recorded, warnings)
    }
}
