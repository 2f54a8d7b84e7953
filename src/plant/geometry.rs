//! Rocker-bogie geometry, mass properties (thesis appendix `cg_calculator`), kinematics
//! (4.31–4.37) and static load distribution (4.52–4.57).
//!
//! Frame: x forward (travel direction), y up, origin on the ground under the rear wheel's rear
//! tangent. Wheel 1 (rear) and 2 (middle) hang on the bogie, wheel 3 (front) on the rocker.
//! Angles are counter-clockwise positive, so a positive pitch lifts the front.

use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

use crate::error::{positive, Error, Result};

/// Design variables of one side (thesis Table 4.1 and appendix l1…l9), nominal wheel radius.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Geometry {
    /// Wheel radius the linkage is drawn for (wheel centres at this height on flat ground), m.
    pub design_radius_m: f64,
    /// l1: rear–middle wheel base, m.
    pub wheelbase_rear_m: f64,
    /// l2: middle–front wheel base, m.
    pub wheelbase_front_m: f64,
    /// B = (l5, l3): bogie pivot, m.
    pub bogie_pivot_m: [f64; 2],
    /// A = (l6, l4): rocker–chassis pivot, m. Table 4.1 prints (0.5, 0.5); the appendix uses
    /// l6 = 0.55, which is the value that reproduces the 57.42 kg total of Table 4.1.
    pub rocker_pivot_m: [f64; 2],
    /// (l7, l8): chassis centre of mass, m.
    pub chassis_cg_m: [f64; 2],
    /// l9: chassis radius of gyration about its centre of mass, m.
    pub chassis_gyration_m: f64,
}

/// Mass data (Table 4.1).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Masses {
    /// ρ: linear density of the links, kg/m.
    pub link_density_kg_per_m: f64,
    pub wheel_kg: f64,
    pub motor_kg: f64,
    pub chassis_kg: f64,
}

impl Default for Geometry {
    fn default() -> Self {
        Geometry {
            design_radius_m: 0.15,
            wheelbase_rear_m: 0.45,
            wheelbase_front_m: 0.45,
            bogie_pivot_m: [0.375, 0.45],
            rocker_pivot_m: [0.55, 0.5],
            chassis_cg_m: [0.6, 0.5],
            chassis_gyration_m: 0.5,
        }
    }
}

impl Default for Masses {
    fn default() -> Self {
        Masses {
            link_density_kg_per_m: 10.0,
            wheel_kg: 2.0,
            motor_kg: 2.0,
            chassis_kg: 30.0,
        }
    }
}

/// Mass, centre of mass (nominal frame) and inertia about the centre of mass of one body.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BodyMass {
    pub mass_kg: f64,
    pub cg_m: [f64; 2],
    pub inertia_kgm2: f64,
}

/// The two rigid bodies, plus nominal points, of the rover side.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MassModel {
    pub bogie: BodyMass,
    /// Rocker + chassis.
    pub rocker_chassis: BodyMass,
    pub total_kg: f64,
    /// Nominal wheel centres (design radius, flat ground), m.
    pub wheels_m: [[f64; 2]; 3],
    pub bogie_pivot_m: [f64; 2],
    pub rocker_pivot_m: [f64; 2],
    /// Link lengths r1 (B–w1), r2 (B–w2), r3 (B–A), r4 (A–w3), r5 (B–w3), m.
    pub links_m: Links,
}

/// Link lengths of the appendix (r1…r5).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Links {
    pub b_w1: f64,
    pub b_w2: f64,
    pub b_a: f64,
    pub a_w3: f64,
    /// Imaginary link B–wheel 3 (the rocker is rigid).
    pub b_w3: f64,
    pub w1_w2: f64,
}

/// Accumulates point masses and slender rods.
#[derive(Default)]
struct Lump {
    m: f64,
    mx: f64,
    my: f64,
    /// Σ (own inertia about own centre) + m·|p|², about the origin.
    i0: f64,
}

impl Lump {
    fn point(&mut self, m: f64, p: [f64; 2]) {
        self.m += m;
        self.mx += m * p[0];
        self.my += m * p[1];
        self.i0 += m * (p[0] * p[0] + p[1] * p[1]);
    }
    /// Uniform slender rod between a and b with density rho: I = mL²/12 about its centre.
    fn rod(&mut self, rho: f64, a: [f64; 2], b: [f64; 2]) {
        let l = dist(a, b);
        let m = rho * l;
        self.point(m, [(a[0] + b[0]) / 2.0, (a[1] + b[1]) / 2.0]);
        self.i0 += m * l * l / 12.0;
    }
    fn body(&self) -> BodyMass {
        let (cx, cy) = (self.mx / self.m, self.my / self.m);
        BodyMass {
            mass_kg: self.m,
            cg_m: [cx, cy],
            inertia_kgm2: self.i0 - self.m * (cx * cx + cy * cy),
        }
    }
}

fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt()
}

impl Geometry {
    /// Rejects linkages that cannot be built or cannot stand (names the key).
    pub fn validate(&self) -> Result<()> {
        let r = positive("geometry.design_radius_m", self.design_radius_m)?;
        positive("geometry.wheelbase_rear_m", self.wheelbase_rear_m)?;
        positive("geometry.wheelbase_front_m", self.wheelbase_front_m)?;
        positive("geometry.chassis_gyration_m", self.chassis_gyration_m)?;
        for (k, p) in [
            ("geometry.bogie_pivot_m", self.bogie_pivot_m),
            ("geometry.rocker_pivot_m", self.rocker_pivot_m),
            ("geometry.chassis_cg_m", self.chassis_cg_m),
        ] {
            for v in p {
                if !v.is_finite() {
                    return Err(bad(k, v, "must be finite"));
                }
            }
        }
        let [w1, w2, w3] = self.nominal_wheels();
        let b = self.bogie_pivot_m;
        let a = self.rocker_pivot_m;
        if b[0] <= w1[0] || b[0] >= w2[0] {
            return Err(bad(
                "geometry.bogie_pivot_m",
                b[0],
                "the bogie pivot must lie between the rear and middle wheels, or the bogie \
                 cannot carry load on both wheels",
            ));
        }
        if b[1] <= r {
            return Err(bad(
                "geometry.bogie_pivot_m",
                b[1],
                "the bogie pivot must lie above the wheel centres",
            ));
        }
        if a[0] <= b[0] || a[0] >= w3[0] || a[1] <= r {
            return Err(bad(
                "geometry.rocker_pivot_m",
                a[0],
                "the rocker pivot must lie above the wheels, between the bogie pivot and the \
                 front wheel, or the rocker link cannot close",
            ));
        }
        Ok(())
    }

    /// Nominal wheel centres on flat ground.
    pub fn nominal_wheels(&self) -> [[f64; 2]; 3] {
        let r = self.design_radius_m;
        [
            [r, r],
            [r + self.wheelbase_rear_m, r],
            [r + self.wheelbase_rear_m + self.wheelbase_front_m, r],
        ]
    }

    /// Link lengths r1…r5 of the appendix.
    pub fn links(&self) -> Links {
        let [w1, w2, w3] = self.nominal_wheels();
        let (b, a) = (self.bogie_pivot_m, self.rocker_pivot_m);
        Links {
            b_w1: dist(b, w1),
            b_w2: dist(b, w2),
            b_a: dist(b, a),
            a_w3: dist(a, w3),
            b_w3: dist(b, w3),
            w1_w2: dist(w1, w2),
        }
    }

    /// Masses, centres of mass and inertias in the nominal configuration (appendix
    /// `cg_calculator`; the appendix's inertia lines are wrong, so rods are slender rods with
    /// I = mL²/12 about their centres, wheel+motor point masses, and chassis I = m·l9²).
    pub fn mass_model(&self, m: &Masses) -> Result<MassModel> {
        self.validate()?;
        positive("masses.link_density_kg_per_m", m.link_density_kg_per_m)?;
        positive("masses.wheel_kg", m.wheel_kg)?;
        crate::error::non_negative("masses.motor_kg", m.motor_kg)?;
        positive("masses.chassis_kg", m.chassis_kg)?;
        let [w1, w2, w3] = self.nominal_wheels();
        let (b, a, c) = (self.bogie_pivot_m, self.rocker_pivot_m, self.chassis_cg_m);
        let wm = m.wheel_kg + m.motor_kg;
        let rho = m.link_density_kg_per_m;
        let mut bogie = Lump::default();
        bogie.point(wm, w1);
        bogie.point(wm, w2);
        bogie.rod(rho, b, w1);
        bogie.rod(rho, b, w2);
        let mut rc = Lump::default();
        rc.point(wm, w3);
        rc.rod(rho, b, a);
        rc.rod(rho, a, w3);
        rc.point(m.chassis_kg, c);
        rc.i0 += m.chassis_kg * self.chassis_gyration_m.powi(2);
        let (bogie, rocker_chassis) = (bogie.body(), rc.body());
        Ok(MassModel {
            bogie,
            rocker_chassis,
            total_kg: bogie.mass_kg + rocker_chassis.mass_kg,
            wheels_m: [w1, w2, w3],
            bogie_pivot_m: b,
            rocker_pivot_m: a,
            links_m: self.links(),
        })
    }
}

