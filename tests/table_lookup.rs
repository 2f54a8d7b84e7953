//! Table building, the look-up rule, staleness detection and atomic writing.

use std::path::Path;
use wheel_reconfig::physics::Soil;
use wheel_reconfig::plant::RoverConfig;
use wheel_reconfig::table::{
    build, fingerprint, grid_soils, CandidateSimulator, Grid, Miss, OnDemand, OnDemandKey, Query,
    SteadyStateSimulator, Table, TerrainKind,
};

const SHIPPED_GRID: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/config/table_grid.yaml");
const SHIPPED_TABLE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/config/lookup_table.yaml");

fn small_grid() -> Grid {
    let mut g = Grid::from_file(Path::new(SHIPPED_GRID)).unwrap();
    g.soils = vec!["dry_sand".into(), "sandy_loam".into()];
    g.slopes_deg = vec![10.0, 20.0];
    g.obstacles_m = vec![0.10, 0.20];
    g
}

/// The simulator the shipped table was built with.
fn shipped_simulator(model: &str) -> Box<dyn CandidateSimulator> {
    match model {
        "steady" => Box::new(SteadyStateSimulator::default()),
        other => wheel_reconfig::cli::table::simulator_by_name(other).unwrap(),
    }
}

#[test]
fn shipped_table_is_current_and_a_small_rebuild_matches_it() {
    let shipped = Table::load(Path::new(SHIPPED_TABLE), None).unwrap();
    let grid = Grid::from_file(Path::new(SHIPPED_GRID)).unwrap();
    let sim = shipped_simulator(&shipped.model);
    // Not stale: the shipped grid, soils and model give the recorded fingerprint.
    let fp = fingerprint(
        &grid,
        &grid_soils(&grid).unwrap(),
        sim.as_ref(),
        &RoverConfig::builtin().unwrap(),
    );
    assert_eq!(
        fp, shipped.fingerprint,
        "config/lookup_table.yaml is stale: run `wheel-reconfig table build`"
    );
    Table::load(Path::new(SHIPPED_TABLE), Some(&fp)).unwrap();
    // Rebuilding a sub-grid by the same code path reproduces the shipped cells exactly.
    let mut sub = grid.clone();
    sub.soils = vec!["sandy_loam".into()];
    sub.slopes_deg = vec![grid.slopes_deg[1]];
    sub.obstacles_m = vec![grid.obstacles_m[0]];
    let rebuilt = build(
        &sub,
        &RoverConfig::builtin().unwrap(),
        sim.as_ref(),
        2,
        &|| {},
    )
    .unwrap();
    assert_eq!(rebuilt.cells.len(), 3);
    for cell in &rebuilt.cells {
        let same = shipped
            .cells
            .iter()
            .find(|c| c.soil == cell.soil && c.terrain == cell.terrain)
            .unwrap();
        assert_eq!(same.metrics, cell.metrics, "{}", cell.key());
        assert_eq!(same.winner, cell.winner, "{}", cell.key());
    }
}

