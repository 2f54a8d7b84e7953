//! Memory of the contact tables: fixed-size blocks of lazily filled nodes that a table hands
//! back when it goes and the next table takes, so that a table filling during an on-demand
//! decision reuses memory already touched instead of asking the allocator (and the kernel,
//! one page fault per fresh 4 KB) for new. The blocks can also be reserved ahead of the first
//! decision (docs/contact_model.md, "Memory").

use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Mutex, OnceLock};

use super::rigid_quadrature::StressNodes;

/// Nodes along each side of a tile of a table's grid nodes.
pub(super) const TILE: usize = 8;
/// Cells along each side of a tile of a table's cells (256 bytes of slots; each cell's
/// stencil, 384 bytes, is kept apart and made only when a run reaches the cell).
pub(super) const CELL_TILE: usize = 4;
/// Nodes along each side of a tile of a soil's shared stress nodes (≈ 9 KB each).
pub(super) const STRESS_TILE: usize = 4;
/// Nodes in such a tile.
const STRESS_N: usize = STRESS_TILE * STRESS_TILE;

/// A tile of grid nodes (Fx, Fz, T), each computed on first use.
pub(super) type NodeBlock = Block<[f64; 3], { TILE * TILE }>;
/// The 4 × 4 nodes around one cell (Fx, Fz, T), row by row, gathered on the cell's first use
/// so that a look-up reads one contiguous block.
pub(super) type Stencil = [[f64; 3]; 16];
/// A tile of cells, each with its stencil once a run reaches it. (The runs of a decision
/// reach a fifth to a third of the cells of the tiles they touch: stencils kept in the tile
/// itself had left the rest of its 6 KB empty.)
pub(super) type CellBlock = Block<Box<Stencil>, { CELL_TILE * CELL_TILE }>;
/// A tile of a soil's stress nodes, each made on first use (`None`: no contact there).
pub(super) type StressBlock = Block<Option<StressNodes>, STRESS_N>;

/// A block of `N` cells, each filled on first use.
pub(super) type Block<T, const N: usize> = Box<[OnceLock<T>; N]>;

/// An index of `len` slots for blocks, the table's map from tile number to tile.
pub(super) type Index<T> = Box<[OnceLock<T>]>;

/// A block of `N` empty cells, made in place on the heap (not on the stack and moved).
fn empty_block<T, const N: usize>() -> Block<T, N> {
    let cells: Box<[OnceLock<T>]> = (0..N).map(|_| OnceLock::new()).collect();
    // (The length is N by construction; the fallback is never taken.)
    cells
        .try_into()
        .unwrap_or_else(|_| Box::new(std::array::from_fn(|_| OnceLock::new())))
}

/// A stencil to be written whole before it is read.
fn empty_stencil() -> Box<Stencil> {
    Box::new([[0.0; 3]; 16])
}

/// An index of `len` empty slots.
fn empty_index<T>(len: usize) -> Index<T> {
    (0..len).map(|_| OnceLock::new()).collect()
}

/// Heap bytes of such a block.
const fn block_bytes<T, const N: usize>() -> usize {
    std::mem::size_of::<[OnceLock<T>; N]>()
}

/// Heap bytes of an index of `len` slots.
pub(super) fn index_bytes<T>(len: usize) -> usize {
    len * std::mem::size_of::<OnceLock<T>>()
}

/// Heap bytes of a node tile, a cell tile, a stencil and a stress tile.
pub(super) const NODE_BLOCK_BYTES: usize = block_bytes::<[f64; 3], { TILE * TILE }>();
pub(super) const CELL_BLOCK_BYTES: usize = block_bytes::<Box<Stencil>, { CELL_TILE * CELL_TILE }>();
pub(super) const STENCIL_BYTES: usize = std::mem::size_of::<Stencil>();
pub(super) const STRESS_BLOCK_BYTES: usize = block_bytes::<Option<StressNodes>, STRESS_N>();

/// What the pools hold: blocks and indexes, boxed runs of slots filled on first use.
trait Slots {
    /// Heap bytes held.
    fn bytes(&self) -> usize;
    /// Empties every slot.
    fn clear(&mut self);
}

