//! The contact tables one plant consults (tabulated model, docs/contact_model.md): the
//! table of the wheel it holds, per soil of its terrain, and while the wheel reshapes, the
//! tables of the two radii of a fixed grid around its radius, blended linearly in radius.

use std::sync::Arc;

use super::actuator::ActuatorConfig;
use crate::physics::contact::{Wheel, WheelForces};
use crate::physics::contact_table::ContactTable;
use crate::physics::Soil;

/// Radius grid of the reshaping tables: nodes at k / 400 m (2.5 mm; every candidate radius
/// of the shipped grid is a node). Linear blending between nodes is within 1.5·10⁻⁴ of the
/// load of the quadrature at the midpoint for every built-in soil (θf 0.1–0.6 rad,
/// s −0.2–0.6; docs/contact_model.md).
const NODES_PER_M: f64 = 400.0;

/// Radius-grid tables a plant keeps at once (two per soil under its wheels).
const MAX_NODE_TABLES: usize = 8;

/// How the wheel's width follows its radius while it reshapes: the node wheels of the
/// radius grid are the wheels the actuator passes through.
#[derive(Debug, Clone, PartialEq)]
pub enum ShapePath {
    /// The width is held (a sweep that sets it).
    FixedWidth(f64),
    /// The width follows the actuator's coupling curve.
    Coupling(ActuatorConfig),
}

impl ShapePath {
    /// The wheel of radius `radius_m` on this path.
    pub(crate) fn wheel_at(&self, radius_m: f64) -> Wheel {
        let width_m = match self {
            ShapePath::FixedWidth(w) => *w,
            ShapePath::Coupling(c) => c.width_for(radius_m),
        };
        Wheel { radius_m, width_m }
    }
}

/// What this step's wheel takes its forces from.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
enum Mode {
    /// Its own table: it held its shape since the last step.
    Stable,
    /// Reshaping: nodes k and k + 1 of the radius grid, weight w on k + 1.
    Reshaping { k: i64, w: f64 },
    /// Reshaping with no shape path: the quadrature.
    #[default]
    Quadrature,
}

/// The table (or the two blended tables) for one wheel's contact in one step.
#[derive(Debug, Clone, Copy)]
pub enum TableLookup<'a> {
    One(&'a ContactTable),
    /// (1 − w)·first + w·second.
    Blend(&'a ContactTable, &'a ContactTable, f64),
}

impl TableLookup<'_> {
    /// Fx, Fz, T at (`entry_rad`, `slip`) and, when `with_slip_slope`, ∂/∂s
    /// ([`ContactTable::forces_in_motion`], blended in radius while reshaping).
    #[inline]
    pub fn forces_in_motion(
        &self,
        entry_rad: f64,
        slip: f64,
        with_slip_slope: bool,
    ) -> (WheelForces, Option<[f64; 3]>) {
        match *self {
            TableLookup::One(t) => t.forces_in_motion(entry_rad, slip, with_slip_slope),
            TableLookup::Blend(a, b, w) => {
                let (fa, da) = a.forces_in_motion(entry_rad, slip, with_slip_slope);
                let (fb, db) = b.forces_in_motion(entry_rad, slip, with_slip_slope);
                let mix = |x: f64, y: f64| x + w * (y - x);
                let forces = WheelForces {
                    drawbar_pull_n: mix(fa.drawbar_pull_n, fb.drawbar_pull_n),
                    vertical_n: mix(fa.vertical_n, fb.vertical_n),
                    torque_nm: mix(fa.torque_nm, fb.torque_nm),
                };
                let d = match (da, db) {
                    (Some(x), Some(y)) => Some(std::array::from_fn(|k| mix(x[k], y[k]))),
                    _ => None,
                };
                (forces, d)
            }
        }
    }
}

/// A radius-grid table: terrain soil index, grid node, table.
#[derive(Debug, Clone)]
struct NodeTable {
    soil: usize,
    k: i64,
    table: Arc<ContactTable>,
}

/// The contact tables a plant uses: one per soil of its terrain (by the terrain's soil
/// index) for the wheel it holds, and the radius-grid tables of the reshaping wheel. A new
/// terrain must start a new set ([`TableSet::new_terrain`]): the indices are its soils'.
#[derive(Debug, Clone, Default)]
pub struct TableSet {
    last_wheel: Option<Wheel>,
    mode: Mode,
    tables: Vec<Option<Arc<ContactTable>>>,
    nodes: Vec<NodeTable>,
}

impl TableSet {
    /// The terrain changed: its soil indices are new.
    pub fn new_terrain(&mut self) {
        *self = TableSet::default();
    }

    /// Called once per step with the step's wheel and how its width follows its radius.
    pub(crate) fn begin_step(&mut self, wheel: &Wheel, path: Option<&ShapePath>) {
        if self.last_wheel == Some(*wheel) {
            self.mode = Mode::Stable;
        } else {
            self.tables.clear();
            self.mode = match path {
                Some(_) => {
                    let u = wheel.radius_m * NODES_PER_M;
                    let k = u.floor();
                    Mode::Reshaping {
                        k: k as i64,
                        w: u - k,
                    }
                }
                None => Mode::Quadrature,
            };
        }
        self.last_wheel = Some(*wheel);
    }

