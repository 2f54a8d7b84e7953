//! Bag replay core: the recorded terrain stream (and wheel state, when recorded)
//! drives the same [`Controller`] as the live node, and the full rocker-bogie plant runs
//! against its commands on a fixed step, deterministically. No I/O here: the shell
//! ([`run`]) reads the bag, calls [`Engine`] in log-time order and writes what
//! comes out through an [`Emit`] sink.
//!
//! Time: everything runs on the bag's log time. Before each input at time T the engine runs
//! every due event up to T in time order: plant steps (`dt_s`), controller ticks
//! (`tick_hz`, giving `pwm_setpoint`), simulated `wheel_state` (`wheel_state_hz`) and
//! `plant_state` (`plant_state_hz`). On-demand simulations the controller requests run
//! synchronously at the time of the request. The plant starts at the first valid terrain
//! message (confidence at or above the controller's threshold) whose soil is known, at rest
//! in static equilibrium on that ground ([`ground`]); invalid and low-confidence messages do
//! not change the ground.
//!
//! Wheels: the controller's `wheel_names` map onto the planar plant by the rover adapter's
//! rule (`crate::plant::io`: a name says front, middle or rear; a PWM setpoint is applied
//! whole, the duties of a pair averaged, or refused), the same rule as the HIL plant node's.

pub mod compare;
pub mod gate;
pub mod ground;
pub mod report;
pub mod run;
pub mod trace;
pub mod wheel_watch;

use std::collections::{BTreeMap, HashMap, VecDeque};
use std::sync::Arc;

use crate::control::{Controller, ControllerParams, Request, SimOutcome, Step};
use crate::error::{in_range, Result};
use crate::msgs::{
    PlantState as PlantStateMsg, PwmSetpoint, TerrainClass, Validate, WheelReconfig, WheelState,
};
use crate::physics::Soil;
use crate::plant::io::{self, WheelMap};
use crate::plant::{ActuatorStatus, Drive, Plant, RoverConfig, Setup, Start, StuckDetector};
use crate::table::{CandidateSimulator, OnDemand, OnDemandKey, Table, TerrainKind};
use ground::{Ground, GroundSpec};
use report::*;
use trace::Trace;
use wheel_watch::RecordedWatch;

/// Points kept per plot series.
const PLOT_POINTS: usize = 4000;
/// Most on-demand answers remembered.
const MEMO_SIZE: usize = 256;
/// More on-demand simulations than this in one replay are reported (each costs a plant run).
const MANY_SIMULATIONS: u64 = 50;
/// Most reconfigurations listed in the report.
const MAX_LISTED: usize = 10_000;

/// Bounds of the replay's step and rates (a period must be a whole number of nanoseconds
/// well above zero, and a rate above the plant step's is pointless).
pub const MIN_DT_S: f64 = 1e-5;
pub const MAX_DT_S: f64 = 0.1;
pub const MIN_RATE_HZ: f64 = 0.01;
pub const MAX_RATE_HZ: f64 = 10_000.0;

/// Replay settings.
#[derive(Debug, Clone)]
pub struct ReplayConfig {
    pub rover: RoverConfig,
    pub params: ControllerParams,
    /// Plant step, s (see the plant's step check; 5 ms passes the halving check).
    pub dt_s: f64,
    /// Controller tick (PWM setpoint) rate, Hz.
    pub tick_hz: f64,
    /// Simulated wheel_state rate, Hz.
    pub wheel_state_hz: f64,
    /// plant_state rate, Hz.
    pub plant_state_hz: f64,
    /// Feed the bag's wheel_state to the controller instead of the simulated one.
    pub use_recorded_wheel_state: bool,
    /// Wheel radius at the start when no wheel_state is recorded, m.
    pub initial_radius_m: f64,
}

impl ReplayConfig {
    pub fn validate(&self) -> Result<()> {
        self.params.validate()?;
        self.rover.validate()?;
        WheelMap::new("wheel_names", &self.params.wheel_names)?;
        // Bounded work: a step or period that rounds to nothing would never advance.
        in_range("--dt (plant step, s)", self.dt_s, MIN_DT_S, MAX_DT_S)?;
        in_range("--tick-hz", self.tick_hz, MIN_RATE_HZ, MAX_RATE_HZ)?;
        in_range(
            "--wheel-state-hz",
            self.wheel_state_hz,
            MIN_RATE_HZ,
            MAX_RATE_HZ,
        )?;
        in_range(
            "--plant-state-hz",
            self.plant_state_hz,
            MIN_RATE_HZ,
            MAX_RATE_HZ,
        )?;
        Ok(())
    }
}

