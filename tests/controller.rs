//! Controller behaviour: debounce, confidence, actuator busy/fault, stale inputs,
//! feed-forward against the motor law derived here, PI trim, determinism, on-demand requests.

mod common;

use std::sync::Arc;

use wheel_reconfig::control::{
    Controller, ControllerParams, Request, SimOutcome, StaleAction, Step,
};
use wheel_reconfig::msgs::{SoilParameters, TerrainClass, WheelReconfig, WheelState};
use wheel_reconfig::physics::contact::rigid_equilibrium;
use wheel_reconfig::physics::{MotorLaw, Soil, Wheel};
use wheel_reconfig::table::{Cell, TerrainKind};

const MS: u64 = 1_000_000;

fn params() -> ControllerParams {
    ControllerParams {
        dwell_time_s: 1.0,
        confidence_threshold: 0.6,
        terrain_timeout_s: 2.0,
        wheel_state_timeout_s: 0.5,
        retry_s: 3.0,
        ..ControllerParams::default()
    }
}

fn ctl(p: ControllerParams) -> Controller {
    Controller::new(p, Arc::new(common::table()), 0).unwrap()
}

fn terrain(soil: &str, slope: f64, conf: f32) -> TerrainClass {
    TerrainClass {
        soil: soil.into(),
        confidence: conf,
        slope_deg: slope,
        ..TerrainClass::default()
    }
}

fn wheels(radius: f64, omega: f64, status: [u8; 6]) -> WheelState {
    let names = wheel_reconfig::msgs::DEFAULT_WHEEL_NAMES;
    WheelState {
        name: names.iter().map(|s| s.to_string()).collect(),
        radius_m: vec![radius; 6],
        width_m: vec![0.35 - radius; 6],
        angular_velocity_rad_s: vec![omega; 6],
        motor_current_a: vec![1.0; 6],
        duty_cycle: vec![10.0; 6],
        actuator_status: status.to_vec(),
        ..WheelState::default()
    }
}

const IDLE: [u8; 6] = [0; 6];

/// Feeds terrain every 100 ms from `t0` for `n` messages; returns the reconfigs.
fn feed(c: &mut Controller, t0: u64, n: u64, msg: &TerrainClass) -> Vec<(u64, WheelReconfig)> {
    (0..n)
        .filter_map(|i| {
            let t = t0 + i * 100 * MS;
            c.on_terrain(t, msg).reconfig.map(|r| (t, r))
        })
        .collect()
}

#[test]
fn flicker_below_dwell_does_not_reconfigure() {
    let mut c = ctl(params());
    let first = feed(&mut c, 0, 5, &terrain("dry_sand", 0.0, 0.9));
    assert_eq!(first.len(), 1, "the first decision is commanded at once");
    assert!((first[0].1.radius_m[0] - 0.13).abs() < 1e-12);
    // 20° for 0.5 s (< 1 s dwell), then flat again: nothing new.
    let flick = feed(&mut c, 500 * MS, 5, &terrain("dry_sand", 20.0, 0.9));
    let back = feed(&mut c, 1000 * MS, 20, &terrain("dry_sand", 0.0, 0.9));
    assert!(flick.is_empty() && back.is_empty(), "{flick:?} {back:?}");
    assert_eq!(c.stats().reconfigurations, 1);
}

#[test]
fn sustained_change_reconfigures_after_dwell() {
    let mut c = ctl(params());
    feed(&mut c, 0, 1, &terrain("dry_sand", 0.0, 0.9));
    let out = feed(&mut c, 100 * MS, 20, &terrain("dry_sand", 20.0, 0.9));
    assert_eq!(out.len(), 1, "{out:?}");
    let (t, r) = &out[0];
    // Proposal started at 100 ms; the dwell of 1 s ends at 1100 ms.
    assert_eq!(*t, 1100 * MS);
    assert_eq!(r.source, WheelReconfig::TABLE);
    assert_eq!(r.terrain_key, "dry_sand/slope:20");
    assert!(r.radius_m.iter().all(|x| (x - 0.17).abs() < 1e-12));
    assert!(r.width_m.iter().all(|x| (x - 0.18).abs() < 1e-12));
    assert!((r.expected_slip - 0.30).abs() < 1e-12);
    assert_eq!(r.name.len(), 6);
}

