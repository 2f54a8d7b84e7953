//! Rigid wheel (thesis 4.1–4.14 with the errata in docs/thesis_errata.md) against independent integrations,
//! closed forms and physical laws.

use wheel_reconfig::physics::contact::{
    exit_angle, rigid_equilibrium, rigid_forces, shear_stress, sinkage_from_entry,
    static_contact_angle, static_load, ContactAngles, Wheel,
};
use wheel_reconfig::physics::Soil;

/// Composite Simpson rule with `m` (even) intervals: error O(h^4) for smooth integrands and
/// O(h^(1+n)) next to an endpoint where the integrand vanishes like x^n.
fn simpson(a: f64, b: f64, m: usize, f: impl Fn(f64) -> f64) -> f64 {
    let h = (b - a) / m as f64;
    let mut s = f(a) + f(b);
    for i in 1..m {
        let x = a + h * i as f64;
        s += if i % 2 == 1 { 4.0 } else { 2.0 } * f(x);
    }
    s * h / 3.0
}

/// ∫ f over [a, b] with the substitution θ = b − (b − a)·v², which turns an endpoint
/// behaviour (b − θ)^n into v^(2n+1) (smoother), then Simpson.
fn simpson_to_end(a: f64, b: f64, m: usize, f: impl Fn(f64) -> f64) -> f64 {
    let l = b - a;
    simpson(0.0, 1.0, m, |v| f(b - l * v * v) * 2.0 * l * v)
}

fn soils() -> Vec<Soil> {
    Soil::builtins().unwrap()
}

/// Independent (4.9): σ(θ) for given angles.
fn sigma(soil: &Soil, w: &Wheel, a: &ContactAngles, t: f64) -> f64 {
    let (tf, tr, tm) = (a.entry_rad, a.exit_rad, a.max_stress_rad);
    let e = if t >= tm {
        t
    } else {
        tf - (t - tr) / (tm - tr) * (tf - tm)
    };
    let base = e.cos() - tf.cos();
    if base <= 0.0 {
        return 0.0;
    }
    w.radius_m.powf(soil.n) * (soil.kc / w.width_m + soil.kphi) * base.powf(soil.n)
}

/// Independent (4.11) with the Janosi minus sign restored. Shear displacement: Wong & Reece
/// for driving (s ≥ 0, including s > 1 when the wheel slides back while spinning forward),
/// Wong's braked wheel with skid i_s = −s for s < 0: j = r[(1 − i_s)(θf − θ) − (sin θf − sin θ)].
fn tau(soil: &Soil, w: &Wheel, a: &ContactAngles, s: f64, t: f64) -> f64 {
    let tf = a.entry_rad;
    let j = if s >= 0.0 {
        w.radius_m * (tf - t - (1.0 - s) * (tf.sin() - t.sin()))
    } else {
        let skid = -s;
        w.radius_m * ((1.0 - skid) * (tf - t) - (tf.sin() - t.sin()))
    };
    let lim = soil.cohesion_pa + sigma(soil, w, a, t) * soil.friction_angle_deg.to_radians().tan();
    lim * (1.0 - (-j.abs() / soil.shear_modulus_m).exp()) * j.signum()
}

/// (Fx, Fz, T) by (4.12)–(4.14) with Simpson on [θr, θm] and [θm, θf], each split at its
/// midpoint so that the endpoint substitution reaches every zero of σ.
fn reference_forces(soil: &Soil, w: &Wheel, a: &ContactAngles, s: f64) -> [f64; 3] {
    let mut out = [0.0; 3];
    let (r, b) = (w.radius_m, w.width_m);
    let integrands: [&dyn Fn(f64) -> f64; 3] = [
        &|t| r * b * (tau(soil, w, a, s, t) * t.cos() - sigma(soil, w, a, t) * t.sin()),
        &|t| r * b * (tau(soil, w, a, s, t) * t.sin() + sigma(soil, w, a, t) * t.cos()),
        &|t| r * r * b * tau(soil, w, a, s, t),
    ];
    let (tr, tm, tf) = (a.exit_rad, a.max_stress_rad, a.entry_rad);
    for (k, g) in integrands.iter().enumerate() {
        let m1 = 0.5 * (tr + tm);
        let m2 = 0.5 * (tm + tf);
        // σ vanishes at θr (rear mapping reaches θf there) and at θf.
        out[k] = -simpson_to_end(m1, tr, 4000, g)
            + simpson(m1, tm, 4000, g)
            + simpson(tm, m2, 4000, g)
            + simpson_to_end(m2, tf, 4000, g);
    }
    out
}