/// A simulated message on its way to the output bag.
#[derive(Debug, Clone)]
pub enum Output {
    WheelState(WheelState),
    WheelReconfig(WheelReconfig),
    PwmSetpoint(PwmSetpoint),
    PlantState(Box<PlantStateMsg>),
}

/// Where simulated messages go (the output bag).
pub trait Emit {
    fn emit(&mut self, log_time_ns: u64, out: Output) -> Result<()>;
}

/// Series for the plots, each decimated to a fixed size.
#[derive(Debug, Clone)]
pub struct Plots {
    /// Ground height under the front wheel against x.
    pub ground: Trace,
    /// Wheel centres (rear, middle, front) against x.
    pub wheel_centres: [Trace; 3],
    /// Slip per wheel against time.
    pub slip: [Trace; 3],
    pub radius: Trace,
    pub width: Trace,
    pub power: Trace,
}

impl Plots {
    /// Empty series (nothing simulated).
    pub fn empty() -> Plots {
        Plots::new()
    }

    fn new() -> Plots {
        let t = || Trace::new(PLOT_POINTS);
        Plots {
            ground: t(),
            wheel_centres: [t(), t(), t()],
            slip: [t(), t(), t()],
            radius: t(),
            width: t(),
            power: t(),
        }
    }
}

/// The soil a terrain message puts on the ground: a built-in or table soil by label, else
/// its estimated parameters ([`Soil::from_estimate`], the controller's rule), else `None`.
pub fn ground_soil(msg: &TerrainClass, table: &Table) -> Option<Soil> {
    if let Ok(s) = Soil::builtin(&msg.soil) {
        return Some(s);
    }
    if let Some(s) = table.soil(&msg.soil) {
        return Some(s.clone());
    }
    if msg.has_soil_parameters {
        return Soil::from_estimate(&msg.soil, &msg.soil_parameters.estimate()).ok();
    }
    None
}

fn source_name(source: u8) -> String {
    match source {
        WheelReconfig::TABLE => "table",
        WheelReconfig::SIMULATED => "simulated",
        WheelReconfig::FALLBACK => "fallback",
        WheelReconfig::HOLD => "hold",
        _ => "unknown",
    }
    .into()
}

fn ns_of_s(s: f64) -> u64 {
    (s * 1e9).round().max(1.0) as u64
}

#[derive(Debug, Default, Clone)]
struct Rms {
    n: u64,
    sum_sq: f64,
    max: f64,
}

impl Rms {
    fn add(&mut self, d: f64) {
        if d.is_finite() {
            self.n += 1;
            self.sum_sq += d * d;
            self.max = self.max.max(d.abs());
        }
    }
    fn rms(&self) -> f64 {
        if self.n == 0 {
            0.0
        } else {
            (self.sum_sq / self.n as f64).sqrt()
        }
    }
}

/// The replay engine: controller, plant, ground and the report being accumulated.
pub struct Engine {
    cfg: ReplayConfig,
    table: Arc<Table>,
    sim: Box<dyn CandidateSimulator>,
    controller: Controller,
    wheels: WheelMap,
    plant: Option<Plant>,
    ground: Option<Ground>,
    bag_start_ns: u64,
    now_ns: u64,
    plant_start_ns: u64,
    plant_steps: u64,
    dt_ns: u64,
    tick_ns: u64,
    next_tick_ns: u64,
    ws_ns: u64,
    next_ws_ns: u64,
    ps_ns: u64,
    next_ps_ns: u64,
    initial_radius_m: f64,
    /// Latest commanded (non-HOLD) decision: radius, width, source.
    commanded: Option<(f64, f64, u8)>,
    last_pwm: Option<PwmSetpoint>,
    cg_y0: Option<f64>,
    // Report accumulators.
    terrain_messages: u64,
    reconfig_count: u64,
    reconfigs: Vec<Reconfiguration>,
    config_time: BTreeMap<i64, (f64, f64, f64)>,
    moving_s: f64,
    stuck: Vec<StuckEvent>,
    stuck_rule: StuckDetector,
    stuck_open: Option<(f64, String)>,
    rejections: Vec<String>,
    rec_reconfig: Option<ReconfigComparison>,
    rec_pwm: Option<(PwmComparison, Rms)>,
    rec_ws: Option<(WheelStateComparison, Rms, Rms)>,
    ws_watch: RecordedWatch,
    warnings: Vec<String>,
    plots: Plots,
    /// Recorded messages waiting for the events at their time.
    pending: VecDeque<(u64, Recorded)>,
    /// When and why the plant stopped (tip-over, divergence).
    plant_stopped: Option<(f64, String)>,
    /// On-demand answers given so far (bounded).
    sim_memo: HashMap<OnDemandKey, SimOutcome>,
    /// On-demand simulations actually run (memo misses).
    sims_run: u64,
}

