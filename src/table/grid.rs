//! The terrain grid and candidate wheels a table is built over, from
//! `config/table_grid.yaml`.

use serde::{Deserialize, Serialize};
use std::fmt;
use std::path::Path;

use super::score::Weights;
use crate::error::{in_range, positive, Error, Result};

/// One kind of terrain a table cell stands for.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum TerrainKind {
    Flat,
    /// Upward slope, degrees (negative: downhill).
    Slope {
        slope_deg: f64,
    },
    /// Sinusoidal obstacle of this height on flat ground, m.
    Obstacle {
        height_m: f64,
    },
}

impl fmt::Display for TerrainKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            TerrainKind::Flat => write!(f, "flat"),
            TerrainKind::Slope { slope_deg } => write!(f, "slope:{slope_deg}"),
            TerrainKind::Obstacle { height_m } => write!(f, "bump:{height_m}"),
        }
    }
}

/// One candidate wheel configuration on the radius/width coupling curve.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Candidate {
    pub radius_m: f64,
    pub width_m: f64,
}

/// How the candidates are spread: `count` radii evenly from `radius_min_m` to `radius_max_m`,
/// each with the width of the rover's coupling curve.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CandidateSpec {
    pub count: usize,
    pub radius_min_m: f64,
    pub radius_max_m: f64,
}

/// The run each candidate gets on each terrain.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunSpec {
    /// Simulated time per run, s.
    pub duration_s: f64,
    /// Integration step, s.
    pub dt_s: f64,
    /// Constant PWM duty of all wheels, percent.
    pub duty_pct: f64,
}

/// The whole grid: soils × (flat, slopes, obstacles) × candidates.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Grid {
    /// Built-in soil names or soil YAML files.
    pub soils: Vec<String>,
    /// Upward slopes, degrees (0 is the flat cell and need not be listed).
    pub slopes_deg: Vec<f64>,
    /// Obstacle heights, m.
    pub obstacles_m: Vec<f64>,
    pub candidates: CandidateSpec,
    #[serde(default)]
    pub weights: Weights,
    pub run: RunSpec,
}

impl Grid {
    /// Reads and validates a grid file.
    pub fn from_file(path: &Path) -> Result<Grid> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        Grid::from_yaml_str(&text, path)
    }

    /// Parses and validates grid YAML; `origin` names the file in errors.
    pub fn from_yaml_str(text: &str, origin: &Path) -> Result<Grid> {
        let grid: Grid =
            serde_yaml::from_str(text).map_err(|e| Error::yaml_in(origin, text, &e))?;
        grid.validate().map_err(|e| Error::Config {
            file: origin.to_path_buf(),
            line: None,
            msg: e.to_string(),
        })?;
        Ok(grid)
    }

    /// Checks counts, ranges and ordering.
    pub fn validate(&self) -> Result<()> {
        if self.soils.is_empty() {
            return Err(Error::NoSolution("grid: 'soils' is empty".into()));
        }
        let c = &self.candidates;
        if c.count == 0 {
            return Err(Error::InvalidParameter {
                what: "grid: candidates.count".into(),
                value: 0.0,
                reason: "a grid needs at least one candidate".into(),
            });
        }
        positive("grid: candidates.radius_min_m", c.radius_min_m)?;
        positive("grid: candidates.radius_max_m", c.radius_max_m)?;
        if c.radius_max_m < c.radius_min_m || (c.count > 1 && c.radius_max_m == c.radius_min_m) {
            return Err(Error::InvalidParameter {
                what: "grid: candidates.radius_max_m".into(),
                value: c.radius_max_m,
                reason: format!("must be greater than radius_min_m = {}", c.radius_min_m),
            });
        }
        for (i, s) in self.slopes_deg.iter().enumerate() {
            in_range(format!("grid: slopes_deg[{i}]"), *s, -45.0, 45.0)?;
        }
        for (i, h) in self.obstacles_m.iter().enumerate() {
            in_range(format!("grid: obstacles_m[{i}]"), *h, 0.0, 1.0)?;
        }
        strictly_increasing("grid: slopes_deg", &self.slopes_deg)?;
        strictly_increasing("grid: obstacles_m", &self.obstacles_m)?;
        positive("grid: run.duration_s", self.run.duration_s)?;
        positive("grid: run.dt_s", self.run.dt_s)?;
        in_range("grid: run.duty_pct", self.run.duty_pct, -100.0, 100.0)?;
        self.weights.validate()
    }

    /// Candidate radii, evenly spread.
    pub fn radii(&self) -> Vec<f64> {
        let c = &self.candidates;
        if c.count == 1 {
            return vec![c.radius_min_m];
        }
        (0..c.count)
            .map(|i| {
                c.radius_min_m + (c.radius_max_m - c.radius_min_m) * i as f64 / (c.count - 1) as f64
            })
            .collect()
    }

    /// The terrain kinds of one soil, in table order: flat, slopes, obstacles.
    pub fn terrains(&self) -> Vec<TerrainKind> {
        let mut t = vec![TerrainKind::Flat];
        t.extend(
            self.slopes_deg
                .iter()
                .filter(|s| **s != 0.0)
                .map(|s| TerrainKind::Slope { slope_deg: *s }),
        );
        t.extend(
            self.obstacles_m
                .iter()
                .filter(|h| **h > 0.0)
                .map(|h| TerrainKind::Obstacle { height_m: *h }),
        );
        t
    }
}

fn strictly_increasing(what: &str, v: &[f64]) -> Result<()> {
    match v.windows(2).position(|w| w[1] <= w[0]) {
        Some(i) => Err(Error::InvalidParameter {
            what: format!("{what}[{}]", i + 1),
            value: v.get(i + 1).copied().unwrap_or(f64::NAN),
            reason: "values must be strictly increasing".into(),
        }),
        None => Ok(()),
    }
}
