//! Deformable (elastic) wheel on deformable soil (thesis 4.2.2, eqs 4.15–4.23), which the
//! thesis proposes but never implements, and [`WheelModel`], the per-wheel choice between it
//! and the rigid wheel of [`super::contact`].
//!
//! Reading of the rim equation (4.17). The rim is a bed of radial springs of stiffness k_w
//! per unit area (Pa/m). The soil traction (σ along the rim's inward normal, τ along its
//! tangent) pushes the rim towards the axle, so the deflection δ(θ) = r0 − r(θ) is positive in
//! the contact patch and r(θ) ≤ r0. The printed left side k_w[r(θ) − r0] would be negative
//! while its right side is positive (compressive σ), so we read it with the deflection's sign:
//!
//!   k_w [r0 − r(θ)] = σ(θ) cos(α − θ) + τ(θ) sin(α − θ),
//!
//! where α is the inclination of the rim's tangent (4.15). Rotating (4.15) by −θ gives
//! α − θ = atan2(−dr/dθ, r), so cos(α − θ) = r/N and sin(α − θ) = −r′/N with N = √(r² + r′²).
//! σ and τ follow (4.19)/(4.20) with r(θ) in place of r.
//!
//! Solution. (4.17) is a first-order ODE in r(θ) whose r′ term is stiff (its coefficient τ/k_w
//! is small); it is marched from the entry angle, where σ = τ = 0 and the rim is undeformed
//! (r(θf) = r0), towards the exit angle with implicit (backward) Euler steps, solving the
//! scalar equation at each node by Newton's method. The march visits the Gauss–Legendre nodes
//! of the rigid model (with sub-steps between them), so the resultants (4.21–4.23) use the
//! same quadrature as [`rigid_forces`] and tend to it exactly as k_w → ∞. (4.21–4.23) are
//! used as printed: the stresses are resolved with θ, not α, and the arc element is r(θ)dθ.
//!
//! Range. (4.19) takes the soil's sinkage at θ as r(θ)(cos θ − cos θf), not as the rim's
//! depth below the surface r(θ)cos θ − r0 cos θf, so nothing keeps the deflection under the
//! axle below the sinkage: for soft rims on firm soil (4.18) turns negative and, once the
//! deflection is comparable to the patch length, the rim solve can jump between branches.
//! Such results are outside the model's range; callers should flag h < 0.

use serde::Serialize;

use super::contact::{
    rigid_equilibrium, rigid_forces, ContactAngles, Equilibrium, StressModel, Wheel, WheelForces,
    SLIP_LIMIT,
};
use super::quadrature;
use super::soil::Soil;
use crate::error::{in_range, positive, Error, Result};

/// Backward-Euler sub-steps between consecutive quadrature nodes.
const SUB_STEPS: usize = 4;
/// Newton iterations per node before the rim solve gives up.
const MAX_NEWTON: usize = 60;
/// Largest rim deflection accepted, as a fraction of r0.
const MAX_DEFLECTION: f64 = 0.5;

/// Which contact model a wheel uses.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "model", rename_all = "snake_case")]
pub enum WheelModel {
    /// Rigid wheel on deformable soil (4.1–4.14).
    Rigid,
    /// Elastic rim on deformable soil (4.15–4.23), rim stiffness k_w per unit area.
    Elastic { stiffness_pa_per_m: f64 },
}

impl WheelModel {
    /// A validated elastic model (stiffness finite and positive).
    pub fn elastic(stiffness_pa_per_m: f64) -> Result<WheelModel> {
        positive("rim stiffness_pa_per_m", stiffness_pa_per_m)?;
        Ok(WheelModel::Elastic { stiffness_pa_per_m })
    }

    /// Resultants for given contact angles and slip.
    pub fn forces(
        &self,
        soil: &Soil,
        wheel: &Wheel,
        angles: ContactAngles,
        slip: f64,
    ) -> Result<WheelForces> {
        match *self {
            WheelModel::Rigid => Ok(rigid_forces(soil, wheel, angles, slip)),
            WheelModel::Elastic { stiffness_pa_per_m } => {
                Ok(elastic_contact(soil, wheel, angles, slip, stiffness_pa_per_m)?.forces)
            }
        }
    }

    /// The entry angle at which the soil carries `load_n`, with sinkage (4.6/4.7 rigid,
    /// 4.18 elastic) and resultants.
    pub fn equilibrium(
        &self,
        soil: &Soil,
        wheel: &Wheel,
        load_n: f64,
        slip: f64,
    ) -> Result<Equilibrium> {
        match *self {
            WheelModel::Rigid => rigid_equilibrium(soil, wheel, load_n, slip),
            WheelModel::Elastic { stiffness_pa_per_m } => {
                elastic_equilibrium(soil, wheel, load_n, slip, stiffness_pa_per_m)
            }
        }
    }
}

