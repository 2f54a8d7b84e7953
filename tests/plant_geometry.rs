//! Mass model, kinematics and static loads of the rocker-bogie (thesis 4.31–4.37, 4.52–4.57,
//! Table 4.1).

use nalgebra::Vector2;
use wheel_reconfig::plant::geometry::{self, Geometry, Masses};

#[test]
fn total_mass_matches_table_4_1() {
    let mm = Geometry::default().mass_model(&Masses::default()).unwrap();
    // Table 4.1: total weight of the rover 57.42 kg.
    assert!((mm.total_kg - 57.42).abs() < 0.005, "total {}", mm.total_kg);
}

#[test]
fn table_4_1_rocker_pivot_does_not_give_57_42() {
    // Documented choice: A = (0.5, 0.5) as printed in Table 4.1 gives 57.37 kg, the
    // appendix's l6 = 0.55 gives the table's 57.42 kg.
    let g = Geometry {
        rocker_pivot_m: [0.5, 0.5],
        ..Geometry::default()
    };
    let mm = g.mass_model(&Masses::default()).unwrap();
    assert!((mm.total_kg - 57.42).abs() > 0.03, "total {}", mm.total_kg);
}

/// Independent check of the lumped inertias: integrate the rods as 2000 point masses each.
#[test]
fn body_inertias_match_discretised_rods() {
    let g = Geometry::default();
    let m = Masses::default();
    let mm = g.mass_model(&m).unwrap();
    let [w1, w2, w3] = g.nominal_wheels();
    let (b, a, c) = (g.bogie_pivot_m, g.rocker_pivot_m, g.chassis_cg_m);
    let rod = |pts: &mut Vec<(f64, [f64; 2])>, p: [f64; 2], q: [f64; 2]| {
        let n = 2000;
        let len = ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2)).sqrt();
        for i in 0..n {
            let t = (i as f64 + 0.5) / n as f64;
            pts.push((
                10.0 * len / n as f64,
                [p[0] + (q[0] - p[0]) * t, p[1] + (q[1] - p[1]) * t],
            ));
        }
    };
    let inertia = |pts: &[(f64, [f64; 2])], extra: f64| {
        let mt: f64 = pts.iter().map(|p| p.0).sum();
        let cx = pts.iter().map(|p| p.0 * p.1[0]).sum::<f64>() / mt;
        let cy = pts.iter().map(|p| p.0 * p.1[1]).sum::<f64>() / mt;
        let i: f64 = pts
            .iter()
            .map(|p| p.0 * ((p.1[0] - cx).powi(2) + (p.1[1] - cy).powi(2)))
            .sum();
        (mt, [cx, cy], i + extra)
    };
    let mut bogie = vec![(4.0, w1), (4.0, w2)];
    rod(&mut bogie, b, w1);
    rod(&mut bogie, b, w2);
    let (mb, cb, ib) = inertia(&bogie, 0.0);
    assert!((mb - mm.bogie.mass_kg).abs() < 1e-9);
    assert!((cb[0] - mm.bogie.cg_m[0]).abs() < 1e-9 && (cb[1] - mm.bogie.cg_m[1]).abs() < 1e-9);
    assert!(
        (ib - mm.bogie.inertia_kgm2).abs() < 1e-6,
        "{ib} vs {}",
        mm.bogie.inertia_kgm2
    );
    let mut rc = vec![(4.0, w3), (30.0, c)];
    rod(&mut rc, b, a);
    rod(&mut rc, a, w3);
    let (mr, _, ir) = inertia(&rc, 30.0 * 0.5 * 0.5);
    assert!((mr - mm.rocker_chassis.mass_kg).abs() < 1e-9);
    assert!((ir - mm.rocker_chassis.inertia_kgm2).abs() < 1e-6);
}

