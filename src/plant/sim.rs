//! Stepping API and batch runs of the plant (thesis 4.5.1, Fig. 4.15): initial static
//! equilibrium, duty and wheel commands, per-step outputs and run metrics.

use nalgebra::Vector2;
use serde::Serialize;

use super::actuator::{Actuator, ActuatorStatus};
use super::config::RoverConfig;
use super::dynamics::{ContactCache, DynState, Dynamics, WheelContact};
use super::geometry::{self, MassModel, StaticLoads};
use super::metrics::StuckDetector;
use super::state::{PlantState, WheelState};
use super::table_set::ShapePath;
use super::terrain::Terrain;
use crate::error::{in_range, positive, Error, Result};
use crate::physics::contact::{self, ContactAngles, Wheel};
use crate::physics::contact_table::{ContactModel, ContactTable};
use crate::physics::motor::MotorOutput;
use crate::physics::Motor;

/// Initial motion.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Start {
    /// At rest in static equilibrium (thesis Fig. 4.18).
    Rest,
    /// Rolling at the steady speed of the commanded duty, zero slip (Figs 4.19–4.23).
    Moving,
}

/// How the drive is commanded.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub enum Drive {
    /// PWM duty, percent, all wheels.
    Duty(f64),
    /// Target speed, m/s: the duty comes from feed-forward on the static loads.
    Speed(f64),
}

/// Run options.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Setup {
    pub radius_m: f64,
    /// Width; `None` takes the actuator's coupling curve.
    pub width_m: Option<f64>,
    pub dt_s: f64,
    pub start: Start,
    pub drive: Drive,
}

impl Default for Setup {
    /// The thesis sample simulation: r = 0.15 m, 50 % duty, 1 ms, from rest.
    fn default() -> Self {
        Setup {
            radius_m: 0.15,
            width_m: None,
            dt_s: 0.001,
            start: Start::Rest,
            drive: Drive::Duty(50.0),
        }
    }
}

/// Run metrics.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RunMetrics {
    pub duration_s: f64,
    pub dt_s: f64,
    pub distance_m: f64,
    pub mean_speed_mps: f64,
    pub mean_slip: [f64; 3],
    pub max_slip: [f64; 3],
    /// Net electrical energy drawn by the motors, J.
    pub energy_j: f64,
    pub mean_power_w: f64,
    pub mean_egp_pa: f64,
    pub stuck: bool,
    pub final_pitch_deg: f64,
    pub duty_pct: [f64; 3],
}

/// The sums behind the run metrics, over every step since t = 0.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct RunSums {
    pub steps: u64,
    /// Σ slip over the steps each wheel was in contact, and how many those were.
    pub slip_sum: [f64; 3],
    pub slip_n: [u64; 3],
    /// Σ power·dt, J.
    pub energy_j: f64,
    /// Σ EGP over the wheel-steps in contact, and how many those were.
    pub egp_sum: f64,
    pub egp_n: u64,
}

#[derive(Debug, Clone, Default)]
struct Accum {
    sums: RunSums,
    slip_max: [f64; 3],
    stuck: StuckDetector,
}

/// Longest settling before t = 0 on non-level ground, s.
const SETTLE_MAX_S: f64 = 5.0;
/// Shortest settling (the slowest mode, the tangential shear spring, takes ≈ 0.2 s), s.
const SETTLE_MIN_S: f64 = 0.5;

/// The plant: model, terrain, actuator and state.
#[derive(Debug, Clone)]
pub struct Plant {
    dynamics: Dynamics,
    mass_model: MassModel,
    terrain: Terrain,
    actuator: Actuator,
    /// How the width follows the radius (held when the setup sets it).
    shape: ShapePath,
    state: DynState,
    duty: [f64; 3],
    dt: f64,
    time: f64,
    steps: u64,
    x0: f64,
    out: PlantState,
    acc: Accum,
    static_loads: StaticLoads,
    jacobians: ContactCache,
}

fn v2(p: Vector2<f64>) -> [f64; 2] {
    [p.x, p.y]
}

impl Plant {
    /// Builds the plant in static equilibrium (static loads 4.52–4.57, static sinkage 4.5),
    /// validating every input before anything runs.
    pub fn new(config: RoverConfig, terrain: Terrain, setup: Setup) -> Result<Plant> {
        Plant::with_contact(config, terrain, setup, ContactModel::Exact)
    }

