#![allow(clippy::needless_range_loop)]
//! Plant behaviour on flat ground, a 20° slope and a 15 cm bump (thesis 4.5.2), checked
//! against physical laws and closed forms rather than against the code's own numbers.

use wheel_reconfig::physics::Soil;
use wheel_reconfig::plant::{run, Drive, Plant, RoverConfig, Setup, Start, Terrain};

const G: f64 = 3.711;

fn plant(terrain: &str, duty: f64, start: Start, dt: f64) -> Plant {
    let t = Terrain::from_spec(terrain, Soil::builtin("dry_sand").unwrap()).unwrap();
    let setup = Setup {
        dt_s: dt,
        start,
        drive: Drive::Duty(duty),
        ..Setup::default()
    };
    Plant::new(RoverConfig::builtin().unwrap(), t, setup).unwrap()
}

#[test]
fn at_rest_with_zero_duty_the_rover_stays_put_on_its_static_loads() {
    let mut p = plant("flat", 0.0, Start::Rest, 0.001);
    let start = p.state().clone();
    let loads = p.static_loads().wheel_n;
    let mass = p.mass_model().total_kg;
    // The static solution carries the weight (independent of the dynamics).
    assert!((loads.iter().sum::<f64>() - mass * G).abs() < 1e-6);
    let r = run(&mut p, 10.0, None).unwrap();
    let end = p.state();
    for i in 0..3 {
        let dx = end.wheels[i].centre_m[0] - start.wheels[i].centre_m[0];
        let dy = end.wheels[i].centre_m[1] - start.wheels[i].centre_m[1];
        assert!(dx.hypot(dy) < 1e-3, "wheel {i} drifted {dx} {dy}");
        let n = end.wheels[i].normal_force_n;
        assert!(
            (n - loads[i]).abs() < 1e-3 * loads[i],
            "wheel {i}: {n} vs {}",
            loads[i]
        );
    }
    assert!(r.metrics.distance_m.abs() < 1e-3);
    assert_eq!(r.metrics.energy_j, 0.0);
}

#[test]
fn flat_ground_constant_duty_settles_with_slip_near_zero() {
    let mut p = plant("flat", 50.0, Start::Rest, 0.001);
    let r = run(&mut p, 10.0, Some(0.1)).unwrap();
    let v = |s: &wheel_reconfig::plant::PlantState| s.wheels[0].velocity_mps[0];
    let n = r.trace.len();
    let late: Vec<f64> = r.trace[n - 20..].iter().map(v).collect();
    let (lo, hi) = late
        .iter()
        .fold((f64::MAX, f64::MIN), |a, &x| (a.0.min(x), a.1.max(x)));
    assert!(hi - lo < 1e-3 * hi, "speed not settled: {lo}..{hi}");
    // Bounded by the no-load rim speed r·ωn·δ of the thesis motor law (4.26).
    let no_load = 0.15 * 50.0 * std::f64::consts::PI / 30.0 * 0.5;
    assert!(
        hi < no_load && hi > 0.9 * no_load,
        "speed {hi} vs {no_load}"
    );
    // Slip bound: |s| < 0.02 in steady state (flat dry sand needs little thrust).
    let last = r.trace.last().unwrap();
    for w in &last.wheels {
        assert!(w.slip.abs() < 0.02, "slip {}", w.slip);
    }
    // Steady state on flat ground: net tangential force ≈ 0 (Newton).
    let fx: f64 = last.wheels.iter().map(|w| w.force_world_n[0]).sum();
    assert!(fx.abs() < 0.5, "net horizontal force {fx}");
}

#[test]
fn twenty_degree_slope_slip_rises_as_the_wheels_reach_it() {
    let mut p = plant("slope:20", 50.0, Start::Moving, 0.001);
    let mass = p.mass_model().total_kg;
    let cg0 = p.state().cg_m;
    let r = run(&mut p, 10.0, Some(0.05)).unwrap();
    let toe = 1.2; // start of the incline
    let mut before = Vec::new();
    let mut all_on = Vec::new();
    for s in &r.trace {
        let on: Vec<bool> = s
            .wheels
            .iter()
            .map(|w| w.centre_m[0] > toe + 0.15)
            .collect();
        if s.wheels[2].centre_m[0] < toe - 0.05 {
            before.push(s);
        }
        if on.iter().all(|&o| o) {
            all_on.push(s);
        }
    }
    assert!(!before.is_empty() && all_on.len() > 20);
    for s in &before {
        for w in &s.wheels {
            assert!(w.slip.abs() < 0.03, "slip before the slope {}", w.slip);
        }
    }
    let last = all_on.last().unwrap();
    for (i, w) in last.wheels.iter().enumerate() {
        assert!(w.slip > 0.15, "wheel {i} slip on the slope {}", w.slip);
    }
    // Thesis Fig. 4.21: the front wheel's slip reaches about 0.2 on the incline.
    let front_max = r
        .trace
        .iter()
        .map(|s| s.wheels[2].slip)
        .fold(f64::MIN, f64::max);
    assert!(front_max > 0.2, "front slip {front_max}");
    // Steady climb: the soil's tangential forces carry m·g·sin 20° (Newton along the slope).
    let ft: f64 = last.wheels.iter().map(|w| w.drawbar_pull_n).sum();
    let need = mass * G * 20f64.to_radians().sin();
    assert!((ft - need).abs() < 0.03 * need, "traction {ft} vs {need}");
    assert!(
        (last.pitch_deg - 20.0).abs() < 0.5,
        "pitch {}",
        last.pitch_deg
    );
    // Energy drawn from the motors ≥ work against gravity.
    let lift = mass * G * (p.state().cg_m[1] - cg0[1]);
    assert!(lift > 50.0);
    assert!(
        r.metrics.energy_j >= lift,
        "energy {} < m g Δh {lift}",
        r.metrics.energy_j
    );
}

