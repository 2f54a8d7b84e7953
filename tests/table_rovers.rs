//! Tables for any rover: a table records the rover it was built for, validates against it on
//! load, and the node and replay use it. The shipped second rover (Curiosity scale) is checked
//! against its own file and actuator, and against the small rover's table.

mod cli_support;

use assert_cmd::Command;
use std::path::Path;
use wheel_reconfig::plant::RoverConfig;
use wheel_reconfig::table::Table;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

fn path(p: &str) -> std::path::PathBuf {
    Path::new(ROOT).join(p)
}

fn big_table() -> Table {
    Table::load(&path("config/rovers/curiosity_scale_table.yaml"), None).unwrap()
}

#[test]
fn each_shipped_table_records_its_rover() {
    let small = Table::load(&path("config/lookup_table.yaml"), None).unwrap();
    assert_eq!(small.rover, RoverConfig::builtin().unwrap());
    let big = big_table();
    let file = RoverConfig::from_file(&path("config/rovers/curiosity_scale.yaml")).unwrap();
    assert_eq!(big.rover, file);
    // Table 3.1's 900 kg rover at r = 0.375 m: the scaled total and the design radius.
    let total = file.geometry.mass_model(&file.masses).unwrap().total_kg;
    assert!(
        (total - 57.42 * 2.5f64.powi(3)).abs() < 0.5,
        "total {total} kg"
    );
    assert_eq!(file.geometry.design_radius_m, 0.375);
}

#[test]
fn big_rover_candidates_lie_on_its_own_actuator_and_coupling_curve() {
    let t = big_table();
    let act = &t.rover.actuator;
    assert_eq!(t.candidates.len(), 9);
    for c in &t.candidates {
        assert!(c.radius_m >= act.radius_min_m && c.radius_m <= act.radius_max_m);
        // The file's coupling: b = 0.875 − r (the shipped b = 0.35 − r scaled by 2.5).
        assert!((c.width_m - (0.875 - c.radius_m)).abs() < 1e-12, "{c:?}");
    }
    // Its winners are its own radii, all above the small rover's largest wheel.
    let small = Table::load(&path("config/lookup_table.yaml"), None).unwrap();
    let small_max = small.rover.actuator.radius_max_m;
    let winners: Vec<f64> = t.cells.iter().filter_map(|c| c.winner_radius_m).collect();
    assert!(winners.len() >= 30, "{} winners", winners.len());
    assert!(winners
        .iter()
        .all(|r| *r > small_max && t.candidates.iter().any(|c| c.radius_m == *r)));
}

#[test]
fn an_edited_rover_in_a_table_is_refused() {
    let text = std::fs::read_to_string(path("config/rovers/curiosity_scale_table.yaml")).unwrap();
    let edited = text.replacen("chassis_kg: 468.75", "chassis_kg: 400.0", 1);
    assert_ne!(edited, text);
    let e = Table::from_yaml(&edited, "edited.yaml", None)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("edited.yaml") && e.contains("fingerprint"),
        "{e}"
    );
}

#[test]
fn node_accepts_the_big_rover_table() {
    let v = cli_support::cli_json([
        "node",
        "--check",
        "--json",
        "--ros-args",
        "-p",
        "table_file:=config/rovers/curiosity_scale_table.yaml",
    ]);
    assert_eq!(
        v["table"]["fingerprint"].as_str(),
        Some(big_table().fingerprint.as_str())
    );
}

#[test]
fn replay_refuses_a_rover_the_table_was_not_built_for() {
    let bag = path("bags/dry_sand_slope.mcap");
    let dir = tempfile::tempdir().unwrap();
    let out = Command::cargo_bin("wheel-reconfig")
        .unwrap()
        .current_dir(ROOT)
        .arg("replay")
        .arg(&bag)
        .args([
            "--table",
            "config/rovers/curiosity_scale_table.yaml",
            "--rover",
            "config/rover.yaml",
            "--report",
        ])
        .arg(dir.path().join("r.json"))
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("built for another rover"), "{err}");
}

#[test]
fn replay_without_rover_runs_the_tables_rover_from_any_directory() {
    // A bag with no recorded wheel state (it starts at the rover's design radius), replayed
    // from outside the repository with only the big rover's table named.
    let dir = tempfile::tempdir().unwrap();
    let out = Command::cargo_bin("wheel-reconfig")
        .unwrap()
        .current_dir(dir.path())
        .arg("replay")
        .arg(path("bags/soil_and_slope"))
        .arg("--table")
        .arg(path("config/rovers/curiosity_scale_table.yaml"))
        .arg("--json")
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let r: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let big =
        wheel_reconfig::plant::RoverConfig::from_file(&path("config/rovers/curiosity_scale.yaml"))
            .unwrap();
    let mass = r["rover_mass_kg"].as_f64().unwrap();
    assert!(
        mass > 500.0,
        "the table's rover, not the built-in 57 kg one: {mass} kg"
    );
    for c in r["reconfigurations"].as_array().unwrap() {
        let radius = c["to_radius_m"].as_f64().unwrap();
        big.actuator.check_radius("to_radius_m", radius).unwrap();
    }
}

#[test]
fn table_build_takes_a_rover_file() {
    // A one-soil, flat-only grid of three candidates for the big rover: built without
    // recompiling, the table names that rover and its candidates are on its curve.
    let dir = tempfile::tempdir().unwrap();
    let grid = dir.path().join("grid.yaml");
    let text = std::fs::read_to_string(path("config/rovers/curiosity_scale_grid.yaml")).unwrap();
    let text = text
        .replace("  - sandy_loam\n  - clayey_soil\n  - mars_simulant\n", "")
        .replace("[5, 10, 15, 20, 25, 30]", "[]")
        .replace("[0.125, 0.25, 0.375, 0.5]", "[]")
        .replace("count: 9", "count: 3")
        .replace("duration_s: 10.0", "duration_s: 2.0");
    std::fs::write(&grid, text).unwrap();
    let out = dir.path().join("t.yaml");
    let built = cli_support::cli_json([
        "table".as_ref(),
        "build".as_ref(),
        "--json".as_ref(),
        "--jobs".as_ref(),
        "1".as_ref(),
        "--rover".as_ref(),
        path("config/rovers/curiosity_scale.yaml").as_os_str(),
        "--grid".as_ref(),
        grid.as_os_str(),
        "--out".as_ref(),
        out.as_os_str(),
    ]);
    assert_eq!(built["cells"], 1);
    let t = Table::load(&out, None).unwrap();
    assert_eq!(t.rover, big_table().rover);
    for (c, r) in t.candidates.iter().zip([0.325, 0.375, 0.425]) {
        assert!((c.radius_m - r).abs() < 1e-12 && (c.width_m - (0.875 - r)).abs() < 1e-12);
    }
}
