//! The replay closes the loop on the simulated plant by default: a bag (written by the
//! Python `rosbags` writer) whose recorded wheel_state stays at r = 0.15 m while the terrain
//! asks for other radii is reconfigured once per change of the table's decision, and the
//! rover drives forward on flat ground; with `--recorded-wheel-state` the stale feedback is
//! fed and the report warns of its divergence, with times.

use assert_cmd::Command;
use serde_json::Value;
use std::path::{Path, PathBuf};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");
const SEG_S: f64 = 10.0;
const SOILS: [&str; 6] = [
    "dry_sand",
    "mars_simulant",
    "dry_sand",
    "mars_simulant",
    "dry_sand",
    "mars_simulant",
];

fn stale_bag(dir: &Path) -> PathBuf {
    let bag = dir.join("stale_ws");
    let segs: Vec<String> = SOILS
        .iter()
        .enumerate()
        .map(|(i, s)| format!(r#"{{"until_s":{},"soil":"{s}"}}"#, (i + 1) as f64 * SEG_S))
        .collect();
    let out = std::process::Command::new("python3")
        .arg(format!("{ROOT}/tests/py/make_stale_wheel_state_bag.py"))
        .arg(&bag)
        .arg(format!("[{}]", segs.join(",")))
        .output()
        .expect("python3 (tests/requirements.txt)");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    bag
}

fn replay(bag: &Path, extra: &[&str]) -> Value {
    let out = Command::cargo_bin("wheel-reconfig")
        .unwrap()
        .current_dir(ROOT)
        .args(["replay", bag.to_str().unwrap(), "--json"])
        .args(extra)
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    serde_json::from_slice(&out).unwrap()
}

/// The shipped table's flat-ground winner for a soil, read from the YAML file.
fn flat_winner(soil: &str) -> f64 {
    let t: serde_yaml::Value = serde_yaml::from_str(
        &std::fs::read_to_string(format!("{ROOT}/config/lookup_table.yaml")).unwrap(),
    )
    .unwrap();
    t["cells"]
        .as_sequence()
        .unwrap()
        .iter()
        .find(|c| c["soil"].as_str() == Some(soil) && c["terrain"]["kind"] == "flat")
        .and_then(|c| c["winner_radius_m"].as_f64())
        .unwrap()
}

#[test]
fn stale_recorded_wheel_state_does_not_close_the_loop_by_default() {
    let dir = tempfile::tempdir().unwrap();
    let bag = stale_bag(dir.path());
    // Decisions the table asks for: a reconfiguration whenever the winner changes (from
    // the recorded start radius 0.15 m).
    let mut expected = Vec::new();
    let mut r = 0.15;
    for (i, s) in SOILS.iter().enumerate() {
        let w = flat_winner(s);
        if (w - r).abs() > 1e-9 {
            expected.push((i as f64 * SEG_S, w));
            r = w;
        }
    }
    assert!(
        expected.len() >= 2,
        "the table must ask for different radii"
    );

    let r = replay(&bag, &[]);
    assert_eq!(r["wheel_state_source"], "simulated");
    let got: Vec<(f64, f64)> = r["reconfigurations"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| {
            (
                c["time_s"].as_f64().unwrap(),
                c["to_radius_m"].as_f64().unwrap(),
            )
        })
        .collect();
    assert_eq!(
        got.len(),
        expected.len(),
        "once per change, no re-sends: {got:?}"
    );
    for ((t, w), (te, we)) in got.iter().zip(&expected) {
        assert!((w - we).abs() < 1e-9, "{got:?} vs {expected:?}");
        // within the dwell (1 s) and a terrain period of the change
        assert!(
            *t >= *te - 1e-9 && *t <= te + 1.5,
            "{got:?} vs {expected:?}"
        );
    }
    assert!(
        r["distance_m"].as_f64().unwrap() > 0.5,
        "the rover drives forward on flat ground: {}",
        r["distance_m"]
    );
    // The recorded state is compared, with times: it stays 0.15 m while the plant moves.
    let ws = &r["recorded"]["wheel_state"];
    assert_eq!(ws["recorded_messages"].as_u64(), Some(3001));
    let dr = (0.15 - expected[0].1).abs();
    assert!((ws["max_abs_radius_difference_m"].as_f64().unwrap() - dr).abs() < 1e-6);
    let apart = ws["radius_apart"].as_array().unwrap();
    assert!(!apart.is_empty());
    assert!(apart[0]["start_s"].as_f64().unwrap() < 1.0);
    assert!(ws["divergences"].as_array().unwrap().is_empty());
    let warned = r["warnings"].as_array().unwrap();
    assert!(!warned
        .iter()
        .any(|w| w.as_str().unwrap().contains("diverges")));

    // Fed the stale state, the controller re-sends and the report warns, with times.
    let f = replay(&bag, &["--recorded-wheel-state"]);
    assert_eq!(f["wheel_state_source"], "recorded");
    assert!(f["reconfiguration_count"].as_u64().unwrap() > expected.len() as u64);
    let div = f["recorded"]["wheel_state"]["divergences"]
        .as_array()
        .unwrap();
    let radius: Vec<&Value> = div
        .iter()
        .filter(|d| d["kind"] == "radius_not_following")
        .collect();
    assert!(!radius.is_empty(), "{div:?}");
    // The second command (at a terrain change) leaves 0.15 m by |Δr|; the actuator needs
    // |Δr| / rate (rover config: 0.01 m/s) + 0.5 s margin before it is a divergence.
    let (t2, w2) = expected[1];
    let d = radius
        .iter()
        .find(|d| d["start_s"].as_f64().unwrap() > t2)
        .unwrap();
    let cmd_t = got[1].0;
    let need = (w2 - 0.15).abs() / 0.01 + 0.5;
    assert!(
        (d["start_s"].as_f64().unwrap() - (cmd_t + need)).abs() < 1e-6,
        "{d:?}"
    );
    assert!(d["end_s"].as_f64().unwrap() > d["start_s"].as_f64().unwrap());
    let warned = f["warnings"].as_array().unwrap();
    assert!(warned.iter().any(|w| {
        let w = w.as_str().unwrap();
        w.contains("radius_not_following") && w.contains(&format!("from {:.3} s", cmd_t + need))
    }));
}
