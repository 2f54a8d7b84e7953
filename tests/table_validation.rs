//! The table is a safety input: an edited or damaged table is refused on load with the file
//! named, and whatever a table says, the guard before publishing keeps every wheel command
//! inside the actuator's range and finite.

use assert_cmd::Command;
use wheel_reconfig::control::{safe_command, safe_wheel_state};
use wheel_reconfig::msgs::{WheelReconfig, WheelState};
use wheel_reconfig::plant::RoverConfig;
use wheel_reconfig::table::Table;

const SHIPPED: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/config/lookup_table.yaml");

fn shipped() -> String {
    std::fs::read_to_string(SHIPPED).unwrap()
}

/// Loads an edit of the shipped table and returns the error text.
fn refused(from: &str, to: &str) -> String {
    let text = shipped();
    let edited = text.replacen(from, to, 1);
    assert_ne!(edited, text, "the edit '{from}' must apply");
    match Table::from_yaml(&edited, "edited.yaml", None) {
        Ok(_) => panic!("an edited table ({from} -> {to}) was accepted"),
        Err(e) => {
            let e = e.to_string();
            assert!(e.contains("edited.yaml"), "the error names the file: {e}");
            e
        }
    }
}

#[test]
fn the_shipped_table_passes_full_validation_and_its_fingerprint_recomputes() {
    let t = Table::from_yaml(&shipped(), "config/lookup_table.yaml", None).unwrap();
    let again = Table::load(std::path::Path::new(SHIPPED), Some(&t.fingerprint)).unwrap();
    assert_eq!(again.cells, t.cells);
}

#[test]
fn a_candidate_outside_the_actuator_range_is_refused() {
    let e = refused(
        "- radius_m: 0.17\n  width_m: 0.18",
        "- radius_m: 0.17\n  width_m: -0.18",
    );
    assert!(e.contains("width_m"), "{e}");
    let e = refused(
        "- radius_m: 0.13\n  width_m: 0.22",
        "- radius_m: 0.5\n  width_m: 0.22",
    );
    assert!(e.contains("radius_m"), "{e}");
}

#[test]
fn nan_soils_thresholds_and_grid_values_are_refused() {
    let e = refused("  n: 1.1", "  n: .nan");
    assert!(e.contains("soil 'dry_sand': n"), "{e}");
    let e = refused("soil_match_threshold: 0.15", "soil_match_threshold: .nan");
    assert!(e.contains("soil_match_threshold"), "{e}");
    let e = refused("soil_match_threshold: 0.15", "soil_match_threshold: 7.0");
    assert!(e.contains("soil_match_threshold"), "{e}");
    let e = refused("  slopes_deg:\n  - 5.0", "  slopes_deg:\n  - .nan");
    assert!(e.contains("slopes_deg"), "{e}");
}

#[test]
fn a_changed_fingerprint_or_soil_parameter_is_detected() {
    // Flip the first hex digit of whatever fingerprint the shipped table carries.
    let text = shipped();
    let at = text.find("\nfingerprint: ").unwrap() + "\nfingerprint: ".len();
    let digit = &text[at..at + 1];
    let other = if digit == "0" { "1" } else { "0" };
    let e = refused(
        &format!("fingerprint: {digit}"),
        &format!("fingerprint: {other}"),
    );
    assert!(e.contains("fingerprint") && e.contains("edited"), "{e}");
    // A finite, valid but different soil parameter: only the fingerprint can tell.
    let e = refused("  kc: 900.0", "  kc: 901.0");
    assert!(e.contains("fingerprint"), "{e}");
}

#[test]
fn cells_must_cover_the_grid_once() {
    let text = shipped();
    let first = text
        .find("- soil: dry_sand\n  terrain:\n    kind: flat")
        .unwrap();
    let second = text[first + 1..].find("- soil: ").unwrap() + first + 1;
    let mut dup = text.clone();
    dup.replace_range(second..second, &text[first..second]);
    let e = Table::from_yaml(&dup, "dup.yaml", None)
        .unwrap_err()
        .to_string();
    assert!(e.contains("dry_sand/flat") && e.contains("twice"), "{e}");
    let mut missing = text.clone();
    missing.replace_range(first..second, "");
    let e = Table::from_yaml(&missing, "missing.yaml", None)
        .unwrap_err()
        .to_string();
    assert!(e.contains("dry_sand/flat") && e.contains("missing"), "{e}");
}

#[test]
fn table_lookup_refuses_an_edited_table_naming_it() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("edited.yaml");
    std::fs::write(
        &p,
        shipped().replacen(
            "- radius_m: 0.17\n  width_m: 0.18",
            "- radius_m: 0.17\n  width_m: -0.18",
            1,
        ),
    )
    .unwrap();
    let out = Command::cargo_bin("wheel-reconfig")
        .unwrap()
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .args(["table", "lookup", "--soil", "dry_sand", "--table"])
        .arg(&p)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(
        err.contains("edited.yaml") && err.contains("width_m"),
        "{err}"
    );
}

fn command(r: f64, b: f64) -> WheelReconfig {
    WheelReconfig {
        name: vec!["a".into(), "b".into()],
        radius_m: vec![0.15, r],
        width_m: vec![0.2, b],
        expected_slip: f64::NAN,
        ..Default::default()
    }
}

#[test]
fn the_guard_refuses_non_finite_and_out_of_range_commands_and_clamps_rounding() {
    let act = RoverConfig::builtin().unwrap().actuator;
    for (r, b) in [
        (f64::NAN, 0.2),
        (0.15, f64::INFINITY),
        (0.12, 0.2),
        (0.15, -0.18),
        (0.15, 0.3),
    ] {
        let why = safe_command(&command(r, b), &act).unwrap_err();
        assert!(why.contains("[1]"), "the reason names the value: {why}");
    }
    // Float rounding just past the ends is clamped onto the range.
    let ok = safe_command(&command(0.17 + 1e-9, 0.18 - 1e-9), &act).unwrap();
    assert_eq!(ok.radius_m, vec![0.15, 0.17]);
    assert_eq!(ok.width_m, vec![0.2, 0.18]);
    assert_eq!(ok.expected_slip, 0.0, "informational NaN is zeroed");
    // Lengths that do not match: refused.
    let mut bad = command(0.15, 0.2);
    bad.width_m.pop();
    assert!(safe_command(&bad, &act).is_err());
    let ws = WheelState {
        name: vec!["a".into()],
        radius_m: vec![0.15],
        width_m: vec![0.2],
        angular_velocity_rad_s: vec![f64::NAN],
        motor_current_a: vec![1.0],
        duty_cycle: vec![50.0],
        actuator_status: vec![0],
        ..Default::default()
    };
    assert!(safe_wheel_state(&ws, &act)
        .unwrap_err()
        .contains("angular_velocity"));
}
