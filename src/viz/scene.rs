//! The rover in 3-D from the planar plant state (a pure function of it): `/replay/markers`
//! (ground profile as a line strip, each wheel a cylinder at its current radius and width
//! coloured by its slip, rocker and bogie links) and `/tf` (`odom` → `base_link` → one frame
//! per wheel).
//!
//! The plant models one side in the x–y plane (x forward, y up); ROS frames are x forward,
//! y left, z up (REP 103), so plant (x, y) is (x, ±track/2, z). Both sides are drawn from the
//! one modelled side. A positive (nose-up) pitch is a negative rotation about +y.

use crate::msgs::visualization::{
    ColorRGBA, Marker, MarkerArray, Point, Pose, Quaternion, TFMessage, Transform,
    TransformStamped, Vector3,
};
use crate::msgs::{Header, PlantState};
use crate::plant::geometry::{circle_intersection, Links};

/// Fixed frame of the markers and parent of `base_link`.
pub const ODOM: &str = "odom";
/// The rover body frame, at the centre of gravity, pitched with the rocker.
pub const BASE_LINK: &str = "base_link";

/// The ground the wheels have touched, as a polyline for the `ground` marker: the ground
/// height under each wheel centre from successive plant states, in x order, points on one
/// straight line merged (so flat ground and even slopes cost two points), and only the last
/// `window_m` behind the rear wheel kept.
#[derive(Debug, Clone, PartialEq)]
pub struct GroundTrace {
    points: Vec<[f64; 2]>,
    window_m: f64,
}

impl GroundTrace {
    pub fn new(window_m: f64) -> GroundTrace {
        GroundTrace {
            points: Vec::new(),
            window_m,
        }
    }

    /// Adds the ground under the wheels of `state` (only ground ahead of what is known).
    pub fn add(&mut self, state: &PlantState) {
        let n = state.wheel_x_m.len().min(state.ground_y_m.len());
        let mut under: Vec<[f64; 2]> = (0..n)
            .map(|i| [state.wheel_x_m[i], state.ground_y_m[i]])
            .filter(|p| p[0].is_finite() && p[1].is_finite())
            .collect();
        under.sort_by(|a, b| a[0].total_cmp(&b[0]));
        for p in under {
            if self.points.last().is_some_and(|l| p[0] <= l[0] + 1e-6) {
                continue;
            }
            self.points.push(p);
            let k = self.points.len();
            if k >= 3 {
                let (a, b, c) = (self.points[k - 3], self.points[k - 2], self.points[k - 1]);
                // Distance of b from the line a–c.
                let (dx, dy) = (c[0] - a[0], c[1] - a[1]);
                let off = ((b[0] - a[0]) * dy - (b[1] - a[1]) * dx).abs() / dx.hypot(dy);
                if off < 1e-4 {
                    self.points.remove(k - 2);
                }
            }
        }
        if let Some(rear) = state.wheel_x_m.iter().copied().reduce(f64::min) {
            // Keep one point behind the window so the line reaches its edge.
            let cut = self
                .points
                .iter()
                .rposition(|p| p[0] < rear - self.window_m)
                .unwrap_or(0);
            if cut > 0 {
                self.points.drain(..cut);
            }
        }
    }

    pub fn points(&self) -> &[[f64; 2]] {
        &self.points
    }
}

/// How the scene is drawn.
#[derive(Debug, Clone, PartialEq)]
pub struct SceneConfig {
    /// Lateral distance between the left and right wheels, m.
    pub track_m: f64,
    /// |slip| drawn fully red (0 is green, half of it yellow).
    pub slip_red: f64,
    /// Line width of the ground and the links, m.
    pub line_m: f64,
}

impl Default for SceneConfig {
    fn default() -> Self {
        SceneConfig {
            track_m: 0.8,
            slip_red: 0.5,
            line_m: 0.02,
        }
    }
}

/// Plant wheel order (rear, middle, front) to the names of the left and right wheels.
const SIDES: [(&str, f64); 2] = [("left", 1.0), ("right", -1.0)];
const POSITIONS: [&str; 3] = ["rear", "middle", "front"];

/// The frame of plant wheel `i` (0 rear, 1 middle, 2 front) on `side` (`left`/`right`).
pub fn wheel_frame(i: usize, side: &str) -> String {
    format!(
        "{}_{side}_wheel",
        POSITIONS.get(i).copied().unwrap_or("extra")
    )
}