    /// As [`Plant::new`], with the rolling contact evaluated by `contact` (the quadrature of
    /// 4.12–4.14, or its table; docs/contact_model.md). The initial equilibrium and the
    /// static patch always take the quadrature.
    pub fn with_contact(
        config: RoverConfig,
        terrain: Terrain,
        setup: Setup,
        contact: ContactModel,
    ) -> Result<Plant> {
        config.validate()?;
        let actuator = Actuator::new(config.actuator.clone(), setup.radius_m)?;
        let width_override = match setup.width_m {
            Some(w) => {
                let c = &config.actuator;
                let (a, b) = (c.width_for(c.radius_min_m), c.width_for(c.radius_max_m));
                Some(in_range(
                    "wheel width_m (actuator range)",
                    w,
                    a.min(b),
                    a.max(b),
                )?)
            }
            None => None,
        };
        positive("dt_s", setup.dt_s)?;
        let mass_model = config.geometry.mass_model(&config.masses)?;
        let dynamics = Dynamics::new(
            &mass_model,
            config.gravity_mps2,
            config.wheel_spin_inertia_kgm2,
            config.contact.clone(),
            config.motor.clone(),
            config.joints.clone(),
        );
        let mut dynamics = dynamics;
        dynamics.contact_model = contact;
        let shape = match width_override {
            Some(w) => ShapePath::FixedWidth(w),
            None => ShapePath::Coupling(config.actuator.clone()),
        };
        dynamics.shape_path = Some(shape.clone());
        let wheel = Wheel::new(setup.radius_m, shape.wheel_at(actuator.radius_m()).width_m)?;
        let (state, loads) =
            static_pose(&dynamics, &mass_model, &terrain, &wheel).map_err(|e| {
                Error::NoSolution(format!(
                    "initial pose on terrain '{}': the rover cannot stand at its start \
                     (rear wheel at x = {:.2} m): {e}",
                    terrain.name, mass_model.wheels_m[0][0]
                ))
            })?;
        let mut plant = Plant {
            dynamics,
            mass_model,
            terrain,
            actuator,
            shape,
            state,
            duty: [0.0; 3],
            dt: setup.dt_s,
            time: 0.0,
            steps: 0,
            x0: state.q[0],
            out: empty_state(),
            acc: Accum::default(),
            static_loads: loads,
            jacobians: ContactCache::default(),
        };
        plant.check_step()?;
        plant.settle()?;
        let duty = match setup.drive {
            Drive::Duty(d) => [Motor::check_duty(d)?; 3],
            Drive::Speed(v) => plant.duty_for_speed(in_range("speed_mps", v, -2.0, 2.0)?)?,
        };
        plant.set_duty(duty)?;
        if setup.start == Start::Moving {
            let (v, slips) = plant.steady_speed(duty)?;
            plant.state.qd[0] = v;
            for (i, s) in slips.iter().enumerate() {
                plant.state.omega[i] = v / (wheel.radius_m * (1.0 - s));
            }
        }
        plant.out = plant.observe(&plant.contacts()?, &plant.kin());
        Ok(plant)
    }

    /// Stability criterion: dt·√(k_z/m_w) ≤ 0.5 for every wheel and every soil of the
    /// terrain, with k_z the soil's vertical stiffness dW/dz at the static sinkage under the
    /// wheel's static load W and m_w = W/g the mass it carries (the contact's normal mode is
    /// integrated explicitly; semi-implicit Euler is stable below 2, the margin covers the
    /// stiffening with sinkage). Also dt ≤ 0.02 s.
    fn check_step(&self) -> Result<()> {
        let wheel = self.wheel();
        let mut limit: f64 = 0.02;
        for soil in self.terrain.soils() {
            for load in self.static_loads.wheel_n {
                let th = contact::static_contact_angle(soil, &wheel, load)?;
                let h = 1e-5;
                let dw = contact::static_load(soil, &wheel, th + h)
                    - contact::static_load(soil, &wheel, th - h);
                let dz = wheel.radius_m * ((th - h).cos() - (th + h).cos());
                let (k, m) = (dw / dz, load / self.dynamics.gravity);
                if k > 0.0 && m > 0.0 {
                    limit = limit.min(0.5 / (k / m).sqrt());
                }
            }
        }
        if self.dt > limit {
            return Err(Error::InvalidParameter {
                what: "dt_s".into(),
                value: self.dt,
                reason: format!(
                    "step too large for stability: need dt ≤ {limit:.4} s (dt·√(k_z/m_wheel) \
                     ≤ 0.5 with each soil's vertical stiffness at the static sinkage, and at \
                     most 0.02 s)"
                ),
            });
        }
        Ok(())
    }

