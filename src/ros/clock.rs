//! The node's time: the wall clock, or with `use_sim_time` the last `/clock`
//! (`rosgraph_msgs/msg/Clock`) received, as rclcpp does. Until the first `/clock` there is no
//! time at all and the node waits.

use std::time::{SystemTime, UNIX_EPOCH};

use crate::msgs::Clock;

/// Wall-clock time, ns since the epoch.
pub fn wall_ns() -> u64 {
    SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map(|d| u64::try_from(d.as_nanos()).unwrap_or(u64::MAX))
        .unwrap_or(0)
}

/// Wall or simulated time, ns.
#[derive(Debug, Clone)]
pub struct NodeClock {
    simulated: bool,
    last: Option<u64>,
}

impl NodeClock {
    pub fn new(use_sim_time: bool) -> NodeClock {
        NodeClock {
            simulated: use_sim_time,
            last: None,
        }
    }

    pub fn simulated(&self) -> bool {
        self.simulated
    }

    /// Takes a `/clock` sample (ignored on wall time); returns its time.
    pub fn on_clock(&mut self, c: &Clock) -> u64 {
        let ns = c.clock.as_nanos();
        if self.simulated {
            self.last = Some(ns);
        }
        ns
    }

    /// Now, or `None` on simulated time before the first `/clock`.
    pub fn now(&self) -> Option<u64> {
        if self.simulated {
            self.last
        } else {
            Some(wall_ns())
        }
    }

    /// Now; 0 on simulated time before the first `/clock`.
    pub fn now_ns(&self) -> u64 {
        self.now().unwrap_or(0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::msgs::Time;

    #[test]
    fn simulated_time_is_the_last_clock_and_absent_before_it() {
        let mut c = NodeClock::new(true);
        assert_eq!(c.now(), None);
        let t = Clock {
            clock: Time {
                sec: 12,
                nanosec: 500,
            },
        };
        assert_eq!(c.on_clock(&t), 12_000_000_500);
        assert_eq!(c.now(), Some(12_000_000_500));
        let mut w = NodeClock::new(false);
        w.on_clock(&t);
        assert!(
            w.now_ns() > 1_600_000_000_000_000_000,
            "wall time ignores /clock"
        );
    }
}
