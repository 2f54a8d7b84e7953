//! The plant on slopes: a parked rover holds, a start on a slope is in static equilibrium,
//! a wheel spinning against a slide builds shear so the slide settles, sliding back is stuck,
//! and the bogie stops at its mechanical limit. Checked against equilibrium and the shared
//! stuck rule's definition, not against the code's own numbers.

use wheel_reconfig::physics::contact::ContactAngles;
use wheel_reconfig::physics::motor::MotorOutput;
use wheel_reconfig::physics::Soil;
use wheel_reconfig::plant::{
    run, Drive, Plant, PlantState, RoverConfig, Setup, Start, StuckDetector, Terrain, WheelState,
};

const G: f64 = 3.711;
/// 10° ramp under the rover (x from −5 to 20 m).
const RAMP_10: &str = "points:-5,-0.8816;20,3.5265";
/// 21° ramp under the rover.
const RAMP_21: &str = "points:-5,-1.91932;60,23.031842";

fn plant(soil: &str, terrain: &str, duty: f64, start: Start, dt: f64) -> Plant {
    let t = Terrain::from_spec(terrain, Soil::builtin(soil).unwrap()).unwrap();
    let setup = Setup {
        dt_s: dt,
        start,
        drive: Drive::Duty(duty),
        ..Setup::default()
    };
    Plant::new(RoverConfig::builtin().unwrap(), t, setup).unwrap()
}

fn cross(a: [f64; 2], b: [f64; 2]) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}

/// Residuals of the static equilibrium of the whole rover (forces, moment about B) and of the
/// bogie alone (moment about B), from the wheel forces at the centres, the soil torques the
/// braked motors pass to the bodies and gravity at the centres of mass. Relative to the
/// weight (and weight × rear wheel base for moments).
fn equilibrium_residuals(p: &Plant, st: &PlantState) -> [f64; 4] {
    let mm = p.mass_model();
    let w = mm.total_kg * G;
    let b = st.pivot_b_m;
    let rel = |v: [f64; 2]| [v[0] - b[0], v[1] - b[1]];
    let (mut fx, mut fy, mut m_all) = (0.0, 0.0, 0.0);
    for wh in &st.wheels {
        fx += wh.force_world_n[0];
        fy += wh.force_world_n[1];
        m_all += cross(rel(wh.centre_m), wh.force_world_n) + wh.soil_torque_nm;
    }
    m_all += cross(rel(st.cg_m), [0.0, -w]);
    // Bogie: wheels 1 and 2 and its own centre of mass (nominal offset rotated by its angle).
    let phi = (st.pitch_deg + st.bogie_deg).to_radians();
    let off = [
        mm.bogie.cg_m[0] - mm.bogie_pivot_m[0],
        mm.bogie.cg_m[1] - mm.bogie_pivot_m[1],
    ];
    let cg_b = [
        off[0] * phi.cos() - off[1] * phi.sin(),
        off[0] * phi.sin() + off[1] * phi.cos(),
    ];
    let mut m_bogie = cross(cg_b, [0.0, -mm.bogie.mass_kg * G]);
    for wh in &st.wheels[..2] {
        m_bogie += cross(rel(wh.centre_m), wh.force_world_n) + wh.soil_torque_nm;
    }
    let arm = 0.45;
    [
        fx.abs() / w,
        (fy - w).abs() / w,
        m_all.abs() / (w * arm),
        m_bogie.abs() / (w * arm),
    ]
}

/// Defect: with shear fading out below the rest speed there was no static friction, and a
/// parked rover crept down a 10° ramp (−19 mm in 10 s at 1 ms, −91 mm at 5 ms).
#[test]
fn a_parked_rover_holds_on_a_ten_degree_ramp_at_both_steps() {
    for dt in [0.001, 0.005] {
        let mut p = plant("dry_sand", RAMP_10, 0.0, Start::Rest, dt);
        let r = run(&mut p, 10.0, None).unwrap();
        assert!(
            r.metrics.distance_m.abs() < 1e-3,
            "dt {dt}: moved {} m",
            r.metrics.distance_m
        );
        for (k, e) in equilibrium_residuals(&p, p.state()).iter().enumerate() {
            assert!(*e < 5e-3, "dt {dt}: equilibrium residual {k} = {e}");
        }
    }
}