/// Green at no slip, yellow at half of `slip_red`, red from `slip_red` (|slip|).
pub fn slip_color(slip: f64, slip_red: f64) -> ColorRGBA {
    let s = if slip.is_finite() && slip_red > 0.0 {
        (slip.abs() / slip_red).clamp(0.0, 1.0)
    } else {
        1.0
    };
    ColorRGBA {
        r: (2.0 * s).min(1.0) as f32,
        g: (2.0 * (1.0 - s)).min(1.0) as f32,
        b: 0.0,
        a: 1.0,
    }
}

/// The rocker–chassis pivot A from pivot B and the front wheel (4.33–4.34), if the links
/// close.
pub fn pivot_a(state: &PlantState, links: &Links) -> Option<[f64; 2]> {
    let b = nalgebra::Vector2::new(state.pivot_b_x_m, state.pivot_b_y_m);
    let w3 = nalgebra::Vector2::new(*state.wheel_x_m.get(2)?, *state.wheel_y_m.get(2)?);
    circle_intersection(b, links.b_a, w3, links.a_w3)
        .ok()
        .map(|a| [a.x, a.y])
}

fn point(x: f64, lateral: f64, y: f64) -> Point {
    Point {
        x,
        y: lateral,
        z: y,
    }
}

/// Rotation about +y by `angle` rad.
fn about_y(angle: f64) -> Quaternion {
    Quaternion {
        x: 0.0,
        y: (angle / 2.0).sin(),
        z: 0.0,
        w: (angle / 2.0).cos(),
    }
}

fn marker(header: &Header, ns: &str, id: i32, marker_type: i32) -> Marker {
    Marker {
        header: header.clone(),
        ns: ns.into(),
        id,
        marker_type,
        action: Marker::ADD,
        ..Marker::default()
    }
}

fn line(
    header: &Header,
    ns: &str,
    id: i32,
    points: Vec<Point>,
    width: f64,
    color: ColorRGBA,
) -> Marker {
    Marker {
        points,
        scale: Vector3 {
            x: width,
            y: 0.0,
            z: 0.0,
        },
        color,
        pose: Pose::default(),
        ..marker(header, ns, id, Marker::LINE_STRIP)
    }
}

/// The markers of one plant state at `stamp_ns` in [`ODOM`]: ns `ground` (id 0, the
/// `ground` profile as (x, height) points), `wheels` (ids: left rear, middle, front, then
/// right), `bogie` (wheel 1 – B – wheel 2, per side) and `rocker` (B – A – wheel 3, per
/// side; B – wheel 3 when `pivot_a` is None).
pub fn markers(
    state: &PlantState,
    ground: &[[f64; 2]],
    pivot_a: Option<[f64; 2]>,
    stamp_ns: u64,
    cfg: &SceneConfig,
) -> MarkerArray {
    let header = Header::at(stamp_ns, ODOM);
    let mut out = Vec::new();
    let earth = ColorRGBA {
        r: 0.55,
        g: 0.4,
        b: 0.25,
        a: 1.0,
    };
    out.push(line(
        &header,
        "ground",
        0,
        ground.iter().map(|p| point(p[0], 0.0, p[1])).collect(),
        cfg.line_m,
        earth,
    ));
    let n = state.wheel_x_m.len().min(state.wheel_y_m.len());
    // Wheel axis along y: the cylinder's z axis turned by 90° about x.
    let axis_y = Quaternion {
        x: std::f64::consts::FRAC_1_SQRT_2,
        y: 0.0,
        z: 0.0,
        w: std::f64::consts::FRAC_1_SQRT_2,
    };
    let mut id = 0;
    for (_, sign) in SIDES {
        let lateral = sign * cfg.track_m / 2.0;
        for i in 0..n {
            let slip = state.slip.get(i).copied().unwrap_or(0.0);
            out.push(Marker {
                pose: Pose {
                    position: point(state.wheel_x_m[i], lateral, state.wheel_y_m[i]),
                    orientation: axis_y,
                },
                scale: Vector3 {
                    x: 2.0 * state.radius_m,
                    y: 2.0 * state.radius_m,
                    z: state.width_m,
                },
                color: slip_color(slip, cfg.slip_red),
                ..marker(&header, "wheels", id, Marker::CYLINDER)
            });
            id += 1;
        }
    }
    let grey = ColorRGBA {
        r: 0.7,
        g: 0.7,
        b: 0.75,
        a: 1.0,
    };
    let b = (state.pivot_b_x_m, state.pivot_b_y_m);
    let wheel = |i: usize| {
        state
            .wheel_x_m
            .get(i)
            .zip(state.wheel_y_m.get(i))
            .map(|(x, y)| (*x, *y))
    };
    for (k, (_, sign)) in SIDES.iter().enumerate() {
        let lateral = sign * cfg.track_m / 2.0;
        let p = |(x, y): (f64, f64)| point(x, lateral, y);
        let k = k as i32;
        if let (Some(w1), Some(w2)) = (wheel(0), wheel(1)) {
            out.push(line(
                &header,
                "bogie",
                k,
                vec![p(w1), p(b), p(w2)],
                1.5 * cfg.line_m,
                grey,
            ));
        }
        if let Some(w3) = wheel(2) {
            let mut pts = vec![p(b)];
            if let Some(a) = pivot_a {
                pts.push(p((a[0], a[1])));
            }
            pts.push(p(w3));
            out.push(line(&header, "rocker", k, pts, 1.5 * cfg.line_m, grey));
        }
    }
    MarkerArray { markers: out }
}