    /// Lets the rover come to rest before t = 0 when the ground under a wheel is not level:
    /// from the static pose, the dynamics run in the rest regime only (static patch and rest
    /// shear, no rolling shear) with the motors braking (0 % duty) until every
    /// speed is below 1e-7 (m/s, rad/s) after at least [`SETTLE_MIN_S`], or [`SETTLE_MAX_S`]
    /// pass; then the speeds are zeroed.
    /// The contact loads and the rest shear of the patches are then those of static
    /// equilibrium on that ground (on level ground the static pose already is).
    fn settle(&mut self) -> Result<()> {
        let k = self.kin();
        let level = k
            .wheel
            .iter()
            .all(|w| self.terrain.slope_rad(w.x).abs() < 1e-9);
        if level {
            return Ok(());
        }
        let wheel = self.wheel();
        self.dynamics.settling = true;
        let settled = self.settle_steps(&wheel);
        self.dynamics.settling = false;
        settled?;
        self.state.qd = [0.0; 4];
        self.state.omega = [0.0; 3];
        self.jacobians = ContactCache::default();
        self.x0 = self.state.q[0];
        Ok(())
    }

    fn settle_steps(&mut self, wheel: &Wheel) -> Result<()> {
        let steps = (SETTLE_MAX_S / self.dt).ceil() as u64;
        let at_least = (SETTLE_MIN_S / self.dt).ceil() as u64;
        for n in 0..steps {
            self.dynamics
                .step(
                    &self.terrain,
                    wheel,
                    [0.0; 3],
                    &mut self.state,
                    self.dt,
                    &mut self.jacobians,
                )
                .map_err(|e| {
                    Error::NoSolution(format!("settling on terrain '{}': {e}", self.terrain.name))
                })?;
            let s = &self.state;
            if !s
                .q
                .iter()
                .chain(&s.qd)
                .chain(&s.omega)
                .all(|v| v.is_finite())
            {
                return Err(Error::NoSolution(format!(
                    "settling on terrain '{}': non-finite state",
                    self.terrain.name
                )));
            }
            if n >= at_least && s.qd.iter().chain(&s.omega).all(|v| v.abs() < 1e-7) {
                break;
            }
        }
        Ok(())
    }

    /// Duties giving `speed_mps` on flat ground (feed-forward): each wheel at the slip where
    /// its drawbar pull vanishes under its static load, and the motor torque that balances
    /// the soil torque there.
    pub fn duty_for_speed(&self, speed_mps: f64) -> Result<[f64; 3]> {
        let wheel = self.wheel();
        let mut out = [0.0; 3];
        for (i, d) in out.iter_mut().enumerate() {
            let (s, t) = self.self_propelled(i)?;
            let omega = speed_mps / (wheel.radius_m * (1.0 - s));
            *d = self.dynamics.motor.duty_for(t * speed_mps.signum(), omega);
        }
        Ok(out)
    }

