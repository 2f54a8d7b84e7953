//! The integrals of (4.12–4.14) by the 12-point Gauss–Legendre rule on [θm, θf] and
//! [θr, θm], four nodes per instruction (`wide::f64x4`: SIMD sin/cos, exp and pow, within
//! about 1–12 ulp of libm). [`super::contact::rigid_forces`] scales them by r·b and r²·b;
//! [`super::contact::rigid_forces_scalar`] is the same rule one node at a time, its oracle.

use wide::{f64x4, CmpGt, CmpLt};

use super::contact::StressModel;
use super::quadrature::{self, ORDER};

const LANES: usize = 4;
/// Vectors per segment.
const CHUNKS: usize = ORDER / LANES;
const _: () = assert!(ORDER.is_multiple_of(LANES), "the rule fills whole vectors");

/// Below this exponent exp underflows to zero (kept inside the vector exp's range).
const EXP_FLOOR: f64 = -700.0;

/// ∫ (τ cos θ − σ sin θ), ∫ (τ sin θ + σ cos θ) and ∫ τ over [θr, θf] (per r·b, r·b, r²·b).
///
/// The rear region of (4.9) maps θ ∈ [θr, θm] linearly onto [θf, θm], which takes the rear
/// segment's node i to the front segment's node ORDER − 1 − i: the rear normal stresses are
/// the front ones in reverse order, so σ is computed once per node pair.
pub(super) fn integrals(m: &StressModel) -> [f64; 3] {
    let a = m.angles();
    let (x, w) = quadrature::rule();
    let node = |k: usize| {
        (
            f64x4::from([x[4 * k], x[4 * k + 1], x[4 * k + 2], x[4 * k + 3]]),
            f64x4::from([w[4 * k], w[4 * k + 1], w[4 * k + 2], w[4 * k + 3]]),
        )
    };
    let splat = f64x4::splat;
    let zero = f64x4::ZERO;
    let (entry, sin_f, cos_f) = (splat(a.entry_rad), splat(m.sin_f), splat(m.cos_f));
    let mut acc = [zero; 3];
    // τ (4.11) and the three integrands at one vector of nodes.
    let mut add = |theta: f64x4, weight: f64x4, sin_t: f64x4, cos_t: f64x4, sigma: f64x4| {
        let j = splat(m.arc) * (entry - theta) - splat(m.chord) * (sin_f - sin_t);
        let limit = splat(m.c) + sigma * splat(m.tan_phi);
        let decay = (splat(-m.r_over_k) * j.abs()).max(splat(EXP_FLOOR)).exp();
        let grown = splat(1.0) - decay;
        let tau = limit * j.cmp_lt(zero).blend(-grown, grown);
        acc[0] += weight * (tau * cos_t - sigma * sin_t);
        acc[1] += weight * (tau * sin_t + sigma * cos_t);
        acc[2] += weight * tau;
    };
    let segment = |lo: f64, hi: f64| (splat(0.5 * (lo + hi)), splat(0.5 * (hi - lo)));
    let (mid, half) = segment(a.max_stress_rad, a.entry_rad);
    let mut front = [[0.0; LANES]; CHUNKS];
    for (k, slot) in front.iter_mut().enumerate() {
        let (xk, wk) = node(k);
        let theta = mid + half * xk;
        let (sin_t, cos_t) = theta.sin_cos();
        let base = cos_t - cos_f;
        let positive = base.cmp_gt(zero);
        let power = base.max(splat(f64::MIN_POSITIVE)).pow_f64x4(splat(m.n));
        let sigma = positive.blend(splat(m.k_rn) * power, zero);
        *slot = sigma.to_array();
        add(theta, wk * half, sin_t, cos_t, sigma);
    }
    if a.max_stress_rad > a.exit_rad {
        let (mid, half) = segment(a.exit_rad, a.max_stress_rad);
        for k in 0..CHUNKS {
            let (xk, wk) = node(k);
            let theta = mid + half * xk;
            let (sin_t, cos_t) = theta.sin_cos();
            // Node 4k + l of the rear is node ORDER − 1 − 4k − l of the front.
            let f = front[CHUNKS - 1 - k];
            let sigma = f64x4::from([f[3], f[2], f[1], f[0]]);
            add(theta, wk * half, sin_t, cos_t, sigma);
        }
    }
    acc.map(|v| v.reduce_add())
}

#[cfg(test)]
mod tests {
    use crate::physics::contact::{rigid_forces, rigid_forces_scalar, ContactAngles, Wheel};
    use crate::physics::Soil;

    /// Largest difference of the three resultants, per the largest of them (T per r).
    fn apart(soil: &Soil, wheel: &Wheel, t: f64, s: f64) -> f64 {
        let a = ContactAngles::from_entry(soil, t, s);
        let (v, e) = (
            rigid_forces(soil, wheel, a, s),
            rigid_forces_scalar(soil, wheel, a, s),
        );
        let r = wheel.radius_m;
        let scale = e
            .vertical_n
            .abs()
            .max(e.drawbar_pull_n.abs())
            .max(e.torque_nm.abs() / r);
        let d = (v.vertical_n - e.vertical_n)
            .abs()
            .max((v.drawbar_pull_n - e.drawbar_pull_n).abs())
            .max((v.torque_nm - e.torque_nm).abs() / r);
        d / scale.max(f64::MIN_POSITIVE)
    }

    /// The vectorised rule is the scalar one to rounding: over the contact tables' whole
    /// (θf, s) range for every built-in soil, and for a soil whose Janosi exponent underflows
    /// (K = 10 µm) and one with n = 2. Near θf = 0 the bracket cos θ − cos θf is a
    /// difference of numbers close to 1, so there the two libms' last bits show (≈ 1e-11).
    #[test]
    fn vectorised_resultants_are_the_scalar_quadrature() {
        let mut soils: Vec<Soil> = ["dry_sand", "sandy_loam", "clayey_soil", "mars_simulant"]
            .iter()
            .map(|n| Soil::builtin(n).unwrap())
            .collect();
        let mut stiff = soils[0].clone();
        stiff.shear_modulus_m = 1e-5;
        let mut square = soils[1].clone();
        square.n = 2.0;
        soils.extend([stiff, square]);
        let (mut worst_small, mut worst) = (0.0f64, 0.0f64);
        for soil in &soils {
            for wheel in [
                Wheel::new(0.13, 0.25).unwrap(),
                Wheel::new(0.17, 0.16).unwrap(),
            ] {
                for i in 1..=139 {
                    for j in 0..=80 {
                        let (t, s) = (0.01 * i as f64, -2.0 + 0.05 * j as f64);
                        let d = apart(soil, &wheel, t.min(1.396), s);
                        if t < 0.05 {
                            worst_small = worst_small.max(d);
                        } else {
                            worst = worst.max(d);
                        }
                    }
                }
            }
        }
        assert!(worst < 1e-12, "θf ≥ 0.05 rad: {worst:e}");
        assert!(worst_small < 1e-10, "θf < 0.05 rad: {worst_small:e}");
        // No contact, no force (θf ≤ θr).
        let soil = &soils[0];
        let wheel = Wheel::new(0.15, 0.2).unwrap();
        let none = ContactAngles::NONE;
        assert_eq!(rigid_forces(soil, &wheel, none, 0.1), Default::default());
    }
}
