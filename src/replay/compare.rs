//! A replay report against a baseline report (pure): each gated metric with its tolerance,
//! absolute (`0.02`) or relative to the baseline (`5%`).

use std::collections::BTreeMap;
use std::fmt;

use serde::Serialize;
use serde_json::Value;

use crate::error::{Error, Result};

/// How far a metric may move from its baseline.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "kind", content = "value", rename_all = "snake_case")]
pub enum Tolerance {
    /// Absolute, in the metric's unit.
    Absolute(f64),
    /// Fraction of |baseline| (`5%` is 0.05).
    Relative(f64),
}

impl Tolerance {
    /// The largest |now − baseline| allowed.
    pub fn limit(&self, baseline: f64) -> f64 {
        match *self {
            Tolerance::Absolute(a) => a,
            Tolerance::Relative(f) => f * baseline.abs(),
        }
    }

    /// `5%` or `0.02`; non-negative and finite.
    pub fn parse(key: &str, text: &str) -> Result<Tolerance> {
        let t = text.trim();
        let bad = |reason: &str| Error::InvalidParameter {
            what: format!("--tolerance {key}"),
            value: f64::NAN,
            reason: format!("'{text}': {reason}"),
        };
        let (num, rel) = match t.strip_suffix('%') {
            Some(n) => (n.trim(), true),
            None => (t, false),
        };
        let v: f64 = num
            .parse()
            .map_err(|_| bad("give a number (absolute) or a percentage such as 5%"))?;
        if !v.is_finite() || v < 0.0 {
            return Err(bad("must be finite and not negative"));
        }
        Ok(if rel {
            Tolerance::Relative(v / 100.0)
        } else {
            Tolerance::Absolute(v)
        })
    }
}

impl fmt::Display for Tolerance {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Tolerance::Absolute(a) => write!(f, "{a}"),
            Tolerance::Relative(r) => write!(f, "{}%", r * 100.0),
        }
    }
}

/// A gated metric: its name on the command line, how it is read from a report, its default
/// tolerance.
pub struct Metric {
    pub name: &'static str,
    /// The report field it comes from.
    pub field: &'static str,
    pub default: Tolerance,
    read: fn(&Value, &str) -> Option<f64>,
}

fn num(r: &Value, field: &str) -> Option<f64> {
    r.get(field).and_then(Value::as_f64)
}

/// The gated metrics and their default tolerances (README "Replay in CI").
pub const METRICS: &[Metric] = &[
    Metric {
        name: "energy",
        field: "energy_j",
        default: Tolerance::Relative(0.05),
        read: num,
    },
    Metric {
        name: "mean_power",
        field: "mean_power_w",
        default: Tolerance::Relative(0.05),
        read: num,
    },
    Metric {
        name: "mean_slip",
        field: "mean_slip",
        default: Tolerance::Absolute(0.02),
        read: num,
    },
    Metric {
        name: "max_slip",
        field: "max_slip",
        default: Tolerance::Absolute(0.05),
        read: num,
    },
    Metric {
        name: "mean_egp",
        field: "mean_egp_pa",
        default: Tolerance::Relative(0.05),
        read: num,
    },
    Metric {
        name: "distance",
        field: "distance_m",
        default: Tolerance::Relative(0.05),
        read: num,
    },
    Metric {
        name: "reconfigurations",
        field: "reconfiguration_count",
        default: Tolerance::Absolute(0.0),
        read: num,
    },
    Metric {
        name: "stuck_events",
        field: "stuck_events",
        default: Tolerance::Absolute(0.0),
        read: |r, f| r.get(f)?.as_array().map(|a| a.len() as f64),
    },
    Metric {
        name: "actuator_moving",
        field: "actuator_moving_s",
        default: Tolerance::Relative(0.10),
        read: num,
    },
    Metric {
        name: "simulated",
        field: "simulated_s",
        default: Tolerance::Absolute(0.01),
        read: num,
    },
    Metric {
        name: "plant_stopped",
        field: "plant_stopped_at_s",
        default: Tolerance::Absolute(0.0),
        read: |r, f| match r.get(f) {
            Some(Value::Null) | None => Some(0.0),
            Some(_) => Some(1.0),
        },
    },
];

/// The tolerance of every metric: the defaults, overridden by `--tolerance` entries.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Tolerances(pub BTreeMap<String, Tolerance>);

impl Default for Tolerances {
    fn default() -> Self {
        Tolerances(
            METRICS
                .iter()
                .map(|m| (m.name.to_string(), m.default))
                .collect(),
        )
    }
}

impl Tolerances {
    /// Applies `energy=5%,mean_slip=0.02,…` over the defaults; an unknown metric or a bad
    /// value is an error naming it.
    pub fn with(mut self, spec: &str) -> Result<Tolerances> {
        for item in spec.split(',').map(str::trim).filter(|s| !s.is_empty()) {
            let Some((k, v)) = item.split_once('=') else {
                return Err(Error::InvalidParameter {
                    what: "--tolerance".into(),
                    value: f64::NAN,
                    reason: format!("'{item}': give METRIC=VALUE, e.g. energy=5%"),
                });
            };
            let k = k.trim();
            if !METRICS.iter().any(|m| m.name == k) {
                let names: Vec<&str> = METRICS.iter().map(|m| m.name).collect();
                return Err(Error::InvalidParameter {
                    what: "--tolerance".into(),
                    value: f64::NAN,
                    reason: format!("unknown metric '{k}'; known: {}", names.join(", ")),
                });
            }
            self.0.insert(k.to_string(), Tolerance::parse(k, v)?);
        }
        Ok(self)
    }
}

