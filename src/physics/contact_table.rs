//! Tabulated rigid-wheel contact: the resultants of (4.12–4.14) for one soil and one wheel as
//! smooth functions of entry angle θf and slip s, interpolated from the quadrature of
//! [`rigid_forces`](super::contact::rigid_forces) on a fixed (θf, s) grid (the look-up
//! contact model of Seegmiller & Kelly 2016; docs/contact_model.md).
//!
//! Grid nodes are computed on first use, one at a time, and kept: a run touches only the
//! cells its wheels pass through, a few dozen nodes on flat ground, a few thousand over a
//! bump. The wheel-independent half of each node's quadrature (sines, cosines and the
//! bracket's power of (4.9)) is made once per soil and shared by that soil's tables.
//! The interpolant is bicubic Catmull–Rom (tensor product): it passes through every node,
//! is C¹ in both variables, and its slip derivative — the one the plant's implicit step uses —
//! is continuous. Tables are shared between threads and plants through a bounded cache keyed
//! by the soil's parameters and the wheel's radius and width, bit for bit.

use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex, OnceLock, Weak};

use serde::{Deserialize, Serialize};

use super::contact::{
    rigid_forces_on, stress_nodes, ContactAngles, Wheel, WheelForces, WheelOnSoil, MAX_ENTRY_RAD,
    SLIP_LIMIT,
};
use super::rigid_quadrature::StressNodes;
use super::soil::Soil;
use super::table_memory::{
    index_bytes, CellBlock, Index, NodeBlock, Stencil, StressBlock, TableMemory, CELL_BLOCK_BYTES,
    CELL_TILE, NODE_BLOCK_BYTES, STENCIL_BYTES, STRESS_BLOCK_BYTES, STRESS_TILE, TILE,
};

/// Which rigid-wheel contact model the plant evaluates.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ContactModel {
    /// The quadrature of (4.12–4.14) at every evaluation (the reference).
    #[default]
    Exact,
    /// Bicubic interpolation in a [`ContactTable`] of the same quadrature.
    Tabulated,
}

impl ContactModel {
    /// `exact` or `tabulated`.
    pub fn name(self) -> &'static str {
        match self {
            ContactModel::Exact => "exact",
            ContactModel::Tabulated => "tabulated",
        }
    }
}

impl std::fmt::Display for ContactModel {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for ContactModel {
    type Err = crate::error::Error;
    fn from_str(s: &str) -> crate::error::Result<ContactModel> {
        match s {
            "exact" => Ok(ContactModel::Exact),
            "tabulated" => Ok(ContactModel::Tabulated),
            other => Err(crate::error::Error::InvalidParameter {
                what: "contact model".into(),
                value: f64::NAN,
                reason: format!("'{other}': expected exact or tabulated"),
            }),
        }
    }
}

/// Entry-angle spacing of the grid, rad (≈ 0.29°).
pub const ENTRY_STEP_RAD: f64 = 0.005;
/// Slip spacing of the grid.
pub const SLIP_STEP: f64 = 0.01;

/// Memory the shared cache keeps its tables in, bytes (least recently used dropped first
/// beyond it). A table holds only the tiles its runs touched: about 145 KB empty, 0.2 MB
/// after a run on flat ground or a slope, about 0.45 MB after one over a 0.2 m bump. 48 MB
/// keep the radius-grid tables of a reshaping wheel on several soils (docs/contact_model.md)
/// beside the candidates of on-demand decisions on several soils.
const CACHE_BUDGET_BYTES: usize = 48 << 20;

/// Most tables the shared cache keeps, however small.
const CACHE_MAX_TABLES: usize = 256;

/// The memory the process's tables live in: blocks a table hands back when it goes are kept
/// for the next one, within twice the cache's budget (the cache checks its budget when it
/// takes a table, and a decision's nine tables grow by up to 31 MB after that); at that
/// bound, tables nobody uses are dropped for their memory.
static PROCESS_MEMORY: TableMemory =
    TableMemory::new(2 * CACHE_BUDGET_BYTES, Some(ContactTable::drop_one_idle));

/// The shared tables, least recently used first.
static CACHE: Mutex<Vec<Arc<ContactTable>>> = Mutex::new(Vec::new());

/// The wheel-independent stress nodes ([`StressNodes`]: the sines, cosines and the
/// bracket's power of (4.9), the costlier part of a quadrature) of one soil at the grid's
/// (θf, s) nodes, made on first use and shared by every table of that soil: the nine
/// candidates of an on-demand decision, or the radius-grid tables of a reshaping wheel,
/// pay for them once per node instead of once per wheel.
struct SoilStress {
    soil: [u64; 9],
    tiles_per_row: usize,
    tiles: Index<StressBlock>,
    memory: &'static TableMemory,
    /// Heap bytes held (index array and the tiles allocated so far).
    bytes: AtomicUsize,
}

impl SoilStress {
    /// The stress nodes of `soil`: the ones a live table of that soil already holds, or new.
    fn shared(
        soil: &Soil,
        n_entry: usize,
        n_slip: usize,
        memory: &'static TableMemory,
    ) -> Arc<SoilStress> {
        static LIVE: OnceLock<Mutex<Vec<Weak<SoilStress>>>> = OnceLock::new();
        let key = soil.contact_bits();
        let live = LIVE.get_or_init(|| Mutex::new(Vec::new()));
        // (A poisoned lock only means another thread panicked holding it; the list is whole.)
        let mut list = live.lock().unwrap_or_else(|p| p.into_inner());
        list.retain(|w| w.strong_count() > 0);
        if let Some(found) = list
            .iter()
            .filter_map(Weak::upgrade)
            .find(|s| s.soil == key)
        {
            return found;
        }
        let tiles_per_row = n_slip.div_ceil(STRESS_TILE);
        let n_tiles = n_entry.div_ceil(STRESS_TILE) * tiles_per_row;
        let stress = Arc::new(SoilStress {
            soil: key,
            tiles_per_row,
            tiles: memory.stress_index(n_tiles),
            memory,
            bytes: AtomicUsize::new(index_bytes::<StressBlock>(n_tiles)),
        });
        list.push(Arc::downgrade(&stress));
        stress
    }