/// A recorded message to compare with the replay, and its topic.
enum Recorded {
    WheelState(Box<WheelState>, String),
    Reconfig(Box<WheelReconfig>, String),
    Pwm(Box<PwmSetpoint>, String),
}

/// What a finished replay produced.
pub struct Finished {
    pub report: ReplayReport,
    pub plots: Plots,
}

impl Engine {
    /// An engine whose bag starts at `bag_start_ns`; the controller starts then too.
    pub fn new(
        cfg: ReplayConfig,
        table: Arc<Table>,
        sim: Box<dyn CandidateSimulator>,
        bag_start_ns: u64,
        window_start_ns: u64,
    ) -> Result<Engine> {
        cfg.validate()?;
        table.check_rover(&cfg.rover)?;
        let sim: Box<dyn CandidateSimulator> = match sim.rover() {
            Some(_) => table.simulator()?,
            None => sim,
        };
        let controller = Controller::new(cfg.params.clone(), table.clone(), window_start_ns)?;
        let wheels = WheelMap::new("wheel_names", &cfg.params.wheel_names)?;
        let dt_ns = ns_of_s(cfg.dt_s);
        let tick_ns = ns_of_s(1.0 / cfg.tick_hz);
        let ws_ns = ns_of_s(1.0 / cfg.wheel_state_hz);
        let ps_ns = ns_of_s(1.0 / cfg.plant_state_hz);
        let initial_radius_m = cfg.initial_radius_m;
        Ok(Engine {
            table,
            sim,
            controller,
            wheels,
            plant: None,
            ground: None,
            bag_start_ns,
            now_ns: window_start_ns,
            plant_start_ns: window_start_ns,
            plant_steps: 0,
            dt_ns,
            tick_ns,
            next_tick_ns: window_start_ns,
            ws_ns,
            next_ws_ns: u64::MAX,
            ps_ns,
            next_ps_ns: u64::MAX,
            initial_radius_m,
            commanded: None,
            last_pwm: None,
            cg_y0: None,
            terrain_messages: 0,
            reconfig_count: 0,
            reconfigs: Vec::new(),
            config_time: BTreeMap::new(),
            moving_s: 0.0,
            stuck: Vec::new(),
            stuck_rule: StuckDetector::new(),
            stuck_open: None,
            rejections: Vec::new(),
            rec_reconfig: None,
            rec_pwm: None,
            rec_ws: None,
            ws_watch: RecordedWatch::new(cfg.use_recorded_wheel_state.then_some((
                cfg.rover.actuator.rate_mps,
                cfg.rover.actuator.radius_max_m - cfg.rover.actuator.radius_min_m,
            ))),
            warnings: Vec::new(),
            plots: Plots::new(),
            pending: VecDeque::new(),
            plant_stopped: None,
            sim_memo: HashMap::new(),
            sims_run: 0,
            cfg,
        })
    }

    fn secs(&self, ns: u64) -> f64 {
        ns.saturating_sub(self.bag_start_ns) as f64 * 1e-9
    }

    fn next_step_ns(&self) -> u64 {
        if self.plant.is_some() && self.plant_stopped.is_none() {
            self.plant_start_ns + (self.plant_steps + 1) * self.dt_ns
        } else {
            u64::MAX
        }
    }

    /// Runs every event due before `t_ns`, in time order (ties: plant step, then
    /// wheel_state, plant_state, tick); inputs at `t_ns` come next, then the events at
    /// `t_ns`. Recorded messages are compared with the replay once every event at their
    /// time has run.
    pub fn advance_to(&mut self, t_ns: u64, out: &mut dyn Emit) -> Result<()> {
        loop {
            let step = self.next_step_ns();
            let next = step
                .min(self.next_ws_ns)
                .min(self.next_ps_ns)
                .min(self.next_tick_ns);
            self.flush_pending(next.min(t_ns));
            if next >= t_ns || next == u64::MAX {
                break;
            }
            self.now_ns = next;
            if step == next {
                self.step_plant()?;
            } else if self.next_ws_ns == next {
                self.next_ws_ns += self.ws_ns;
                self.publish_wheel_state(out)?;
            } else if self.next_ps_ns == next {
                self.next_ps_ns += self.ps_ns;
                self.publish_plant_state(out)?;
            } else {
                self.next_tick_ns += self.tick_ns;
                let s = self.controller.tick(next);
                self.handle(s, out)?;
            }
        }
        self.now_ns = self.now_ns.max(t_ns);
        Ok(())
    }

