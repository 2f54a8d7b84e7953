//! The look-up table (thesis 4.6.2, Table 4.6): cells of soil × terrain kind, each
//! with every candidate's metrics and the winner, and the look-up rule the node uses.
//!
//! Look-up rule:
//! 1. Soil: the label must name a soil of the table exactly. An unknown label with estimated
//!    parameters goes to the nearest table soil when its normalised distance
//!    ([`soil_distance`]) is at most [`Table::soil_match_threshold`], else it is a miss.
//! 2. Terrain: an obstacle at least half the smallest grid obstacle selects the obstacle
//!    axis, otherwise the slope axis (flat is slope 0 and obstacle 0). When the query has both
//!    a slope and an obstacle, the cell whose winner expects the larger slip is used (the
//!    harder terrain decides).
//! 3. Along an axis the nearest grid point is used; beyond half a spacing outside the grid's
//!    ends the query is a miss (simulate on demand).
//! 4. Hold: with the previous cell given, the choice stays on it until the query is nearer
//!    to another grid point by more than `hold` × the spacing between them, so a value
//!    hovering at a midpoint does not toggle the wheels.

use serde::{Deserialize, Serialize};
use std::collections::HashMap;
use std::path::Path;

use super::grid::{Candidate, Grid, TerrainKind};
use super::score::{score, winner, Goodness, Metrics};
use crate::error::{Error, Result};
use crate::physics::Soil;

/// File format tag of table files.
pub const FORMAT: &str = "wheel-reconfig-table/1";

/// One soil × terrain cell.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Cell {
    pub soil: String,
    pub terrain: TerrainKind,
    /// Per candidate, in the table's candidate order.
    pub metrics: Vec<Metrics>,
    /// Winner's radius (for people reading the file; recomputed and checked on load).
    pub winner_radius_m: Option<f64>,
    /// Every candidate got stuck: no winner, and the node holds. Present only then.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub beyond_reach: bool,
    /// When beyond reach, the least-bad candidate's radius: the highest Σ w·G over all
    /// candidates (all stuck), for people and for the hold reason; checked on load.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub least_bad_radius_m: Option<f64>,
    #[serde(skip)]
    pub goodness: Vec<Goodness>,
    #[serde(skip)]
    pub winner: Option<usize>,
    /// Index of the least-bad candidate when beyond reach.
    #[serde(skip)]
    pub least_bad: Option<usize>,
}

/// The candidate with the highest Σ w·G when there is no winner (every one stuck).
fn least_bad(
    goodness: &[Goodness],
    w: &super::score::Weights,
    winner: Option<usize>,
) -> Option<usize> {
    if winner.is_some() {
        return None;
    }
    let total = |g: &Goodness| w.slip * g.slip + w.egp * g.egp + w.power * g.power;
    goodness
        .iter()
        .enumerate()
        .filter(|(_, g)| total(g).is_finite())
        .max_by(|a, b| total(a.1).total_cmp(&total(b.1)))
        .map(|(i, _)| i)
}

impl Cell {
    /// A scored cell.
    pub fn new(
        soil: &str,
        terrain: TerrainKind,
        metrics: Vec<Metrics>,
        grid: &Grid,
        candidates: &[Candidate],
    ) -> Result<Cell> {
        let goodness = score(&metrics, &grid.weights)?;
        let winner = winner(&goodness);
        let least_bad = least_bad(&goodness, &grid.weights, winner);
        Ok(Cell {
            soil: soil.to_string(),
            terrain,
            winner_radius_m: winner.and_then(|i| candidates.get(i)).map(|c| c.radius_m),
            beyond_reach: winner.is_none(),
            least_bad_radius_m: least_bad
                .and_then(|i| candidates.get(i))
                .map(|c| c.radius_m),
            metrics,
            goodness,
            winner,
            least_bad,
        })
    }

    /// Why a cell beyond reach has no winner, naming its least-bad candidate:
    /// "beyond reach: every candidate gets stuck; least bad r = 0.130 m (slip 0.98)".
    pub fn beyond_reach_note(&self, candidates: &[Candidate]) -> String {
        let least = self
            .least_bad
            .and_then(|i| candidates.get(i).zip(self.metrics.get(i)));
        match least {
            Some((c, m)) => format!(
                "beyond reach: every candidate gets stuck; least bad r = {:.3} m (slip {:.2})",
                c.radius_m, m.slip
            ),
            None => "beyond reach: every candidate gets stuck".into(),
        }
    }