#[test]
fn low_confidence_is_ignored() {
    let mut c = ctl(params());
    feed(&mut c, 0, 1, &terrain("dry_sand", 0.0, 0.9));
    let out = feed(&mut c, 100 * MS, 30, &terrain("dry_sand", 20.0, 0.5));
    assert!(out.is_empty());
    assert_eq!(c.stats().terrain_low_confidence, 30);
    assert_eq!(c.current().unwrap().candidate.radius_m, 0.13);
}

#[test]
fn moving_actuator_suppresses_repeats_but_not_a_new_target() {
    let mut c = ctl(params());
    feed(&mut c, 0, 1, &terrain("dry_sand", 20.0, 0.9)); // commands 0.17
    let moving = [1u8; 6];
    let mut repeats = 0;
    for i in 1..100 {
        let t = i * 100 * MS; // 10 s, well past retry_s = 3 s
        repeats += c
            .on_wheel_state(t, &wheels(0.14, 1.0, moving))
            .reconfig
            .is_some() as u32;
        repeats += c
            .on_terrain(t, &terrain("dry_sand", 20.0, 0.9))
            .reconfig
            .is_some() as u32;
    }
    assert_eq!(repeats, 0);
    // Idle but not at the target after retry_s: re-sent exactly once per retry period.
    let resent = c.on_wheel_state(10_000 * MS, &wheels(0.14, 1.0, IDLE));
    let r = resent.reconfig.expect("re-send when idle and off target");
    assert!(r.reason.contains("re-sent"), "{}", r.reason);
    assert!(c
        .on_wheel_state(10_100 * MS, &wheels(0.14, 1.0, IDLE))
        .reconfig
        .is_none());
    // A changed target is commanded even while moving.
    let mut changed = Vec::new();
    for i in 0..15 {
        let t = 10_200 * MS + i * 100 * MS;
        c.on_wheel_state(t, &wheels(0.15, 1.0, moving));
        changed.extend(c.on_terrain(t, &terrain("dry_sand", 0.0, 0.9)).reconfig);
    }
    assert_eq!(changed.len(), 1);
    assert!((changed[0].radius_m[0] - 0.13).abs() < 1e-12);
}

#[test]
fn fault_holds_and_says_so() {
    let mut c = ctl(params());
    feed(&mut c, 0, 1, &terrain("dry_sand", 0.0, 0.9));
    let mut st = [0u8; 6];
    st[1] = WheelState::FAULT;
    let hold = c
        .on_wheel_state(100 * MS, &wheels(0.135, 0.5, st))
        .reconfig
        .unwrap();
    assert_eq!(hold.source, WheelReconfig::HOLD);
    assert!(
        hold.reason.contains("FAULT") && hold.reason.contains("middle_left"),
        "{}",
        hold.reason
    );
    assert!(
        hold.radius_m.iter().all(|r| (r - 0.135).abs() < 1e-12),
        "holds where the wheels are"
    );
    let mut during = Vec::new();
    for i in 2..40 {
        let t = i * 100 * MS;
        during.extend(c.on_wheel_state(t, &wheels(0.135, 0.5, st)).reconfig);
        during.extend(c.on_terrain(t, &terrain("dry_sand", 20.0, 0.9)).reconfig);
    }
    assert!(during.is_empty(), "{during:?}");
    assert_eq!(c.last_decision().unwrap().source, WheelReconfig::HOLD);
    // Fault cleared: the pending decision (held well past its dwell) goes out.
    let after = c
        .on_wheel_state(4_000 * MS, &wheels(0.135, 0.5, IDLE))
        .reconfig
        .unwrap();
    assert_eq!(after.source, WheelReconfig::TABLE);
    assert!((after.radius_m[0] - 0.17).abs() < 1e-12);
}

fn run_stale(action: StaleAction) -> (Vec<(u64, Step)>, Controller) {
    let mut c = ctl(ControllerParams {
        stale_action: action,
        pi: wheel_reconfig::control::PiParams {
            enabled: false,
            ..Default::default()
        },
        ..params()
    });
    let mut out = Vec::new();
    for i in 0..60 {
        let t = i * 100 * MS;
        if t <= 1000 * MS {
            c.on_terrain(t, &terrain("dry_sand", 0.0, 0.9));
        }
        c.on_wheel_state(t, &wheels(0.13, 1.0, IDLE));
        out.push((t, c.tick(t)));
    }
    (out, c)
}

