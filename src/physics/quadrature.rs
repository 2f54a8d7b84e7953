//! Fixed-order Gauss–Legendre rules (nodes from `gauss-quad`, computed once) for the
//! contact integrals, which are evaluated millions of times per simulated run.

use gauss_quad::legendre::GaussLegendre;
use std::sync::OnceLock;

/// Nodes per integration segment of the contact integrals.
pub const ORDER: usize = 12;

/// (nodes, weights) on [-1, 1].
fn rule() -> &'static (Vec<f64>, Vec<f64>) {
    static RULE: OnceLock<(Vec<f64>, Vec<f64>)> = OnceLock::new();
    RULE.get_or_init(|| {
        let degree = std::num::NonZeroUsize::new(ORDER).unwrap_or(std::num::NonZeroUsize::MIN);
        GaussLegendre::new(degree)
            .into_node_weight_pairs()
            .iter()
            .copied()
            .unzip()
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

/// ∫ₐᵇ g by the fixed rule.
pub fn integrate(a: f64, b: f64, mut g: impl FnMut(f64) -> f64) -> f64 {
    let mut s = 0.0;
    for_each_node(a, b, |x, w| s += w * g(x));
    s
}
