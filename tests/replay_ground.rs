//! The replay's ground from the terrain stream, against closed forms: inclines rise at
//! tan(slope), a bump adds h·sin(πu/L), the profile stays continuous at every change, a bump
//! already laid is kept, and memory stays bounded over many changes.

use wheel_reconfig::physics::Soil;
use wheel_reconfig::replay::ground::{
    Ground, GroundSpec, BUMP_LEAD_M, BUMP_LENGTH_M, KEEP_BEHIND_M,
};

fn spec(soil: &str, slope: f64, h: f64) -> GroundSpec {
    GroundSpec {
        soil: Soil::builtin(soil).unwrap(),
        slope_deg: slope,
        obstacle_height_m: h,
    }
}

#[test]
fn incline_bump_and_continuity() {
    let mut g = Ground::new(spec("dry_sand", 0.0, 0.0), 0.0, 1.0);
    assert_eq!(g.height(-5.0), 0.0);
    assert_eq!(g.height(30.0), 0.0);
    assert!(g.apply(&spec("mars_simulant", 10.0, 0.0), 1.0, 2.0));
    let tan = 10f64.to_radians().tan();
    for d in [0.0, 0.5, 3.0, 100.0] {
        assert!((g.height(2.0 + d) - d * tan).abs() < 1e-9, "at {d}");
    }
    assert_eq!(g.height(1.5), 0.0, "ground behind the change is unchanged");
    // The same spec again changes nothing.
    assert!(!g.apply(&spec("mars_simulant", 10.0, 0.0), 2.0, 3.0));
    // Flat again at x = 4: continuous, flat at the height reached.
    assert!(g.apply(&spec("dry_sand", 0.0, 0.0), 3.0, 4.0));
    let y4 = 2.0 * tan;
    assert!((g.height(4.0) - y4).abs() < 1e-9 && (g.height(50.0) - y4).abs() < 1e-9);
    // A 0.1 m bump starting BUMP_LEAD_M ahead of x = 5.
    assert!(g.apply(&spec("dry_sand", 0.0, 0.1), 4.0, 5.0));
    let xb = 5.0 + BUMP_LEAD_M;
    let top = g.height(xb + BUMP_LENGTH_M / 2.0) - y4;
    assert!((top - 0.1).abs() < 1e-4, "bump top {top}");
    let quarter = g.height(xb + BUMP_LENGTH_M / 4.0) - y4;
    assert!((quarter - 0.1 * (std::f64::consts::PI / 4.0).sin()).abs() < 1e-3);
    assert!((g.height(xb + BUMP_LENGTH_M + 1.0) - y4).abs() < 1e-9);
    // A change arriving on the bump starts after it: the bump stays whole.
    assert!(g.apply(&spec("dry_sand", 5.0, 0.0), 4.5, xb + 0.2));
    assert!((g.height(xb + BUMP_LENGTH_M / 2.0) - y4 - 0.1).abs() < 1e-4);
    let end = xb + BUMP_LENGTH_M;
    assert!((g.height(end + 1.0) - y4 - 5f64.to_radians().tan()).abs() < 1e-6);
    g.terrain().unwrap();
}

#[test]
fn memory_is_bounded_over_many_changes() {
    let mut g = Ground::new(spec("dry_sand", 0.0, 0.0), 0.0, 1.0);
    let mut most = 0;
    for i in 0..20_000 {
        let x = 1.0 + i as f64 * 0.5;
        let s = if i % 2 == 0 {
            spec("sandy_loam", 5.0, 0.0)
        } else {
            spec("dry_sand", -5.0, 0.0)
        };
        g.apply(&s, x - 1.0, x);
        most = most.max(g.len());
    }
    // Only KEEP_BEHIND_M behind the rover is kept: about 2 vertices per 0.5 m change.
    assert!(
        most as f64 <= 2.0 * (KEEP_BEHIND_M / 0.5) + 10.0,
        "{most} vertices"
    );
}