#[test]
fn stale_terrain_stops_at_the_timeout() {
    let (out, _) = run_stale(StaleAction::Stop);
    // Last terrain at 1.0 s, timeout 2.0 s: stale from 3.0 s on.
    for (t, s) in &out {
        let duty = &s.pwm.as_ref().unwrap().duty_cycle;
        if *t < 3000 * MS {
            assert!(duty.iter().all(|d| *d > 0.0), "t = {t}: {duty:?}");
            assert!(s.reconfig.is_none());
        } else {
            assert!(duty.iter().all(|d| *d == 0.0), "t = {t}: {duty:?}");
        }
    }
    let at = out.iter().find(|(t, _)| *t == 3000 * MS).unwrap();
    let r = at.1.reconfig.as_ref().expect("stale is reported once");
    assert_eq!(r.source, WheelReconfig::HOLD);
    assert!(r.reason.contains("terrain_class stale"), "{}", r.reason);
    assert_eq!(out.iter().filter(|(_, s)| s.reconfig.is_some()).count(), 1);
}

#[test]
fn stale_terrain_with_hold_keeps_driving() {
    let (out, _) = run_stale(StaleAction::Hold);
    let last = out.last().unwrap();
    assert!(last
        .1
        .pwm
        .as_ref()
        .unwrap()
        .duty_cycle
        .iter()
        .all(|d| *d > 0.0));
    assert!(out
        .iter()
        .any(|(t, s)| *t == 3000 * MS && s.reconfig.is_some()));
}

/// The thesis law (4.27) solved for δ here, independently of `Motor::duty_for`:
/// τ = τs − τs·ω·100/(ωn·δ)  ⇒  δ = 100·τs·ω / (ωn·(τs − τ)).
fn thesis_duty(ts: f64, wn_rpm: f64, tau: f64, omega: f64) -> f64 {
    let wn = wn_rpm * std::f64::consts::PI / 30.0;
    100.0 * ts * omega / (wn * (ts - tau))
}

#[test]
fn feed_forward_is_the_motor_inverse_of_the_expected_torque() {
    for law in [MotorLaw::Thesis, MotorLaw::Armature] {
        let mut p = params();
        p.pi.enabled = false;
        p.motor.law = law;
        p.target_speed_m_s = 0.08;
        p.wheel_load_n = 120.0;
        let mut c = ctl(p.clone());
        c.on_terrain(0, &terrain("dry_sand", 20.0, 0.9));
        c.on_wheel_state(0, &wheels(0.17, 0.0, IDLE));
        let duty = c.tick(0).pwm.unwrap().duty_cycle;
        // Expected: r = 0.17, b = 0.18, s = 0.30 (table), load W cos 20°.
        let (r, b, s) = (0.17, 0.18, 0.30);
        let soil = Soil::builtin("dry_sand").unwrap();
        let eq = rigid_equilibrium(
            &soil,
            &Wheel::new(r, b).unwrap(),
            120.0 * 20f64.to_radians().cos(),
            s,
        )
        .unwrap();
        let tau = eq.forces.torque_nm;
        assert!(tau > 0.0 && tau < 30.0, "torque {tau}");
        let omega = 0.08 / (r * (1.0 - s)); // slip (4.1): s = 1 − v/(rω)
        let want = match law {
            MotorLaw::Thesis => thesis_duty(30.0, 50.0, tau, omega),
            MotorLaw::Armature => {
                100.0 * (tau / 30.0 + omega / (50.0 * std::f64::consts::PI / 30.0))
            }
        };
        for d in duty {
            assert!((d - want).abs() < 1e-9, "{law:?}: duty {d} vs {want}");
        }
    }
}

