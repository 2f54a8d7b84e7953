//! Rigid wheel on deformable soil (thesis 4.2.1, eqs 4.1–4.14, with the errata in docs/thesis_errata.md).
//!
//! Conventions: angles are measured from the local terrain normal through the wheel centre,
//! positive towards the direction of travel, so the entry angle θf is positive and the exit
//! angle θr is zero or negative. Drawbar pull is positive forward along the local tangent, the
//! vertical force positive away from the ground, and the resistive torque positive when it
//! opposes a wheel driven forward.

use serde::Serialize;

use super::quadrature;
use super::rigid_quadrature::StressNodes;
use super::soil::Soil;
use crate::error::{in_range, positive, Error, Result};

/// Largest entry angle the solvers search (80°): deeper than this the wheel is buried.
pub const MAX_ENTRY_RAD: f64 = 80.0 * std::f64::consts::PI / 180.0;

/// Wheel geometry.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Wheel {
    pub radius_m: f64,
    pub width_m: f64,
}

impl Wheel {
    /// A validated wheel (radius and width finite and positive, at most 10 m).
    pub fn new(radius_m: f64, width_m: f64) -> Result<Wheel> {
        positive("wheel radius_m", radius_m)?;
        positive("wheel width_m", width_m)?;
        in_range("wheel radius_m", radius_m, 0.0, 10.0)?;
        in_range("wheel width_m", width_m, 0.0, 10.0)?;
        Ok(Wheel { radius_m, width_m })
    }
}

/// Entry, exit and maximum-stress angles of a contact patch, radians.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ContactAngles {
    pub entry_rad: f64,
    pub exit_rad: f64,
    pub max_stress_rad: f64,
}

impl ContactAngles {
    /// Angles for entry angle θf on undisturbed level soil: θr from λ (4.8, erratum: negative)
    /// and θm from a0, a1 and slip (4.10), held inside [θr, θf] (a0 + a1·s may leave [0, 1]).
    pub fn from_entry(soil: &Soil, entry_rad: f64, slip: f64) -> ContactAngles {
        let exit_rad = exit_angle(soil.lambda, entry_rad);
        ContactAngles {
            entry_rad,
            exit_rad,
            max_stress_rad: max_stress_angle(soil, entry_rad, slip).clamp(exit_rad, entry_rad),
        }
    }

    /// No contact.
    pub const NONE: ContactAngles = ContactAngles {
        entry_rad: 0.0,
        exit_rad: 0.0,
        max_stress_rad: 0.0,
    };
}

/// Resultants at the wheel centre in the local (tangent, normal) frame (4.12–4.14).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct WheelForces {
    /// Fx, N: net tractive force along the tangent (drawbar pull).
    pub drawbar_pull_n: f64,
    /// Fz, N: net force along the normal, carrying the wheel load.
    pub vertical_n: f64,
    /// T, N·m: resistive torque of the shear stress about the axle.
    pub torque_nm: f64,
}

/// Sinkage h = r(1 − cos θf) of an entry angle (4.6, 4.7).
pub fn sinkage_from_entry(radius_m: f64, entry_rad: f64) -> f64 {
    radius_m * (1.0 - entry_rad.cos())
}

/// Entry angle θf = acos(1 − h/r) of a sinkage (4.7).
pub fn entry_from_sinkage(radius_m: f64, sinkage_m: f64) -> f64 {
    (1.0 - sinkage_m / radius_m).clamp(-1.0, 1.0).acos()
}

/// Exit angle θr = −acos(1 − λh/r) with h = r(1 − cos θf) (4.8; erratum in
/// docs/thesis_errata.md: behind the vertical, so negative). λ = 0 gives θr = 0.
pub fn exit_angle(lambda: f64, entry_rad: f64) -> f64 {
    // λ = 1 (equal sinkage front and rear): θr = −θf, without the round trip through cos.
    if lambda == 1.0 && entry_rad.abs() <= std::f64::consts::PI {
        return -entry_rad.abs();
    }
    let ratio = 1.0 - lambda * (1.0 - entry_rad.cos());
    -ratio.clamp(-1.0, 1.0).acos()
}

/// Angle of maximum normal stress θm = (a0 + a1·s)·θf (4.10).
pub fn max_stress_angle(soil: &Soil, entry_rad: f64, slip: f64) -> f64 {
    (soil.a0 + soil.a1 * slip) * entry_rad
}

