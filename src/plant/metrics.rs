//! The stuck rule, one for the plant's run metrics, the table's candidates and the bag replay.
//!
//! While the motors drive (some |duty| > 1 %), the rover is stuck when for 2 s either every
//! wheel in contact slips at 0.9 or more (spinning in place; a wheel spinning forward while
//! the rover slides back has slip above 1), or the bogie pivot advanced less than 5 mm in the
//! commanded direction (stalled, or sliding back against the drive). Progress windows start
//! when the drive starts or reverses, so a start from standstill is not a stall.

use std::collections::VecDeque;

use super::state::WheelState;

/// Slip at or above which a wheel counts as spinning in place.
pub const STUCK_SLIP: f64 = 0.9;
/// How long either condition must last, s.
pub const STUCK_WINDOW_S: f64 = 2.0;
/// Least progress along the commanded direction over the window, m.
pub const STUCK_PROGRESS_M: f64 = 0.005;
/// Sampling of the pivot position for the progress test, s.
const TRACK_EVERY_S: f64 = 0.1;

/// Why a stretch counts as stuck.
pub const REASON_SLIP: &str = "slip >= 0.9 on every wheel in contact for 2 s";
pub const REASON_PROGRESS: &str =
    "under 5 mm of progress in the commanded direction in 2 s while driving";

/// Feeds on every step's outputs; says whether (and since when) the rover is stuck.
#[derive(Debug, Clone, Default)]
pub struct StuckDetector {
    slipping_since: Option<f64>,
    stalled_since: Option<f64>,
    /// (t, x_B) every 0.1 s over the last window, while driving in one direction.
    track: VecDeque<(f64, f64)>,
    /// Drive direction of the samples in `track`.
    track_direction: f64,
    ever: bool,
}

impl StuckDetector {
    pub fn new() -> StuckDetector {
        StuckDetector::default()
    }

    /// One step at time `t` with the duties in force, the pivot's x and the wheels; returns
    /// the start time and reason of the stuck stretch under way, if any.
    pub fn update(
        &mut self,
        t: f64,
        duty: &[f64; 3],
        pivot_x_m: f64,
        wheels: &[WheelState; 3],
    ) -> Option<(f64, &'static str)> {
        let driving = duty.iter().any(|d| d.abs() > 1.0);
        let sum: f64 = duty.iter().sum();
        let direction = if sum > 0.0 {
            1.0
        } else if sum < 0.0 {
            -1.0
        } else {
            0.0
        };
        let mut in_contact = wheels.iter().filter(|w| w.in_contact).peekable();
        let slipping =
            driving && in_contact.peek().is_some() && in_contact.all(|w| w.slip >= STUCK_SLIP);
        self.slipping_since = if slipping {
            Some(self.slipping_since.unwrap_or(t))
        } else {
            None
        };
        // Progress counts only while driving, and in one direction: a start from standstill
        // or a reversal opens a new window.
        if !driving || direction != self.track_direction {
            self.track.clear();
            self.track_direction = direction;
        }
        let last = self.track.back().map_or(f64::NEG_INFINITY, |p| p.0);
        if !driving {
            self.stalled_since = None;
        } else if t - last >= TRACK_EVERY_S - 1e-9 {
            self.track.push_back((t, pivot_x_m));
            while self
                .track
                .front()
                .is_some_and(|p| t - p.0 > STUCK_WINDOW_S + 1e-9)
            {
                self.track.pop_front();
            }
            let stalled = driving
                && self.track.front().is_some_and(|p| {
                    let progress = if direction == 0.0 {
                        (pivot_x_m - p.1).abs()
                    } else {
                        direction * (pivot_x_m - p.1)
                    };
                    t - p.0 >= STUCK_WINDOW_S - 1e-9 && progress < STUCK_PROGRESS_M
                });
            self.stalled_since = if stalled {
                Some(self.stalled_since.unwrap_or(t - STUCK_WINDOW_S))
            } else {
                None
            };
        }
        let slip = self
            .slipping_since
            .filter(|s| t - s >= STUCK_WINDOW_S - 1e-9)
            .map(|s| (s, REASON_SLIP));
        let now = slip.or(self.stalled_since.map(|s| (s, REASON_PROGRESS)));
        self.ever |= now.is_some();
        now
    }

    /// Whether any stretch so far was stuck.
    pub fn ever_stuck(&self) -> bool {
        self.ever
    }
}
