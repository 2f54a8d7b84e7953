//! Closed-form Bekker metrics (thesis 3.10–3.18): algebraic identities, Bekker's own
//! load–sinkage relation, the thesis's numbers and an independent Python evaluation.

use wheel_reconfig::physics::bekker;
use wheel_reconfig::physics::Soil;

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1e-300)
}

/// A grid of soils: the built-ins plus synthetic ones over n, kc, kφ.
fn soils() -> Vec<Soil> {
    let mut out = Soil::builtins().unwrap();
    let base = Soil::builtin("mars_simulant").unwrap();
    for &n in &[0.3, 0.5, 0.8, 1.0, 1.3, 2.0] {
        for &(kc, kphi) in &[(0.0, 1.5e6), (5e3, 2e5), (1e5, 1e3), (3e4, 3e6)] {
            out.push(Soil {
                name: format!("synthetic n={n} kc={kc} kphi={kphi}"),
                n,
                kc,
                kphi,
                ..base.clone()
            });
        }
    }
    out
}

/// (3.10) printed as a closed form equals b·k·z^(n+1)/(n+1), k = kc/b + kφ, with z from the
/// corrected (3.12): the identity that defines compaction resistance (work of compaction per
/// unit length), which holds only with the exponent 2/(2n+1).
#[test]
fn compaction_equals_bkz_identity_over_many_soils_and_loads() {
    let mut checked = 0;
    for soil in soils() {
        for &load in &[5.0, 81.75, 570.0, 3000.0] {
            for &r in &[0.05, 0.15, 0.375, 0.8] {
                for &b in &[0.05, 0.1858, 0.4] {
                    let z = bekker::static_sinkage(&soil, load, r, b).unwrap();
                    let rc = bekker::compaction_resistance(&soil, load, r, b).unwrap();
                    let k = soil.kc / b + soil.kphi;
                    let identity = b * k * z.powf(soil.n + 1.0) / (soil.n + 1.0);
                    assert!(
                        rel(rc, identity) < 1e-10,
                        "{}: W={load} r={r} b={b}: Rc {rc} vs b k z^(n+1)/(n+1) {identity}",
                        soil.name
                    );
                    checked += 1;
                }
            }
        }
    }
    assert!(checked > 1000);
}

/// With the printed exponent 2n/(2n+1) the same identity fails (so the erratum matters).
#[test]
fn printed_sinkage_exponent_breaks_the_identity() {
    let soil = Soil::builtin("mars_simulant").unwrap();
    let (load, r, b): (f64, f64, f64) = (570.0, 0.375, 0.1859);
    let n = soil.n;
    let base = 3.0 * load / ((3.0 - n) * (soil.kc + b * soil.kphi) * (2.0 * r).sqrt());
    let z_printed = base.powf(2.0 * n / (2.0 * n + 1.0));
    let k = soil.kc / b + soil.kphi;
    let identity = b * k * z_printed.powf(n + 1.0) / (n + 1.0);
    let rc = bekker::compaction_resistance(&soil, load, r, b).unwrap();
    assert!(identity / rc > 5.0, "{rc} vs {identity}");
}

/// Bekker's load–sinkage relation W = b·k·√D·z^((2n+1)/2)·(3 − n)/3, evaluated forward from
/// the z that (3.12) returns, gives back the load.
#[test]
fn sinkage_inverts_bekkers_load_relation() {
    for soil in soils() {
        for &load in &[1.0, 81.75, 570.0, 5000.0] {
            for &(r, b) in &[(0.1, 0.08), (0.15, 0.1858), (0.375, 0.1859), (0.6, 0.5)] {
                let z = bekker::static_sinkage(&soil, load, r, b).unwrap();
                let k = soil.kc / b + soil.kphi;
                let n = soil.n;
                let w = b * k * (2.0 * r).sqrt() * z.powf((2.0 * n + 1.0) / 2.0) * (3.0 - n) / 3.0;
                assert!(rel(w, load) < 1e-10, "{}: {w} vs {load}", soil.name);
            }
        }
    }
}

/// The thesis's Curiosity power (Table 3.5, 13.40 W once the swapped rows are put back)
/// needs the corrected exponent: with 2n/(2n+1) the sinkage is 3.4× larger and the
/// bulldozing term pushes the power to ~34 W.
#[test]
fn thesis_curiosity_power_needs_the_erratum() {
    let soil = Soil::builtin("mars_simulant").unwrap();
    let (mass, g, nw, v, eta, r, b) = (900.0, 3.8, 6u32, 0.01, 0.9, 0.375, 0.1859);
    let load = mass * g / f64::from(nw);
    let power = |z: f64| {
        let rc = bekker::compaction_resistance(&soil, load, r, b).unwrap();
        let rb = bekker::bulldozing_resistance(&soil, z, b).unwrap();
        let p = bekker::wheel_driving_power(rc + rb, r, v, eta).unwrap();
        bekker::total_driving_power(nw, p, 0.0)
    };
    let z = bekker::static_sinkage(&soil, load, r, b).unwrap();
    assert!((power(z) - 13.40).abs() < 0.01, "{}", power(z));
    let n = soil.n;
    let base = 3.0 * load / ((3.0 - n) * (soil.kc + b * soil.kphi) * (2.0 * r).sqrt());
    let z_printed = base.powf(2.0 * n / (2.0 * n + 1.0));
    assert!(power(z_printed) > 30.0, "{}", power(z_printed));
}

