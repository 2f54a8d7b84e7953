//! The table decision of one terrain query: the one code path of the controller and of
//! `table lookup`. Pure: the table in, a choice or the reason there is none out.

use crate::table::{Cell, Miss, Query, Table};

/// What the table says for a query.
#[derive(Debug, Clone, PartialEq)]
pub enum TableDecision {
    /// A cell's winner: `reason` is "table: KEY".
    Choose {
        cell: usize,
        candidate: usize,
        reason: String,
    },
    /// The cell is beyond reach (every candidate stuck): hold, with the least-bad candidate
    /// in `reason`.
    Hold { key: String, reason: String },
    /// The table does not cover the query (simulate on demand or fall back).
    Miss(Miss),
}

/// Looks `soil`/slope/obstacle up in `table` with the hold rule (`previous` cell, `hold`
/// fraction of a spacing) and says what to do.
pub fn from_table(
    table: &Table,
    soil: &str,
    slope_deg: f64,
    obstacle_m: f64,
    previous: Option<usize>,
    hold: f64,
) -> TableDecision {
    from_table_with(
        table,
        soil,
        slope_deg,
        obstacle_m,
        previous,
        hold,
        |_, cell| format!("table: {}", cell.key()),
    )
}

/// [`from_table`] with the reason of a choice made by `reason` from the chosen cell (index
/// and cell), so a caller that keeps the cells' keys does not format them per query.
pub fn from_table_with(
    table: &Table,
    soil: &str,
    slope_deg: f64,
    obstacle_m: f64,
    previous: Option<usize>,
    hold: f64,
    reason: impl FnOnce(usize, &Cell) -> String,
) -> TableDecision {
    let q = Query {
        soil,
        slope_deg,
        obstacle_m,
    };
    match table.lookup(&q, previous, hold) {
        Ok(hit) => match table.cells.get(hit.cell) {
            Some(cell) => TableDecision::Choose {
                cell: hit.cell,
                candidate: hit.candidate,
                reason: reason(hit.cell, cell),
            },
            None => TableDecision::Miss(Miss::UnknownSoil(soil.to_string())),
        },
        Err(Miss::NoViableCandidate(key)) => {
            let note = table
                .cells
                .iter()
                .find(|c| c.key() == key)
                .map(|c| c.beyond_reach_note(&table.candidates))
                .unwrap_or_else(|| "every candidate gets stuck".into());
            TableDecision::Hold {
                reason: format!("{key}: {note} in the table; holding"),
                key,
            }
        }
        Err(m) => TableDecision::Miss(m),
    }
}

/// An on-demand cell's winner, or the hold reason when it is beyond reach.
pub fn from_simulated(cell: &Cell, table: &Table) -> Result<usize, String> {
    cell.winner.ok_or_else(|| {
        format!(
            "{}: {} (simulated on demand); holding",
            cell.key(),
            cell.beyond_reach_note(&table.candidates)
        )
    })
}