    /// The table(s) of `soil` (the terrain's soil `index`) for this step's `wheel`; `None`
    /// when the quadrature must answer (reshaping without a shape path).
    #[inline]
    pub(crate) fn get(
        &mut self,
        index: usize,
        soil: &Soil,
        wheel: &Wheel,
        path: Option<&ShapePath>,
    ) -> Option<TableLookup<'_>> {
        match (self.mode, path) {
            (Mode::Stable, _) => {
                if self.tables.len() <= index {
                    self.tables.resize(index + 1, None);
                }
                let slot = self.tables.get_mut(index)?;
                let table: &Arc<ContactTable> =
                    slot.get_or_insert_with(|| ContactTable::shared(soil, wheel));
                Some(TableLookup::One(table))
            }
            (Mode::Reshaping { k, w }, Some(path)) => {
                // Blending weights this close to a node are rounding: that node alone.
                let (k, w) = if w > 1.0 - 1e-9 { (k + 1, 0.0) } else { (k, w) };
                let one = w < 1e-9;
                if self.nodes.len() + 2 > MAX_NODE_TABLES {
                    self.nodes.retain(|n| n.k == k || n.k == k + 1);
                }
                let a = self.node(index, k, soil, path);
                if one {
                    return self.nodes.get(a).map(|n| TableLookup::One(&n.table));
                }
                let b = self.node(index, k + 1, soil, path);
                match (self.nodes.get(a), self.nodes.get(b)) {
                    (Some(x), Some(y)) => Some(TableLookup::Blend(&x.table, &y.table, w)),
                    _ => None,
                }
            }
            _ => None,
        }
    }

    /// Position in `nodes` of the table of soil `index` at grid node `k` (made if absent).
    fn node(&mut self, index: usize, k: i64, soil: &Soil, path: &ShapePath) -> usize {
        if let Some(at) = self.nodes.iter().position(|n| n.soil == index && n.k == k) {
            return at;
        }
        let wheel = path.wheel_at(k as f64 / NODES_PER_M);
        self.nodes.push(NodeTable {
            soil: index,
            k,
            table: ContactTable::shared(soil, &wheel),
        });
        self.nodes.len() - 1
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::contact::{rigid_forces, ContactAngles};

    /// Between two grid radii the blend follows the quadrature of the wheel in between
    /// (the width on the coupling curve) to the bar the module states, and at a node it is
    /// that node's table alone.
    #[test]
    fn reshaping_blend_follows_the_quadrature_between_grid_radii() {
        let path = ShapePath::Coupling(ActuatorConfig::default());
        for name in ["dry_sand", "mars_simulant"] {
            let soil = Soil::builtin(name).unwrap();
            let mut set = TableSet::default();
            // Hold 0.15 m, then reshape to 0.15075 m (0.3 of the way to the next node).
            set.begin_step(&path.wheel_at(0.15), Some(&path));
            set.begin_step(&path.wheel_at(0.15), Some(&path));
            assert!(matches!(
                set.get(0, &soil, &path.wheel_at(0.15), Some(&path)),
                Some(TableLookup::One(_))
            ));
            let wheel = path.wheel_at(0.15075);
            set.begin_step(&wheel, Some(&path));
            for &(t, s) in &[(0.2, 0.05), (0.35, 0.2), (0.5, 0.45), (0.3, -0.1)] {
                let lookup = set.get(0, &soil, &wheel, Some(&path)).unwrap();
                assert!(matches!(lookup, TableLookup::Blend(_, _, w) if (w - 0.3).abs() < 1e-6));
                let (f, d) = lookup.forces_in_motion(t, s, true);
                let e = rigid_forces(&soil, &wheel, ContactAngles::from_entry(&soil, t, s), s);
                let scale = e.vertical_n.abs();
                // The bicubic table's own error (≈ 10⁻⁴ here) plus the blend's.
                for (got, want, arm) in [
                    (f.vertical_n, e.vertical_n, 1.0),
                    (f.drawbar_pull_n, e.drawbar_pull_n, 1.0),
                    (f.torque_nm, e.torque_nm, wheel.radius_m),
                ] {
                    assert!(
                        (got - want).abs() < 5e-4 * scale * arm,
                        "{name} at θf {t}, s {s}: {got} vs {want}"
                    );
                }
                assert!(d.is_some());
            }
            // Not every step a new pair: the grid tables are kept.
            let kept = set.nodes.len();
            set.begin_step(&path.wheel_at(0.1513), Some(&path));
            set.get(0, &soil, &path.wheel_at(0.1513), Some(&path));
            assert_eq!(set.nodes.len(), kept);
            assert!(kept <= MAX_NODE_TABLES);
        }
    }

    #[test]
    fn without_a_shape_path_a_reshaping_wheel_takes_the_quadrature() {
        let soil = Soil::builtin("dry_sand").unwrap();
        let mut set = TableSet::default();
        let (a, b) = (
            Wheel::new(0.15, 0.2).unwrap(),
            Wheel::new(0.151, 0.2).unwrap(),
        );
        set.begin_step(&a, None);
        set.begin_step(&b, None);
        assert!(set.get(0, &soil, &b, None).is_none());
        set.begin_step(&b, None);
        assert!(set.get(0, &soil, &b, None).is_some());
    }
}