#[test]
fn lookup_takes_the_nearest_grid_point_and_holds_between_points() {
    let t = build(
        &small_grid(),
        &RoverConfig::builtin().unwrap(),
        &SteadyStateSimulator::default(),
        2,
        &|| {},
    )
    .unwrap();
    let cell_of = |soil: &str, slope: f64, obstacle: f64, prev: Option<usize>| {
        t.lookup(
            &Query {
                soil,
                slope_deg: slope,
                obstacle_m: obstacle,
            },
            prev,
            0.25,
        )
        .map(|h| t.cells[h.cell].key())
    };
    assert_eq!(
        cell_of("dry_sand", 0.0, 0.0, None).unwrap(),
        "dry_sand/flat"
    );
    assert_eq!(
        cell_of("dry_sand", 12.0, 0.0, None).unwrap(),
        "dry_sand/slope:10"
    );
    assert_eq!(
        cell_of("dry_sand", 16.0, 0.0, None).unwrap(),
        "dry_sand/slope:20"
    );
    assert_eq!(
        cell_of("dry_sand", 0.0, 0.12, None).unwrap(),
        "dry_sand/bump:0.1"
    );
    // Below half the smallest obstacle the slope axis decides.
    assert_eq!(
        cell_of("dry_sand", 0.0, 0.04, None).unwrap(),
        "dry_sand/flat"
    );
    // Hold: coming from slope:10, 16° (1° past the midpoint, within 0.25 × 10° = 2.5°) stays.
    let s10 = t
        .cells
        .iter()
        .position(|c| c.key() == "dry_sand/slope:10")
        .unwrap();
    assert_eq!(
        cell_of("dry_sand", 16.0, 0.0, Some(s10)).unwrap(),
        "dry_sand/slope:10"
    );
    assert_eq!(
        cell_of("dry_sand", 18.0, 0.0, Some(s10)).unwrap(),
        "dry_sand/slope:20"
    );
    // A previous cell of another soil does not hold.
    let loam = t
        .cells
        .iter()
        .position(|c| c.key() == "sandy_loam/slope:10")
        .unwrap();
    assert_eq!(
        cell_of("dry_sand", 16.0, 0.0, Some(loam)).unwrap(),
        "dry_sand/slope:20"
    );
    // Outside the grid (beyond half a spacing past 20°) and unknown soils are misses.
    assert!(cell_of("dry_sand", 26.0, 0.0, None).is_err());
    assert!(matches!(
        t.lookup(
            &Query {
                soil: "dry_sand",
                slope_deg: 26.0,
                obstacle_m: 0.0
            },
            None,
            0.0
        ),
        Err(Miss::OutsideGrid { .. })
    ));
    assert!(matches!(
        t.lookup(
            &Query {
                soil: "basalt",
                slope_deg: 0.0,
                obstacle_m: 0.0
            },
            None,
            0.0
        ),
        Err(Miss::UnknownSoil(_))
    ));
    assert!(t
        .lookup(
            &Query {
                soil: "dry_sand",
                slope_deg: f64::NAN,
                obstacle_m: 0.0
            },
            None,
            0.0
        )
        .is_err());
}

#[test]
fn the_winner_is_the_best_total_and_its_metrics_are_reported() {
    let t = build(
        &small_grid(),
        &RoverConfig::builtin().unwrap(),
        &SteadyStateSimulator::default(),
        1,
        &|| {},
    )
    .unwrap();
    for c in &t.cells {
        if let Some(w) = c.winner {
            let best = c
                .goodness
                .iter()
                .filter_map(|g| g.total)
                .fold(f64::MIN, f64::max);
            assert_eq!(c.goodness[w].total, Some(best));
            assert!(!c.metrics[w].stuck);
        } else {
            assert!(c.metrics.iter().all(|m| m.stuck), "{}", c.key());
        }
    }
    // Jobs do not change results.
    let t2 = build(
        &small_grid(),
        &RoverConfig::builtin().unwrap(),
        &SteadyStateSimulator::default(),
        2,
        &|| {},
    )
    .unwrap();
    assert_eq!(t.cells, t2.cells);
}

#[test]
fn unknown_soils_match_a_table_soil_only_when_close() {
    let t = build(
        &small_grid(),
        &RoverConfig::builtin().unwrap(),
        &SteadyStateSimulator::default(),
        2,
        &|| {},
    )
    .unwrap();
    let mut near = Soil::builtin("dry_sand").unwrap();
    near.name = "estimate".into();
    near.kc *= 1.05;
    near.friction_angle_deg += 1.0;
    let (m, d) = t.match_soil(&near).unwrap();
    assert_eq!(m.name, "dry_sand");
    assert!(d > 0.0 && d < 0.05, "{d}");
    let mut far = near.clone();
    far.kc *= 20.0;
    far.shear_modulus_m *= 5.0;
    assert!(t.match_soil(&far).is_none());
}