/// The solved elastic contact: resultants and the deformed rim.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ElasticContact {
    pub forces: WheelForces,
    /// r(0), the rim radius below the axle, m (for the sinkage 4.18).
    pub radius_at_bottom_m: f64,
    /// Largest r0 − r(θ) over the patch, m.
    pub max_deflection_m: f64,
    /// The deformed rim (θ rad, r(θ) m) from entry to exit.
    pub rim: Vec<(f64, f64)>,
}

/// Deformed rim and resultants (4.17, 4.19–4.23) of an elastic wheel for given angles.
pub fn elastic_contact(
    soil: &Soil,
    wheel: &Wheel,
    angles: ContactAngles,
    slip: f64,
    stiffness_pa_per_m: f64,
) -> Result<ElasticContact> {
    positive("rim stiffness_pa_per_m", stiffness_pa_per_m)?;
    let r0 = wheel.radius_m;
    if angles.entry_rad <= angles.exit_rad {
        return Ok(ElasticContact {
            forces: WheelForces::default(),
            radius_at_bottom_m: r0,
            max_deflection_m: 0.0,
            rim: Vec::new(),
        });
    }
    let model = StressModel::new(soil, r0, wheel.width_m, angles, slip);
    let a = model.angles();
    // Quadrature nodes of the rigid model, entry to exit.
    let mut nodes: Vec<(f64, f64)> = Vec::with_capacity(2 * quadrature::ORDER);
    for (lo, hi) in [
        (a.max_stress_rad, a.entry_rad),
        (a.exit_rad, a.max_stress_rad),
    ] {
        if hi > lo {
            let mut seg = Vec::with_capacity(quadrature::ORDER);
            quadrature::for_each_node(lo, hi, |t, w| seg.push((t, w)));
            seg.sort_by(|p, q| q.0.total_cmp(&p.0));
            nodes.extend(seg);
        }
    }
    let rim_node = RimNode {
        model: &model,
        r0,
        k_w: stiffness_pa_per_m,
    };
    let mut rim = Vec::with_capacity((nodes.len() + 1) * SUB_STEPS + 1);
    rim.push((a.entry_rad, r0));
    let (mut theta_prev, mut r_prev) = (a.entry_rad, r0);
    let (mut r_before, mut h_before) = (r0, 1.0);
    let mut bottom = None;
    let (mut fx, mut fz, mut t) = (0.0, 0.0, 0.0);
    let targets = nodes
        .iter()
        .map(|&(th, w)| (th, Some(w)))
        .chain(std::iter::once((a.exit_rad, None)));
    for (theta_target, weight) in targets {
        let span = theta_prev - theta_target;
        if span <= 0.0 {
            continue;
        }
        let start = theta_prev;
        for k in 1..=SUB_STEPS {
            let theta = start - span * k as f64 / SUB_STEPS as f64;
            // First bracket step: the last step's change of r, scaled to this step.
            let hint = (r_prev - r_before) * (theta_prev - theta) / h_before;
            let r = rim_node.solve(theta, theta_prev, r_prev, hint.abs())?;
            (r_before, h_before) = (r_prev, theta_prev - theta);
            if bottom.is_none() && theta <= 0.0 {
                let f = theta_prev / (theta_prev - theta);
                bottom = Some(r_prev + f * (r - r_prev));
            }
            rim.push((theta, r));
            theta_prev = theta;
            r_prev = r;
        }
        if let Some(w) = weight {
            let (sin_t, cos_t) = theta_target.sin_cos();
            let (sigma, tau) = rim_node.stresses(theta_target, sin_t, r_prev);
            fx += w * r_prev * (tau * cos_t - sigma * sin_t);
            fz += w * r_prev * (tau * sin_t + sigma * cos_t);
            t += w * r_prev * r_prev * tau;
        }
    }
    let max_deflection_m = rim.iter().map(|&(_, r)| r0 - r).fold(0.0, f64::max);
    let b = wheel.width_m;
    Ok(ElasticContact {
        forces: WheelForces {
            drawbar_pull_n: b * fx,
            vertical_n: b * fz,
            torque_nm: b * t,
        },
        radius_at_bottom_m: bottom.unwrap_or(r0),
        max_deflection_m,
        rim,
    })
}

/// Resultants of an elastic wheel (4.21–4.23).
pub fn elastic_forces(
    soil: &Soil,
    wheel: &Wheel,
    angles: ContactAngles,
    slip: f64,
    stiffness_pa_per_m: f64,
) -> Result<WheelForces> {
    Ok(elastic_contact(soil, wheel, angles, slip, stiffness_pa_per_m)?.forces)
}

