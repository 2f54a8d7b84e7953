//! Rocker-bogie design optimisation of thesis §3.3: metrics (3.5–3.18), objective (3.19),
//! geometric trafficability (3.1–3.4), rover-length bound, load equalisation (3.20–3.24),
//! minimised with argmin's Nelder–Mead.
//!
//! Coordinates (Fig 3.7, 3.16): x from the front wheel centre backwards; x1 = front–middle and
//! x2 = middle–rear wheel spacing; the bogie carries the middle and rear wheels and pivots at
//! B = (xb, yb); A = (xa, ya) is the rocker–chassis pivot; G = (xg, yg) the centre of mass.
//!
//! Constraint handling: reparametrisation by projection. Nelder–Mead moves a free point u;
//! the cost is J(P(u)) + μ‖(u − P(u))/scale‖², where P maps u into the feasible set (clamps r
//! and b to their bounds and r to its largest feasible value, then x1, x2 to the interval the
//! wheel spacing and the length bound leave). Every evaluated design is feasible, the boundary
//! is reached exactly, and the penalty only stops the simplex drifting away from it.

use argmin::core::{CostFunction, Executor};
use argmin::solver::neldermead::NelderMead;
use serde::Serialize;

use super::scenario::{Scenario, Weights};
use crate::error::{positive, Error, Result};
use crate::physics::bekker;

/// Performance metrics of one wheel size in a scenario (3.5–3.19).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Metrics {
    /// Static sinkage (3.12, corrected exponent), m.
    pub sinkage_m: f64,
    /// Per-wheel compaction resistance (3.10), N.
    pub compaction_n: f64,
    /// Per-wheel bulldozing resistance (3.11), N.
    pub bulldozing_n: f64,
    /// Per-wheel gravitational resistance (3.13), N.
    pub gravitational_n: f64,
    /// Driving power of one wheel (3.7), W.
    pub wheel_power_w: f64,
    /// Total driving power Nw·P_driving + P_payloads (3.6), W.
    pub power_w: f64,
    /// Effective ground pressure (3.18), Pa.
    pub egp_pa: f64,
    /// Objective (3.19).
    pub objective: f64,
}

/// The optimum's design variables (3.1.3) as thesis Table 3.4 reports them: values for
/// r, b, x1, x2, xb, xg and bounds for the pivots (xa < xg, ya > yb, yb > yb_min; yg free).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Design {
    pub radius_m: f64,
    pub width_m: f64,
    pub x1_m: f64,
    pub x2_m: f64,
    /// Bogie pivot, (3.23).
    pub xb_m: f64,
    /// Centre of mass, (3.24).
    pub xg_m: f64,
    /// Upper bound of xa (Table 3.4: xa < xg).
    pub xa_max_m: f64,
    /// Lower bound of yb from (3.1) and (3.2); ya must exceed yb (3.4).
    pub yb_min_m: f64,
    /// The yb bound of the step case (3.1).
    pub yb_min_step_m: f64,
    /// The yb bound of the obstacle case (3.2).
    pub yb_min_obstacle_m: f64,
}

/// Constraint margins, m; every one is ≥ 0 for a feasible design (0: active).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Margins {
    /// L_rover − (x1 + x2 + 2r).
    pub length_m: f64,
    /// x1 − (2r + c).
    pub front_spacing_m: f64,
    /// x2 − (2r + c).
    pub rear_spacing_m: f64,
    /// x2 − (w + 2r), (3.3).
    pub obstacle_width_m: f64,
    /// x2 − √(h² + cx²): the bogie spans the step of (3.1) with the middle wheel on top.
    pub step_span_m: f64,
    /// r − r_min and r_max − r (bounds).
    pub radius_low_m: f64,
    pub radius_high_m: f64,
    /// b − b_min and b_max − b (bounds).
    pub width_low_m: f64,
    pub width_high_m: f64,
}

/// Result of [`optimize`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Optimum {
    pub scenario: String,
    pub design: Design,
    pub metrics: Metrics,
    pub margins: Margins,
    /// Nelder–Mead iterations over all restarts.
    pub iterations: u64,
}

/// Objective (3.19): (w1/w_p)·P + (1 − w1)·EGP/w_egp.
pub fn objective(weights: &Weights, power_w: f64, egp_pa: f64) -> f64 {
    weights.w1 / weights.w_p * power_w + (1.0 - weights.w1) * egp_pa / weights.w_egp
}

