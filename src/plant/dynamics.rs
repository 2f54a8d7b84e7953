//! Forward dynamics of one rover side (thesis 4.38–4.51) in minimal coordinates.
//!
//! q = (x_B, y_B, θ₁, θ₂): pivot B, pitch θ₁ of the rocker+chassis from its nominal pose and
//! bogie angle θ₂ relative to it, so the pin joint at B holds exactly (no constraint drift).
//! The mass matrix comes from the body Jacobians, M = Σ m Jᵀ J + I eᵀ e; the generalised
//! forces from gravity, the wheel–soil resultants at the wheel centres and the motor stator
//! reactions. Wheel spins ω (world frame, positive rolling forward) are extra DOFs with
//! I_w ω̇ = τ_motor − T_soil. One step is linearly implicit in the velocities (motor line,
//! slip and contact damping are stiff against the small wheel inertia) and then updates q
//! with the new velocities (semi-implicit Euler). Eliminating the pin force (F_x, F_y) from
//! the thesis's eight equations (4.38–4.43 with the joint conditions 4.50–4.51) gives these
//! four; the appendix code's sign and inertia slips are not carried over.

use nalgebra::{Rotation2, SMatrix, SVector, Vector2};
use serde::Serialize;

use super::geometry::MassModel;
use super::table_set::{ShapePath, TableSet};
use super::terrain::Terrain;
use crate::error::{Error, Result};
use crate::physics::contact::{self, ContactAngles, Wheel, WheelForces};
use crate::physics::contact_table::ContactModel;
use crate::physics::{Motor, MotorLaw};

/// Rocker+chassis and bogie indices.
pub const ROCKER_CHASSIS: usize = 0;
pub const BOGIE: usize = 1;
/// Which body carries each wheel (1 rear, 2 middle on the bogie; 3 front on the rocker).
pub const WHEEL_BODY: [usize; 3] = [BOGIE, BOGIE, ROCKER_CHASSIS];

/// Contact knobs (config `contact:`).
#[derive(Debug, Clone, PartialEq, Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ContactParams {
    /// Normal damping of the plastic soil (Chrono SCM style), N·s/m per wheel. The soil does
    /// not pull the wheel down: the normal force is clamped at zero.
    pub damping_n_s_per_m: f64,
    /// Speed scale below which shear (traction, rolling resistance, soil torque) fades out
    /// and the contact tends to the symmetric static patch of (4.5), m/s.
    pub rest_speed_mps: f64,
    /// Tangential damping of the soil under a wheel at rest, in parallel with the Janosi
    /// shear spring of the patch (docs/contact_regimes.md), N·s/m per wheel.
    #[serde(default = "default_shear_damping")]
    pub shear_damping_n_s_per_m: f64,
}

fn default_shear_damping() -> f64 {
    ContactParams::default().shear_damping_n_s_per_m
}

impl Default for ContactParams {
    fn default() -> Self {
        ContactParams {
            damping_n_s_per_m: 1500.0,
            rest_speed_mps: 0.005,
            shear_damping_n_s_per_m: 300.0,
        }
    }
}

/// Mechanical stops of the bogie joint (config `joints:`): beyond a limit a stiff, damped
/// spring acts on the bogie angle. In this one-side model the rocker and the chassis are one
/// body (the rocker's own joint is the differential to the other side), so only the bogie has
/// a joint to stop.
#[derive(Debug, Clone, PartialEq, Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JointLimits {
    /// Bogie angle relative to the rocker, lower and upper stop, degrees.
    pub bogie_deg: [f64; 2],
    /// Stop stiffness, N·m/rad.
    pub stop_stiffness_nm_per_rad: f64,
    /// Stop damping while in the stop, N·m·s/rad.
    pub stop_damping_nm_s_per_rad: f64,
}

impl Default for JointLimits {
    fn default() -> Self {
        JointLimits {
            bogie_deg: [-30.0, 30.0],
            stop_stiffness_nm_per_rad: 5000.0,
            stop_damping_nm_s_per_rad: 100.0,
        }
    }
}

impl JointLimits {
    /// Stop torque on the bogie angle and its slopes −∂τ/∂q, −∂τ/∂q̇ (zero inside the limits).
    fn stop(&self, angle: f64, rate: f64) -> (f64, f64, f64) {
        let (lo, hi) = (
            self.bogie_deg[0].to_radians(),
            self.bogie_deg[1].to_radians(),
        );
        let over = if angle > hi {
            angle - hi
        } else if angle < lo {
            angle - lo
        } else {
            return (0.0, 0.0, 0.0);
        };
        let (k, c) = (
            self.stop_stiffness_nm_per_rad,
            self.stop_damping_nm_s_per_rad,
        );
        let tau = -k * over - c * rate;
        // The stop pushes, never pulls.
        if tau * over > 0.0 {
            return (0.0, 0.0, 0.0);
        }
        (tau, k, c)
    }
}