/// Slip ratio (4.1) from the wheel-centre speed `v` along the local tangent and the rim
/// speed `r·ω`; zero when both are (nearly) at rest.
///
/// Driving (|rω| ≥ |v|): s = 1 − v/(rω), in [0, 2]; above 1 the rim spins forward while the
/// wheel slides back (v < 0), and its shear keeps building. Braking (|v| > |rω|): s is minus
/// the skid i_s = 1 − rω/v (Wong), in (−2, 0); below −1 the rim turns against the travel.
pub fn slip_ratio(rim_speed_mps: f64, ground_speed_mps: f64) -> f64 {
    const REST: f64 = 1e-9;
    let (rw, v) = (rim_speed_mps, ground_speed_mps);
    if rw.abs() < REST && v.abs() < REST {
        return 0.0;
    }
    let s = if rw.abs() >= v.abs() {
        (rw - v) / rw
    } else {
        (rw - v) / v
    };
    if s.is_finite() {
        s.clamp(-SLIP_LIMIT, SLIP_LIMIT)
    } else {
        0.0
    }
}

/// Kinematic bound of [`slip_ratio`]: |s| ≤ 2.
pub const SLIP_LIMIT: f64 = 2.0;

/// The constants of the stress model that depend only on the soil and the wheel: a contact
/// table computes them once for all its nodes.
#[derive(Debug, Clone, Copy)]
pub(crate) struct WheelOnSoil {
    pub(super) radius_m: f64,
    pub(super) width_m: f64,
    pub(super) k: f64,
    pub(super) k_rn: f64,
    pub(super) n: f64,
    pub(super) c: f64,
    pub(super) tan_phi: f64,
    pub(super) r_over_k: f64,
    pub(super) shear_modulus_m: f64,
}

impl WheelOnSoil {
    pub(crate) fn new(soil: &Soil, radius_m: f64, width_m: f64) -> WheelOnSoil {
        WheelOnSoil {
            radius_m,
            width_m,
            k: soil.k_eq(width_m),
            k_rn: soil.k_eq(width_m) * radius_m.powf(soil.n),
            n: soil.n,
            c: soil.cohesion_pa,
            tan_phi: soil.friction_angle_rad().tan(),
            r_over_k: radius_m / soil.shear_modulus_m,
            shear_modulus_m: soil.shear_modulus_m,
        }
    }
}

/// Per-evaluation constants of the stress model.
pub(crate) struct StressModel {
    /// The wheel's and soil's constants.
    pub(super) w: WheelOnSoil,
    pub(super) cos_f: f64,
    pub(super) sin_f: f64,
    /// Shear displacement j/r = arc·(θf − θ) − chord·(sin θf − sin θ) (see [`StressModel::tau`]).
    pub(super) arc: f64,
    pub(super) chord: f64,
    a: ContactAngles,
}

impl StressModel {
    pub(crate) fn new(
        soil: &Soil,
        radius_m: f64,
        width_m: f64,
        a: ContactAngles,
        slip: f64,
    ) -> Self {
        let a = Self::held(a);
        let (sin_f, cos_f) = (a.entry_rad.sin(), a.entry_rad.cos());
        Self::on(
            &WheelOnSoil::new(soil, radius_m, width_m),
            a,
            sin_f,
            cos_f,
            slip,
        )
    }

    /// The model of wheel-on-soil `w` at angles `a` (θm held inside [θr, θf]) whose entry
    /// angle has sine `sin_f` and cosine `cos_f`, at `slip`.
    pub(crate) fn on(w: &WheelOnSoil, a: ContactAngles, sin_f: f64, cos_f: f64, slip: f64) -> Self {
        StressModel {
            w: *w,
            cos_f,
            sin_f,
            arc: if slip < 0.0 { 1.0 + slip } else { 1.0 },
            chord: if slip < 0.0 { 1.0 } else { 1.0 - slip },
            a,
        }
    }

    /// Normal stress σ(θ) (4.9): front region θm ≤ θ ≤ θf, and the rear region mapped onto it.
    #[inline]
    fn sigma(&self, theta: f64) -> f64 {
        self.w.k_rn * self.sinkage_shape(theta)
    }