    /// Compares the recorded messages stamped before `before_ns`.
    fn flush_pending(&mut self, before_ns: u64) {
        while self.pending.front().is_some_and(|p| p.0 < before_ns) {
            let Some((t, p)) = self.pending.pop_front() else {
                break;
            };
            match p {
                Recorded::WheelState(m, topic) => self.compare_wheel_state(t, &m, &topic),
                Recorded::Reconfig(m, topic) => self.compare_reconfig(t, &m, &topic),
                Recorded::Pwm(m, topic) => self.compare_pwm(&m, &topic),
            }
        }
    }

    fn step_plant(&mut self) -> Result<()> {
        let t = self.secs(self.now_ns);
        let Some(plant) = self.plant.as_mut() else {
            return Ok(());
        };
        let st = match plant.step() {
            Ok(st) => st.clone(),
            Err(e) => {
                // The plant cannot go on (tip-over, divergence): the replay goes on without it
                // and the report says where and why.
                let why = e.to_string();
                self.close_stuck(t, t, format!("plant stopped: {why}"));
                self.plant_stopped = Some((t, why));
                self.next_ws_ns = u64::MAX;
                self.next_ps_ns = u64::MAX;
                return Ok(());
            }
        };
        self.plant_steps += 1;
        let dt = self.cfg.dt_s;
        if st.actuator == ActuatorStatus::Moving {
            self.moving_s += dt;
        } else {
            let key = (st.radius_m * 1e4).round() as i64;
            let e = self
                .config_time
                .entry(key)
                .or_insert((st.radius_m, st.width_m, 0.0));
            e.2 += dt;
        }
        // Stuck detection: the plant's rule (`plant::StuckDetector`).
        let now = self
            .stuck_rule
            .update(t, &plant.duty(), st.pivot_b_m[0], &st.wheels);
        match (now, self.stuck_open.take()) {
            (Some(_), Some(open)) => self.stuck_open = Some(open),
            (Some((since, why)), None) => self.stuck_open = Some((since, why.to_string())),
            (None, Some((since, why))) => self.close_stuck(since, t, why),
            (None, None) => {}
        }
        Ok(())
    }

    fn close_stuck(&mut self, since: f64, end: f64, reason: String) {
        if self.stuck.len() < MAX_LISTED {
            self.stuck.push(StuckEvent {
                start_s: since,
                end_s: end,
                duration_s: end - since,
                reason,
            });
        }
    }

    /// A simulated WheelState of every configured wheel from the plant (the adapter's
    /// builder).
    fn simulated_wheel_state(&self) -> Option<WheelState> {
        let plant = self.plant.as_ref()?;
        Some(
            self.wheels
                .wheel_state(plant.state(), self.now_ns, &self.cfg.params.frame_id),
        )
    }

    fn publish_wheel_state(&mut self, out: &mut dyn Emit) -> Result<()> {
        let Some(ws) = self.simulated_wheel_state() else {
            return Ok(());
        };
        if !self.cfg.use_recorded_wheel_state {
            let s = self.controller.on_wheel_state(self.now_ns, &ws);
            self.handle(s, out)?;
        }
        out.emit(self.now_ns, Output::WheelState(ws))
    }

    fn publish_plant_state(&mut self, out: &mut dyn Emit) -> Result<()> {
        let (Some(plant), Some(ground)) = (self.plant.as_ref(), self.ground.as_ref()) else {
            return Ok(());
        };
        let st = plant.state();
        let t = self.secs(self.now_ns);
        let w = &st.wheels;
        let msg = io::plant_state(
            plant,
            &|x| ground.height(x),
            self.now_ns,
            &self.cfg.params.frame_id,
        );
        let p = &mut self.plots;
        if let Some(f) = w.get(2) {
            p.ground.push(f.centre_m[0], ground.height(f.centre_m[0]));
        }
        for (i, wh) in w.iter().enumerate() {
            if let (Some(c), Some(s)) = (p.wheel_centres.get_mut(i), p.slip.get_mut(i)) {
                c.push(wh.centre_m[0], wh.centre_m[1]);
                s.push(t, wh.slip);
            }
        }
        p.radius.push(t, st.radius_m);
        p.width.push(t, st.width_m);
        p.power.push(t, st.power_w);
        out.emit(self.now_ns, Output::PlantState(Box::new(msg)))
    }