/// Equilibrium of an elastic wheel on level soil: entry angle carrying `load_n`, sinkage
/// h = r(0) − r0 cos θf (4.18).
pub fn elastic_equilibrium(
    soil: &Soil,
    wheel: &Wheel,
    load_n: f64,
    slip: f64,
    stiffness_pa_per_m: f64,
) -> Result<Equilibrium> {
    positive("rim stiffness_pa_per_m", stiffness_pa_per_m)?;
    positive("wheel load_n", load_n)?;
    in_range("slip", slip, -SLIP_LIMIT, SLIP_LIMIT)?;
    let (entry, (angles, c)) =
        super::contact::solve_angle_with(load_n, "elastic equilibrium entry angle", |t| {
            let a = ContactAngles::from_entry(soil, t, slip);
            let c = elastic_contact(soil, wheel, a, slip, stiffness_pa_per_m)?;
            Ok((c.forces.vertical_n, (a, c)))
        })?;
    Ok(Equilibrium {
        angles,
        sinkage_m: c.radius_at_bottom_m - wheel.radius_m * entry.cos(),
        slip,
        forces: c.forces,
    })
}

/// The scalar rim equation at one node.
struct RimNode<'a> {
    model: &'a StressModel,
    r0: f64,
    k_w: f64,
}

impl RimNode<'_> {
    /// σ (4.19) and τ (4.20) at rim radius `r`.
    #[inline]
    fn stresses(&self, theta: f64, sin_t: f64, r: f64) -> (f64, f64) {
        let sigma = r.powf(self.model.n()) * self.model.sigma_per_radius_pow_n(theta);
        (sigma, self.model.tau_at_radius(theta, sin_t, sigma, r))
    }

    /// Residual of (4.17) divided by k_w, with r′ = (r_prev − r)/(θ_prev − θ).
    #[inline]
    fn residual(&self, theta: f64, sin_t: f64, h: f64, r_prev: f64, r: f64) -> f64 {
        let dr = (r_prev - r) / h;
        let norm = r.hypot(dr);
        let (sigma, tau) = self.stresses(theta, sin_t, r);
        let push = (sigma * r - tau * dr) / norm;
        r - self.r0 + push / self.k_w
    }

    /// r(θ): Newton's method from the previous node's radius, safeguarded by bisection
    /// inside a bracket [(1 − MAX_DEFLECTION)·r0, r_prev] or [r_prev, 1.5·r0].
    fn solve(&self, theta: f64, theta_prev: f64, r_prev: f64, hint: f64) -> Result<f64> {
        let h = theta_prev - theta;
        let sin_t = theta.sin();
        let g = |r: f64| self.residual(theta, sin_t, h, r_prev, r);
        let tol = 1e-13 * self.r0;
        let g_prev = g(r_prev);
        if g_prev == 0.0 {
            return Ok(r_prev);
        }
        // g rises with r near its root; the root lies below r_prev when g(r_prev) > 0. Far
        // from r_prev (slopes |r'| ≫ r) spurious roots can exist, so the bracket grows
        // geometrically from r_prev and stops at the first sign change: the nearest root,
        // which keeps r(θ) continuous in θf.
        let dir = if g_prev > 0.0 { -1.0 } else { 1.0 };
        let limit = if dir < 0.0 {
            (1.0 - MAX_DEFLECTION) * self.r0
        } else {
            1.5 * self.r0
        };
        let mut near = r_prev;
        let mut step = (1.5 * hint).max(1e-7 * self.r0);
        let mut bracketed = false;
        let (mut lo, mut hi) = (r_prev, r_prev);
        while (limit - near) * dir > 0.0 {
            let far = if ((limit - near) * dir) > step {
                near + dir * step
            } else {
                limit
            };
            let g_far = g(far);
            if !g_far.is_finite() {
                break;
            }
            if (g_far > 0.0) != (g_prev > 0.0) || g_far == 0.0 {
                (lo, hi) = if dir < 0.0 { (far, near) } else { (near, far) };
                bracketed = true;
                break;
            }
            near = far;
            step *= 4.0;
        }
        if bracketed {
            let mut r = 0.5 * (lo + hi);
            for _ in 0..MAX_NEWTON {
                let f = g(r);
                if f == 0.0 {
                    return Ok(r);
                }
                if f < 0.0 {
                    lo = r;
                } else {
                    hi = r;
                }
                let eps = 1e-9 * self.r0;
                let df = (g(r + eps) - f) / eps;
                let newton = r - f / df;
                let next = if df.is_finite() && df > 0.0 && newton > lo && newton < hi {
                    newton
                } else {
                    0.5 * (lo + hi)
                };
                if (next - r).abs() <= tol || hi - lo <= tol {
                    return Ok(next);
                }
                r = next;
            }
        }
        Err(Error::NoSolution(format!(
            "elastic rim at θ = {:.2}°: no deformed radius within {:.0} % of r0 = {} m satisfies \
             (4.17); the rim stiffness_pa_per_m = {} is too low for this load",
            theta.to_degrees(),
            MAX_DEFLECTION * 100.0,
            self.r0,
            self.k_w
        )))
    }
}