    /// σ(θ) / r^n: the soil modulus times the bracket of (4.9)/(4.19) raised to n.
    #[inline]
    pub(crate) fn sigma_per_radius_pow_n(&self, theta: f64) -> f64 {
        self.w.k * self.sinkage_shape(theta)
    }

    /// Sinkage exponent n.
    pub(crate) fn n(&self) -> f64 {
        self.w.n
    }

    /// σ (4.9) in the front region θm ≤ θ ≤ θf, from cos θ.
    #[inline]
    fn front_sigma(&self, cos_t: f64) -> f64 {
        let base = cos_t - self.cos_f;
        if base > 0.0 {
            self.w.k_rn * base.powf(self.w.n)
        } else {
            0.0
        }
    }

    /// [cos θ* − cos θf]^n of (4.9), θ* the angle mapped into the front region.
    #[inline]
    fn sinkage_shape(&self, theta: f64) -> f64 {
        let a = &self.a;
        let equivalent = if theta >= a.max_stress_rad || a.max_stress_rad <= a.exit_rad {
            theta
        } else {
            a.entry_rad
                - (theta - a.exit_rad) / (a.max_stress_rad - a.exit_rad)
                    * (a.entry_rad - a.max_stress_rad)
        };
        let base = equivalent.cos() - self.cos_f;
        if base > 0.0 {
            base.powf(self.w.n)
        } else {
            0.0
        }
    }

    /// Shear stress τ(θ) (4.11) with the Janosi exponent's minus sign restored (docs/thesis_errata.md).
    /// For negative shear displacement (braking) the same law acts in reverse, bounded by the
    /// Mohr–Coulomb limit.
    ///
    /// Shear displacement: driving (s ≥ 0), j = r[(θf − θ) − (1 − s)(sin θf − sin θ)] (4.11,
    /// Wong & Reece 1967), where the soil passes the rim at the wheel's spin rate; braking
    /// (s < 0, skid i_s = −s), j = r[(1 − i_s)(θf − θ) − (sin θf − sin θ)] (Wong, *Theory of
    /// Ground Vehicles*, braked wheel), where it passes at the ground speed. Both are
    /// r(θf − θ − sin θf + sin θ) at s = 0; the braking form makes a locked wheel's shear the
    /// distance it slid (docs/contact_regimes.md).
    #[inline]
    fn tau(&self, theta: f64, sin_t: f64, sigma: f64) -> f64 {
        self.tau_with(theta, sin_t, sigma, self.w.r_over_k)
    }

    /// τ(θ) with the rim radius r(θ) of a deformed wheel in the Janosi exponent (4.20).
    #[inline]
    pub(crate) fn tau_at_radius(&self, theta: f64, sin_t: f64, sigma: f64, radius_m: f64) -> f64 {
        self.tau_with(theta, sin_t, sigma, radius_m / self.w.shear_modulus_m)
    }

    #[inline]
    fn tau_with(&self, theta: f64, sin_t: f64, sigma: f64, r_over_k: f64) -> f64 {
        let j = self.arc * (self.a.entry_rad - theta) - self.chord * (self.sin_f - sin_t);
        let limit = self.w.c + sigma * self.w.tan_phi;
        limit * (1.0 - (-r_over_k * j.abs()).exp()).copysign(j)
    }

    /// The contact angles in use (θm held inside [θr, θf]).
    pub(crate) fn angles(&self) -> ContactAngles {
        self.a
    }

    /// `a` with θm held inside [θr, θf], as the stress model uses it.
    pub(crate) fn held(a: ContactAngles) -> ContactAngles {
        ContactAngles {
            max_stress_rad: a.max_stress_rad.max(a.exit_rad).min(a.entry_rad),
            ..a
        }
    }
}

/// Normal stress σ(θ) at `theta` (4.9), Pa.
pub fn normal_stress(soil: &Soil, wheel: &Wheel, a: ContactAngles, slip: f64, theta: f64) -> f64 {
    StressModel::new(soil, wheel.radius_m, wheel.width_m, a, slip).sigma(theta)
}

