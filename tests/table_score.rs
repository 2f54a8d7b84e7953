//! `table score` and the goodness scoring against the thesis's own Tables 4.4 → 4.5 → 4.6.

mod cli_support;

use assert_cmd::Command;
use std::path::Path;
use wheel_reconfig::table::{metrics_csv, score, winner, Metrics, Weights};

const THESIS_CSV: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/data/thesis_table_4_4.csv"
);

/// Table 4.5 as printed: total goodness of wheel sets 1..3 in scenarios 1..6.
const TABLE_4_5: [[f64; 3]; 6] = [
    [499.0, 586.0, 664.0],
    [566.0, 543.0, 602.0],
    [635.0, 670.0, 640.0],
    [358.0, 450.0, 673.0],
    [601.0, 638.0, 587.0],
    [686.0, 640.0, 612.0],
];

/// Table 4.6: winning radius per scenario (slopes 1–3, bumps 4–6 on dry sand, sandy loam, clay).
const TABLE_4_6: [f64; 6] = [0.17, 0.17, 0.15, 0.17, 0.15, 0.13];

#[test]
fn thesis_table_4_4_gives_table_4_5_totals_and_table_4_6_choices() {
    let rows = metrics_csv::read_file(Path::new(THESIS_CSV)).unwrap();
    assert_eq!(rows.len(), 6);
    for (i, s) in rows.iter().enumerate() {
        assert_eq!(s.scenario, (i + 1).to_string());
        let m: Vec<Metrics> = s.candidates.iter().map(|c| c.metrics).collect();
        let g = score(&m, &Weights::default()).unwrap();
        for (j, gj) in g.iter().enumerate() {
            // Within one point: the thesis rounds; scenario 2 / set 2 computes to 542.3 where
            // 543 is printed (no rounding order of the three goodness values gives 543, so we
            // take it as a printing slip; every other total matches to the unit).
            let total = gj.total.unwrap();
            assert!(
                (total - TABLE_4_5[i][j]).abs() <= 1.0,
                "scenario {} set {}: {total} vs {}",
                i + 1,
                j + 1,
                TABLE_4_5[i][j]
            );
            if !(i == 1 && j == 1) {
                assert_eq!(
                    total.round(),
                    TABLE_4_5[i][j],
                    "scenario {} set {}",
                    i + 1,
                    j + 1
                );
            }
        }
        let w = winner(&g).unwrap();
        assert_eq!(s.candidates[w].radius_m, TABLE_4_6[i], "scenario {}", i + 1);
    }
}

#[test]
fn goodness_follows_its_definition() {
    // G = 100(1 − (m − m_min)/m_min): the minimum scores 100, twice the minimum scores 0.
    let m = |slip: f64, egp: f64, power: f64| Metrics {
        slip,
        egp_pa: egp,
        power_w: power,
        stuck: false,
    };
    let g = score(
        &[m(0.1, 1000.0, 10.0), m(0.2, 2000.0, 5.0)],
        &Weights::default(),
    )
    .unwrap();
    assert!((g[0].slip - 100.0).abs() < 1e-9 && (g[1].slip - 0.0).abs() < 1e-9);
    assert!((g[0].egp - 100.0).abs() < 1e-9 && (g[1].egp - 0.0).abs() < 1e-9);
    assert!((g[0].power - 0.0).abs() < 1e-9 && (g[1].power - 100.0).abs() < 1e-9);
    assert!((g[0].total.unwrap() - 600.0).abs() < 1e-9);
    assert!((g[1].total.unwrap() - 100.0).abs() < 1e-9);
}