/// Gauss–Legendre with N nodes integrates f(x) = x^n·(smooth) on [0, L] with relative error
/// of order N^(−2(n+1)) (the rule is exact to degree 2N − 1; an endpoint zero of order n
/// limits it to that rate). With N = 12 this is the bound the model must meet.
fn gl_bound(n: f64) -> f64 {
    12f64.powf(-2.0 * (n + 1.0))
}

fn wheel() -> Wheel {
    Wheel::new(0.15, 0.2).unwrap()
}

#[test]
fn static_angle_carries_its_load_by_independent_simpson() {
    let w = wheel();
    for soil in soils() {
        for load in [20.0, 100.0, 400.0] {
            let ts = static_contact_angle(&soil, &w, load).unwrap();
            let n = soil.n;
            let k = soil.kc + soil.kphi * w.width_m;
            // (4.5), symmetric integrand: twice the half integral.
            let reference = w.radius_m.powf(n + 1.0)
                * k
                * 2.0
                * simpson_to_end(0.0, ts, 20_000, |t| {
                    (t.cos() - ts.cos()).max(0.0).powf(n) * t.cos()
                });
            let err = (reference - load).abs() / load;
            assert!(
                err <= gl_bound(n),
                "{} at {load} N: θs = {ts} carries {reference} N (rel. err {err:e} > {:e})",
                soil.name,
                gl_bound(n)
            );
            // (4.6)
            let hs = wheel_reconfig::physics::contact::static_sinkage(&soil, &w, load).unwrap();
            assert!((hs - w.radius_m * (1.0 - ts.cos())).abs() < 1e-15);
        }
    }
}

#[test]
fn static_angle_matches_closed_form_for_n_equal_one() {
    // n = 1: ∫_{−θs}^{θs} (cos θ − cos θs) cos θ dθ = θs − sin θs cos θs.
    let w = wheel();
    let mut soil = Soil::builtin("dry_sand").unwrap();
    soil.n = 1.0;
    for load in [5.0, 50.0, 150.0, 600.0] {
        let ts = static_contact_angle(&soil, &w, load).unwrap();
        let closed =
            w.radius_m.powi(2) * (soil.kc + soil.kphi * w.width_m) * (ts - ts.sin() * ts.cos());
        let err = (closed - load).abs() / load;
        assert!(
            err < 1e-8,
            "load {load}: closed form gives {closed} (rel. err {err:e})"
        );
    }
}

#[test]
fn rigid_forces_match_independent_high_resolution_integration() {
    let w = wheel();
    for soil in soils() {
        let bound = gl_bound(soil.n);
        for entry_deg in [5.0, 15.0, 30.0] {
            for s in [-1.5, -0.9, -0.4, 0.0, 0.3, 0.9, 1.25] {
                let a = ContactAngles::from_entry(&soil, f64::to_radians(entry_deg), s);
                let f = rigid_forces(&soil, &w, a, s);
                let [fx, fz, t] = reference_forces(&soil, &w, &a, s);
                // Fx and T can pass through zero: measure them against the load scale Fz.
                let e = [
                    (f.drawbar_pull_n - fx).abs() / fz,
                    (f.vertical_n - fz).abs() / fz,
                    (f.torque_nm - t).abs() / (w.radius_m * fz),
                ];
                for (k, err) in e.iter().enumerate() {
                    assert!(
                        *err <= bound,
                        "{} θf = {entry_deg}° s = {s}: component {k} rel. err {err:e} > {bound:e}",
                        soil.name
                    );
                }
            }
        }
    }
}

#[test]
fn janosi_shear_is_forward_for_positive_slip() {
    // SPEC erratum: τ = τmax(1 − e^(−j r/K)); j ≥ s(θf − θ) ≥ 0 for s ≥ 0, so 0 ≤ τ ≤ τmax.
    // The printed exponent (no minus sign) would make τ negative.
    let w = wheel();
    for soil in soils() {
        let a = ContactAngles::from_entry(&soil, 0.4, 0.5);
        for i in 1..20 {
            let t = a.exit_rad + (a.entry_rad - a.exit_rad) * i as f64 / 20.0;
            let tau_model = shear_stress(&soil, &w, a, 0.5, t);
            let lim = soil.cohesion_pa
                + sigma(&soil, &w, &a, t) * soil.friction_angle_deg.to_radians().tan();
            assert!(
                tau_model > 0.0 && tau_model <= lim,
                "{}: τ({t}) = {tau_model}",
                soil.name
            );
            assert!((tau_model - tau(&soil, &w, &a, 0.5, t)).abs() <= 1e-9 * lim);
        }
    }
}