/// Quasi-static wheel for the PI tests: the speed at which the motor torque at `duty`
/// equals the load (bisection on the motor's own torque–speed line).
fn settle(c: &Controller, duty: f64, load: f64) -> f64 {
    let m = &c.params().motor;
    let (mut lo, mut hi) = (-1.0, 20.0);
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if m.torque(duty, mid) > load {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

fn spin(c: &mut Controller, omega: &mut f64, load: f64, t0: u64, steps: u64) -> f64 {
    let mut duty = 0.0;
    for i in 0..steps {
        let t = t0 + i * 10 * MS;
        c.on_wheel_state(t, &wheels(0.17, *omega, IDLE));
        c.on_terrain(t, &terrain("dry_sand", 20.0, 0.9));
        duty = c.tick(t).pwm.unwrap().duty_cycle[0];
        *omega = settle(c, duty, load);
    }
    duty
}

#[test]
fn pi_trim_reduces_a_steady_speed_error() {
    let run = |pi: bool| {
        let mut p = params();
        p.pi.enabled = pi;
        let mut c = ctl(p);
        c.on_terrain(0, &terrain("dry_sand", 20.0, 0.9));
        let target = c.current().unwrap().omega_rad_s;
        let expected_tau = c.current().unwrap().torque_nm;
        let mut omega = target;
        // The real load is 3 N·m more than the model expects.
        spin(&mut c, &mut omega, expected_tau + 3.0, 0, 3000);
        (target - omega).abs()
    };
    let (open, closed) = (run(false), run(true));
    assert!(
        open > 0.05,
        "feed-forward alone leaves an error ({open} rad/s)"
    );
    assert!(
        closed < 0.1 * open,
        "PI: {closed} vs feed-forward only {open}"
    );
}

#[test]
fn pi_trim_saturates_without_windup() {
    let mut p = params();
    p.pi.trim_limit_pct = 10.0;
    let mut c = ctl(p);
    c.on_terrain(0, &terrain("dry_sand", 20.0, 0.9));
    let target = c.current().unwrap().omega_rad_s;
    let ff = c
        .params()
        .motor
        .duty_for(c.current().unwrap().torque_nm, target);
    // Blocked wheel (ω = 0) for 20 s: the error never goes away.
    let mut duty = 0.0;
    for i in 0..2000 {
        let t = i * 10 * MS;
        c.on_wheel_state(t, &wheels(0.17, 0.0, IDLE));
        c.on_terrain(t, &terrain("dry_sand", 20.0, 0.9));
        duty = c.tick(t).pwm.unwrap().duty_cycle[0];
    }
    let integral = c.pi_state(0).unwrap().integral_pct();
    let unbounded = c.params().pi.ki * target * 20.0;
    assert!(
        unbounded > 10.0 * 10.0,
        "the test would wind up without protection"
    );
    assert!(integral <= 10.0 + 1e-12, "integral {integral}");
    assert!(
        (duty - (ff + 10.0).min(100.0)).abs() < 1e-9,
        "{duty} vs {ff} + 10"
    );
    // Release: wheel overspeeds; the trim leaves saturation on the next step.
    let t = 20_000 * MS;
    c.on_wheel_state(t, &wheels(0.17, target * 1.5, IDLE));
    c.on_terrain(t, &terrain("dry_sand", 20.0, 0.9));
    let d = c.tick(t).pwm.unwrap().duty_cycle[0];
    assert!(d < ff + 10.0, "recovers at once: {d}");
}

fn far_soil() -> SoilParameters {
    SoilParameters {
        n: 0.5,
        kc: 50_000.0,
        kphi: 9.0e6,
        cohesion_pa: 12_000.0,
        friction_angle_deg: 10.0,
        shear_modulus_m: 0.05,
        unit_weight_n_m3: 15_000.0,
        ..SoilParameters::default()
    }
}

fn script(c: &mut Controller) -> Vec<Step> {
    let mut out = Vec::new();
    let mut unknown = terrain("", 5.0, 0.9);
    unknown.has_soil_parameters = true;
    unknown.soil_parameters = far_soil();
    for i in 0..80u64 {
        let t = i * 50 * MS;
        let m = match i % 17 {
            0..=5 => terrain("dry_sand", 0.0, 0.9),
            6 => terrain("dry_sand", 20.0, 0.4),
            7..=12 => terrain("sandy_loam", 12.0, 0.8),
            _ => unknown.clone(),
        };
        out.push(c.on_terrain(t, &m));
        out.push(c.on_wheel_state(t, &wheels(0.15, 0.7 + (i % 3) as f64 * 0.1, IDLE)));
        let req = out.iter().rev().find_map(|s| s.requests.first().cloned());
        if let (Some(Request::Simulate { key, terrain, .. }), true) = (req, i % 20 == 19) {
            let g = common::grid();
            let cell = Cell::new(
                "x",
                terrain,
                common::metrics_for(1, 0.2),
                &g,
                &common::candidates(),
            )
            .unwrap();
            out.push(c.on_simulated(t, &key, SimOutcome::Done(cell)));
        }
        out.push(c.tick(t));
    }
    out
}

#[test]
fn identical_inputs_give_identical_outputs() {
    let a = script(&mut ctl(params()));
    let b = script(&mut ctl(params()));
    assert_eq!(a, b);
    assert!(a.iter().filter(|s| s.reconfig.is_some()).count() >= 2);
}

#[test]
fn miss_requests_simulation_holds_then_uses_the_result_or_falls_back() {
    let mut c = ctl(params());
    feed(&mut c, 0, 1, &terrain("dry_sand", 0.0, 0.9));
    let mut m = terrain("", 5.0, 0.9);
    m.has_soil_parameters = true;
    m.soil_parameters = far_soil();
    let s = c.on_terrain(100 * MS, &m);
    let Some(Request::Simulate {
        key,
        terrain: t,
        soil,
    }) = s.requests.first().cloned()
    else {
        panic!("expected a simulation request: {s:?}");
    };
    assert_eq!(t, TerrainKind::Slope { slope_deg: 5.0 });
    assert_eq!(soil.kphi, 9.0e6);
    let hold = s.reconfig.unwrap();
    assert_eq!(hold.source, WheelReconfig::HOLD);
    assert!(
        (hold.radius_m[0] - 0.13).abs() < 1e-12,
        "holds the current configuration"
    );
    // While pending: no second request, nothing new.
    let again = c.on_terrain(200 * MS, &m);
    assert!(again.requests.is_empty() && again.reconfig.is_none());
    // The result: candidate 2 wins, source SIMULATED (dwell from the first message).
    let g = common::grid();
    let cell = Cell::new(
        &soil.name,
        t,
        common::metrics_for(2, 0.25),
        &g,
        &common::candidates(),
    )
    .unwrap();
    c.on_simulated(300 * MS, &key, SimOutcome::Done(cell));
    let out = feed(&mut c, 400 * MS, 15, &m);
    assert_eq!(out.len(), 1, "{out:?}");
    assert_eq!(out[0].1.source, WheelReconfig::SIMULATED);
    assert!((out[0].1.radius_m[0] - 0.17).abs() < 1e-12);
    assert_eq!(c.cached(), 1);
    // Another unknown terrain whose simulation times out: fallback to the nearest entry.
    let mut m2 = m.clone();
    m2.slope_deg = 12.0;
    let s2 = c.on_terrain(2_000 * MS, &m2);
    let Some(Request::Simulate { key: k2, .. }) = s2.requests.first().cloned() else {
        panic!("expected a request");
    };
    c.on_simulated(2_100 * MS, &k2, SimOutcome::TimedOut);
    let out = feed(&mut c, 2_200 * MS, 15, &m2);
    let fb = &out.last().unwrap().1;
    assert_eq!(fb.source, WheelReconfig::FALLBACK, "{}", fb.reason);
    assert!(
        fb.reason.contains("fallback") && fb.reason.contains("time"),
        "{}",
        fb.reason
    );
    // The nearest grid slope to 12° is 10°, whose winner is 0.15 m.
    let tab = common::table();
    assert!(fb.terrain_key.ends_with("/slope:10"), "{}", fb.terrain_key);
    assert!((fb.radius_m[0] - 0.15).abs() < 1e-12);
    assert!(tab
        .soils
        .iter()
        .any(|s| fb.terrain_key.starts_with(&s.name)));
}

#[test]
fn bad_messages_are_rejected_naming_the_field() {
    let mut c = ctl(params());
    let r = c
        .on_terrain(0, &terrain("dry_sand", f64::NAN, 0.9))
        .rejected
        .unwrap();
    assert!(r.reason.contains("TerrainClass.slope_deg"), "{}", r.reason);
    let r = c
        .on_terrain(0, &terrain("gravel", 0.0, 0.9))
        .rejected
        .unwrap();
    assert!(r.reason.contains("gravel"), "{}", r.reason);
    let mut w = wheels(0.15, 1.0, IDLE);
    w.radius_m.pop();
    let r = c.on_wheel_state(0, &w).rejected.unwrap();
    assert!(
        r.reason.contains("WheelState.radius_m length"),
        "{}",
        r.reason
    );
    let mut w = wheels(0.15, 1.0, IDLE);
    w.name[3] = "spare".into();
    let r = c.on_wheel_state(0, &w).rejected.unwrap();
    assert!(r.reason.contains("spare"), "{}", r.reason);
    assert_eq!(c.stats().terrain_rejected, 2);
    assert_eq!(c.stats().wheel_state_rejected, 2);
    assert!(c.current().is_none());
    // Good input still works afterwards.
    assert!(c
        .on_terrain(0, &terrain("dry_sand", 0.0, 0.9))
        .reconfig
        .is_some());
}

#[test]
fn stale_wheel_state_stops_at_its_timeout() {
    let mut c = ctl(ControllerParams {
        wheel_state_timeout_s: 0.5,
        ..params()
    });
    let mut first_stop = None;
    for i in 0..30u64 {
        let t = i * 100 * MS;
        c.on_terrain(t, &terrain("dry_sand", 0.0, 0.9));
        if t <= 1000 * MS {
            c.on_wheel_state(t, &wheels(0.13, 0.5, IDLE));
        }
        let s = c.tick(t);
        let zero = s.pwm.unwrap().duty_cycle.iter().all(|d| *d == 0.0);
        if zero && first_stop.is_none() && t > 0 {
            first_stop = Some(t);
            let r = s.reconfig.expect("reported");
            assert!(r.reason.contains("wheel_state stale"), "{}", r.reason);
        }
    }
    // Last wheel state at 1.0 s, timeout 0.5 s.
    assert_eq!(first_stop, Some(1500 * MS));
}

/// A simulated cell in which every candidate gets stuck: the controller holds and does not
/// ask for the same simulation again (it would loop otherwise).
#[test]
fn all_stuck_simulation_holds_without_asking_again() {
    let mut c = ctl(params());
    feed(&mut c, 0, 1, &terrain("dry_sand", 0.0, 0.9));
    let mut m = terrain("", 5.0, 0.9);
    m.has_soil_parameters = true;
    m.soil_parameters = far_soil();
    let s = c.on_terrain(100 * MS, &m);
    let Some(Request::Simulate {
        key,
        terrain: t,
        soil,
    }) = s.requests.first().cloned()
    else {
        panic!("expected a simulation request: {s:?}");
    };
    let mut metrics = common::metrics_for(1, 0.9);
    for x in &mut metrics {
        x.stuck = true;
    }
    let cell = Cell::new(
        &soil.name,
        t,
        metrics,
        &common::grid(),
        &common::candidates(),
    )
    .unwrap();
    assert!(cell.winner.is_none());
    let after = c.on_simulated(300 * MS, &key, SimOutcome::Done(cell));
    assert!(after.requests.is_empty(), "{after:?}");
    let mut requests = 0;
    for i in 0..20u64 {
        let step = c.on_terrain((400 + 100 * i) * MS, &m);
        requests += step.requests.len();
        if let Some(r) = step.reconfig {
            assert_eq!(r.source, WheelReconfig::HOLD);
            assert!(r.reason.contains("stuck"), "{}", r.reason);
        }
    }
    assert_eq!(requests, 0);
    assert_eq!(c.stats().simulations_requested, 1);
    // The wheels stay as they were (the dry-sand flat winner of the test table).
    assert_eq!(c.current().map(|t| t.candidate.radius_m), Some(0.13));
}

/// Index of the candidate with the highest Σ w·G, G = 100·(1 − (m − m₀)/m₀) with m₀ the
/// floored minimum over all candidates (all stuck): written here from the thesis's rule.
fn least_bad_by_hand(cell: &Cell, w: &wheel_reconfig::table::Weights) -> usize {
    let m = &cell.metrics;
    let min = |f: &dyn Fn(usize) -> f64, floor: f64| {
        (0..m.len()).map(f).fold(f64::INFINITY, f64::min).max(floor)
    };
    let s0 = min(&|i| m[i].slip, w.slip_floor);
    let e0 = min(&|i| m[i].egp_pa, w.egp_floor_pa);
    let p0 = min(&|i| m[i].power_w, w.power_floor_w);
    let g = |v: f64, m0: f64| 100.0 * (1.0 - (v - m0) / m0);
    let total = |i: usize| {
        w.slip * g(m[i].slip, s0) + w.egp * g(m[i].egp_pa, e0) + w.power * g(m[i].power_w, p0)
    };
    (0..m.len())
        .max_by(|a, b| total(*a).total_cmp(&total(*b)))
        .unwrap()
}

/// Sandy loam and clay at 20° in the shipped table: every candidate is stuck. The cell keeps
/// its least-bad candidate, and the controller holds naming it (a HOLD decision, which the
/// node reports as WARN on /diagnostics).
#[test]
fn beyond_reach_cell_holds_naming_the_least_bad_candidate() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/config/lookup_table.yaml");
    let table = wheel_reconfig::table::Table::load(std::path::Path::new(path), None).unwrap();
    for soil in ["sandy_loam", "clayey_soil"] {
        let key = format!("{soil}/slope:20");
        let cell = table.cells.iter().find(|c| c.key() == key).unwrap();
        assert!(cell.metrics.iter().all(|m| m.stuck), "{key}");
        assert!(cell.beyond_reach && cell.winner_radius_m.is_none());
        let want = table.candidates[least_bad_by_hand(cell, &table.grid.weights)].radius_m;
        assert_eq!(cell.least_bad_radius_m, Some(want), "{key}");

        let table = Arc::new(table.clone());
        let mut c = Controller::new(params(), table, 0).unwrap();
        c.on_wheel_state(0, &wheels(0.15, 1.0, IDLE));
        let holds = feed(&mut c, 0, 20, &terrain(soil, 20.0, 0.9));
        let (_, r) = holds.first().expect("a HOLD command");
        assert_eq!(r.source, WheelReconfig::HOLD);
        assert_eq!(r.radius_m, vec![0.15; 6], "the wheels stay where they are");
        let note = format!("least bad r = {want:.3} m");
        assert!(
            r.reason.contains(&note) && r.reason.contains("beyond reach"),
            "{}",
            r.reason
        );
        let d = c.last_decision().unwrap();
        assert_eq!(d.source, WheelReconfig::HOLD);
        assert_eq!(d.reason, r.reason);
    }
}

/// One rule for estimated soils: φ = 70° (over the 60° the soil model accepts) is refused by
/// the message check, hence by the controller, and by the replay ground; a valid estimate is
/// the same soil for the controller's table resolution and for the replay ground.
#[test]
fn soil_estimates_follow_one_rule_everywhere() {
    use wheel_reconfig::msgs::Validate;
    let table = common::table();
    let mut m = terrain("site_x", 5.0, 0.9);
    m.has_soil_parameters = true;
    m.soil_parameters = far_soil();
    m.soil_parameters.friction_angle_deg = 70.0;
    let check = m.validate().unwrap_err().to_string();
    assert!(check.contains("friction_angle_deg"), "{check}");
    let mut c = ctl(params());
    let r = c
        .on_terrain(0, &m)
        .rejected
        .expect("the controller refuses it");
    assert_eq!(r.reason, check);
    let direct = Soil::from_estimate("site_x", &m.soil_parameters.estimate())
        .unwrap_err()
        .to_string();
    let rule = "friction_angle_deg = 70: must be a finite number from 0 to 60";
    assert!(
        check.ends_with(rule) && direct.ends_with(rule),
        "{check} / {direct}"
    );
    assert!(table
        .resolve_soil("site_x", Some(&m.soil_parameters.estimate()))
        .is_err());
    assert!(wheel_reconfig::replay::ground_soil(&m, &table).is_none());

    m.soil_parameters.friction_angle_deg = 31.0;
    m.validate().unwrap();
    let ground = wheel_reconfig::replay::ground_soil(&m, &table).unwrap();
    let decided = table
        .resolve_soil("site_x", Some(&m.soil_parameters.estimate()))
        .unwrap();
    assert_eq!(
        ground, decided,
        "far from every table soil: the estimate itself"
    );
    let p = &m.soil_parameters;
    assert_eq!(
        [
            ground.n,
            ground.kc,
            ground.kphi,
            ground.cohesion_pa,
            ground.friction_angle_deg
        ],
        [p.n, p.kc, p.kphi, p.cohesion_pa, 31.0]
    );
}