#[test]
fn bump_wheels_follow_the_profile_without_going_through_the_ground() {
    let mut p = plant("bump:0.15", 50.0, Start::Moving, 0.001);
    let r = run(&mut p, 10.0, Some(0.01)).unwrap();
    let bump = |x: f64| {
        if (1.2..=2.4).contains(&x) {
            0.15 * (std::f64::consts::PI * (x - 1.2) / 1.2).sin()
        } else {
            0.0
        }
    };
    let mut peak = [f64::MIN; 3];
    for s in &r.trace {
        for (i, w) in s.wheels.iter().enumerate() {
            // Distance from the centre to the (closed-form) profile, sampled finely.
            let c = w.centre_m;
            let d = (0..=600)
                .map(|k| {
                    let x = c[0] - 0.3 + 0.6 * k as f64 / 600.0;
                    (x - c[0]).hypot(bump(x) - c[1])
                })
                .fold(f64::MAX, f64::min);
            assert!(
                c[1] > bump(c[0]),
                "wheel {i} centre below the ground at t {}",
                s.time_s
            );
            assert!(
                d > 0.15 - 0.03,
                "wheel {i} sank {} m at t {}",
                0.15 - d,
                s.time_s
            );
            peak[i] = peak[i].max(c[1]);
        }
    }
    for (i, p) in peak.iter().enumerate() {
        assert!(
            *p > 0.15 + 0.15 - 0.03,
            "wheel {i} did not climb the bump: {p}"
        );
    }
    assert!(
        p.state().wheels[0].centre_m[0] > 2.4 + 0.15,
        "rear wheel did not pass the bump"
    );
}

#[test]
fn runs_are_deterministic() {
    let a = run(&mut plant("bump:0.15", 50.0, Start::Rest, 0.005), 5.0, None).unwrap();
    let b = run(&mut plant("bump:0.15", 50.0, Start::Rest, 0.005), 5.0, None).unwrap();
    assert_eq!(a.metrics, b.metrics);
}

/// Relative change ≤ 1 %; slips (dimensionless, near zero on flat ground) also pass with an
/// absolute change ≤ 1e-3.
fn assert_converged(
    a: &wheel_reconfig::plant::RunMetrics,
    b: &wheel_reconfig::plant::RunMetrics,
    what: &str,
    from_rest: bool,
) {
    let rel = |x: f64, y: f64| (x - y).abs() <= 0.01 * y.abs().max(1e-12);
    let pairs = [
        ("distance_m", a.distance_m, b.distance_m),
        ("mean_speed_mps", a.mean_speed_mps, b.mean_speed_mps),
        ("energy_j", a.energy_j, b.energy_j),
        ("mean_power_w", a.mean_power_w, b.mean_power_w),
        ("mean_egp_pa", a.mean_egp_pa, b.mean_egp_pa),
    ];
    for (k, x, y) in pairs {
        assert!(rel(x, y), "{what}: {k} {x} vs {y}");
    }
    for i in 0..3 {
        let (x, y) = (a.mean_slip[i], b.mean_slip[i]);
        assert!(
            rel(x, y) || (x - y).abs() <= 1e-3,
            "{what}: mean_slip[{i}] {x} vs {y}"
        );
        // From rest the peak is the start-up spike: the wheel leaves the rest regime within
        // microseconds of full motor torque, but the regime is chosen at the step's start,
        // so the spike's height is first order in dt (0.81 at 5 ms, 0.92 at 0.5 ms).
        let (x, y) = (a.max_slip[i], b.max_slip[i]);
        let tol = if from_rest { 0.1 } else { 0.01 };
        assert!(
            (x - y).abs() <= tol * y.abs() || (x - y).abs() <= 1e-3,
            "{what}: max_slip[{i}] {x} vs {y}"
        );
    }
    assert!(
        (a.final_pitch_deg - b.final_pitch_deg).abs() <= 0.01 * b.final_pitch_deg.abs().max(1.0)
    );
    assert_eq!(a.stuck, b.stuck);
}