/// Generalised state.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DynState {
    pub q: [f64; 4],
    pub qd: [f64; 4],
    /// Wheel spin, rad/s (positive rolling forward).
    pub omega: [f64; 3],
    /// Shear displacement of each wheel's contact patch while (nearly) at rest, m: the
    /// Janosi j of a soil that the wheel has pushed forward (positive) without rolling.
    pub shear_m: [f64; 3],
}

/// One wheel's contact in one step.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct WheelContact {
    pub in_contact: bool,
    /// Penetration of the wheel circle into the ground along the local normal, m.
    pub sinkage_m: f64,
    pub angles: ContactAngles,
    pub slip: f64,
    /// Resultants along the local tangent/normal (shear blended in with speed, damping added).
    pub local: WheelForces,
    /// Resultant force on the wheel centre in the world frame, N.
    pub force_world_n: [f64; 2],
    /// Local terrain slope at the contact, rad.
    pub ground_slope_rad: f64,
    /// Index of the soil at the contact ([`Terrain::soil`]).
    #[serde(skip)]
    pub soil_index: usize,
}

impl WheelContact {
    const NONE: WheelContact = WheelContact {
        in_contact: false,
        sinkage_m: 0.0,
        angles: ContactAngles::NONE,
        slip: 0.0,
        local: WheelForces {
            drawbar_pull_n: 0.0,
            vertical_n: 0.0,
            torque_nm: 0.0,
        },
        force_world_n: [0.0, 0.0],
        ground_slope_rad: 0.0,
        soil_index: 0,
    };
}

/// Linearisation of one wheel's forces in its tangential velocity and spin.
#[derive(Debug, Clone, Copy, Default)]
struct ContactJac {
    t: Vector2<f64>,
    n: Vector2<f64>,
    /// ∂(F_t, F_n, T)/∂v_t and ∂/∂ω; ∂F_n/∂v_n = −c.
    d_dv: [f64; 3],
    d_dw: [f64; 3],
    damping: f64,
    /// Arc length of the static patch, m (relaxation length of the rest shear).
    patch_m: f64,
    /// Rest shear in this step: weight 1 − μ, force at the step's start, its implicit slope
    /// ∂F/∂w and its Mohr–Coulomb capacity.
    rest: [f64; 4],
}

/// A wheel's cached slip derivative ∂(F_t, F_n, T)/∂s of the rolling model, refreshed when
/// slip, entry angle or radius moved, or after a few steps. A lagged derivative only changes
/// the implicit matrix (the step stays first-order consistent), and halves the force
/// evaluations in steady driving.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct SlipJacobian {
    slip: f64,
    entry: f64,
    radius: f64,
    d: [f64; 3],
    age: u32,
    valid: bool,
}

impl SlipJacobian {
    fn stale(&self, slip: f64, entry: f64, radius: f64) -> bool {
        !self.valid
            || self.age >= 8
            || (slip - self.slip).abs() > 0.01
            || (entry - self.entry).abs() > 0.02 * self.entry
            || (radius - self.radius).abs() > 1e-4
    }
}

/// Contact-model state a plant carries between steps.
#[derive(Debug, Clone, Default)]
pub struct ContactCache {
    /// Each wheel's lagged slip derivative (quadrature).
    pub jacobians: [SlipJacobian; 3],
    /// Tables in use (tabulated model).
    pub tables: TableSet,
    /// The state the last step ended in and its kinematics (the next step starts there).
    pub kinematics: Option<(DynState, Kinematics)>,
    /// Where on the terrain each wheel's ground search started last ([`Terrain::closest_from`]).
    pub ground: [usize; 3],
}

impl ContactCache {
    /// The plant's terrain changed: its soil indices are new.
    pub fn new_terrain(&mut self) {
        self.tables.new_terrain();
        self.ground = [0; 3];
    }
}

/// Constant model data.
#[derive(Debug, Clone)]
pub struct Dynamics {
    mass: [f64; 2],
    inertia: [f64; 2],
    cg0: [Vector2<f64>; 2],
    wheel0: [Vector2<f64>; 3],
    pivot_a0: Vector2<f64>,
    pub gravity: f64,
    pub wheel_inertia: f64,
    pub contact: ContactParams,
    pub motor: Motor,
    pub joints: JointLimits,
    /// Settling before t = 0: rest regime only (no rolling shear).
    pub settling: bool,
    /// Rolling-contact model: quadrature or table.
    pub contact_model: ContactModel,
    /// How the width follows the radius while the wheel reshapes (the tabulated model's
    /// radius-grid tables); `None`: a reshaping wheel takes the quadrature.
    pub shape_path: Option<ShapePath>,
}

