//! Recorded `wheel_state` against the replay (pure): periods in which the recorded radius or
//! wheel speeds stand apart from the simulated plant's, and — when the recorded state feeds
//! the controller — divergences: the recorded radius not following a command within the
//! time the actuator needs (|Δr| / rate, thesis 4.6.1, plus a margin), or the recorded wheel
//! speeds apart from the plant's for longer than a grace period.

use super::report::{ApartPeriod, Divergence};

/// Radius difference counted as apart, m (above the actuator's settling tolerance).
pub const RADIUS_APART_M: f64 = 1e-3;
/// Angular-velocity difference counted as apart, rad/s.
pub const SPEED_APART_RAD_S: f64 = 0.5;
/// Extra time beyond |Δr| / rate before a radius that has not followed is a divergence, s.
pub const FOLLOW_MARGIN_S: f64 = 0.5;
/// How long speeds may stay apart before it is a divergence, s.
pub const SPEED_GRACE_S: f64 = 1.0;
/// Most periods listed per kind (the maxima stay exact).
pub const MAX_PERIODS: usize = 100;

/// Periods in which a difference stays above a threshold.
#[derive(Debug, Clone, Default)]
pub struct Apart {
    threshold: f64,
    open: Option<ApartPeriod>,
    pub periods: Vec<ApartPeriod>,
    /// Periods beyond [`MAX_PERIODS`] not listed.
    pub unlisted: u64,
}

impl Apart {
    pub fn new(threshold: f64) -> Apart {
        Apart {
            threshold,
            ..Default::default()
        }
    }

    /// One sample of |difference| at `t_s`.
    pub fn sample(&mut self, t_s: f64, diff: f64) {
        let d = diff.abs();
        if d.is_finite() && d > self.threshold {
            let p = self.open.get_or_insert(ApartPeriod {
                start_s: t_s,
                end_s: t_s,
                max_abs_difference: 0.0,
            });
            p.end_s = t_s;
            p.max_abs_difference = p.max_abs_difference.max(d);
        } else {
            self.close();
        }
    }

    fn close(&mut self) {
        if let Some(p) = self.open.take() {
            if self.periods.len() < MAX_PERIODS {
                self.periods.push(p);
            } else {
                self.unlisted += 1;
            }
        }
    }

    /// Closes an open period.
    pub fn finish(mut self) -> Apart {
        self.close();
        self
    }
}

/// Watches the recorded radius against the commands sent and the recorded speeds against
/// the plant's, for the divergence warnings of `--recorded-wheel-state`.
#[derive(Debug, Clone)]
pub struct FollowWatch {
    rate_mps: f64,
    /// The actuator's whole radius range, m (the move assumed before any radius is known).
    range_m: f64,
    /// Latest recorded radius, m.
    last_radius_m: Option<f64>,
    /// The command being followed: commanded radius, when sent, the deadline, s.
    command: Option<(f64, f64, f64)>,
    /// Open radius divergence: start, last time, command radius, worst recorded radius.
    radius_open: Option<Divergence>,
    speed: Apart,
    pub divergences: Vec<Divergence>,
}

impl FollowWatch {
    /// `rate_mps`: the actuator's radius rate (rover config `actuator.rate_mps`);
    /// `range_m`: its radius range.
    pub fn new(rate_mps: f64, range_m: f64) -> FollowWatch {
        FollowWatch {
            rate_mps,
            range_m,
            last_radius_m: None,
            command: None,
            radius_open: None,
            speed: Apart::new(SPEED_APART_RAD_S),
            divergences: Vec::new(),
        }
    }

    /// The time the actuator needs from `from_m` to `to_m` plus the margin, s.
    pub fn allowed_s(&self, from_m: f64, to_m: f64) -> f64 {
        (to_m - from_m).abs() / self.rate_mps + FOLLOW_MARGIN_S
    }

    /// A wheel command of radius `r_m` sent at `t_s`.
    pub fn command(&mut self, t_s: f64, r_m: f64) {
        if self
            .command
            .is_some_and(|(c, _, _)| (c - r_m).abs() <= RADIUS_APART_M)
        {
            return; // a re-send of the same command keeps its deadline
        }
        self.close_radius();
        let deadline = t_s
            + match self.last_radius_m {
                Some(from) => self.allowed_s(from, r_m),
                None => self.allowed_s(0.0, self.range_m),
            };
        self.command = Some((r_m, t_s, deadline));
    }