/// Defect: the start pose put the wheel centres a radius above the ground vertically, 11 mm
/// into a 21° slope, so the wheels carried 1133/1051/1070 N at t = 0 against a static load of
/// about 71 N. Now the rover settles before t = 0: the wheel forces balance gravity as a
/// rocker-bogie in static equilibrium, and each normal load is of the static order.
#[test]
fn a_start_on_a_slope_is_in_static_equilibrium() {
    let p = plant("sandy_loam", RAMP_21, 10.0, Start::Rest, 0.005);
    let st = p.state();
    for (k, e) in equilibrium_residuals(&p, st).iter().enumerate() {
        assert!(*e < 5e-3, "equilibrium residual {k} = {e}");
    }
    let w = p.mass_model().total_kg * G;
    let normal: f64 = st.wheels.iter().map(|w| w.normal_force_n).sum();
    // Along the slope's normal the wheels carry W cos 21°; no wheel carries more than W.
    assert!(
        (normal - w * 21f64.to_radians().cos()).abs() < 0.01 * w,
        "{normal}"
    );
    assert!(st
        .wheels
        .iter()
        .all(|x| x.normal_force_n < w && x.sinkage_m < 0.005));
    assert!(st.wheels.iter().all(|x| x.velocity_mps == [0.0, 0.0]));
}

/// Defect: slip was clamped at 1, so a wheel spinning forward while the rover slid back built
/// no more shear and the rover ran away (−4.65 m in 15 s, tipped over at 16.7 s). With slip
/// above 1 the pull exceeds the grade resistance and the slide settles at a steady speed,
/// where the soil's pull along the slope balances the weight's component (no acceleration).
#[test]
fn a_slide_back_settles_at_a_slow_steady_speed() {
    let mut p = plant("sandy_loam", RAMP_21, 50.0, Start::Moving, 0.005);
    let r = run(&mut p, 15.0, Some(1.0)).unwrap();
    let x = |t: usize| r.trace[t].pivot_b_m[0];
    let (v1, v2) = ((x(13) - x(11)) / 2.0, (x(15) - x(13)) / 2.0);
    assert!(v2 < 0.0 && v2 > -0.05, "late speed {v2} m/s");
    assert!(
        (v1 - v2).abs() < 0.02 * v2.abs(),
        "not steady: {v1} then {v2}"
    );
    let st = p.state();
    assert!(
        st.wheels.iter().all(|w| w.slip > 1.0),
        "{:?}",
        st.wheels.map(|w| w.slip)
    );
    let weight = p.mass_model().total_kg * G;
    let pull: f64 = st.wheels.iter().map(|w| w.drawbar_pull_n).sum();
    let need = weight * 21f64.to_radians().sin();
    assert!((pull - need).abs() < 0.02 * need, "pull {pull} vs {need}");
    assert!(r.metrics.stuck);
}

/// Defect: sliding back down the ramp at mean slip −0.99 was "not stuck" (the plant only
/// looked at the distance, in either direction).
#[test]
fn sliding_back_against_the_drive_is_stuck() {
    let mut p = plant("sandy_loam", RAMP_21, 10.0, Start::Rest, 0.005);
    let r = run(&mut p, 8.0, None).unwrap();
    assert!(r.metrics.distance_m < -0.005, "{}", r.metrics.distance_m);
    assert!(r.metrics.stuck);
    let mut p = plant("dry_sand", "flat", 50.0, Start::Rest, 0.005);
    assert!(!run(&mut p, 8.0, None).unwrap().metrics.stuck);
}