#[test]
fn exit_angle_is_behind_the_vertical() {
    // (4.8) with the erratum: cos θr = 1 − λ(1 − cos θf), θr ≤ 0.
    for (lambda, tf) in [(1.0, 0.3), (0.5, 0.6), (0.0, 0.4), (1.5, 0.2)] {
        let tr: f64 = exit_angle(lambda, tf);
        assert!(tr <= 0.0);
        assert!((tr.cos() - (1.0 - lambda * (1.0 - f64::cos(tf)))).abs() < 1e-12);
    }
    assert!((exit_angle(1.0, 0.3) + 0.3).abs() < 1e-12);
    assert_eq!(exit_angle(0.0, 0.3), 0.0);
}

#[test]
fn max_stress_angle_is_reported_inside_the_patch() {
    // a0 + a1·s = 1.45 would put θm ahead of θf; (4.9) then has σ ≡ 0 either way, but the
    // reported angle must lie in [θr, θf].
    let mut wild = Soil::builtin("sandy_loam").unwrap();
    wild.a0 = 1.0;
    wild.a1 = 0.5;
    let a = ContactAngles::from_entry(&wild, 0.3, 0.9);
    assert_eq!(a.max_stress_rad, 0.3);
    wild.a0 = 0.0;
    wild.a1 = -0.5;
    wild.lambda = 0.0;
    let a = ContactAngles::from_entry(&wild, 0.3, 0.9);
    assert_eq!(a.max_stress_rad, a.exit_rad);
}

#[test]
fn equilibrium_carries_the_load() {
    let w = wheel();
    for soil in soils() {
        for load in [10.0, 100.0, 500.0] {
            for s in [-0.5, 0.0, 0.2, 0.9] {
                let eq = rigid_equilibrium(&soil, &w, load, s).unwrap();
                let err = (eq.forces.vertical_n - load).abs() / load;
                assert!(
                    err < 1e-6,
                    "{} {load} N s={s}: Fz = {}",
                    soil.name,
                    eq.forces.vertical_n
                );
                assert!(
                    (eq.sinkage_m - sinkage_from_entry(w.radius_m, eq.angles.entry_rad)).abs()
                        < 1e-15
                );
            }
        }
    }
}

/// Closed forms of rb∫σ sinθ and rb∫σ cosθ for n = 1 (4.9 front and mapped rear regions).
fn frictionless_closed_form(soil: &Soil, w: &Wheel, a: &ContactAngles) -> (f64, f64) {
    let (tf, tr, tm) = (a.entry_rad, a.exit_rad, a.max_stress_rad);
    let cf = tf.cos();
    let k = w.radius_m * (soil.kc / w.width_m + soil.kphi);
    // front: ∫(cosθ − cf) sinθ = [sin²θ/2 + cf cosθ], ∫(cosθ − cf) cosθ = [θ/2 + sin2θ/4 − cf sinθ]
    let fs = |t: f64| t.sin().powi(2) / 2.0 + cf * t.cos();
    let fc = |t: f64| t / 2.0 + (2.0 * t).sin() / 4.0 - cf * t.sin();
    // rear: cos(c0 − qθ) with q = (θf − θm)/(θm − θr), c0 = θf + qθr
    let q = (tf - tm) / (tm - tr);
    let c0 = tf + q * tr;
    let rs = |t: f64| {
        -((1.0 - q) * t + c0).cos() / (2.0 * (1.0 - q))
            - ((1.0 + q) * t - c0).cos() / (2.0 * (1.0 + q))
            + cf * t.cos()
    };
    let rc = |t: f64| {
        ((1.0 + q) * t - c0).sin() / (2.0 * (1.0 + q))
            + ((1.0 - q) * t + c0).sin() / (2.0 * (1.0 - q))
            - cf * t.sin()
    };
    let sin_int = fs(tf) - fs(tm) + rs(tm) - rs(tr);
    let cos_int = fc(tf) - fc(tm) + rc(tm) - rc(tr);
    let rb = w.radius_m * w.width_m;
    (-rb * k * sin_int, rb * k * cos_int)
}