impl<T, const N: usize> Slots for Block<T, N> {
    fn bytes(&self) -> usize {
        block_bytes::<T, N>()
    }
    fn clear(&mut self) {
        for c in self.iter_mut() {
            c.take();
        }
    }
}

impl Slots for Box<Stencil> {
    fn bytes(&self) -> usize {
        STENCIL_BYTES
    }
    /// (A stencil is written whole before it is read again.)
    fn clear(&mut self) {}
}

impl<T> Slots for Index<T> {
    fn bytes(&self) -> usize {
        index_bytes::<T>(self.len())
    }
    fn clear(&mut self) {
        for c in self.iter_mut() {
            c.take();
        }
    }
}

/// Free blocks of one kind.
struct Pool<B> {
    free: Mutex<Vec<B>>,
}

impl<B> Pool<B> {
    const fn new() -> Pool<B> {
        Pool {
            free: Mutex::new(Vec::new()),
        }
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, Vec<B>> {
        // (A poisoned lock only means another thread panicked holding it; the list is whole.)
        self.free.lock().unwrap_or_else(|p| p.into_inner())
    }

    fn pop(&self) -> Option<B> {
        self.lock().pop()
    }

    fn push(&self, b: B) {
        self.lock().push(b);
    }

    /// Free blocks held.
    #[cfg(test)]
    fn len(&self) -> usize {
        self.lock().len()
    }
}

/// The blocks one set of contact tables lives in, counted against one budget: the blocks in
/// use and the free ones together. Beyond it a block handed back goes to the allocator; at it
/// a block asked for first makes free blocks of other kinds go to the allocator, then tables
/// nobody uses hand theirs back (`reclaim`).
struct Memory {
    /// Bytes the free blocks hold.
    pooled: AtomicUsize,
    /// Bytes the blocks and indexes in use hold.
    live: AtomicUsize,
    /// Most bytes the blocks may hold, free and in use.
    budget: usize,
    /// Drops one table nobody uses (its blocks come back); false when there is none.
    reclaim: Option<fn() -> bool>,
    /// Blocks and indexes served from the pools, and made new.
    reused: AtomicUsize,
    made: AtomicUsize,
}

impl Memory {
    const fn new(budget: usize, reclaim: Option<fn() -> bool>) -> Memory {
        Memory {
            pooled: AtomicUsize::new(0),
            live: AtomicUsize::new(0),
            budget,
            reclaim,
            reused: AtomicUsize::new(0),
            made: AtomicUsize::new(0),
        }
    }

    /// A free block of `bytes` from `pool`. At the budget with none of this kind free, first
    /// the free blocks of other kinds go to the allocator (`trim`, one a call, false when
    /// none is left), then tables nobody uses are dropped for theirs (`reclaim`). `None`:
    /// make a new one.
    fn free<B: Slots>(&self, pool: &Pool<B>, bytes: usize, trim: &dyn Fn() -> bool) -> Option<B> {
        let mut free = pool.pop();
        while free.is_none() && self.held() + bytes > self.budget {
            if trim() {
                continue;
            }
            match self.reclaim {
                Some(reclaim) if reclaim() => free = pool.pop(),
                _ => break,
            }
        }
        self.live.fetch_add(bytes, Ordering::Relaxed);
        match &free {
            Some(b) => {
                self.pooled.fetch_sub(b.bytes(), Ordering::Relaxed);
                self.reused.fetch_add(1, Ordering::Relaxed);
            }
            None => {
                self.made.fetch_add(1, Ordering::Relaxed);
            }
        }
        free
    }

    /// An empty block: a free one (see [`Memory::free`]) or a new one.
    fn block<T, const N: usize>(
        &self,
        pool: &Pool<Block<T, N>>,
        trim: &dyn Fn() -> bool,
    ) -> Block<T, N> {
        self.free(pool, block_bytes::<T, N>(), trim)
            .unwrap_or_else(empty_block)
    }

    /// An index of `len` empty slots: a free one (see [`Memory::free`]) or a new one.
    /// (Every index of a pool has the grid's length; one of another is not used.)
    fn index<T>(&self, pool: &Pool<Index<T>>, len: usize, trim: &dyn Fn() -> bool) -> Index<T> {
        match self.free(pool, index_bytes::<T>(len), trim) {
            Some(b) if b.len() == len => b,
            _ => empty_index(len),
        }
    }