#[test]
fn halving_the_default_step_changes_metrics_by_under_one_percent() {
    for (terrain, start) in [
        ("flat", Start::Rest),
        ("slope:20", Start::Moving),
        ("bump:0.15", Start::Moving),
    ] {
        let a = run(&mut plant(terrain, 50.0, start, 0.001), 10.0, None).unwrap();
        let b = run(&mut plant(terrain, 50.0, start, 0.0005), 10.0, None).unwrap();
        assert_converged(&a.metrics, &b.metrics, terrain, start == Start::Rest);
    }
}

#[test]
fn halving_the_recommended_step_changes_metrics_by_under_one_percent() {
    for (terrain, start) in [
        ("flat", Start::Rest),
        ("slope:20", Start::Moving),
        ("bump:0.15", Start::Moving),
    ] {
        let a = run(&mut plant(terrain, 50.0, start, 0.005), 10.0, None).unwrap();
        let b = run(&mut plant(terrain, 50.0, start, 0.0025), 10.0, None).unwrap();
        assert_converged(&a.metrics, &b.metrics, terrain, start == Start::Rest);
    }
}

#[test]
fn feed_forward_speed_is_reached_on_flat_ground() {
    let t = Terrain::from_spec("flat", Soil::builtin("dry_sand").unwrap()).unwrap();
    let setup = Setup {
        dt_s: 0.005,
        start: Start::Moving,
        drive: Drive::Speed(0.2),
        ..Setup::default()
    };
    let mut p = Plant::new(RoverConfig::builtin().unwrap(), t, setup).unwrap();
    let r = run(&mut p, 5.0, None).unwrap();
    assert!(
        (r.metrics.mean_speed_mps - 0.2).abs() < 0.01,
        "{}",
        r.metrics.mean_speed_mps
    );
}

#[test]
fn wheel_reshapes_at_the_configured_rate_during_a_run() {
    let mut p = plant("flat", 50.0, Start::Moving, 0.005);
    let y0 = p.state().pivot_b_m[1];
    p.command_wheel(0.17).unwrap();
    assert!(p.command_wheel(0.20).is_err());
    for _ in 0..200 {
        p.step().unwrap(); // 1 s at 0.01 m/s: +0.01 m
    }
    let s = p.state();
    assert!((s.radius_m - 0.16).abs() < 1e-9, "radius {}", s.radius_m);
    assert!(
        (s.width_m - (0.35 - 0.16)).abs() < 1e-9,
        "width {}",
        s.width_m
    );
    assert_eq!(s.actuator, wheel_reconfig::plant::ActuatorStatus::Moving);
    for _ in 0..300 {
        p.step().unwrap();
    }
    assert!((p.state().radius_m - 0.17).abs() < 1e-12);
    assert_eq!(
        p.state().actuator,
        wheel_reconfig::plant::ActuatorStatus::Idle
    );
    // The larger wheel lifts the pivot by about the radius change.
    let dy = p.state().pivot_b_m[1] - y0;
    assert!((dy - 0.02).abs() < 0.005, "pivot rose {dy}");
}

#[test]
fn a_climb_beyond_reach_is_stuck_and_flat_ground_is_not() {
    let r = run(&mut plant("slope:30", 50.0, Start::Rest, 0.005), 20.0, None).unwrap();
    assert!(r.metrics.stuck, "{:?}", r.metrics);
    assert!(r.metrics.mean_slip.iter().all(|s| *s > 0.5));
    let r = run(&mut plant("flat", 50.0, Start::Rest, 0.005), 5.0, None).unwrap();
    assert!(!r.metrics.stuck);
}

#[test]
fn a_run_that_tips_over_stops_with_an_error_not_nan() {
    let err = run(&mut plant("slope:40", 50.0, Start::Rest, 0.005), 20.0, None).unwrap_err();
    let msg = err.to_string();
    assert!(msg.contains("tipped over") && msg.contains("t = "), "{msg}");
}