#[test]
fn stuck_candidates_are_disqualified_and_do_not_set_the_minimum() {
    let stuck = Metrics {
        slip: 0.01,
        egp_pa: 500.0,
        power_w: 1.0,
        stuck: true,
    };
    let a = Metrics {
        slip: 0.3,
        egp_pa: 3000.0,
        power_w: 8.0,
        stuck: false,
    };
    let b = Metrics {
        slip: 0.2,
        egp_pa: 3100.0,
        power_w: 9.0,
        stuck: false,
    };
    let g = score(&[stuck, a, b], &Weights::default()).unwrap();
    assert_eq!(g[0].total, None);
    assert_eq!(winner(&g), Some(2));
    // b has the smallest slip among the live candidates, so it scores exactly 100 on slip.
    assert!((g[2].slip - 100.0).abs() < 1e-9);
    assert_eq!(winner(&score(&[stuck], &Weights::default()).unwrap()), None);
}

#[test]
fn near_zero_minimum_is_floored() {
    let m = |slip: f64| Metrics {
        slip,
        egp_pa: 1000.0,
        power_w: 1.0,
        stuck: false,
    };
    let g = score(&[m(0.0), m(0.02)], &Weights::default()).unwrap();
    // Floor 0.01: G = 100(1 − (0.02 − 0.01)/0.01) = 0 rather than −∞.
    assert!(g.iter().all(|x| x.slip.is_finite()));
    assert!((g[1].slip - 0.0).abs() < 1e-9);
}

#[test]
fn cli_score_json_matches_the_thesis_winners() {
    let v = cli_support::cli_json(["table", "score", "--metrics", THESIS_CSV, "--json"]);
    let winners: Vec<f64> = v["scenarios"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["winner_radius_m"].as_f64().unwrap())
        .collect();
    assert_eq!(winners, TABLE_4_6.to_vec());
    assert_eq!(v["weights"]["slip"], 5.0);
}

#[test]
fn cli_score_weights_change_the_winner() {
    // With power alone weighted, the smallest wheel (lowest power) wins scenario 1.
    let out = Command::cargo_bin("wheel-reconfig")
        .unwrap()
        .args([
            "table",
            "score",
            "--metrics",
            THESIS_CSV,
            "--weights",
            "slip=0,egp=0,power=1",
            "--json",
        ])
        .output()
        .unwrap();
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["scenarios"][0]["winner_radius_m"], 0.13);
}

fn score_file(text: &str) -> std::process::Output {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("m.csv");
    std::fs::write(&p, text).unwrap();
    Command::cargo_bin("wheel-reconfig")
        .unwrap()
        .args(["table", "score", "--metrics"])
        .arg(&p)
        .output()
        .unwrap()
}

#[test]
fn bad_csv_gives_a_clear_error_naming_the_line() {
    let header = "scenario,radius_m,width_m,slip,egp_pa,power_w\n";
    let cases: [(String, &str); 6] = [
        (String::new(), "no metric rows"),
        (header.to_string(), "no metric rows"),
        (
            format!("{header}1,0.13,0.22,0.2,3000,8\n1,0.15,0.20,abc,3000,8\n"),
            "m.csv:3",
        ),
        (format!("{header}1,0.13,0.22,NaN,3000,8\n"), "slip"),
        (format!("{header}1,0.13,0.22,0.2,-5,8\n"), "egp_pa"),
        (format!("{header}1,0.13,0.22,0.2\n"), "m.csv:2"),
    ];
    for (text, needle) in cases {
        let out = score_file(&text);
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "accepted: {text:?}");
        assert!(
            err.contains(needle),
            "error for {text:?} lacks '{needle}': {err}"
        );
        assert!(!err.contains("panicked"), "{err}");
    }
    let out = Command::cargo_bin("wheel-reconfig")
        .unwrap()
        .args(["table", "score", "--metrics", "/nonexistent/m.csv"])
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("/nonexistent/m.csv"));
    let out = Command::cargo_bin("wheel-reconfig")
        .unwrap()
        .args([
            "table",
            "score",
            "--metrics",
            THESIS_CSV,
            "--weights",
            "slip=5,grip=2",
        ])
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("grip"));
}
