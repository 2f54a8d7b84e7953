//! End-to-end replay: a bag written by the Python `rosbags` writer from our `.msg` files
//! (terrain changing soil and slope) is replayed; the output bag is decoded with two
//! independent Python readers; two runs give byte-identical outputs.

use assert_cmd::Command;
use serde_json::Value;
use std::path::{Path, PathBuf};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");
const CHANGE_S: f64 = 6.0;
const END_S: f64 = 30.0;

fn py(script: &str, args: &[&str]) -> Vec<u8> {
    let out = std::process::Command::new("python3")
        .arg(format!("{ROOT}/tests/py/{script}"))
        .args(args)
        .output()
        .expect("python3 (tests/requirements.txt)");
    assert!(
        out.status.success(),
        "{script}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out.stdout
}

fn make_bag(dir: &Path) -> PathBuf {
    let bag = dir.join("terrain_bag");
    let segs = format!(
        r#"[{{"until_s":{CHANGE_S},"soil":"dry_sand"}},{{"until_s":{END_S},"soil":"mars_simulant","slope_deg":10}}]"#
    );
    py("make_terrain_bag.py", &[bag.to_str().unwrap(), &segs]);
    bag
}

fn replay(bag: &Path, out: &Path, report: &Path, plots: &Path) -> Value {
    Command::cargo_bin("wheel-reconfig")
        .unwrap()
        .current_dir(ROOT)
        .args([
            "replay",
            bag.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ])
        .args([
            "--report",
            report.to_str().unwrap(),
            "--plot",
            plots.to_str().unwrap(),
        ])
        .assert()
        .success();
    serde_json::from_slice(&std::fs::read(report).unwrap()).unwrap()
}

/// The shipped table's winner radius for a soil and terrain, read from the YAML file.
fn table_winner(soil: &str, kind: &str, slope: Option<f64>) -> f64 {
    let t: serde_yaml::Value = serde_yaml::from_str(
        &std::fs::read_to_string(format!("{ROOT}/config/lookup_table.yaml")).unwrap(),
    )
    .unwrap();
    for c in t["cells"].as_sequence().unwrap() {
        let tk = &c["terrain"];
        if c["soil"].as_str() == Some(soil)
            && tk["kind"].as_str() == Some(kind)
            && slope.is_none_or(|s| tk["slope_deg"].as_f64() == Some(s))
        {
            return c["winner_radius_m"].as_f64().unwrap();
        }
    }
    panic!("no cell {soil}/{kind}");
}

fn mean(v: &[f64]) -> f64 {
    v.iter().sum::<f64>() / v.len() as f64
}

#[test]
fn rosbags_written_terrain_bag_replays_and_decodes_with_independent_readers() {
    let dir = tempfile::tempdir().unwrap();
    let bag = make_bag(dir.path());
    let out = dir.path().join("out.mcap");
    let r = replay(
        &bag,
        &out,
        &dir.path().join("r.json"),
        &dir.path().join("plots"),
    );
    assert_eq!(r["terrain_topic_found"], true);
    assert_eq!(
        r["terrain_messages"].as_u64(),
        Some((END_S * 10.0) as u64 + 1)
    );

    // Reconfigurations: the flat dry-sand winner at the start, then the mars_simulant
    // 10° winner once the dwell time (1 s default) after the change has passed.
    let rc = r["reconfigurations"].as_array().unwrap();
    assert_eq!(rc.len(), 2, "{rc:?}");
    assert_eq!(
        rc[0]["to_radius_m"].as_f64(),
        Some(table_winner("dry_sand", "flat", None))
    );
    let second = &rc[1];
    let t = second["time_s"].as_f64().unwrap();
    assert!(
        (CHANGE_S + 1.0 - 1e-9..=CHANGE_S + 1.0 + 0.15).contains(&t),
        "reconfig at {t}"
    );
    let winner = table_winner("mars_simulant", "slope", Some(10.0));
    assert!((second["to_radius_m"].as_f64().unwrap() - winner).abs() < 1e-9);
    assert_eq!(second["source"], "table");

    // Time accounting: idle time per size plus actuator motion is the simulated time, and
    // the motion takes Σ|Δr| / rate with the rate of config/rover.yaml (±1 step per move).
    let rover: serde_yaml::Value = serde_yaml::from_str(
        &std::fs::read_to_string(format!("{ROOT}/config/rover.yaml")).unwrap(),
    )
    .unwrap();
    let rate = rover["actuator"]["rate_mps"].as_f64().unwrap();
    let moved = (0.15 - rc[0]["to_radius_m"].as_f64().unwrap()).abs()
        + (rc[0]["to_radius_m"].as_f64().unwrap() - winner).abs();
    let moving = r["actuator_moving_s"].as_f64().unwrap();
    assert!(
        (moving - moved / rate).abs() <= 2.0 * 0.005 + 1e-9,
        "moving {moving} s vs {}",
        moved / rate
    );
    let idle: f64 = r["time_per_configuration"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["time_s"].as_f64().unwrap())
        .sum();
    assert!((idle + moving - r["simulated_s"].as_f64().unwrap()).abs() < 1e-6);

    // Independent readers agree on topics and counts; closed-form counts of the simulated
    // topics (10 Hz plant state, 50 Hz wheel state, 20 Hz PWM over the 30 s window).
    let d: Value =
        serde_json::from_slice(&py("replay_check.py", &[out.to_str().unwrap()])).unwrap();
    assert_eq!(d["rosbags"], d["mcap"]);
    let n = |t: &str| d["rosbags"][t].as_u64().unwrap();
    assert_eq!(n("/terrain_class"), 301);
    assert_eq!(n("/note"), 31);
    assert_eq!(n("/replay/plant_state"), 301);
    assert_eq!(n("/replay/wheel_state"), 1501);
    assert_eq!(n("/replay/pwm_setpoint"), 601);
    assert_eq!(n("/replay/wheel_reconfig"), 2);
    assert_eq!(
        d["plant_state"], d["plant_state_mcap"],
        "rosbags and mcap_ros2 decode alike"
    );
    let rec = d["reconfig"].as_array().unwrap();
    assert!((rec[1]["radius_m"][0].as_f64().unwrap() - winner).abs() < 1e-9);

    // Physics on the decoded plant state: energy ≥ m·g·Δh (electrical energy covers at
    // least the potential energy gained); slip rises on the slope.
    let ps = d["plant_state"].as_array().unwrap();
    let t0 = d["t0"].as_u64().unwrap();
    let at = |p: &Value| (p["t"].as_u64().unwrap() - t0) as f64 * 1e-9;
    let dh = ps.last().unwrap()["cg_y_m"].as_f64().unwrap() - ps[0]["cg_y_m"].as_f64().unwrap();
    assert!(dh > 0.1, "the rover climbed ({dh} m)");
    let energy = r["energy_j"].as_f64().unwrap();
    let m = r["rover_mass_kg"].as_f64().unwrap();
    let rover: serde_yaml::Value = serde_yaml::from_str(
        &std::fs::read_to_string(format!("{ROOT}/config/rover.yaml")).unwrap(),
    )
    .unwrap();
    let g = rover["gravity_mps2"].as_f64().unwrap();
    assert!(
        energy >= m * g * dh,
        "energy {energy} J < m g dh {}",
        m * g * dh
    );
    assert!((ps.last().unwrap()["energy_j"].as_f64().unwrap() - energy).abs() < 1e-6 * energy);
    let slip_in = |a: f64, b: f64| {
        let v: Vec<f64> = ps
            .iter()
            .filter(|p| (a..b).contains(&at(p)))
            .map(|p| mean(&serde_json::from_value::<Vec<f64>>(p["slip"].clone()).unwrap()))
            .collect();
        mean(&v)
    };
    let (flat, slope) = (slip_in(3.0, CHANGE_S), slip_in(15.0, END_S));
    assert!(slope > flat + 0.02, "slip flat {flat} vs slope {slope}");
    assert!(r["mean_slip"].as_f64().unwrap() > 0.0);
    for f in ["terrain.svg", "slip.svg", "wheel_size.svg", "power.svg"] {
        let svg = std::fs::read_to_string(dir.path().join("plots").join(f)).unwrap();
        assert!(svg.contains("<svg") && svg.contains("polyline"), "{f}");
    }
}

#[test]
fn two_runs_give_byte_identical_outputs() {
    let dir = tempfile::tempdir().unwrap();
    let bag = make_bag(dir.path());
    let (out, rep, plots) = (
        dir.path().join("o.mcap"),
        dir.path().join("r.json"),
        dir.path().join("p"),
    );
    replay(&bag, &out, &rep, &plots);
    let first: Vec<Vec<u8>> = [
        out.clone(),
        rep.clone(),
        plots.join("terrain.svg"),
        plots.join("power.svg"),
    ]
    .iter()
    .map(|p| std::fs::read(p).unwrap())
    .collect();
    replay(&bag, &out, &rep, &plots);
    let second: Vec<Vec<u8>> = [out, rep, plots.join("terrain.svg"), plots.join("power.svg")]
        .iter()
        .map(|p| std::fs::read(p).unwrap())
        .collect();
    for (i, (a, b)) in first.iter().zip(&second).enumerate() {
        assert!(a == b, "output {i} differs between runs");
    }
}

#[test]
fn remap_and_window() {
    let dir = tempfile::tempdir().unwrap();
    let bag = dir.path().join("remapped");
    let segs = r#"[{"until_s":10,"soil":"dry_sand"}]"#;
    py(
        "make_terrain_bag.py",
        &[
            bag.to_str().unwrap(),
            segs,
            "--topic",
            "/rover/terrain_class",
        ],
    );
    let out = Command::cargo_bin("wheel-reconfig")
        .unwrap()
        .current_dir(ROOT)
        .args([
            "replay",
            bag.to_str().unwrap(),
            "--json",
            "--start",
            "2",
            "--end",
            "5",
        ])
        .args(["--remap", "/terrain_class:=/rover/terrain_class"])
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let r: Value = serde_json::from_slice(&out).unwrap();
    assert_eq!(r["terrain_topic"], "/rover/terrain_class");
    // Messages at 2.0, 2.1, …, 5.0 s.
    assert_eq!(r["terrain_messages"].as_u64(), Some(31));
    assert!((r["simulated_s"].as_f64().unwrap() - 3.0).abs() < 1e-9);
}

/// Replaying our own output with the simulated topics remapped as the recorded ones
/// reproduces it exactly: same decisions, same duties, same wheel speeds (an end-to-end
/// check of the comparison and of determinism across bags).
#[test]
fn replaying_the_replay_reproduces_it() {
    let dir = tempfile::tempdir().unwrap();
    let bag = make_bag(dir.path());
    let first = dir.path().join("first.mcap");
    replay(
        &bag,
        &first,
        &dir.path().join("r1.json"),
        &dir.path().join("p1"),
    );
    let out = Command::cargo_bin("wheel-reconfig")
        .unwrap()
        .current_dir(ROOT)
        .args([
            "replay",
            first.to_str().unwrap(),
            "--json",
            "--prefix",
            "/again",
        ])
        .args(["--remap", "wheel_state:=/replay/wheel_state"])
        .args(["--remap", "wheel_reconfig:=/replay/wheel_reconfig"])
        .args(["--remap", "pwm_setpoint:=/replay/pwm_setpoint"])
        .args(["--out", dir.path().join("second.mcap").to_str().unwrap()])
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let r: Value = serde_json::from_slice(&out).unwrap();
    // The loop closes on the plant by default; the recorded state is compared only.
    assert_eq!(r["wheel_state_source"], "simulated");
    let rec = &r["recorded"];
    assert_eq!(rec["wheel_reconfig"]["recorded_messages"].as_u64(), Some(2));
    assert_eq!(
        rec["wheel_reconfig"]["decisions_differing"].as_u64(),
        Some(0)
    );
    assert_eq!(rec["pwm_setpoint"]["recorded_messages"].as_u64(), Some(601));
    assert_eq!(
        rec["pwm_setpoint"]["max_abs_duty_difference_pct"].as_f64(),
        Some(0.0)
    );
    let ws = &rec["wheel_state"];
    assert_eq!(ws["recorded_messages"].as_u64(), Some(1501));
    assert!(ws["compared_values"].as_u64().unwrap() >= 1500 * 6);
    assert_eq!(
        ws["max_abs_angular_velocity_difference_rad_s"].as_f64(),
        Some(0.0)
    );
    assert_eq!(ws["max_abs_radius_difference_m"].as_f64(), Some(0.0));
    let r1: Value =
        serde_json::from_slice(&std::fs::read(dir.path().join("r1.json")).unwrap()).unwrap();
    assert_eq!(r["energy_j"], r1["energy_j"]);
}

/// The README's main-job command on the shipped sample bags with the shipped table.
#[test]
fn shipped_sample_folder_replays() {
    let out = Command::cargo_bin("wheel-reconfig")
        .unwrap()
        .current_dir(ROOT)
        .args(["replay", "bags/", "--json"])
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let s: Value = serde_json::from_slice(&out).unwrap();
    let dirs = std::fs::read_dir(format!("{ROOT}/bags"))
        .unwrap()
        .flatten()
        .filter(|e| {
            let p = e.path();
            p.join("metadata.yaml").exists() || p.extension().is_some_and(|x| x == "mcap")
        })
        .count();
    assert_eq!(s["bags"].as_u64(), Some(dirs as u64));
    assert_eq!(s["failed"].as_u64(), Some(0));
    let reports = s["reports"].as_array().unwrap();
    let slope = reports
        .iter()
        .find(|r| r["bag"].as_str().unwrap().ends_with("soil_and_slope"))
        .unwrap();
    let last = slope["reconfigurations"]
        .as_array()
        .unwrap()
        .last()
        .unwrap()
        .clone();
    assert!(
        (last["to_radius_m"].as_f64().unwrap()
            - table_winner("mars_simulant", "slope", Some(10.0)))
        .abs()
            < 1e-9
    );
    // The low-confidence label in bump_and_flicker causes no reconfiguration.
    let flicker = reports
        .iter()
        .find(|r| r["bag"].as_str().unwrap().ends_with("bump_and_flicker"))
        .unwrap();
    assert!(
        flicker["controller"]["terrain_low_confidence"]
            .as_u64()
            .unwrap()
            >= 10
    );
    assert!(flicker["reconfigurations"]
        .as_array()
        .unwrap()
        .iter()
        .all(|r| !r["terrain_key"]
            .as_str()
            .unwrap()
            .starts_with("mars_simulant")));
}

/// `--params-file` (ROS 2 parameter YAML) reaches the controller: a 3 s dwell moves the
/// second reconfiguration to the change + 3 s; a bad value names the key and its line.
#[test]
fn params_file_sets_the_dwell_and_bad_values_name_the_key() {
    let dir = tempfile::tempdir().unwrap();
    let bag = make_bag(dir.path());
    let params = dir.path().join("node.yaml");
    std::fs::write(
        &params,
        "wheel_reconfig:\n  ros__parameters:\n    dwell_time_s: 3.0\n    pwm_rate_hz: 20.0\n    pi:\n      kp: 4.0\n",
    )
    .unwrap();
    let out = Command::cargo_bin("wheel-reconfig")
        .unwrap()
        .current_dir(ROOT)
        .args([
            "replay",
            bag.to_str().unwrap(),
            "--json",
            "--params-file",
            params.to_str().unwrap(),
        ])
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let r: Value = serde_json::from_slice(&out).unwrap();
    let t = r["reconfigurations"][1]["time_s"].as_f64().unwrap();
    assert!(
        (CHANGE_S + 3.0 - 1e-9..=CHANGE_S + 3.15).contains(&t),
        "second reconfiguration at {t}"
    );

    std::fs::write(
        &params,
        "wheel_reconfig:\n  ros__parameters:\n    hysteresis: 0.1\n    dwell_time_s: -2.0\n",
    )
    .unwrap();
    let o = Command::cargo_bin("wheel-reconfig")
        .unwrap()
        .current_dir(ROOT)
        .args([
            "replay",
            bag.to_str().unwrap(),
            "--params-file",
            params.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("dwell_time_s") && err.contains("node.yaml"),
        "{err}"
    );
}

/// A 40° dry-sand slope (outside the table; every on-demand candidate gets stuck): the
/// replay says so (stuck events / plant stopped; the controller holds), exits 0 and still writes a
/// complete bag with every recorded message passed through.
#[test]
fn impossible_slope_is_reported_not_fatal() {
    let dir = tempfile::tempdir().unwrap();
    let bag = dir.path().join("steep");
    py(
        "make_terrain_bag.py",
        &[
            bag.to_str().unwrap(),
            r#"[{"until_s":3,"soil":"dry_sand"},{"until_s":30,"soil":"dry_sand","slope_deg":40}]"#,
        ],
    );
    let out = dir.path().join("o.mcap");
    let r = replay(
        &bag,
        &out,
        &dir.path().join("r.json"),
        &dir.path().join("p"),
    );
    assert!(
        !r["stuck_events"].as_array().unwrap().is_empty(),
        "{}",
        r["stuck_events"]
    );
    assert_eq!(
        r["controller"]["simulations_requested"].as_u64(),
        Some(1),
        "asked once, not in a loop"
    );
    assert_eq!(r["controller"]["simulations_done"].as_u64(), Some(1));
    assert_eq!(r["controller"]["simulations_failed"].as_u64(), Some(0));
    let d: Value =
        serde_json::from_slice(&py("replay_check.py", &[out.to_str().unwrap()])).unwrap();
    assert_eq!(d["rosbags"]["/terrain_class"].as_u64(), Some(301));
    assert_eq!(d["rosbags"]["/replay/pwm_setpoint"].as_u64(), Some(601));
    if let Some(t) = r["plant_stopped_at_s"].as_f64() {
        // No plant output after the plant stopped.
        let t0 = d["t0"].as_u64().unwrap();
        let last = d["plant_state"].as_array().unwrap().last().unwrap()["t"]
            .as_u64()
            .unwrap();
        assert!((last - t0) as f64 * 1e-9 <= t + 1e-9);
    }
}

/// A label the table does not know, with estimated soil parameters 2 % off the built-in
/// mars_simulant: the controller takes the nearest table soil, so the decision is that
/// soil's flat-ground winner from the shipped table; the ground uses the estimate.
#[test]
fn estimated_soil_parameters_drive_the_decision() {
    let soil: serde_yaml::Value = serde_yaml::from_str(
        &std::fs::read_to_string(format!("{ROOT}/config/soils/mars_simulant.yaml")).unwrap(),
    )
    .unwrap();
    let f = |k: &str| soil[k].as_f64().unwrap() * 1.02;
    let params = serde_json::json!({
        "n": f("n"), "kc": f("kc"), "kphi": f("kphi"), "cohesion_pa": f("cohesion_pa"),
        "friction_angle_deg": f("friction_angle_deg"), "shear_modulus_m": f("shear_modulus_m"),
        "unit_weight_n_m3": f("unit_weight_n_m3"),
    });
    let segs =
        serde_json::json!([{"until_s": 10, "soil": "unknown", "params": params}]).to_string();
    let dir = tempfile::tempdir().unwrap();
    let bag = dir.path().join("estimated");
    py("make_terrain_bag.py", &[bag.to_str().unwrap(), &segs]);
    let out = Command::cargo_bin("wheel-reconfig")
        .unwrap()
        .current_dir(ROOT)
        .args(["replay", bag.to_str().unwrap(), "--json"])
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let r: Value = serde_json::from_slice(&out).unwrap();
    let rc = r["reconfigurations"].as_array().unwrap();
    assert_eq!(rc.len(), 1, "{rc:?}");
    assert!(
        rc[0]["terrain_key"]
            .as_str()
            .unwrap()
            .starts_with("mars_simulant"),
        "{}",
        rc[0]
    );
    assert!(
        (rc[0]["to_radius_m"].as_f64().unwrap() - table_winner("mars_simulant", "flat", None))
            .abs()
            < 1e-9
    );
    assert!(
        r["simulated_s"].as_f64().unwrap() > 9.9,
        "the plant ran on the estimated soil"
    );
}