/// One metric of one bag against its baseline.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MetricDiff {
    pub metric: String,
    pub baseline: Option<f64>,
    pub now: Option<f64>,
    /// Largest |now − baseline| allowed.
    pub limit: f64,
    pub tolerance: Tolerance,
    pub passed: bool,
}

/// Compares every metric of `now` with `baseline` (report JSON objects). A metric missing
/// from either, or non-finite, fails.
pub fn compare(baseline: &Value, now: &Value, tol: &Tolerances) -> Vec<MetricDiff> {
    METRICS
        .iter()
        .map(|m| {
            let tolerance = tol.0.get(m.name).copied().unwrap_or(m.default);
            let b = (m.read)(baseline, m.field).filter(|v| v.is_finite());
            let n = (m.read)(now, m.field).filter(|v| v.is_finite());
            let limit = b.map_or(0.0, |b| tolerance.limit(b));
            // A hair of slack for the decimal round trip of the baseline file.
            let passed = matches!((b, n), (Some(b), Some(n))
                if (n - b).abs() <= limit + 1e-9 * b.abs().max(1.0));
            MetricDiff {
                metric: m.name.to_string(),
                baseline: b,
                now: n,
                limit,
                tolerance,
                passed,
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    fn report(energy: f64, reconf: u64, stuck: usize) -> Value {
        json!({"energy_j": energy, "mean_power_w": 10.0, "mean_slip": 0.1, "max_slip": 0.2,
               "mean_egp_pa": 5000.0, "distance_m": 3.0, "reconfiguration_count": reconf,
               "stuck_events": vec![json!({}); stuck], "actuator_moving_s": 2.0,
               "simulated_s": 30.0, "plant_stopped_at_s": null})
    }

    #[test]
    fn tolerances_parse_absolute_and_percent_and_name_bad_keys() {
        assert_eq!(
            Tolerance::parse("energy", "5%").unwrap(),
            Tolerance::Relative(0.05)
        );
        assert_eq!(
            Tolerance::parse("mean_slip", " 0.02 ").unwrap(),
            Tolerance::Absolute(0.02)
        );
        let e = Tolerance::parse("energy", "-1").unwrap_err().to_string();
        assert!(e.contains("energy") && e.contains("-1"), "{e}");
        let e = Tolerances::default()
            .with("enrgy=5%")
            .unwrap_err()
            .to_string();
        assert!(e.contains("enrgy") && e.contains("energy"), "{e}");
        let e = Tolerances::default()
            .with("energy")
            .unwrap_err()
            .to_string();
        assert!(e.contains("METRIC=VALUE"), "{e}");
        let t = Tolerances::default()
            .with("energy=1%, reconfigurations=2")
            .unwrap();
        assert_eq!(t.0["energy"], Tolerance::Relative(0.01));
        assert_eq!(t.0["reconfigurations"], Tolerance::Absolute(2.0));
        assert_eq!(t.0["mean_slip"], Tolerance::Absolute(0.02));
    }

    #[test]
    fn a_metric_fails_exactly_when_it_leaves_its_tolerance() {
        let t = Tolerances::default();
        let base = report(100.0, 3, 0);
        assert!(compare(&base, &base, &t).iter().all(|d| d.passed));
        // 5 % of 100 J is 5 J: 104.9 passes, 105.1 fails.
        let d = compare(&base, &report(104.9, 3, 0), &t);
        assert!(d.iter().all(|d| d.passed));
        let d = compare(&base, &report(105.1, 3, 0), &t);
        let failed: Vec<&str> = d
            .iter()
            .filter(|d| !d.passed)
            .map(|d| d.metric.as_str())
            .collect();
        assert_eq!(failed, ["energy"]);
        let e = d.iter().find(|d| d.metric == "energy").unwrap();
        assert_eq!(
            (e.baseline, e.now, e.limit),
            (Some(100.0), Some(105.1), 5.0)
        );
        // Counts have zero tolerance by default.
        let d = compare(&base, &report(100.0, 4, 1), &t);
        let failed: Vec<&str> = d
            .iter()
            .filter(|d| !d.passed)
            .map(|d| d.metric.as_str())
            .collect();
        assert_eq!(failed, ["reconfigurations", "stuck_events"]);
    }

    #[test]
    fn a_missing_metric_fails() {
        let base = json!({"energy_j": 1.0});
        let d = compare(&base, &report(1.0, 0, 0), &Tolerances::default());
        let e = d.iter().find(|d| d.metric == "mean_slip").unwrap();
        assert!(!e.passed && e.baseline.is_none());
        assert!(d.iter().find(|d| d.metric == "energy").unwrap().passed);
    }
}