/// Metrics (3.5–3.19) of wheels of radius `radius_m` and width `width_m` in `scenario`, each
/// wheel carrying the average load M·g/Nw (3.17, load equalisation).
pub fn evaluate(scenario: &Scenario, radius_m: f64, width_m: f64) -> Result<Metrics> {
    evaluate_with(scenario, &scenario.spec.weights, radius_m, width_m)
}

/// [`evaluate`] with other weights (the w1 sweep of Fig 3.17).
pub fn evaluate_with(
    scenario: &Scenario,
    weights: &Weights,
    radius_m: f64,
    width_m: f64,
) -> Result<Metrics> {
    let s = &scenario.spec;
    let load = s.mass_kg * s.gravity_m_s2 / f64::from(s.wheels);
    let rg = bekker::gravitational_resistance(
        s.mass_kg,
        s.wheels,
        s.gravity_m_s2,
        s.slope_deg.to_radians(),
    )?;
    let res = bekker::resistances(&scenario.soil, load, radius_m, width_m, rg)?;
    let wheel_power =
        bekker::wheel_driving_power(res.total_n(), radius_m, s.speed_m_s, s.efficiency)?;
    let power = bekker::total_driving_power(s.wheels, wheel_power, s.payload_power_w);
    let egp =
        bekker::effective_ground_pressure(s.mass_kg, s.gravity_m_s2, s.wheels, radius_m, width_m)?;
    Ok(Metrics {
        sinkage_m: res.sinkage_m,
        compaction_n: res.compaction_n,
        bulldozing_n: res.bulldozing_n,
        gravitational_n: res.gravitational_n,
        wheel_power_w: wheel_power,
        power_w: power,
        egp_pa: egp,
        objective: objective(weights, power, egp),
    })
}

/// Load equalisation (3.23, 3.24): N1 = N2 = N3 in (3.20–3.22) gives
/// xb = x1 + x2/2 and xg = (2x1 + x2)/3.
pub fn load_equalised_pivots(x1_m: f64, x2_m: f64) -> (f64, f64) {
    (x1_m + x2_m / 2.0, (2.0 * x1_m + x2_m) / 3.0)
}

/// Where the step edge of Fig 3.8 sits relative to the rear wheel centre, (cx, cy): the rear
/// wheel touches the vertical face level with its centre when h ≥ r, else at the edge itself.
pub fn step_edge_offset(radius_m: f64, step_height_m: f64) -> (f64, f64) {
    let (r, h) = (radius_m, step_height_m);
    let cx = if h >= r {
        r
    } else {
        (h * (2.0 * r - h)).max(0.0).sqrt()
    };
    (cx, h - r)
}