/// Values from an independent Python evaluation of (3.10)–(3.12) and (3.18) for the URC
/// wheel of Table 3.4 (W = 50·9.81/6 N, r = 0.15 m, b = 0.1858 m, Table 3.2 soil in Pa).
#[test]
fn urc_wheel_matches_independent_python_values() {
    let soil = Soil::builtin("mars_simulant").unwrap();
    let (load, r, b) = (50.0 * 9.81 / 6.0, 0.15, 0.1858);
    let z = bekker::static_sinkage(&soil, load, r, b).unwrap();
    assert!(rel(z, 0.006680042517525083) < 1e-12, "{z}");
    let rc = bekker::compaction_resistance(&soil, load, r, b).unwrap();
    assert!(rel(rc, 9.40514747693344) < 1e-12, "{rc}");
    let rb = bekker::bulldozing_resistance(&soil, z, b).unwrap();
    assert!(rel(rb, 34.25490873305372) < 1e-12, "{rb}");
    let egp = bekker::effective_ground_pressure(50.0, 9.81, 6, r, b).unwrap();
    // Table 3.4 check: 50·9.81/6/(0.15·0.1858) ≈ 2933.
    assert!(rel(egp, 2933.2615715823467) < 1e-12, "{egp}");
}

/// (3.11) by hand for round numbers: b(c z Kc + ½ z² γ Kγ).
#[test]
fn bulldozing_by_hand() {
    let soil = Soil {
        cohesion_pa: 1000.0,
        unit_weight_n_m3: 2000.0,
        kpc: Some(10.0),
        kpgamma: Some(20.0),
        ..Soil::builtin("mars_simulant").unwrap()
    };
    // 0.2·(1000·0.05·10 + 0.5·0.0025·2000·20) = 0.2·(500 + 50) = 110 N.
    let rb = bekker::bulldozing_resistance(&soil, 0.05, 0.2).unwrap();
    assert!((rb - 110.0).abs() < 1e-9, "{rb}");
}

/// (3.13): weight share on a 30° slope is half the per-wheel weight.
#[test]
fn gravitational_resistance_on_thirty_degrees() {
    let rg = bekker::gravitational_resistance(50.0, 6, 9.81, 30f64.to_radians()).unwrap();
    assert!((rg - 50.0 * 9.81 / 6.0 * 0.5).abs() < 1e-9, "{rg}");
    let flat = bekker::gravitational_resistance(50.0, 6, 9.81, 0.0).unwrap();
    assert_eq!(flat, 0.0);
}

/// (3.7–3.9): τ = R r and ω = v/r, so P = R v/η whatever the radius.
#[test]
fn driving_power_is_resistance_times_speed_over_efficiency() {
    for &r in &[0.05, 0.2, 1.0] {
        let p = bekker::wheel_driving_power(10.0, r, 1.5, 0.6).unwrap();
        assert!((p - 25.0).abs() < 1e-9, "r={r}: {p}");
    }
    assert!((bekker::total_driving_power(6, 25.0, 12.0) - 162.0).abs() < 1e-12);
}

#[test]
fn bad_inputs_name_the_field() {
    let soil = Soil::builtin("mars_simulant").unwrap();
    let e = bekker::static_sinkage(&soil, -1.0, 0.1, 0.1).unwrap_err();
    assert!(e.to_string().contains("wheel load"), "{e}");
    let e = bekker::compaction_resistance(&soil, 10.0, f64::NAN, 0.1).unwrap_err();
    assert!(e.to_string().contains("wheel radius"), "{e}");
    let e = bekker::effective_ground_pressure(10.0, 9.81, 6, 0.1, 0.0).unwrap_err();
    assert!(e.to_string().contains("wheel width"), "{e}");
    let e = bekker::wheel_driving_power(10.0, 0.1, 1.0, 1.5).unwrap_err();
    assert!(e.to_string().contains("efficiency"), "{e}");
    let e = bekker::gravitational_resistance(10.0, 0, 9.81, 0.0).unwrap_err();
    assert!(e.to_string().contains("number of wheels"), "{e}");
    let bad_n = Soil {
        n: 3.2,
        ..soil.clone()
    };
    let e = bekker::static_sinkage(&bad_n, 10.0, 0.1, 0.1).unwrap_err();
    assert!(e.to_string().contains("n"), "{e}");
}
