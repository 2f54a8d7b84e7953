//! Bad input is rejected before the run with an error naming the field, key or line; terrain
//! profiles and courses match their closed forms.

use assert_cmd::Command;
use std::path::Path;
use wheel_reconfig::physics::Soil;
use wheel_reconfig::plant::{RoverConfig, Terrain, DEFAULT_ROVER_YAML};

fn simulate(args: &[&str]) -> (bool, String, String) {
    let out = Command::cargo_bin("wheel-reconfig")
        .unwrap()
        .arg("simulate")
        .args(args)
        .output()
        .unwrap();
    (
        out.status.success(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn rejected(args: &[&str], needles: &[&str]) {
    let (ok, stdout, stderr) = simulate(args);
    assert!(!ok, "{args:?} succeeded");
    assert!(stdout.is_empty(), "output before the error: {stdout}");
    for n in needles {
        assert!(stderr.contains(n), "{args:?}: '{n}' not in: {stderr}");
    }
}

#[test]
fn wheel_outside_the_actuator_range() {
    rejected(&["--radius", "0.20", "--json"], &["radius_m", "0.13..0.17"]);
}

#[test]
fn step_too_large_for_stability() {
    rejected(&["--dt", "0.05", "--json"], &["dt_s", "step too large"]);
}

#[test]
fn bad_terrain_spec() {
    rejected(&["--terrain", "slope:abc"], &["terrain", "slope angle"]);
}

#[test]
fn course_with_a_gap_or_an_overlap() {
    let dir = tempfile::tempdir().unwrap();
    let gap = dir.path().join("gap.yaml");
    std::fs::write(
        &gap,
        "name: g\nsegments:\n  - {start_m: -5.0, end_m: 1.0, profile: flat, soil: dry_sand}\n  - {start_m: 1.2, end_m: 9.0, profile: flat, soil: dry_sand}\n",
    )
    .unwrap();
    rejected(
        &["--course", gap.to_str().unwrap()],
        &["gap.yaml:4", "segments[1]", "gap of 0.2000 m"],
    );
    let over = dir.path().join("over.yaml");
    std::fs::write(
        &over,
        "name: o\nsegments:\n  - {start_m: -5.0, end_m: 1.0, profile: flat, soil: dry_sand}\n  - {start_m: 0.5, end_m: 9.0, profile: flat, soil: dry_sand}\n",
    )
    .unwrap();
    rejected(
        &["--course", over.to_str().unwrap()],
        &["over.yaml:4", "segments[1]", "overlaps"],
    );
}

#[test]
fn impossible_geometry_names_key_and_line() {
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("rover.yaml");
    // Bogie pivot behind the rear wheel: the bogie cannot stand on both wheels.
    let text = DEFAULT_ROVER_YAML.replace(
        "bogie_pivot_m: [0.375, 0.45]",
        "bogie_pivot_m: [0.05, 0.45]",
    );
    let line = text
        .lines()
        .position(|l| l.contains("bogie_pivot_m:"))
        .unwrap()
        + 1;
    std::fs::write(&f, &text).unwrap();
    rejected(
        &["--rover", f.to_str().unwrap()],
        &[
            &format!("rover.yaml:{line}"),
            "bogie_pivot_m",
            "between the rear and middle wheels",
        ],
    );
}

#[test]
fn typo_in_rover_config_names_the_key_and_line() {
    let text = DEFAULT_ROVER_YAML.replace("chassis_kg:", "chasis_kg:");
    let line = text.lines().position(|l| l.contains("chasis_kg")).unwrap() + 1;
    let err = RoverConfig::from_yaml_str(&text, Path::new("r.yaml"))
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("chasis_kg") && err.contains(&format!("r.yaml:{line}")),
        "{err}"
    );
}

#[test]
fn wheels_that_would_overlap_are_rejected() {
    let text = DEFAULT_ROVER_YAML
        .replace("radius_max_m: 0.17", "radius_max_m: 0.24")
        .replace("[0.17, 0.18]]", "[0.24, 0.11]]");
    let err = RoverConfig::from_yaml_str(&text, Path::new("r.yaml"))
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("radius_max_m") && err.contains("overlap"),
        "{err}"
    );
}

#[test]
fn json_output_is_one_object_with_the_run_metrics() {
    let (ok, stdout, stderr) = simulate(&["--duration", "1", "--dt", "0.005", "--json"]);
    assert!(ok, "{stderr}");
    let v: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    for k in [
        "distance_m",
        "mean_speed_mps",
        "mean_slip",
        "max_slip",
        "energy_j",
        "mean_power_w",
        "mean_egp_pa",
        "stuck",
        "final_pitch_deg",
    ] {
        assert!(v.get(k).is_some(), "missing {k}");
    }
    assert_eq!(v["mean_slip"].as_array().unwrap().len(), 3);
}

#[test]
fn slope_and_bump_profiles_match_their_closed_forms() {
    let sand = Soil::builtin("dry_sand").unwrap();
    let slope = Terrain::from_spec("slope:20", sand.clone()).unwrap();
    for x in [0.0, 1.0, 1.2, 2.0, 5.0] {
        let want = if x <= 1.2 {
            0.0
        } else {
            20f64.to_radians().tan() * (x - 1.2)
        };
        assert!((slope.height(x) - want).abs() < 1e-12, "slope at {x}");
    }
    let bump = Terrain::from_spec("bump:0.15", sand).unwrap();
    for x in [1.0, 1.5, 1.8, 2.1, 3.0] {
        let want = if (1.2..=2.4).contains(&x) {
            0.15 * (std::f64::consts::PI * (x - 1.2) / 1.2).sin()
        } else {
            0.0
        };
        // 1 cm chords of the sine: error below h·(π·0.01/1.2)²/8.
        assert!(
            (bump.height(x) - want).abs() < 2e-5,
            "bump at {x}: {} vs {want}",
            bump.height(x)
        );
    }
}

#[test]
fn shipped_course_switches_soil_and_profile_by_segment() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("config/courses/sand_to_loam_hill.yaml");
    let t = Terrain::from_course_file(&path).unwrap();
    assert_eq!(t.soil_at(0.0).name, "dry_sand");
    assert_eq!(t.soil_at(2.0).name, "sandy_loam");
    assert_eq!(t.soil_at(5.0).name, "clayey_soil");
    let top = 2.5 * 10f64.to_radians().tan();
    assert!((t.height(4.0) - top).abs() < 1e-9);
    assert!(
        (t.height(4.5) - (top + 0.10)).abs() < 1e-9,
        "{}",
        t.height(4.5)
    );
    assert!((t.height(10.0) - top).abs() < 1e-6);
}

