//! The unit the benches state their speeds in: one rigid-wheel force evaluation,
//! `rigid_forces_scalar` on dry sand for a wheel of r 0.15 m and b 0.2 m at an entry angle of
//! 0.3 rad and slip 0.05, timed in the same run as what is measured against it.

use std::hint::black_box;
use std::time::Instant;

use wheel_reconfig::physics::contact::{self, ContactAngles, Wheel};
use wheel_reconfig::physics::Soil;

/// One evaluation of the unit (`scalar`) or of the vectorised quadrature at the same point.
pub fn unit(scalar: bool) -> impl FnMut() -> f64 {
    let soil = Soil::builtin("dry_sand").expect("soil");
    let wheel = Wheel::new(0.15, 0.2).expect("wheel");
    let angles = ContactAngles::from_entry(&soil, 0.3, 0.05);
    let f = if scalar {
        contact::rigid_forces_scalar
    } else {
        contact::rigid_forces
    };
    move || f(&soil, &wheel, black_box(angles), 0.05).vertical_n
}

/// Seconds of one unit evaluation: the median of `reps` timings of `n` evaluations each.
#[allow(dead_code)]
pub fn unit_s(reps: usize, n: usize) -> f64 {
    let mut f = unit(true);
    let mut t: Vec<f64> = (0..reps.max(1))
        .map(|_| {
            let s = Instant::now();
            for _ in 0..n {
                black_box(f());
            }
            s.elapsed().as_secs_f64() / n.max(1) as f64
        })
        .collect();
    t.sort_by(f64::total_cmp);
    t[t.len() / 2]
}
