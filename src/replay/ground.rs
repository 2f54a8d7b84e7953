//! The ground under the replayed rover, built from the recorded terrain stream.
//!
//! A bag only says what the classifier saw, not where, so the replay lays the ground down as
//! the rover drives: each terrain message whose soil, slope or obstacle differs from the last
//! one applied replaces the ground from the rover's current front-wheel contact onward with
//! that soil and a straight incline at `slope_deg`, starting at the current ground height
//! (the profile stays continuous); an `obstacle_height_m` > 0 adds one half-sine bump of that
//! height and [`BUMP_LENGTH_M`] long, starting [`BUMP_LEAD_M`] ahead of the front wheel's
//! contact, on top of the incline. A bump already laid stays: a change that arrives while
//! the rover has not yet passed it starts where the bump ends. Behind the rover the ground is kept for
//! [`KEEP_BEHIND_M`] and dropped beyond, so memory does not grow with the drive.

use crate::error::Result;
use crate::msgs::TerrainClass;
use crate::physics::Soil;
use crate::plant::Terrain;
use crate::table::Table;

/// Length of an obstacle bump, m (the plant's `bump:` default, thesis 4.5.2).
pub const BUMP_LENGTH_M: f64 = 1.2;
/// Gap between the front wheel's contact and the start of a bump, m.
pub const BUMP_LEAD_M: f64 = 0.3;
/// How far ahead each change lays the ground, m.
pub const HORIZON_M: f64 = 5000.0;
/// Ground kept behind the rear wheel, m.
pub const KEEP_BEHIND_M: f64 = 20.0;
/// Sampling of a bump, m.
const SAMPLE_M: f64 = 0.01;

/// What one terrain message says about the ground.
#[derive(Debug, Clone, PartialEq)]
pub struct GroundSpec {
    pub soil: Soil,
    pub slope_deg: f64,
    pub obstacle_height_m: f64,
}

/// The ground laid so far: vertices (x increasing) and soil segments.
#[derive(Debug, Clone)]
pub struct Ground {
    vertices: Vec<[f64; 2]>,
    segments: Vec<(f64, f64, Soil)>,
    last: GroundSpec,
    /// End of the last bump laid; later changes start no earlier.
    bump_end_m: f64,
}

impl Ground {
    /// Ground for a rover whose rear wheel is at `rear_x` and front contact at `front_x`:
    /// flat on `spec.soil` under the rover, then `spec` from `front_x` on.
    pub fn new(spec: GroundSpec, rear_x: f64, front_x: f64) -> Ground {
        let start = rear_x.min(front_x) - KEEP_BEHIND_M;
        let mut g = Ground {
            vertices: vec![[start, 0.0], [front_x, 0.0]],
            segments: vec![(start, front_x, spec.soil.clone())],
            last: spec.clone(),
            bump_end_m: f64::NEG_INFINITY,
        };
        g.lay(front_x, &spec);
        g
    }

    /// The spec last applied.
    pub fn current(&self) -> &GroundSpec {
        &self.last
    }

    /// Ground height at `x` (linear between vertices, flat beyond the ends).
    pub fn height(&self, x: f64) -> f64 {
        let i = self.vertices.partition_point(|p| p[0] <= x);
        match (
            i.checked_sub(1).and_then(|k| self.vertices.get(k)),
            self.vertices.get(i),
        ) {
            (Some(a), Some(b)) => a[1] + (b[1] - a[1]) * (x - a[0]) / (b[0] - a[0]),
            (Some(a), None) => a[1],
            (None, Some(b)) => b[1],
            (None, None) => 0.0,
        }
    }

    /// Applies `spec` from `front_x` on (see the module doc); returns false when it equals
    /// the spec last applied (nothing changes). Drops the ground far behind `rear_x`.
    pub fn apply(&mut self, spec: &GroundSpec, rear_x: f64, front_x: f64) -> bool {
        if *spec == self.last {
            return false;
        }
        self.lay(front_x.max(self.bump_end_m), spec);
        self.last = spec.clone();
        self.prune(rear_x - KEEP_BEHIND_M);
        true
    }

    fn lay(&mut self, x0: f64, spec: &GroundSpec) {
        let y0 = self.height(x0);
        self.vertices.retain(|p| p[0] < x0 - 1e-9);
        self.vertices.push([x0, y0]);
        let tan = spec.slope_deg.to_radians().tan();
        let line = |x: f64| y0 + tan * (x - x0);
        if spec.obstacle_height_m > 0.0 {
            let xb = x0 + BUMP_LEAD_M;
            self.vertices.push([xb, line(xb)]);
            let n = (BUMP_LENGTH_M / SAMPLE_M).ceil() as usize;
            for i in 1..=n {
                let u = BUMP_LENGTH_M * i as f64 / n as f64;
                let bump =
                    spec.obstacle_height_m * (std::f64::consts::PI * u / BUMP_LENGTH_M).sin();
                self.vertices.push([xb + u, line(xb + u) + bump]);
            }
            self.bump_end_m = xb + BUMP_LENGTH_M;
        }
        let end = x0 + HORIZON_M;
        self.vertices.push([end, line(end)]);
        self.segments.retain(|s| s.0 < x0 - 1e-9);
        if let Some(last) = self.segments.last_mut() {
            last.1 = x0;
        }
        match self.segments.last_mut() {
            Some(last) if last.2 == spec.soil => last.1 = end,
            _ => self.segments.push((x0, end, spec.soil.clone())),
        }
    }

    fn prune(&mut self, keep_from: f64) {
        let first_kept = self.vertices.partition_point(|p| p[0] < keep_from);
        if first_kept > 1 {
            self.vertices.drain(..first_kept - 1);
        }
        while self.segments.len() > 1 && self.segments.first().is_some_and(|s| s.1 < keep_from) {
            self.segments.remove(0);
        }
    }

    /// Number of vertices held (bounded: prune drops what lies behind).
    pub fn len(&self) -> usize {
        self.vertices.len()
    }

    pub fn is_empty(&self) -> bool {
        self.vertices.is_empty()
    }

    /// The plant terrain for this ground.
    pub fn terrain(&self) -> Result<Terrain> {
        Terrain::from_parts("replay ground", &self.vertices, self.segments.clone())
    }
}

/// The soil a terrain message puts on the ground: a built-in or table soil by label, else
/// its estimated parameters ([`Soil::from_estimate`], the controller's rule), else `None`.
pub fn ground_soil(msg: &TerrainClass, table: &Table) -> Option<Soil> {
    if let Ok(s) = Soil::builtin(&msg.soil) {
        return Some(s);
    }
    if let Some(s) = table.soil(&msg.soil) {
        return Some(s.clone());
    }
    if msg.has_soil_parameters {
        return Soil::from_estimate(&msg.soil, &msg.soil_parameters.estimate()).ok();
    }
    None
}
