//! Chapter-3 design optimisation of the rocker-bogie: scenarios (Table 3.1) and the optimiser.

mod optimize;
mod scenario;

pub use optimize::{
    assess, evaluate, evaluate_with, load_equalised_pivots, minimize_projected, objective,
    obstacle_pivot_height_min, optimize, optimize_with, step_edge_offset, step_pivot_height_min,
    Design, Margins, Metrics, Optimum, SearchSettings,
};
pub use scenario::{Bounds, Scenario, ScenarioFile, SoilSpec, Trafficability, Weights};