fn wheel(slip: f64, in_contact: bool) -> WheelState {
    WheelState {
        centre_m: [0.0; 2],
        velocity_mps: [0.0; 2],
        omega_rad_s: 0.0,
        duty_pct: 50.0,
        in_contact,
        sinkage_m: 0.0,
        angles: ContactAngles::NONE,
        slip,
        drawbar_pull_n: 0.0,
        normal_force_n: 0.0,
        soil_torque_nm: 0.0,
        force_world_n: [0.0; 2],
        ground_slope_deg: 0.0,
        motor: MotorOutput {
            torque_nm: 0.0,
            current_a: 0.0,
            power_w: 0.0,
        },
        egp_pa: 0.0,
        soil_index: 0,
    }
}

/// The shared rule by its definition: 2 s of full slip on every wheel in contact (a wheel in
/// the air does not count), or under 5 mm of progress in the commanded direction.
#[test]
fn the_stuck_rule_counts_wheels_in_contact_and_progress_in_the_drive_direction() {
    let dt = 0.01;
    let feed = |duty: f64, speed: f64, wheels: [WheelState; 3]| {
        let mut d = StuckDetector::new();
        let mut first = None;
        for n in 1..=400 {
            let t = n as f64 * dt;
            if let Some(s) = d.update(t, &[duty; 3], speed * t, &wheels) {
                first.get_or_insert((t, s));
            }
        }
        (d.ever_stuck(), first)
    };
    // Spinning in place on two wheels, the third in the air: stuck after 2 s of slip.
    let spin = [wheel(0.95, true), wheel(0.0, false), wheel(1.2, true)];
    let (stuck, first) = feed(50.0, 0.1, spin);
    assert!(stuck);
    let (t, (since, why)) = first.unwrap();
    assert!(
        (t - 2.01).abs() < 1e-9 && (since - 0.01).abs() < 1e-9,
        "{t} {since}"
    );
    assert!(why.contains("slip"));
    // Rolling well but sliding back against a forward drive: stuck by progress.
    let roll = [wheel(0.1, true), wheel(0.1, true), wheel(0.1, true)];
    let (stuck, first) = feed(50.0, -0.05, roll);
    assert!(stuck && first.unwrap().1 .1.contains("progress"));
    // The same motion with the drive reversed is progress; forward at 1 cm/s too.
    assert!(!feed(-50.0, -0.05, roll).0);
    assert!(!feed(50.0, 0.01, roll).0);
    // Parked (0 % duty): never stuck.
    assert!(!feed(0.0, 0.0, spin).0);
    // Parked for 3 s, then driving off at 5 cm/s: the window starts with the drive.
    let mut d = StuckDetector::new();
    for n in 1..=600 {
        let t = n as f64 * dt;
        let (duty, x) = if t < 3.0 {
            (0.0, 0.0)
        } else {
            (50.0, 0.05 * (t - 3.0))
        };
        assert!(d.update(t, &[duty; 3], x, &roll).is_none(), "stuck at {t}");
    }
}

/// Defect: without joint stops the bogie rotated until the run ended "tipped over" at 7.5 s
/// on a 31° slope. With the stops the bogie stays at its limit and the run goes on (stuck,
/// not tipped); a 40° slope still tips the rover over (tests/plant_dynamics.rs).
#[test]
fn the_bogie_stops_at_its_limit_on_a_slope_beyond_reach() {
    let limit = RoverConfig::builtin().unwrap().joints.bogie_deg;
    let mut p = plant("dry_sand", "slope:31", 50.0, Start::Rest, 0.005);
    let r = run(&mut p, 40.0, Some(0.05)).unwrap();
    let (lo, hi) = r.trace.iter().fold((0.0f64, 0.0f64), |a, s| {
        (a.0.min(s.bogie_deg), a.1.max(s.bogie_deg))
    });
    assert!(hi > limit[1] - 1.0, "the stop was never reached: {hi}");
    assert!(lo > limit[0] - 2.0 && hi < limit[1] + 2.0, "{lo}..{hi}");
    assert!(r.metrics.stuck);
    assert!(p.state().pitch_deg.abs() < 45.0);
}