/// Lowest bogie-pivot height yb for the step case, (3.1) rederived from Fig 3.8.
///
/// The rear wheel (centre P1, the origin) touches the face of a step of height h; the middle
/// wheel (P2) stands on top, so P2 − P1 = (d, h) with d = √(x2² − h²): the bogie is tilted by
/// α with cos α = d/x2, sin α = h/x2. B lies a = x1 + x2 − xb along the bogie from P1 and
/// e = yb − r above the wheel-centre line: B = (a cos α − e sin α, a sin α + e cos α). The step
/// edge E = (cx, cy) ([`step_edge_offset`]) must lie below the links P1–B and B–P2. For P1–B,
/// cx·By − cy·Bx > 0 ⇔ e(cx·d + cy·h) > a(cy·d − cx·h), so
///   yb > r + a(cy·d − cx·h)/(cx·d + cy·h),
/// which with cx = r, cy = h − r is the printed (3.1) after its typesetting damage
/// (numerator r²d + rh² − r²h + a·h·d − a·r·d − a·r·h over r·d + h² − r·h). B–P2 gives a
/// second linear bound in e, taken with the first. Err when the bogie cannot span the step;
/// h ≤ 0 (no step) gives yb_min = r.
pub fn step_pivot_height_min(
    radius_m: f64,
    x2_m: f64,
    rear_to_pivot_m: f64,
    step_height_m: f64,
) -> Result<f64> {
    let (r, x2, a, h) = (radius_m, x2_m, rear_to_pivot_m, step_height_m);
    if h <= 0.0 {
        // No step: nothing for the links to clear.
        return Ok(r);
    }
    let (cx, cy) = step_edge_offset(r, h);
    let d2 = x2 * x2 - h * h;
    if d2.is_nan() || d2 <= cx * cx {
        return Err(Error::NoSolution(format!(
            "bogie of length x2 = {x2} m cannot carry the middle wheel onto a {h} m step (3.1)"
        )));
    }
    let d = d2.sqrt();
    let (cos_a, sin_a) = (d / x2, h / x2);
    let pivot = |e: f64| (a * cos_a - e * sin_a, a * sin_a + e * cos_a);
    // E below the line P1→B: cross(B − P1, E − P1) < 0, linear in e.
    let cross1 = |e: f64| {
        let (bx, by) = pivot(e);
        bx * cy - by * cx
    };
    // E below the line B→P2: cross(P2 − B, E − B) < 0, linear in e.
    let cross2 = |e: f64| {
        let (bx, by) = pivot(e);
        (d - bx) * (cy - by) - (h - by) * (cx - bx)
    };
    // Both crosses fall with e (slopes −(cx·d + cy·h)/x2 and −r·sin α − (d − cx)·cos α).
    let root = |f: &dyn Fn(f64) -> f64| {
        let (f0, f1) = (f(0.0), f(1.0));
        let slope = f1 - f0;
        (slope < 0.0).then(|| -f0 / slope)
    };
    let fail = || {
        Error::NoSolution(format!(
            "no bogie-pivot height clears a {h} m step with x2 = {x2} m, r = {r} m (3.1)"
        ))
    };
    let (e1, e2) = root(&cross1).zip(root(&cross2)).ok_or_else(fail)?;
    let e = e1.max(e2).max(0.0);
    // The sign tests above assume B lies between the wheel centres along the ground.
    let (bx, _) = pivot(e);
    if !(bx > 0.0 && bx < d) {
        return Err(fail());
    }
    Ok(r + e)
}

/// Lowest bogie-pivot height yb for the obstacle case (3.2): the link from B down to the
/// middle wheel, which has just come off an obstacle of height h, must pass above the
/// obstacle's edge one radius behind the middle wheel centre: yb > (h − r)(xb − x1)/r + r.
pub fn obstacle_pivot_height_min(
    radius_m: f64,
    middle_to_pivot_m: f64,
    obstacle_height_m: f64,
) -> f64 {
    (obstacle_height_m - radius_m) * middle_to_pivot_m / radius_m + radius_m
}

/// Wheel-spacing lower bounds (x1_min, x2_min) at radius r: 2r + c for both (Fig 3.7), with
/// (3.3) x2 ≥ w + 2r and the step span x2 > √(h² + cx²) of (3.1) on the bogie.
fn spacing_min(scenario: &Scenario, r: f64) -> (f64, f64) {
    let t = &scenario.spec.trafficability;
    let pitch = (2.0 + t.motor_mount_over_radius) * r;
    let (cx, _) = step_edge_offset(r, t.step_height_m);
    let span = (t.step_height_m.powi(2) + cx * cx).sqrt() * (1.0 + 1e-9);
    (pitch, pitch.max(t.obstacle_width_m + 2.0 * r).max(span))
}

/// Largest feasible radius: the bounds' maximum or the length bound x1 + x2 + 2r ≤ L.
fn radius_max(scenario: &Scenario) -> Result<f64> {
    let [lo, hi] = scenario.spec.bounds.radius_m;
    let len = scenario.spec.max_length_m;
    let need = |r: f64| {
        let (a, b) = spacing_min(scenario, r);
        a + b + 2.0 * r
    };
    if need(lo) > len {
        return Err(Error::NoSolution(format!(
            "scenario '{}': even r = {lo} m needs a rover {:.4} m long, over max_length_m = {len}",
            scenario.spec.name,
            need(lo)
        )));
    }
    if need(hi) <= len {
        return Ok(hi);
    }
    let (mut a, mut b) = (lo, hi);
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if need(m) <= len {
            a = m;
        } else {
            b = m;
        }
    }
    Ok(a)
}