/// Kinematic snapshot: world positions and velocities of the points that matter.
#[derive(Debug, Clone, Copy)]
pub struct Kinematics {
    pub pivot_b: Vector2<f64>,
    pub pivot_a: Vector2<f64>,
    pub cg: [Vector2<f64>; 2],
    pub wheel: [Vector2<f64>; 3],
    pub wheel_vel: [Vector2<f64>; 3],
    /// Body angles φ (world), rad.
    pub phi: [f64; 2],
    pub phid: [f64; 2],
    /// Offsets from B (world) of CGs and wheels.
    cg_off: [Vector2<f64>; 2],
    wheel_off: [Vector2<f64>; 3],
}

fn perp(v: Vector2<f64>) -> Vector2<f64> {
    Vector2::new(-v.y, v.x)
}

/// Angle row e_k: φ_k = e_k · q.
fn angle_row(body: usize) -> SVector<f64, 4> {
    if body == BOGIE {
        SVector::<f64, 4>::new(0.0, 0.0, 1.0, 1.0)
    } else {
        SVector::<f64, 4>::new(0.0, 0.0, 1.0, 0.0)
    }
}

/// Point Jacobian (2×4) of a body point with world offset `off` from B.
fn point_jac(body: usize, off: Vector2<f64>) -> SMatrix<f64, 2, 4> {
    let p = perp(off);
    let th2 = if body == BOGIE { 1.0 } else { 0.0 };
    SMatrix::<f64, 2, 4>::new(1.0, 0.0, p.x, p.x * th2, 0.0, 1.0, p.y, p.y * th2)
}

/// Unclamped motor line at (duty, ω): torque and slope −∂τ/∂ω (4.27 or armature law).
fn motor_line(motor: &Motor, duty: f64, omega: f64) -> (f64, f64) {
    let ts = motor.stall_torque_nm;
    let wn = motor.no_load_speed_rad_s();
    let d = duty.clamp(-100.0, 100.0);
    match motor.law {
        MotorLaw::Thesis => {
            let k = ts * 100.0 / (wn * d.abs().max(1e-6));
            let sign = if d > 0.0 {
                1.0
            } else if d < 0.0 {
                -1.0
            } else {
                0.0
            };
            (ts * sign - k * omega, k)
        }
        MotorLaw::Armature => {
            let k = ts / wn;
            (ts * d / 100.0 - k * omega, k)
        }
    }
}

/// Smooth 0→1 ramp (3x² − 2x³) and its derivative.
fn smoothstep(x: f64) -> (f64, f64) {
    if x <= 0.0 {
        (0.0, 0.0)
    } else if x >= 1.0 {
        (1.0, 0.0)
    } else {
        (x * x * (3.0 - 2.0 * x), 6.0 * x * (1.0 - x))
    }
}

/// Slip (4.1) via `contact::slip_ratio` and its partial derivatives in rim and ground speed.
fn slip_and_partials(rim: f64, v: f64) -> (f64, f64, f64) {
    let s = contact::slip_ratio(rim, v);
    if s.abs() >= contact::SLIP_LIMIT || (rim.abs() < 1e-9 && v.abs() < 1e-9) {
        return (s, 0.0, 0.0);
    }
    if rim.abs() >= v.abs() {
        (s, v / (rim * rim), -1.0 / rim)
    } else {
        (s, 1.0 / v, -rim / (v * v))
    }
}

impl Dynamics {
    pub fn new(
        mm: &MassModel,
        gravity: f64,
        wheel_inertia: f64,
        contact: ContactParams,
        motor: Motor,
        joints: JointLimits,
    ) -> Dynamics {
        let b = Vector2::from(mm.bogie_pivot_m);
        let v = |p: [f64; 2]| Vector2::from(p) - b;
        Dynamics {
            mass: [mm.rocker_chassis.mass_kg, mm.bogie.mass_kg],
            inertia: [mm.rocker_chassis.inertia_kgm2, mm.bogie.inertia_kgm2],
            cg0: [v(mm.rocker_chassis.cg_m), v(mm.bogie.cg_m)],
            wheel0: [v(mm.wheels_m[0]), v(mm.wheels_m[1]), v(mm.wheels_m[2])],
            pivot_a0: v(mm.rocker_pivot_m),
            gravity,
            wheel_inertia,
            contact,
            motor,
            joints,
            settling: false,
            contact_model: ContactModel::Exact,
            shape_path: None,
        }
    }

    /// Body masses (rocker+chassis, bogie), kg.
    pub fn masses(&self) -> [f64; 2] {
        self.mass
    }

    /// Nominal wheel-centre offsets from B.
    pub fn wheel_offsets(&self) -> [Vector2<f64>; 3] {
        self.wheel0
    }

