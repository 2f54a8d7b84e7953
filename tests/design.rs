//! Chapter-3 design optimisation: the optimiser on closed-form problems, the trafficability
//! geometry, load equalisation, the thesis's Tables 3.4/3.5, and scenario-file errors.

use nalgebra::{Matrix3, Rotation2, Vector2, Vector3};
use std::path::Path;
use wheel_reconfig::design::{self, Scenario, SearchSettings};

fn boxed(lo: Vec<f64>, hi: Vec<f64>) -> impl Fn(&[f64]) -> Vec<f64> {
    move |u: &[f64]| {
        u.iter()
            .zip(lo.iter().zip(&hi))
            .map(|(x, (l, h))| x.clamp(*l, *h))
            .collect()
    }
}

/// Shifted quadratic with its minimum inside the box: found exactly.
#[test]
fn nelder_mead_finds_interior_quadratic_minimum() {
    let f = |p: &[f64]| (p[0] - 0.3).powi(2) + 2.0 * (p[1] + 0.2).powi(2) + 5.0;
    let proj = boxed(vec![-1.0, -1.0], vec![1.0, 1.0]);
    let (x, c, _) = design::minimize_projected(
        &f,
        &proj,
        &[0.8, 0.8],
        &[0.2, 0.2],
        SearchSettings::default(),
    )
    .unwrap();
    assert!(
        (x[0] - 0.3).abs() < 1e-5 && (x[1] + 0.2).abs() < 1e-5,
        "{x:?}"
    );
    assert!((c - 5.0).abs() < 1e-9, "{c}");
}

/// Separable quadratic whose free minimum (2, 0.5) lies outside the box [−1, 1]²: the
/// constrained minimum is the clamp (1, 0.5), on the boundary.
#[test]
fn nelder_mead_finds_boundary_quadratic_minimum() {
    let f = |p: &[f64]| (p[0] - 2.0).powi(2) + (p[1] - 0.5).powi(2);
    let proj = boxed(vec![-1.0, -1.0], vec![1.0, 1.0]);
    let (x, c, _) = design::minimize_projected(
        &f,
        &proj,
        &[0.0, 0.0],
        &[0.3, 0.3],
        SearchSettings::default(),
    )
    .unwrap();
    assert!(
        (x[0] - 1.0).abs() < 1e-9 && (x[1] - 0.5).abs() < 1e-5,
        "{x:?}"
    );
    assert!((c - 1.0).abs() < 1e-8, "{c}");
}

/// Rosenbrock: free minimum (1, 1); on x ≤ 0.5 the minimum is (0.5, 0.25) (y = x² makes the
/// second term vanish and (1 − x)² falls towards the bound).
#[test]
fn nelder_mead_solves_rosenbrock_free_and_constrained() {
    let f = |p: &[f64]| (1.0 - p[0]).powi(2) + 100.0 * (p[1] - p[0] * p[0]).powi(2);
    let free = boxed(vec![-2.0, -2.0], vec![2.0, 2.0]);
    let (x, _, _) = design::minimize_projected(
        &f,
        &free,
        &[-1.2, 1.0],
        &[0.5, 0.5],
        SearchSettings::default(),
    )
    .unwrap();
    assert!(
        (x[0] - 1.0).abs() < 1e-4 && (x[1] - 1.0).abs() < 1e-4,
        "{x:?}"
    );
    let capped = boxed(vec![-2.0, -2.0], vec![0.5, 2.0]);
    let (x, c, _) = design::minimize_projected(
        &f,
        &capped,
        &[-1.2, 1.0],
        &[0.5, 0.5],
        SearchSettings::default(),
    )
    .unwrap();
    assert!(
        (x[0] - 0.5).abs() < 1e-7 && (x[1] - 0.25).abs() < 1e-4,
        "{x:?}"
    );
    assert!((c - 0.25).abs() < 1e-6, "{c}");
}

/// Height of the bogie links above the step edge, built independently of (3.1)'s algebra:
/// bogie drawn flat in its own frame, rotated with nalgebra until the middle wheel stands on
/// the step, and the link under the edge interpolated.
fn link_height_over_edge(r: f64, x2: f64, a: f64, yb: f64, h: f64) -> f64 {
    let (cx, _) = design::step_edge_offset(r, h);
    let rot = Rotation2::new((h / x2).asin());
    let rear = Vector2::new(0.0, r);
    let middle = rear + rot * Vector2::new(x2, 0.0);
    assert!((middle.y - (h + r)).abs() < 1e-12);
    let pivot = rear + rot * Vector2::new(a, yb - r);
    let (p, q) = if cx <= pivot.x {
        (rear, pivot)
    } else {
        (pivot, middle)
    };
    p.y + (q.y - p.y) * (cx - p.x) / (q.x - p.x)
}