/// Projects u = (r, b, x1, x2) into the feasible set (see the module doc).
fn project(scenario: &Scenario, r_max: f64, u: &[f64]) -> [f64; 4] {
    let s = &scenario.spec;
    let at = |i: usize| u.get(i).copied().unwrap_or(f64::NAN);
    let clamp = |v: f64, lo: f64, hi: f64| {
        if v.is_nan() {
            lo
        } else {
            v.clamp(lo, hi.max(lo))
        }
    };
    let r = clamp(at(0), s.bounds.radius_m[0], r_max);
    let b = clamp(at(1), s.bounds.width_m[0], s.bounds.width_m[1]);
    let (x1_min, x2_min) = spacing_min(scenario, r);
    let room = s.max_length_m - 2.0 * r;
    let x1 = clamp(at(2), x1_min, room - x2_min);
    let x2 = clamp(at(3), x2_min, room - x1);
    [r, b, x1, x2]
}

/// Design variables, margins and metrics of a feasible (r, b, x1, x2).
pub fn assess(
    scenario: &Scenario,
    r: f64,
    b: f64,
    x1: f64,
    x2: f64,
) -> Result<(Design, Margins, Metrics)> {
    positive("x1 (m)", x1)?;
    positive("x2 (m)", x2)?;
    let s = &scenario.spec;
    let t = &s.trafficability;
    let metrics = evaluate(scenario, r, b)?;
    let (xb, xg) = load_equalised_pivots(x1, x2);
    let yb_step = step_pivot_height_min(r, x2, x1 + x2 - xb, t.step_height_m)?;
    let yb_obst = obstacle_pivot_height_min(r, xb - x1, t.obstacle_height_m);
    let (cx, _) = step_edge_offset(r, t.step_height_m);
    let pitch = (2.0 + t.motor_mount_over_radius) * r;
    let design = Design {
        radius_m: r,
        width_m: b,
        x1_m: x1,
        x2_m: x2,
        xb_m: xb,
        xg_m: xg,
        xa_max_m: xg,
        yb_min_m: yb_step.max(yb_obst),
        yb_min_step_m: yb_step,
        yb_min_obstacle_m: yb_obst,
    };
    let margins = Margins {
        length_m: s.max_length_m - (x1 + x2 + 2.0 * r),
        front_spacing_m: x1 - pitch,
        rear_spacing_m: x2 - pitch,
        obstacle_width_m: x2 - (t.obstacle_width_m + 2.0 * r),
        step_span_m: x2 - (t.step_height_m.powi(2) + cx * cx).sqrt(),
        radius_low_m: r - s.bounds.radius_m[0],
        radius_high_m: s.bounds.radius_m[1] - r,
        width_low_m: b - s.bounds.width_m[0],
        width_high_m: s.bounds.width_m[1] - b,
    };
    Ok((design, margins, metrics))
}

/// Settings of [`minimize_projected`].
#[derive(Debug, Clone, Copy)]
pub struct SearchSettings {
    /// Iteration cap of one Nelder–Mead run.
    pub max_iters: u64,
    /// Runs; each restarts from the best point with a simplex shrunk tenfold.
    pub restarts: u32,
    /// Termination: standard deviation of the simplex costs, relative to 1 + |cost(x0)|.
    pub sd_tolerance: f64,
    /// Weight μ of the distance-to-feasible-set penalty, relative to 1 + |cost(x0)|.
    pub penalty: f64,
}

impl Default for SearchSettings {
    fn default() -> Self {
        SearchSettings {
            max_iters: 4000,
            restarts: 3,
            sd_tolerance: 1e-13,
            penalty: 1.0,
        }
    }
}

struct Projected<'a> {
    cost: &'a dyn Fn(&[f64]) -> f64,
    project: &'a dyn Fn(&[f64]) -> Vec<f64>,
    scale: Vec<f64>,
    mu: f64,
}

impl CostFunction for Projected<'_> {
    type Param = Vec<f64>;
    type Output = f64;
    fn cost(&self, u: &Vec<f64>) -> std::result::Result<f64, argmin::core::Error> {
        let p = (self.project)(u);
        let dist: f64 = u
            .iter()
            .zip(&p)
            .zip(&self.scale)
            .map(|((a, b), s)| ((a - b) / s).powi(2))
            .sum();
        let c = (self.cost)(&p);
        // A non-finite cost (a failed evaluation) is treated as very bad, not as an error.
        Ok(if c.is_finite() {
            c + self.mu * dist
        } else {
            f64::MAX / 4.0
        })
    }
}