    /// Steady speed and per-wheel slip at the given duties (mean over wheels).
    fn steady_speed(&self, duty: [f64; 3]) -> Result<(f64, [f64; 3])> {
        let wheel = self.wheel();
        let wn = self.dynamics.motor.no_load_speed_rad_s();
        let mut v_sum = 0.0;
        let mut slips = [0.0; 3];
        for (i, sl) in slips.iter_mut().enumerate() {
            let (s, t) = self.self_propelled(i)?;
            *sl = s;
            // Motor torque falls with speed: bisection for τ(ω) = T.
            let (mut lo, mut hi) = (0.0, wn);
            for _ in 0..60 {
                let mid = 0.5 * (lo + hi);
                if self.dynamics.motor.torque(duty[i], mid) > t {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            v_sum += 0.5 * (lo + hi) * wheel.radius_m * (1.0 - s);
        }
        Ok((v_sum / 3.0, slips))
    }

    /// Slip at which wheel i's drawbar pull vanishes under its static load, and its torque.
    fn self_propelled(&self, i: usize) -> Result<(f64, f64)> {
        let wheel = self.wheel();
        let soil = self.terrain.soil_at(self.kin().wheel[i].x);
        let load = self.static_loads.wheel_n[i];
        // The tabulated model starts at its own self-propelled point (Newton on its table).
        if self.dynamics.contact_model == ContactModel::Tabulated {
            let guess = contact::static_contact_angle(soil, &wheel, load)?;
            let table = ContactTable::shared(soil, &wheel);
            if let Some((_, s, f)) = table.self_propelled(load, guess, -0.5, 0.95) {
                if s < 0.95 {
                    return Ok((s, f.forces.torque_nm));
                }
            }
        }
        let pull = |s: f64| contact::rigid_equilibrium(soil, &wheel, load, s).map(|e| e.forces);
        let hi = 0.95;
        if pull(hi)?.drawbar_pull_n <= 0.0 {
            return Ok((hi, pull(hi)?.torque_nm));
        }
        let mut conv = roots::SimpleConvergency {
            eps: 1e-7,
            max_iter: 60,
        };
        let s = roots::find_root_brent(
            -0.5,
            hi,
            |s| pull(s).map_or(f64::NAN, |f| f.drawbar_pull_n),
            &mut conv,
        )
        .map_err(|e| Error::NoSolution(format!("self-propelled slip of wheel {}: {e:?}", i + 1)))?;
        Ok((s, pull(s)?.torque_nm))
    }

    fn kin(&self) -> super::dynamics::Kinematics {
        self.dynamics.kinematics(&self.state)
    }

    /// Current wheel shape.
    pub fn wheel(&self) -> Wheel {
        self.shape.wheel_at(self.actuator.radius_m())
    }

    fn contacts(&self) -> Result<[WheelContact; 3]> {
        self.dynamics
            .contacts(&self.terrain, &self.wheel(), &self.state, self.dt)
    }

    /// Sets the PWM duty of each wheel, percent (−100..100).
    pub fn set_duty(&mut self, duty: [f64; 3]) -> Result<()> {
        for d in duty {
            Motor::check_duty(d)?;
        }
        self.duty = duty;
        Ok(())
    }

    pub fn duty(&self) -> [f64; 3] {
        self.duty
    }

    /// Commands the wheel radius (all wheels); the width follows the coupling curve.
    pub fn command_wheel(&mut self, radius_m: f64) -> Result<()> {
        self.actuator.command(radius_m)
    }

    /// The wheel actuator (status, target).
    pub fn actuator(&self) -> &Actuator {
        &self.actuator
    }

    /// Marks the wheel actuator faulted (HIL fault injection).
    pub fn set_actuator_fault(&mut self, faulted: bool) {
        self.actuator.set_fault(faulted);
    }

    pub fn terrain(&self) -> &Terrain {
        &self.terrain
    }

    /// Replaces the ground (the bag replay extends it as terrain messages arrive); the step
    /// is checked against the new soils as in [`Plant::new`], and on failure the old ground
    /// stays.
    pub fn set_terrain(&mut self, terrain: Terrain) -> Result<()> {
        let old = std::mem::replace(&mut self.terrain, terrain);
        self.jacobians.new_terrain();
        if let Err(e) = self.check_step() {
            self.terrain = old;
            return Err(e);
        }
        Ok(())
    }

    pub fn mass_model(&self) -> &MassModel {
        &self.mass_model
    }

    /// Static loads of the initial equilibrium, N.
    pub fn static_loads(&self) -> StaticLoads {
        self.static_loads
    }

    /// The rolling-contact model in use.
    pub fn contact_model(&self) -> ContactModel {
        self.dynamics.contact_model
    }

    pub fn dt_s(&self) -> f64 {
        self.dt
    }

    pub fn time_s(&self) -> f64 {
        self.time
    }

    /// Generalised state (for checkpoints and tests).
    pub fn dyn_state(&self) -> DynState {
        self.state
    }

    /// Advances one step; a diverging step is an error naming the time and cause.
    pub fn step(&mut self) -> Result<&PlantState> {
        let wheel = self.wheel();
        let stepped = self.dynamics.step(
            &self.terrain,
            &wheel,
            self.duty,
            &mut self.state,
            self.dt,
            &mut self.jacobians,
        );
        let (contacts, k) = match stepped {
            Ok(v) => v,
            Err(e) => return Err(self.diverged(&e.to_string())),
        };
        self.actuator.step(self.dt);
        // The outputs are written in place (no copy of the state per step). (`k` borrows the
        // contact cache, so the wheel after the actuator's step is read field by field, as
        // [`Plant::wheel`] reads it.)
        let wheel = self.shape.wheel_at(self.actuator.radius_m());
        let actuator = self.actuator.status();
        observe_into(
            &mut self.out,
            Observed {
                dynamics: &self.dynamics,
                state: &self.state,
                duty: self.duty,
                time_s: self.time,
                wheel,
                actuator,
            },
            &contacts,
            k,
        );
        self.steps += 1;
        self.time = self.steps as f64 * self.dt;
        self.acc.add(&self.out, self.dt, self.time, &self.duty);
        self.check_finite()?;
        Ok(&self.out)
    }

    fn diverged(&self, why: &str) -> Error {
        Error::NoSolution(format!(
            "simulation diverged at t = {:.3} s: {why} (try a smaller dt_s)",
            self.time
        ))
    }

    fn tipped(&self) -> Error {
        Error::TippedOver { time_s: self.time }
    }

    fn check_finite(&self) -> Result<()> {
        let s = &self.state;
        let all = s.q.iter().chain(s.qd.iter()).chain(s.omega.iter());
        if all.clone().any(|v| !v.is_finite()) {
            return Err(self.diverged("non-finite state"));
        }
        if s.q[2].abs() > 1.3 || s.q[3].abs() > 1.3 {
            return Err(self.tipped());
        }
        if s.qd[0].abs() > 20.0 || s.qd[1].abs() > 20.0 || s.omega.iter().any(|w| w.abs() > 200.0) {
            return Err(self.diverged("speeds beyond 20 m/s or 200 rad/s"));
        }
        Ok(())
    }

    /// Outputs of the current state; `k` its kinematics.
    fn observe(&self, contacts: &[WheelContact; 3], k: &super::dynamics::Kinematics) -> PlantState {
        let mut out = empty_state();
        let observed = Observed {
            dynamics: &self.dynamics,
            state: &self.state,
            duty: self.duty,
            time_s: self.time,
            wheel: self.wheel(),
            actuator: self.actuator.status(),
        };
        observe_into(&mut out, observed, contacts, k);
        out
    }

    /// Outputs of the last step (or of the initial state).
    pub fn state(&self) -> &PlantState {
        &self.out
    }

    /// Metrics over the steps taken so far.
    /// The sums the run metrics are made of.
    pub fn sums(&self) -> RunSums {
        self.acc.sums
    }

    pub fn metrics(&self) -> RunMetrics {
        let a = &self.acc.sums;
        let t = self.time.max(1e-12);
        let distance = self.out.pivot_b_m[0] - self.x0;
        let mean = |i: usize| a.slip_sum[i] / (a.slip_n[i].max(1) as f64);
        RunMetrics {
            duration_s: self.time,
            dt_s: self.dt,
            distance_m: distance,
            mean_speed_mps: distance / t,
            mean_slip: [mean(0), mean(1), mean(2)],
            max_slip: self.acc.slip_max,
            energy_j: a.energy_j,
            mean_power_w: a.energy_j / t,
            mean_egp_pa: a.egp_sum / (a.egp_n.max(1) as f64),
            stuck: self.acc.stuck.ever_stuck(),
            final_pitch_deg: self.out.pitch_deg,
            duty_pct: self.duty,
        }
    }
}

/// Result of a batch run.
#[derive(Debug, Clone, Serialize)]
pub struct RunResult {
    pub metrics: RunMetrics,
    /// Outputs every `record_every_s` (empty when not recorded).
    pub trace: Vec<PlantState>,
}

/// What the outputs of a step are made from.
struct Observed<'a> {
    dynamics: &'a Dynamics,
    state: &'a DynState,
    duty: [f64; 3],
    time_s: f64,
    wheel: Wheel,
    actuator: ActuatorStatus,
}

/// Writes the outputs of the state `o` describes, with `contacts` and kinematics `k`, into `out`.
fn observe_into(
    out: &mut PlantState,
    o: Observed<'_>,
    contacts: &[WheelContact; 3],
    k: &super::dynamics::Kinematics,
) {
    let mut power = 0.0;
    for (i, (w, c)) in out.wheels.iter_mut().zip(contacts).enumerate() {
        let motor = o
            .dynamics
            .motor
            .output(o.duty[i], o.dynamics.motor_speed(k, o.state, i));
        power += motor.power_w;
        *w = WheelState {
            centre_m: v2(k.wheel[i]),
            velocity_mps: v2(k.wheel_vel[i]),
            omega_rad_s: o.state.omega[i],
            duty_pct: o.duty[i],
            in_contact: c.in_contact,
            sinkage_m: c.sinkage_m,
            angles: c.angles,
            slip: c.slip,
            drawbar_pull_n: c.local.drawbar_pull_n,
            normal_force_n: c.local.vertical_n,
            soil_torque_nm: c.local.torque_nm,
            force_world_n: c.force_world_n,
            ground_slope_deg: c.ground_slope_rad.to_degrees(),
            motor,
            egp_pa: c.local.vertical_n / (o.wheel.radius_m * o.wheel.width_m),
            soil_index: c.soil_index,
        };
    }
    let m = o.dynamics.masses();
    let cg = (k.cg[0] * m[0] + k.cg[1] * m[1]) / (m[0] + m[1]);
    out.time_s = o.time_s;
    out.pivot_b_m = v2(k.pivot_b);
    out.pivot_a_m = v2(k.pivot_a);
    out.pitch_deg = o.state.q[2].to_degrees();
    out.bogie_deg = o.state.q[3].to_degrees();
    out.cg_m = v2(cg);
    out.radius_m = o.wheel.radius_m;
    out.width_m = o.wheel.width_m;
    out.actuator = o.actuator;
    out.power_w = power;
}

impl Accum {
    /// Adds one step's outputs `o` (step `dt`, ending at `time_s` under `duty`).
    fn add(&mut self, o: &PlantState, dt: f64, time_s: f64, duty: &[f64; 3]) {
        let a = &mut self.sums;
        a.steps += 1;
        a.energy_j += o.power_w * dt;
        for (i, w) in o.wheels.iter().enumerate() {
            if w.in_contact {
                a.slip_sum[i] += w.slip;
                a.slip_n[i] += 1;
                a.egp_sum += w.egp_pa;
                a.egp_n += 1;
            }
            if w.in_contact && (a.slip_n[i] == 1 || w.slip > self.slip_max[i]) {
                self.slip_max[i] = w.slip;
            }
        }
        self.stuck.update(time_s, duty, o.pivot_b_m[0], &o.wheels);
    }
}

/// Runs `plant` for `duration_s`, recording outputs every `record_every_s` if given.
pub fn run(plant: &mut Plant, duration_s: f64, record_every_s: Option<f64>) -> Result<RunResult> {
    positive("duration_s", duration_s)?;
    let steps = (duration_s / plant.dt_s()).round().max(1.0) as u64;
    let every = record_every_s.map(|e| ((e / plant.dt_s()).round() as u64).max(1));
    let mut trace = Vec::new();
    if every.is_some() {
        trace.push(plant.state().clone());
    }
    for n in 1..=steps {
        let s = plant.step()?;
        if every.is_some_and(|e| n % e == 0 || n == steps) {
            trace.push(s.clone());
        }
    }
    Ok(RunResult {
        metrics: plant.metrics(),
        trace,
    })
}

/// Static equilibrium pose: wheel centres at the static sinkage of the static loads, linkage
/// closed by (4.31–4.34), iterated until the loads match the pose.
fn static_pose(
    dynamics: &Dynamics,
    mm: &MassModel,
    terrain: &Terrain,
    wheel: &Wheel,
) -> Result<(DynState, StaticLoads)> {
    let links = mm.links_m;
    let g = dynamics.gravity;
    let nominal = mm.wheels_m;
    let mut depth = [0.0; 3];
    let mut state = DynState {
        q: [mm.bogie_pivot_m[0], mm.bogie_pivot_m[1], 0.0, 0.0],
        qd: [0.0; 4],
        omega: [0.0; 3],
        shear_m: [0.0; 3],
    };
    let mut loads = None;
    let offs = dynamics.wheel_offsets();
    for _ in 0..4 {
        // Centre heights: the centre at radius − static sinkage from the ground along its
        // normal (closest point), so a wheel on a slope sinks as much as on level ground.
        let y = |x: f64, i: usize| {
            let target = wheel.radius_m - depth[i];
            let mut y = terrain.height(x) + target;
            for _ in 0..4 {
                let g = terrain.closest(Vector2::new(x, y), 2.0 * wheel.radius_m);
                y += (target - g.distance_m) / g.normal.y.max(0.2);
            }
            y
        };
        let x1 = nominal[0][0];
        let w1 = Vector2::new(x1, y(x1, 0));
        let mut x2 = nominal[1][0];
        for _ in 0..3 {
            let dy: f64 = y(x2, 1) - w1.y;
            x2 = w1.x + (links.w1_w2.powi(2) - dy * dy).max(0.0).sqrt();
        }
        let w2 = Vector2::new(x2, y(x2, 1));
        let b = geometry::circle_intersection(w1, links.b_w1, w2, links.b_w2)?;
        let mut x3 = nominal[2][0];
        for _ in 0..3 {
            let dy: f64 = y(x3, 2) - b.y;
            x3 = b.x + (links.b_w3.powi(2) - dy * dy).max(0.0).sqrt();
        }
        let w3 = Vector2::new(x3, y(x3, 2));
        let (_b, _a) = geometry::close_linkage(&links, [w1, w2, w3])?;
        let ang = |v: Vector2<f64>| v.y.atan2(v.x);
        let th1 = ang(w3 - b) - ang(offs[2]);
        let phi_b = ang(w2 - w1) - ang(offs[1] - offs[0]);
        state.q = [b.x, b.y, th1, phi_b - th1];
        let k = dynamics.kinematics(&state);
        let m = dynamics.masses();
        let l = geometry::static_loads(
            [k.wheel[0].x, k.wheel[1].x, k.wheel[2].x],
            b.x,
            (m[1], k.cg[1].x),
            (m[0], k.cg[0].x),
            g,
        )?;
        for (i, d) in depth.iter_mut().enumerate() {
            let soil = terrain.soil_at(k.wheel[i].x);
            let normal = l.wheel_n[i] * terrain.slope_rad(k.wheel[i].x).cos();
            let theta = contact::static_contact_angle(soil, wheel, normal)?;
            *d = contact::sinkage_from_entry(wheel.radius_m, theta);
        }
        loads = Some(l);
    }
    let loads = loads.ok_or_else(|| Error::NoSolution("static pose".into()))?;
    Ok((state, loads))
}

fn empty_wheel() -> WheelState {
    WheelState {
        centre_m: [0.0; 2],
        velocity_mps: [0.0; 2],
        omega_rad_s: 0.0,
        duty_pct: 0.0,
        in_contact: false,
        sinkage_m: 0.0,
        angles: ContactAngles::NONE,
        slip: 0.0,
        drawbar_pull_n: 0.0,
        normal_force_n: 0.0,
        soil_torque_nm: 0.0,
        force_world_n: [0.0; 2],
        ground_slope_deg: 0.0,
        motor: MotorOutput {
            torque_nm: 0.0,
            current_a: 0.0,
            power_w: 0.0,
        },
        egp_pa: 0.0,
        soil_index: 0,
    }
}

fn empty_state() -> PlantState {
    PlantState {
        time_s: 0.0,
        pivot_b_m: [0.0; 2],
        pivot_a_m: [0.0; 2],
        pitch_deg: 0.0,
        bogie_deg: 0.0,
        cg_m: [0.0; 2],
        wheels: [empty_wheel(); 3],
        radius_m: 0.0,
        width_m: 0.0,
        actuator: ActuatorStatus::Idle,
        power_w: 0.0,
    }
}
