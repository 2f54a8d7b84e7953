//! `wheel-reconfig soils` and `wheel-reconfig wheel` end to end (assert_cmd), plus a property
//! test of the rig over random in-range parameters.

mod cli_support;

use assert_cmd::Command;
use proptest::prelude::*;
use serde_json::Value;
use wheel_reconfig::cli::wheel::{report, Args, ModelArg};
use wheel_reconfig::physics::contact::{rigid_equilibrium, static_contact_angle, Wheel};
use wheel_reconfig::physics::Soil;

fn bin() -> Command {
    Command::cargo_bin("wheel-reconfig").unwrap()
}

fn json(args: &[&str]) -> Value {
    cli_support::cli_json(args)
}

/// Runs a command that must fail; returns its stderr.
fn fails(args: &[&str]) -> String {
    let out = bin().args(args).output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr).to_string();
    assert!(!out.status.success(), "{args:?} succeeded");
    assert_ne!(out.status.code(), Some(0));
    assert!(!err.contains("panicked"), "{args:?} panicked: {err}");
    err
}

#[test]
fn soils_json_lists_the_thesis_tables_in_si() {
    let v = json(&["soils", "--json"]);
    let soils = v["soils"].as_array().unwrap();
    let names: Vec<&str> = soils.iter().map(|s| s["name"].as_str().unwrap()).collect();
    assert_eq!(
        names,
        ["dry_sand", "sandy_loam", "clayey_soil", "mars_simulant"]
    );
    // Table 4.3 (dry sand) and Table 3.2 (kPa in print, Pa here).
    assert_eq!(soils[0]["kphi_n_per_m_pow_n_plus_2"], 1523400.0);
    assert_eq!(soils[0]["n"], 1.1);
    assert_eq!(soils[3]["kc_n_per_m_pow_n_plus_1"], 67280.0);
    assert_eq!(soils[3]["cohesion_pa"], 1330.0);
    assert_eq!(soils[3]["friction_angle_deg"], 29.48);
    assert_eq!(soils[3]["terzaghi_kc"], 20.68);
}

#[test]
fn soils_table_names_units() {
    let out = bin().arg("soils").output().unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success());
    for word in [
        "clayey_soil",
        "c [Pa]",
        "phi [deg]",
        "K [m]",
        "gamma [N/m^3]",
    ] {
        assert!(text.contains(word), "missing {word}");
    }
}

#[test]
fn wheel_json_carries_the_load_and_reports_static_contact() {
    let v = json(&[
        "wheel",
        "--soil",
        "sandy_loam",
        "--load",
        "120",
        "--slip",
        "0.3",
        "--json",
    ]);
    let p = &v["points"][0];
    assert!((p["vertical_n"].as_f64().unwrap() - 120.0).abs() < 1e-4);
    // Static contact angle (4.5) closed form is unavailable for n = 0.7; compare with the
    // library's solve and the geometric sinkage (4.6).
    let soil = Soil::builtin("sandy_loam").unwrap();
    let w = Wheel::new(0.15, 0.2).unwrap();
    let ts = static_contact_angle(&soil, &w, 120.0).unwrap();
    assert!((v["static_contact_angle_deg"].as_f64().unwrap() - ts.to_degrees()).abs() < 1e-9);
    let hs = v["static_sinkage_m"].as_f64().unwrap();
    assert!((hs - 0.15 * (1.0 - ts.cos())).abs() < 1e-12);
    let eq = rigid_equilibrium(&soil, &w, 120.0, 0.3).unwrap();
    assert!((p["drawbar_pull_n"].as_f64().unwrap() - eq.forces.drawbar_pull_n).abs() < 1e-9);
    // entry/exit in degrees, exit = −entry for λ = 1 (4.8)
    let entry = p["entry_angle_deg"].as_f64().unwrap();
    assert!((p["exit_angle_deg"].as_f64().unwrap() + entry).abs() < 1e-9);
    assert!(
        (p["sinkage_m"].as_f64().unwrap() - 0.15 * (1.0 - entry.to_radians().cos())).abs() < 1e-12
    );
}

#[test]
fn wheel_overrides_apply_and_lambda_zero_puts_exit_at_zero() {
    let v = json(&[
        "wheel", "--lambda", "0", "--n", "1", "--kc", "0", "--kphi", "2e6", "--json",
    ]);
    assert_eq!(v["soil"]["lambda"], 0.0);
    assert_eq!(v["soil"]["kc_n_per_m_pow_n_plus_1"], 0.0);
    assert_eq!(v["points"][0]["exit_angle_deg"], 0.0);
    // n = 1, kc = 0: static load r²·kφ·b·(θs − sinθs cosθs) = 100 N.
    let ts = v["static_contact_angle_deg"].as_f64().unwrap().to_radians();
    let w = 0.15f64.powi(2) * 2e6 * 0.2 * (ts - ts.sin() * ts.cos());
    assert!((w - 100.0).abs() < 1e-6, "{w}");
}

