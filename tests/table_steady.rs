//! The quasi-static model obeys the force balance it is built on and energy conservation.

use wheel_reconfig::physics::contact::rigid_equilibrium;
use wheel_reconfig::physics::{Soil, Wheel};
use wheel_reconfig::table::{
    Candidate, CandidateSimulator, RunSpec, SteadyStateSimulator, TerrainKind,
};

fn run() -> RunSpec {
    RunSpec {
        duration_s: 10.0,
        dt_s: 0.001,
        duty_pct: 50.0,
    }
}

#[test]
fn steady_slip_balances_the_grade_and_power_covers_the_climb() {
    let sim = SteadyStateSimulator::default();
    let soil = Soil::builtin("dry_sand").unwrap();
    let wheel = Wheel::new(0.15, 0.20).unwrap();
    for deg in [5.0_f64, 10.0, 20.0] {
        let g = deg.to_radians();
        let p = sim
            .wheel_point(&soil, &wheel, g, 50.0)
            .unwrap()
            .expect("dry sand carries these grades");
        let weight = sim.mass_kg * sim.gravity_mps2 / 3.0;
        // Force balance along the slope, recomputed independently of the solver's path.
        let eq = rigid_equilibrium(&soil, &wheel, weight * g.cos(), p.slip).unwrap();
        assert!(
            (eq.forces.drawbar_pull_n - weight * g.sin()).abs() < 1e-3 * weight,
            "{deg}°"
        );
        assert!((eq.forces.vertical_n - weight * g.cos()).abs() < 1e-6 * weight);
        // Energy: electrical power ≥ shaft power ≥ power against gravity.
        let shaft = eq.forces.torque_nm * p.omega_rad_s;
        assert!(p.power_w >= shaft - 1e-9, "{deg}°: {} < {shaft}", p.power_w);
        assert!(shaft >= weight * g.sin() * p.speed_mps, "{deg}°");
    }
}

#[test]
fn slip_rises_with_grade_and_a_too_steep_grade_is_stuck() {
    let sim = SteadyStateSimulator::default();
    let soil = Soil::builtin("dry_sand").unwrap();
    let c = Candidate {
        radius_m: 0.15,
        width_m: 0.20,
    };
    let slips: Vec<f64> = [0.0, 10.0, 20.0]
        .iter()
        .map(|d| {
            sim.simulate(
                &soil,
                TerrainKind::Slope { slope_deg: *d },
                c,
                &run(),
                &|| false,
            )
            .unwrap()
            .slip
        })
        .collect();
    assert!(slips[0] < slips[1] && slips[1] < slips[2], "{slips:?}");
    // tan(40°) = 0.84 exceeds what dry sand's φ = 30° can give (tan φ = 0.58): stuck.
    let m = sim
        .simulate(
            &soil,
            TerrainKind::Slope { slope_deg: 40.0 },
            c,
            &run(),
            &|| false,
        )
        .unwrap();
    assert!(m.stuck);
}

#[test]
fn egp_is_the_normal_load_over_r_times_b() {
    let sim = SteadyStateSimulator::default();
    let soil = Soil::builtin("dry_sand").unwrap();
    let c = Candidate {
        radius_m: 0.13,
        width_m: 0.22,
    };
    let m = sim
        .simulate(&soil, TerrainKind::Flat, c, &run(), &|| false)
        .unwrap();
    let expected = 57.42 * 3.711 / 3.0 / (0.13 * 0.22);
    assert!((m.egp_pa - expected).abs() < 1e-9 * expected);
    assert_eq!(sim.width_for(0.13).unwrap(), 0.35 - 0.13);
    assert!(sim.width_for(0.40).is_err());
}

#[test]
fn cancellation_stops_the_run() {
    let sim = SteadyStateSimulator::default();
    let soil = Soil::builtin("dry_sand").unwrap();
    let c = Candidate {
        radius_m: 0.15,
        width_m: 0.20,
    };
    let err = sim
        .simulate(&soil, TerrainKind::Flat, c, &run(), &|| true)
        .unwrap_err();
    assert!(err.to_string().contains("cancelled"));
}