    /// Positions and velocities for a state (forward kinematics).
    pub fn kinematics(&self, s: &DynState) -> Kinematics {
        let b = Vector2::new(s.q[0], s.q[1]);
        let bd = Vector2::new(s.qd[0], s.qd[1]);
        let phi = [s.q[2], s.q[2] + s.q[3]];
        let phid = [s.qd[2], s.qd[2] + s.qd[3]];
        let rot = [Rotation2::new(phi[0]), Rotation2::new(phi[1])];
        let cg_off = [rot[0] * self.cg0[0], rot[1] * self.cg0[1]];
        let mut wheel_off = [Vector2::zeros(); 3];
        let mut wheel = [Vector2::zeros(); 3];
        let mut wheel_vel = [Vector2::zeros(); 3];
        for i in 0..3 {
            let k = WHEEL_BODY[i];
            wheel_off[i] = rot[k] * self.wheel0[i];
            wheel[i] = b + wheel_off[i];
            wheel_vel[i] = bd + perp(wheel_off[i]) * phid[k];
        }
        Kinematics {
            pivot_b: b,
            pivot_a: b + rot[0] * self.pivot_a0,
            cg: [b + cg_off[0], b + cg_off[1]],
            wheel,
            wheel_vel,
            phi,
            phid,
            cg_off,
            wheel_off,
        }
    }