#[test]
fn frictionless_override_gives_zero_torque() {
    let v = json(&[
        "wheel",
        "--cohesion",
        "0",
        "--friction-angle",
        "0",
        "--slip",
        "0.5",
        "--json",
    ]);
    assert_eq!(v["points"][0]["torque_nm"], 0.0);
    assert!(v["points"][0]["drawbar_pull_n"].as_f64().unwrap() < 0.0);
}

#[test]
fn wheel_sweep_is_ordered_and_plot_has_two_panels() {
    let dir = tempfile::tempdir().unwrap();
    let svg = dir.path().join("rig.svg");
    let v = json(&[
        "wheel",
        "--sweep",
        "-0.5:0.9:0.1",
        "--plot",
        svg.to_str().unwrap(),
        "--json",
    ]);
    let pts = v["points"].as_array().unwrap();
    assert_eq!(pts.len(), 15);
    assert!((pts[0]["slip"].as_f64().unwrap() + 0.5).abs() < 1e-12);
    let fx: Vec<f64> = pts
        .iter()
        .map(|p| p["drawbar_pull_n"].as_f64().unwrap())
        .collect();
    assert!(fx.windows(2).all(|w| w[1] > w[0]), "{fx:?}");
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.contains("Drawbar pull") && text.contains("Resistive torque"));
    // default sweep: keyword, or no value when --sweep comes last
    let v = json(&["wheel", "--sweep", "default", "--json"]);
    assert_eq!(v["points"].as_array().unwrap().len(), 29);
    let v = json(&["wheel", "--json", "--sweep"]);
    assert_eq!(v["points"].as_array().unwrap().len(), 29);
    let err = fails(&["wheel", "--sweep", "--json"]);
    assert!(err.contains("--sweep default"), "{err}");
}

#[test]
fn elastic_model_reports_its_stiffness_and_sinks_less() {
    let rigid = json(&["wheel", "--json"]);
    let v = json(&[
        "wheel",
        "--model",
        "elastic",
        "--stiffness",
        "1e8",
        "--json",
    ]);
    assert_eq!(v["model"]["model"], "elastic");
    assert_eq!(v["model"]["stiffness_pa_per_m"], 1e8);
    let s = |v: &Value| v["points"][0]["sinkage_m"].as_f64().unwrap();
    assert!(s(&v) < s(&rigid));
    assert!(rigid["points"][0]["max_rim_deflection_m"].is_null());
    // (4.18): h = r(0) − r0 cos θf, and r(0) ≥ r0 − δmax.
    let p = &v["points"][0];
    let defl = p["max_rim_deflection_m"].as_f64().unwrap();
    let entry = p["entry_angle_deg"].as_f64().unwrap().to_radians();
    assert!(defl > 0.0 && s(&v) >= 0.15 * (1.0 - entry.cos()) - defl - 1e-12);
    assert_eq!(v["warnings"].as_array().unwrap().len(), 0);
    // A soft rim on firm loam: the deflection exceeds the sinkage, which is flagged.
    let soft = json(&[
        "wheel",
        "--soil",
        "sandy_loam",
        "--model",
        "elastic",
        "--stiffness",
        "3e6",
        "--json",
    ]);
    assert!(s(&soft) < 0.0);
    assert_eq!(soft["warnings"].as_array().unwrap().len(), 1);
}

#[test]
fn bad_numbers_name_their_option() {
    for (args, option) in [
        (vec!["--n", "nan"], "--n"),
        (vec!["--n", "3"], "--n"),
        (vec!["--kc", "-1"], "--kc"),
        (vec!["--kphi", "inf"], "--kphi"),
        (vec!["--cohesion", "-5"], "--cohesion"),
        (vec!["--friction-angle", "75"], "--friction-angle"),
        (vec!["--shear-modulus", "0"], "--shear-modulus"),
        (vec!["--unit-weight", "-1"], "--unit-weight"),
        (vec!["--a0", "1.5"], "--a0"),
        (vec!["--a1", "NaN"], "--a1"),
        (vec!["--lambda", "-0.1"], "--lambda"),
        (vec!["--radius", "0"], "--radius"),
        (vec!["--width", "-0.2"], "--width"),
        (vec!["--load", "nan"], "--load"),
        (vec!["--slip", "1.5"], "--slip"),
        (
            vec!["--model", "elastic", "--stiffness", "-1"],
            "--stiffness",
        ),
        (vec!["--sweep", "0:2:0.1"], "--sweep"),
        (vec!["--sweep", "0:0.5:0"], "--sweep"),
        (vec!["--sweep", "0:0.5"], "--sweep"),
        (vec!["--sweep", "a:0.5:0.1"], "--sweep"),
    ] {
        let mut full = vec!["wheel"];
        full.extend(args.iter());
        let err = fails(&full);
        assert!(err.contains(option), "{full:?}: {err}");
    }
    let err = fails(&["wheel", "--kc", "0", "--kphi", "0"]);
    assert!(err.contains("kc + kphi"), "{err}");
    let err = fails(&["wheel", "--load", "1e9"]);
    assert!(err.contains("cannot carry"), "{err}");
}