    /// Handles a controller step: commands to the plant, outputs to the bag, requests run
    /// synchronously (their results may produce further steps).
    fn handle(&mut self, step: Step, out: &mut dyn Emit) -> Result<()> {
        let mut queue = VecDeque::from([step]);
        let mut rounds = 0;
        while let Some(step) = queue.pop_front() {
            rounds += 1;
            if rounds > 16 {
                self.warn("controller kept requesting simulations; stopped after 16 rounds");
                break;
            }
            if let Some(r) = step.rejected {
                if self.rejections.len() < 20 {
                    let t = self.secs(self.now_ns);
                    self.rejections
                        .push(format!("{} at {t:.3} s: {}", r.topic, r.reason));
                }
            }
            // The last check before a command leaves (crate::control::guard).
            let guarded = step
                .reconfig
                .map(|rc| crate::control::safe_command(&rc, &self.cfg.rover.actuator));
            if let Some(Err(why)) = &guarded {
                let msg = format!("wheel command not published, wheels hold: {why}");
                self.warn(&msg);
            }
            if let Some(Ok(rc)) = guarded {
                self.on_reconfig(&rc);
                out.emit(self.now_ns, Output::WheelReconfig(rc))?;
            }
            if let Some(pwm) = step.pwm {
                self.apply_pwm(&pwm);
                out.emit(self.now_ns, Output::PwmSetpoint(pwm.clone()))?;
                self.last_pwm = Some(pwm);
            }
            for req in step.requests {
                let Request::Simulate { key, soil, terrain } = req;
                let outcome = self.simulate(&key, &soil, terrain);
                queue.push_back(self.controller.on_simulated(self.now_ns, &key, outcome));
            }
        }
        Ok(())
    }

    /// Runs an on-demand request synchronously (memoised: same key, same answer), as the
    /// node runs it off its executor; a cell in which every candidate gets stuck makes the
    /// controller hold, as on the rover.
    fn simulate(&mut self, key: &OnDemandKey, soil: &Soil, terrain: TerrainKind) -> SimOutcome {
        if let Some(o) = self.sim_memo.get(key) {
            return o.clone();
        }
        let t = &self.table;
        let outcome = match OnDemand::decide(
            self.sim.as_ref(),
            &t.grid,
            &t.candidates,
            soil,
            terrain,
            &|| false,
        ) {
            Ok(cell) => SimOutcome::Done(cell),
            Err(e) => SimOutcome::Failed(e.to_string()),
        };
        self.sims_run += 1;
        if self.sim_memo.len() >= MEMO_SIZE {
            self.sim_memo.clear();
        }
        self.sim_memo.insert(key.clone(), outcome.clone());
        outcome
    }

    fn on_reconfig(&mut self, rc: &WheelReconfig) {
        if rc.source == WheelReconfig::HOLD {
            return;
        }
        let (Some(&r), Some(&w)) = (rc.radius_m.first(), rc.width_m.first()) else {
            return;
        };
        let from = self.commanded;
        self.reconfig_count += 1;
        if self.reconfigs.len() < MAX_LISTED {
            self.reconfigs.push(Reconfiguration {
                time_s: self.secs(self.now_ns),
                from_radius_m: from.map(|f| f.0),
                to_radius_m: r,
                from_width_m: from.map(|f| f.1),
                to_width_m: w,
                source: source_name(rc.source),
                terrain_key: rc.terrain_key.clone(),
                reason: rc.reason.clone(),
            });
        }
        self.commanded = Some((r, w, rc.source));
        let t = self.secs(self.now_ns);
        self.ws_watch.command(t, r);
        if let Some(p) = self.plant.as_mut() {
            if let Err(e) = p.command_wheel(r) {
                let msg = format!("wheel command {r} m refused by the plant: {e}");
                self.warn(&msg);
            }
        } else {
            self.initial_radius_m = r;
        }
    }

    /// Applies a PWM setpoint by the adapter's duty rule ([`WheelMap::duties`]); a refused
    /// one leaves the duties and is reported.
    fn apply_pwm(&mut self, pwm: &PwmSetpoint) {
        let Some(p) = self.plant.as_mut() else {
            return;
        };
        let applied = self
            .wheels
            .duties(pwm, p.duty())
            .and_then(|d| p.set_duty(d).map_err(|e| e.to_string()));
        if let Err(e) = applied {
            let msg = format!("PWM setpoint refused by the plant: {e}");
            self.warn(&msg);
        }
    }

    fn warn(&mut self, msg: &str) {
        if self.warnings.len() < 100 && !self.warnings.iter().any(|w| w == msg) {
            self.warnings.push(msg.to_string());
        }
    }