#[test]
fn linkage_closes_on_the_nominal_pivots() {
    let g = Geometry::default();
    let links = g.links();
    let w = g.nominal_wheels().map(Vector2::from);
    let (b, a) = geometry::close_linkage(&links, w).unwrap();
    assert!((b - Vector2::new(0.375, 0.45)).norm() < 1e-12, "{b}");
    assert!((a - Vector2::new(0.55, 0.5)).norm() < 1e-12, "{a}");
    let rocker_initial = (0.5f64 - 0.15).atan2(0.55 - 1.05);
    let (rocker, _bogie, pitch) = geometry::attitude(a, b, w[1], w[2], rocker_initial);
    assert!((rocker - rocker_initial).abs() < 1e-12 && pitch.abs() < 1e-12);
}

#[test]
fn linkage_pitches_with_the_front_wheel_raised() {
    // Raise wheel 3 by 0.1 m: the rocker turns about B by the angle the B–w3 chord turns.
    let g = Geometry::default();
    let links = g.links();
    let [w1, w2, w3] = g.nominal_wheels().map(Vector2::from);
    let b0 = Vector2::new(0.375, 0.45);
    let d0 = w3 - b0;
    let turn = 0.2f64;
    let rot = nalgebra::Rotation2::new(turn);
    let w3_new = b0 + rot * d0;
    let (_b, a) = geometry::close_linkage(&links, [w1, w2, w3_new]).unwrap();
    let a_expected = b0 + rot * (Vector2::new(0.55, 0.5) - b0);
    assert!((a - a_expected).norm() < 1e-9);
    let rocker_initial = (0.5f64 - 0.15).atan2(0.55 - 1.05);
    let (_, _, pitch) = geometry::attitude(a, b0, w2, w3_new, rocker_initial);
    assert!((pitch - turn).abs() < 1e-9, "pitch {pitch}");
}

#[test]
fn links_that_cannot_close_are_an_error() {
    let g = Geometry::default();
    let links = g.links();
    let w1 = Vector2::new(0.15, 0.15);
    let w2 = Vector2::new(0.15 + 0.8, 0.15); // farther apart than r1 + r2 = 0.75
    let w3 = Vector2::new(1.5, 0.15);
    let err = geometry::close_linkage(&links, [w1, w2, w3]).unwrap_err();
    assert!(err.to_string().contains("cannot close"), "{err}");
}

#[test]
fn static_loads_balance_weight_and_moments() {
    let g = Geometry::default();
    let mm = g.mass_model(&Masses::default()).unwrap();
    let grav = 3.711;
    let x = [0.15, 0.6, 1.05];
    let l = geometry::static_loads(
        x,
        0.375,
        (mm.bogie.mass_kg, mm.bogie.cg_m[0]),
        (mm.rocker_chassis.mass_kg, mm.rocker_chassis.cg_m[0]),
        grav,
    )
    .unwrap();
    let weight = mm.total_kg * grav;
    let sum: f64 = l.wheel_n.iter().sum();
    assert!((sum - weight).abs() < 1e-9 * weight, "{sum} vs {weight}");
    // Each body's moments about B vanish (pin joint transmits no moment).
    let m_rc = l.wheel_n[2] * (x[2] - 0.375)
        - mm.rocker_chassis.mass_kg * grav * (mm.rocker_chassis.cg_m[0] - 0.375);
    let m_b = l.wheel_n[0] * (x[0] - 0.375) + l.wheel_n[1] * (x[1] - 0.375)
        - mm.bogie.mass_kg * grav * (mm.bogie.cg_m[0] - 0.375);
    assert!(m_rc.abs() < 1e-9 && m_b.abs() < 1e-9, "{m_rc} {m_b}");
    // Whole rover: moments about the rear wheel.
    let x_cg = (mm.bogie.mass_kg * mm.bogie.cg_m[0]
        + mm.rocker_chassis.mass_kg * mm.rocker_chassis.cg_m[0])
        / mm.total_kg;
    let m_all =
        l.wheel_n[1] * (x[1] - x[0]) + l.wheel_n[2] * (x[2] - x[0]) - weight * (x_cg - x[0]);
    assert!(m_all.abs() < 1e-9);
}

#[test]
fn centres_of_mass_behind_the_rear_wheel_lift_a_wheel() {
    let err = geometry::static_loads([0.15, 0.6, 1.05], 0.375, (15.5, 0.375), (41.9, 2.0), 3.711)
        .unwrap_err();
    assert!(err.to_string().contains("lift off"), "{err}");
}
