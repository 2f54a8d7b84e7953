//! A small hand-made table shared by the controller and DDS tests: two soils, flat, slopes
//! 10° and 20°, a 0.1 m bump, three candidates on b = 0.35 − r. Each cell's metrics are made
//! so that one known candidate dominates every metric (the winner is then certain).
#![allow(dead_code)]

pub mod domain;
pub mod peer;

use wheel_reconfig::physics::Soil;
use wheel_reconfig::table::{
    Candidate, CandidateSpec, Cell, Grid, Metrics, RunSpec, Table, TerrainKind, Weights,
};

pub const RADII: [f64; 3] = [0.13, 0.15, 0.17];

pub fn grid() -> Grid {
    Grid {
        soils: vec!["dry_sand".into(), "sandy_loam".into()],
        slopes_deg: vec![10.0, 20.0],
        obstacles_m: vec![0.1],
        candidates: CandidateSpec {
            count: 3,
            radius_min_m: 0.13,
            radius_max_m: 0.17,
        },
        weights: Weights::default(),
        run: RunSpec {
            duration_s: 1.0,
            dt_s: 0.001,
            duty_pct: 50.0,
        },
    }
}

/// Winner index and the winner's slip for a terrain.
pub fn winner_of(t: TerrainKind) -> (usize, f64) {
    match t {
        TerrainKind::Flat => (0, 0.05),
        TerrainKind::Slope { slope_deg } if slope_deg < 15.0 => (1, 0.15),
        TerrainKind::Slope { .. } => (2, 0.30),
        TerrainKind::Obstacle { .. } => (2, 0.20),
    }
}

pub fn metrics_for(winner: usize, slip: f64) -> Vec<Metrics> {
    (0..3)
        .map(|i| {
            let d = (i as f64 - winner as f64).abs();
            Metrics {
                slip: slip + 0.1 * d,
                egp_pa: 2000.0 + 300.0 * d,
                power_w: 20.0 + 4.0 * d,
                stuck: false,
            }
        })
        .collect()
}

pub fn candidates() -> Vec<Candidate> {
    RADII
        .iter()
        .map(|r| Candidate {
            radius_m: *r,
            width_m: 0.35 - r,
        })
        .collect()
}

pub fn table() -> Table {
    let g = grid();
    let soils: Vec<Soil> = g.soils.iter().map(|s| Soil::builtin(s).unwrap()).collect();
    let cands = candidates();
    let mut cells = Vec::new();
    for s in &soils {
        for t in g.terrains() {
            let (w, slip) = winner_of(t);
            cells.push(Cell::new(&s.name, t, metrics_for(w, slip), &g, &cands).unwrap());
        }
    }
    // Named after the quasi-static model so the fingerprint (which a loaded table must match)
    // is a real one; the metrics are still the hand-made ones above.
    let sim = wheel_reconfig::table::SteadyStateSimulator::default();
    let rover = wheel_reconfig::plant::RoverConfig::builtin().unwrap();
    Table::new(
        wheel_reconfig::table::fingerprint(&g, &soils, &sim, &rover),
        "steady".into(),
        rover,
        "tests/common".into(),
        g,
        soils,
        cands,
        cells,
    )
}