/// Shear stress τ(θ) at `theta` (4.11, erratum applied), Pa.
pub fn shear_stress(soil: &Soil, wheel: &Wheel, a: ContactAngles, slip: f64, theta: f64) -> f64 {
    let m = StressModel::new(soil, wheel.radius_m, wheel.width_m, a, slip);
    let s = m.sigma(theta);
    m.tau(theta, theta.sin(), s)
}

/// Drawbar pull, vertical force and resistive torque of a rigid wheel (4.12–4.14) for the
/// given contact angles and slip, by Gauss–Legendre quadrature on [θr, θm] and [θm, θf],
/// four nodes at a time ([`super::rigid_quadrature`]).
pub fn rigid_forces(soil: &Soil, wheel: &Wheel, a: ContactAngles, slip: f64) -> WheelForces {
    let Some(nodes) = stress_nodes(soil, a) else {
        return WheelForces::default();
    };
    let on_soil = WheelOnSoil::new(soil, wheel.radius_m, wheel.width_m);
    rigid_forces_on(&on_soil, slip, &nodes)
}

/// The wheel-independent nodes of [`rigid_forces`] on `soil` at angles `a` (`None` without
/// contact, θf ≤ θr): one soil's contact tables share them.
pub(crate) fn stress_nodes(soil: &Soil, a: ContactAngles) -> Option<StressNodes> {
    (a.entry_rad > a.exit_rad).then(|| StressNodes::new(StressModel::held(a), soil.n))
}

/// [`rigid_forces`] of the wheel of `w` at `slip` on the nodes [`stress_nodes`] made for its
/// soil and the contact angles (bit for bit the same).
pub(crate) fn rigid_forces_on(w: &WheelOnSoil, slip: f64, nodes: &StressNodes) -> WheelForces {
    let (sin_f, cos_f) = nodes.entry_sin_cos();
    let m = StressModel::on(w, nodes.angles(), sin_f, cos_f, slip);
    let [fx, fz, t] = super::rigid_quadrature::integrals(&m, nodes);
    let (r, b) = (w.radius_m, w.width_m);
    WheelForces {
        drawbar_pull_n: r * b * fx,
        vertical_n: r * b * fz,
        torque_nm: r * r * b * t,
    }
}

/// [`rigid_forces`] one node at a time with the platform's libm: the same quadrature, kept as
/// the oracle of the vectorised one (they agree to about 1e-14 of the load) and as the
/// benches' fixed unit of work (the evaluation the performance targets were first stated in).
///
/// The rear region of (4.9) maps θ ∈ [θr, θm] linearly onto [θf, θm], which takes the rear
/// segment's node i to the front segment's node ORDER − 1 − i: the rear normal stresses are
/// the front ones in reverse order, so σ is computed once per node pair.
pub fn rigid_forces_scalar(soil: &Soil, wheel: &Wheel, a: ContactAngles, slip: f64) -> WheelForces {
    if a.entry_rad <= a.exit_rad {
        return WheelForces::default();
    }
    let m = StressModel::new(soil, wheel.radius_m, wheel.width_m, a, slip);
    let a = m.angles();
    let (mut fx, mut fz, mut t) = (0.0, 0.0, 0.0);
    let mut add = |theta: f64, w: f64, sin_t: f64, cos_t: f64, sigma: f64| {
        let tau = m.tau(theta, sin_t, sigma);
        fx += w * (tau * cos_t - sigma * sin_t);
        fz += w * (tau * sin_t + sigma * cos_t);
        t += w * tau;
    };
    let mut front = [0.0; quadrature::ORDER];
    quadrature::for_each_node_indexed(a.max_stress_rad, a.entry_rad, |i, theta, w| {
        let (sin_t, cos_t) = theta.sin_cos();
        front[i] = m.front_sigma(cos_t);
        add(theta, w, sin_t, cos_t, front[i]);
    });
    if a.max_stress_rad > a.exit_rad {
        quadrature::for_each_node_indexed(a.exit_rad, a.max_stress_rad, |i, theta, w| {
            let (sin_t, cos_t) = theta.sin_cos();
            add(theta, w, sin_t, cos_t, front[quadrature::ORDER - 1 - i]);
        });
    }
    let (r, b) = (wheel.radius_m, wheel.width_m);
    WheelForces {
        drawbar_pull_n: r * b * fx,
        vertical_n: r * b * fz,
        torque_nm: r * r * b * t,
    }
}