    /// The nodes at grid node (i, j) of `soil` (the soil these nodes are keyed by).
    fn at(&self, soil: &Soil, i: usize, j: usize) -> Option<&StressNodes> {
        let tile = self.tiles[(i / STRESS_TILE) * self.tiles_per_row + j / STRESS_TILE]
            .get_or_init(|| {
                self.bytes.fetch_add(STRESS_BLOCK_BYTES, Ordering::Relaxed);
                self.memory.stress_block()
            });
        tile[(i % STRESS_TILE) * STRESS_TILE + j % STRESS_TILE]
            .get_or_init(|| {
                let (t, s) = (ContactTable::entry_at(i), ContactTable::slip_at(j));
                stress_nodes(soil, ContactAngles::from_entry(soil, t, s))
            })
            .as_ref()
    }

    fn bytes(&self) -> usize {
        self.bytes.load(Ordering::Relaxed)
    }
}

impl Drop for SoilStress {
    fn drop(&mut self) {
        self.memory.give_stress(std::mem::take(&mut self.tiles));
    }
}

/// Identity of a table: the soil's model parameters and the wheel, bit for bit.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct TableKey {
    soil: [u64; 9],
    wheel: [u64; 2],
}

impl TableKey {
    pub fn new(soil: &Soil, wheel: &Wheel) -> TableKey {
        TableKey {
            soil: soil.contact_bits(),
            wheel: [wheel.radius_m.to_bits(), wheel.width_m.to_bits()],
        }
    }
}

/// Resultants and their slip derivative from a table.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TabulatedForces {
    pub forces: WheelForces,
    /// ∂(Fx, Fz, T)/∂s.
    pub d_ds: [f64; 3],
    /// ∂(Fx, Fz, T)/∂θf, per rad.
    pub d_dentry: [f64; 3],
}

/// Fx, Fz, T of one soil and wheel over θf ∈ [0, 80°] and s ∈ [−2, 2].
pub struct ContactTable {
    key: TableKey,
    soil: Soil,
    wheel: Wheel,
    n_entry: usize,
    n_slip: usize,
    /// Tiles per row of the grid (along slip).
    tiles_per_row: usize,
    tiles: Index<NodeBlock>,
    cells: Index<CellBlock>,
    cell_tiles_per_row: usize,
    /// Heap bytes held (index arrays and the tiles allocated so far), not counting `stress`.
    bytes: AtomicUsize,
    /// The stress nodes this table shares with the other tables of its soil.
    stress: Arc<SoilStress>,
    /// The stress model's constants of this wheel on this soil.
    on_soil: WheelOnSoil,
    /// Where its tiles come from and go back to.
    memory: &'static TableMemory,
}

impl Drop for ContactTable {
    fn drop(&mut self) {
        let (tiles, cells) = (
            std::mem::take(&mut self.tiles),
            std::mem::take(&mut self.cells),
        );
        self.memory.give_table(tiles, cells);
    }
}

impl std::fmt::Debug for ContactTable {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ContactTable")
            .field("soil", &self.soil.name)
            .field("wheel", &self.wheel)
            .field("nodes_computed", &self.nodes_computed())
            .finish()
    }
}

/// Catmull–Rom weights of the four nodes around t ∈ [0, 1] and their t-derivatives.
#[inline]
fn catmull_rom(t: f64) -> ([f64; 4], [f64; 4]) {
    let (t2, t3) = (t * t, t * t * t);
    (
        [
            0.5 * (-t + 2.0 * t2 - t3),
            0.5 * (2.0 - 5.0 * t2 + 3.0 * t3),
            0.5 * (t + 4.0 * t2 - 3.0 * t3),
            0.5 * (-t2 + t3),
        ],
        [
            0.5 * (-1.0 + 4.0 * t - 3.0 * t2),
            0.5 * (-10.0 * t + 9.0 * t2),
            0.5 * (1.0 + 8.0 * t - 9.0 * t2),
            0.5 * (-2.0 * t + 3.0 * t2),
        ],
    )
}