fn bad(what: &str, value: f64, reason: &str) -> Error {
    Error::InvalidParameter {
        what: what.into(),
        value,
        reason: reason.into(),
    }
}

/// Intersection of circles (p1, l1) and (p2, l2) on the upper side of the line p1→p2 (the
/// pivot above the wheels): solves (4.31–4.32) or (4.33–4.34).
pub fn circle_intersection(
    p1: Vector2<f64>,
    l1: f64,
    p2: Vector2<f64>,
    l2: f64,
) -> Result<Vector2<f64>> {
    let d_vec = p2 - p1;
    let d = d_vec.norm();
    if !(d.is_finite() && d > 0.0) || d > l1 + l2 || d < (l1 - l2).abs() {
        return Err(Error::NoSolution(format!(
            "links of {l1:.3} m and {l2:.3} m cannot close over a span of {d:.3} m"
        )));
    }
    let along = (d * d + l1 * l1 - l2 * l2) / (2.0 * d);
    let h = (l1 * l1 - along * along).max(0.0).sqrt();
    let e = d_vec / d;
    let perp = Vector2::new(-e.y, e.x);
    Ok(p1 + e * along + perp * h)
}

/// Pivot positions from the three wheel centres (4.31–4.34): B from wheels 1 and 2, A from
/// B and wheel 3.
pub fn close_linkage(
    links: &Links,
    wheels: [Vector2<f64>; 3],
) -> Result<(Vector2<f64>, Vector2<f64>)> {
    let [w1, w2, w3] = wheels;
    let b = circle_intersection(w1, links.b_w1, w2, links.b_w2)?;
    let a = circle_intersection(b, links.b_a, w3, links.a_w3)?;
    Ok((b, a))
}

/// Rocker angle (4.35), bogie angle (4.36) and pitch (4.37), radians, from the pivots and
/// wheel centres; `rocker_initial` is the rocker angle on flat ground.
pub fn attitude(
    a: Vector2<f64>,
    b: Vector2<f64>,
    w2: Vector2<f64>,
    w3: Vector2<f64>,
    rocker_initial: f64,
) -> (f64, f64, f64) {
    let rocker = (a.y - w3.y).atan2(a.x - w3.x);
    let bogie = (b.y - w2.y).atan2(b.x - w2.x);
    (rocker, bogie, rocker - rocker_initial)
}

/// Static wheel loads (N, along −y) and the pivot force.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct StaticLoads {
    pub wheel_n: [f64; 3],
    /// Vertical force the rocker+chassis puts on the bogie at B (downwards positive), N.
    pub pivot_n: f64,
}

/// Static load distribution (4.52–4.57) for the given x-coordinates of wheel centres, pivot
/// B and the two bodies' centres of mass. Derived from each body's free-body diagram: the
/// printed (4.56) omits the bogie's wheel loads; this solves
/// RC:  N3 + P = m_rc g,  N3 (x3 − xB) = m_rc g (x_rc − xB);
/// bogie: N1 + N2 = m_b g + P,  N1 (x1 − xB) + N2 (x2 − xB) = m_b g (x_b − xB).
pub fn static_loads(
    wheel_x: [f64; 3],
    pivot_x: f64,
    bogie: (f64, f64),
    rocker_chassis: (f64, f64),
    gravity: f64,
) -> Result<StaticLoads> {
    let (mb, xcb) = bogie;
    let (mrc, xcrc) = rocker_chassis;
    let [x1, x2, x3] = wheel_x;
    let arm3 = x3 - pivot_x;
    let span = x2 - x1;
    if arm3.abs() < 1e-9 || span.abs() < 1e-9 {
        return Err(Error::NoSolution(
            "static loads: wheel 3 above the pivot or wheels 1 and 2 coincide".into(),
        ));
    }
    let n3 = mrc * gravity * (xcrc - pivot_x) / arm3;
    let p = mrc * gravity - n3;
    // N1 + N2 = S, N1 (x1 − xB) + N2 (x2 − xB) = Mb.
    let s = mb * gravity + p;
    let mom = mb * gravity * (xcb - pivot_x);
    let n2 = (mom - s * (x1 - pivot_x)) / span;
    let n1 = s - n2;
    let loads = StaticLoads {
        wheel_n: [n1, n2, n3],
        pivot_n: p,
    };
    if loads.wheel_n.iter().any(|n| !(n.is_finite() && *n > 0.0)) {
        return Err(Error::NoSolution(format!(
            "static loads {:.1}/{:.1}/{:.1} N: a wheel would lift off; the centres of mass lie \
             outside the wheel base",
            n1, n2, n3
        )));
    }
    Ok(loads)
}