    /// A recorded terrain message at `t_ns` (call [`Engine::advance_to`] first).
    pub fn on_terrain(&mut self, t_ns: u64, msg: &TerrainClass, out: &mut dyn Emit) -> Result<()> {
        self.terrain_messages += 1;
        self.apply_ground(msg)?;
        let s = self.controller.on_terrain(t_ns, msg);
        self.handle(s, out)
    }

    fn apply_ground(&mut self, msg: &TerrainClass) -> Result<()> {
        // Invalid or low-confidence messages do not change the ground (as they do not
        // change the controller's decision).
        if msg.validate().is_err()
            || f64::from(msg.confidence) < self.cfg.params.confidence_threshold
        {
            return Ok(());
        }
        let Some(soil) = ground_soil(msg, &self.table) else {
            let m = format!(
                "terrain_class soil '{}' is neither known nor estimated: the ground keeps its soil",
                msg.soil
            );
            self.warn(&m);
            match self.ground.as_ref() {
                Some(g) => {
                    let soil = g.current().soil.clone();
                    return self.lay(GroundSpec {
                        soil,
                        slope_deg: msg.slope_deg,
                        obstacle_height_m: msg.obstacle_height_m.max(0.0),
                    });
                }
                None => return Ok(()),
            }
        };
        self.lay(GroundSpec {
            soil,
            slope_deg: msg.slope_deg.clamp(-45.0, 45.0),
            obstacle_height_m: msg.obstacle_height_m.clamp(0.0, 1.0),
        })
    }

    fn lay(&mut self, spec: GroundSpec) -> Result<()> {
        match (self.plant.as_mut(), self.ground.as_mut()) {
            (Some(plant), Some(ground)) => {
                let st = plant.state();
                let r = st.radius_m;
                let (rear, front) = (st.wheels[0].centre_m[0], st.wheels[2].centre_m[0]);
                let mut next = ground.clone();
                if !next.apply(&spec, rear, front + 0.5 * r) {
                    return Ok(());
                }
                match next.terrain().and_then(|t| plant.set_terrain(t)) {
                    Ok(()) => *ground = next,
                    Err(e) => {
                        let m = format!(
                            "terrain {} / {}° / {} m not applied to the plant: {e}",
                            spec.soil.name, spec.slope_deg, spec.obstacle_height_m
                        );
                        self.warn(&m);
                    }
                }
                Ok(())
            }
            _ => self.start_plant(spec),
        }
    }

    /// Starts the plant at rest on the first known ground.
    fn start_plant(&mut self, spec: GroundSpec) -> Result<()> {
        let wheels = self
            .cfg
            .rover
            .geometry
            .mass_model(&self.cfg.rover.masses)?
            .wheels_m;
        let r = self
            .cfg
            .rover
            .actuator
            .check_radius("initial wheel radius_m", self.initial_radius_m)?;
        let ground = Ground::new(spec, wheels[0][0], wheels[2][0] + 0.5 * r);
        let setup = Setup {
            radius_m: r,
            width_m: None,
            dt_s: self.cfg.dt_s,
            start: Start::Rest,
            drive: Drive::Duty(0.0),
        };
        let plant = Plant::new(self.cfg.rover.clone(), ground.terrain()?, setup)?;
        self.cg_y0 = Some(plant.state().cg_m[1]);
        self.plant = Some(plant);
        self.ground = Some(ground);
        self.plant_start_ns = self.now_ns;
        self.plant_steps = 0;
        self.next_ws_ns = self.now_ns;
        self.next_ps_ns = self.now_ns;
        if let Some(pwm) = self.last_pwm.clone() {
            self.apply_pwm(&pwm);
        }
        Ok(())
    }

    /// A recorded wheel_state: fed to the controller (when so configured) and compared with
    /// the simulated plant.
    pub fn on_recorded_wheel_state(
        &mut self,
        t_ns: u64,
        msg: &WheelState,
        topic: &str,
        out: &mut dyn Emit,
    ) -> Result<()> {
        if self.plant.is_none() {
            if let Some(r) = msg.radius_m.first().filter(|r| r.is_finite()) {
                self.initial_radius_m = *r;
            }
        }
        self.pending.push_back((
            t_ns,
            Recorded::WheelState(Box::new(msg.clone()), topic.to_string()),
        ));
        if self.cfg.use_recorded_wheel_state {
            let s = self.controller.on_wheel_state(t_ns, msg);
            self.handle(s, out)?;
        }
        Ok(())
    }