/// (3.1) as rederived: at yb = yb_min the link touches the step edge, above it clears,
/// below it hits. Cases with h ≥ r and h < r.
#[test]
fn step_constraint_matches_independent_geometry() {
    let mut binding = 0;
    for &(r, x2, h) in &[
        (0.15, 0.45, 0.3),
        (0.375, 1.125, 0.75),
        (0.1, 0.5, 0.25),
        (0.2, 0.5, 0.1),
        (0.1, 0.35, 0.3),
        (0.3, 0.6, 0.5),
    ] {
        for &a_frac in &[0.3, 0.5, 0.7] {
            let a = a_frac * x2;
            let yb = design::step_pivot_height_min(r, x2, a, h).unwrap();
            if yb <= r + 1e-9 {
                // The links clear the edge even with B on the wheel-centre line.
                assert!(link_height_over_edge(r, x2, a, yb, h) >= h - 1e-12);
                continue;
            }
            binding += 1;
            let at = link_height_over_edge(r, x2, a, yb, h);
            assert!(
                (at - h).abs() < 1e-9,
                "r={r} x2={x2} h={h} a={a}: {at} vs {h}"
            );
            assert!(link_height_over_edge(r, x2, a, yb + 0.01, h) > h);
            assert!(link_height_over_edge(r, x2, a, yb - 0.01, h) < h);
        }
    }
    assert!(binding >= 6, "{binding}");
    // A bogie shorter than the step cannot climb it.
    assert!(design::step_pivot_height_min(0.15, 0.3, 0.15, 0.35).is_err());
}

/// (3.2) with the URC design of Table 3.4 and a 0.3 m obstacle gives the printed yb > 0.375.
#[test]
fn obstacle_constraint_reproduces_table_3_4_bound() {
    let yb = design::obstacle_pivot_height_min(0.15, 0.225, 0.3);
    assert!((yb - 0.375).abs() < 1e-12, "{yb}");
}

/// Load equalisation: with xb, xg from (3.23)/(3.24), solving the statics (3.20)–(3.22) for
/// N1, N2, N3 gives three equal loads.
#[test]
fn load_equalised_pivots_give_equal_wheel_loads() {
    for &(x1, x2) in &[(0.45, 0.45), (1.125, 1.125), (0.6, 0.3), (0.2, 0.9)] {
        let (xb, xg) = design::load_equalised_pivots(x1, x2);
        let f = 300.0;
        let m = Matrix3::new(
            1.0,
            1.0,
            1.0,
            x1 + x2,
            x1,
            0.0,
            xb - x1,
            -(x1 + x2 - xb),
            0.0,
        );
        let n = m.lu().solve(&Vector3::new(f, f * xg, 0.0)).unwrap();
        for k in 0..3 {
            assert!((n[k] - f / 3.0).abs() < 1e-9, "x1={x1} x2={x2}: {n:?}");
        }
    }
}

/// Golden-section search of the objective over b at fixed r: an independent 1-D optimiser.
fn golden_b(s: &Scenario, r: f64) -> f64 {
    let (mut lo, mut hi) = (s.spec.bounds.width_m[0], s.spec.bounds.width_m[1]);
    let g = (5f64.sqrt() - 1.0) / 2.0;
    let j = |b: f64| design::evaluate(s, r, b).unwrap().objective;
    for _ in 0..200 {
        let (a, b) = (hi - g * (hi - lo), lo + g * (hi - lo));
        if j(a) < j(b) {
            hi = b;
        } else {
            lo = a;
        }
    }
    0.5 * (lo + hi)
}

