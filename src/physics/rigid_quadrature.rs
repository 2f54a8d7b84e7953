//! The integrals of (4.12–4.14) by the 12-point Gauss–Legendre rule on [θm, θf] and
//! [θr, θm], four nodes per instruction (`wide::f64x4`: SIMD sin/cos, exp and pow, within
//! about 1–12 ulp of libm). [`super::contact::rigid_forces`] scales them by r·b and r²·b;
//! [`super::contact::rigid_forces_scalar`] is the same rule one node at a time, its oracle.

use wide::{f64x4, CmpGt, CmpLt};

use super::contact::{ContactAngles, StressModel};
use super::quadrature::{self, ORDER};

const LANES: usize = 4;
/// Vectors per segment.
const CHUNKS: usize = ORDER / LANES;
const _: () = assert!(ORDER.is_multiple_of(LANES), "the rule fills whole vectors");

/// Below this exponent exp underflows to zero (kept inside the vector exp's range).
const EXP_FLOOR: f64 = -700.0;

/// The wheel-independent part of one quadrature at one soil and contact angles: the
/// sines and cosines of the 24 nodes and, at the front nodes, the bracket of (4.9)
/// [cos θ − cos θf]ⁿ (zero where it is not positive). Every wheel on that soil at those
/// angles integrates the same nodes, so a soil's contact tables share them
/// ([`super::contact_table`]); the bracket's power is the costliest part of a quadrature.
#[derive(Debug, Clone, Copy)]
pub(crate) struct StressNodes {
    /// Contact angles, θm held inside [θr, θf].
    angles: ContactAngles,
    /// sin θf, cos θf.
    entry_sin_cos: (f64, f64),
    /// Front segment [θm, θf], then rear [θr, θm].
    sin: [f64x4; 2 * CHUNKS],
    cos: [f64x4; 2 * CHUNKS],
    /// [cos θ − cos θf]ⁿ at the front nodes.
    shape: [f64x4; CHUNKS],
    rear: bool,
}

/// The nodes' angles and weights on [lo, hi], one vector of the rule at a time.
#[inline]
fn segment(lo: f64, hi: f64) -> impl Fn(usize) -> (f64x4, f64x4) {
    let (x, w) = quadrature::rule();
    let (mid, half) = (f64x4::splat(0.5 * (lo + hi)), f64x4::splat(0.5 * (hi - lo)));
    move |k| {
        let xk = f64x4::from([x[4 * k], x[4 * k + 1], x[4 * k + 2], x[4 * k + 3]]);
        let wk = f64x4::from([w[4 * k], w[4 * k + 1], w[4 * k + 2], w[4 * k + 3]]);
        (mid + half * xk, wk * half)
    }
}

impl StressNodes {
    /// The nodes of soil exponent `n` at angles `a` (θm already held inside [θr, θf],
    /// θf > θr).
    pub(crate) fn new(a: ContactAngles, n: f64) -> StressNodes {
        let splat = f64x4::splat;
        let zero = f64x4::ZERO;
        let entry_sin_cos = (a.entry_rad.sin(), a.entry_rad.cos());
        let cos_f = splat(entry_sin_cos.1);
        let mut nodes = StressNodes {
            angles: a,
            entry_sin_cos,
            sin: [zero; 2 * CHUNKS],
            cos: [zero; 2 * CHUNKS],
            shape: [zero; CHUNKS],
            rear: a.max_stress_rad > a.exit_rad,
        };
        let front = segment(a.max_stress_rad, a.entry_rad);
        for k in 0..CHUNKS {
            let (sin_t, cos_t) = front(k).0.sin_cos();
            let base = cos_t - cos_f;
            let power = base.max(splat(f64::MIN_POSITIVE)).pow_f64x4(splat(n));
            nodes.sin[k] = sin_t;
            nodes.cos[k] = cos_t;
            nodes.shape[k] = base.cmp_gt(zero).blend(power, zero);
        }
        if nodes.rear {
            let rear = segment(a.exit_rad, a.max_stress_rad);
            for k in 0..CHUNKS {
                let (sin_t, cos_t) = rear(k).0.sin_cos();
                nodes.sin[CHUNKS + k] = sin_t;
                nodes.cos[CHUNKS + k] = cos_t;
            }
        }
        nodes
    }

    /// The angles the nodes were made for.
    pub(crate) fn angles(&self) -> ContactAngles {
        self.angles
    }

    /// sin θf and cos θf of those angles.
    pub(crate) fn entry_sin_cos(&self) -> (f64, f64) {
        self.entry_sin_cos
    }
}

/// ∫ (τ cos θ − σ sin θ), ∫ (τ sin θ + σ cos θ) and ∫ τ over [θr, θf] (per r·b, r·b, r²·b)
/// of the wheel and slip of `m` on the nodes of its soil and angles.
///
/// The rear region of (4.9) maps θ ∈ [θr, θm] linearly onto [θf, θm], which takes the rear
/// segment's node i to the front segment's node ORDER − 1 − i: the rear normal stresses are
/// the front ones in reverse order, so σ is computed once per node pair.
pub(super) fn integrals(m: &StressModel, nodes: &StressNodes) -> [f64; 3] {
    let a = nodes.angles;
    let splat = f64x4::splat;
    let zero = f64x4::ZERO;
    let (entry, sin_f) = (splat(a.entry_rad), splat(m.sin_f));
    let mut acc = [zero; 3];
    // τ (4.11) and the three integrands at one vector of nodes.
    let mut add = |theta: f64x4, weight: f64x4, sin_t: f64x4, cos_t: f64x4, sigma: f64x4| {
        let j = splat(m.arc) * (entry - theta) - splat(m.chord) * (sin_f - sin_t);
        let limit = splat(m.w.c) + sigma * splat(m.w.tan_phi);
        let decay = (splat(-m.w.r_over_k) * j.abs()).max(splat(EXP_FLOOR)).exp();
        let grown = splat(1.0) - decay;
        let tau = limit * j.cmp_lt(zero).blend(-grown, grown);
        acc[0] += weight * (tau * cos_t - sigma * sin_t);
        acc[1] += weight * (tau * sin_t + sigma * cos_t);
        acc[2] += weight * tau;
    };
    let mut front = [[0.0; LANES]; CHUNKS];
    let at = segment(a.max_stress_rad, a.entry_rad);
    for (k, slot) in front.iter_mut().enumerate() {
        let (theta, weight) = at(k);
        let sigma = splat(m.w.k_rn) * nodes.shape[k];
        *slot = sigma.to_array();
        add(theta, weight, nodes.sin[k], nodes.cos[k], sigma);
    }
    if nodes.rear {
        let at = segment(a.exit_rad, a.max_stress_rad);
        for k in 0..CHUNKS {
            let (theta, weight) = at(k);
            // Node 4k + l of the rear is node ORDER − 1 − 4k − l of the front.
            let f = front[CHUNKS - 1 - k];
            let sigma = f64x4::from([f[3], f[2], f[1], f[0]]);
            add(
                theta,
                weight,
                nodes.sin[CHUNKS + k],
                nodes.cos[CHUNKS + k],
                sigma,
            );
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
