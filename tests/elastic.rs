//! Elastic wheel (thesis 4.15–4.23): convergence to the rigid wheel, the rim equation's
//! first-order law, sinkage ordering and failure modes.

use wheel_reconfig::physics::contact::{rigid_equilibrium, rigid_forces, ContactAngles, Wheel};
use wheel_reconfig::physics::elastic::{elastic_contact, elastic_equilibrium};
use wheel_reconfig::physics::{Soil, WheelModel};

fn wheel() -> Wheel {
    Wheel::new(0.15, 0.2).unwrap()
}

const STIFFNESSES: [f64; 6] = [1e7, 1e8, 1e9, 1e10, 1e11, 1e12];

#[test]
fn forces_converge_monotonically_to_the_rigid_wheel() {
    let w = wheel();
    for soil in Soil::builtins().unwrap() {
        for s in [0.0, 0.3, 0.8] {
            let a = ContactAngles::from_entry(&soil, 0.3, s);
            let rigid = rigid_forces(&soil, &w, a, s);
            let mut last = f64::INFINITY;
            for k in STIFFNESSES {
                let e = elastic_contact(&soil, &w, a, s, k).unwrap().forces;
                let diff = [
                    (e.drawbar_pull_n - rigid.drawbar_pull_n).abs() / rigid.vertical_n,
                    (e.vertical_n - rigid.vertical_n).abs() / rigid.vertical_n,
                    (e.torque_nm - rigid.torque_nm).abs() / (w.radius_m * rigid.vertical_n),
                ]
                .into_iter()
                .fold(0.0, f64::max);
                assert!(
                    diff < last,
                    "{} s={s} k={k:e}: diff {diff:e} not below {last:e}",
                    soil.name
                );
                last = diff;
                if k >= 1e10 {
                    assert!(diff < 5e-3, "{} k={k:e}: diff {diff:e}", soil.name);
                }
            }
            assert!(last < 1e-6);
        }
    }
}

#[test]
fn equilibrium_converges_monotonically_to_the_rigid_wheel() {
    let w = wheel();
    for soil in Soil::builtins().unwrap() {
        let rigid = rigid_equilibrium(&soil, &w, 100.0, 0.3).unwrap();
        let rel = |a: f64, b: f64| (a - b).abs() / b.abs();
        let mut last = [f64::INFINITY; 4];
        for k in STIFFNESSES {
            let e = elastic_equilibrium(&soil, &w, 100.0, 0.3, k).unwrap();
            assert!((e.forces.vertical_n - 100.0).abs() < 1e-4);
            let d = [
                rel(e.sinkage_m, rigid.sinkage_m),
                rel(e.angles.entry_rad, rigid.angles.entry_rad),
                rel(e.forces.drawbar_pull_n, rigid.forces.drawbar_pull_n),
                rel(e.forces.torque_nm, rigid.forces.torque_nm),
            ];
            for i in 0..4 {
                assert!(
                    d[i] < last[i],
                    "{} k={k:e} quantity {i}: {:e} ≥ {:e}",
                    soil.name,
                    d[i],
                    last[i]
                );
            }
            if k >= 1e11 {
                assert!(d.iter().all(|x| *x < 5e-3), "{} k={k:e}: {d:?}", soil.name);
            }
            last = d;
        }
    }
}

#[test]
fn stiff_rim_deflects_by_normal_stress_over_stiffness() {
    // (4.17) as k_w → ∞: r′ → 0, α → θ, so k_w(r0 − r) → σ(θ) of the rigid wheel; the
    // largest deflection times k_w is the rigid peak stress σ(θm) (4.9).
    let w = wheel();
    for soil in Soil::builtins().unwrap() {
        let a = ContactAngles::from_entry(&soil, 0.3, 0.2);
        let k = 1e10;
        let c = elastic_contact(&soil, &w, a, 0.2, k).unwrap();
        let sigma_max =
            wheel_reconfig::physics::contact::normal_stress(&soil, &w, a, 0.2, a.max_stress_rad);
        let ratio = c.max_deflection_m * k / sigma_max;
        assert!(
            (ratio - 1.0).abs() < 1e-2,
            "{}: k·δmax/σmax = {ratio}",
            soil.name
        );
        assert!(c.rim.iter().all(|&(_, r)| r <= w.radius_m * (1.0 + 1e-9)));
        // The rim is undeformed where it meets the soil (σ = τ = 0 at θf).
        assert_eq!(c.rim.first().map(|p| p.1), Some(w.radius_m));
    }
}

#[test]
fn compliant_wheel_sinks_less_but_opens_a_longer_patch() {
    // With (4.19) the stress at a given θ scales with r(θ)^n ≤ r0^n, so the same load needs
    // a larger entry angle; but (4.18) subtracts the rim deflection under the axle, which is
    // first order in 1/k_w while the extra depth from the larger angle is θf²·O(δ): the
    // elastic wheel's sinkage is below the rigid one, its entry angle above.
    let w = wheel();
    for soil in Soil::builtins().unwrap() {
        for s in [0.0, 0.4] {
            let rigid = rigid_equilibrium(&soil, &w, 100.0, s).unwrap();
            for k in [1e7, 1e8, 1e9] {
                let e = elastic_equilibrium(&soil, &w, 100.0, s, k).unwrap();
                assert!(e.sinkage_m < rigid.sinkage_m, "{} k={k:e}", soil.name);
                assert!(
                    e.angles.entry_rad > rigid.angles.entry_rad,
                    "{} k={k:e}",
                    soil.name
                );
            }
        }
    }
}

#[test]
fn wheel_model_dispatches_per_wheel() {
    let w = wheel();
    let soil = Soil::builtin("sandy_loam").unwrap();
    let rigid = WheelModel::Rigid.equilibrium(&soil, &w, 80.0, 0.2).unwrap();
    assert_eq!(rigid, rigid_equilibrium(&soil, &w, 80.0, 0.2).unwrap());
    let m = WheelModel::elastic(1e8).unwrap();
    let e = m.equilibrium(&soil, &w, 80.0, 0.2).unwrap();
    assert_eq!(e, elastic_equilibrium(&soil, &w, 80.0, 0.2, 1e8).unwrap());
    let f = m.forces(&soil, &w, e.angles, 0.2).unwrap();
    assert!((f.vertical_n - 80.0).abs() < 1e-4);
    assert!(WheelModel::elastic(f64::NAN).is_err());
    assert!(WheelModel::elastic(-1.0).is_err());
    assert!(WheelModel::elastic(0.0).is_err());
}

#[test]
fn too_soft_a_rim_is_an_error_naming_the_stiffness() {
    let w = wheel();
    let soil = Soil::builtin("clayey_soil").unwrap();
    let e = elastic_equilibrium(&soil, &w, 100.0, 0.3, 1e5)
        .unwrap_err()
        .to_string();
    assert!(e.contains("elastic"), "{e}");
    let a = ContactAngles::from_entry(&soil, 1.2, 0.3);
    let e = elastic_contact(&soil, &w, a, 0.3, 1e4)
        .unwrap_err()
        .to_string();
    assert!(e.contains("stiffness_pa_per_m"), "{e}");
}