    /// A recorded wheel_state at `t_s`: its (first) radius and the largest |Δω| against the
    /// simulated plant (`None` when nothing was compared).
    pub fn recorded(&mut self, t_s: f64, radius_m: Option<f64>, speed_diff: Option<f64>) {
        if let Some(r) = radius_m.filter(|r| r.is_finite()) {
            self.last_radius_m = Some(r);
            if let Some((c, sent, deadline)) = self.command {
                let off = (r - c).abs() > RADIUS_APART_M;
                if off && t_s > deadline {
                    let d = self.radius_open.get_or_insert(Divergence {
                        kind: "radius_not_following".into(),
                        start_s: deadline,
                        end_s: t_s,
                        detail: String::new(),
                    });
                    d.end_s = t_s;
                    d.detail = format!(
                        "recorded radius {r:.4} m, commanded {c:.4} m at {sent:.3} s (the \
                         actuator needs {:.3} s at {} m/s)",
                        deadline - sent - FOLLOW_MARGIN_S,
                        self.rate_mps
                    );
                } else if !off {
                    self.close_radius();
                }
            }
        }
        if let Some(d) = speed_diff {
            self.speed.sample(t_s, d);
        }
    }

    fn close_radius(&mut self) {
        if let Some(d) = self.radius_open.take() {
            if self.divergences.len() < MAX_PERIODS {
                self.divergences.push(d);
            }
        }
    }

    /// Closes open periods; the divergences in time order.
    pub fn finish(mut self) -> Vec<Divergence> {
        self.close_radius();
        let speed = std::mem::take(&mut self.speed).finish();
        for p in speed.periods {
            if p.end_s - p.start_s >= SPEED_GRACE_S && self.divergences.len() < MAX_PERIODS {
                self.divergences.push(Divergence {
                    kind: "speeds_apart".into(),
                    start_s: p.start_s,
                    end_s: p.end_s,
                    detail: format!(
                        "recorded wheel speeds apart from the simulated plant's by up to {:.3} \
                         rad/s",
                        p.max_abs_difference
                    ),
                });
            }
        }
        self.divergences
            .sort_by(|a, b| a.start_s.total_cmp(&b.start_s));
        self.divergences
    }
}

/// Everything watched on a recorded wheel_state channel.
#[derive(Debug, Clone)]
pub struct RecordedWatch {
    radius: Apart,
    speed: Apart,
    /// Only when the recorded state feeds the controller.
    follow: Option<FollowWatch>,
    max_radius: Option<(f64, f64)>,
    max_speed: Option<(f64, f64)>,
}

/// What [`RecordedWatch::finish`] found.
#[derive(Debug, Clone, Default)]
pub struct Watched {
    pub radius_apart: Vec<ApartPeriod>,
    pub angular_velocity_apart: Vec<ApartPeriod>,
    pub max_abs_radius_difference_at_s: Option<f64>,
    pub max_abs_angular_velocity_difference_at_s: Option<f64>,
    pub divergences: Vec<Divergence>,
}

impl RecordedWatch {
    /// `follow`: the actuator rate and range, m/s and m, when the recorded state feeds the
    /// controller.
    pub fn new(follow: Option<(f64, f64)>) -> RecordedWatch {
        RecordedWatch {
            radius: Apart::new(RADIUS_APART_M),
            speed: Apart::new(SPEED_APART_RAD_S),
            follow: follow.map(|(rate, range)| FollowWatch::new(rate, range)),
            max_radius: None,
            max_speed: None,
        }
    }

    /// A command of radius `r_m` sent at `t_s`.
    pub fn command(&mut self, t_s: f64, r_m: f64) {
        if let Some(f) = self.follow.as_mut() {
            f.command(t_s, r_m);
        }
    }

    /// A recorded message at `t_s`: its first radius and the largest |Δr|, |Δω| against
    /// the simulated plant (`None`: nothing to compare).
    pub fn recorded(
        &mut self,
        t_s: f64,
        radius_m: Option<f64>,
        radius_diff: Option<f64>,
        speed_diff: Option<f64>,
    ) {
        let worse = |m: &mut Option<(f64, f64)>, d: f64| {
            if d.is_finite() && m.is_none_or(|(v, _)| d.abs() > v) {
                *m = Some((d.abs(), t_s));
            }
        };
        if let Some(d) = radius_diff {
            self.radius.sample(t_s, d);
            worse(&mut self.max_radius, d);
        }
        if let Some(d) = speed_diff {
            self.speed.sample(t_s, d);
            worse(&mut self.max_speed, d);
        }
        if let Some(f) = self.follow.as_mut() {
            f.recorded(t_s, radius_m, speed_diff);
        }
    }

