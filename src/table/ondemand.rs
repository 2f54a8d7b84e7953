//! On-demand decisions for terrain the table does not cover: simulate every
//! candidate on that terrain, score them, and keep the result in a bounded cache.

use std::collections::{HashMap, VecDeque};

use rayon::prelude::*;

use super::build::CandidateSimulator;
use super::grid::{Candidate, Grid, TerrainKind};
use super::lookup::Cell;
use super::score::Metrics;
use crate::error::Result;
use crate::physics::Soil;

/// Cache key: the soil's parameters (bit-exact) and the terrain quantised to 0.5° of slope
/// and 5 mm of obstacle height, so estimates that differ by noise share a result.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct OnDemandKey {
    soil: [u64; 9],
    slope_half_deg: i64,
    obstacle_5mm: i64,
}

impl OnDemandKey {
    pub fn new(soil: &Soil, terrain: TerrainKind) -> OnDemandKey {
        let (slope, obstacle) = match terrain {
            TerrainKind::Flat => (0.0, 0.0),
            TerrainKind::Slope { slope_deg } => (slope_deg, 0.0),
            TerrainKind::Obstacle { height_m } => (0.0, height_m),
        };
        OnDemandKey {
            soil: soil.contact_bits(),
            slope_half_deg: (slope * 2.0).round() as i64,
            obstacle_5mm: (obstacle / 0.005).round() as i64,
        }
    }

    /// The terrain the key stands for (the quantised values).
    pub fn terrain(&self) -> TerrainKind {
        if self.obstacle_5mm != 0 {
            TerrainKind::Obstacle {
                height_m: self.obstacle_5mm as f64 * 0.005,
            }
        } else if self.slope_half_deg != 0 {
            TerrainKind::Slope {
                slope_deg: self.slope_half_deg as f64 * 0.5,
            }
        } else {
            TerrainKind::Flat
        }
    }
}

/// Bounded cache of on-demand results (oldest evicted first).
#[derive(Debug, Clone)]
pub struct OnDemand {
    capacity: usize,
    cells: HashMap<OnDemandKey, Cell>,
    order: VecDeque<OnDemandKey>,
}

impl OnDemand {
    pub fn new(capacity: usize) -> OnDemand {
        OnDemand {
            capacity: capacity.max(1),
            cells: HashMap::new(),
            order: VecDeque::new(),
        }
    }

    pub fn get(&self, key: &OnDemandKey) -> Option<&Cell> {
        self.cells.get(key)
    }

    pub fn len(&self) -> usize {
        self.cells.len()
    }

    pub fn is_empty(&self) -> bool {
        self.cells.is_empty()
    }

    pub fn insert(&mut self, key: OnDemandKey, cell: Cell) {
        if self.cells.insert(key.clone(), cell).is_none() {
            self.order.push_back(key);
        }
        while self.cells.len() > self.capacity {
            match self.order.pop_front() {
                Some(old) => {
                    self.cells.remove(&old);
                }
                None => break,
            }
        }
    }

    /// Simulates every candidate on `soil`/`terrain` with the grid's run and weights and
    /// scores them, the candidates in parallel on all cores (rayon), with the simulator's
    /// on-demand variant when it has one (the plant: tabulated contact, runs that end once
    /// settled). `cancel` is polled by the simulator. Pure: no cache access.
    pub fn decide(
        sim: &dyn CandidateSimulator,
        grid: &Grid,
        candidates: &[Candidate],
        soil: &Soil,
        terrain: TerrainKind,
        cancel: &(dyn Fn() -> bool + Sync),
    ) -> Result<Cell> {
        let fast = sim.for_on_demand();
        let sim = fast.as_deref().unwrap_or(sim);
        let metrics: Vec<Metrics> = candidates
            .par_iter()
            .map(|c| sim.simulate(soil, terrain, *c, &grid.run, cancel))
            .collect::<Result<_>>()?;
        Cell::new(&soil.name, terrain, metrics, grid, candidates)
    }

    /// Makes the contact-table memory `sim`'s on-demand decisions fill (24 MB for the plant,
    /// [`crate::physics::ContactTable::RESERVE_BYTES`]), touched now so that a decision on a
    /// soil never seen takes no page faults for its tables (docs/contact_model.md, "Memory").
    /// Returns the bytes kept ready.
    pub fn reserve_memory(sim: &dyn CandidateSimulator) -> usize {
        match sim.on_demand_table_bytes() {
            0 => 0,
            bytes => crate::physics::ContactTable::reserve_memory(bytes),
        }
    }

    /// As [`OnDemand::decide`] with exactly the simulator given (no on-demand variant), one
    /// candidate after the other: the reference the faster path is tested against.
    pub fn decide_with(
        sim: &dyn CandidateSimulator,
        grid: &Grid,
        candidates: &[Candidate],
        soil: &Soil,
        terrain: TerrainKind,
        cancel: &dyn Fn() -> bool,
    ) -> Result<Cell> {
        let metrics: Vec<Metrics> = candidates
            .iter()
            .map(|c| sim.simulate(soil, terrain, *c, &grid.run, cancel))
            .collect::<Result<_>>()?;
        Cell::new(&soil.name, terrain, metrics, grid, candidates)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Soils that differ only where the rolling contact still differs (θm's a0, a1 of 4.10,
    /// λ of 4.8) give other wheel forces, so they must not share an on-demand result.
    #[test]
    fn soils_apart_in_any_contact_parameter_have_their_own_key() {
        let base = Soil::builtin("dry_sand").unwrap();
        let key = |s: &Soil| OnDemandKey::new(s, TerrainKind::Flat);
        for change in [
            |s: &mut Soil| s.a0 += 0.05,
            |s: &mut Soil| s.a1 += 0.05,
            |s: &mut Soil| s.lambda = 0.5,
        ] {
            let mut other = base.clone();
            change(&mut other);
            assert_ne!(key(&base), key(&other));
        }
        assert_eq!(key(&base), key(&base.clone()));
    }
}
