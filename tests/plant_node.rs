//! The HIL plant's command handling and ground truth without DDS: out-of-range radius and
//! duty commands are rejected and counted, duties of a wheel pair are averaged onto the
//! planar model, labels come from the course file and the label noise has its set rate.

use std::path::Path;

use wheel_reconfig::msgs::{PwmSetpoint, WheelReconfig, WheelState, DEFAULT_WHEEL_NAMES};
use wheel_reconfig::ros::params::RosArgs;
use wheel_reconfig::ros::plant_node::{HilPlant, PlantNodeConfig};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

fn names() -> Vec<String> {
    DEFAULT_WHEEL_NAMES.iter().map(|s| s.to_string()).collect()
}

fn plant(course: &str, noise: f64) -> HilPlant {
    let mut cfg = PlantNodeConfig::new(
        Path::new(ROOT).join("config/courses").join(course),
        &RosArgs::default(),
        None,
    )
    .unwrap();
    cfg.label_noise = noise;
    cfg.seed = 11;
    HilPlant::new(cfg, 1_000_000_000).unwrap()
}

fn reconfig(r: f64) -> WheelReconfig {
    WheelReconfig {
        name: names(),
        radius_m: vec![r; 6],
        width_m: vec![0.35 - r; 6],
        ..Default::default()
    }
}

#[test]
fn out_of_range_radius_is_rejected_and_counted() {
    let mut p = plant("soil_and_slope_change.yaml", 0.0);
    p.on_reconfig(&reconfig(0.30)); // actuator range is 0.13–0.17 m (config/rover.yaml)
    assert_eq!(p.counters.wheel_reconfig_rejected, 1);
    assert!(p.counters.last_rejection.contains("wheel_reconfig"));
    assert!((p.plant().actuator().target_m() - 0.15).abs() < 1e-12);
    let mut uneven = reconfig(0.14);
    uneven.radius_m[3] = 0.16;
    p.on_reconfig(&uneven);
    assert_eq!(p.counters.wheel_reconfig_rejected, 2);
    p.on_reconfig(&reconfig(0.14));
    assert_eq!(p.counters.wheel_reconfig_applied, 1);
    assert!((p.plant().actuator().target_m() - 0.14).abs() < 1e-12);
    // The actuator moves at 0.01 m/s: after 0.5 s the wheel is 5 mm closer and MOVING.
    for _ in 0..250 {
        p.step().unwrap();
    }
    let ws = p.wheel_state();
    assert_eq!(ws.name, names());
    assert!(
        ws.radius_m.iter().all(|r| (r - 0.145).abs() < 1e-6),
        "{:?}",
        ws.radius_m
    );
    assert!(ws.actuator_status.iter().all(|s| *s == WheelState::MOVING));
}

#[test]
fn duties_of_each_pair_are_averaged_and_bad_duties_rejected() {
    let mut p = plant("soil_and_slope_change.yaml", 0.0);
    let pwm = PwmSetpoint {
        name: names(),
        // front, middle, rear left; front, middle, rear right.
        duty_cycle: vec![40.0, 20.0, 10.0, 60.0, 30.0, 30.0],
        ..Default::default()
    };
    p.on_pwm(&pwm);
    assert_eq!(p.plant().duty(), [20.0, 25.0, 50.0]); // rear, middle, front (thesis Fig. 4.8)
    let mut bad = pwm.clone();
    bad.duty_cycle[1] = 150.0;
    p.on_pwm(&bad);
    let mut unknown = pwm.clone();
    unknown.name[0] = "left_front".into();
    p.on_pwm(&unknown);
    assert_eq!(p.counters.pwm_rejected, 2);
    assert!(p.counters.last_rejection.contains("left_front"));
    assert_eq!(p.plant().duty(), [20.0, 25.0, 50.0]);
}

#[test]
fn ground_truth_from_the_course_and_label_noise_rate() {
    // Front wheel starts on mars simulant, flat (course file).
    let mut p = plant("soil_and_slope_change.yaml", 0.0);
    let t = p.terrain_class();
    assert_eq!(t.soil, "mars_simulant");
    assert_eq!((t.slope_deg, t.obstacle_height_m), (0.0, 0.0));
    assert!((t.confidence - 0.9).abs() < 1e-6);
    // Bump course: a 0.10 m bump 2.5 m ahead is not reported at the start (0.5 m look-ahead).
    let mut b = plant("sandy_loam_bump.yaml", 0.0);
    assert_eq!(b.terrain_class().obstacle_height_m, 0.0);
    // P = 1: every label is wrong; P = 0.3 over 4000 labels: within 4 sigma of 0.3.
    let mut all = plant("soil_and_slope_change.yaml", 1.0);
    assert!((0..200).all(|_| all.terrain_class().soil != "mars_simulant"));
    let mut some = plant("soil_and_slope_change.yaml", 0.3);
    let n: f64 = 4000.0;
    let wrong = (0..4000)
        .filter(|_| some.terrain_class().soil != "mars_simulant")
        .count() as f64;
    let sigma = (n * 0.3 * 0.7).sqrt();
    assert!(
        (wrong - 0.3 * n).abs() < 4.0 * sigma,
        "{wrong} wrong of {n}"
    );
    assert_eq!(some.counters.wrong_labels as f64, wrong);
}

#[test]
fn injected_actuator_fault_holds_the_wheel_and_is_reported() {
    let mut cfg = PlantNodeConfig::new(
        Path::new(ROOT).join("config/courses/soil_and_slope_change.yaml"),
        &RosArgs::default(),
        None,
    )
    .unwrap();
    cfg.fault_at_s = Some(0.2);
    cfg.fault_for_s = Some(0.4);
    let mut p = HilPlant::new(cfg, 0).unwrap();
    p.on_reconfig(&reconfig(0.13));
    let radius_at = |p: &mut HilPlant, until: f64| {
        while p.plant().time_s() < until - 1e-9 {
            p.step().unwrap();
        }
        p.step().unwrap();
        let ws = p.wheel_state();
        (ws.radius_m[0], ws.actuator_status[0])
    };
    // 0.01 m/s: 0.2 s of motion → 0.148 m, then held while faulted (0.2–0.6 s).
    let (r1, s1) = radius_at(&mut p, 0.3);
    assert!((r1 - 0.148).abs() < 1e-4, "{r1}");
    assert_eq!(s1, WheelState::FAULT);
    let (r2, s2) = radius_at(&mut p, 0.55);
    assert!((r2 - r1).abs() < 1e-12);
    assert_eq!(s2, WheelState::FAULT);
    // Cleared at 0.6 s: moving again; 0.2 + 0.4 s of motion by 1.0 s → 0.144 m.
    let (r3, s3) = radius_at(&mut p, 1.0);
    assert_eq!(s3, WheelState::MOVING);
    assert!((r3 - 0.144).abs() < 1e-4, "{r3}");
}