    /// Wheel–soil contact of one wheel (angles from the local terrain normal, forces along
    /// the local tangent/normal then rotated to the world frame). `shear_m` is the wheel's
    /// rest shear state and `dt` the step it will be advanced by (its spring is implicit).
    #[allow(clippy::too_many_arguments)]
    fn wheel_contact(
        &self,
        terrain: &Terrain,
        wheel: &Wheel,
        centre: Vector2<f64>,
        vel: Vector2<f64>,
        omega: f64,
        shear_m: f64,
        dt: f64,
        cache: &mut SlipJacobian,
        ground_hint: &mut usize,
        tables: Option<&mut TableSet>,
    ) -> Result<(WheelContact, ContactJac)> {
        let r = wheel.radius_m;
        let g = terrain.closest_from(centre, r * 1.05, ground_hint);
        let n = g.normal;
        let t = Vector2::new(n.y, -n.x);
        let v_t = t.dot(&vel);
        let v_n = n.dot(&vel);
        let rim = r * omega;
        // Driving backwards mirrors the patch: the stress model runs in the travel direction
        // (slip positive when the rim outruns the ground), tangential force and torque flip.
        let dir = if rim.abs() >= v_t.abs() {
            if rim < 0.0 {
                -1.0
            } else {
                1.0
            }
        } else if v_t < 0.0 {
            -1.0
        } else {
            1.0
        };
        let (slip, ds_drim, ds_dv) = slip_and_partials(dir * rim, dir * v_t);
        let (ds_drim, ds_dv) = (ds_drim * dir, ds_dv * dir);
        if g.distance_m >= r {
            let mut c = WheelContact::NONE;
            c.slip = slip;
            return Ok((
                c,
                ContactJac {
                    t,
                    n,
                    ..Default::default()
                },
            ));
        }
        let cos_f = g.distance_m / r;
        let entry = cos_f.clamp(-1.0, 1.0).acos();
        if entry > contact::MAX_ENTRY_RAD {
            return Err(Error::NoSolution(format!(
                "wheel buried at x = {:.3} m: entry angle {:.0}° (the step diverged or the \
                 soil cannot carry the rover)",
                centre.x,
                entry.to_degrees()
            )));
        }
        let soil_index = terrain.soil_index_at(g.point.x);
        let soil = terrain.soil(soil_index);
        let u = rim.abs().max(v_t.abs());
        let vref = self.contact.rest_speed_mps;
        let (mu, dmu) = if self.settling {
            (0.0, 0.0)
        } else {
            smoothstep(u / vref)
        };
        let dmu_du = dmu / vref;
        let (du_dw, du_dv) = if rim.abs() >= v_t.abs() {
            (r * rim.signum(), 0.0)
        } else {
            (0.0, v_t.signum())
        };
        // Static symmetric patch (4.5) at rest, rolling model (4.9–4.14) in motion.
        let fz_static = if mu < 1.0 {
            contact::static_load(soil, wheel, entry)
        } else {
            0.0
        };
        let rolling_angles = (mu > 0.0).then(|| ContactAngles::from_entry(soil, entry, slip));
        let table = match (self.contact_model, tables) {
            (ContactModel::Tabulated, Some(t)) if mu > 0.0 => {
                t.get(soil_index, soil, wheel, self.shape_path.as_ref())
            }
            _ => None,
        };
        let (roll, droll_ds) = if let Some(table) = table {
            // The table's own slip derivative, lagged as the quadrature's is: the two models
            // then take the same implicit step and differ only in their forces.
            let stale = cache.stale(slip, entry, wheel.radius_m);
            let (f, d_ds) = table.forces_in_motion(entry, slip, stale);
            match d_ds {
                Some(d) => {
                    *cache = SlipJacobian {
                        slip,
                        entry,
                        radius: wheel.radius_m,
                        d,
                        age: 0,
                        valid: true,
                    }
                }
                None => cache.age += 1,
            }
            (f, cache.d)
        } else if let Some(a) = rolling_angles {
            let f0 = contact::rigid_forces(soil, wheel, a, slip);
            if cache.stale(slip, entry, wheel.radius_m) {
                let h = if slip > 1.999 { -1e-4 } else { 1e-4 };
                let a1 = ContactAngles::from_entry(soil, entry, slip + h);
                let f1 = contact::rigid_forces(soil, wheel, a1, slip + h);
                *cache = SlipJacobian {
                    slip,
                    entry,
                    radius: wheel.radius_m,
                    d: [
                        (f1.drawbar_pull_n - f0.drawbar_pull_n) / h,
                        (f1.vertical_n - f0.vertical_n) / h,
                        (f1.torque_nm - f0.torque_nm) / h,
                    ],
                    age: 0,
                    valid: true,
                };
            } else {
                cache.age += 1;
            }
            (f0, cache.d)
        } else {
            (WheelForces::default(), [0.0; 3])
        };
        let fn_elastic = (1.0 - mu) * fz_static + mu * roll.vertical_n;
        let c = self.contact.damping_n_s_per_m;
        let fn_total = fn_elastic - c * v_n;
        let clamped = fn_total <= 0.0;
        let fnorm = fn_total.max(0.0);
        // Rest shear (docs/contact_regimes.md): the patch, pushed by j without rolling, resists
        // with the Janosi law over its Mohr–Coulomb capacity, plus damping; the spring is
        // implicit in the step (j_next = j + dt·w), so its force is taken at j + dt·w.
        let patch = 2.0 * r * entry;
        let w_slip = rim - v_t;
        // (Only a wheel near rest uses it.)
        let rest_cap = if mu < 1.0 {
            soil.cohesion_pa * wheel.width_m * patch
                + fn_elastic.max(0.0) * soil.friction_angle_rad().tan()
        } else {
            0.0
        };
        let (f_rest, df_rest_dw) = if mu < 1.0 && !clamped {
            let cap = rest_cap;
            let k0 = soil.shear_modulus_m;
            let e = (-shear_m.abs() / k0).exp();
            let spring = cap * (1.0 - e) * shear_m.signum();
            let slope = cap / k0 * e * dt + self.contact.shear_damping_n_s_per_m;
            let f = spring + slope * w_slip;
            if f.abs() >= cap {
                (cap.copysign(f), 0.0)
            } else {
                (f, slope)
            }
        } else {
            (0.0, 0.0)
        };
        // A wheel lifting off faster than the soil unloads carries no load and no shear.
        let shear = if clamped { 0.0 } else { mu };
        let ft = dir * shear * roll.drawbar_pull_n + (1.0 - mu) * f_rest;
        let tq = dir * shear * roll.torque_nm + (1.0 - mu) * r * f_rest;
        let base = [
            roll.drawbar_pull_n,
            roll.vertical_n - fz_static,
            roll.torque_nm,
        ];
        let mut d_dv = [0.0; 3];
        let mut d_dw = [0.0; 3];
        for j in 0..3 {
            d_dv[j] = mu * droll_ds[j] * ds_dv + base[j] * dmu_du * du_dv;
            d_dw[j] = mu * droll_ds[j] * ds_drim * r + base[j] * dmu_du * du_dw;
        }
        for j in [0, 2] {
            d_dv[j] *= dir;
            d_dw[j] *= dir;
        }
        // Rest shear: w = rω − v_t, and its fade with μ.
        for (j, arm) in [(0, 1.0), (2, r)] {
            d_dv[j] += arm * ((1.0 - mu) * -df_rest_dw - f_rest * dmu_du * du_dv);
            d_dw[j] += arm * ((1.0 - mu) * df_rest_dw * r - f_rest * dmu_du * du_dw);
        }
        if clamped {
            d_dv = [0.0; 3];
            d_dw = [0.0; 3];
        }
        let f_world = t * ft + n * fnorm;
        let angles = rolling_angles.unwrap_or(ContactAngles {
            entry_rad: entry,
            exit_rad: -entry,
            max_stress_rad: 0.0,
        });
        Ok((
            WheelContact {
                in_contact: true,
                sinkage_m: r - g.distance_m,
                angles,
                slip,
                local: WheelForces {
                    drawbar_pull_n: ft,
                    vertical_n: fnorm,
                    torque_nm: tq,
                },
                force_world_n: [f_world.x, f_world.y],
                // (Level ground, the common case, without the atan2.)
                ground_slope_rad: if n.x == 0.0 && n.y > 0.0 {
                    -n.x
                } else {
                    (-n.x).atan2(n.y)
                },
                soil_index,
            },
            ContactJac {
                t,
                n,
                d_dv,
                d_dw,
                damping: if clamped { 0.0 } else { c },
                patch_m: patch,
                rest: [1.0 - mu, f_rest, df_rest_dw, rest_cap],
            },
        ))
    }