#[test]
fn width_outside_the_actuator_range_is_rejected() {
    rejected(&["--width", "0.30"], &["width_m", "0.18", "0.22"]);
}

#[test]
fn csv_and_plots_are_written() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("run.csv");
    let plots = dir.path().join("plots");
    let (ok, _, stderr) = simulate(&[
        "--terrain",
        "bump:0.15",
        "--start",
        "moving",
        "--duration",
        "2",
        "--dt",
        "0.005",
        "--csv",
        csv.to_str().unwrap(),
        "--plot",
        plots.to_str().unwrap(),
    ]);
    assert!(ok, "{stderr}");
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert!(head.contains(&"wheel3_slip") && head.contains(&"pitch_deg"));
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), 201, "2 s every 10 ms plus the initial state");
    assert!(rows
        .iter()
        .all(|r| r.split(',').count() == head.len() && !r.contains("NaN")));
    for f in ["trajectory.svg", "slip.svg", "state.svg"] {
        let svg = std::fs::read_to_string(plots.join(f)).unwrap();
        assert!(svg.contains("<svg") && svg.contains("polyline"), "{f}");
    }
}

#[test]
fn a_start_on_ground_the_linkage_cannot_span_is_rejected() {
    rejected(
        &["--terrain", "points:0,0;0.4,0;0.41,0.5;5,0.5"],
        &["initial pose", "cannot close"],
    );
}