    /// "dry_sand/slope:20" — the key reported on `wheel_reconfig`.
    pub fn key(&self) -> String {
        format!("{}/{}", self.soil, self.terrain)
    }
}

/// The table file.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Table {
    pub format: String,
    /// SHA-256 of the model version, rover configuration, grid and soils that made it.
    pub fingerprint: String,
    /// The model that simulated the candidates (`plant`, `steady`).
    pub model: String,
    /// What made it (free text: crate and model version).
    pub made_by: String,
    /// The rover it was built for (`table build --rover`): its actuator range bounds the
    /// candidates and the node's commands, and on-demand simulations use it.
    pub rover: crate::plant::RoverConfig,
    pub grid: Grid,
    pub soils: Vec<Soil>,
    pub candidates: Vec<Candidate>,
    pub cells: Vec<Cell>,
    /// Largest [`soil_distance`] at which an unknown soil is taken for a table soil.
    #[serde(default = "default_threshold")]
    pub soil_match_threshold: f64,
    #[serde(skip)]
    index: HashMap<String, Axes>,
}

fn default_threshold() -> f64 {
    0.15
}

/// Per soil: sorted (value, cell) along each axis; both start with the flat cell at 0.
#[derive(Debug, Clone, Default)]
struct Axes {
    slope: Vec<(f64, usize)>,
    obstacle: Vec<(f64, usize)>,
}

/// Which axis a cell lies on, for the hold rule.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Axis {
    Slope,
    Obstacle,
}

/// A successful look-up.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hit {
    pub cell: usize,
    pub candidate: usize,
}

/// Why a look-up found nothing.
#[derive(Debug, Clone, PartialEq)]
pub enum Miss {
    UnknownSoil(String),
    OutsideGrid {
        soil: String,
        slope_deg: f64,
        obstacle_m: f64,
    },
    /// Every candidate got stuck in that cell.
    NoViableCandidate(String),
}

impl std::fmt::Display for Miss {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Miss::UnknownSoil(s) => write!(f, "soil '{s}' is not in the table"),
            Miss::OutsideGrid {
                soil,
                slope_deg,
                obstacle_m,
            } => {
                write!(f, "{soil}: slope {slope_deg}° / obstacle {obstacle_m} m is outside the table's grid")
            }
            Miss::NoViableCandidate(k) => write!(f, "{k}: every candidate got stuck"),
        }
    }
}

/// A terrain query.
#[derive(Debug, Clone, Copy)]
pub struct Query<'a> {
    pub soil: &'a str,
    pub slope_deg: f64,
    pub obstacle_m: f64,
}