/// Newton's second law for the whole rover, independent of the Lagrangian formulation: the
/// change of the centre-of-mass momentum equals the impulse of the wheel forces and gravity.
#[test]
fn centre_of_mass_momentum_follows_the_wheel_force_impulse() {
    let dt = 0.001;
    for (terrain, start) in [("flat", Start::Rest), ("bump:0.15", Start::Moving)] {
        let mut p = plant(terrain, 50.0, start, dt);
        let mass = p.mass_model().total_kg;
        let r = run(&mut p, 5.0, Some(dt)).unwrap();
        let tr = &r.trace;
        let vel = |k: usize, c: usize| (tr[k + 1].cg_m[c] - tr[k - 1].cg_m[c]) / (2.0 * dt);
        // Trace entry n (after step n) holds the forces applied during step n.
        let (a, b) = (100, tr.len() - 2);
        let mut imp = [0.0; 2];
        let mut weight_imp = 0.0;
        for s in &tr[a + 1..=b] {
            for w in &s.wheels {
                imp[0] += w.force_world_n[0] * dt;
                imp[1] += w.force_world_n[1] * dt;
            }
            weight_imp += mass * G * dt;
        }
        let dpx = mass * (vel(b, 0) - vel(a, 0));
        let dpy = mass * (vel(b, 1) - vel(a, 1));
        let scale = imp[0].abs().max(0.05 * weight_imp);
        assert!(
            (dpx - imp[0]).abs() < 0.02 * scale,
            "{terrain}: Δp_x {dpx} vs impulse {}",
            imp[0]
        );
        assert!(
            (dpy - (imp[1] - weight_imp)).abs() < 0.002 * weight_imp,
            "{terrain}: Δp_y {dpy} vs impulse {}",
            imp[1] - weight_imp
        );
    }
}

#[test]
fn wheels_leave_the_ground_off_a_ledge_and_land_without_sinking_in() {
    let mut p = plant(
        "points:0,0;1.4,0;1.41,-0.1;10,-0.1",
        50.0,
        Start::Moving,
        0.001,
    );
    let r = run(&mut p, 6.0, Some(0.001)).unwrap();
    let mut airborne = [false; 3];
    for s in &r.trace {
        for (i, w) in s.wheels.iter().enumerate() {
            if w.normal_force_n == 0.0 {
                airborne[i] = true;
                assert_eq!(w.drawbar_pull_n, 0.0);
                assert_eq!(w.force_world_n, [0.0, 0.0]);
            }
            assert!(
                w.sinkage_m < 0.03,
                "wheel {i} sank {} at t {}",
                w.sinkage_m,
                s.time_s
            );
        }
    }
    assert!(airborne.iter().any(|a| *a), "no wheel left the ground");
    let last = r.trace.last().unwrap();
    for w in &last.wheels {
        assert!(w.centre_m[0] > 1.6 && (w.centre_m[1] - (-0.1 + 0.15)).abs() < 0.02);
        assert!(w.normal_force_n > 0.0);
    }
}

#[test]
fn reverse_duty_drives_backwards_like_forwards() {
    let fwd = run(&mut plant("flat", 50.0, Start::Rest, 0.005), 5.0, None)
        .unwrap()
        .metrics;
    let rev = run(&mut plant("flat", -50.0, Start::Rest, 0.005), 5.0, None)
        .unwrap()
        .metrics;
    assert!(rev.distance_m < 0.0);
    // Mirror image up to the linkage's fore–aft asymmetry.
    assert!(
        (rev.distance_m + fwd.distance_m).abs() < 0.03 * fwd.distance_m,
        "{} vs {}",
        rev.distance_m,
        fwd.distance_m
    );
    assert!(rev.mean_slip.iter().all(|s| s.abs() < 0.05));
}

#[test]
fn shipped_course_is_driven_across_its_soils() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("config/courses/sand_to_loam_hill.yaml");
    let t = Terrain::from_course_file(&path).unwrap();
    let setup = Setup {
        dt_s: 0.005,
        ..Setup::default()
    };
    let mut p = Plant::new(RoverConfig::builtin().unwrap(), t, setup).unwrap();
    let r = run(&mut p, 30.0, Some(0.1)).unwrap();
    let mut seen = std::collections::BTreeSet::new();
    for s in &r.trace {
        for w in &s.wheels {
            seen.insert(p.terrain().soil(w.soil_index).name.clone());
        }
    }
    assert_eq!(seen.len(), 3, "{seen:?}");
    assert!(
        r.metrics.distance_m > 6.0 && !r.metrics.stuck,
        "{:?}",
        r.metrics
    );
}

#[test]
fn started_at_speed_on_flat_ground_slip_stays_near_zero() {
    // Thesis Fig. 4.19: moving from the start, the slip stays near zero throughout.
    let r = run(&mut plant("flat", 50.0, Start::Moving, 0.001), 10.0, None).unwrap();
    for i in 0..3 {
        assert!(
            r.metrics.max_slip[i] < 0.02 && r.metrics.mean_slip[i].abs() < 0.02,
            "{:?}",
            r.metrics
        );
    }
}