/// Cell index and offset of `x` on a grid of `n` nodes from `lo` with spacing `h`.
#[inline]
fn locate(x: f64, lo: f64, h: f64, n: usize) -> (usize, f64) {
    let u = ((x - lo) / h).clamp(0.0, (n - 1) as f64);
    // (u ≥ 0: truncation is the floor, without a libm call.)
    let i = (u as usize).min(n - 2);
    (i, u - i as f64)
}

impl ContactTable {
    /// An empty table (nodes are computed on first use).
    pub fn new(soil: &Soil, wheel: &Wheel) -> ContactTable {
        Self::in_memory(soil, wheel, &PROCESS_MEMORY)
    }

    /// Grid nodes along θf and along s.
    fn grid_size() -> (usize, usize) {
        (
            (MAX_ENTRY_RAD / ENTRY_STEP_RAD).ceil() as usize + 1,
            (2.0 * SLIP_LIMIT / SLIP_STEP).round() as usize + 1,
        )
    }

    /// Lengths of a table's node-tile and cell-tile indexes and of a soil's stress-tile one.
    fn index_lens() -> [usize; 3] {
        let (n_entry, n_slip) = Self::grid_size();
        [
            n_entry.div_ceil(TILE) * n_slip.div_ceil(TILE),
            n_entry.div_ceil(CELL_TILE) * n_slip.div_ceil(CELL_TILE),
            n_entry.div_ceil(STRESS_TILE) * n_slip.div_ceil(STRESS_TILE),
        ]
    }

    /// An empty table whose tiles come from (and go back to) `memory`.
    fn in_memory(soil: &Soil, wheel: &Wheel, memory: &'static TableMemory) -> ContactTable {
        let (n_entry, n_slip) = Self::grid_size();
        let tiles_per_row = n_slip.div_ceil(TILE);
        let [n_tiles, n_cells, _] = Self::index_lens();
        let bytes = index_bytes::<NodeBlock>(n_tiles) + index_bytes::<CellBlock>(n_cells);
        ContactTable {
            key: TableKey::new(soil, wheel),
            soil: soil.clone(),
            wheel: *wheel,
            n_entry,
            n_slip,
            tiles_per_row,
            tiles: memory.node_index(n_tiles),
            cells: memory.cell_index(n_cells),
            cell_tiles_per_row: n_slip.div_ceil(CELL_TILE),
            bytes: AtomicUsize::new(bytes),
            stress: SoilStress::shared(soil, n_entry, n_slip, memory),
            on_soil: WheelOnSoil::new(soil, wheel.radius_m, wheel.width_m),
            memory,
        }
    }

    /// Makes `bytes` of table memory ahead of use (within the tables' memory bound, twice the
    /// cache's budget): the tiles the nine tables of a cold on-demand decision fill, touched
    /// once now so that the decision takes no page faults for them. Tables that go hand their
    /// tiles back for the next ones either way. Returns the bytes kept ready.
    pub fn reserve_memory(bytes: usize) -> usize {
        PROCESS_MEMORY.reserve(bytes, Self::index_lens())
    }

    /// What the node makes ready with [`ContactTable::reserve_memory`] at start, bytes (24 MB):
    /// the 17.5 MB the nine tables of a cold decision on a 35° slope fill (the most of any
    /// decision measured) and a decision over a 0.2 m bump (5.8 MB) beside them, while the
    /// node's resident memory stays within its 50 MB (about 18 MB without them).
    pub const RESERVE_BYTES: usize = 24 << 20;

    /// The shared table of `soil` and `wheel` (made on first request, kept in a bounded cache).
    pub fn shared(soil: &Soil, wheel: &Wheel) -> Arc<ContactTable> {
        let key = TableKey::new(soil, wheel);
        if let Some(t) = Self::cached(&mut Self::cache(), key) {
            return t;
        }
        // Made outside the lock: its memory may come from tables the cache drops for it.
        let table = Arc::new(ContactTable::new(soil, wheel));
        let mut list = Self::cache();
        // (Another thread may have made it meanwhile: theirs is the one shared.)
        if let Some(t) = Self::cached(&mut list, key) {
            return t;
        }
        list.push(Arc::clone(&table));
        // Tables grow as they fill: the budget is checked against their size now, with each
        // soil's shared stress nodes counted once.
        while list.len() > 1
            && (Self::held(&list) > CACHE_BUDGET_BYTES || list.len() > CACHE_MAX_TABLES)
        {
            list.remove(0);
        }
        table
    }

    /// The table of `key` in `list`, moved to the back (least recently used last out).
    fn cached(list: &mut Vec<Arc<ContactTable>>, key: TableKey) -> Option<Arc<ContactTable>> {
        let at = list.iter().position(|t| t.key == key)?;
        let t = list.remove(at);
        list.push(Arc::clone(&t));
        Some(t)
    }