impl Table {
    /// Assembles a table and builds its index.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        fingerprint: String,
        model: String,
        rover: crate::plant::RoverConfig,
        made_by: String,
        grid: Grid,
        soils: Vec<Soil>,
        candidates: Vec<Candidate>,
        cells: Vec<Cell>,
    ) -> Table {
        let mut t = Table {
            format: FORMAT.into(),
            fingerprint,
            model,
            made_by,
            rover,
            grid,
            soils,
            candidates,
            cells,
            soil_match_threshold: default_threshold(),
            index: HashMap::new(),
        };
        t.reindex();
        t
    }

    /// Reads a table file ([`Table::from_yaml`]); errors name the file.
    pub fn load(path: &Path, expected_fingerprint: Option<&str>) -> Result<Table> {
        let text = crate::fsio::read_regular(path)?;
        Table::from_yaml(&text, &path.display().to_string(), expected_fingerprint)
    }

    /// Parses and validates a table in full; `origin` names the file in errors. A table is
    /// a safety input (its candidates become wheel commands), so nothing in it is trusted:
    /// the fingerprint is recomputed from the grid, soils and model it names (a mismatch means
    /// the file was edited or made by another model version or rover configuration); the
    /// candidates must be the grid's on the rover's coupling curve and inside the actuator's
    /// range; every metric finite with slip in 0..1; soils valid; the cells cover the grid's
    /// soil × terrain exactly once; the soil-match threshold within 0..1; and every winner
    /// must follow from its metrics. With `expected_fingerprint`, a table made for another
    /// configuration is an error that says so.
    pub fn from_yaml(
        text: &str,
        origin: &str,
        expected_fingerprint: Option<&str>,
    ) -> Result<Table> {
        let cfg = |msg: String| Error::Config {
            file: origin.into(),
            line: None,
            msg,
        };
        let mut t: Table =
            serde_yaml::from_str(text).map_err(|e| Error::yaml_in(origin, text, &e))?;
        if t.format != FORMAT {
            return Err(cfg(format!("format '{}' is not '{FORMAT}'", t.format)));
        }
        if let Some(fp) = expected_fingerprint {
            if fp != t.fingerprint {
                return Err(cfg(format!(
                    "this table was made by another model version or rover configuration \
                     (its fingerprint {} ≠ {} expected; made by: {}); rebuild it with \
                     `wheel-reconfig table build`",
                    short(&t.fingerprint),
                    short(fp),
                    t.made_by
                )));
            }
        }
        t.grid.validate().map_err(|e| cfg(e.to_string()))?;
        t.validate_contents().map_err(cfg)?;
        for cell in &mut t.cells {
            cell.goodness = score(&cell.metrics, &t.grid.weights)
                .map_err(|e| cfg(format!("cell {}: {e}", cell.key())))?;
            cell.winner = winner(&cell.goodness);
            cell.least_bad = least_bad(&cell.goodness, &t.grid.weights, cell.winner);
            let least_bad_radius = cell
                .least_bad
                .and_then(|i| t.candidates.get(i))
                .map(|c| c.radius_m);
            if cell.beyond_reach != cell.winner.is_none()
                || least_bad_radius != cell.least_bad_radius_m
            {
                return Err(cfg(format!(
                    "cell {}: beyond_reach {} / least_bad_radius_m {:?} do not follow from its \
                     metrics ({} / {:?}); was the file edited?",
                    cell.key(),
                    cell.beyond_reach,
                    cell.least_bad_radius_m,
                    cell.winner.is_none(),
                    least_bad_radius
                )));
            }
            let radius = cell
                .winner
                .and_then(|i| t.candidates.get(i))
                .map(|c| c.radius_m);
            if radius != cell.winner_radius_m {
                return Err(cfg(format!(
                    "cell {}: winner_radius_m {:?} does not follow from its metrics ({:?}); was the file edited?",
                    cell.key(),
                    cell.winner_radius_m,
                    radius
                )));
            }
        }
        t.reindex();
        Ok(t)
    }

    /// Everything but the scores: fingerprint, candidates, soils, cells, threshold.
    fn validate_contents(&self) -> std::result::Result<(), String> {
        let mut names = std::collections::HashSet::new();
        for (i, s) in self.soils.iter().enumerate() {
            s.validate().map_err(|e| format!("soils[{i}]: {e}"))?;
            if !names.insert(s.name.as_str()) {
                return Err(format!("soils[{i}]: soil '{}' is listed twice", s.name));
            }
        }
        if !(self.soil_match_threshold.is_finite()
            && (0.0..=1.0).contains(&self.soil_match_threshold))
        {
            return Err(format!(
                "soil_match_threshold = {}: must be a number from 0 to 1",
                self.soil_match_threshold
            ));
        }
        self.rover.validate().map_err(|e| format!("rover: {e}"))?;
        let sim = self.simulator().map_err(|e| e.to_string())?;
        let fp = super::build::fingerprint(&self.grid, &self.soils, sim.as_ref(), &self.rover);
        if fp != self.fingerprint {
            return Err(format!(
                "its fingerprint {} does not match its contents ({} recomputed from its grid, \
                 soils, rover and model '{}'): the file was edited or made by another model \
                 version; rebuild it with `wheel-reconfig table build`",
                short(&self.fingerprint),
                short(&fp),
                self.model
            ));
        }
        let act = &self.rover.actuator;
        let expected =
            super::build::candidates(&self.grid, sim.as_ref()).map_err(|e| e.to_string())?;
        if expected.len() != self.candidates.len() {
            return Err(format!(
                "{} candidates for a grid of {}",
                self.candidates.len(),
                expected.len()
            ));
        }
        let (w_lo, w_hi) = act
            .coupling_m
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
                (lo.min(p[1]), hi.max(p[1]))
            });
        for (i, (c, e)) in self.candidates.iter().zip(&expected).enumerate() {
            let what = format!("candidates[{i}]");
            act.check_radius(&format!("{what}.radius_m"), c.radius_m)
                .map_err(|e| e.to_string())?;
            if !(c.width_m.is_finite() && c.width_m >= w_lo - 1e-12 && c.width_m <= w_hi + 1e-12) {
                return Err(format!(
                    "{what}.width_m = {}: outside the wheel actuator's width range {w_lo}..{w_hi} m",
                    c.width_m
                ));
            }
            if (c.radius_m - e.radius_m).abs() > 1e-9 || (c.width_m - e.width_m).abs() > 1e-9 {
                return Err(format!(
                    "{what} = ({} m, {} m) is not the grid's candidate ({} m, {} m)",
                    c.radius_m, c.width_m, e.radius_m, e.width_m
                ));
            }
        }
        let terrains = self.grid.terrains();
        let mut seen = std::collections::HashSet::new();
        for (i, cell) in self.cells.iter().enumerate() {
            let key = cell.key();
            if !names.contains(cell.soil.as_str()) {
                return Err(format!(
                    "cells[{i}] ({key}): soil '{}' is not among the table's soils",
                    cell.soil
                ));
            }
            if !terrains.contains(&cell.terrain) {
                return Err(format!(
                    "cells[{i}] ({key}): terrain {} is not on the grid",
                    cell.terrain
                ));
            }
            if !seen.insert(key.clone()) {
                return Err(format!("cells[{i}]: cell {key} is listed twice"));
            }
            if cell.metrics.len() != self.candidates.len() {
                return Err(format!(
                    "cell {key}: {} metric rows for {} candidates",
                    cell.metrics.len(),
                    self.candidates.len()
                ));
            }
            for (j, m) in cell.metrics.iter().enumerate() {
                m.validate(&format!("cell {key}, candidate {}", j + 1))
                    .map_err(|e| e.to_string())?;
            }
        }
        for s in &self.soils {
            for t in &terrains {
                let key = format!("{}/{t}", s.name);
                if !seen.contains(&key) {
                    return Err(format!(
                        "cell {key} is missing (the cells must cover the grid)"
                    ));
                }
            }
        }
        Ok(())
    }

    /// An error unless `rover` is the rover the table was built for.
    pub fn check_rover(&self, rover: &crate::plant::RoverConfig) -> Result<()> {
        if *rover == self.rover {
            return Ok(());
        }
        Err(Error::Config {
            file: "table".into(),
            line: None,
            msg: format!(
                "the table was built for another rover (its rover has wheel radii {}..{} m, \
                 chassis {} kg; this one {}..{} m, {} kg): pass the table's rover file with \
                 --rover, or build a table for this rover with `table build --rover`",
                self.rover.actuator.radius_min_m,
                self.rover.actuator.radius_max_m,
                self.rover.masses.chassis_kg,
                rover.actuator.radius_min_m,
                rover.actuator.radius_max_m,
                rover.masses.chassis_kg
            ),
        })
    }

    /// The soil to decide with for a soil label and an optional estimate: a table soil by
    /// label; else the estimate ([`Soil::from_estimate`], the one validation rule), taken for
    /// the nearest table soil within the threshold ([`Table::match_or_keep`]). The controller
    /// and `table lookup` resolve soils with it.
    pub fn resolve_soil(
        &self,
        label: &str,
        estimate: Option<&crate::physics::SoilEstimate>,
    ) -> std::result::Result<Soil, String> {
        if let Some(s) = self.soil(label) {
            return Ok(s.clone());
        }
        let Some(e) = estimate else {
            let known: Vec<&str> = self.soils.iter().map(|s| s.name.as_str()).collect();
            return Err(format!(
                "soil '{label}' is not a soil of the table ({}) and no soil parameters were given",
                known.join(", ")
            ));
        };
        let soil = Soil::from_estimate(label, e).map_err(|e| e.to_string())?;
        Ok(self.match_or_keep(soil))
    }

    /// The table soil nearest to `estimate` within the threshold, else the estimate itself.
    pub fn match_or_keep(&self, estimate: Soil) -> Soil {
        match self.match_soil(&estimate) {
            Some((s, _)) => s.clone(),
            None => estimate,
        }
    }

    /// The simulator of its model on its rover, for on-demand decisions and validation.
    pub fn simulator(&self) -> Result<Box<dyn super::build::CandidateSimulator + Send>> {
        super::build::simulator_for(&self.model, &self.rover)
    }

    /// Writes the table atomically (temporary file in the same folder, then rename).
    pub fn save(&self, path: &Path) -> Result<()> {
        let text = serde_yaml::to_string(self).map_err(|e| Error::Config {
            file: path.to_path_buf(),
            line: None,
            msg: e.to_string(),
        })?;
        let header = "# Wheel look-up table made by `wheel-reconfig table build`; do not edit by hand\n\
                      # (the fingerprint ties it to the model and rover configuration that made it).\n";
        crate::table::write_atomic(path, format!("{header}{text}").as_bytes())
    }

    fn reindex(&mut self) {
        let mut index: HashMap<String, Axes> = HashMap::new();
        for (i, c) in self.cells.iter().enumerate() {
            let axes = index.entry(c.soil.clone()).or_default();
            match c.terrain {
                TerrainKind::Flat => {
                    axes.slope.push((0.0, i));
                    axes.obstacle.push((0.0, i));
                }
                TerrainKind::Slope { slope_deg } => axes.slope.push((slope_deg, i)),
                TerrainKind::Obstacle { height_m } => axes.obstacle.push((height_m, i)),
            }
        }
        for axes in index.values_mut() {
            axes.slope.sort_by(|a, b| a.0.total_cmp(&b.0));
            axes.obstacle.sort_by(|a, b| a.0.total_cmp(&b.0));
        }
        self.index = index;
    }

    /// Looks a terrain up (rules 1–4 of the module doc); `previous` is the cell of the last
    /// hit, for the hold rule, and `hold` the fraction of a spacing (e.g. 0.1).
    pub fn lookup(
        &self,
        q: &Query<'_>,
        previous: Option<usize>,
        hold: f64,
    ) -> std::result::Result<Hit, Miss> {
        let Some(axes) = self.index.get(q.soil) else {
            return Err(Miss::UnknownSoil(q.soil.to_string()));
        };
        let outside = || Miss::OutsideGrid {
            soil: q.soil.to_string(),
            slope_deg: q.slope_deg,
            obstacle_m: q.obstacle_m,
        };
        let min_obstacle = axes.obstacle.get(1).map(|p| p.0).unwrap_or(f64::INFINITY);
        let has_obstacle = q.obstacle_m >= 0.5 * min_obstacle;
        let prev = previous.and_then(|p| self.cells.get(p).map(|c| (p, c)));
        let prev_on = |axis: Axis| {
            prev.filter(|(_, c)| c.soil == q.soil)
                .filter(|(_, c)| {
                    matches!(
                        (axis, c.terrain),
                        (_, TerrainKind::Flat)
                            | (Axis::Slope, TerrainKind::Slope { .. })
                            | (Axis::Obstacle, TerrainKind::Obstacle { .. })
                    )
                })
                .map(|(i, _)| i)
        };
        let slope_cell = nearest(&axes.slope, q.slope_deg, prev_on(Axis::Slope), hold);
        let cell = if has_obstacle {
            let obstacle_cell =
                nearest(&axes.obstacle, q.obstacle_m, prev_on(Axis::Obstacle), hold)
                    .ok_or_else(outside)?;
            match slope_cell {
                Some(s) if s != axes.slope.first().map(|p| p.1).unwrap_or(usize::MAX) => {
                    if self.winner_slip(s) > self.winner_slip(obstacle_cell) {
                        s
                    } else {
                        obstacle_cell
                    }
                }
                Some(_) => obstacle_cell,
                None => return Err(outside()),
            }
        } else {
            slope_cell.ok_or_else(outside)?
        };
        let c = self.cells.get(cell).ok_or_else(outside)?;
        match c.winner {
            Some(candidate) => Ok(Hit { cell, candidate }),
            None => Err(Miss::NoViableCandidate(c.key())),
        }
    }

    fn winner_slip(&self, cell: usize) -> f64 {
        self.cells
            .get(cell)
            .and_then(|c| c.winner.and_then(|w| c.metrics.get(w)))
            .map(|m| m.slip)
            .unwrap_or(f64::INFINITY)
    }

    /// The nearest table soil to estimated parameters, with its distance.
    pub fn nearest_soil(&self, estimate: &Soil) -> Option<(&Soil, f64)> {
        self.soils
            .iter()
            .map(|s| (s, soil_distance(s, estimate)))
            .min_by(|a, b| a.1.total_cmp(&b.1))
    }

    /// The nearest table soil to estimated parameters, with its distance, if within the
    /// table's threshold.
    pub fn match_soil(&self, estimate: &Soil) -> Option<(&Soil, f64)> {
        self.nearest_soil(estimate)
            .filter(|(_, d)| *d <= self.soil_match_threshold)
    }

    /// The terrain an on-demand simulation runs for a query (rule 2: an obstacle at least
    /// half the smallest grid obstacle, otherwise the slope); [`super::OnDemandKey`] then
    /// quantises it.
    pub fn on_demand_terrain(&self, slope_deg: f64, obstacle_m: f64) -> TerrainKind {
        let min_obstacle = self
            .grid
            .obstacles_m
            .iter()
            .copied()
            .filter(|h| *h > 0.0)
            .fold(f64::INFINITY, f64::min);
        let min_obstacle = if min_obstacle.is_finite() {
            min_obstacle
        } else {
            0.01
        };
        if obstacle_m >= 0.5 * min_obstacle {
            TerrainKind::Obstacle {
                height_m: obstacle_m,
            }
        } else if slope_deg != 0.0 {
            TerrainKind::Slope { slope_deg }
        } else {
            TerrainKind::Flat
        }
    }

    /// A table soil by name.
    pub fn soil(&self, name: &str) -> Option<&Soil> {
        self.soils.iter().find(|s| s.name == name)
    }
}

