//! Fixed-order Gauss–Legendre rules (nodes from `gauss-quad`, computed once) for the
//! contact integrals, which are evaluated millions of times per simulated run.

use gauss_quad::legendre::GaussLegendre;
use std::sync::OnceLock;

/// Nodes per integration segment of the contact integrals.
pub const ORDER: usize = 12;

/// (nodes, weights) on [-1, 1], nodes ascending and mirrored exactly: node ORDER−1−i is
/// −(node i) with the same weight (the contact integrals rely on it, see
/// [`crate::physics::contact::rigid_forces`]).
pub(crate) fn rule() -> &'static ([f64; ORDER], [f64; ORDER]) {
    static RULE: OnceLock<([f64; ORDER], [f64; ORDER])> = OnceLock::new();
    RULE.get_or_init(|| {
        let degree = std::num::NonZeroUsize::new(ORDER).unwrap_or(std::num::NonZeroUsize::MIN);
        let mut pairs = GaussLegendre::new(degree).into_node_weight_pairs();
        pairs.sort_by(|a, b| a.0.total_cmp(&b.0));
        let (mut x, mut w) = ([0.0; ORDER], [0.0; ORDER]);
        for (i, &(xi, wi)) in pairs.iter().take(ORDER).enumerate() {
            x[i] = xi;
            w[i] = wi;
        }
        // Symmetrise the computed rule (its nodes are mirrored to rounding).
        for i in 0..ORDER / 2 {
            let j = ORDER - 1 - i;
            let (xs, ws) = (0.5 * (x[j] - x[i]), 0.5 * (w[i] + w[j]));
            (x[i], x[j], w[i], w[j]) = (-xs, xs, ws, ws);
        }
        if ORDER % 2 == 1 {
            x[ORDER / 2] = 0.0;
        }
        (x, w)
    })
}

/// Calls `f(x, weight)` at the rule's nodes mapped to [a, b]; the weights include the
/// Jacobian, so Σ weight·g(x) ≈ ∫ₐᵇ g.
#[inline]
pub fn for_each_node(a: f64, b: f64, mut f: impl FnMut(f64, f64)) {
    let (nodes, weights) = rule();
    let half = 0.5 * (b - a);
    let mid = 0.5 * (a + b);
    for (x, w) in nodes.iter().zip(weights.iter()) {
        f(mid + half * x, w * half);
    }
}

/// As [`for_each_node`], with the node's index (ascending in x, so node `ORDER − 1 − i` of
/// [a, b] is node i of the interval mirrored about its midpoint).
#[inline]
pub fn for_each_node_indexed(a: f64, b: f64, mut f: impl FnMut(usize, f64, f64)) {
    let (nodes, weights) = rule();
    let half = 0.5 * (b - a);
    let mid = 0.5 * (a + b);
    for (i, (x, w)) in nodes.iter().zip(weights.iter()).enumerate() {
        f(i, mid + half * x, w * half);
    }
}

/// ∫ₐᵇ g by the fixed rule.
pub fn integrate(a: f64, b: f64, mut g: impl FnMut(f64) -> f64) -> f64 {
    let mut s = 0.0;
    for_each_node(a, b, |x, w| s += w * g(x));
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rule_is_mirrored_and_exact_to_degree_2n_minus_1() {
        let (x, w) = rule();
        for i in 0..ORDER {
            assert_eq!(x[ORDER - 1 - i], -x[i]);
            assert_eq!(w[ORDER - 1 - i], w[i]);
            assert!(i == 0 || x[i] > x[i - 1]);
        }
        // ∫₀² t^k dt = 2^(k+1)/(k+1), exact for k ≤ 2·ORDER − 1.
        for k in [0, 1, 7, 2 * ORDER as i32 - 1] {
            let got = integrate(0.0, 2.0, |t| t.powi(k));
            let want = 2f64.powi(k + 1) / f64::from(k + 1);
            assert!((got - want).abs() <= 1e-13 * want, "t^{k}: {got} vs {want}");
        }
        // The mirrored index maps node i of [a, b] onto a + b − (node i).
        let mut fwd = [0.0; ORDER];
        for_each_node_indexed(0.3, 1.1, |i, t, _| fwd[i] = t);
        for i in 0..ORDER {
            assert!((fwd[ORDER - 1 - i] - (1.4 - fwd[i])).abs() < 1e-15);
        }
    }
}