#[test]
fn stale_or_edited_tables_are_rejected_and_saving_is_atomic() {
    let dir = tempfile::tempdir().unwrap();
    let t = build(
        &small_grid(),
        &RoverConfig::builtin().unwrap(),
        &SteadyStateSimulator::default(),
        2,
        &|| {},
    )
    .unwrap();
    let p = dir.path().join("t.yaml");
    t.save(&p).unwrap();
    assert_eq!(
        std::fs::read_dir(dir.path()).unwrap().count(),
        1,
        "no temporary file left behind"
    );
    let back = Table::load(&p, Some(&t.fingerprint)).unwrap();
    assert_eq!(back.cells, t.cells);
    let err = Table::load(&p, Some("0123456789abcdef"))
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("another model version") && err.contains("t.yaml"),
        "{err}"
    );
    // A hand edit of a winner is detected.
    let text = std::fs::read_to_string(&p).unwrap();
    let edited = text.replacen("winner_radius_m: 0.17", "winner_radius_m: 0.13", 1);
    assert_ne!(edited, text);
    std::fs::write(&p, edited).unwrap();
    assert!(Table::load(&p, None)
        .unwrap_err()
        .to_string()
        .contains("winner_radius_m"));
    std::fs::write(&p, "format: [").unwrap();
    assert!(Table::load(&p, None)
        .unwrap_err()
        .to_string()
        .contains("t.yaml:"));
}

#[test]
fn a_grid_without_candidates_or_with_bad_values_is_an_error() {
    let text = std::fs::read_to_string(SHIPPED_GRID).unwrap();
    let cases = [
        (text.replace("count: 9", "count: 0"), "candidates.count"),
        (
            text.replace("[5, 10, 15, 20, 25, 30]", "[5, 20, 10]"),
            "slopes_deg",
        ),
        (text.replace("duty_pct: 50.0", "duty_pct: .nan"), "duty_pct"),
        (text.replace("soils:", "soil:"), "soil"),
    ];
    for (t, needle) in cases {
        let err = Grid::from_yaml_str(&t, Path::new("grid.yaml"))
            .unwrap_err()
            .to_string();
        assert!(err.contains(needle) && err.contains("grid.yaml"), "{err}");
    }
}

#[test]
fn on_demand_decisions_are_cached_and_bounded() {
    let grid = small_grid();
    let sim = SteadyStateSimulator::default();
    let cands = wheel_reconfig::table::candidates(&grid, &sim).unwrap();
    let soil = Soil::builtin("dry_sand").unwrap();
    let terrain = TerrainKind::Slope { slope_deg: 12.5 };
    let cell = OnDemand::decide(&sim, &grid, &cands, &soil, terrain, &|| false).unwrap();
    // The same result as a table cell built for that terrain.
    let mut g = grid.clone();
    g.soils = vec!["dry_sand".into()];
    g.slopes_deg = vec![12.5];
    g.obstacles_m = vec![];
    let t = build(&g, &RoverConfig::builtin().unwrap(), &sim, 1, &|| {}).unwrap();
    assert_eq!(t.cells[1].metrics, cell.metrics);
    let mut cache = OnDemand::new(2);
    for (i, s) in [1.0, 2.0, 3.0].iter().enumerate() {
        cache.insert(
            OnDemandKey::new(&soil, TerrainKind::Slope { slope_deg: *s }),
            cell.clone(),
        );
        assert_eq!(cache.len(), (i + 1).min(2));
    }
    assert!(cache
        .get(&OnDemandKey::new(
            &soil,
            TerrainKind::Slope { slope_deg: 1.0 }
        ))
        .is_none());
    assert!(
        cache
            .get(&OnDemandKey::new(
                &soil,
                TerrainKind::Slope { slope_deg: 3.1 }
            ))
            .is_some(),
        "0.5° quantisation"
    );
    assert!(OnDemand::decide(&sim, &grid, &cands, &soil, terrain, &|| true).is_err());
}