/// `odom` → `base_link` (at the centre of gravity, pitched) and `base_link` → each wheel's
/// frame ([`wheel_frame`]) at `stamp_ns`.
pub fn transforms(state: &PlantState, stamp_ns: u64, cfg: &SceneConfig) -> TFMessage {
    let pitch = state.pitch_deg.to_radians();
    let theta = -pitch;
    let mut out = vec![TransformStamped {
        header: Header::at(stamp_ns, ODOM),
        child_frame_id: BASE_LINK.into(),
        transform: Transform {
            translation: Vector3 {
                x: state.cg_x_m,
                y: 0.0,
                z: state.cg_y_m,
            },
            rotation: about_y(theta),
        },
    }];
    let (c, s) = (theta.cos(), theta.sin());
    let n = state.wheel_x_m.len().min(state.wheel_y_m.len());
    for (side, sign) in SIDES {
        for i in 0..n {
            // Offset in odom (x, z), into base_link: Rᵀ·d for R the rotation about y.
            let (dx, dz) = (
                state.wheel_x_m[i] - state.cg_x_m,
                state.wheel_y_m[i] - state.cg_y_m,
            );
            out.push(TransformStamped {
                header: Header::at(stamp_ns, BASE_LINK),
                child_frame_id: wheel_frame(i, side),
                transform: Transform {
                    translation: Vector3 {
                        x: c * dx - s * dz,
                        y: sign * cfg.track_m / 2.0,
                        z: s * dx + c * dz,
                    },
                    rotation: Quaternion::default(),
                },
            });
        }
    }
    TFMessage { transforms: out }
}

/// The picture messages of a run, plant state after plant state (the ground trace grows
/// with them): what the replay writes to `/replay/markers` and `/tf`.
#[derive(Debug, Clone)]
pub struct Scene {
    trace: GroundTrace,
    links: Option<Links>,
    cfg: SceneConfig,
}

/// Ground kept behind the rear wheel, m.
const GROUND_WINDOW_M: f64 = 3.0;

impl Scene {
    /// `links` of the rover's linkage, for drawing pivot A (the rocker is drawn B – front
    /// wheel without them).
    pub fn new(links: Option<Links>, cfg: SceneConfig) -> Scene {
        Scene {
            trace: GroundTrace::new(GROUND_WINDOW_M),
            links,
            cfg,
        }
    }