#[test]
fn frictionless_soil_has_no_torque_and_closed_form_compaction_resistance() {
    // c = 0, φ = 0 ⇒ τ ≡ 0 ⇒ T = 0 and Fx = −rb∫σ sinθ (pure compaction resistance).
    let w = wheel();
    for name in Soil::builtin_names() {
        let mut soil = Soil::builtin(name).unwrap();
        soil.cohesion_pa = 0.0;
        soil.friction_angle_deg = 0.0;
        soil.n = 1.0;
        for (load, s) in [(50.0, 0.0), (150.0, 0.3), (300.0, 0.8)] {
            let eq = rigid_equilibrium(&soil, &w, load, s).unwrap();
            assert_eq!(eq.forces.torque_nm, 0.0);
            let (fx, fz) = frictionless_closed_form(&soil, &w, &eq.angles);
            let bound = gl_bound(1.0);
            assert!(
                (fz - load).abs() / load <= bound,
                "{name}: closed-form Fz {fz} vs {load}"
            );
            assert!(fx < 0.0);
            assert!(
                (eq.forces.drawbar_pull_n - fx).abs() / fx.abs() <= bound,
                "{name}: Fx {} vs closed form {fx}",
                eq.forces.drawbar_pull_n
            );
        }
    }
}

#[test]
fn drawbar_pull_rises_with_slip_on_every_thesis_soil() {
    let w = wheel();
    for soil in soils() {
        let mut last = f64::NEG_INFINITY;
        for i in 0..=18 {
            let s = 0.05 * i as f64;
            let fx = rigid_equilibrium(&soil, &w, 100.0, s)
                .unwrap()
                .forces
                .drawbar_pull_n;
            assert!(fx > last, "{}: Fx({s}) = {fx} not above {last}", soil.name);
            last = fx;
        }
    }
}

#[test]
fn zero_slip_gives_compaction_resistance_and_little_torque() {
    // s = 0, λ = 1: j = r[θf − θ − (sinθf − sinθ)] ≥ 0 is third order in the angles, so the
    // shear (and T) is small but not negative, and the normal stress leaves a resistance Fx ≤ 0.
    let w = wheel();
    for soil in soils() {
        assert_eq!(soil.lambda, 1.0);
        let eq0 = rigid_equilibrium(&soil, &w, 100.0, 0.0).unwrap();
        let eq5 = rigid_equilibrium(&soil, &w, 100.0, 0.5).unwrap();
        assert!(
            eq0.forces.drawbar_pull_n <= 0.0,
            "{}: Fx(0) = {}",
            soil.name,
            eq0.forces.drawbar_pull_n
        );
        assert!(eq0.forces.torque_nm >= 0.0);
        assert!(
            eq0.forces.torque_nm < 0.15 * eq5.forces.torque_nm
                && eq0.forces.torque_nm < 0.05 * w.radius_m * 100.0,
            "{}: T(0) = {} vs T(0.5) = {}",
            soil.name,
            eq0.forces.torque_nm,
            eq5.forces.torque_nm
        );
    }
}

#[test]
fn impossible_load_is_an_error_not_a_panic() {
    let w = wheel();
    let soil = Soil::builtin("dry_sand").unwrap();
    let e = rigid_equilibrium(&soil, &w, 1e9, 0.2)
        .unwrap_err()
        .to_string();
    assert!(e.contains("cannot carry"), "{e}");
    assert!(rigid_equilibrium(&soil, &w, f64::NAN, 0.2).is_err());
    assert!(rigid_equilibrium(&soil, &w, 100.0, 2.5).is_err());
    assert!(static_contact_angle(&soil, &w, -1.0).is_err());
}

#[test]
fn tiny_loads_are_solved_below_the_first_bracket() {
    // The solver brackets [1e-3 rad, 80°] first; lighter loads need the second bracket.
    let w = wheel();
    let soil = Soil::builtin("dry_sand").unwrap();
    for load in [1e-7, 1e-4, 1e-2] {
        let eq = rigid_equilibrium(&soil, &w, load, 0.3).unwrap();
        assert!(
            (eq.forces.vertical_n - load).abs() <= 1e-6 * load,
            "{load}: {eq:?}"
        );
        let ts = static_contact_angle(&soil, &w, load).unwrap();
        assert!((static_load(&soil, &w, ts) - load).abs() <= 1e-6 * load);
    }
    let eq = rigid_equilibrium(&soil, &w, 1e-7, 0.3).unwrap();
    assert!(eq.angles.entry_rad < 1e-3, "{eq:?}");
}