    /// Contacts of the three wheels at a state (no stepping; the rest shear as for a step
    /// of `dt`).
    pub fn contacts(
        &self,
        terrain: &Terrain,
        wheel: &Wheel,
        s: &DynState,
        dt: f64,
    ) -> Result<[WheelContact; 3]> {
        let k = self.kinematics(s);
        let mut out = [WheelContact::NONE; 3];
        for (i, o) in out.iter_mut().enumerate() {
            let mut scratch = SlipJacobian::default();
            *o = self
                .wheel_contact(
                    terrain,
                    wheel,
                    k.wheel[i],
                    k.wheel_vel[i],
                    s.omega[i],
                    s.shear_m[i],
                    dt,
                    &mut scratch,
                    &mut 0,
                    None,
                )?
                .0;
        }
        Ok(out)
    }

    /// Motor speed of wheel i: spin relative to its body (ω + φ̇_k).
    pub fn motor_speed(&self, k: &Kinematics, s: &DynState, i: usize) -> f64 {
        s.omega[i] + k.phid[WHEEL_BODY[i]]
    }

    /// One linearly implicit step of length `dt` at duties `duty` (percent). Returns the
    /// contacts evaluated at the start of the step. `cache` keeps each wheel's slip
    /// derivative between steps (it only shapes the implicit matrix, not the forces) and the
    /// contact tables in use. Also returns the kinematics of the new state, kept in `cache`
    /// for the next step (inlined into its callers, so neither is copied per step).
    #[inline(always)]
    pub fn step<'c>(
        &self,
        terrain: &Terrain,
        wheel: &Wheel,
        duty: [f64; 3],
        s: &mut DynState,
        dt: f64,
        cache: &'c mut ContactCache,
    ) -> Result<([WheelContact; 3], &'c Kinematics)> {
        let ContactCache {
            jacobians,
            tables,
            kinematics,
            ground,
        } = cache;
        let fresh;
        let k: &Kinematics = match kinematics {
            Some((at, k)) if at == s => k,
            _ => {
                fresh = self.kinematics(s);
                &fresh
            }
        };
        tables.begin_step(wheel, self.shape_path.as_ref());
        let mut contacts = [WheelContact::NONE; 3];
        let mut jacs = [ContactJac::default(); 3];
        for i in 0..3 {
            let (c, cj) = self.wheel_contact(
                terrain,
                wheel,
                k.wheel[i],
                k.wheel_vel[i],
                s.omega[i],
                s.shear_m[i],
                dt,
                &mut jacobians[i],
                &mut ground[i],
                Some(tables),
            )?;
            contacts[i] = c;
            jacs[i] = cj;
        }
        // Pass 1: every motor on its (linear) torque–speed line; pass 2 holds the motors
        // whose implicit torque left ±τs at the limit.
        let mut clamp = [0.0; 3];
        let mut du = self.solve_step(k, s, &contacts, &jacs, duty, clamp, dt)?;
        let ts = self.motor.stall_torque_nm;
        let mut again = false;
        for i in 0..3 {
            let w_rel = self.motor_speed(k, s, i);
            let (tau, km) = motor_line(&self.motor, duty[i], w_rel);
            let dw = du[4 + i] + du[2] + if WHEEL_BODY[i] == BOGIE { du[3] } else { 0.0 };
            let tau_new = tau - km * dw;
            if tau_new.abs() > ts {
                clamp[i] = ts.copysign(tau_new);
                again = true;
            }
        }
        // The rest shear is linear in the step's slip-velocity change; where that would
        // carry it past the soil's capacity, it slides at the capacity instead.
        for i in 0..3 {
            let [weight, force, slope, cap] = jacs[i].rest;
            if weight <= 0.0 || slope <= 0.0 {
                continue;
            }
            let j = point_jac(WHEEL_BODY[i], k.wheel_off[i]);
            let dv = j * du.fixed_rows::<4>(0);
            let dw = wheel.radius_m * du[4 + i] - jacs[i].t.dot(&dv);
            let predicted = force + slope * dw;
            if predicted.abs() > cap {
                let r = wheel.radius_m;
                let df = weight * (cap.copysign(predicted) - force);
                let c = &mut contacts[i];
                c.local.drawbar_pull_n += df;
                c.local.torque_nm += r * df;
                c.force_world_n[0] += jacs[i].t.x * df;
                c.force_world_n[1] += jacs[i].t.y * df;
                let cj = &mut jacs[i];
                cj.d_dv[0] += weight * slope;
                cj.d_dw[0] -= weight * slope * r;
                cj.d_dv[2] += r * weight * slope;
                cj.d_dw[2] -= r * weight * slope * r;
                cj.rest[2] = 0.0;
                again = true;
            }
        }
        if again {
            du = self.solve_step(k, s, &contacts, &jacs, duty, clamp, dt)?;
        }
        for j in 0..4 {
            s.qd[j] += du[j];
            s.q[j] += s.qd[j] * dt;
        }
        for i in 0..3 {
            s.omega[i] += du[4 + i];
        }
        // Rest shear: j grows with the slip velocity w = rω − v_t and relaxes as fresh soil
        // enters the patch (rate |v_t|/patch length), implicitly.
        let (at, k1) = kinematics.insert((*s, self.kinematics(s)));
        for i in 0..3 {
            if !contacts[i].in_contact {
                s.shear_m[i] = 0.0;
                continue;
            }
            let v_t = jacs[i].t.dot(&k1.wheel_vel[i]);
            let w = wheel.radius_m * s.omega[i] - v_t;
            let relax = dt * v_t.abs() / jacs[i].patch_m.max(1e-6);
            s.shear_m[i] = (s.shear_m[i] + dt * w) / (1.0 + relax);
        }
        // (The shear is not part of the kinematics; the state they belong to is.)
        *at = *s;
        Ok((contacts, k1))
    }

    /// Assembles and solves (M − dt·∂f/∂u) Δu = dt·f for the velocity increment
    /// u = (q̇, ω). The three wheel spins couple to the linkage only through their own
    /// row and column, so their block is diagonal: they are eliminated first (a Schur
    /// complement, 4×4 left to factor) unless a pivot there is small, when the whole 7×7
    /// system is factored with row pivoting.
    #[allow(clippy::too_many_arguments)]
    fn solve_step(
        &self,
        k: &Kinematics,
        s: &DynState,
        contacts: &[WheelContact; 3],
        jacs: &[ContactJac; 3],
        duty: [f64; 3],
        clamp: [f64; 3],
        dt: f64,
    ) -> Result<SVector<f64, 7>> {
        // Linkage block: mass matrix, forces and force slopes in q̇.
        let mut m = SMatrix::<f64, 4, 4>::zeros();
        let mut f = SVector::<f64, 4>::zeros();
        let mut d = SMatrix::<f64, 4, 4>::zeros();
        // Wheel spins: ∂Q/∂ω_i (column), ∂g_i/∂q̇ (row), ∂g_i/∂ω_i and g_i.
        let mut col = [SVector::<f64, 4>::zeros(); 3];
        let mut row = [SVector::<f64, 4>::zeros(); 3];
        let mut diag = [0.0; 3];
        let mut g = [0.0; 3];
        // Bodies: mass matrix, gravity, velocity-product terms (a = … − φ̇² c).
        for b in 0..2 {
            let j = point_jac(b, k.cg_off[b]);
            let e = angle_row(b);
            let mb = self.mass[b];
            m += j.transpose() * j * mb + e * e.transpose() * self.inertia[b];
            let force =
                Vector2::new(0.0, -mb * self.gravity) + k.cg_off[b] * (mb * k.phid[b].powi(2));
            f += j.transpose() * force;
        }
        for i in 0..3 {
            let body = WHEEL_BODY[i];
            let (c, cj) = (&contacts[i], &jacs[i]);
            let j = point_jac(body, k.wheel_off[i]);
            let e = angle_row(body);
            let jt_t = j.transpose() * cj.t; // ∂v_t/∂q̇ as a column
            let jt_n = j.transpose() * cj.n;
            // Motor line, linear in ω (its slope is treated implicitly).
            let w_rel = self.motor_speed(k, s, i);
            let (tau, km) = if clamp[i] == 0.0 {
                motor_line(&self.motor, duty[i], w_rel)
            } else {
                (clamp[i], 0.0)
            };
            let fw = Vector2::from(c.force_world_n);
            f += j.transpose() * fw + e * tau;
            g[i] = tau - c.local.torque_nm;
            // ∂Q/∂q̇ from wheel forces.
            let (dft_dv, dfn_dv) = (cj.d_dv[0], cj.d_dv[1]);
            d += jt_t * (jt_t.transpose() * dft_dv) + jt_n * (jt_t.transpose() * dfn_dv)
                - jt_n * jt_n.transpose() * cj.damping
                - e * e.transpose() * km;
            col[i] = jt_t * cj.d_dw[0] + jt_n * cj.d_dw[1] - e * km;
            row[i] = -e * km - jt_t * cj.d_dv[2];
            diag[i] = -km - cj.d_dw[2];
        }
        // Bogie stop on q₃ (relative bogie angle), its spring implicit like the contact's.
        let (tau, ks, cs) = self.joints.stop(s.q[3], s.qd[3]);
        f[3] += tau - ks * dt * s.qd[3];
        d[(3, 3)] -= ks * dt + cs;
        let system = StepSystem {
            a11: m - d * dt,
            col: col.map(|c| -c * dt),
            row: row.map(|r| -r * dt),
            a22: diag.map(|x| self.wheel_inertia - x * dt),
            rhs1: f * dt,
            rhs2: g.map(|x| x * dt),
        };
        system.solve(0.1 * self.wheel_inertia)
    }
}