    fn compare_wheel_state(&mut self, t_ns: u64, msg: &WheelState, topic: &str) {
        let t = self.secs(t_ns);
        let sim = self.simulated_wheel_state();
        let (mut worst_r, mut worst_w) = (None::<f64>, None::<f64>);
        let (cmp, om, rad) = self.rec_ws.get_or_insert_with(|| {
            (
                WheelStateComparison {
                    topic: topic.to_string(),
                    ..Default::default()
                },
                Rms::default(),
                Rms::default(),
            )
        });
        cmp.recorded_messages += 1;
        if let Some(sim) = sim {
            for (i, n) in msg.name.iter().enumerate() {
                let Some(k) = sim.name.iter().position(|m| m == n) else {
                    continue;
                };
                if let (Some(a), Some(b)) = (
                    msg.angular_velocity_rad_s.get(i),
                    sim.angular_velocity_rad_s.get(k),
                ) {
                    om.add(a - b);
                    cmp.compared_values += 1;
                    worst_w = Some(worst_w.unwrap_or(0.0).max((a - b).abs()));
                }
                if let (Some(a), Some(b)) = (msg.radius_m.get(i), sim.radius_m.get(k)) {
                    rad.add(a - b);
                    worst_r = Some(worst_r.unwrap_or(0.0).max((a - b).abs()));
                }
            }
        }
        let first_r = msg.radius_m.first().copied();
        self.ws_watch.recorded(t, first_r, worst_r, worst_w);
    }

    /// A recorded wheel_reconfig, compared with the replay's commanded decision.
    pub fn on_recorded_reconfig(&mut self, t_ns: u64, msg: &WheelReconfig, topic: &str) {
        self.pending.push_back((
            t_ns,
            Recorded::Reconfig(Box::new(msg.clone()), topic.to_string()),
        ));
    }

    fn compare_reconfig(&mut self, t_ns: u64, msg: &WheelReconfig, topic: &str) {
        let t = self.secs(t_ns);
        let commanded = self.commanded;
        let cmp = self.rec_reconfig.get_or_insert_with(|| ReconfigComparison {
            topic: topic.to_string(),
            ..Default::default()
        });
        cmp.recorded_messages += 1;
        if msg.source == WheelReconfig::HOLD {
            return;
        }
        let rec = msg.radius_m.first().copied();
        let same = matches!((rec, commanded), (Some(a), Some((b, _, _))) if (a - b).abs() <= 1e-4);
        if !same {
            cmp.decisions_differing += 1;
            if cmp.differences.len() < 100 {
                cmp.differences.push(DecisionDifference {
                    time_s: t,
                    recorded_radius_m: rec,
                    recorded_source: source_name(msg.source),
                    replay_radius_m: commanded.map(|c| c.0),
                    replay_source: commanded.map(|c| source_name(c.2)),
                });
            }
        }
    }

    /// A recorded pwm_setpoint, compared wheel by wheel with the replay's latest one.
    pub fn on_recorded_pwm(&mut self, t_ns: u64, msg: &PwmSetpoint, topic: &str) {
        self.pending.push_back((
            t_ns,
            Recorded::Pwm(Box::new(msg.clone()), topic.to_string()),
        ));
    }

    fn compare_pwm(&mut self, msg: &PwmSetpoint, topic: &str) {
        let last = self.last_pwm.clone();
        let (cmp, rms) = self.rec_pwm.get_or_insert_with(|| {
            (
                PwmComparison {
                    topic: topic.to_string(),
                    ..Default::default()
                },
                Rms::default(),
            )
        });
        cmp.recorded_messages += 1;
        let Some(last) = last else {
            return;
        };
        for (n, d) in msg.name.iter().zip(&msg.duty_cycle) {
            if let Some(k) = last.name.iter().position(|m| m == n) {
                if let Some(e) = last.duty_cycle.get(k) {
                    rms.add(d - e);
                    cmp.compared_values += 1;
                }
            }
        }
    }