    pub fn finish(self) -> Watched {
        Watched {
            radius_apart: self.radius.finish().periods,
            angular_velocity_apart: self.speed.finish().periods,
            max_abs_radius_difference_at_s: self.max_radius.map(|m| m.1),
            max_abs_angular_velocity_difference_at_s: self.max_speed.map(|m| m.1),
            divergences: self.follow.map(FollowWatch::finish).unwrap_or_default(),
        }
    }
}

impl Divergence {
    /// The report's warning line.
    pub fn warning(&self) -> String {
        format!(
            "recorded wheel_state diverges ({}) from {:.3} s to {:.3} s: {}",
            self.kind, self.start_s, self.end_s, self.detail
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn apart_periods_open_and_close_on_the_threshold() {
        let mut a = Apart::new(1.0);
        for (t, d) in [(0.0, 0.5), (1.0, 2.0), (2.0, -3.0), (3.0, 0.1), (4.0, 5.0)] {
            a.sample(t, d);
        }
        let a = a.finish();
        assert_eq!(a.periods.len(), 2);
        assert_eq!((a.periods[0].start_s, a.periods[0].end_s), (1.0, 2.0));
        assert_eq!(a.periods[0].max_abs_difference, 3.0);
        assert_eq!((a.periods[1].start_s, a.periods[1].end_s), (4.0, 4.0));
    }

    #[test]
    fn a_radius_that_follows_in_time_is_no_divergence() {
        // 0.15 → 0.17 m at 0.01 m/s needs 2 s; the recorded radius arrives at 1.9 s.
        let mut w = FollowWatch::new(0.01, 0.04);
        w.recorded(0.0, Some(0.15), None);
        w.command(1.0, 0.17);
        assert!((w.allowed_s(0.15, 0.17) - 2.5).abs() < 1e-12);
        for i in 0..=40 {
            let t = 1.0 + i as f64 * 0.1;
            let r = (0.15 + 0.01 * (t - 1.0)).min(0.17);
            w.recorded(t, Some(r), Some(0.0));
        }
        assert!(w.finish().is_empty());
    }

    #[test]
    fn a_stale_radius_diverges_from_the_deadline_on() {
        let mut w = FollowWatch::new(0.01, 0.04);
        w.recorded(0.0, Some(0.15), None);
        w.command(1.0, 0.17);
        for i in 0..=100 {
            w.recorded(i as f64 * 0.1, Some(0.15), Some(0.0));
        }
        // A re-send at 6 s keeps the original deadline.
        w.command(6.0, 0.17);
        w.recorded(10.1, Some(0.15), None);
        let d = w.finish();
        assert_eq!(d.len(), 1, "{d:?}");
        assert_eq!(d[0].kind, "radius_not_following");
        // Deadline 1 + 2 + 0.5 = 3.5 s; the first late sample at 3.6 s.
        assert!((d[0].start_s - 3.5).abs() < 1e-9);
        assert!((d[0].end_s - 10.1).abs() < 1e-9);
        assert!(d[0].warning().contains("from 3.500 s to 10.100 s"));
    }

    #[test]
    fn speeds_apart_longer_than_the_grace_are_divergences() {
        let mut w = FollowWatch::new(0.01, 0.04);
        for i in 0..=30 {
            let t = i as f64 * 0.1;
            // apart 0.5–0.9 s (short), then from 1.5 s to 3.0 s (long)
            let d = if (0.45..0.95).contains(&t) || t >= 1.45 {
                2.0
            } else {
                0.0
            };
            w.recorded(t, None, Some(d));
        }
        let d = w.finish();
        assert_eq!(d.len(), 1, "{d:?}");
        assert_eq!(d[0].kind, "speeds_apart");
        assert!((d[0].start_s - 1.5).abs() < 1e-9 && (d[0].end_s - 3.0).abs() < 1e-9);
    }
}