    /// Empties `b` (a block, or an index whose blocks went back to their own pools) and keeps
    /// it for the next table, within the budget.
    fn give<B: Slots>(&self, pool: &Pool<B>, mut b: B) {
        b.clear();
        self.live.fetch_sub(b.bytes(), Ordering::Relaxed);
        self.add(pool, b);
    }

    /// Pools `b` if the budget allows (free and in use together); true if it did.
    fn add<B: Slots>(&self, pool: &Pool<B>, b: B) -> bool {
        let (live, bytes) = (self.live.load(Ordering::Relaxed), b.bytes());
        let admitted = self
            .pooled
            .fetch_update(Ordering::Relaxed, Ordering::Relaxed, |p| {
                (live + p + bytes <= self.budget).then_some(p + bytes)
            })
            .is_ok();
        if admitted {
            pool.push(b);
        }
        admitted
    }

    /// Drops one free block of `pool` to the allocator; false when the pool is empty.
    fn drop_free<B: Slots>(&self, pool: &Pool<B>) -> bool {
        pool.pop()
            .map(|b| self.pooled.fetch_sub(b.bytes(), Ordering::Relaxed))
            .is_some()
    }

    /// Bytes in use and free together.
    fn held(&self) -> usize {
        self.live.load(Ordering::Relaxed) + self.pooled.load(Ordering::Relaxed)
    }

    /// Bytes the free blocks hold.
    fn pooled_bytes(&self) -> usize {
        self.pooled.load(Ordering::Relaxed)
    }

    /// Blocks and indexes served from the pools, and made new, so far.
    #[cfg(test)]
    fn counts(&self) -> (usize, usize) {
        (
            self.reused.load(Ordering::Relaxed),
            self.made.load(Ordering::Relaxed),
        )
    }
}

/// The pools of a set of contact tables: the process's (`PROCESS_MEMORY` of
/// `contact_table.rs`) or a test's own.
pub(super) struct TableMemory {
    memory: Memory,
    nodes: Pool<NodeBlock>,
    cells: Pool<CellBlock>,
    stencils: Pool<Box<Stencil>>,
    stress: Pool<StressBlock>,
    node_index: Pool<Index<NodeBlock>>,
    cell_index: Pool<Index<CellBlock>>,
    stress_index: Pool<Index<StressBlock>>,
}

/// Blocks per round of a reservation: stencils, cell tiles, node tiles, stress tiles, in the
/// proportions the nine tables of a cold decision on a 35° slope took (8,560 / 2,740 / 1,716 /
/// 1,022; over a 0.2 m bump 4,900 / 858 / 398 / 194).
const RESERVE_ROUND: [usize; 4] = [25, 8, 5, 3];
/// Tables whose indexes a reservation makes (145 KB each): the candidates of two decisions.
const RESERVE_TABLES: usize = 18;

impl TableMemory {
    /// Pools within `budget` bytes; at the budget a block asked for first calls `reclaim`
    /// (which drops one table nobody uses, false when there is none).
    pub(super) const fn new(budget: usize, reclaim: Option<fn() -> bool>) -> TableMemory {
        TableMemory {
            memory: Memory::new(budget, reclaim),
            nodes: Pool::new(),
            cells: Pool::new(),
            stencils: Pool::new(),
            stress: Pool::new(),
            node_index: Pool::new(),
            cell_index: Pool::new(),
            stress_index: Pool::new(),
        }
    }

    pub(super) fn node_block(&self) -> NodeBlock {
        self.memory.block(&self.nodes, &|| self.trim())
    }

    pub(super) fn cell_block(&self) -> CellBlock {
        self.memory.block(&self.cells, &|| self.trim())
    }

    /// A stencil to write (its old values, if any, are overwritten whole).
    pub(super) fn stencil(&self) -> Box<Stencil> {
        self.memory
            .free(&self.stencils, STENCIL_BYTES, &|| self.trim())
            .unwrap_or_else(empty_stencil)
    }

    pub(super) fn stress_block(&self) -> StressBlock {
        self.memory.block(&self.stress, &|| self.trim())
    }

    pub(super) fn node_index(&self, len: usize) -> Index<NodeBlock> {
        self.memory.index(&self.node_index, len, &|| self.trim())
    }

