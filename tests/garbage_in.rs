//! Garbage in is an error naming what is wrong, never a success with a wrong answer.

use std::path::Path;
use std::process::{Command, Output};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");
const BIN: &str = env!("CARGO_BIN_EXE_wheel-reconfig");

fn run(args: &[&str]) -> Output {
    Command::new(BIN)
        .args(args)
        .current_dir(ROOT)
        .output()
        .unwrap()
}

fn refused(args: &[&str], names: &[&str]) -> String {
    let o = run(args);
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    assert_eq!(o.status.code(), Some(1), "{args:?} must fail: {err}");
    for n in names {
        assert!(err.contains(n), "{args:?}: the error names {n}: {err}");
    }
    err
}

#[test]
fn rover_values_out_of_range_name_the_key() {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(Path::new(ROOT).join("config/rover.yaml")).unwrap();
    for (from, to, key) in [
        ("voltage_v: 24.0", "voltage_v: 1e308", "motor.voltage_v"),
        ("gravity_mps2: 3.711", "gravity_mps2: 1e300", "gravity_mps2"),
        ("chassis_kg: 30.0", "chassis_kg: 1e200", "masses.chassis_kg"),
    ] {
        let p = dir.path().join("rover.yaml");
        let edited = text.replacen(from, to, 1);
        assert_ne!(edited, text);
        std::fs::write(&p, edited).unwrap();
        let err = refused(
            &[
                "simulate",
                "--duration",
                "0.1",
                "--rover",
                p.to_str().unwrap(),
            ],
            &[key, "rover.yaml"],
        );
        assert!(!err.contains("inf"), "{err}");
    }
}

fn score(csv: &str, weights: &str) -> Output {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("m.csv");
    std::fs::write(&p, csv).unwrap();
    run(&[
        "table",
        "score",
        "--metrics",
        p.to_str().unwrap(),
        "--weights",
        weights,
        "--json",
    ])
}

const HEAD: &str = "scenario,radius_m,width_m,slip,egp_pa,power_w\n";

fn score_refused(rows: &str, weights: &str, names: &[&str]) {
    let o = score(&format!("{HEAD}{rows}"), weights);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "must fail: {err}");
    for n in names {
        assert!(err.contains(n), "names {n}: {err}");
    }
}

#[test]
fn table_score_refuses_duplicates_slips_above_one_empty_names_and_bad_weights() {
    let ok = "a,0.13,0.22,0.1,2000,20\na,0.17,0.18,0.2,1800,22\n";
    assert!(score(&format!("{HEAD}{ok}"), "slip=5").status.success());
    score_refused(
        "a,0.13,0.22,0.1,2000,20\na,0.13,0.22,0.1,2000,20\n",
        "slip=5",
        &["line 2", "already"],
    );
    score_refused(
        "a,0.13,0.22,1.5,2000,20\na,0.17,0.18,0.2,1800,22\n",
        "slip=5",
        &["slip"],
    );
    score_refused(
        ",0.13,0.22,0.1,2000,20\n",
        "slip=5",
        &["scenario name is empty"],
    );
    score_refused(ok, "slip=1e308", &["weights: slip", "1e308"]);
    score_refused(ok, "slip=5,slip=1", &["'slip' is given twice"]);
    // Metrics far apart overflow the weighted sum: an error, not a wrong winner.
    score_refused(
        "a,0.13,0.22,0.1,1e305,20\na,0.17,0.18,0.2,1,22\n",
        "slip=5,egp=1000000",
        &["overflow"],
    );
}

#[test]
fn a_file_listed_twice_in_metadata_yaml_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let src = Path::new(ROOT).join("bags/soil_and_slope");
    let bag = dir.path().join("twice");
    std::fs::create_dir(&bag).unwrap();
    std::fs::copy(
        src.join("soil_and_slope.mcap"),
        bag.join("soil_and_slope.mcap"),
    )
    .unwrap();
    let meta = std::fs::read_to_string(src.join("metadata.yaml")).unwrap();
    let edited = meta.replacen(
        "relative_file_paths:\n  - soil_and_slope.mcap",
        "relative_file_paths:\n  - soil_and_slope.mcap\n  - soil_and_slope.mcap",
        1,
    );
    assert_ne!(edited, meta, "{meta}");
    std::fs::write(bag.join("metadata.yaml"), edited).unwrap();
    refused(
        &["bag", "info", bag.to_str().unwrap()],
        &["twice", "metadata.yaml"],
    );
    refused(&["replay", bag.to_str().unwrap()], &["twice"]);
}

#[test]
fn a_symlink_to_the_folder_does_not_replay_a_bag_twice() {
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("bags");
    std::fs::create_dir(&f).unwrap();
    let sub = f.join("bump_and_flicker");
    std::fs::create_dir(&sub).unwrap();
    for n in ["bump_and_flicker.mcap", "metadata.yaml"] {
        std::fs::copy(
            Path::new(ROOT).join("bags/bump_and_flicker").join(n),
            sub.join(n),
        )
        .unwrap();
    }
    std::fs::copy(
        Path::new(ROOT).join("bags/sandy_loam_bump.mcap"),
        f.join("loose.mcap"),
    )
    .unwrap();
    std::os::unix::fs::symlink(".", f.join("self")).unwrap();
    std::os::unix::fs::symlink("loose.mcap", f.join("again.mcap")).unwrap();
    let o = run(&["replay", f.to_str().unwrap(), "--json"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["bags"], 2, "{}", v["reports"]);
}

#[test]
fn invalid_ros_names_are_refused() {
    let bag = "bags/sandy_loam_bump.mcap";
    refused(
        &["replay", bag, "--prefix", "/re play"],
        &["--prefix", "not a valid ROS 2 topic name"],
    );
    refused(
        &["replay", bag, "--prefix", "replay"],
        &["--prefix", "absolute"],
    );
    refused(&["replay", bag, "--prefix", "/9x"], &["--prefix"]);
    refused(
        &["replay", bag, "--remap", "terrain_class:=/a//b"],
        &["--remap", "not a valid ROS 2 topic name"],
    );
    refused(
        &["replay", bag, "--remap", "terrain_class:=/x-y"],
        &["--remap", "'-'"],
    );
}