/// Minimises `cost` over the set that `project` maps onto, by Nelder–Mead (argmin) on
/// cost(P(u)) + μ‖(u − P(u))/step‖² from `x0` with initial simplex steps `step`.
/// Returns the projected minimiser, its cost and the iterations used.
pub fn minimize_projected(
    cost: &dyn Fn(&[f64]) -> f64,
    project: &dyn Fn(&[f64]) -> Vec<f64>,
    x0: &[f64],
    step: &[f64],
    settings: SearchSettings,
) -> Result<(Vec<f64>, f64, u64)> {
    if x0.is_empty() || x0.len() != step.len() || step.iter().any(|s| !(s.is_finite() && *s > 0.0))
    {
        return Err(Error::NoSolution(
            "Nelder-Mead needs a start point and one positive step per variable".into(),
        ));
    }
    let scale0 = 1.0 + cost(&project(x0)).abs();
    let scale0 = if scale0.is_finite() { scale0 } else { 1.0 };
    let mu = settings.penalty * scale0;
    let mut best = project(x0);
    let mut iterations = 0;
    let mut shrink = 1.0;
    for _ in 0..settings.restarts.max(1) {
        let mut simplex = vec![best.clone()];
        for (i, s) in step.iter().enumerate() {
            let mut v = best.clone();
            if let Some(x) = v.get_mut(i) {
                *x += s * shrink;
            }
            simplex.push(v);
        }
        let solver = NelderMead::new(simplex)
            .with_sd_tolerance(settings.sd_tolerance * scale0)
            .map_err(|e| Error::NoSolution(format!("Nelder-Mead setup: {e}")))?;
        let problem = Projected {
            cost,
            project,
            scale: step.to_vec(),
            mu,
        };
        let res = Executor::new(problem, solver)
            .configure(|st| st.max_iters(settings.max_iters))
            .run()
            .map_err(|e| Error::NoSolution(format!("Nelder-Mead: {e}")))?;
        let state = res.state();
        iterations += state.iter;
        if let Some(p) = state.best_param.as_ref() {
            best = project(p);
        }
        shrink *= 0.1;
    }
    let c = cost(&best);
    Ok((best, c, iterations))
}

/// Optimises the wheel size and rocker-bogie spacing of `scenario` (thesis Tables 3.4, 3.5).
pub fn optimize(scenario: &Scenario) -> Result<Optimum> {
    optimize_with(scenario, SearchSettings::default())
}

/// [`optimize`] with explicit search settings.
pub fn optimize_with(scenario: &Scenario, settings: SearchSettings) -> Result<Optimum> {
    let s = &scenario.spec;
    let r_max = radius_max(scenario)?;
    let proj = |u: &[f64]| project(scenario, r_max, u).to_vec();
    let cost = |p: &[f64]| match p {
        [r, b, ..] => evaluate(scenario, *r, *b)
            .map(|m| m.objective)
            .unwrap_or(f64::NAN),
        _ => f64::NAN,
    };
    let [rlo, _] = s.bounds.radius_m;
    let [blo, bhi] = s.bounds.width_m;
    let r0 = 0.5 * (rlo + r_max);
    let (x1m, x2m) = spacing_min(scenario, r0);
    let slack = (s.max_length_m - 2.0 * r0 - x1m - x2m).max(0.0);
    let x0 = [
        r0,
        0.5 * (blo + bhi),
        x1m + 0.25 * slack,
        x2m + 0.25 * slack,
    ];
    let step = [
        0.25 * (r_max - rlo).max(1e-6),
        0.25 * (bhi - blo),
        0.25 * slack.max(1e-3 * s.max_length_m),
        0.25 * slack.max(1e-3 * s.max_length_m),
    ];
    let (best, _, iterations) = minimize_projected(&cost, &proj, &x0, &step, settings)?;
    let [r, b, x1, x2] = project(scenario, r_max, &best);
    let (design, margins, metrics) = assess(scenario, r, b, x1, x2)?;
    Ok(Optimum {
        scenario: s.name.clone(),
        design,
        metrics,
        margins,
        iterations,
    })
}