fn short(fp: &str) -> &str {
    fp.get(..12).unwrap_or(fp)
}

/// Nearest point of a sorted axis, with the hold rule; `None` beyond half a spacing outside.
fn nearest(axis: &[(f64, usize)], v: f64, previous: Option<usize>, hold: f64) -> Option<usize> {
    let first = axis.first()?;
    let last = axis.last()?;
    let spacing = |i: usize, j: usize| match (axis.get(i), axis.get(j)) {
        (Some(a), Some(b)) => (b.0 - a.0).abs(),
        _ => 0.0,
    };
    let n = axis.len();
    let lo_margin = if n > 1 { 0.5 * spacing(0, 1) } else { 0.5 };
    let hi_margin = if n > 1 {
        0.5 * spacing(n - 2, n - 1)
    } else {
        0.5
    };
    if !v.is_finite() || v < first.0 - lo_margin || v > last.0 + hi_margin {
        return None;
    }
    let (best_pos, best) = axis
        .iter()
        .enumerate()
        .min_by(|a, b| (a.1 .0 - v).abs().total_cmp(&(b.1 .0 - v).abs()))?;
    if let Some(p) = previous {
        if let Some(pp) = axis.iter().position(|(_, c)| *c == p) {
            let d_prev = (axis[pp].0 - v).abs();
            let d_best = (best.0 - v).abs();
            let gap = spacing(pp, best_pos);
            if pp != best_pos && d_prev - d_best <= hold * gap {
                return Some(p);
            }
        }
    }
    Some(best.1)
}

/// Normalised distance between two soils: the RMS over n, kc, kφ, c, φ and K of the
/// relative difference |a − b| / max(|a|, |b|) (each term in [0, 1]; 0 when both are 0).
pub fn soil_distance(a: &Soil, b: &Soil) -> f64 {
    let rel = |x: f64, y: f64| {
        let m = x.abs().max(y.abs());
        if m == 0.0 {
            0.0
        } else {
            (x - y).abs() / m
        }
    };
    let terms = [
        rel(a.n, b.n),
        rel(a.kc, b.kc),
        rel(a.kphi, b.kphi),
        rel(a.cohesion_pa, b.cohesion_pa),
        rel(a.friction_angle_deg, b.friction_angle_deg),
        rel(a.shear_modulus_m, b.shear_modulus_m),
    ];
    (terms.iter().map(|t| t * t).sum::<f64>() / terms.len() as f64).sqrt()
}