    fn cache() -> std::sync::MutexGuard<'static, Vec<Arc<ContactTable>>> {
        // A poisoned lock only means another thread panicked while holding it; the list of
        // tables itself is always consistent.
        CACHE.lock().unwrap_or_else(|p| p.into_inner())
    }

    /// Drops the least recently used shared table that no plant holds, so that its memory
    /// serves the tables being filled (the process's tables at their budget); false when
    /// every table is in use.
    fn drop_one_idle() -> bool {
        let mut list = Self::cache();
        let Some(at) = list.iter().position(|t| Arc::strong_count(t) == 1) else {
            return false;
        };
        let table = list.remove(at);
        // (Its memory goes back outside the lock.)
        drop(list);
        drop(table);
        true
    }

    /// Heap bytes this table holds now (it grows as nodes are computed), not counting the
    /// stress nodes it shares with its soil's other tables ([`ContactTable::stress_bytes`]).
    pub fn bytes(&self) -> usize {
        self.bytes.load(Ordering::Relaxed)
    }

    /// Heap bytes of the stress nodes this table shares with its soil's other tables.
    pub fn stress_bytes(&self) -> usize {
        self.stress.bytes()
    }

    /// Bytes `tables` hold, each soil's shared stress nodes once.
    fn held(tables: &[Arc<ContactTable>]) -> usize {
        let own: usize = tables.iter().map(|t| t.bytes()).sum();
        let shared: usize = tables
            .iter()
            .enumerate()
            .filter(|(k, t)| {
                !tables[..*k]
                    .iter()
                    .any(|u| Arc::ptr_eq(&u.stress, &t.stress))
            })
            .map(|(_, t)| t.stress.bytes())
            .sum();
        own + shared
    }

    pub fn key(&self) -> TableKey {
        self.key
    }

    pub fn wheel(&self) -> Wheel {
        self.wheel
    }

    /// Grid nodes computed so far.
    pub fn nodes_computed(&self) -> usize {
        self.tiles
            .iter()
            .filter_map(|t| t.get())
            .map(|t| t.iter().filter(|n| n.get().is_some()).count())
            .sum()
    }

    /// Entry angle of grid row i, rad.
    fn entry_at(i: usize) -> f64 {
        (i as f64 * ENTRY_STEP_RAD).min(MAX_ENTRY_RAD)
    }

    /// Slip of grid column j.
    fn slip_at(j: usize) -> f64 {
        (-SLIP_LIMIT + j as f64 * SLIP_STEP).clamp(-SLIP_LIMIT, SLIP_LIMIT)
    }

    /// The quadrature at node (i, j), on the soil's shared stress nodes: exactly what
    /// [`rigid_forces`](super::contact::rigid_forces) gives there.
    fn node(&self, i: usize, j: usize) -> [f64; 3] {
        let tile = self.tiles[(i / TILE) * self.tiles_per_row + j / TILE].get_or_init(|| {
            self.bytes.fetch_add(NODE_BLOCK_BYTES, Ordering::Relaxed);
            self.memory.node_block()
        });
        *tile[(i % TILE) * TILE + j % TILE].get_or_init(|| {
            // (No stress nodes: no contact there, no force.)
            let f = self
                .stress
                .at(&self.soil, i, j)
                .map_or_else(WheelForces::default, |nodes| {
                    rigid_forces_on(&self.on_soil, Self::slip_at(j), nodes)
                });
            [f.drawbar_pull_n, f.vertical_n, f.torque_nm]
        })
    }

    /// Node value, linearly extrapolated one node past the grid's edges.
    #[inline]
    fn node_ext(&self, i: isize, j: isize) -> [f64; 3] {
        let clamp = |k: isize, n: usize| -> (usize, usize, bool) {
            if k < 0 {
                (0, 1, true)
            } else if k as usize >= n {
                (n - 1, n - 2, true)
            } else {
                (k as usize, k as usize, false)
            }
        };
        let (i0, i1, ei) = clamp(i, self.n_entry);
        let (j0, j1, ej) = clamp(j, self.n_slip);
        let lin =
            |a: [f64; 3], b: [f64; 3]| [2.0 * a[0] - b[0], 2.0 * a[1] - b[1], 2.0 * a[2] - b[2]];
        match (ei, ej) {
            (false, false) => self.node(i0, j0),
            (true, false) => lin(self.node(i0, j0), self.node(i1, j0)),
            (false, true) => lin(self.node(i0, j0), self.node(i0, j1)),
            (true, true) => {
                let a = lin(self.node(i0, j0), self.node(i1, j0));
                let b = lin(self.node(i0, j1), self.node(i1, j1));
                lin(a, b)
            }
        }
    }

    /// The 16 nodes (i − 1 … i + 2) × (j − 1 … j + 2) around cell (i, j), row by row.
    fn stencil(&self, i: usize, j: usize) -> &Stencil {
        let tile = self.cells[(i / CELL_TILE) * self.cell_tiles_per_row + j / CELL_TILE]
            .get_or_init(|| {
                self.bytes.fetch_add(CELL_BLOCK_BYTES, Ordering::Relaxed);
                self.memory.cell_block()
            });
        tile[(i % CELL_TILE) * CELL_TILE + j % CELL_TILE].get_or_init(|| self.gather(i, j))
    }

    /// The stencil of cell (i, j), gathered on the cell's first use (kept out of line: the
    /// look-up's own path is the one every step takes).
    #[cold]
    #[inline(never)]
    fn gather(&self, i: usize, j: usize) -> Box<Stencil> {
        self.bytes.fetch_add(STENCIL_BYTES, Ordering::Relaxed);
        let mut stencil = self.memory.stencil();
        for (k, v) in stencil.iter_mut().enumerate() {
            *v = self.node_ext(
                i as isize - 1 + (k / 4) as isize,
                j as isize - 1 + (k % 4) as isize,
            );
        }
        stencil
    }

    /// Fx, Fz, T at entry angle `entry_rad` and slip `slip` (both held inside the grid), with
    /// their slip derivative.
    pub fn forces(&self, entry_rad: f64, slip: f64) -> TabulatedForces {
        let (f, d, dt) = self.interpolate(entry_rad, slip, true);
        TabulatedForces {
            forces: f,
            d_ds: d.map(|x| x / SLIP_STEP),
            d_dentry: dt.map(|x| x / ENTRY_STEP_RAD),
        }
    }

    /// Fx, Fz, T at (`entry_rad`, `slip`) as [`ContactTable::forces`] gives them, and their
    /// slip derivative only when `with_slip_slope` (a plant step whose lagged derivative is
    /// still fresh does not need it).
    pub fn forces_in_motion(
        &self,
        entry_rad: f64,
        slip: f64,
        with_slip_slope: bool,
    ) -> (WheelForces, Option<[f64; 3]>) {
        if with_slip_slope {
            let f = self.forces(entry_rad, slip);
            return (f.forces, Some(f.d_ds));
        }
        (self.interpolate(entry_rad, slip, false).0, None)
    }

    /// The bicubic interpolant at (`entry_rad`, `slip`) and, when `slopes`, its derivatives
    /// per grid step in slip and in entry angle (zeros otherwise).
    fn interpolate(
        &self,
        entry_rad: f64,
        slip: f64,
        slopes: bool,
    ) -> (WheelForces, [f64; 3], [f64; 3]) {
        let (mut f, mut d, mut dt) = ([0.0; 3], [0.0; 3], [0.0; 3]);
        if entry_rad > 0.0 {
            let (i, t) = locate(entry_rad, 0.0, ENTRY_STEP_RAD, self.n_entry);
            let (j, u) = locate(slip, -SLIP_LIMIT, SLIP_STEP, self.n_slip);
            let (wt, dwt) = catmull_rom(t);
            let (ws, dws) = catmull_rom(u);
            let stencil = self.stencil(i, j);
            for (a, (wa, dwa)) in wt.iter().zip(&dwt).enumerate() {
                let (mut row, mut drow) = ([0.0; 3], [0.0; 3]);
                for (b, v) in stencil[4 * a..4 * a + 4].iter().enumerate() {
                    for k in 0..3 {
                        row[k] += ws[b] * v[k];
                        if slopes {
                            drow[k] += dws[b] * v[k];
                        }
                    }
                }
                for k in 0..3 {
                    f[k] += wa * row[k];
                    if slopes {
                        d[k] += wa * drow[k];
                        dt[k] += dwa * row[k];
                    }
                }
            }
        }
        let forces = WheelForces {
            drawbar_pull_n: f[0],
            vertical_n: f[1],
            torque_nm: f[2],
        };
        (forces, d, dt)
    }

    /// The self-propelled point of the tabulated wheel under `load_n`: the entry angle and
    /// slip at which Fz = W and Fx = 0, by Newton's method on both from (`entry_guess`, 0),
    /// within slip bounds `[lo, hi]`. `None` when it does not converge there (the caller
    /// then takes the bracketing search).
    pub fn self_propelled(
        &self,
        load_n: f64,
        entry_guess: f64,
        lo: f64,
        hi: f64,
    ) -> Option<(f64, f64, TabulatedForces)> {
        let (mut t, mut s) = (entry_guess.clamp(1e-3, MAX_ENTRY_RAD), 0.0f64.clamp(lo, hi));
        for _ in 0..40 {
            let f = self.forces(t, s);
            let (r1, r2) = (f.forces.vertical_n - load_n, f.forces.drawbar_pull_n);
            if r1.abs() <= 1e-9 * load_n && r2.abs() <= 1e-9 * load_n {
                return Some((t, s, f));
            }
            let (a, b, c, d) = (f.d_dentry[1], f.d_ds[1], f.d_dentry[0], f.d_ds[0]);
            let det = a * d - b * c;
            if !det.is_finite() || det.abs() < 1e-300 {
                return None;
            }
            let dt = ((d * r1 - b * r2) / det).clamp(-0.1, 0.1);
            let ds = ((a * r2 - c * r1) / det).clamp(-0.2, 0.2);
            t = (t - dt).clamp(1e-3, MAX_ENTRY_RAD);
            s = (s - ds).clamp(lo, hi);
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::contact::rigid_forces;

    fn close(a: f64, b: f64, rel: f64, abs: f64) -> bool {
        (a - b).abs() <= rel * b.abs().max(a.abs()) + abs
    }

    #[test]
    fn nodes_are_the_quadrature_and_cells_are_close_to_it() {
        let soil = Soil::builtin("dry_sand").unwrap();
        let wheel = Wheel::new(0.15, 0.2).unwrap();
        let table = ContactTable::new(&soil, &wheel);
        // On a node the interpolant is the quadrature itself.
        let (t, s) = (30.0 * ENTRY_STEP_RAD, -SLIP_LIMIT + 60.0 * SLIP_STEP);
        let exact = rigid_forces(&soil, &wheel, ContactAngles::from_entry(&soil, t, s), s);
        let got = table.forces(t, s).forces;
        assert!(close(got.vertical_n, exact.vertical_n, 1e-12, 1e-12));
        assert!(close(
            got.drawbar_pull_n,
            exact.drawbar_pull_n,
            1e-12,
            1e-12
        ));
        // Between nodes, in the driving range, within 0.2 % of the load scale.
        for k in 0..200 {
            let t = 0.1 + 0.4 * ((k * 37 % 200) as f64 / 200.0) + 0.0013;
            let s = -0.3 + 1.2 * (k as f64 / 200.0) + 0.0017;
            let e = rigid_forces(&soil, &wheel, ContactAngles::from_entry(&soil, t, s), s);
            let g = table.forces(t, s).forces;
            let scale = e.vertical_n.abs();
            assert!(
                (g.vertical_n - e.vertical_n).abs() < 2e-3 * scale,
                "Fz at {t} {s}"
            );
            assert!(
                (g.drawbar_pull_n - e.drawbar_pull_n).abs() < 2e-3 * scale,
                "Fx at {t} {s}"
            );
            assert!(
                (g.torque_nm - e.torque_nm).abs() < 2e-3 * scale * wheel.radius_m,
                "T at {t} {s}"
            );
        }
        assert!(table.nodes_computed() < table.n_entry * table.n_slip / 4);
    }

    #[test]
    fn slip_derivative_matches_a_difference_quotient_and_is_continuous() {
        let soil = Soil::builtin("sandy_loam").unwrap();
        let wheel = Wheel::new(0.14, 0.21).unwrap();
        let table = ContactTable::new(&soil, &wheel);
        let t = 0.31;
        let h = 1e-6;
        let mut last: Option<f64> = None;
        // Across a cell boundary the derivative does not jump.
        for k in 0..=40 {
            let s = 0.2 + SLIP_STEP * (k as f64 / 20.0) - 1e-9;
            let d = table.forces(t, s).d_ds;
            let q = (table.forces(t, s + h).forces.drawbar_pull_n
                - table.forces(t, s - h).forces.drawbar_pull_n)
                / (2.0 * h);
            assert!(close(d[0], q, 1e-5, 1e-6), "{d:?} vs {q} at s = {s}");
            if let Some(l) = last {
                assert!(
                    (d[0] - l).abs() < 0.05 * l.abs().max(1.0),
                    "jump at s = {s}"
                );
            }
            last = Some(d[0]);
        }
    }

    #[test]
    fn self_propelled_point_carries_the_load_without_pull() {
        let soil = Soil::builtin("dry_sand").unwrap();
        let wheel = Wheel::new(0.15, 0.2).unwrap();
        let table = ContactTable::new(&soil, &wheel);
        let (t, s, f) = table.self_propelled(110.0, 0.3, -0.5, 0.95).unwrap();
        assert!((f.forces.vertical_n - 110.0).abs() < 1e-6, "{f:?}");
        assert!(f.forces.drawbar_pull_n.abs() < 1e-6, "{f:?}");
        // The quadrature agrees at that point, to the table's accuracy.
        let e = rigid_forces(&soil, &wheel, ContactAngles::from_entry(&soil, t, s), s);
        assert!((e.vertical_n - 110.0).abs() < 0.05, "{e:?}");
        assert!(e.drawbar_pull_n.abs() < 0.05, "{e:?}");
        assert!(s > 0.0 && s < 0.2 && t > 0.1 && t < 0.6, "{t} {s}");
        // Entry-angle derivative against a difference quotient.
        let h = 1e-6;
        let q = (table.forces(t + h, s).forces.vertical_n
            - table.forces(t - h, s).forces.vertical_n)
            / (2.0 * h);
        assert!(close(f.d_dentry[1], q, 1e-5, 1e-6), "{f:?} {q}");
    }

    #[test]
    fn a_table_counts_the_memory_it_fills() {
        let soil = Soil::builtin("dry_sand").unwrap();
        let table = ContactTable::new(&soil, &Wheel::new(0.15, 0.2).unwrap());
        let empty = table.bytes();
        assert!(empty > 100_000 && empty < 200_000, "{empty}");
        // One look-up inside the grid: one stencil tile and the node tiles under its 16 nodes.
        table.forces(0.3, 0.1);
        let tiles = table.tiles.iter().filter(|t| t.get().is_some()).count();
        let cells = table.cells.iter().filter(|t| t.get().is_some()).count();
        assert_eq!((cells, table.nodes_computed()), (1, 16));
        assert_eq!(
            table.bytes(),
            empty + tiles * NODE_BLOCK_BYTES + CELL_BLOCK_BYTES + STENCIL_BYTES
        );
    }

    /// The tables of one soil share its stress nodes; a node a table makes on stress nodes
    /// another wheel's table made is still exactly its own wheel's quadrature; the shared
    /// nodes go when the soil's last table goes.
    #[test]
    fn tables_of_one_soil_share_its_stress_nodes_bit_for_bit() {
        let mut soil = Soil::builtin("mars_simulant").unwrap();
        // (A soil no other test makes tables of.)
        soil.kphi *= 1.0 + 3e-9;
        let a = ContactTable::new(&soil, &Wheel::new(0.13, 0.25).unwrap());
        let b = ContactTable::new(&soil, &Wheel::new(0.17, 0.16).unwrap());
        let other = ContactTable::new(&Soil::builtin("dry_sand").unwrap(), &b.wheel);
        assert!(Arc::ptr_eq(&a.stress, &b.stress));
        assert!(!Arc::ptr_eq(&a.stress, &other.stress));
        // Driving, braking, the grid's corners and θf = 0 (no contact).
        let nodes = [(40, 220), (41, 230), (80, 150), (1, 400), (0, 0), (280, 0)];
        for (i, j) in nodes {
            a.node(i, j);
        }
        let made = a.stress_bytes();
        for (i, j) in nodes {
            let (t, s) = (ContactTable::entry_at(i), ContactTable::slip_at(j));
            let e = rigid_forces(&soil, &b.wheel, ContactAngles::from_entry(&soil, t, s), s);
            let want = [e.drawbar_pull_n, e.vertical_n, e.torque_nm].map(f64::to_bits);
            assert_eq!(b.node(i, j).map(f64::to_bits), want, "node ({i}, {j})");
        }
        assert_eq!(b.stress_bytes(), made, "b made stress nodes of its own");
        let shared = Arc::downgrade(&a.stress);
        drop((a, b));
        assert!(shared.upgrade().is_none());
    }

    #[test]
    fn shared_tables_are_one_per_soil_and_wheel() {
        let soil = Soil::builtin("clayey_soil").unwrap();
        let a = ContactTable::shared(&soil, &Wheel::new(0.151, 0.2).unwrap());
        let b = ContactTable::shared(&soil, &Wheel::new(0.151, 0.2).unwrap());
        let c = ContactTable::shared(&soil, &Wheel::new(0.152, 0.2).unwrap());
        assert!(Arc::ptr_eq(&a, &b));
        assert!(!Arc::ptr_eq(&a, &c));
        assert_eq!(
            "tabulated".parse::<ContactModel>().unwrap(),
            ContactModel::Tabulated
        );
        assert!("quadrature".parse::<ContactModel>().is_err());
    }

    /// Grid nodes and look-ups the memory tests fill: a sweep of slip at a few entry angles
    /// (cells, node tiles and stress tiles across several tiles) and the grid's corners.
    fn fill(table: &ContactTable) -> Vec<[u64; 3]> {
        let mut out = Vec::new();
        for i in [0, 1, 40, 41, 80, 150, 279, 280] {
            for j in (0..=400).step_by(7) {
                out.push(table.node(i, j).map(f64::to_bits));
            }
        }
        out.extend(sweep(table));
        out
    }

    /// Look-ups along a run whose slip sweeps the grid (as a rover sliding back does).
    fn sweep(table: &ContactTable) -> Vec<[u64; 3]> {
        let mut out = Vec::new();
        for k in 0..400 {
            let (t, s) = (0.05 + 0.002 * k as f64, -1.9 + 0.0095 * k as f64);
            let f = table.forces(t, s);
            out.push([f.forces.drawbar_pull_n, f.forces.vertical_n, f.d_ds[2]].map(f64::to_bits));
        }
        out
    }

    /// A table made on the memory another soil's table handed back (its node tiles, its
    /// stencils and that soil's stress nodes) is exactly the table made on new memory, and
    /// its nodes exactly its own quadrature: no value of the table before survives.
    #[test]
    fn a_table_on_memory_another_table_handed_back_is_its_own_bit_for_bit() {
        static FRESH: TableMemory = TableMemory::new(64 << 20, None);
        static REUSED: TableMemory = TableMemory::new(64 << 20, None);
        // (Soils no other test makes tables of; n differs, so every stress node does.)
        let mut first = Soil::builtin("dry_sand").unwrap();
        first.kphi *= 1.0 + 5e-9;
        let mut second = Soil::builtin("sandy_loam").unwrap();
        second.kphi *= 1.0 + 5e-9;
        let wheel = Wheel::new(0.15, 0.2).unwrap();
        let want = fill(&ContactTable::in_memory(&second, &wheel, &FRESH));
        assert_eq!(FRESH.counts().0, 0, "the reference was made on new memory");

        let a = ContactTable::in_memory(&first, &wheel, &REUSED);
        fill(&a);
        let held = [
            a.tiles.iter().filter(|t| t.get().is_some()).count(),
            a.cells.iter().filter(|t| t.get().is_some()).count(),
            a.cells
                .iter()
                .filter_map(|t| t.get())
                .map(|t| t.iter().filter(|c| c.get().is_some()).count())
                .sum(),
            a.stress.tiles.iter().filter(|t| t.get().is_some()).count(),
        ];
        drop(a);
        assert_eq!(REUSED.free_blocks(), held, "the table's tiles came back");
        let made = REUSED.counts().1;

        let b = ContactTable::in_memory(&second, &wheel, &REUSED);
        assert_eq!(fill(&b), want);
        assert_eq!(
            REUSED.counts().1,
            made,
            "the second table took only memory handed back"
        );
        assert_eq!(
            REUSED.free_blocks(),
            [0; 4],
            "and all of it (the same cells)"
        );
        for (i, j) in [(40, 220), (80, 150), (1, 399), (280, 0)] {
            let (t, s) = (ContactTable::entry_at(i), ContactTable::slip_at(j));
            let e = rigid_forces(&second, &wheel, ContactAngles::from_entry(&second, t, s), s);
            let quad = [e.drawbar_pull_n, e.vertical_n, e.torque_nm].map(f64::to_bits);
            assert_eq!(b.node(i, j).map(f64::to_bits), quad, "node ({i}, {j})");
        }
    }

    /// A reservation makes the tiles of a decision's tables ahead: tables filling on it make
    /// no memory of their own; what tables hand back is kept only within the budget.
    #[test]
    fn reserved_memory_serves_the_tables_and_the_pools_stay_in_budget() {
        static RESERVED: TableMemory = TableMemory::new(16 << 20, None);
        let kept = RESERVED.reserve(1 << 30, ContactTable::index_lens());
        assert!(kept <= 16 << 20 && kept > 15 << 20, "{kept}");
        let mut soil = Soil::builtin("clayey_soil").unwrap();
        soil.kphi *= 1.0 + 5e-9;
        let made = RESERVED.counts().1;
        let tables: Vec<ContactTable> = [0.13, 0.14, 0.15]
            .map(|r| ContactTable::in_memory(&soil, &Wheel::new(r, 0.2).unwrap(), &RESERVED))
            .into_iter()
            .collect();
        for t in &tables {
            sweep(t);
        }
        assert_eq!(RESERVED.counts().1, made, "filled on reserved memory only");
        drop(tables);
        assert!(RESERVED.pooled_bytes() <= 16 << 20);

        static SMALL: TableMemory = TableMemory::new(1 << 20, None);
        let big = ContactTable::in_memory(&soil, &Wheel::new(0.16, 0.2).unwrap(), &SMALL);
        fill(&big);
        assert!(big.bytes() + big.stress_bytes() > 2 << 20);
        drop(big);
        assert!(SMALL.pooled_bytes() <= 1 << 20);
        assert!(SMALL.pooled_bytes() > 0);
    }

    /// At its bound with no free block of the kind a table needs, the memory first hands free
    /// blocks of other kinds back to the allocator; it drops tables for theirs only when no
    /// free block is left.
    #[test]
    fn at_the_bound_free_blocks_go_before_any_table() {
        static RECLAIMS: AtomicUsize = AtomicUsize::new(0);
        fn counted() -> bool {
            RECLAIMS.fetch_add(1, Ordering::Relaxed);
            false
        }
        static BOUND: TableMemory = TableMemory::new(4 << 20, Some(counted));
        // Indexes only (a reservation makes those of 18 tables, 2.7 MB, before any block):
        // every block a table takes is a kind the pools do not hold.
        let kept = BOUND.reserve(5 << 19, ContactTable::index_lens());
        assert!(kept > 9 << 18 && BOUND.free_blocks() == [0; 4], "{kept}");
        let mut soil = Soil::builtin("sandy_loam").unwrap();
        soil.kphi *= 1.0 + 7e-9;
        let a = ContactTable::in_memory(&soil, &Wheel::new(0.15, 0.2).unwrap(), &BOUND);
        sweep(&a);
        assert!(a.bytes() + a.stress_bytes() > 1 << 20);
        assert_eq!(
            RECLAIMS.load(Ordering::Relaxed),
            0,
            "free indexes went first"
        );
        assert!(BOUND.held_bytes() <= 4 << 20);
        // Past the bound with nothing free left: the memory asks for an idle table.
        let b = ContactTable::in_memory(&soil, &Wheel::new(0.13, 0.2).unwrap(), &BOUND);
        fill(&b);
        assert!(BOUND.pooled_bytes() == 0 && BOUND.held_bytes() > 4 << 20);
        assert!(RECLAIMS.load(Ordering::Relaxed) > 0);
    }
}
