//! Goodness scoring of candidate wheels (thesis 4.6.2, reconstructed from Tables 4.4→4.5→4.6;
//! for each metric m and candidate i, G_i = 100·(1 − (m_i − m_min)/m_min); the
//! total is Σ w_m·G_i and the highest total wins. Stuck candidates are disqualified.

use serde::{Deserialize, Serialize};

use crate::error::{in_range, non_negative, Error, Result};

/// The three metrics of one candidate on one terrain (lower is better for each).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Metrics {
    /// Mean slip ratio (absolute), dimensionless.
    pub slip: f64,
    /// Mean effective ground pressure, Pa.
    pub egp_pa: f64,
    /// Mean electrical drive power, W.
    pub power_w: f64,
    /// The candidate got stuck (it is then disqualified).
    #[serde(default)]
    pub stuck: bool,
}

impl Metrics {
    /// Checks that every metric is finite and not negative, slip at most 1; `what` names
    /// the row.
    pub fn validate(&self, what: &str) -> Result<()> {
        crate::error::in_range(format!("{what}: slip"), self.slip, 0.0, 1.0)?;
        non_negative(format!("{what}: egp_pa"), self.egp_pa)?;
        non_negative(format!("{what}: power_w"), self.power_w)?;
        Ok(())
    }
}

/// Metric weights (default slip 5, EGP 1, power 1, as Table 4.5 needs) and the floors that
/// guard m_min near zero (a near-zero minimum would blow every other candidate's goodness up).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Weights {
    pub slip: f64,
    pub egp: f64,
    pub power: f64,
    /// Smallest m_min used for slip (default 0.01).
    #[serde(default = "default_slip_floor")]
    pub slip_floor: f64,
    /// Smallest m_min used for EGP, Pa (default 1).
    #[serde(default = "default_egp_floor")]
    pub egp_floor_pa: f64,
    /// Smallest m_min used for power, W (default 0.01).
    #[serde(default = "default_power_floor")]
    pub power_floor_w: f64,
}

fn default_slip_floor() -> f64 {
    0.01
}
fn default_egp_floor() -> f64 {
    1.0
}
fn default_power_floor() -> f64 {
    0.01
}

impl Default for Weights {
    fn default() -> Self {
        Weights {
            slip: 5.0,
            egp: 1.0,
            power: 1.0,
            slip_floor: default_slip_floor(),
            egp_floor_pa: default_egp_floor(),
            power_floor_w: default_power_floor(),
        }
    }
}

/// Largest metric weight (only ratios of weights matter).
pub const MAX_WEIGHT: f64 = 1e6;

impl Weights {
    /// Checks that weights and floors are finite; weights 0..[`MAX_WEIGHT`] with a positive
    /// sum.
    pub fn validate(&self) -> Result<()> {
        // Bounded so that a weighted sum of goodness values cannot overflow.
        in_range("weights: slip", self.slip, 0.0, MAX_WEIGHT)?;
        in_range("weights: egp", self.egp, 0.0, MAX_WEIGHT)?;
        in_range("weights: power", self.power, 0.0, MAX_WEIGHT)?;
        crate::error::positive("weights: slip_floor", self.slip_floor)?;
        crate::error::positive("weights: egp_floor_pa", self.egp_floor_pa)?;
        crate::error::positive("weights: power_floor_w", self.power_floor_w)?;
        if self.slip + self.egp + self.power <= 0.0 {
            return Err(Error::InvalidParameter {
                what: "weights".into(),
                value: 0.0,
                reason: "at least one weight must be greater than zero".into(),
            });
        }
        Ok(())
    }