/// Load carried at static contact angle θs (right side of 4.5):
/// r^(n+1)(kc + kφ b) ∫_{−θs}^{θs} (cos θ − cos θs)^n cos θ dθ.
pub fn static_load(soil: &Soil, wheel: &Wheel, theta_s: f64) -> f64 {
    let (r, b, n) = (wheel.radius_m, wheel.width_m, soil.n);
    let cs = theta_s.cos();
    let half = quadrature::integrate(0.0, theta_s, |t| {
        let base = t.cos() - cs;
        if base > 0.0 {
            base.powf(n) * t.cos()
        } else {
            0.0
        }
    });
    r.powf(n + 1.0) * (soil.kc + soil.kphi * b) * 2.0 * half
}

/// Static contact angle θs for vertical load `load_n` (4.5), by Brent's method on
/// (0, [`MAX_ENTRY_RAD`]] instead of the thesis's 0.001 rad stepping.
pub fn static_contact_angle(soil: &Soil, wheel: &Wheel, load_n: f64) -> Result<f64> {
    positive("wheel load_n", load_n)?;
    solve_angle(load_n, "static contact angle", |t| {
        static_load(soil, wheel, t)
    })
}

/// Static sinkage hs = r(1 − cos θs) (4.6).
pub fn static_sinkage(soil: &Soil, wheel: &Wheel, load_n: f64) -> Result<f64> {
    Ok(sinkage_from_entry(
        wheel.radius_m,
        static_contact_angle(soil, wheel, load_n)?,
    ))
}

/// A wheel in vertical equilibrium: the soil carries its load at this entry angle.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Equilibrium {
    pub angles: ContactAngles,
    pub sinkage_m: f64,
    pub slip: f64,
    pub forces: WheelForces,
}

/// Solves for the entry angle at which `forces(θf)` carries `load_n` vertically, with any
/// force model (rigid or elastic) given as a closure of the entry angle.
pub fn equilibrium_with(
    load_n: f64,
    radius_m: f64,
    slip: f64,
    forces: impl Fn(f64) -> (ContactAngles, WheelForces),
) -> Result<Equilibrium> {
    positive("wheel load_n", load_n)?;
    in_range("slip", slip, -SLIP_LIMIT, SLIP_LIMIT)?;
    let (entry, (angles, f)) = solve_angle_with(load_n, "equilibrium entry angle", |t| {
        let (a, f) = forces(t);
        Ok((f.vertical_n, (a, f)))
    })?;
    Ok(Equilibrium {
        angles,
        sinkage_m: sinkage_from_entry(radius_m, entry),
        slip,
        forces: f,
    })
}

/// Equilibrium of a rigid wheel on level, undisturbed soil at slip `slip`.
pub fn rigid_equilibrium(
    soil: &Soil,
    wheel: &Wheel,
    load_n: f64,
    slip: f64,
) -> Result<Equilibrium> {
    equilibrium_with(load_n, wheel.radius_m, slip, |t| {
        let a = ContactAngles::from_entry(soil, t, slip);
        (a, rigid_forces(soil, wheel, a, slip))
    })
}

/// Smallest angle the solvers search, rad.
const MIN_ANGLE_RAD: f64 = 1e-9;

/// Lower end of the solvers' first bracket, rad (0.06°): below it only tiny loads, searched
/// in a second bracket. Far from 1e-9, the residual stays nearly linear in ln θ.
const SMALL_ANGLE_RAD: f64 = 1e-3;

/// The angle solvers stop when |ln Fz − ln W| falls below this (relative load error 1e-9),
/// or when the bracket on ln θ is narrower than [`LN_ANGLE_TOL`].
const LN_LOAD_TOL: f64 = 1e-9;

/// Bracket width on ln θ at which the solvers stop: a relative angle error of 1e-10.
const LN_ANGLE_TOL: f64 = 1e-10;

/// Largest |ln Fz − ln W| accepted at the solver's answer (relative load error 1e-6).
const LN_LOAD_ACCEPT: f64 = 1e-6;

/// Residual standing in for a load model that failed at this angle.
const OVERLOAD_RESIDUAL: f64 = 1e3;

/// Stopping rule of the angle solvers (for `roots`).
struct AngleConvergency;

