//! `table lookup` end to end: estimated soils matched as the node matches them, on-demand
//! simulation with the table's model and run, and the holds and errors the node would give.

mod cli_support;

use assert_cmd::Command;
use serde_json::Value;
use std::path::Path;

const SANDY_LOAM: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/config/soils/sandy_loam.yaml");

fn lookup(args: &[&str]) -> Value {
    cli_support::cli_json(["table", "lookup", "--json"].iter().chain(args))
}

/// Sandy loam (thesis Table 4.3) renamed, with one line of its file replaced.
fn sandy_loam_variant(dir: &Path, name: &str, from: &str, to: &str) -> String {
    let text = std::fs::read_to_string(SANDY_LOAM).unwrap();
    assert!(text.contains(from), "{from} not in {SANDY_LOAM}");
    let text = text
        .replace(from, to)
        .replace("name: sandy_loam", &format!("name: {name}"));
    let path = dir.join(format!("{name}.yaml"));
    std::fs::write(&path, text).unwrap();
    path.to_string_lossy().into_owned()
}

#[test]
fn estimated_soil_near_a_table_soil_takes_its_cell() {
    let dir = tempfile::tempdir().unwrap();
    // kφ 1515000 → 1560000: one of the six terms of the RMS distance differs.
    let file = sandy_loam_variant(dir.path(), "site_b", "kphi: 1515000.0", "kphi: 1560000.0");
    let est = lookup(&["--soil", &file, "--slope", "10"]);
    let label = lookup(&["--soil", "sandy_loam", "--slope", "10"]);
    let m = &est["soil_match"];
    assert_eq!(m["matched"], "sandy_loam");
    let want = ((1_560_000.0 - 1_515_000.0) / 1_560_000.0) / 6f64.sqrt();
    let got = m["distance"].as_f64().unwrap();
    assert!((got - want).abs() < 1e-12, "distance {got} vs {want}");
    assert_eq!(est["source"], "table");
    for k in ["terrain_key", "radius_m", "width_m", "expected_slip"] {
        assert_eq!(est[k], label[k], "{k}");
    }
}

#[test]
fn unmatched_soil_is_simulated_with_the_tables_run() {
    let dir = tempfile::tempdir().unwrap();
    let file = sandy_loam_variant(dir.path(), "site_c", "n: 0.7", "n: 1.2");
    let ask = lookup(&["--soil", &file, "--slope", "10"]);
    assert_eq!(ask["source"], "none");
    assert!(ask["soil_match"]["matched"].is_null());
    assert!(ask["reason"].as_str().unwrap().contains("--simulate"));

    let sim = lookup(&["--soil", &file, "--slope", "10", "--simulate"]);
    assert_eq!(sim["source"], "simulated");
    assert_eq!(sim["terrain_key"], "estimated:site_c/slope:10");
    assert!(sim["simulated_ms"].as_f64().unwrap() > 0.0);
    // The winner's expected metrics are those of a plain `simulate` run with the grid's run
    // (config/table_grid.yaml: 10 s at 5 ms, 50 % duty, starting in motion) and the
    // on-demand contact model; the on-demand run may stop once settled and complete its
    // means from the last window (docs/contact_model.md), hence 0.5 %, not equality.
    let (r, b) = (
        sim["radius_m"].as_f64().unwrap(),
        sim["width_m"].as_f64().unwrap(),
    );
    let out = Command::cargo_bin("wheel-reconfig")
        .unwrap()
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .args(["simulate", "--soil", &file, "--terrain", "slope:10"])
        .args(["--radius", &r.to_string(), "--width", &b.to_string()])
        .args(["--pwm", "50", "--start", "moving", "--dt", "0.005"])
        .args(["--duration", "10", "--json", "--contact", "tabulated"])
        .output()
        .unwrap();
    assert!(out.status.success());
    let run: Value = serde_json::from_slice(&out.stdout).unwrap();
    let slips: Vec<f64> = run["mean_slip"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap().abs())
        .collect();
    let slip = slips.iter().sum::<f64>() / 3.0;
    let close = |a: f64, b: f64| (a - b).abs() <= 5e-3 * b.abs().max(1e-2);
    assert!(close(sim["expected_slip"].as_f64().unwrap(), slip));
    assert!(close(
        sim["expected_egp_pa"].as_f64().unwrap(),
        run["mean_egp_pa"].as_f64().unwrap()
    ));
    assert!(close(
        sim["expected_power_w"].as_f64().unwrap(),
        run["mean_power_w"].as_f64().unwrap()
    ));
}

#[test]
fn all_stuck_table_cell_holds_without_simulating() {
    // Sandy loam at 25°: every candidate of the shipped table gets stuck (see `table show`).
    let a = lookup(&["--soil", "sandy_loam", "--slope", "25", "--simulate"]);
    assert_eq!(a["source"], "none");
    assert_eq!(a["terrain_key"], "sandy_loam/slope:25");
    assert!(a["simulated_ms"].is_null());
    assert!(a["reason"].as_str().unwrap().contains("holding"));
    // Beyond reach, naming the least-bad candidate the controller names (tests/controller.rs
    // checks that choice against the goodness rule by hand).
    assert_eq!(a["beyond_reach"], true);
    assert!(a["radius_m"].is_null());
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/config/lookup_table.yaml");
    let table: Value = serde_yaml::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let cell = table["cells"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["soil"] == "sandy_loam" && c["terrain"]["slope_deg"] == 25.0)
        .unwrap();
    assert_eq!(cell["winner_radius_m"], Value::Null);
    let least = cell["least_bad_radius_m"].as_f64().unwrap();
    assert_eq!(a["least_bad_radius_m"].as_f64(), Some(least));
    let note = format!("least bad r = {least:.3} m");
    assert!(
        a["reason"].as_str().unwrap().contains(&note),
        "{}",
        a["reason"]
    );
}

#[test]
fn bad_lookup_input_names_the_flag() {
    for (args, needle) in [
        (vec!["--soil", "basalt_dust"], "--soil basalt_dust"),
        (vec!["--soil", "dry_sand", "--slope", "NaN"], "--slope"),
        (vec!["--soil", "dry_sand", "--obstacle=-0.1"], "--obstacle"),
    ] {
        let out = Command::cargo_bin("wheel-reconfig")
            .unwrap()
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .args(["table", "lookup"])
            .args(&args)
            .output()
            .unwrap();
        assert!(!out.status.success(), "{args:?} succeeded");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(needle), "{args:?}: {err}");
    }
}
