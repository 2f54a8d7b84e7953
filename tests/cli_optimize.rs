//! `wheel-reconfig optimize` end to end: JSON fields and values (thesis Tables 3.4/3.5),
//! table output, SVG plots, and bad input with exit code ≠ 0.

mod cli_support;

use assert_cmd::Command;
use std::path::Path;

fn cmd() -> Command {
    Command::cargo_bin("wheel-reconfig").unwrap()
}

fn json(args: &[&str]) -> serde_json::Value {
    cli_support::cli_json(args)
}

fn num(v: &serde_json::Value, key: &str) -> f64 {
    v[key]
        .as_f64()
        .unwrap_or_else(|| panic!("no number '{key}' in {v}"))
}

/// One JSON object with SI field names; URC values of Tables 3.4/3.5 (rows of 3.5 swapped
/// back, docs/thesis_errata.md): r = 0.15, x1 = x2 = 0.45, power ≈ 374.38 W, EGP ≈ 2931.68 Pa (±0.1%).
#[test]
fn urc_json_reports_the_thesis_optimum() {
    let v = json(&["optimize", "--scenario", "urc", "--json"]);
    assert!((num(&v, "radius_m") - 0.15).abs() < 1e-6, "{v}");
    assert!((num(&v, "x1_m") - 0.45).abs() < 1e-6, "{v}");
    assert!((num(&v, "x2_m") - 0.45).abs() < 1e-6, "{v}");
    assert!((num(&v, "xb_m") - 0.675).abs() < 1e-6, "{v}");
    assert!((num(&v, "width_m") - 0.1858).abs() < 2e-4, "{v}");
    assert!((num(&v, "power_w") - 374.38).abs() / 374.38 < 1e-3, "{v}");
    assert!((num(&v, "egp_pa") - 2931.68).abs() / 2931.68 < 1e-3, "{v}");
    // (3.19) with Table 3.3's weights: 0.5·P/1 + 0.5·EGP/10.
    let j = 0.5 * num(&v, "power_w") + 0.5 * num(&v, "egp_pa") / 10.0;
    assert!((num(&v, "objective") - j).abs() < 1e-9, "{v}");
    assert!(num(&v["margins"], "length_m").abs() < 1e-9, "{v}");
}

#[test]
fn curiosity_json_reports_the_thesis_optimum() {
    let v = json(&["optimize", "--scenario", "curiosity", "--json"]);
    assert!((num(&v, "radius_m") - 0.375).abs() < 1e-6, "{v}");
    assert!((num(&v, "power_w") - 13.40).abs() / 13.40 < 1e-3, "{v}");
    assert!((num(&v, "egp_pa") - 8176.44).abs() / 8176.44 < 1e-3, "{v}");
}

#[test]
fn table_output_and_scenario_file() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("config/scenarios/curiosity.yaml");
    let out = cmd()
        .args(["optimize", "--scenario", path.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("0.3750") && text.contains("1.1250"), "{text}");
    assert!(text.contains("power_w") && text.contains("13.4"), "{text}");
}

/// `--plot DIR` writes the SVG sweeps of Figs 3.10–3.15 and 3.17.
#[test]
fn plot_writes_the_figures() {
    let dir = tempfile::tempdir().unwrap();
    let v = json(&[
        "optimize",
        "--scenario",
        "urc",
        "--json",
        "--plot",
        dir.path().to_str().unwrap(),
    ]);
    for fig in ["3_10", "3_11", "3_12", "3_13", "3_14", "3_15", "3_17"] {
        let file = std::fs::read_dir(dir.path())
            .unwrap()
            .filter_map(|e| e.ok())
            .find(|e| {
                e.file_name()
                    .to_string_lossy()
                    .starts_with(&format!("fig{fig}_"))
            })
            .unwrap_or_else(|| panic!("no figure {fig}"));
        let svg = std::fs::read_to_string(file.path()).unwrap();
        assert!(svg.contains("<svg") && svg.contains("polyline"), "{fig}");
    }
    assert_eq!(v["plots"].as_array().unwrap().len(), 7);
}

fn fails_with(args: &[&str], needles: &[&str]) {
    let out = cmd().args(args).output().unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    for n in needles {
        assert!(err.contains(n), "stderr lacks '{n}': {err}");
    }
}

#[test]
fn unknown_scenario_name_fails() {
    fails_with(
        &["optimize", "--scenario", "mars2020"],
        &["unknown scenario 'mars2020'", "urc", "curiosity"],
    );
}

fn bad_file(from: &str, to: &str) -> (tempfile::TempDir, String, usize) {
    let text = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("config/scenarios/urc.yaml"),
    )
    .unwrap()
    .replace(from, to);
    let line = text.lines().position(|l| l.contains(to)).unwrap() + 1;
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("scenario.yaml");
    std::fs::write(&path, text).unwrap();
    (dir, path.display().to_string(), line)
}

#[test]
fn malformed_scenario_file_names_its_line() {
    let (_d, path, line) = bad_file("efficiency: 0.7", "efficiency: 0.7: 3");
    fails_with(
        &["optimize", "--scenario", &path],
        &[&format!("{path}:{line}")],
    );
    let (_d, path, line) = bad_file("max_length_m:", "max_lenght_m:");
    fails_with(
        &["optimize", "--scenario", &path, "--json"],
        &[&format!("{path}:{line}"), "max_lenght_m"],
    );
}

#[test]
fn nan_and_negative_fields_fail() {
    let (_d, path, _) = bad_file("speed_m_s: 1.0", "speed_m_s: .nan");
    fails_with(&["optimize", "--scenario", &path], &["speed_m_s", "NaN"]);
    let (_d, path, _) = bad_file("efficiency: 0.7", "efficiency: -0.7");
    fails_with(&["optimize", "--scenario", &path], &["efficiency"]);
    let (_d, path, _) = bad_file("step_height_m: 0.3", "step_height_m: -0.3");
    fails_with(
        &["optimize", "--scenario", &path],
        &["trafficability.step_height_m"],
    );
}