/// The step's linear system [A₁₁ A₁₂; A₂₁ A₂₂] (Δq̇, Δω) = (b₁, b₂): A₁₂'s columns and A₂₁'s
/// rows are one per wheel spin, A₂₂ is diagonal.
#[derive(Debug, Clone, Copy)]
struct StepSystem {
    a11: SMatrix<f64, 4, 4>,
    col: [SVector<f64, 4>; 3],
    row: [SVector<f64, 4>; 3],
    a22: [f64; 3],
    rhs1: SVector<f64, 4>,
    rhs2: [f64; 3],
}

impl StepSystem {
    /// Eliminates the spins first when every A₂₂ pivot exceeds `min_pivot`, else factors
    /// the whole matrix.
    fn solve(&self, min_pivot: f64) -> Result<SVector<f64, 7>> {
        if !self.a22.iter().all(|&p| p > min_pivot) {
            return self.solve_full();
        }
        let mut schur = self.a11;
        let mut rhs = self.rhs1;
        for i in 0..3 {
            schur -= self.col[i] * self.row[i].transpose() / self.a22[i];
            rhs -= self.col[i] * (self.rhs2[i] / self.a22[i]);
        }
        let dq = schur.lu().solve(&rhs).ok_or_else(singular)?;
        let mut du = SVector::<f64, 7>::zeros();
        du.fixed_rows_mut::<4>(0).copy_from(&dq);
        for i in 0..3 {
            du[4 + i] = (self.rhs2[i] - self.row[i].dot(&dq)) / self.a22[i];
        }
        Ok(du)
    }