/// Thesis Tables 3.4/3.5, scenario 1 (URC).
///
/// How the thesis got its numbers: W = M·g/Nw per wheel; Table 3.2 soil in Pa (not kPa);
/// sinkage (3.12) with the exponent 2/(2n+1); R = Rc (3.10) + Rb (3.11) with γ = 540 N/m³
/// and the printed Kc = 20.68, Kγ = 52.61; power = TOTAL over the six wheels,
/// Nw·R·v/η (3.6–3.9) with η the single efficiency of Table 3.1. This gives 374.4 W and 13.4 W.
/// Table 3.5 prints its rows swapped: URC's row holds Curiosity's 13.40 W / 8176.44 Pa and
/// vice versa (check: 50·9.81/6/(0.15·0.1858) = 2933 Pa).
/// Printing: Table 3.4 gives b = 0.1858 (the optimum 0.18588 truncated) but its Table 3.5
/// metrics are those of b = 0.1859 (374.387 W, 2931.68 Pa exactly), so we allow 0.1%.
/// r = L/8 and x1 = x2 = 3r: the objective falls with r, so r rises until the length bound
/// x1 + x2 + 2r ≤ L meets the spacing x1, x2 ≥ 2r + c with c = r (Fig 3.7).
#[test]
fn urc_reproduces_tables_3_4_and_3_5() {
    let s = Scenario::builtin("urc").unwrap();
    let o = design::optimize(&s).unwrap();
    let d = &o.design;
    assert!((d.radius_m - 0.15).abs() < 1e-6, "{d:?}");
    assert!(
        (d.x1_m - 0.45).abs() < 1e-6 && (d.x2_m - 0.45).abs() < 1e-6,
        "{d:?}"
    );
    assert!(
        (d.xb_m - 0.675).abs() < 1e-6 && (d.xg_m - 0.45).abs() < 1e-6,
        "{d:?}"
    );
    assert!((d.xa_max_m - 0.45).abs() < 1e-6);
    assert!((d.yb_min_m - 0.375).abs() < 1e-6, "{d:?}");
    assert!((d.width_m - 0.1858).abs() < 2e-4, "{d:?}");
    assert!((d.width_m - golden_b(&s, d.radius_m)).abs() < 1e-5);
    let m = &o.metrics;
    assert!((m.power_w - 374.38).abs() / 374.38 < 1e-3, "{m:?}");
    assert!((m.egp_pa - 2931.68).abs() / 2931.68 < 1e-3, "{m:?}");
    let g = &o.margins;
    for v in [
        g.length_m,
        g.front_spacing_m,
        g.rear_spacing_m,
        g.obstacle_width_m,
        g.step_span_m,
        g.radius_low_m,
        g.radius_high_m,
        g.width_low_m,
        g.width_high_m,
    ] {
        assert!(v >= -1e-12, "{g:?}");
    }
    assert!(g.length_m.abs() < 1e-9, "length bound is active: {g:?}");
}

/// Thesis Tables 3.4/3.5, scenario 2 (Curiosity); see the URC test for the power formula and
/// the swapped rows. Table 3.4 prints xb = 1.8, xg = 1.2, xa < 1.2, yb > 0.9 for this row:
/// those belong to x1 = x2 = 1.2, r = 0.3 (also 3 m long), not to its own x1 = x2 = 1.125,
/// r = 0.375, for which (3.23)/(3.24) give xb = 1.6875, xg = 1.125; we check the latter. The
/// EGP 8176.44 Pa confirms r = 0.375, b = 0.1859.
#[test]
fn curiosity_reproduces_tables_3_4_and_3_5() {
    let s = Scenario::builtin("curiosity").unwrap();
    let o = design::optimize(&s).unwrap();
    let d = &o.design;
    assert!((d.radius_m - 0.375).abs() < 1e-6, "{d:?}");
    assert!(
        (d.x1_m - 1.125).abs() < 1e-6 && (d.x2_m - 1.125).abs() < 1e-6,
        "{d:?}"
    );
    assert!(
        (d.xb_m - 1.6875).abs() < 1e-6 && (d.xg_m - 1.125).abs() < 1e-6,
        "{d:?}"
    );
    assert!((d.width_m - 0.1859).abs() < 1e-4, "{d:?}");
    assert!((d.width_m - golden_b(&s, d.radius_m)).abs() < 1e-5);
    let m = &o.metrics;
    assert!((m.power_w - 13.40).abs() / 13.40 < 1e-3, "{m:?}");
    assert!((m.egp_pa - 8176.44).abs() / 8176.44 < 1e-3, "{m:?}");
}

/// Objective (3.19) with w1 = 1 is the normalised power, with w1 = 0 the normalised EGP.
#[test]
fn objective_limits() {
    let w = |w1| design::Weights {
        w_p: 2.0,
        w_egp: 10.0,
        w1,
    };
    assert!((design::objective(&w(1.0), 300.0, 5000.0) - 150.0).abs() < 1e-12);
    assert!((design::objective(&w(0.0), 300.0, 5000.0) - 500.0).abs() < 1e-12);
}

fn urc_text() -> String {
    std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("config/scenarios/urc.yaml"))
        .unwrap()
}

fn parse(text: &str) -> Result<Scenario, wheel_reconfig::Error> {
    Scenario::from_yaml_str(text, Path::new("bad.yaml"), None)
}

fn line_of(text: &str, needle: &str) -> usize {
    text.lines().position(|l| l.contains(needle)).unwrap() + 1
}

#[test]
fn unknown_key_is_named_with_its_line() {
    let text = urc_text().replace("speed_m_s:", "sped_m_s:");
    let e = parse(&text).unwrap_err().to_string();
    let line = line_of(&text, "sped_m_s");
    assert!(
        e.contains("sped_m_s") && e.contains(&format!("bad.yaml:{line}")),
        "{e}"
    );
}