    pub(super) fn cell_index(&self, len: usize) -> Index<CellBlock> {
        self.memory.index(&self.cell_index, len, &|| self.trim())
    }

    pub(super) fn stress_index(&self, len: usize) -> Index<StressBlock> {
        self.memory.index(&self.stress_index, len, &|| self.trim())
    }

    /// Drops one free block or index, of whichever kind has one, to the allocator; false
    /// when the pools are empty.
    fn trim(&self) -> bool {
        let m = &self.memory;
        m.drop_free(&self.cells)
            || m.drop_free(&self.stencils)
            || m.drop_free(&self.stress)
            || m.drop_free(&self.nodes)
            || m.drop_free(&self.cell_index)
            || m.drop_free(&self.node_index)
            || m.drop_free(&self.stress_index)
    }

    /// Takes back the memory of a table that goes: its tiles and stencils, then its indexes.
    pub(super) fn give_table(&self, mut nodes: Index<NodeBlock>, mut cells: Index<CellBlock>) {
        for slot in nodes.iter_mut() {
            if let Some(b) = slot.take() {
                self.memory.give(&self.nodes, b);
            }
        }
        for slot in cells.iter_mut() {
            if let Some(mut b) = slot.take() {
                for cell in b.iter_mut() {
                    if let Some(s) = cell.take() {
                        self.memory.give(&self.stencils, s);
                    }
                }
                self.memory.give(&self.cells, b);
            }
        }
        self.memory.give(&self.node_index, nodes);
        self.memory.give(&self.cell_index, cells);
    }

    /// Takes back the memory of a soil's stress nodes that go.
    pub(super) fn give_stress(&self, mut tiles: Index<StressBlock>) {
        for slot in tiles.iter_mut() {
            if let Some(b) = slot.take() {
                self.memory.give(&self.stress, b);
            }
        }
        self.memory.give(&self.stress_index, tiles);
    }

    /// Makes free blocks until the pools hold `bytes` (or the budget is reached): the indexes
    /// of 18 tables (of `lens`: node tiles, cell tiles and stress tiles per table) and two
    /// soils, then tiles and stencils in the proportions of a decision. Making a block
    /// touches every page of it, so a table filling on these takes no page faults. Returns
    /// the bytes pooled.
    pub(super) fn reserve(&self, bytes: usize, lens: [usize; 3]) -> usize {
        let want = bytes.min(self.memory.budget);
        let m = &self.memory;
        let room = || m.pooled_bytes() < want;
        let mut ok = true;
        for k in 0..RESERVE_TABLES {
            if k % 9 == 0 {
                ok &= room() && m.add(&self.stress_index, empty_index(lens[2]));
            }
            ok &= room()
                && m.add(&self.node_index, empty_index(lens[0]))
                && m.add(&self.cell_index, empty_index(lens[1]));
        }
        while ok && room() {
            for _ in 0..RESERVE_ROUND[0] {
                ok &= m.add(&self.stencils, empty_stencil());
            }
            for _ in 0..RESERVE_ROUND[1] {
                ok &= m.add(&self.cells, empty_block());
            }
            for _ in 0..RESERVE_ROUND[2] {
                ok &= m.add(&self.nodes, empty_block());
            }
            for _ in 0..RESERVE_ROUND[3] {
                ok &= m.add(&self.stress, empty_block());
            }
        }
        m.pooled_bytes()
    }

    /// Bytes the free blocks hold.
    #[cfg(test)]
    pub(super) fn pooled_bytes(&self) -> usize {
        self.memory.pooled_bytes()
    }

    /// Blocks (and indexes) served from the pools, and made new, so far.
    #[cfg(test)]
    pub(super) fn counts(&self) -> (usize, usize) {
        self.memory.counts()
    }

    /// Bytes in use and free together.
    #[cfg(test)]
    pub(super) fn held_bytes(&self) -> usize {
        self.memory.held()
    }

    /// Free blocks of each kind: node tiles, cell tiles, stencils, stress tiles.
    #[cfg(test)]
    pub(super) fn free_blocks(&self) -> [usize; 4] {
        [
            self.nodes.len(),
            self.cells.len(),
            self.stencils.len(),
            self.stress.len(),
        ]
    }
}