    /// Parses `slip=5,egp=1,power=1` (any subset; the rest keep their defaults).
    pub fn parse(text: &str) -> Result<Weights> {
        let mut w = Weights::default();
        let mut seen: Vec<String> = Vec::new();
        for part in text.split(',').map(str::trim).filter(|p| !p.is_empty()) {
            if let Some((key, _)) = part.split_once('=') {
                let key = key.trim().to_string();
                if seen.contains(&key) {
                    return Err(Error::InvalidParameter {
                        what: format!("weights '{text}'"),
                        value: f64::NAN,
                        reason: format!("'{key}' is given twice; give each weight once"),
                    });
                }
                seen.push(key);
            }
            let (key, value) = part
                .split_once('=')
                .ok_or_else(|| Error::InvalidParameter {
                    what: format!("weights '{part}'"),
                    value: f64::NAN,
                    reason: "expected key=value with key slip, egp or power".into(),
                })?;
            let v: f64 = value.trim().parse().map_err(|_| Error::InvalidParameter {
                what: format!("weights: {key}"),
                value: f64::NAN,
                reason: format!("'{value}' is not a number"),
            })?;
            match key.trim() {
                "slip" => w.slip = v,
                "egp" => w.egp = v,
                "power" => w.power = v,
                other => {
                    return Err(Error::UnknownName {
                        kind: "weight",
                        name: other.to_string(),
                        known: "slip, egp, power".into(),
                    })
                }
            }
        }
        w.validate()?;
        Ok(w)
    }
}

/// Goodness of one candidate.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Goodness {
    pub slip: f64,
    pub egp: f64,
    pub power: f64,
    /// Σ w_m·G_m; `None` when the candidate is disqualified (stuck).
    pub total: Option<f64>,
}

/// G_i = 100·(1 − (m_i − m_min)/m_min) with m_min floored.
fn goodness(value: f64, min: f64, floor: f64) -> f64 {
    let m = min.max(floor);
    100.0 * (1.0 - (value - m) / m)
}

/// Scores candidates on one terrain. Minima are taken over the candidates that are not
/// stuck; stuck ones get a goodness but no total. Errors on NaN metrics.
pub fn score(metrics: &[Metrics], weights: &Weights) -> Result<Vec<Goodness>> {
    weights.validate()?;
    for (i, m) in metrics.iter().enumerate() {
        m.validate(&format!("candidate {}", i + 1))?;
    }
    // Minima over the live candidates; over all of them when every one is stuck, so that
    // the goodness values stay finite (the totals are None either way).
    let any_live = metrics.iter().any(|m| !m.stuck);
    let live = || metrics.iter().filter(move |m| !m.stuck || !any_live);
    let min = |f: fn(&Metrics) -> f64| live().map(f).fold(f64::INFINITY, f64::min);
    let (s0, e0, p0) = (min(|m| m.slip), min(|m| m.egp_pa), min(|m| m.power_w));
    let scored: Vec<Goodness> = metrics
        .iter()
        .map(|m| {
            let g_s = goodness(m.slip, s0, weights.slip_floor);
            let g_e = goodness(m.egp_pa, e0, weights.egp_floor_pa);
            let g_p = goodness(m.power_w, p0, weights.power_floor_w);
            Goodness {
                slip: g_s,
                egp: g_e,
                power: g_p,
                total: (!m.stuck)
                    .then_some(weights.slip * g_s + weights.egp * g_e + weights.power * g_p),
            }
        })
        .collect();
    // Metrics far apart (e.g. 1e300 Pa against 1 Pa) would overflow the sum and pick a
    // wrong winner.
    if let Some(i) = scored.iter().position(|g| {
        !(g.slip.is_finite() && g.egp.is_finite() && g.power.is_finite())
            || g.total.is_some_and(|t| !t.is_finite())
    }) {
        return Err(Error::NoSolution(format!(
            "candidate {}: its goodness overflows (metrics too far apart to compare)",
            i + 1
        )));
    }
    Ok(scored)
}

/// Index of the winner (highest total; the first on a tie), or `None` if all are stuck.
pub fn winner(goodness: &[Goodness]) -> Option<usize> {
    let mut best: Option<(usize, f64)> = None;
    for (i, g) in goodness.iter().enumerate() {
        if let Some(t) = g.total {
            if best.is_none_or(|(_, b)| t > b) {
                best = Some((i, t));
            }
        }
    }
    best.map(|(i, _)| i)
}