    /// Finishes at `end_ns` (events up to it are run) and builds the report.
    pub fn finish(mut self, end_ns: u64, out: &mut dyn Emit) -> Result<Finished> {
        self.advance_to(end_ns.saturating_add(1), out)?;
        if self.sims_run > MANY_SIMULATIONS {
            let msg = format!(
                "{} on-demand simulations ran (distinct estimated soils or terrains outside the \
                 table): they dominate the replay's time, as they would load the rover; \
                 consider adding those soils to the table grid",
                self.sims_run
            );
            self.warn(&msg);
        }
        self.flush_pending(u64::MAX);
        if let Some((since, why)) = self.stuck_open.take() {
            let t = self.secs(self.now_ns);
            self.close_stuck(since, t, why);
        }
        let watched = std::mem::replace(&mut self.ws_watch, RecordedWatch::new(None)).finish();
        for d in &watched.divergences {
            let w = d.warning();
            self.warn(&w);
        }
        let stats = self.controller.stats().clone();
        let (metrics, mass, cg_gain, g) = match &self.plant {
            Some(p) => (
                Some(p.metrics()),
                p.mass_model().total_kg,
                p.state().cg_m[1] - self.cg_y0.unwrap_or(p.state().cg_m[1]),
                self.cfg.rover.gravity_mps2,
            ),
            None => (None, 0.0, 0.0, self.cfg.rover.gravity_mps2),
        };
        let mean = |a: &[f64; 3]| a.iter().sum::<f64>() / 3.0;
        let max = |a: &[f64; 3]| a.iter().copied().fold(0.0, f64::max);
        let recorded = RecordedComparison {
            wheel_reconfig: self.rec_reconfig.take(),
            pwm_setpoint: self.rec_pwm.take().map(|(mut c, r)| {
                c.max_abs_duty_difference_pct = r.max;
                c.rms_duty_difference_pct = r.rms();
                c
            }),
            wheel_state: self.rec_ws.take().map(|(mut c, om, rad)| {
                c.rms_angular_velocity_difference_rad_s = om.rms();
                c.max_abs_angular_velocity_difference_rad_s = om.max;
                c.rms_radius_difference_m = rad.rms();
                c.max_abs_radius_difference_m = rad.max;
                c.max_abs_radius_difference_at_s = watched.max_abs_radius_difference_at_s;
                c.max_abs_angular_velocity_difference_at_s =
                    watched.max_abs_angular_velocity_difference_at_s;
                c.radius_apart = watched.radius_apart;
                c.angular_velocity_apart = watched.angular_velocity_apart;
                c.divergences = watched.divergences;
                c
            }),
        };
        let report = ReplayReport {
            bag: String::new(),
            output_bag: None,
            terrain_topic: String::new(),
            terrain_topic_found: true,
            terrain_messages: self.terrain_messages,
            wheel_state_source: if self.cfg.use_recorded_wheel_state {
                "recorded".into()
            } else {
                "simulated".into()
            },
            start_s: 0.0,
            end_s: self.secs(end_ns),
            simulated_s: metrics.as_ref().map_or(0.0, |m| m.duration_s),
            plant_dt_s: self.cfg.dt_s,
            energy_j: metrics.as_ref().map_or(0.0, |m| m.energy_j),
            mean_power_w: metrics.as_ref().map_or(0.0, |m| m.mean_power_w),
            mean_slip: metrics.as_ref().map_or(0.0, |m| mean(&m.mean_slip)),
            max_slip: metrics.as_ref().map_or(0.0, |m| max(&m.max_slip)),
            mean_egp_pa: metrics.as_ref().map_or(0.0, |m| m.mean_egp_pa),
            distance_m: metrics.as_ref().map_or(0.0, |m| m.distance_m),
            cg_height_gain_m: cg_gain,
            rover_mass_kg: mass,
            gravity_work_j: mass * g * cg_gain,
            reconfiguration_count: self.reconfig_count,
            reconfigurations: self.reconfigs,
            time_per_configuration: self
                .config_time
                .values()
                .map(|&(r, w, t)| ConfigurationTime {
                    radius_m: r,
                    width_m: w,
                    time_s: t,
                })
                .collect(),
            actuator_moving_s: self.moving_s,
            plant_stopped_at_s: self.plant_stopped.as_ref().map(|p| p.0),
            plant_stopped_reason: self.plant_stopped.map(|p| p.1),
            stuck_events: self.stuck,
            controller: ControllerReport {
                terrain_accepted: stats.terrain_accepted,
                terrain_rejected: stats.terrain_rejected,
                terrain_low_confidence: stats.terrain_low_confidence,
                wheel_state_accepted: stats.wheel_state_accepted,
                wheel_state_rejected: stats.wheel_state_rejected,
                simulations_requested: stats.simulations_requested,
                simulations_done: stats.simulations_done,
                simulations_failed: stats.simulations_failed,
                fallbacks: stats.fallbacks,
                rejections: self.rejections,
            },
            recorded,
            channels: Vec::new(),
            messages_read: 0,
            messages_written: 0,
            warnings: self.warnings,
        };
        Ok(Finished {
            report,
            plots: self.plots,
        })
    }
}
