//! The rover adapter (`plant::io`) is the one rule between messages and the plant in the HIL
//! plant node and the replay: the same non-default wheel names land on the same plant wheels
//! in both, a duty outside ±100 % is refused whole, names without a position are refused
//! naming the field, and the messages carry the plant's values wheel by wheel.

use std::path::Path;
use std::sync::Arc;

use wheel_reconfig::bag::BagReader;
use wheel_reconfig::control::ControllerParams;
use wheel_reconfig::msgs::{PlantState, PwmSetpoint, WheelState};
use wheel_reconfig::plant::io::{plant_state, status_code, WheelMap, PLANT_WHEELS};
use wheel_reconfig::plant::{ActuatorStatus, Drive, Plant, RoverConfig, Setup, Start, Terrain};
use wheel_reconfig::replay::run::{replay, ReplayOptions, Topics};
use wheel_reconfig::replay::ReplayConfig;
use wheel_reconfig::ros::params::RosArgs;
use wheel_reconfig::ros::plant_node::{HilPlant, PlantNodeConfig};
use wheel_reconfig::table::{SteadyStateSimulator, Table};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// Not the default order: rear first on each side.
fn reordered() -> Vec<String> {
    [
        "rear_left",
        "middle_left",
        "front_left",
        "rear_right",
        "middle_right",
        "front_right",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect()
}

fn hil(names: Vec<String>) -> HilPlant {
    let mut cfg = PlantNodeConfig::new(
        Path::new(ROOT).join("config/courses/soil_and_slope_change.yaml"),
        &RosArgs::default(),
        None,
    )
    .unwrap();
    cfg.wheel_names = names;
    HilPlant::new(cfg, 0).unwrap()
}

fn pwm(names: &[String], duty: &dyn Fn(&str) -> f64) -> PwmSetpoint {
    PwmSetpoint {
        name: names.to_vec(),
        duty_cycle: names.iter().map(|n| duty(n)).collect(),
        ..Default::default()
    }
}

/// rear 40 %, middle 20 %, front −10 % (left and right alike).
fn by_position(n: &str) -> f64 {
    if n.starts_with("rear") {
        40.0
    } else if n.starts_with("middle") {
        20.0
    } else {
        -10.0
    }
}

#[test]
fn reordered_names_drive_the_named_wheels_in_the_plant_node() {
    let names = reordered();
    let mut p = hil(names.clone());
    p.on_pwm(&pwm(&names, &by_position));
    assert_eq!(p.counters.pwm_applied, 1, "{}", p.counters.last_rejection);
    // Plant wheel 0 is the rear (thesis Fig. 4.8), whatever the list order.
    assert_eq!(p.plant().duty(), [40.0, 20.0, -10.0]);
    for _ in 0..200 {
        p.step().unwrap();
    }
    let ws = p.wheel_state();
    let st = p.plant().state();
    assert_eq!(ws.name, names);
    for (i, n) in names.iter().enumerate() {
        let k = PLANT_WHEELS.iter().position(|w| n.starts_with(w)).unwrap();
        assert_eq!(
            ws.angular_velocity_rad_s[i], st.wheels[k].omega_rad_s,
            "{n}"
        );
        assert_eq!(ws.duty_cycle[i], by_position(n), "{n}");
    }
}

#[test]
fn reordered_names_give_the_same_wheels_in_the_replay() {
    // The replay's simulated wheel_state, name by name, against its plant_state, wheel by
    // wheel (rear, middle, front): the PI trim makes the three duties differ.
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out.mcap");
    let table =
        Arc::new(Table::load(&Path::new(ROOT).join("config/lookup_table.yaml"), None).unwrap());
    let params = ControllerParams {
        wheel_names: reordered(),
        ..Default::default()
    };
    let opts = ReplayOptions {
        config: ReplayConfig {
            rover: RoverConfig::builtin().unwrap(),
            params,
            dt_s: 0.005,
            tick_hz: 20.0,
            wheel_state_hz: 10.0,
            plant_state_hz: 10.0,
            use_recorded_wheel_state: false,
            initial_radius_m: 0.15,
            contact: wheel_reconfig::physics::ContactModel::Tabulated,
        },
        topics: Topics::default(),
        start_s: None,
        end_s: Some(20.0),
        out: Some(out.clone()),
        prefix: "/replay".into(),
        progress: false,
        max_gap_s: None,
    };
    let bag = Path::new(ROOT).join("bags/dry_sand_slope.mcap");
    replay(
        &bag,
        table,
        Box::new(SteadyStateSimulator::default()),
        &opts,
    )
    .unwrap();
    let mut ws_at = std::collections::BTreeMap::new();
    let mut ps_at = std::collections::BTreeMap::new();
    let mut reader = BagReader::open(&out).unwrap();
    while let Some(m) = reader.next_message().unwrap() {
        match &*m.topic {
            "/replay/wheel_state" => {
                ws_at.insert(m.log_time_ns, m.decode::<WheelState>().unwrap());
            }
            "/replay/plant_state" => {
                ps_at.insert(m.log_time_ns, m.decode::<PlantState>().unwrap());
            }
            _ => {}
        }
    }
    let mut compared = 0;
    let mut distinct = 0;
    for (t, ps) in &ps_at {
        let Some(ws) = ws_at.get(t) else { continue };
        assert_eq!(ps.wheel_name, ["rear", "middle", "front"]);
        for (i, n) in ws.name.iter().enumerate() {
            let k = PLANT_WHEELS.iter().position(|w| n.starts_with(w)).unwrap();
            assert_eq!(ws.duty_cycle[i], ps.duty_cycle[k], "{n} at {t}");
            compared += 1;
        }
        if (ps.duty_cycle[0] - ps.duty_cycle[2]).abs() > 1e-6 {
            distinct += 1;
        }
    }
    assert!(compared > 100, "{compared} values compared");
    assert!(
        distinct > 0,
        "rear and front duties never differed: the test would not tell"
    );
}

#[test]
fn a_duty_outside_the_range_is_refused_whole() {
    let names = reordered();
    let mut p = hil(names.clone());
    p.on_pwm(&pwm(&names, &by_position));
    let before = p.plant().duty();
    let mut bad = pwm(&names, &|_| 10.0);
    bad.duty_cycle[2] = 150.0;
    p.on_pwm(&bad);
    assert_eq!(p.counters.pwm_rejected, 1);
    assert!(
        p.counters.last_rejection.contains("duty_cycle[2]"),
        "{}",
        p.counters.last_rejection
    );
    assert_eq!(
        p.plant().duty(),
        before,
        "a refused setpoint changed a duty"
    );
    // The same rule through the adapter the replay calls.
    let map = WheelMap::new("wheel_names", &names).unwrap();
    let e = map.duties(&bad, before).unwrap_err();
    assert!(e.contains("duty_cycle[2]"), "{e}");
    let mut nan = pwm(&names, &|_| 10.0);
    nan.duty_cycle[0] = f64::NAN;
    assert!(map.duties(&nan, before).is_err());
    let mut stranger = pwm(&names, &|_| 10.0);
    stranger.name[4] = "left_wing".into();
    let e = map.duties(&stranger, before).unwrap_err();
    assert!(e.contains("name[4]") && e.contains("left_wing"), "{e}");
    // Only the pair named moves: front_left alone sets the front wheel to its duty.
    let one = PwmSetpoint {
        name: vec!["front_left".into()],
        duty_cycle: vec![-30.0],
        ..Default::default()
    };
    assert_eq!(
        map.duties(&one, [1.0, 2.0, 3.0]).unwrap(),
        [1.0, 2.0, -30.0]
    );
    // A pair is averaged.
    let pair = PwmSetpoint {
        name: vec!["middle_left".into(), "middle_right".into()],
        duty_cycle: vec![10.0, 30.0],
        ..Default::default()
    };
    assert_eq!(map.duties(&pair, [0.0; 3]).unwrap(), [0.0, 20.0, 0.0]);
}

#[test]
fn names_without_a_position_are_refused_naming_the_field_in_both() {
    let names: Vec<String> = (1..=6).map(|i| format!("w{i}")).collect();
    let mut cfg = PlantNodeConfig::new(
        Path::new(ROOT).join("config/courses/soil_and_slope_change.yaml"),
        &RosArgs::default(),
        None,
    )
    .unwrap();
    cfg.wheel_names = names.clone();
    let e = cfg.validate().unwrap_err().to_string();
    assert!(e.contains("--wheel-names[0]") && e.contains("'w1'"), "{e}");
    let rc = ReplayConfig {
        rover: RoverConfig::builtin().unwrap(),
        params: ControllerParams {
            wheel_names: names,
            ..Default::default()
        },
        dt_s: 0.005,
        tick_hz: 20.0,
        wheel_state_hz: 10.0,
        plant_state_hz: 10.0,
        use_recorded_wheel_state: false,
        initial_radius_m: 0.15,
        contact: wheel_reconfig::physics::ContactModel::Tabulated,
    };
    let e = rc.validate().unwrap_err().to_string();
    assert!(e.contains("wheel_names[0]") && e.contains("'w1'"), "{e}");
    // Two positions in one name, and a list without a rear wheel.
    let two = vec!["front_rear".to_string(), "middle".into(), "rear".into()];
    let e = WheelMap::new("wheel_names", &two).unwrap_err().to_string();
    assert!(e.contains("wheel_names[0]"), "{e}");
    let no_rear = vec!["front".to_string(), "middle".into()];
    let e = WheelMap::new("wheel_names", &no_rear)
        .unwrap_err()
        .to_string();
    assert!(e.contains("rear"), "{e}");
    // Any case, any decoration.
    let ok: Vec<String> = ["FrontL", "wheel_MIDDLE_1", "Rear"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    let m = WheelMap::new("wheel_names", &ok).unwrap();
    assert_eq!(m.wheel_of("FrontL"), Some(2));
    assert_eq!(m.wheel_of("Rear"), Some(0));
}

#[test]
fn messages_from_a_known_plant_state_carry_its_values() {
    let rover = RoverConfig::builtin().unwrap();
    let terrain = Terrain::from_spec(
        "flat",
        wheel_reconfig::physics::Soil::builtin("dry_sand").unwrap(),
    )
    .unwrap();
    let setup = Setup {
        radius_m: 0.15,
        width_m: None,
        dt_s: 0.002,
        start: Start::Rest,
        drive: Drive::Duty(30.0),
    };
    let mut plant = Plant::new(rover, terrain, setup).unwrap();
    for _ in 0..500 {
        plant.step().unwrap();
    }
    let names: Vec<String> = wheel_reconfig::msgs::DEFAULT_WHEEL_NAMES
        .iter()
        .map(|s| s.to_string())
        .collect();
    let map = WheelMap::new("wheel_names", &names).unwrap();
    let st = plant.state().clone();
    let ws = map.wheel_state(&st, 7_000_000_123, "base_link");
    assert_eq!(ws.header.stamp.sec, 7);
    assert_eq!(ws.header.stamp.nanosec, 123);
    assert_eq!(ws.header.frame_id, "base_link");
    assert_eq!(ws.name, names);
    // front_left, middle_left, rear_left, front_right, …: plant wheels 2, 1, 0, 2, 1, 0.
    for (i, k) in [2usize, 1, 0, 2, 1, 0].into_iter().enumerate() {
        assert_eq!(ws.angular_velocity_rad_s[i], st.wheels[k].omega_rad_s);
        assert_eq!(ws.motor_current_a[i], st.wheels[k].motor.current_a);
        assert_eq!(ws.duty_cycle[i], 30.0);
        assert_eq!(ws.radius_m[i], 0.15);
        assert_eq!(ws.width_m[i], st.width_m);
        assert_eq!(ws.actuator_status[i], WheelState::IDLE);
    }
    let ps = plant_state(&plant, &|x| 0.01 * x, 5, "map");
    assert_eq!(ps.wheel_name, ["rear", "middle", "front"]);
    assert_eq!(ps.time_s, plant.time_s());
    assert_eq!(ps.pivot_b_x_m, st.pivot_b_m[0]);
    assert_eq!(ps.cg_y_m, st.cg_m[1]);
    assert_eq!(ps.radius_m, 0.15);
    for k in 0..3 {
        assert_eq!(ps.wheel_x_m[k], st.wheels[k].centre_m[0]);
        assert_eq!(ps.ground_y_m[k], 0.01 * st.wheels[k].centre_m[0]);
        assert_eq!(ps.slip[k], st.wheels[k].slip);
        assert_eq!(ps.normal_force_n[k], st.wheels[k].normal_force_n);
    }
    // Rear behind front (x increases forward).
    assert!(ps.wheel_x_m[0] < ps.wheel_x_m[2]);
    assert_eq!(ps.energy_j, plant.metrics().energy_j);
    assert_eq!(ps.actuator_status, WheelState::IDLE);
    // One status mapping, the messages' codes.
    assert_eq!(status_code(ActuatorStatus::Idle), 0);
    assert_eq!(status_code(ActuatorStatus::Moving), 1);
    assert_eq!(status_code(ActuatorStatus::Fault), 2);
    plant.set_actuator_fault(true);
    plant.step().unwrap();
    let ws = map.wheel_state(plant.state(), 0, "base_link");
    assert!(ws.actuator_status.iter().all(|s| *s == WheelState::FAULT));
    assert_eq!(
        plant_state(&plant, &|_| 0.0, 0, "map").actuator_status,
        WheelState::FAULT
    );
}