    /// The 7×7 matrix, factored with row pivoting.
    fn solve_full(&self) -> Result<SVector<f64, 7>> {
        let (a, b) = self.full();
        a.lu().solve(&b).ok_or_else(singular)
    }

    fn full(&self) -> (SMatrix<f64, 7, 7>, SVector<f64, 7>) {
        let mut a = SMatrix::<f64, 7, 7>::zeros();
        let mut b = SVector::<f64, 7>::zeros();
        a.fixed_view_mut::<4, 4>(0, 0).copy_from(&self.a11);
        b.fixed_rows_mut::<4>(0).copy_from(&self.rhs1);
        for i in 0..3 {
            a.fixed_view_mut::<4, 1>(0, 4 + i).copy_from(&self.col[i]);
            a.fixed_view_mut::<1, 4>(4 + i, 0)
                .copy_from(&self.row[i].transpose());
            a[(4 + i, 4 + i)] = self.a22[i];
            b[4 + i] = self.rhs2[i];
        }
        (a, b)
    }
}

fn singular() -> Error {
    Error::NoSolution("dynamics: singular step matrix".into())
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(300))]
        /// Eliminating the spins first solves the same system as factoring all of it: both
        /// answers satisfy A·x = b and agree.
        #[test]
        fn spins_eliminated_first_solve_the_full_system(
            a11 in proptest::collection::vec(-1.0f64..1.0, 16),
            coupling in proptest::collection::vec(-1.0f64..1.0, 24),
            a22 in proptest::collection::vec(0.5f64..2.0, 3),
            b in proptest::collection::vec(-10.0f64..10.0, 7),
        ) {
            let mut m = SMatrix::<f64, 4, 4>::from_column_slice(&a11);
            m += SMatrix::<f64, 4, 4>::identity() * 4.0;
            let v = |k: usize| SVector::<f64, 4>::from_column_slice(&coupling[4 * k..4 * k + 4]);
            let sys = StepSystem {
                a11: m,
                col: [v(0), v(1), v(2)],
                row: [v(3), v(4), v(5)],
                a22: [a22[0], a22[1], a22[2]],
                rhs1: SVector::<f64, 4>::from_column_slice(&b[..4]),
                rhs2: [b[4], b[5], b[6]],
            };
            let (a, rhs) = sys.full();
            let schur = sys.solve(0.0).unwrap();
            let full = sys.solve_full().unwrap();
            let scale = rhs.norm().max(1.0);
            prop_assert!((a * schur - rhs).norm() < 1e-9 * scale);
            prop_assert!((schur - full).norm() < 1e-9 * full.norm().max(1.0));
        }
    }
}