/// Braking (defect: the driving form of j with the braking slip underestimated the braking
/// pull): a locked wheel's shear displacement at the rear of the patch is the distance the
/// soil slid under it, r(sin θf − sin θr), and the braking pull at equilibrium matches an
/// independent Simpson integration of Wong's braked-wheel form, solved for the load by
/// bisection.
#[test]
fn braking_pull_follows_the_skid_form_at_equilibrium() {
    let w = wheel();
    for name in ["dry_sand", "mars_simulant"] {
        let soil = Soil::builtin(name).unwrap();
        for s in [-0.2, -0.5, -0.9] {
            let load = 100.0;
            let eq = rigid_equilibrium(&soil, &w, load, s).unwrap();
            let (mut lo, mut hi) = (1e-3, 1.2);
            for _ in 0..80 {
                let mid = 0.5 * (lo + hi);
                let a = ContactAngles::from_entry(&soil, mid, s);
                if reference_forces(&soil, &w, &a, s)[1] > load {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            let a = ContactAngles::from_entry(&soil, 0.5 * (lo + hi), s);
            let [fx, _, t] = reference_forces(&soil, &w, &a, s);
            let err = (eq.forces.drawbar_pull_n - fx).abs() / fx.abs();
            assert!(
                err < 2e-3,
                "{name} s = {s}: drawbar pull {} vs independent {fx} (rel. {err:e})",
                eq.forces.drawbar_pull_n
            );
            assert!((eq.forces.torque_nm - t).abs() < 2e-3 * t.abs());
        }
    }
    // Locked wheel: τ at the exit angle follows j = −r(sin θf − sin θr).
    let soil = Soil::builtin("dry_sand").unwrap();
    let a = ContactAngles::from_entry(&soil, 0.4, -1.0);
    let slid = w.radius_m * (a.entry_rad.sin() - a.exit_rad.sin());
    let t = a.exit_rad + 1e-9;
    let sigma_r = sigma(&soil, &w, &a, t);
    let lim = soil.cohesion_pa + sigma_r * soil.friction_angle_deg.to_radians().tan();
    let want = -lim * (1.0 - (-slid / soil.shear_modulus_m).exp());
    let got = shear_stress(&soil, &w, a, -1.0, t);
    assert!((got - want).abs() < 1e-6 * lim, "{got} vs {want}");
}

/// A wheel spinning forward while it slides back (slip above 1) keeps building shear: on
/// sandy loam its pull at slip 1.25 exceeds the one at slip 1 and the tan 21° = 0.384 of the
/// load that a 21° grade needs (the clamp at 1 had capped it below).
#[test]
fn slip_above_one_builds_more_pull_than_full_slip() {
    let w = wheel();
    let soil = Soil::builtin("sandy_loam").unwrap();
    let load = 71.0;
    let at = |s: f64| {
        rigid_equilibrium(&soil, &w, load, s)
            .unwrap()
            .forces
            .drawbar_pull_n
            / load
    };
    let (one, more) = (at(1.0), at(1.25));
    assert!(more > one, "{more} vs {one}");
    assert!(
        more > 21f64.to_radians().tan(),
        "DP/N at slip 1.25 = {more}"
    );
    assert!(one < 21f64.to_radians().tan(), "DP/N at slip 1 = {one}");
}

/// Why the 20° sandy-loam cells are beyond reach (README): a wheel carries W cos 20° of its
/// W = 71 N share and must pull W sin 20°. It sinks more than 1 mm, yet r ≤ 0.15 m never pulls
/// enough at any slip below 1, and the largest candidate only near full slip.
#[test]
fn sandy_loam_twenty_degrees_needs_near_full_slip() {
    let soil = Soil::builtin("sandy_loam").unwrap();
    let (w_share, grade) = (71.0, 20f64.to_radians());
    let need = w_share * grade.sin();
    let first_slip = |r: f64| {
        let w = Wheel::new(r, 0.35 - r).unwrap();
        let mut sink = f64::MAX;
        let mut hit = None;
        for k in 0..100 {
            let s = k as f64 * 0.01;
            let eq = rigid_equilibrium(&soil, &w, w_share * grade.cos(), s).unwrap();
            sink = sink.min(eq.sinkage_m);
            if hit.is_none() && eq.forces.drawbar_pull_n >= need {
                hit = Some(s);
            }
        }
        (hit, sink)
    };
    for r in [0.13, 0.14, 0.15] {
        let (hit, sink) = first_slip(r);
        assert!(hit.is_none(), "r = {r}: reaches W sin 20° at slip {hit:?}");
        assert!(sink > 1e-3, "r = {r}: sinks {sink} m");
    }
    let (hit, _) = first_slip(0.17);
    assert!(hit.is_some_and(|s| s >= 0.9), "r = 0.17: {hit:?}");
}