impl roots::Convergency<f64> for AngleConvergency {
    fn is_root_found(&mut self, y: f64) -> bool {
        y.abs() < LN_LOAD_TOL
    }
    fn is_converged(&mut self, x1: f64, x2: f64) -> bool {
        (x1 - x2).abs() < LN_ANGLE_TOL
    }
    fn is_iteration_limit_reached(&mut self, iter: usize) -> bool {
        iter > 200
    }
}

/// Finds θ in (0, MAX_ENTRY_RAD] with `load(θ) = target`, `load` rising from 0.
fn solve_angle(target: f64, what: &str, load: impl Fn(f64) -> f64) -> Result<f64> {
    solve_angle_with(target, what, |t| Ok((load(t), ()))).map(|(t, _)| t)
}

/// Finds θ in (0, MAX_ENTRY_RAD] at which `eval(θ) = (load, payload)` carries `target`, and
/// returns θ with its payload. `eval` may fail (the elastic rim solve): a failure counts as
/// "more than enough load", as it happens only far above the target (a rim deflected past its
/// limit).
///
/// The Illinois variant of regula falsi (`roots`, bracketing, one evaluation per step) on
/// u = ln θ with residual ln Fz − ln W: the load grows roughly like θ^(2n+1), so the residual
/// is nearly linear in u and the secant steps land in a few evaluations. The previous solver
/// (roots' Brent on θ itself, eps 1e-10) needed about twenty, partly because that crate's
/// Brent evaluates the function twice per iteration.
pub(crate) fn solve_angle_with<T>(
    target: f64,
    what: &str,
    eval: impl Fn(f64) -> Result<(f64, T)>,
) -> Result<(f64, T)> {
    let ln_target = target.ln();
    let mut last: Option<(f64, f64, T)> = None;
    let mut residual = |u: f64| {
        let theta = u.exp();
        match eval(theta) {
            // Fz ≤ 0 (possible at tiny angles with strong cohesion) counts as "too little".
            Ok((fz, payload)) if !fz.is_nan() => {
                let r = fz.max(f64::MIN_POSITIVE).ln() - ln_target;
                last = Some((u, r, payload));
                r
            }
            _ => OVERLOAD_RESIDUAL,
        }
    };
    // First bracket [SMALL_ANGLE_RAD, MAX]; only for tiny loads [MIN_ANGLE_RAD, SMALL].
    let (lo, mid, hi) = (MIN_ANGLE_RAD.ln(), SMALL_ANGLE_RAD.ln(), MAX_ENTRY_RAD.ln());
    let found = match roots::find_root_regula_falsi(mid, hi, &mut residual, &mut AngleConvergency) {
        Err(roots::SearchError::NoBracketing) => {
            roots::find_root_regula_falsi(lo, mid, &mut residual, &mut AngleConvergency)
        }
        other => other,
    };
    let u = match found {
        Ok(u) if u.is_finite() => u,
        Ok(_)
        | Err(roots::SearchError::NoConvergency)
        | Err(roots::SearchError::ZeroDerivative) => {
            return Err(Error::NoSolution(format!(
                "{what} for {target:.1} N: the solver did not converge"
            )))
        }
        Err(roots::SearchError::NoBracketing) => {
            return Err(Error::NoSolution(format!(
                "{what}: the soil cannot carry {target:.1} N on this wheel before the entry \
                 angle reaches {:.0}° (the wheel would be buried), or the load is too small \
                 to resolve",
                MAX_ENTRY_RAD.to_degrees()
            )))
        }
    };
    let theta = u.exp();
    let (miss, payload) = match last {
        Some((lu, r, p)) if lu == u => (r.abs(), Ok(p)),
        _ => match eval(theta) {
            Ok((fz, p)) => ((fz.max(f64::MIN_POSITIVE).ln() - ln_target).abs(), Ok(p)),
            Err(e) => (f64::INFINITY, Err(e)),
        },
    };
    // A jump over the target (the model failing right above it) leaves a large residual.
    if miss.is_nan() || miss > LN_LOAD_ACCEPT {
        return Err(Error::NoSolution(format!(
            "{what} for {target:.1} N: no angle carries the load (the load model fails or jumps \
             near it, e.g. an elastic rim too soft; residual {miss:.1e})"
        )));
    }
    payload.map(|p| (theta, p))
}