#[test]
fn unknown_soil_lists_the_known_names() {
    let err = fails(&["wheel", "--soil", "regolith"]);
    for name in Soil::builtin_names() {
        assert!(err.contains(name), "{err}");
    }
    assert!(err.contains("regolith"));
}

#[test]
fn malformed_soil_file_names_file_and_line() {
    let dir = tempfile::tempdir().unwrap();
    let typo = dir.path().join("typo.yaml");
    std::fs::write(
        &typo,
        "name: mud\nn: 0.8\nkc: 1000\nkphi: 100000\ncohesion_pa: 100\n\
         friction_angel_deg: 20\nshear_modulus_m: 0.02\nunit_weight_n_m3: 15000\n",
    )
    .unwrap();
    let err = fails(&["wheel", "--soil", typo.to_str().unwrap()]);
    assert!(err.contains("typo.yaml:6"), "{err}");
    assert!(err.contains("friction_angel_deg"), "{err}");
    let broken = dir.path().join("broken.yaml");
    std::fs::write(&broken, "name: mud\nn: [0.8\nkc: 1\n").unwrap();
    let err = fails(&["wheel", "--soil", broken.to_str().unwrap()]);
    assert!(err.contains("broken.yaml:"), "{err}");
    let negative = dir.path().join("neg.yaml");
    std::fs::write(
        &negative,
        "name: mud\nn: 0.8\nkc: 1000\nkphi: 100000\ncohesion_pa: -100\n\
         friction_angle_deg: 20\nshear_modulus_m: 0.02\nunit_weight_n_m3: 15000\n",
    )
    .unwrap();
    let err = fails(&["wheel", "--soil", negative.to_str().unwrap()]);
    assert!(
        err.contains("neg.yaml") && err.contains("cohesion_pa"),
        "{err}"
    );
    let err = fails(&["wheel", "--soil", "/nonexistent/soil.yaml"]);
    assert!(err.contains("/nonexistent/soil.yaml"), "{err}");
}

fn args(soil: &str) -> Args {
    Args {
        soil: soil.into(),
        n: None,
        kc: None,
        kphi: None,
        cohesion: None,
        friction_angle: None,
        shear_modulus: None,
        unit_weight: None,
        a0: None,
        a1: None,
        lambda: None,
        radius: 0.15,
        width: 0.2,
        load: 100.0,
        slip: 0.2,
        sweep: None,
        model: ModelArg::Rigid,
        stiffness: 1e7,
        plot: None,
        json: true,
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(96))]
    #[test]
    fn random_in_range_parameters_never_panic_and_stay_finite(
        n in 0.05f64..2.5, kc in 0.0f64..1e5, kphi in 1.0f64..3e6, c in 0.0f64..2e4,
        phi in 0.0f64..60.0, k in 1e-4f64..0.2, a0 in 0.0f64..1.0, a1 in -1.0f64..1.0,
        lambda in 0.0f64..2.0, radius in 0.02f64..1.0, width in 0.02f64..1.0,
        load in 0.1f64..2000.0, slip in -1.0f64..1.0, elastic in any::<bool>(),
        log_stiffness in 5.0f64..12.0,
    ) {
        let mut a = args("dry_sand");
        (a.n, a.kc, a.kphi, a.cohesion, a.friction_angle, a.shear_modulus) =
            (Some(n), Some(kc), Some(kphi), Some(c), Some(phi), Some(k));
        (a.a0, a.a1, a.lambda, a.radius, a.width, a.load, a.slip) =
            (Some(a0), Some(a1), Some(lambda), radius, width, load, slip);
        if elastic {
            a.model = ModelArg::Elastic;
            a.stiffness = 10f64.powf(log_stiffness);
        }
        // Err is allowed (buried wheel, too soft a rim); a panic or a non-finite number is not.
        if let Ok(rep) = report(&a) {
            prop_assert!(rep.static_contact_angle_deg.is_finite() && rep.static_sinkage_m.is_finite());
            for p in &rep.points {
                for v in [p.sinkage_m, p.entry_angle_deg, p.exit_angle_deg,
                          p.max_stress_angle_deg, p.drawbar_pull_n, p.vertical_n, p.torque_nm] {
                    prop_assert!(v.is_finite(), "{p:?}");
                }
                prop_assert!((p.vertical_n - load).abs() <= 1e-5 * load, "{p:?}");
            }
        }
    }
}