    /// Markers and transforms of `state` at `stamp_ns`.
    pub fn frame(&mut self, state: &PlantState, stamp_ns: u64) -> (MarkerArray, TFMessage) {
        self.trace.add(state);
        let a = self.links.as_ref().and_then(|l| pivot_a(state, l));
        (
            markers(state, self.trace.points(), a, stamp_ns, &self.cfg),
            transforms(state, stamp_ns, &self.cfg),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn state() -> PlantState {
        PlantState {
            pivot_b_x_m: 0.5,
            pivot_b_y_m: 0.45,
            cg_x_m: 0.7,
            cg_y_m: 0.6,
            pitch_deg: 12.0,
            radius_m: 0.16,
            width_m: 0.19,
            wheel_x_m: vec![0.1, 0.8, 1.5],
            wheel_y_m: vec![0.16, 0.2, 0.35],
            slip: vec![0.0, 0.25, 0.9],
            ..PlantState::default()
        }
    }

    /// Rotates base_link vector v into odom: R_y(θ)·v.
    fn to_odom(q: &Quaternion, v: &Vector3) -> (f64, f64, f64) {
        let theta = 2.0 * q.y.atan2(q.w);
        let (c, s) = (theta.cos(), theta.sin());
        (c * v.x + s * v.z, v.y, -s * v.x + c * v.z)
    }

    #[test]
    fn wheels_are_cylinders_of_the_current_size_at_the_wheel_centres() {
        let cfg = SceneConfig::default();
        let m = markers(&state(), &[[0.0, 0.0], [2.0, 0.3]], None, 5, &cfg);
        let wheels: Vec<&Marker> = m.markers.iter().filter(|m| m.ns == "wheels").collect();
        assert_eq!(wheels.len(), 6);
        for (k, w) in wheels.iter().enumerate() {
            let i = k % 3;
            assert_eq!(w.marker_type, Marker::CYLINDER);
            assert_eq!((w.scale.x, w.scale.y, w.scale.z), (0.32, 0.32, 0.19));
            assert_eq!(w.pose.position.x, state().wheel_x_m[i]);
            assert_eq!(w.pose.position.z, state().wheel_y_m[i]);
            assert_eq!(w.pose.position.y, if k < 3 { 0.4 } else { -0.4 });
            assert_eq!(w.header.frame_id, ODOM);
        }
        // Slip colours: green, yellow, red.
        assert_eq!((wheels[0].color.r, wheels[0].color.g), (0.0, 1.0));
        assert_eq!((wheels[1].color.r, wheels[1].color.g), (1.0, 1.0));
        assert_eq!((wheels[2].color.r, wheels[2].color.g), (1.0, 0.0));
        let ground = &m.markers[0];
        assert_eq!((ground.ns.as_str(), ground.points.len()), ("ground", 2));
        assert_eq!(ground.points[1].z, 0.3);
        let rocker = m.markers.iter().find(|m| m.ns == "rocker").unwrap();
        assert_eq!(rocker.points.len(), 2);
    }

    #[test]
    fn ground_trace_keeps_corners_and_drops_straight_runs() {
        let mut g = GroundTrace::new(1.0);
        // Flat to x = 2, then a 0.1 rise per metre.
        let h = |x: f64| if x < 2.0 { 0.0 } else { 0.1 * (x - 2.0) };
        for k in 0..400 {
            let x0 = k as f64 * 0.01;
            let xs = vec![x0, x0 + 0.7, x0 + 1.3];
            let s = PlantState {
                ground_y_m: xs.iter().map(|x| h(*x)).collect(),
                wheel_x_m: xs,
                ..PlantState::default()
            };
            g.add(&s);
        }
        let p = g.points();
        // Rear wheel at 3.99: the window starts at 2.99 with one point before it (the corner).
        assert!(p.len() <= 4, "{p:?}");
        assert!(p.iter().any(|q| (q[0] - 2.0).abs() < 0.011), "{p:?}");
        assert!((p.last().unwrap()[0] - 5.29).abs() < 1e-9);
        for q in p {
            assert!((q[1] - h(q[0])).abs() < 1e-9);
        }
    }

    #[test]
    fn wheel_frames_compose_to_the_wheel_centres() {
        let s = state();
        let tf = transforms(&s, 7, &SceneConfig::default());
        let base = &tf.transforms[0];
        assert_eq!(
            (base.header.frame_id.as_str(), base.child_frame_id.as_str()),
            (ODOM, BASE_LINK)
        );
        // A nose-up pitch turns base_link's x axis upwards.
        let (_, _, zx) = to_odom(
            &base.transform.rotation,
            &Vector3 {
                x: 1.0,
                y: 0.0,
                z: 0.0,
            },
        );
        assert!((zx - 12f64.to_radians().sin()).abs() < 1e-12);
        assert_eq!(tf.transforms.len(), 7);
        for (k, t) in tf.transforms[1..].iter().enumerate() {
            let i = k % 3;
            let (x, y, z) = to_odom(&base.transform.rotation, &t.transform.translation);
            assert!(
                (x + s.cg_x_m - s.wheel_x_m[i]).abs() < 1e-12,
                "{}",
                t.child_frame_id
            );
            assert!((z + s.cg_y_m - s.wheel_y_m[i]).abs() < 1e-12);
            assert_eq!(y, if k < 3 { 0.4 } else { -0.4 });
        }
        assert_eq!(tf.transforms[3].child_frame_id, "front_left_wheel");
    }
}