#[test]
fn malformed_yaml_names_the_line() {
    let text = urc_text().replace("  w_egp: 10.0", "  w_egp: [10.0");
    let e = parse(&text).unwrap_err().to_string();
    assert!(e.starts_with("bad.yaml:"), "{e}");
    let reported: usize = e["bad.yaml:".len()..]
        .split(|c: char| !c.is_ascii_digit())
        .next()
        .unwrap()
        .parse()
        .unwrap();
    assert!(reported >= line_of(&text, "w_egp: [10.0"), "{e}");
}

#[test]
fn nan_and_negative_fields_are_named() {
    let e = parse(&urc_text().replace("speed_m_s: 1.0", "speed_m_s: .nan"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("speed_m_s") && e.contains("NaN"), "{e}");
    let e = parse(&urc_text().replace("mass_kg: 50.0", "mass_kg: -50.0"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("mass_kg"), "{e}");
    let e = parse(&urc_text().replace("w1: 0.5", "w1: 1.5"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("weights.w1"), "{e}");
    let e = parse(&urc_text().replace("radius_m: [0.05, 0.5]", "radius_m: [0.5, 0.05]"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("bounds.radius_m"), "{e}");
}

#[test]
fn unknown_scenario_and_soil_names_are_reported() {
    let e = Scenario::resolve("mars2020").unwrap_err().to_string();
    assert!(
        e.contains("mars2020") && e.contains("urc") && e.contains("curiosity"),
        "{e}"
    );
    let e = parse(&urc_text().replace("soil: mars_simulant", "soil: moon_dust"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("moon_dust"), "{e}");
}

/// An inline soil with Table 3.2's numbers gives the same optimum as the named soil; a typo
/// inside it is reported with its line.
#[test]
fn inline_soil_works_and_its_typos_have_lines() {
    let soil = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("config/soils/mars_simulant.yaml"),
    )
    .unwrap();
    let inline: String = soil
        .lines()
        .filter(|l| !l.trim_start().starts_with('#') && !l.trim().is_empty())
        .map(|l| format!("  {l}\n"))
        .collect();
    let text = urc_text().replace(
        "soil: mars_simulant        # built-in soil name, a soil YAML path, or an inline soil mapping",
        &format!("soil:\n{inline}"),
    );
    let s = parse(&text).unwrap();
    let a = design::optimize(&s).unwrap();
    let b = design::optimize(&Scenario::builtin("urc").unwrap()).unwrap();
    assert!((a.metrics.power_w - b.metrics.power_w).abs() < 1e-9);
    let typo = text.replacen("  kphi:", "  kfi:", 1);
    let e = parse(&typo).unwrap_err().to_string();
    let line = line_of(&typo, "kfi:");
    assert!(
        e.contains("kfi") && e.contains(&format!("bad.yaml:{line}")),
        "{e}"
    );
}

#[test]
fn scenario_with_no_feasible_design_is_an_error() {
    let e = design::optimize(
        &parse(&urc_text().replace("max_length_m: 1.2", "max_length_m: 0.3")).unwrap(),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("max_length_m"), "{e}");
}

/// Without step or obstacle the wheel-spacing rule alone still sets r = L/8.
#[test]
fn scenario_without_obstacles_still_optimises() {
    let text = urc_text()
        .replace("step_height_m: 0.3", "step_height_m: 0.0")
        .replace("obstacle_height_m: 0.3", "obstacle_height_m: 0.0")
        .replace("obstacle_width_m: 0.1", "obstacle_width_m: 0.0");
    let o = design::optimize(&parse(&text).unwrap()).unwrap();
    assert!((o.design.radius_m - 0.15).abs() < 1e-6, "{o:?}");
    assert!((o.design.yb_min_step_m - 0.15).abs() < 1e-12, "{o:?}");
}

/// A soil path inside a scenario file is resolved relative to that file.
#[test]
fn soil_path_is_relative_to_the_scenario_file() {
    let dir = tempfile::tempdir().unwrap();
    let soil = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("config/soils/mars_simulant.yaml"),
    )
    .unwrap()
    .replace("name: mars_simulant", "name: my_regolith");
    std::fs::write(dir.path().join("regolith.yaml"), soil).unwrap();
    let path = dir.path().join("scenario.yaml");
    std::fs::write(
        &path,
        urc_text().replace("soil: mars_simulant", "soil: regolith.yaml"),
    )
    .unwrap();
    let s = Scenario::from_file(&path).unwrap();
    assert_eq!(s.soil.name, "my_regolith");
}
